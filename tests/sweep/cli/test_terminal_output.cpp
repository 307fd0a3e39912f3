// Escape codes only where a terminal takes them: not in a log file or pipe, not with TERM=dumb.
// And simulate's line within a long drop: silent at first, then redrawn in place, erased when
// the drop ends.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "cli_process.hpp"
#include "sweep/cli/drop_progress_line.hpp"
#include "sweep/scheduler/terminal.hpp"

namespace sandpile::cli::testing {
namespace {

TEST(TerminalOutput, EscapeCodesNeedATerminalThatIsNotDumb) {
  EXPECT_TRUE(escape_codes_allowed(true, "xterm-256color"));
  EXPECT_FALSE(escape_codes_allowed(true, "dumb"));
  EXPECT_FALSE(escape_codes_allowed(true, ""));
  EXPECT_FALSE(escape_codes_allowed(true, nullptr));
  EXPECT_FALSE(escape_codes_allowed(false, "xterm"));
}

// `script` gives the command a pseudo-terminal, as an interactive shell would.
Ran on_a_terminal(const std::filesystem::path& dir, const std::string& term,
                  const std::string& args) {
  const std::string inner = std::string("'") + SANDPILE_BINARY + "' " + args;
  return run_shell(dir, "TERM=" + term + " script -qec \"" + inner + "\" /dev/null");
}

TEST(TerminalOutput, RunProgressHasNoEscapeCodesUnderTermDumbOrInALog) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny"));
  if (std::system("script -qec true /dev/null > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "no `script` to give the command a terminal";
  const Ran xterm = on_a_terminal(dir, "xterm", "run tiny.toml --db a.sqlite");
  ASSERT_EQ(xterm.status, 0) << xterm.out << xterm.err;
  EXPECT_NE(xterm.out.find('\033'), std::string::npos) << "the check must see them when drawn";
  const Ran dumb = on_a_terminal(dir, "dumb", "run tiny.toml --db b.sqlite");
  ASSERT_EQ(dumb.status, 0) << dumb.out << dumb.err;
  EXPECT_NE(dumb.out.find("done"), std::string::npos) << dumb.out;
  EXPECT_EQ(dumb.out.find('\033'), std::string::npos) << dumb.out;
  const Ran log = run_in(dir, "run tiny.toml --db c.sqlite", "TERM=xterm");
  ASSERT_EQ(log.status, 0) << log.err;
  EXPECT_EQ(log.err.find('\033'), std::string::npos) << log.err;
}

struct FakeClock {
  double now = 100;
};

std::string drawn(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
  return text;
}

TEST(DropProgressLine, SilentForAShortDropThenRedrawnAndErased) {
  SceneConfig scene;
  scene.drop.grains = 300;
  std::FILE* out = std::tmpfile();
  auto clock = std::make_shared<FakeClock>();
  DropProgressLine line(
      scene, out, [clock] { return clock->now; }, 2.0, 0.25);

  line({1, 0.01, 100, 0.5, false});
  clock->now += 1.0;
  line({1, 0.02, 200, 0.4, false});
  line({1, 0.03, 300, 0.0, true});
  EXPECT_EQ(drawn(out), "") << "a drop of 1 s draws nothing";

  line({2, 0.01, 100, 0.5, false});  // drop 2 starts at t = 101
  clock->now += 2.5;
  line({2, 0.25, 2500, 0.031, false});
  const std::string first = drawn(out);
  EXPECT_EQ(first, "\r\033[K" + line.text({2, 0.25, 2500, 0.031, false}));
  EXPECT_NE(first.find("drop 2/300"), std::string::npos) << first;
  EXPECT_NE(first.find("2500 steps"), std::string::npos) << first;
  EXPECT_NE(first.find("3.1 cm/s"), std::string::npos) << first;

  clock->now += 0.1;  // too soon for a redraw
  line({2, 0.26, 2600, 0.03, false});
  EXPECT_EQ(drawn(out), first);
  clock->now += 0.2;
  line({2, 0.27, 2700, 0.03, false});
  EXPECT_NE(drawn(out).find("2700 steps"), std::string::npos);
  line({2, 0.3, 3000, 0.001, true});
  const std::string all = drawn(out);
  EXPECT_EQ(all.substr(all.size() - 4), "\r\033[K") << "erased at the end of the drop";
  std::fclose(out);
}

TEST(DropProgressLine, SimulateWritesNoneToALog) {
  const auto dir = test_dir();
  std::string text = read_file(source_file("studies/scenes/pile_small.toml"));
  text.replace(text.find("grains = 30"), 11, "grains = 2\nmax_time = 0.05");
  write_file(dir / "pile.toml", text);
  const Ran r = run_in(dir, "simulate pile.toml -o drops.csv", "TERM=xterm");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find('\033'), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sandpile::cli::testing
