// `query` and `export`: the three output formats, and that a query can never modify the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "store_test_support.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/result_store.hpp"

namespace sandpile::store {
namespace {

using ::testing::HasSubstr;
using testing::read_bytes;
using testing::TempDir;

class QueryTest : public ::testing::Test {
 protected:
  QueryTest() {
    ResultStore store(path_);
    store.register_study("shape", "[study]\nname = \"shape, \\\"quoted\\\"\"\n",
                         testing::sample_runs(3), testing::fixed_now);
    const auto claim = store.claim_next("shape", "w", std::chrono::seconds(60));
    const auto drops = testing::sample_drops(4);
    const auto results = testing::sample_results(29.5);
    store.finish_run({claim->run_id, "w", drops, results, 2.25, "node", "v"});
  }

  std::string query(std::string_view sql, OutputFormat format) {
    SqliteDb db = open_store_read_only(path_);
    std::ostringstream out;
    write_query(db, sql, format, out);
    return out.str();
  }

  TempDir dir_;
  std::filesystem::path path_ = dir_.file("q.sqlite");
};

TEST_F(QueryTest, TableIsAlignedWithNumbersOnTheRight) {
  EXPECT_EQ(query("SELECT id, seed, platform_length_m AS platform FROM runs ORDER BY id",
                  OutputFormat::table),
            "id       seed  platform\n"
            "-------  ----  --------\n"
            "run-000     0  NULL\n"
            "run-001     1       0.5\n"
            "run-002     2       0.5\n"
            "(3 rows)\n");
}

TEST_F(QueryTest, CsvQuotesWhatNeedsQuotingAndLeavesNullEmpty) {
  EXPECT_EQ(
      query("SELECT name, study_text, NULL AS missing, 0.1 AS x FROM studies", OutputFormat::csv),
      "name,study_text,missing,x\n"
      "shape,\"[study]\nname = \"\"shape, \\\"\"quoted\\\"\"\"\"\n\",,0.1\n");
}

TEST_F(QueryTest, JsonIsAnArrayOfObjects) {
  EXPECT_EQ(query("SELECT id, seed, platform_length_m, x'00ff' AS b FROM runs WHERE seed < 2 "
                  "ORDER BY id",
                  OutputFormat::json),
            "[\n"
            "  {\"id\":\"run-000\",\"seed\":0,\"platform_length_m\":null,\"b\":\"00ff\"},\n"
            "  {\"id\":\"run-001\",\"seed\":1,\"platform_length_m\":0.5,\"b\":\"00ff\"}\n"
            "]\n");
  EXPECT_EQ(query("SELECT 1 WHERE 0", OutputFormat::json), "[]\n");
}

TEST_F(QueryTest, JsonEscapesTextAndWritesInfinityAsNull) {
  // SQLite reads 1e999 as +inf; a JSON reader would choke on a bare inf.
  const std::string json = query(
      "SELECT name, 'a \"q\" \\ b' || char(10) || 'é' AS text, 1e999 AS big, -1e999 AS small, "
      "0.1 AS x, 2.0 AS two FROM studies",
      OutputFormat::json);
  const Json rows = Json::parse(json);
  ASSERT_EQ(rows.size(), 1u) << json;
  EXPECT_EQ(rows[0]["name"], "shape");
  EXPECT_EQ(rows[0]["text"], "a \"q\" \\ b\né");
  EXPECT_TRUE(rows[0]["big"].is_null()) << json;
  EXPECT_TRUE(rows[0]["small"].is_null()) << json;
  EXPECT_EQ(rows[0]["x"].get<double>(), 0.1);
  EXPECT_EQ(rows[0]["two"].get<double>(), 2.0);
  std::vector<std::string> keys;
  for (auto it = rows[0].begin(); it != rows[0].end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "text", "big", "small", "x", "two"}));
}

TEST_F(QueryTest, JsonStaysValidForTextThatIsNotUtf8) {
  // A hand-made store may hold any bytes in a TEXT column; the document must still parse.
  const std::string json =
      query("SELECT CAST(x'6162ff63' AS TEXT) AS text, 'ok' AS next", OutputFormat::json);
  const Json rows = Json::parse(json, nullptr, false);
  ASSERT_FALSE(rows.is_discarded()) << json;
  EXPECT_EQ(rows[0]["text"], "ab\uFFFDc");  // the byte 0xff became the replacement character
  EXPECT_EQ(rows[0]["next"], "ok");
}

TEST_F(QueryTest, CsvNumbersReadBackExactly) {
  const std::string csv =
      query("SELECT slope_deg FROM drops ORDER BY \"drop\" LIMIT 1", OutputFormat::csv);
  const double expected = testing::sample_drops(1)[0].slope_deg;
  EXPECT_EQ(std::stod(csv.substr(csv.find('\n') + 1)), expected);
}

TEST_F(QueryTest, ViewsAnswerTheCommonQuestionsInOneLine) {
  EXPECT_EQ(
      query("SELECT l_over_r, runs, slope_mean_deg FROM mean_slope_by_l_over_r", OutputFormat::csv),
      "l_over_r,runs,slope_mean_deg\n2.5,1,29.5\n");
  EXPECT_EQ(query("SELECT run_id, status, drops, slope_mean_deg FROM run_summary "
                  "WHERE status = 'done'",
                  OutputFormat::csv),
            "run_id,status,drops,slope_mean_deg\nrun-000,done,4,29.5\n");
}

TEST_F(QueryTest, WritingStatementsAreRefusedAndTheFileStaysByteIdentical) {
  const std::string before = read_bytes(path_);
  SqliteDb db = open_store_read_only(path_);
  for (const char* sql : {"DELETE FROM drops", "UPDATE runs SET status = 'pending'",
                          "DROP TABLE results", "INSERT INTO studies VALUES ('x', 'y', 'z')",
                          "CREATE TABLE evil (x)", "PRAGMA user_version = 7"}) {
    std::ostringstream out;
    try {
      write_query(db, sql, OutputFormat::table, out);
      FAIL() << sql << " was run";
    } catch (const StoreError& error) {
      EXPECT_THAT(error.what(), HasSubstr("not read-only")) << sql;
      EXPECT_THAT(error.what(), HasSubstr(path_.string()));
    }
  }
  // Past the early refusal, the connection itself is read-only.
  EXPECT_THROW(db.exec("DELETE FROM drops"), StoreError);
  EXPECT_THROW(db.exec("PRAGMA user_version = 7"), StoreError);
  EXPECT_EQ(read_bytes(path_), before);
  EXPECT_EQ(query("SELECT count(*) AS n FROM drops", OutputFormat::csv), "n\n4\n");
}

TEST_F(QueryTest, ExportWritesATableOrViewAsCsv) {
  SqliteDb db = open_store_read_only(path_);
  std::ostringstream results;
  export_table(db, "results", results);
  EXPECT_EQ(results.str(),
            "run_id,name,value,unit\nrun-000,avalanches,17,1\nrun-000,slope_mean_deg,29.5,deg\n");
  std::ostringstream drops_out;
  export_table(db, "drops", drops_out);
  const std::string drops = drops_out.str();
  EXPECT_EQ(std::count(drops.begin(), drops.end(), '\n'), 5);
  EXPECT_THAT(drops, ::testing::StartsWith("run_id,drop,grains_in_heap,"));
  std::ostringstream view;
  export_table(db, "study_progress", view);
  EXPECT_THAT(view.str(), HasSubstr("shape,3,2,0,1,0,2.25"));
  std::ostringstream unused;
  EXPECT_THROW(export_table(db, "no_such_table", unused), StoreError);
  EXPECT_THROW(export_table(db, "drops\"; DROP TABLE drops; --", unused), StoreError);
}

TEST(Query, ForeignFilesAreRefusedForQueriesToo) {
  TempDir dir;
  const auto path = dir.file("foreign.sqlite");
  {
    SqliteDb db(path, OpenMode::read_write_create);
    db.exec("CREATE TABLE t (x)");
  }
  EXPECT_THROW(open_store_read_only(path), StoreError);
  EXPECT_THROW(open_store_read_only(dir.file("missing.sqlite")), StoreError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("missing.sqlite")));
}

}  // namespace
}  // namespace sandpile::store
