// The figure table. Shared runs are not listed twice: Fig. 2 is the first seed of Fig. 3, Fig. 5/6
// the first seed of Fig. 7, and Fig. 8 the same runs as Fig. 7; the run ids make them one run.
#include "analysis/reproduce/figure_registry.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace sandpile::reproduce {

std::string_view variant_name(Variant variant) {
  switch (variant) {
    case Variant::full:
      return "full";
    case Variant::medium:
      return "medium";
    case Variant::quick:
      return "quick";
    case Variant::ci:
      return "ci";
  }
  return "full";
}

const std::vector<FigureEntry>& figures() {
  static const std::vector<FigureEntry> table{
      {FigureId::fig2, "fig2", "snapshots of piles", {"fig2_snapshots.toml"}},
      {FigureId::fig3, "fig3", "slope against the number of grains", {"fig3_slope_vs_n.toml"}},
      {FigureId::fig5_6,
       "fig5-6",
       "mass on a finite platform, slope and mass changes",
       {"fig5_6_mass.toml"}},
      {FigureId::fig7, "fig7", "avalanche-size distribution", {"fig7_avalanche_sizes.toml"}},
      {FigureId::fig8, "fig8", "waiting times between avalanches", {"fig8_waiting_times.toml"}},
      {FigureId::fig10, "fig10", "shape value against L/r", {}},
      {FigureId::fig11,
       "fig11",
       "slope against the shape value",
       {"fig11_shape.toml", "fig11_round.toml"}},
  };
  return table;
}

const FigureEntry& figure(FigureId id) {
  for (const auto& f : figures())
    if (f.id == id) return f;
  throw std::invalid_argument("reproduce: no such figure");
}

PileSizes pile_sizes(Variant variant) {
  switch (variant) {
    case Variant::full:
      return {300, 1100, 400, 1800};
    case Variant::medium:
      return {300, 1100, 200, 400};
    case Variant::quick:
      return {15, 40, 40, 100};
    case Variant::ci:
      return {8, 16, 15, 30};
  }
  return {300, 1100, 400, 1800};
}

std::vector<int> phi_of_n_sizes(int grains) {
  std::vector<int> sizes;
  for (int n :
       {50, 100, 150, 200, 300, 400, 500, 600, 700, 800, 900, 1000, 1100, 1200, 1400, 1600, 1800})
    if (n <= grains) sizes.push_back(n);
  if (sizes.size() >= 3) return sizes;
  sizes.clear();
  for (int k = 1; k <= 5; ++k) sizes.push_back(std::max(2, grains * k / 5));
  return sizes;
}

analysis::Result<std::vector<FigureId>> parse_figure_list(std::string_view list) {
  std::vector<FigureId> chosen;
  while (!list.empty()) {
    const auto comma = list.find(',');
    const std::string_view key = list.substr(0, comma);
    list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
    if (key.empty()) continue;
    const auto& table = figures();
    const auto it = std::find_if(table.begin(), table.end(),
                                 [&](const FigureEntry& f) { return f.key == key; });
    if (it == table.end()) {
      std::vector<std::string_view> keys;
      for (const auto& f : table) keys.push_back(f.key);
      return analysis::AnalysisError{
          fmt::format("--only: no figure '{}'; the figures are {}", key, fmt::join(keys, ", "))};
    }
    if (std::find(chosen.begin(), chosen.end(), it->id) == chosen.end()) chosen.push_back(it->id);
  }
  std::vector<FigureId> ordered;
  for (const auto& f : figures())
    if (chosen.empty() || std::find(chosen.begin(), chosen.end(), f.id) != chosen.end())
      ordered.push_back(f.id);
  return ordered;
}

std::filesystem::path study_path(const std::filesystem::path& studies_dir, Variant variant,
                                 std::string_view file) {
  switch (variant) {
    case Variant::full:
      return studies_dir / file;
    case Variant::medium:
      return studies_dir / "medium" / file;
    case Variant::quick:
      return studies_dir / "quick" / file;
    case Variant::ci:
      return studies_dir / "ci" / file;
  }
  return studies_dir / file;
}

}  // namespace sandpile::reproduce
