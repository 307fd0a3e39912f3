// `simulate` on a terminal: one line, redrawn in place, for a drop that takes long (a tall heap,
// a stiff material, a drop that never settles), so that a busy run does not look like a hung one.
// Only for a terminal that takes escape codes; logs get the per-drop lines alone.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

#include "engine/protocol/runner.hpp"
#include "engine/scene/scene_config.hpp"

namespace sandpile::cli {

class DropProgressLine {
 public:
  using Clock = std::function<double()>;  // wall time in s
  // Silent for the first quiet_s of wall time of each drop, then at most one redraw per
  // redraw_s; the line is erased when the drop ends.
  DropProgressLine(const SceneConfig& scene, std::FILE* out, Clock clock = steady_seconds,
                   double quiet_s = 2.0, double redraw_s = 0.25);

  void operator()(const DropProgress& progress);

  // The text of the line, without the escape codes.
  std::string text(const DropProgress& progress) const;

  static double steady_seconds();

 private:
  std::int64_t grains_;
  double max_time_s_, rest_m_s_;
  std::FILE* out_;
  Clock clock_;
  double quiet_s_, redraw_s_;
  std::int64_t drop_ = -1;  // the drop whose start time is held
  double started_ = 0, drawn_ = -1;
};

}  // namespace sandpile::cli
