// The lack-of-fit F test; the header says why it replaces the χ² of per-point errors.
#include "analysis/lack_of_fit.hpp"

#include <cmath>
#include <stdexcept>

#include <gsl/gsl_cdf.h>

namespace sandpile::analysis {

LackOfFit lack_of_fit(std::span<const Group> groups) {
  if (groups.size() < 3) throw std::invalid_argument("lack_of_fit: needs three groups");
  std::vector<double> x, y;
  LackOfFit out;
  out.groups = groups.size();
  for (const auto& g : groups) {
    if (g.values.empty()) throw std::invalid_argument("lack_of_fit: a group without values");
    for (double v : g.values) x.push_back(g.x), y.push_back(v);
  }
  out.values = y.size();
  if (out.values <= out.groups) throw std::invalid_argument("lack_of_fit: no replicates");
  out.line = fit_line(x, y);
  for (const auto& g : groups) {
    double mean = 0;
    for (double v : g.values) mean += v / static_cast<double>(g.values.size());
    for (double v : g.values) out.pure_ss += (v - mean) * (v - mean);
    const double off = mean - out.line.predict(g.x);
    out.lack_ss += static_cast<double>(g.values.size()) * off * off;
  }
  out.df_lack = static_cast<double>(out.groups) - 2;
  out.df_pure = static_cast<double>(out.values - out.groups);
  out.pooled_sd = std::sqrt(out.pure_ss / out.df_pure);
  out.f_statistic = (out.lack_ss / out.df_lack) / (out.pure_ss / out.df_pure);
  out.p_value = gsl_cdf_fdist_Q(out.f_statistic, out.df_lack, out.df_pure);
  return out;
}

}  // namespace sandpile::analysis
