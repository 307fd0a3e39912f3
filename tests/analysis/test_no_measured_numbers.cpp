// A report computes, it does not quote (STYLE.md; issue #34 item 6): no string literal under
// analysis/ may hold a measured value. Every decimal number, and every number followed by a
// degree sign, inside a string literal must be one of the values below, each of which is not a
// measurement of ours: the paper's printed values, the experiments it cites, section numbers of
// SPEC, statistical levels, and gnuplot's styling. A measured number typed into a sentence
// ("21.2 ± 0.4° over three seeds") fails this test, naming file and line.
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

namespace {

const std::set<std::string> allowed{
    // The paper (section 3, Fig. 10, 11): Φ ≈ 21° and its δ = 0.5°, m ≈ −1.4 and its δ, the
    // S values, L/r of S_m, the band 13° … 23° (and with δ, 12.5–23.5°), a ≈ 130.
    "21", "0.5", "1.4", "0.05", "0.172", "0.216", "0.2555", "9.66", "9.657", "13", "23", "12.5",
    "23.5", "130",
    // The experiments the paper cites: −2.5 (Held et al.), −2.134 (Bretz et al.), ≈ 25°.
    "2.5", "2.134", "25",
    // The paper's resolution of a slope, 1°.
    "1",
    // SPEC section numbers (8.1 … 8.5).
    "8.1", "8.2", "8.3", "8.4", "8.5",
    // Statistical levels and constants: p thresholds, 1.96, the 80 % power.
    "0.01", "0.1", "1.96", "0.8",
    // gnuplot styling (plot.cpp) and a unit of the CLI (0.1° bins), a probe's duration.
    "0.7", "0.2", "0.02", "0.004"};

// The contents of the string literals of a C++ source, with the line each starts on; comments,
// character literals and raw strings are skipped (no source here uses raw strings for text).
std::vector<std::pair<int, std::string>> string_literals(const std::string& src) {
  std::vector<std::pair<int, std::string>> out;
  int line = 1;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const char c = src[i];
    if (c == '\n') ++line;
    if (c == '/' && i + 1 < src.size() && src[i + 1] == '/') {
      while (i < src.size() && src[i] != '\n') ++i;
      ++line;
    } else if (c == '/' && i + 1 < src.size() && src[i + 1] == '*') {
      for (i += 2; i + 1 < src.size() && !(src[i] == '*' && src[i + 1] == '/'); ++i)
        line += src[i] == '\n';
      ++i;
    } else if (c == '\'') {
      for (++i; i < src.size() && src[i] != '\''; ++i)
        if (src[i] == '\\') ++i;
    } else if (c == '"') {
      std::string text;
      const int start = line;
      for (++i; i < src.size() && src[i] != '"'; ++i) {
        if (src[i] == '\\') text += src[i++];
        text += src[i];
      }
      out.emplace_back(start, text);
    }
  }
  return out;
}

// Decimal numbers, and integers followed by a degree sign, outside fmt replacement fields; a
// number glued to a letter, a digit or a point (a name, a version) is not one. Scanned by hand:
// GCC 12's std::regex trips -Werror=maybe-uninitialized in the sanitizer build.
std::vector<std::string> numbers_in(const std::string& literal) {
  std::string text;
  for (std::size_t i = 0; i < literal.size(); ++i) {
    if (literal[i] != '{') {
      text += literal[i];
      continue;
    }
    const auto close = literal.find('}', i);
    if (close == std::string::npos) {
      text += literal.substr(i);
      break;
    }
    text += ' ';
    i = close;
  }
  auto digit = [&](std::size_t k) { return k < text.size() && text[k] >= '0' && text[k] <= '9'; };
  auto glued = [&](std::size_t k) {
    const auto c = static_cast<unsigned char>(text[k]);
    return std::isalnum(c) || c == '_' || c == '.';
  };
  std::vector<std::string> found;
  for (std::size_t i = 0; i < text.size();) {
    if (!digit(i) || (i > 0 && glued(i - 1))) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (digit(end)) ++end;
    if (end < text.size() && text[end] == '.' && digit(end + 1)) {
      std::size_t frac = end + 1;
      while (digit(frac)) ++frac;
      found.push_back(text.substr(i, frac - i));
      i = frac;
      continue;
    }
    std::size_t after = end;
    if (after < text.size() && std::isspace(static_cast<unsigned char>(text[after]))) ++after;
    if (text.compare(after, std::string_view("°").size(), "°") == 0)
      found.push_back(text.substr(i, end - i));
    i = end;
  }
  return found;
}

TEST(NoMeasuredNumbers, TheScannerFindsATypedInMeasurement) {
  const auto literals = string_literals(
      "// \"99.9\" in a comment\nauto s = \"gave 21.2 ± 0.4° over three seeds, {:.2f}\";");
  ASSERT_EQ(literals.size(), 1u);
  EXPECT_EQ(literals[0].first, 2);
  const auto numbers = numbers_in(literals[0].second);
  ASSERT_EQ(numbers.size(), 2u);
  EXPECT_EQ(numbers[0], "21.2");
  EXPECT_EQ(numbers[1], "0.4");
  EXPECT_FALSE(allowed.contains("21.2"));
  EXPECT_EQ(numbers_in("levels off at 24–26°"), std::vector<std::string>{"26"});
}

TEST(NoMeasuredNumbers, NoStringLiteralUnderAnalysisHoldsAMeasuredValue) {
  const std::filesystem::path root = SANDPILE_SOURCE_DIR "/analysis";
  int scanned = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const auto ext = entry.path().extension();
    if (ext != ".cpp" && ext != ".hpp") continue;
    std::ifstream in(entry.path());
    const std::string src{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    ++scanned;
    for (const auto& [line, text] : string_literals(src))
      for (const auto& n : numbers_in(text))
        EXPECT_TRUE(allowed.contains(n)) << entry.path().lexically_relative(root).string() << ":"
                                         << line << ": " << n << " in \"" << text << "\"";
  }
  EXPECT_GT(scanned, 50);
}

}  // namespace
