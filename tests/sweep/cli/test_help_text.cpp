// Every --help of the command line, found by walking the subcommands the top-level help lists:
// no 300-digit DBL_MAX of a CLI11 range, no sentinel default (-1 for "the study's", 0 for "all
// cores") that the option's own check refuses; and range errors say the bound, not DBL_MAX.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "cli_process.hpp"

namespace sandpile::cli::testing {
namespace {

// The names under "Subcommands:" in a help text, up to the blank line that ends the list.
std::vector<std::string> subcommands_of(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream lines(help);
  std::string line;
  bool in_list = false;
  while (std::getline(lines, line)) {
    if (line == "Subcommands:") {
      in_list = true;
    } else if (in_list && line.empty()) {
      break;
    } else if (in_list && line.rfind("  ", 0) == 0 && line[2] != ' ') {
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    }
  }
  return names;
}

struct Help {
  std::string command, text;
};

// command is the text after the binary: "" for the top level, then "analyze", "analyze mass".
void collect(const std::filesystem::path& dir, const std::string& command, std::vector<Help>& out) {
  const Ran r = run_in(dir, command + " --help");
  EXPECT_EQ(r.status, 0) << command << ": " << r.err;
  out.push_back({command, r.out});
  for (const std::string& sub : subcommands_of(r.out))
    collect(dir, command.empty() ? sub : command + " " + sub, out);
}

// Moves `at` past `literal` when the text there is `literal`. (No std::regex here: GCC 12 warns
// inside it under the sanitizer build.)
bool skip(const std::string& text, std::size_t& at, std::string_view literal) {
  if (text.compare(at, literal.size(), literal) != 0) return false;
  at += literal.size();
  return true;
}

// The number at `at` (sign, digits, point, exponent), moving `at` past it; "" when none.
std::string number(const std::string& text, std::size_t& at) {
  const std::size_t end = std::min(text.find_first_not_of("-+.e0123456789", at), text.size());
  std::string n = text.substr(at, end - at);
  at = end;
  return n;
}

// "=V" after "in [LO - HI]", "POSITIVE", "NUMBER>0" or "INT>=LO": a default the check refuses.
std::vector<std::string> defaults_outside_their_check(const std::string& help) {
  std::vector<std::string> bad;
  const auto each = [&](std::string_view tag, const auto& refused) {
    for (std::size_t start = help.find(tag); start != std::string::npos;
         start = help.find(tag, start + 1)) {
      std::size_t at = start + tag.size();
      if (refused(at)) bad.push_back(help.substr(start, at - start));
    }
  };
  each("in [", [&](std::size_t& at) {
    const std::string low = number(help, at);
    if (low.empty() || !skip(help, at, " - ")) return false;
    const std::string high = number(help, at);
    if (high.empty() || !skip(help, at, "]=")) return false;
    const std::string v = number(help, at);
    return !v.empty() && (std::stod(v) < std::stod(low) || std::stod(v) > std::stod(high));
  });
  for (const std::string_view tag : {"POSITIVE=", "NUMBER>0="}) {
    each(tag, [&](std::size_t& at) {
      const std::string v = number(help, at);
      return !v.empty() && std::stod(v) <= 0;
    });
  }
  each("INT>=", [&](std::size_t& at) {
    const std::string low = number(help, at);
    if (low.empty() || !skip(help, at, "=")) return false;
    const std::string v = number(help, at);
    return !v.empty() && std::stoll(v) < std::stoll(low);
  });
  return bad;
}

TEST(HelpText, NoSubcommandShowsDblMaxOrASentinelDefault) {
  std::vector<Help> helps;
  collect(test_dir(), "", helps);
  // The walk must have reached the nested ones, or it proves nothing.
  bool nested = false;
  for (const Help& h : helps) nested |= h.command == "analyze avalanches";
  EXPECT_TRUE(nested) << helps.size() << " help texts";
  EXPECT_GE(helps.size(), 20u);
  for (const Help& h : helps) {
    for (const char* bad : {"1.79769", "179769", "=-1"})
      EXPECT_EQ(h.text.find(bad), std::string::npos)
          << h.command << " --help shows " << bad << ":\n"
          << h.text;
    for (const std::string& bad : defaults_outside_their_check(h.text))
      ADD_FAILURE() << h.command << " --help shows a default its check refuses: " << bad;
  }
}

TEST(HelpText, RangeErrorsNameTheBoundInsteadOfDblMax) {
  const auto dir = test_dir();
  write_file(dir / "tiny.toml", tiny_study("tiny"));
  write_file(dir / "sizes.txt", "1\n2\n3\n");
  write_file(dir / "r.sqlite", "");  // exists: the check under test is the number's
  for (const std::string args :
       {"run tiny.toml --db r.sqlite --checkpoint-every -3",
        "analyze avalanches --input sizes.txt --bins-per-decade -1",
        "analyze avalanches --input sizes.txt --xmin 0", "analyze mass r.sqlite --threshold 0"}) {
    const Ran r = run_in(dir, args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err.find("179769"), std::string::npos) << args << ": " << r.err;
    EXPECT_NE(r.err.find("got"), std::string::npos) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace sandpile::cli::testing
