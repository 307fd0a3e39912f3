// TOML allows nan and inf; inside a swept value they used to reach the run-id hashing and come
// out as "JSON has no NaN or infinity" with no file, line or key. Now the study parser names
// all three before anything is expanded.
#include <gtest/gtest.h>

#include <string>

#include "engine/scene/scene_error.hpp"
#include "study_test_support.hpp"

namespace sandpile::sweep::testing {
namespace {

struct Case {
  std::string sweep;  // the [sweep] text
  std::string key;    // expected SceneError::key()
  std::string value;  // as the message quotes it
  std::string line;   // the text at the start of the line the error points at
};

int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  int line = 1;
  for (std::size_t k = 0; k < at; ++k) line += text[k] == '\n';
  return line;
}

TEST(NonFiniteValues, AreRefusedNamingFileLineAndKey) {
  const Case cases[] = {
      {"[sweep]\n\"grain.L_over_r\" = [4, nan]\n", "sweep.grain.L_over_r", "nan", "\"grain."},
      {"[sweep]\n\"drop.v_rest\" = [inf]\n", "sweep.drop.v_rest", "inf", "\"drop."},
      {"[sweep]\nmode = \"zip\"\n\"grain.L_over_r\" = [-inf]\n", "sweep.grain.L_over_r", "-inf",
       "\"grain."},
      {"[sweep]\nmode = \"list\"\n[[sweep.set]]\n\"grain.L_over_r\" = nan\n",
       "sweep.set[0].grain.L_over_r", "nan", "\"grain."},
  };
  for (const Case& c : cases) {
    const std::string text = inline_study("nonfinite", c.sweep);
    try {
      (void)load(text, "dir/nonfinite.toml");
      ADD_FAILURE() << "accepted: " << c.sweep;
    } catch (const SceneError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.key(), c.key) << what;
      EXPECT_EQ(e.line(), line_of(text, "\n" + c.line) + 1) << what;
      EXPECT_NE(what.find("dir/nonfinite.toml:"), std::string::npos) << what;
      EXPECT_NE(what.find("finite numbers; got " + c.value), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace sandpile::sweep::testing
