// The --input reader: integers one per line, comments and blanks skipped, errors with file:line.
#include "analysis/integer_series_file.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "temp_dir.hpp"

namespace sandpile::analysis {
namespace {

std::filesystem::path write(const std::filesystem::path& p, const std::string& text) {
  std::FILE* f = std::fopen(p.c_str(), "w");
  fmt::print(f, "{}", text);
  std::fclose(f);
  return p;
}

TEST(IntegerSeriesFile, ReadsIntegersSkippingBlanksAndComments) {
  testing::TempDir dir;
  const auto p = write(dir.path() / "a.txt", "# sizes\n3\n\n  17 \r\n0\n9223372036854775807");
  const auto values = read_integer_series(p);
  ASSERT_TRUE(values) << values.error().message;
  EXPECT_EQ(*values, (std::vector<std::int64_t>{3, 17, 0, 9223372036854775807}));
}

TEST(IntegerSeriesFile, NamesFileAndLineOfABadLine) {
  testing::TempDir dir;
  const auto p = write(dir.path() / "b.txt", "1\n2\n2.5\n4\n");
  const auto values = read_integer_series(p);
  ASSERT_FALSE(values);
  EXPECT_NE(values.error().message.find(p.string() + ":3:"), std::string::npos)
      << values.error().message;
  EXPECT_NE(values.error().message.find("2.5"), std::string::npos);
}

TEST(IntegerSeriesFile, RejectsNegativeAndOverflowingValues) {
  testing::TempDir dir;
  const auto negative = read_integer_series(write(dir.path() / "c.txt", "1\n-4\n"));
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.error().message.find(":2:"), std::string::npos);
  const auto big = read_integer_series(write(dir.path() / "d.txt", "99999999999999999999\n"));
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().message.find(":1:"), std::string::npos);
}

TEST(IntegerSeriesFile, MissingFileIsAnError) {
  const auto values = read_integer_series("/nonexistent/sizes.txt");
  ASSERT_FALSE(values);
  EXPECT_NE(values.error().message.find("/nonexistent/sizes.txt"), std::string::npos);
}

}  // namespace
}  // namespace sandpile::analysis
