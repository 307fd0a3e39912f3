// Which study files reproduce which figure of the paper, in each of the four variants (the
// paper's sizes, the medium one sized to decide, the quick one, the CI one), and the pile sizes the
// Fig. 2/3 rows compare. One table, so `sandpile reproduce --only`, the report and the tests agree
// on what a figure is.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/result.hpp"

namespace sandpile::reproduce {

enum class Variant { full, medium, quick, ci };
std::string_view variant_name(Variant variant);  // "full", "medium", "quick", "ci"

enum class FigureId { fig2, fig3, fig5_6, fig7, fig8, fig10, fig11 };

struct FigureEntry {
  FigureId id;
  std::string_view key;    // what --only takes, e.g. "fig5-6"
  std::string_view title;  // the paper's subject of the figure
  // Study files, relative to the variant's directory; empty: the figure needs no runs (Fig. 10
  // is geometry alone).
  std::vector<std::string_view> study_files;
};

// In the paper's order.
const std::vector<FigureEntry>& figures();
const FigureEntry& figure(FigureId id);

// The N pairs of Fig. 2 and 3: the paper's 300/1100 composite and 400/1800 round grains, and
// their stand-ins in the smaller variants. The study files say the same (a test checks it): the
// large N is the runs' drop.grains, both are snapshot drops.
struct PileSizes {
  int composite_small, composite_large, round_small, round_large;
};
PileSizes pile_sizes(Variant variant);

// The pile sizes at which Fig. 3b shows Φ(N) for runs of `grains` drops: the paper's range from
// 50 to 1800 grains, up to the run's size (50 … 1100 for the medium variant's composite piles);
// runs smaller than 150 grains get five even steps instead.
std::vector<int> phi_of_n_sizes(int grains);

// "fig3,fig11" → those figures in the paper's order; an unknown key is an error naming the
// known ones. An empty list means every figure.
analysis::Result<std::vector<FigureId>> parse_figure_list(std::string_view list);

// studies_dir/<variant dir>/file: the full variant's files are in studies_dir itself, the others
// in medium/, quick/ and ci/.
std::filesystem::path study_path(const std::filesystem::path& studies_dir, Variant variant,
                                 std::string_view file);

}  // namespace sandpile::reproduce
