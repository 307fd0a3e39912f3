// `sandpile analyze geometry`: the shape value S against L/r with both branches (Fig. 10), and
// the density that keeps the grain mass of the paper's L/r = 4 grain (SPEC 8.4).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/cli/analyze_subcommands.hpp"
#include "analysis/plot.hpp"
#include "engine/state/grain_geometry.hpp"
#include "sweep/store/json_dump.hpp"

namespace sandpile::analysis::cli {
namespace {

struct GeometryOptions {
  bool json = false;
  std::string plot_prefix;
  double max_ratio = 40.0;
  double step = 0.25;
  double reference_ratio = 4.0;  // the paper's grains (section 2.4)
};

struct Row {
  double ratio, shape, r_min, r_max, density_ratio;
  ShapeBranch branch;
};

std::vector<Row> rows(const GeometryOptions& o) {
  std::vector<Row> out;
  auto add = [&](double a) {
    const auto radii = convex_cover_radii(a);
    out.push_back({a, shape_value(a), radii.r_min, radii.r_max,
                   density_for_constant_mass(1.0, o.reference_ratio, a), shape_branch(a)});
  };
  bool peak_added = false;
  for (long i = 0;; ++i) {
    const double a = min_shape_ratio + static_cast<double>(i) * o.step;
    if (a > o.max_ratio + 1e-12) break;
    if (!peak_added && a > shape_peak_ratio) add(shape_peak_ratio), peak_added = true;
    add(a);
  }
  if (!peak_added && o.max_ratio >= shape_peak_ratio) add(shape_peak_ratio);
  return out;
}

const char* name(ShapeBranch b) {
  return b == ShapeBranch::lower ? "lower" : "upper";
}

void run(const GeometryOptions& o, const AnalyzeIo& io) {
  if (!(o.step > 0) || !(o.max_ratio >= min_shape_ratio))
    fail(io, "geometry",
         {fmt::format("need --step > 0 and --max-ratio >= 2, got {} and {}", o.step, o.max_ratio)});
  const auto table = rows(o);
  if (o.json) {
    store::Json points = store::Json::array();
    for (const auto& r : table)
      points.push_back({{"ratio", r.ratio},
                        {"shape", r.shape},
                        {"branch", name(r.branch)},
                        {"r_min", r.r_min},
                        {"r_max", r.r_max},
                        {"density_ratio", r.density_ratio}});
    const store::Json report = {{"peak_ratio", shape_peak_ratio},
                                {"peak_shape", shape_peak_value()},
                                {"reference_ratio", o.reference_ratio},
                                {"points", points}};
    fmt::print(io.out, "{}\n", store::dump_json(report, 2));
  } else {
    fmt::print(io.out, "Shape value S = 1 − R_min/R_max against L/r (Eq. 14–16, Fig. 10)\n");
    fmt::print(io.out, "peak S_m = {:.6f} at L/r = {:.6f}; ρ/ρ0 keeps the mass of L/r = {}\n",
               shape_peak_value(), shape_peak_ratio, o.reference_ratio);
    fmt::print(io.out, "{:>10} {:>10} {:>7} {:>10} {:>10} {:>10}\n", "L/r", "S", "branch",
               "R_min/r", "R_max/r", "ρ/ρ0");
    for (const auto& r : table)
      fmt::print(io.out, "{:>10.4f} {:>10.6f} {:>7} {:>10.4f} {:>10.4f} {:>10.6f}\n", r.ratio,
                 r.shape, name(r.branch), r.r_min, r.r_max, r.density_ratio);
  }
  if (!o.plot_prefix.empty()) {
    PlotSpec spec;
    spec.title = "Shape value against L/r (Fig. 10)";
    spec.x_label = "L/r";
    spec.y_label = "S = 1 - R_min/R_max";
    spec.caption =
        "Eq. 14-16 of Buchholtz & Poeschel, Physica A 202 (1994); geometry only, no runs";
    LineSeries lower{"lower branch, L/r <= 9.657", {}, {}, {}, {}};
    LineSeries upper{"upper branch, L/r >= 9.657", {}, {}, {}, {}};
    for (const auto& r : table) {
      auto& s = r.ratio <= shape_peak_ratio ? lower : upper;
      s.x.push_back(r.ratio), s.y.push_back(r.shape);
      if (r.ratio == shape_peak_ratio) upper.x.push_back(r.ratio), upper.y.push_back(r.shape);
    }
    spec.lines = {lower, upper};
    spec.points.push_back(
        {fmt::format("S_m = {:.4f} at L/r = {:.3f}", shape_peak_value(), shape_peak_ratio),
         {shape_peak_ratio},
         {shape_peak_value()},
         {}});
    auto files = write_plot(spec, o.plot_prefix);
    if (!files) fail(io, "geometry", files.error());
    if (!o.json) fmt::print(io.out, "plot: {} and {}\n", files->png.string(), files->svg.string());
  }
}

}  // namespace

void register_geometry_command(CLI::App& analyze, AnalyzeIo io) {
  auto options = std::make_shared<GeometryOptions>();
  CLI::App* sub =
      analyze.add_subcommand("geometry", "Print the shape value S against L/r (Fig. 10)");
  sub->add_flag("--json", options->json, "Print the table as JSON");
  sub->add_option("--plot", options->plot_prefix, "Write PREFIX.png and PREFIX.svg with gnuplot");
  sub->add_option("--max-ratio", options->max_ratio, "Largest L/r in the table")
      ->capture_default_str();
  sub->add_option("--step", options->step, "Step in L/r")->capture_default_str();
  sub->add_option("--reference-ratio", options->reference_ratio,
                  "L/r whose grain mass the density column keeps")
      ->capture_default_str()
      ->check(CLI::Range(min_shape_ratio, 1e6));
  sub->callback([options, io] { run(*options, io); });
}

}  // namespace sandpile::analysis::cli
