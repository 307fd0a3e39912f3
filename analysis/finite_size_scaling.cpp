#include "analysis/finite_size_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "analysis/linear_fit.hpp"

namespace sandpile::analysis {
namespace {

// The distinct values of one size with their counts: a bootstrap resample is a multinomial
// draw of the counts, which costs the distinct values, not the avalanches.
struct Counts {
  std::vector<double> values;
  std::vector<unsigned> counts;
  unsigned total = 0;
};

Counts counts_of(std::span<const std::int64_t> data) {
  std::vector<std::int64_t> sorted(data.begin(), data.end());
  std::sort(sorted.begin(), sorted.end());
  Counts c;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (i == 0 || sorted[i] != sorted[i - 1]) {
      c.values.push_back(static_cast<double>(sorted[i]));
      c.counts.push_back(0);
    }
    ++c.counts.back();
  }
  c.total = static_cast<unsigned>(sorted.size());
  return c;
}

// ln⟨s^q⟩ per q; the largest value factored out so that s^q cannot overflow.
std::vector<double> log_moments(const Counts& c, std::span<const unsigned> counts,
                                std::span<const double> q) {
  double largest = 1;
  for (std::size_t j = 0; j < c.values.size(); ++j)
    if (counts[j] > 0) largest = std::max(largest, c.values[j]);
  std::vector<double> out;
  for (double p : q) {
    double sum = 0;
    for (std::size_t j = 0; j < c.values.size(); ++j)
      if (counts[j] > 0) sum += counts[j] * std::pow(c.values[j] / largest, p);
    out.push_back(std::log(sum / c.total) + p * std::log(largest));
  }
  return out;
}

struct Estimate {
  std::vector<double> sigma;
  double D = 0, tau = 0;
};

Estimate estimate(const std::vector<std::vector<double>>& log_moment_per_size,
                  std::span<const double> log_size, std::span<const double> q) {
  Estimate e;
  for (std::size_t k = 0; k < q.size(); ++k) {
    std::vector<double> y;
    for (const auto& m : log_moment_per_size) y.push_back(m[k]);
    e.sigma.push_back(fit_line(log_size, y).slope);
  }
  const LinearFit line = fit_line(q, e.sigma);
  e.D = line.slope;
  e.tau = 1 - line.intercept / line.slope;
  return e;
}

double sd_of(const std::vector<double>& v) {
  double mean = 0, ss = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  for (double x : v) ss += (x - mean) * (x - mean);
  return v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : NAN;
}

}  // namespace

Result<MomentScaling> moment_scaling(std::span<const SizeSample> sizes,
                                     const MomentScalingOptions& options) {
  if (sizes.size() < 3)
    return AnalysisError{
        fmt::format("moment analysis: {} system size(s), at least three needed", sizes.size())};
  if (options.q.size() < 3) return AnalysisError{"moment analysis: at least three moments needed"};
  std::vector<double> log_size;
  std::vector<Counts> counts;
  std::vector<std::vector<double>> moments;
  for (const auto& s : sizes) {
    bool distinct = false;
    for (auto v : s.values) {
      if (v < 1)
        return AnalysisError{fmt::format("moment analysis: size {} holds a value below 1", v)};
      distinct = distinct || v != s.values.front();
    }
    if (!distinct)
      return AnalysisError{fmt::format(
          "moment analysis: system size {} has fewer than two distinct values", s.system_size)};
    log_size.push_back(std::log(s.system_size));
    counts.push_back(counts_of(s.values));
    moments.push_back(log_moments(counts.back(), counts.back().counts, options.q));
  }
  const Estimate point = estimate(moments, log_size, options.q);
  MomentScaling out;
  out.q = options.q;
  out.sigma = point.sigma;
  out.D = point.D;
  out.tau = point.tau;

  std::unique_ptr<gsl_rng, decltype(&gsl_rng_free)> rng(gsl_rng_alloc(gsl_rng_mt19937),
                                                        &gsl_rng_free);
  gsl_rng_set(rng.get(), options.seed);
  std::vector<std::vector<double>> sigma_replicates(options.q.size());
  std::vector<unsigned> resample;
  std::vector<double> weights;
  for (std::size_t r = 0; r < options.replicates; ++r) {
    std::vector<std::vector<double>> m;
    for (const auto& c : counts) {
      weights.assign(c.counts.begin(), c.counts.end());
      resample.resize(c.values.size());
      gsl_ran_multinomial(rng.get(), c.values.size(), c.total, weights.data(), resample.data());
      m.push_back(log_moments(c, resample, options.q));
    }
    const Estimate e = estimate(m, log_size, options.q);
    out.tau_replicates.push_back(e.tau);
    out.D_replicates.push_back(e.D);
    for (std::size_t k = 0; k < options.q.size(); ++k) sigma_replicates[k].push_back(e.sigma[k]);
  }
  if (options.replicates >= 2) {
    out.tau_error = sd_of(out.tau_replicates);
    out.D_error = sd_of(out.D_replicates);
    for (const auto& s : sigma_replicates) out.sigma_error.push_back(sd_of(s));
  } else {
    out.tau_error = out.D_error = NAN;
    out.sigma_error.assign(options.q.size(), NAN);
  }
  return out;
}

CollapsePoints collapse_points(std::span<const LogBin> bins, double system_size, double tau,
                               double D) {
  CollapsePoints out;
  const double scale = std::pow(system_size, D);
  for (const auto& b : bins) {
    if (b.count == 0) continue;
    const double weight = std::pow(b.centre, tau);
    out.x.push_back(b.centre / scale);
    out.y.push_back(weight * b.density);
    out.y_error.push_back(weight * b.density_error);
  }
  return out;
}

}  // namespace sandpile::analysis
