// The finite-size follow-up (issue #34, item 3) on a synthetic store of its study file's runs:
// avalanches drawn from N_A^−1.5·e^(−N_A/P^1.2) on four platform lengths give back τ and D, the
// section says what it cannot decide with too few lengths, and nothing but how to run it
// without a store.
#include "analysis/reproduce/why_exponent.hpp"

#include <cmath>
#include <fstream>
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "../db_cli.hpp"
#include "../temp_dir.hpp"
#include "analysis/power_law_cutoff.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::reproduce {
namespace {

const std::filesystem::path exponent_paper_dir = SANDPILE_SOURCE_DIR "/studies/paper";

const FollowUpStudy& exponent_study() {
  for (const auto& s : follow_up_studies())
    if (s.id == FollowUpId::exponent_size) return s;
  throw std::logic_error("no exponent_size follow-up");
}

struct ExponentFixture {
  analysis::testing::TempDir dir;
  std::filesystem::path studies = dir.path() / "paper";
  std::filesystem::path why = studies / "why";
  explicit ExponentFixture(const std::string& lengths) {
    std::filesystem::create_directories(studies / "scenes");
    std::filesystem::create_directories(why);
    std::filesystem::copy_file(exponent_paper_dir / "scenes/finite_platform.toml",
                               studies / "scenes/finite_platform.toml");
    std::ofstream(why / "platform_sizes.toml") << fmt::format(R"([study]
name = "why-platform-sizes"
base = "../scenes/finite_platform.toml"
[drop]
grains = 100
[sweep]
seeds = {{ count = 1, base = 1 }}
"platform.length" = [{}]
)",
                                                              lengths);
  }
  // Every planned run, 6000 drops: a full heap from the start, and avalanche sizes with the
  // cutoff P^D (P in mm) in the second half.
  void store() {
    const auto plan = sweep::load_study((why / "platform_sizes.toml").string());
    std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                          &gsl_rng_free);
    gsl_rng_set(rng.get(), 9);
    std::vector<analysis::testing::Synthetic> runs;
    for (const auto& p : plan.runs) {
      analysis::testing::Synthetic r{p.spec(), {}};
      const double mm = *r.spec.platform_length_m * 1e3;
      for (int k = 1; k <= 6000; ++k) {
        DropRecord d;
        d.drop = k;
        d.settled = 1;
        d.grains_in_heap = 100 + k % 3;
        d.avalanche_size =
            k % 4 == 0 ? 0
                       : analysis::sample_power_law_cutoff(rng.get(), 1.5, std::pow(mm, -1.2), 1);
        r.drops.push_back(d);
      }
      runs.push_back(std::move(r));
    }
    analysis::testing::build_store(why / "platform_sizes.sqlite", plan.name, runs);
  }
};

// "τ = 1.512 ± 0.034" → {1.512, 0.034}.
std::pair<double, double> value_after(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  EXPECT_NE(at, std::string::npos) << label << " in " << text;
  if (at == std::string::npos) return {NAN, NAN};
  double v = NAN, e = NAN;
  std::sscanf(text.c_str() + at + label.size(), "%lf ± %lf", &v, &e);
  return {v, e};
}

TEST(WhyExponent, FourLengthsGiveBackTauAndD) {
  ExponentFixture f("0.05, 0.1, 0.2, 0.4");
  f.store();
  const FollowUpSection s =
      reproduce_why_exponent({Variant::medium, f.studies, f.why}, exponent_study());
  EXPECT_TRUE(s.complete);
  EXPECT_EQ(s.done, 4u);
  const auto [tau, tau_error] = value_after(s.body, "τ = ");
  const auto [D, D_error] = value_after(s.body, ", D = ");
  EXPECT_NEAR(tau, 1.5, 3 * tau_error) << s.body;
  EXPECT_NEAR(D, 1.2, 3 * D_error) << s.body;
  EXPECT_LT(D_error, 0.25);
  EXPECT_NE(s.body.find("| 400 | 1 of 1 | 3000 | 2250 |"), std::string::npos) << s.body;
  EXPECT_NE(s.body.find("| 820 (the paper) |"), std::string::npos) << s.body;
  // No length is short of tail avalanches or still filling: the judgement is made.
  EXPECT_EQ(s.body.find("Undetermined while"), std::string::npos) << s.body;
  EXPECT_NE(s.reason.find("finite-size scaling over 4 platform lengths"), std::string::npos)
      << s.reason;
}

TEST(WhyExponent, TwoLengthsCannotDecide) {
  ExponentFixture f("0.05, 0.1");
  f.store();
  const FollowUpSection s =
      reproduce_why_exponent({Variant::medium, f.studies, f.why}, exponent_study());
  EXPECT_NE(s.body.find("Moment analysis across lengths: undetermined (moment analysis: 2 system "
                        "size(s), at least three needed)"),
            std::string::npos)
      << s.body;
  EXPECT_EQ(s.body.find("τ = "), std::string::npos);
}

TEST(WhyExponent, WithoutAStoreItSaysOnlyHowToRunIt) {
  ExponentFixture f("0.05");
  const FollowUpSection s =
      reproduce_why_exponent({Variant::medium, f.studies, f.why}, exponent_study());
  EXPECT_TRUE(s.not_run);
  EXPECT_EQ(s.body.rfind("Not yet run: `studies/paper/why/platform_sizes.toml`, `build/sandpile "
                         "run studies/paper/why/platform_sizes.toml --db "
                         "studies/paper/why/platform_sizes.sqlite`.\n",
                         0),
            0u)
      << s.body;
  EXPECT_NE(s.body.find("studies/paper/why/platform_480.toml --db "
                        "studies/paper/why/platform_sizes.sqlite"),
            std::string::npos);
}

}  // namespace
}  // namespace sandpile::reproduce
