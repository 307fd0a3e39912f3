// Geometry of a pile picture: scene bounding box, padding, margins and tick positions.
#include "engine/render/picture_layout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sandpile::render {
namespace {

void extend(SceneBox& box, double x_m, double y_m, double radius_m) {
  box.x_min_m = std::min(box.x_min_m, x_m - radius_m);
  box.x_max_m = std::max(box.x_max_m, x_m + radius_m);
  box.y_min_m = std::min(box.y_min_m, y_m - radius_m);
  box.y_max_m = std::max(box.y_max_m, y_m + radius_m);
}

// Margins in units of the font size: room for tick labels and axis labels on the left and
// bottom, the title on top, the colour bar with its labels on the right.
constexpr double left_margin_fonts = 5.0;
constexpr double bottom_margin_fonts = 3.8;
constexpr double top_margin_with_title_fonts = 2.4;
constexpr double top_margin_plain_fonts = 1.0;
constexpr double right_margin_with_bar_fonts = 8.5;
constexpr double right_margin_plain_fonts = 1.5;  // half of the last x tick label

// Padding around the scene so no disk touches the frame, and a floor on the view's
// height/width so a flat row of platform disks still leaves room above it.
constexpr double padding_fraction = 0.04;
constexpr double min_view_aspect = 0.15;

}  // namespace

SceneBox scene_box(const PileSnapshot& s) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  SceneBox box{inf, -inf, inf, -inf};
  for (std::size_t i = 0; i < s.x_m.size(); ++i) extend(box, s.x_m[i], s.y_m[i], s.radius_m[i]);
  for (std::size_t i = 0; i < s.platform_x_m.size(); ++i)
    extend(box, s.platform_x_m[i], s.platform_y_m[i], s.platform_radius_m[i]);
  // Platform ends widen the box only horizontally: their height is the platform's.
  for (const auto& end : {s.platform_left_m, s.platform_right_m}) {
    if (!end) continue;
    box.x_min_m = std::min(box.x_min_m, *end);
    box.x_max_m = std::max(box.x_max_m, *end);
  }
  for (const SlopeLine& line : s.slope_lines) {
    extend(box, line.x_from_m, line.y_from_m, 0);
    extend(box, line.x_to_m, line.y_to_m, 0);
  }
  return box;
}

PictureLayout layout_picture(const PileSnapshot& snapshot, int width_px, bool with_colour_bar,
                             bool with_title) {
  PictureLayout layout;
  layout.width_px = width_px;
  layout.colour_bar = with_colour_bar;
  layout.font_px = std::clamp(width_px / 70.0, 9.0, 32.0);
  const double f = layout.font_px;

  const SceneBox box = scene_box(snapshot);
  const double span_m = std::max(box.x_max_m - box.x_min_m, box.y_max_m - box.y_min_m);
  const double pad_m = padding_fraction * span_m;
  SceneBox view{box.x_min_m - pad_m, box.x_max_m + pad_m, box.y_min_m - pad_m, box.y_max_m + pad_m};
  const double min_height_m = min_view_aspect * (view.x_max_m - view.x_min_m);
  view.y_max_m = std::max(view.y_max_m, view.y_min_m + min_height_m);
  layout.view = view;

  layout.plot_left_px = left_margin_fonts * f;
  layout.plot_top_px = (with_title ? top_margin_with_title_fonts : top_margin_plain_fonts) * f;
  const double right_px =
      (with_colour_bar ? right_margin_with_bar_fonts : right_margin_plain_fonts) * f;
  layout.plot_width_px = std::max(1.0, width_px - layout.plot_left_px - right_px);
  layout.px_per_m = layout.plot_width_px / (view.x_max_m - view.x_min_m);
  layout.plot_height_px = (view.y_max_m - view.y_min_m) * layout.px_per_m;
  layout.height_px = static_cast<int>(
      std::ceil(layout.plot_top_px + layout.plot_height_px + bottom_margin_fonts * f));
  return layout;
}

std::vector<double> nice_ticks(double lo, double hi, int target_count) {
  std::vector<double> ticks;
  if (!(hi > lo) || target_count < 1) return ticks;
  const double raw_step = (hi - lo) / target_count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw_step)));
  // The round step nearest the raw one on a log scale, so the count stays near the target
  // instead of halving whenever the raw step is just above 2 × 10^k.
  double step = decade;
  for (const double multiple : {2.0, 5.0, 10.0}) {
    if (std::abs(std::log(multiple * decade / raw_step)) < std::abs(std::log(step / raw_step)))
      step = multiple * decade;
  }
  // Multiples of the step, so 0 is a tick whenever it is in range.
  for (double k = std::ceil(lo / step); k * step <= hi + 1e-9 * step; k += 1) {
    ticks.push_back(k * step);
  }
  return ticks;
}

}  // namespace sandpile::render
