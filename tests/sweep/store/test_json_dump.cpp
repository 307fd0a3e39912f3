// The one JSON writer of the outputs: what a reader of query, status, run/merge --json and the
// analyses depends on (numbers that read back, null for what JSON cannot say, escaped text).
#include "sweep/store/json_dump.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace sandpile::store {
namespace {

TEST(JsonDump, NonFiniteNumbersAreNull) {
  const double inf = std::numeric_limits<double>::infinity();
  const Json j = {{"nan", std::nan("")}, {"inf", inf}, {"minus_inf", -inf}};
  EXPECT_EQ(dump_json(j), R"({"nan":null,"inf":null,"minus_inf":null})");
}

TEST(JsonDump, NumbersReadBackToTheSameDouble) {
  for (const double x : {0.1, 1.0 / 3.0, 2.0 / 3.0 * 1e-300, 5e-324, 1.7976931348623157e308,
                         -29.499999999999996, 1e21, 123456789012345678.0}) {
    const std::string text = dump_json(Json(x));
    EXPECT_EQ(Json::parse(text).get<double>(), x) << text;
  }
  EXPECT_EQ(dump_json(Json(0.1)), "0.1");  // the shortest text, not 0.10000000000000001
  EXPECT_EQ(dump_json(Json(std::int64_t{-9007199254740993})), "-9007199254740993");
}

TEST(JsonDump, TextIsEscapedAndReadsBackUnchanged) {
  const std::string name = "a \"quoted\" \\ back\nslash\tτ é \x01";
  const std::string text = dump_json({{"study", name}});
  EXPECT_EQ(text, "{\"study\":\"a \\\"quoted\\\" \\\\ back\\nslash\\tτ é \\u0001\"}");
  EXPECT_EQ(Json::parse(text)["study"].get<std::string>(), name);
}

TEST(JsonDump, BytesThatAreNotUtf8BecomeTheReplacementCharacter) {
  const std::string text = dump_json(Json("store-\xff.sqlite"));
  EXPECT_EQ(text, "\"store-\xEF\xBF\xBD.sqlite\"");
}

TEST(JsonDump, KeysKeepTheOrderTheyWereAddedIn) {
  Json j = {{"zeta", 1}, {"alpha", 2}};
  j["middle"] = 3;
  EXPECT_EQ(dump_json(j), R"({"zeta":1,"alpha":2,"middle":3})");
  EXPECT_EQ(dump_json(j, 2), "{\n  \"zeta\": 1,\n  \"alpha\": 2,\n  \"middle\": 3\n}");
}

}  // namespace
}  // namespace sandpile::store
