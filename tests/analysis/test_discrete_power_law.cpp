// The sampler draws exactly from the discrete power law: each draw equals a brute-force inverse
// CDF of the same uniform deviate, and sample frequencies follow the point masses.
#include "analysis/discrete_power_law.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include "analysis/replicates.hpp"

namespace sandpile::analysis {
namespace {

// The smallest x with P(X <= x) >= 1 − u, by summing point masses from xmin.
std::int64_t brute_force_inverse(const DiscretePowerLaw& law, double u, std::int64_t limit) {
  double cdf = 0;
  for (std::int64_t x = law.xmin(); x < limit; ++x) {
    cdf += std::exp(law.log_pmf(x));
    if (1.0 - cdf < u) return x;
  }
  return limit;
}

TEST(DiscretePowerLaw, PointMassesSumToOne) {
  const DiscretePowerLaw law(2.5, 3);
  double sum = 0;
  for (std::int64_t x = 3; x < 100000; ++x) sum += std::exp(law.log_pmf(x));
  EXPECT_NEAR(sum + std::exp(law.log_ccdf(100000)), 1.0, 1e-13);
  EXPECT_NEAR(law.cdf(99999), sum, 1e-13);
  EXPECT_EQ(law.log_ccdf(3), 0.0);
  EXPECT_TRUE(std::isinf(law.log_pmf(2)));
}

TEST(DiscretePowerLaw, EachDrawIsTheExactInverseCdfOfItsUniform) {
  for (auto [alpha, xmin] : {std::pair{2.5, std::int64_t{1}}, std::pair{1.8, std::int64_t{6}},
                             std::pair{3.2, std::int64_t{40}}}) {
    const DiscretePowerLaw law(alpha, xmin);
    Rng a = make_rng(99), b = make_rng(99);
    for (int i = 0; i < 300; ++i) {
      const std::int64_t x = law.sample(a.get());
      const double u = uniform_open53(b.get());  // the deviate the sampler used
      // Brute force is exact only while the summed CDF is accurate; beyond 10^5 skip it.
      const std::int64_t expected = brute_force_inverse(law, u, 100000);
      if (expected < 100000) {
        EXPECT_EQ(x, expected) << "alpha " << alpha << " u " << u;
      }
    }
  }
}

TEST(DiscretePowerLaw, TabulatedSamplerGivesTheSameDraws) {
  for (auto [alpha, xmin] : {std::pair{1.5, std::int64_t{1}}, std::pair{2.5, std::int64_t{7}}}) {
    const DiscretePowerLaw law(alpha, xmin);
    const TabulatedPowerLawSampler tabulated(law, 500);  // small table: both paths are taken
    Rng a = make_rng(8), b = make_rng(8);
    std::vector<std::int64_t> x(20000), y(20000);
    law.sample(a.get(), x);
    tabulated.sample(b.get(), y);
    EXPECT_EQ(x, y) << "alpha " << alpha;
    EXPECT_GT(*std::max_element(x.begin(), x.end()), xmin + 500) << "the search path ran";
  }
}

TEST(DiscretePowerLaw, FrequenciesFollowThePointMasses) {
  const DiscretePowerLaw law(2.2, 2);
  Rng rng = make_rng(5);
  const int n = 100000;
  std::vector<int> counts(12, 0);  // x = 2..12, and a last cell for x > 12
  for (int i = 0; i < n; ++i) {
    const auto x = law.sample(rng.get());
    ++counts[std::min<std::int64_t>(x, 13) - 2];
  }
  double chi2 = 0;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const double p = k + 1 < counts.size() ? std::exp(law.log_pmf(static_cast<std::int64_t>(k) + 2))
                                           : std::exp(law.log_ccdf(13));
    const double expected = n * p;
    chi2 += (counts[k] - expected) * (counts[k] - expected) / expected;
  }
  // 11 degrees of freedom; fails by chance with probability 1e-4.
  EXPECT_LT(chi2, gsl_cdf_chisq_Qinv(1e-4, 11.0));
}

TEST(DiscretePowerLaw, SameSeedSameDraws) {
  const DiscretePowerLaw law(2.0, 1);
  Rng a = make_rng(1234), b = make_rng(1234);
  std::vector<std::int64_t> x(1000), y(1000);
  law.sample(a.get(), x);
  law.sample(b.get(), y);
  EXPECT_EQ(x, y);
}

TEST(DiscretePowerLaw, RejectsExponentsWithoutANormalisation) {
  EXPECT_THROW(DiscretePowerLaw(1.0, 1), std::invalid_argument);
  EXPECT_THROW(DiscretePowerLaw(2.0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile::analysis
