// A runaway read stops (issue 35, item 3's SQLite side): `query --timeout S` stops the statement
// after S seconds with exit 1, and SIGINT or SIGTERM stop it at once with 128 + the signal;
// the store is unchanged either way.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "cli_process.hpp"

namespace sandpile::cli::testing {
namespace {

const std::string runaway =
    "'WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c) SELECT count(*) FROM c'";

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct QueryInterrupt : ::testing::Test {
  std::filesystem::path dir = test_dir();
  std::string bytes;
  void SetUp() override {
    write_file(dir / "tiny.toml", tiny_study("tiny"));
    ASSERT_EQ(run_in(dir, "run tiny.toml --db r.sqlite -q").status, 0);
    bytes = read_file(dir / "r.sqlite");
  }
};

TEST_F(QueryInterrupt, ATimeoutStopsARunawayQuery) {
  const auto start = std::chrono::steady_clock::now();
  const Ran r = run_in(dir, "query r.sqlite " + runaway + " --timeout 1");
  EXPECT_LT(seconds_since(start), 5);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "r.sqlite")) << r.err;
  EXPECT_TRUE(has(r.err, "--timeout 1 s")) << r.err;
  EXPECT_EQ(read_file(dir / "r.sqlite"), bytes);
}

TEST_F(QueryInterrupt, ASignalStopsARunawayQueryAtOnce) {
  for (const std::string signal : {"INT", "TERM"}) {
    const auto start = std::chrono::steady_clock::now();
    // The query in the background, the signal a second later; the shell reports its status.
    const Ran r =
        run_shell(dir, "( '" + std::string(SANDPILE_BINARY) + "' query r.sqlite " + runaway +
                           " & p=$!; sleep 1; kill -" + signal + " $p; wait $p )");
    EXPECT_LT(seconds_since(start), 4) << signal;
    EXPECT_EQ(r.status, signal == "INT" ? 130 : 143) << signal << ": " << r.err;
    EXPECT_TRUE(has(r.err, "stopped by signal")) << r.err;
    EXPECT_EQ(read_file(dir / "r.sqlite"), bytes);
  }
}

}  // namespace
}  // namespace sandpile::cli::testing
