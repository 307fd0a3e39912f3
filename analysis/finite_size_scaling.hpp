// Finite-size scaling of avalanche sizes: if P(s) = s^−τ·G(s/L^D) on systems of size L, the
// moments grow as ⟨s^q⟩ ∝ L^σ(q) with σ(q) = D(q + 1 − τ) for q above τ − 1, so the slope of
// σ against q is the cutoff exponent D and its intercept gives τ (the moment analysis of
// De Menech, Stella & Tebaldi, PRE 58, 1998), free of the bias a cutoff gives a fitted exponent
// on any one size. The collapse s^τ·P(s) against s/L^D draws the same hypothesis.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "analysis/log_binning.hpp"
#include "analysis/result.hpp"

namespace sandpile::analysis {

// The avalanches of one system size (sizes >= 1; zeros are no avalanche and are left out).
struct SizeSample {
  double system_size = 0;  // L, any unit: D is a ratio of logarithms
  std::vector<std::int64_t> values;
};

struct MomentScalingOptions {
  // Well above the crossover at q = τ − 1 (about ½ for avalanche exponents near 1.5), where the
  // corrections to scaling fall as s_c^−(q+1−τ): at q = 1 they still bias τ by a tenth on
  // cutoffs of a hundred grains.
  std::vector<double> q{1.5, 1.75, 2.0, 2.25, 2.5, 2.75, 3.0, 3.25, 3.5};
  std::size_t replicates = 400;  // bootstrap: avalanches resampled within each size
  std::uint64_t seed = 1;
};

struct MomentScaling {
  std::vector<double> q, sigma, sigma_error;         // σ(q) and its bootstrap sd
  double D = 0, D_error = 0;                         // slope of σ(q); error: bootstrap sd
  double tau = 0, tau_error = 0;                     // 1 − intercept/D
  std::vector<double> tau_replicates, D_replicates;  // per bootstrap replicate, in order
};

// Least squares of ln⟨s^q⟩ on ln L per q, then of σ on q. Error for fewer than three sizes, a
// size without two distinct values, or fewer than three q.
Result<MomentScaling> moment_scaling(std::span<const SizeSample> sizes,
                                     const MomentScalingOptions& options = {});

// The collapse coordinates of one size's log-binned histogram (empty bins left out):
// x = centre/L^D, y = centre^τ·density.
struct CollapsePoints {
  std::vector<double> x, y, y_error;
};
CollapsePoints collapse_points(std::span<const LogBin> bins, double system_size, double tau,
                               double D);

}  // namespace sandpile::analysis
