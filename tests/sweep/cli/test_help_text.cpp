// Every --help of the command line, found by walking the subcommands the top-level help lists:
// no 300-digit DBL_MAX of a CLI11 range, no sentinel default (-1 for "the study's", 0 for "all
// cores") that the option's own check refuses; and range errors say the bound, not DBL_MAX.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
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

// "=V" after "in [LO - HI]", "POSITIVE", "NUMBER>0" or "INT>=LO": a default the check refuses.
std::vector<std::string> defaults_outside_their_check(const std::string& help) {
  std::vector<std::string> bad;
  const std::regex range(R"(in \[(-?[0-9.e+]+) - (-?[0-9.e+]+)\]=(-?[0-9.e+]+))");
  const std::regex positive(R"((?:POSITIVE|NUMBER>0)=(-?[0-9.e+]+))");
  const std::regex at_least(R"(INT>=(-?[0-9]+)=(-?[0-9]+))");
  for (auto it = std::sregex_iterator(help.begin(), help.end(), range);
       it != std::sregex_iterator(); ++it) {
    const double v = std::stod((*it)[3]);
    if (v < std::stod((*it)[1]) || v > std::stod((*it)[2])) bad.push_back(it->str());
  }
  for (auto it = std::sregex_iterator(help.begin(), help.end(), positive);
       it != std::sregex_iterator(); ++it)
    if (std::stod((*it)[1]) <= 0) bad.push_back(it->str());
  for (auto it = std::sregex_iterator(help.begin(), help.end(), at_least);
       it != std::sregex_iterator(); ++it)
    if (std::stoll((*it)[2]) < std::stoll((*it)[1])) bad.push_back(it->str());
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
