// Just enough JSON writing for the analysis reports: numbers (NaN and infinities become null,
// which JSON cannot otherwise express) and the store's escaped strings.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "sweep/store/json_string.hpp"

namespace sandpile::analysis::cli {

inline std::string json_number(double v) {
  return std::isfinite(v) ? fmt::format("{:.17g}", v) : std::string("null");
}
inline std::string json_number(std::int64_t v) {
  return fmt::format("{}", v);
}

using store::json_string;

}  // namespace sandpile::analysis::cli
