// Where things go on a pile picture: the world window, the pixel size, the margins for axes,
// title and colour bar. Separate from the drawing so tests can find a grain's pixel.
#pragma once

#include <vector>

#include "engine/state/pile_snapshot.hpp"

namespace sandpile::render {

struct SceneBox {
  double x_min_m = 0, x_max_m = 0, y_min_m = 0, y_max_m = 0;
};

// Bounding box of every disk (moving and platform, with radii), the platform ends and the
// slope lines. Requires at least one disk.
SceneBox scene_box(const PileSnapshot& snapshot);

struct Pixel {
  double x = 0, y = 0;  // pixels from the top-left corner, y downward
};

struct PictureLayout {
  int width_px = 0, height_px = 0;
  double font_px = 0;  // text size; margins and strokes scale with it
  double plot_left_px = 0, plot_top_px = 0, plot_width_px = 0, plot_height_px = 0;
  SceneBox view;        // the world window shown in the plot area, one scale on both axes
  double px_per_m = 0;  // that one scale
  bool colour_bar = false;

  Pixel to_pixel(double x_m, double y_m) const {
    return {plot_left_px + (x_m - view.x_min_m) * px_per_m,
            plot_top_px + (view.y_max_m - y_m) * px_per_m};
  }
  double plot_right_px() const { return plot_left_px + plot_width_px; }
  double plot_bottom_px() const { return plot_top_px + plot_height_px; }
};

// Width is given; the height follows from the aspect of the padded scene box plus margins.
PictureLayout layout_picture(const PileSnapshot& snapshot, int width_px, bool with_colour_bar,
                             bool with_title);

// Round tick positions (1, 2 or 5 × 10^k apart) inside [lo, hi], about `target_count` of them.
std::vector<double> nice_ticks(double lo, double hi, int target_count);

}  // namespace sandpile::render
