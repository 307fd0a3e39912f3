// ln ζ(s, q) and its s-derivatives against 20-digit references and against GSL's gsl_sf_hzeta.
#include "analysis/hurwitz_zeta.hpp"

#include <algorithm>
#include <cmath>

#include <gsl/gsl_sf_zeta.h>
#include <gtest/gtest.h>

namespace sandpile::analysis {
namespace {

struct Reference {
  double s, q, value, d1, d2;
};

// ln ζ, ζ'/ζ and ζ''/ζ − (ζ'/ζ)², computed with mpmath 1.3.0 at 40 digits
// (mpmath.zeta(s, q, derivative)), rounded to 20; stable against 90 digits. For s = 60,
// q = 1000 mpmath's zeta loses digits (its 40- and 90-digit results differ at 1e−12), so that
// row is from direct summation of 8000 terms at 60 digits.
constexpr Reference references[] = {
    {1.05, 1.0, 3.0243607549306148384, -19.432034241284625928, 399.81751421081513406},
    {1.5, 1.0, 0.96025990273078522814, -1.5052353557882679194, 3.8549629156760383347},
    {2.0, 1.0, 0.49770030247074534747, -0.5699609930945328064, 0.8844818339635238852},
    {2.5, 7.0, -3.2168339625470995969, -2.5423662048488655158, 0.44251755858440795003},
    {3.5, 12.0, -7.0249039562713235692, -2.8442263469316637103, 0.15937742566158832176},
    {1.95, 7.0, -1.7287329067402612212, -2.9272678036345325112, 1.1060937203942071599},
    {2.37, 12.0, -3.6618463662666659623, -3.1734480355271314231, 0.53216775123537858238},
    {6.0, 100.0, -24.610352379838327388, -4.8002039319220664548, 0.039991585720958170236},
    {20.0, 3.0, -21.969042136243728877, -1.0995409874940211169, 0.00027075192789352653389},
    {60.0, 1000.0, -411.60573916860049664, -6.9242092694328150327, 0.00028719037170137319811},
    {2.0, 1e6, -13.815510057964232437, -14.815510057964274104, 0.99999999999991666658},
};

TEST(HurwitzZeta, MatchesHighPrecisionReferences) {
  for (const auto& r : references) {
    const LogZeta z = log_hurwitz_zeta_derivatives(r.s, r.q);
    EXPECT_NEAR(z.value, r.value, 1e-14 * std::max(1.0, std::abs(r.value))) << r.s << "," << r.q;
    EXPECT_NEAR(z.d1, r.d1, 1e-13 * std::max(1.0, std::abs(r.d1))) << r.s << "," << r.q;
    EXPECT_NEAR(z.d2, r.d2, 1e-12 * std::abs(r.d2)) << r.s << "," << r.q;
    EXPECT_DOUBLE_EQ(log_hurwitz_zeta(r.s, r.q), z.value);
  }
}

TEST(HurwitzZeta, AgreesWithGslWhereGslDoesNotUnderflow) {
  for (double s : {1.01, 1.3, 1.8, 2.2, 3.0, 4.5, 9.0, 30.0})
    for (double q : {1.0, 2.0, 5.0, 13.0, 77.0, 1000.0, 123456.0}) {
      if (s * std::log(q) > 600) continue;
      const double gsl = std::log(gsl_sf_hzeta(s, q));
      EXPECT_NEAR(log_hurwitz_zeta(s, q), gsl, 2e-14 * std::max(1.0, std::abs(gsl)))
          << "s = " << s << ", q = " << q;
    }
}

TEST(HurwitzZeta, StaysFiniteWhereGslWouldUnderflow) {
  // ζ(300, 50) ≈ 50^−300 < 1e−500: only the log is representable.
  double scaled = 0;  // ζ(300, 50)·50^300 by direct summation; terms fall off like e^{−6k}
  for (int k = 0; k < 100; ++k) scaled += std::pow(50.0 / (50.0 + k), 300.0);
  EXPECT_NEAR(log_hurwitz_zeta(300.0, 50.0), -300.0 * std::log(50.0) + std::log(scaled), 1e-12);
}

TEST(HurwitzZeta, RejectsArgumentsOutsideTheSeries) {
  EXPECT_THROW(log_hurwitz_zeta(1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(log_hurwitz_zeta(2.0, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace sandpile::analysis
