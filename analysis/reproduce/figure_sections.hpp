// One function per figure of the paper: each reads the runs of its studies from the database,
// runs the analyses as library calls, draws its figures and returns its rows of the summary
// table. A figure whose runs are not done yet returns a section that says so.
#pragma once

#include <string>
#include <vector>

#include "analysis/reproduce/report_parts.hpp"

namespace sandpile::reproduce {

// studies: the names of the figure's studies in the database, in registry order.
FigureSection reproduce_fig2(const ReproduceContext& ctx, const std::vector<std::string>& studies);
FigureSection reproduce_fig3(const ReproduceContext& ctx, const std::vector<std::string>& studies);
FigureSection reproduce_fig5_6(const ReproduceContext& ctx,
                               const std::vector<std::string>& studies);
FigureSection reproduce_fig7(const ReproduceContext& ctx, const std::vector<std::string>& studies);
FigureSection reproduce_fig8(const ReproduceContext& ctx, const std::vector<std::string>& studies);
FigureSection reproduce_fig10(const ReproduceContext& ctx);
FigureSection reproduce_fig11(const ReproduceContext& ctx, const std::vector<std::string>& studies);

// The post-transient share every series analysis leaves out at the start of a run.
inline constexpr double transient_fraction = 0.5;

}  // namespace sandpile::reproduce
