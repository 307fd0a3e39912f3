#include "sweep/cli/drop_progress_line.hpp"

#include <fmt/format.h>

#include <chrono>
#include <utility>

namespace sandpile::cli {

DropProgressLine::DropProgressLine(const SceneConfig& scene, std::FILE* out, Clock clock,
                                   double quiet_s, double redraw_s)
    : grains_(scene.drop.grains),
      max_time_s_(scene.drop.max_time_s),
      rest_m_s_(scene.drop.v_rest_m_s),
      out_(out),
      clock_(std::move(clock)),
      quiet_s_(quiet_s),
      redraw_s_(redraw_s) {}

double DropProgressLine::steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string DropProgressLine::text(const DropProgress& p) const {
  return fmt::format(
      "drop {}/{}: {:.3f} s of at most {:.3g} s simulated, {} steps, fastest disk {:.3g} cm/s "
      "(at rest below {:.3g} cm/s)",
      p.drop, grains_, p.elapsed_s, max_time_s_, p.steps, 100 * p.max_speed_m_s, 100 * rest_m_s_);
}

void DropProgressLine::operator()(const DropProgress& p) {
  const double now = clock_();
  if (p.drop != drop_) drop_ = p.drop, started_ = now, drawn_ = -1;
  if (p.finished) {
    if (drawn_ >= 0) fmt::print(out_, "\r\033[K");
    std::fflush(out_);
    drop_ = -1;
    return;
  }
  if (now - started_ < quiet_s_ || (drawn_ >= 0 && now - drawn_ < redraw_s_)) return;
  fmt::print(out_, "\r\033[K{}", text(p));
  std::fflush(out_);
  drawn_ = now;
}

}  // namespace sandpile::cli
