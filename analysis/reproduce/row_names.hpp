// The names of the summary rows that other parts of the report look up (known_reasons.hpp):
// written once here, so that a row renamed in its figure keeps what is known about it.
#pragma once

#include <string>
#include <string_view>

#include <fmt/format.h>

namespace sandpile::reproduce::row_name {

inline std::string composite_slope(int grains) {
  return fmt::format("Φ, composite grains L/r = 4, N = {}", grains);
}
inline std::string round_flattens(int small, int large) {
  return fmt::format("Φ, round grains with friction, N = {} and {}", small, large);
}
inline constexpr std::string_view shape_slope_both = "a in Φ = a·S + b, both branches";
inline constexpr std::string_view line_fits_both =
    "Φ = a·S + b describes the points, both branches";
inline constexpr std::string_view line_fits_lower =
    "Φ = a·S + b describes the points, lower branch";
inline constexpr std::string_view between_round_and_peak =
    "composite slopes between the round-grain slope and Φ(S_m)";
inline constexpr std::string_view mean_over_shapes = "mean slope over shapes";
inline constexpr std::string_view size_exponent =
    "avalanche-size exponent m, h(N_A) ~ N_A^m, maximum likelihood";
inline constexpr std::string_view size_exponent_log_log =
    "the same by least squares on the log-log histogram (the paper's method)";
inline constexpr std::string_view sizes_power_law = "a power law describes the sizes";

}  // namespace sandpile::reproduce::row_name
