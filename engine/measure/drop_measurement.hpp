// Turns one drop event into its DropRecord: remembers the heap before the event, measures it
// after, and counts the avalanche (SPEC 5): grains other than the new one displaced by more
// than a threshold, the change of slope and centre of mass, and the change of mass.
#pragma once

#include <unordered_map>
#include <utility>

#include "engine/measure/drop_record.hpp"
#include "engine/measure/heap_measures.hpp"
#include "engine/protocol/runner.hpp"

namespace sandpile {

// Grains, other than `exclude_id`, whose centre moved more than threshold between the two
// states, counting grains that disappeared (removed at the platform edge) as moved.
std::int64_t count_displaced(const std::unordered_map<std::int64_t, Eigen::Vector2d>& before,
                             const World& after, double threshold_m, std::int64_t exclude_id);

std::unordered_map<std::int64_t, Eigen::Vector2d> centres_by_id(const World& world);

class DropMeasurement {
 public:
  explicit DropMeasurement(const SceneConfig& config);

  void begin_event(const World& world);
  DropRecord end_event(const World& world, const DropEvent& event);

  double bin_width_m() const { return bin_width_; }
  double threshold_m() const { return threshold_; }
  const PileSlope& last_slope() const { return slope_; }
  const SurfaceProfile& last_profile() const { return profile_; }

  // The record of the last event, from which the next one's changes are taken: part of a
  // run's checkpoint.
  const DropRecord& previous() const { return previous_; }
  void set_previous(const DropRecord& r) { previous_ = r; }
  // The grain centres begin_event took, by grain id: part of a checkpoint inside a drop.
  const std::unordered_map<std::int64_t, Eigen::Vector2d>& centres_before() const {
    return before_;
  }
  void set_centres_before(std::unordered_map<std::int64_t, Eigen::Vector2d> c) {
    before_ = std::move(c);
  }

  // Measures the state without an event (e.g. a synthetic heap).
  DropRecord measure(const World& world);

 private:
  MeasureParams params_;
  double axis_x_ = 0;
  double bin_width_, threshold_;
  std::unordered_map<std::int64_t, Eigen::Vector2d> before_;
  DropRecord previous_;
  PileSlope slope_;
  SurfaceProfile profile_;
};

}  // namespace sandpile
