// The bootstraps: bit-identical for any number of threads, and a goodness-of-fit p-value that
// behaves (not systematically tiny on true power laws, small on an exponential).
#include "analysis/power_law_bootstrap.hpp"

#include <cmath>
#include <vector>

#include <gsl/gsl_randist.h>
#include <gtest/gtest.h>

#include "analysis/discrete_power_law.hpp"
#include "analysis/replicates.hpp"
#include "reference_data.hpp"

namespace sandpile::analysis {
namespace {

std::vector<std::int64_t> power_law_sample(double alpha, std::int64_t xmin, std::size_t n,
                                           std::uint64_t seed) {
  const DiscretePowerLaw law(alpha, xmin);
  Rng rng = make_rng(seed);
  std::vector<std::int64_t> data(n);
  law.sample(rng.get(), data);
  return data;
}

void expect_identical(const PowerLawBootstrap& a, const PowerLawBootstrap& b) {
  ASSERT_EQ(a.replicates.size(), b.replicates.size());
  for (std::size_t i = 0; i < a.replicates.size(); ++i) {
    EXPECT_EQ(a.replicates[i].ok, b.replicates[i].ok) << i;
    EXPECT_EQ(a.replicates[i].alpha, b.replicates[i].alpha) << i;
    EXPECT_EQ(a.replicates[i].xmin, b.replicates[i].xmin) << i;
    EXPECT_EQ(a.replicates[i].ks_distance, b.replicates[i].ks_distance) << i;
  }
  EXPECT_EQ(a.alpha_sd, b.alpha_sd);
  EXPECT_EQ(a.xmin_sd, b.xmin_sd);
}

TEST(PowerLawBootstrap, IdenticalWithOneAndTwoThreads) {
  const auto data = power_law_sample(2.3, 3, 2000, 8);
  const auto one = bootstrap_power_law(data, {}, {.replicates = 40, .seed = 5, .threads = 1});
  const auto two = bootstrap_power_law(data, {}, {.replicates = 40, .seed = 5, .threads = 2});
  expect_identical(one, two);
  EXPECT_EQ(one.failed, 0u);
  const auto other_seed =
      bootstrap_power_law(data, {}, {.replicates = 40, .seed = 6, .threads = 2});
  EXPECT_NE(other_seed.alpha_sd, one.alpha_sd);
}

TEST(PowerLawBootstrap, GoodnessOfFitIdenticalWithOneAndTwoThreads) {
  const auto data = power_law_sample(2.5, 1, 1500, 9);
  const auto fit = fit_power_law(data);
  ASSERT_TRUE(fit);
  const auto one =
      power_law_goodness_of_fit(data, *fit, {}, {.replicates = 30, .seed = 3, .threads = 1});
  const auto two =
      power_law_goodness_of_fit(data, *fit, {}, {.replicates = 30, .seed = 3, .threads = 2});
  EXPECT_EQ(one.ks_distances, two.ks_distances);
  EXPECT_EQ(one.p_value, two.p_value);
}

TEST(PowerLawBootstrap, SpreadOfAlphaAgreesWithTheFisherErrorAtFixedXmin) {
  const auto data = power_law_sample(2.2, 1, 4000, 21);
  const PowerLawOptions fixed{.fixed_xmin = 1};
  const auto fit = fit_power_law(data, fixed);
  ASSERT_TRUE(fit);
  const auto boot = bootstrap_power_law(data, fixed, {.replicates = 200, .seed = 1, .threads = 2});
  EXPECT_NEAR(boot.alpha_sd / fit->sigma, 1.0, 0.2);
  EXPECT_NEAR(boot.alpha_mean, fit->alpha, 3 * fit->sigma / std::sqrt(200.0) + 1e-3);
}

TEST(PowerLawBootstrap, WordsUncertaintiesAreThePublishedOnes) {
  // Published: xmin 7 ± 2, n_tail 2958 ± 987, alpha 1.95(2).
  const auto data = testing::reference_data("words.txt");
  const auto boot = bootstrap_power_law(data, {}, {.replicates = 100, .seed = 1, .threads = 2});
  EXPECT_NEAR(boot.xmin_sd, 2.0, 1.0);
  EXPECT_NEAR(boot.n_tail_sd, 987.0, 400.0);
  EXPECT_NEAR(boot.alpha_sd, 0.02, 0.01);
}

TEST(PowerLawBootstrap, GoodnessOfFitIsNotSystematicallyTinyOnTruePowerLaws) {
  double sum = 0;
  int tiny = 0;
  const int sets = 30;
  for (int i = 0; i < sets; ++i) {
    const double alpha = 2.0 + 0.05 * (i % 10);
    const auto data = power_law_sample(alpha, 1 + i % 3, 400, 100 + i);
    const auto fit = fit_power_law(data);
    ASSERT_TRUE(fit);
    const auto gof =
        power_law_goodness_of_fit(data, *fit, {}, {.replicates = 40, .seed = 7, .threads = 2});
    sum += gof.p_value;
    if (gof.p_value < 0.05) ++tiny;
  }
  EXPECT_GT(sum / sets, 0.2);  // uniform p would give 0.5
  EXPECT_LE(tiny, 6);          // ~1.5 expected
}

TEST(PowerLawBootstrap, GoodnessOfFitRejectsAnExponential) {
  // Tested at xmin = 1, where the whole exponential sample must be judged. With the xmin search
  // free, CSN's procedure may settle on a far tail of ~1 % of the points that a steep power law
  // fits (alpha ~ 7), and then does not reject; the likelihood ratio is the tool for that case.
  Rng rng = make_rng(4);
  std::vector<std::int64_t> data(2000);
  for (auto& x : data)
    x = 1 + static_cast<std::int64_t>(std::floor(gsl_ran_exponential(rng.get(), 20.0)));
  const PowerLawOptions from_one{.fixed_xmin = 1};
  const auto fit = fit_power_law(data, from_one);
  ASSERT_TRUE(fit);
  const auto gof =
      power_law_goodness_of_fit(data, *fit, from_one, {.replicates = 50, .seed = 7, .threads = 2});
  EXPECT_EQ(gof.replicates, 50u);
  EXPECT_LT(gof.p_value, 0.1);
}

TEST(PowerLawBootstrap, GoodnessOfFitAcceptsATruePowerLawAtFixedXmin) {
  const auto data = power_law_sample(2.5, 1, 2000, 44);
  const PowerLawOptions from_one{.fixed_xmin = 1};
  const auto fit = fit_power_law(data, from_one);
  ASSERT_TRUE(fit);
  const auto gof =
      power_law_goodness_of_fit(data, *fit, from_one, {.replicates = 50, .seed = 7, .threads = 2});
  EXPECT_GT(gof.p_value, 0.1);
}

}  // namespace
}  // namespace sandpile::analysis
