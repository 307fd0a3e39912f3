// A run that goes numerically unstable stops with a typed reason the caller can record;
// never with an abort or a silent NaN.
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sandpile {

enum class InstabilityKind { non_finite, overlap, energy_blow_up };

inline std::string_view to_string(InstabilityKind k) {
  switch (k) {
    case InstabilityKind::non_finite:
      return "non-finite";
    case InstabilityKind::overlap:
      return "overlap";
    case InstabilityKind::energy_blow_up:
      return "energy-blow-up";
  }
  return "unknown";
}

class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(InstabilityKind kind, std::int64_t step, double time_s,
                   const std::string& detail)
      : std::runtime_error(fmt::format("{} at step {}: {}", to_string(kind), step, detail)),
        kind_(kind),
        step_(step),
        time_s_(time_s) {}
  InstabilityKind kind() const { return kind_; }
  std::int64_t step() const { return step_; }
  double time_s() const { return time_s_; }

 private:
  InstabilityKind kind_;
  std::int64_t step_;
  double time_s_;
};

[[noreturn]] inline void fail_non_finite(std::int64_t step, double time_s) {
  throw InstabilityError(InstabilityKind::non_finite, step, time_s,
                         "a disk position became NaN or infinite");
}

}  // namespace sandpile
