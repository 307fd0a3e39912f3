// The discrete power-law fit reproduces Clauset, Shalizi & Newman's published results on their
// reference data, and recovers known exponents from samples with honest standard errors.
#include "analysis/power_law_fit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/discrete_power_law.hpp"
#include "analysis/hurwitz_zeta.hpp"
#include "analysis/replicates.hpp"
#include "reference_data.hpp"

namespace sandpile::analysis {
namespace {

using testing::reference_data;

// Published (CSN Table 6.1, and the README next to the data): words xmin 7, alpha 1.95(2),
// n_tail 2958; terrorism xmin 12, alpha 2.4(2), n_tail 547.
TEST(PowerLawFit, WordsReproducesThePublishedFit) {
  const auto fit = fit_power_law(reference_data("words.txt"));
  ASSERT_TRUE(fit) << fit.error().message;
  EXPECT_EQ(fit->xmin, 7);
  EXPECT_NEAR(fit->alpha, 1.95, 0.005);  // to the published digits
  EXPECT_EQ(fit->n_tail, 2958);
  EXPECT_EQ(fit->n, 18855);
  EXPECT_NEAR(fit->sigma, 0.02, 0.005);  // published uncertainty 0.02
}

TEST(PowerLawFit, TerrorismReproducesThePublishedFit) {
  const auto fit = fit_power_law(reference_data("terrorism.txt"));
  ASSERT_TRUE(fit) << fit.error().message;
  EXPECT_EQ(fit->xmin, 12);
  EXPECT_NEAR(fit->alpha, 2.4, 0.05);  // to the published digits
  EXPECT_EQ(fit->n_tail, 547);
}

TEST(PowerLawFit, MaximumIsWhereTheScoreVanishes) {
  const auto counts = count_values(reference_data("words.txt"));
  ASSERT_TRUE(counts);
  const auto fit = fit_power_law_at(*counts, 7);
  ASSERT_TRUE(fit);
  // d/dα of −n ln ζ(α, xmin) − α Σ ln x is −n·∂ln ζ − Σ ln x; zero at the MLE.
  const auto first = static_cast<std::size_t>(
      std::lower_bound(counts->values.begin(), counts->values.end(), 7) - counts->values.begin());
  const double score =
      -static_cast<double>(fit->n_tail) * log_hurwitz_zeta_derivatives(fit->alpha, 7).d1 -
      counts->tail_log_sum[first];
  EXPECT_NEAR(score / static_cast<double>(fit->n_tail), 0.0, 1e-12);
}

TEST(PowerLawFit, KsDistanceIsTheSupremumOverAllIntegers) {
  // Two values, 1 and 3: the model CDF at 2, between the data values, must be checked too.
  const std::vector<std::int64_t> data{1, 1, 1, 3};
  const auto fit = fit_power_law(data, {.fixed_xmin = 1});
  ASSERT_TRUE(fit);
  const DiscretePowerLaw law(fit->alpha, 1);
  double sup = 0;
  for (std::int64_t x = 1; x < 100000; ++x) {
    const double empirical = x < 3 ? 0.75 : 1.0;
    sup = std::max(sup, std::abs(empirical - law.cdf(x)));
  }
  EXPECT_NEAR(fit->ks_distance, sup, 1e-12);
}

// Samples of a known law: at the true xmin, |alpha − true| <= 2 sigma should hold in ~95 % of
// repetitions; with the xmin search it should still hold in at least 90 %.
struct Recovery {
  int inside = 0, total = 0;
};

Recovery recovery(bool search_xmin) {
  Recovery r;
  int replicate = 0;
  for (double alpha : {1.7, 2.3, 3.0})
    for (std::int64_t xmin : {1, 5, 25}) {
      const DiscretePowerLaw law(alpha, xmin);
      for (int rep = 0; rep < 25; ++rep, ++replicate) {
        Rng rng = make_rng(replicate_seed(2024, ReplicateStream::test, replicate));
        std::vector<std::int64_t> data(1000);
        law.sample(rng.get(), data);
        // A body below xmin that is not a power law, so the search has something to reject.
        for (std::int64_t i = 0; i < (xmin - 1) * 20; ++i)
          data.push_back(1 + static_cast<std::int64_t>(gsl_rng_uniform_int(rng.get(), xmin - 1)));
        PowerLawOptions options;
        if (!search_xmin) options.fixed_xmin = xmin;
        const auto fit = fit_power_law(data, options);
        EXPECT_TRUE(fit);
        if (!fit) continue;
        ++r.total;
        if (std::abs(fit->alpha - alpha) <= 2 * fit->sigma) ++r.inside;
      }
    }
  return r;
}

TEST(PowerLawFit, RecoversKnownExponentsWithinTwoSigmaAtTheTrueXmin) {
  const Recovery r = recovery(false);
  EXPECT_GE(r.inside, 0.9 * r.total) << r.inside << " of " << r.total;
}

TEST(PowerLawFit, RecoversKnownExponentsWithinTwoSigmaWithTheXminSearch) {
  const Recovery r = recovery(true);
  EXPECT_GE(r.inside, 0.9 * r.total) << r.inside << " of " << r.total;
}

TEST(PowerLawFit, XminSearchFindsTheStartOfThePowerLaw) {
  // Below 20 a flat body, from 20 on a power law: the chosen xmin must not be in the body.
  const DiscretePowerLaw law(2.5, 20);
  Rng rng = make_rng(17);
  std::vector<std::int64_t> data(5000);
  law.sample(rng.get(), data);
  for (int i = 0; i < 5000; ++i)
    data.push_back(1 + static_cast<std::int64_t>(gsl_rng_uniform_int(rng.get(), 19)));
  const auto fit = fit_power_law(data);
  ASSERT_TRUE(fit);
  EXPECT_GE(fit->xmin, 20);
  EXPECT_LE(fit->xmin, 40);
  EXPECT_NEAR(fit->alpha, 2.5, 3 * fit->sigma);
}

TEST(PowerLawFit, ZerosCountInNButNotInTheTail) {
  std::vector<std::int64_t> data = reference_data("terrorism.txt");
  const auto without = fit_power_law(data);
  data.insert(data.end(), 500, 0);
  const auto with = fit_power_law(data);
  ASSERT_TRUE(without && with);
  EXPECT_EQ(with->n, without->n + 500);
  EXPECT_EQ(with->xmin, without->xmin);
  EXPECT_DOUBLE_EQ(with->alpha, without->alpha);
}

TEST(PowerLawFit, ErrorsNameWhatIsWrong) {
  const std::vector<std::int64_t> negative{3, -1, 4};
  const auto a = fit_power_law(negative);
  ASSERT_FALSE(a);
  EXPECT_NE(a.error().message.find("position 2"), std::string::npos) << a.error().message;
  const std::vector<std::int64_t> single{5, 5, 5, 0};
  const auto b = fit_power_law(single);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("distinct"), std::string::npos) << b.error().message;
  const std::vector<std::int64_t> few{1, 2, 3};
  EXPECT_FALSE(fit_power_law(few, {.fixed_xmin = 3}));
}

}  // namespace
}  // namespace sandpile::analysis
