// Student-t intervals of a few seeds; the header says why.
#include "analysis/few_seeds.hpp"

#include <cmath>
#include <stdexcept>

#include <gsl/gsl_cdf.h>

namespace sandpile::analysis {

double t_quantile(double p, double dof) {
  if (!(dof > 0) || !(p > 0 && p < 1)) return std::nan("");
  return gsl_cdf_tdist_Pinv(p, dof);
}

double t_quantile95(double dof) {
  return t_quantile(0.975, dof);
}

double t_scaled_sigma(double standard_error, double dof) {
  return standard_error * t_quantile95(dof) / 1.959963984540054;
}

PairedDifference paired_difference(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size())
    throw std::invalid_argument("paired_difference: the two samples differ in length");
  if (a.size() < 2) throw std::invalid_argument("paired_difference: needs two pairs");
  const double n = static_cast<double>(a.size());
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i] - b[i];
  PairedDifference d;
  d.pairs = a.size();
  d.mean = sum / n;
  double ss = 0;
  for (std::size_t i = 0; i < a.size(); ++i) ss += (a[i] - b[i] - d.mean) * (a[i] - b[i] - d.mean);
  d.sd = std::sqrt(ss / (n - 1));
  d.error = d.sd / std::sqrt(n);
  d.dof = n - 1;
  const double t = t_quantile95(d.dof);
  d.ci95 = {d.mean - t * d.error, d.mean + t * d.error};
  return d;
}

Sample sample_of(std::span<const double> values) {
  if (values.size() < 2) throw std::invalid_argument("sample_of: needs two values");
  Sample s;
  s.n = values.size();
  const double n = static_cast<double>(s.n);
  for (double v : values) s.mean += v / n;
  double ss = 0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / (n - 1));
  s.error = s.sd / std::sqrt(n);
  const double t = t_quantile95(n - 1);
  s.ci95 = {s.mean - t * s.error, s.mean + t * s.error};
  const double spread = t * s.sd * std::sqrt(1 + 1 / n);
  s.prediction95 = {s.mean - spread, s.mean + spread};
  return s;
}

}  // namespace sandpile::analysis
