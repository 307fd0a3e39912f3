// The per-drop CSV must be readable by a plain CSV reader (Python's csv module, pandas, R's
// read.csv) without options: its first line is the header, and every unit is in the name.
#include "engine/measure/drop_csv.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace sandpile {
namespace {

std::string written(void (*write)(std::FILE*)) {
  std::FILE* f = std::tmpfile();
  write(f);
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
  std::fclose(f);
  return text;
}

TEST(DropCsv, FirstLineIsTheHeaderAndNothingElse) {
  const std::string header = written(write_drop_csv_header);
  ASSERT_FALSE(header.empty());
  EXPECT_NE(header.front(), '#');
  EXPECT_EQ(header.find('\n'), header.size() - 1) << "one line only: " << header;
  std::string names;
  for (const auto& c : drop_columns) {
    if (!names.empty()) names += ',';
    names += c.name;
  }
  EXPECT_EQ(header, names + "\n");
}

TEST(DropCsv, EveryColumnWithAUnitNamesItInItsSuffix) {
  for (const auto& c : drop_columns) {
    if (c.unit == "1") continue;  // counts and 0/1 flags
    std::string suffix = "_";
    suffix += c.unit;
    ASSERT_GE(c.name.size(), suffix.size()) << c.name;
    EXPECT_EQ(c.name.substr(c.name.size() - suffix.size()), suffix)
        << c.name << " [" << c.unit << "]";
  }
}

TEST(DropCsv, RowHasOneFieldPerColumn) {
  const std::string row = written(+[](std::FILE* f) {
    DropRecord r;
    r.drop = 3;
    r.slope_deg = 21.5;
    write_drop_csv_row(f, r);
  });
  std::size_t commas = 0;
  for (const char ch : row) commas += ch == ',';
  EXPECT_EQ(commas + 1, drop_columns.size());
  EXPECT_EQ(row.rfind("3,", 0), 0u);
  EXPECT_NE(row.find(",21.5,"), std::string::npos) << row;
}

}  // namespace
}  // namespace sandpile
