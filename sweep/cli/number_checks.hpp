// Range checks for numeric options whose error says the bound the user can act on: CLI11's
// PositiveNumber and NonNegativeNumber print DBL_MAX in 300 digits as the upper end. The
// analyses' options use them too.
#pragma once

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <system_error>

namespace sandpile::cli {

// [drop] grains of a scene file (engine/scene/scene_file.cpp): --grains holds to it too.
inline constexpr std::int64_t max_drop_grains = 100'000'000;

// The whole text as a decimal integer; nullopt for anything else, and for a value beyond
// int64 (strtoll would clamp 99999999999999999999 to 9223372036854775807 and go on).
inline std::optional<std::int64_t> parse_integer(const std::string& text) {
  std::int64_t value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

// An integer in [lo, hi]: "--grains: an integer from 1 to 100000000, got 200000000".
inline CLI::Validator integer_in_range(std::int64_t lo, std::int64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const auto value = parse_integer(text);
        if (!value || *value < lo || *value > hi)
          return fmt::format("an integer from {} to {}, got {}", lo, hi, text);
        return {};
      },
      fmt::format("INT in [{} - {}]", lo, hi));
}

// An integer ≥ lo: "--grains: an integer ≥ 1, got -3".
inline CLI::Validator integer_at_least(std::int64_t lo) {
  return CLI::Validator(
      [lo](std::string& text) -> std::string {
        const auto value = parse_integer(text);
        if (!value || *value < lo) return fmt::format("an integer ≥ {}, got {}", lo, text);
        return {};
      },
      fmt::format("INT>={}", lo));
}

// A finite number > 0.
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value <= 0)
          return fmt::format("a number > 0, got {}", text);
        return {};
      },
      "NUMBER>0");
}

// For an option whose unset value stands for "worked out when it runs" (0 threads: all cores):
// --help then shows no default beside the option, whose text says what happens, instead of a
// number its own check refuses ("[1 - 4096]=0").
inline CLI::Option* default_in_words(CLI::Option* option) {
  return option->default_str("");
}

// Text that must not be empty (an id, a prefix, a name).
inline CLI::Validator non_empty(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        return text.empty() ? fmt::format("{}, not an empty string", what) : std::string();
      },
      "");
}

}  // namespace sandpile::cli
