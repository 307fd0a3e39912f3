// Axes, title and colour bar of a pile picture, drawn with cairo's toy text API (the
// fontconfig default sans-serif), which is enough for tick labels and one title line.
#include "engine/render/picture_decorations.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace sandpile::render {
namespace {

enum class Align { start, middle, end };

// Cap height of sans-serif faces relative to the font size: aligning on it rather than on
// each string's ink keeps labels with and without a minus sign on one baseline.
constexpr double cap_height_fraction = 0.72;

void draw_text(cairo_t* cr, std::string_view text, double x, double y, Align h, Align v) {
  const std::string s{text};
  cairo_text_extents_t extents;
  cairo_text_extents(cr, s.c_str(), &extents);
  cairo_matrix_t font_matrix;
  cairo_get_font_matrix(cr, &font_matrix);
  const double cap = cap_height_fraction * font_matrix.yy;  // yy is the font size
  const double dx = h == Align::start    ? 0
                    : h == Align::middle ? extents.x_advance / 2
                                         : extents.x_advance;
  const double dy = v == Align::start ? cap : v == Align::middle ? cap / 2 : 0;
  cairo_move_to(cr, x - dx, y + dy);
  cairo_show_text(cr, s.c_str());
}

void draw_rotated_text(cairo_t* cr, std::string_view text, double x, double y) {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -std::numbers::pi / 2);
  draw_text(cr, text, 0, 0, Align::middle, Align::middle);
  cairo_restore(cr);
}

// Enough decimals to tell neighbouring ticks apart, and no "-0".
std::string tick_label(double value, double step) {
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (std::abs(value) < 1e-9 * step) value = 0;
  return fmt::format("{:.{}f}", value, decimals);
}

double step_of(const std::vector<double>& ticks) {
  return ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
}

}  // namespace

void draw_drop_axis(cairo_t* cr, const PictureLayout& layout) {
  const double x = layout.to_pixel(0, 0).x;  // the drop axis is x = 0
  const double dash = 0.3 * layout.font_px;
  cairo_save(cr);
  cairo_set_dash(cr, &dash, 1, 0);
  cairo_set_line_width(cr, 0.06 * layout.font_px);
  cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
  cairo_move_to(cr, x, layout.plot_top_px);
  cairo_line_to(cr, x, layout.plot_bottom_px());
  cairo_stroke(cr);
  cairo_restore(cr);
}

void draw_axes(cairo_t* cr, const PictureLayout& layout) {
  const double f = layout.font_px;
  constexpr double mm_per_m = 1000.0;
  set_colour(cr, ink_colour);
  cairo_set_line_width(cr, std::max(1.0, 0.07 * f));
  cairo_rectangle(cr, layout.plot_left_px, layout.plot_top_px, layout.plot_width_px,
                  layout.plot_height_px);
  cairo_stroke(cr);
  cairo_set_font_size(cr, f);

  const double tick_px = 0.4 * f;
  const auto x_ticks = nice_ticks(layout.view.x_min_m * mm_per_m, layout.view.x_max_m * mm_per_m,
                                  std::max(2, static_cast<int>(layout.plot_width_px / (7 * f))));
  for (const double x_mm : x_ticks) {
    const double x = layout.to_pixel(x_mm / mm_per_m, 0).x;
    cairo_move_to(cr, x, layout.plot_bottom_px());
    cairo_line_to(cr, x, layout.plot_bottom_px() + tick_px);
    cairo_stroke(cr);
    draw_text(cr, tick_label(x_mm, step_of(x_ticks)), x,
              layout.plot_bottom_px() + tick_px + 0.3 * f, Align::middle, Align::start);
  }
  draw_text(cr, "x from drop axis (mm)", layout.plot_left_px + layout.plot_width_px / 2,
            layout.plot_bottom_px() + 3.0 * f, Align::middle, Align::end);

  const auto y_ticks = nice_ticks(layout.view.y_min_m * mm_per_m, layout.view.y_max_m * mm_per_m,
                                  std::max(2, static_cast<int>(layout.plot_height_px / (3 * f))));
  for (const double y_mm : y_ticks) {
    const double y = layout.to_pixel(0, y_mm / mm_per_m).y;
    cairo_move_to(cr, layout.plot_left_px, y);
    cairo_line_to(cr, layout.plot_left_px - tick_px, y);
    cairo_stroke(cr);
    draw_text(cr, tick_label(y_mm, step_of(y_ticks)), layout.plot_left_px - tick_px - 0.3 * f, y,
              Align::end, Align::middle);
  }
  draw_rotated_text(cr, "y (mm)", layout.plot_left_px - 4.2 * f,
                    layout.plot_top_px + layout.plot_height_px / 2);
}

void draw_title(cairo_t* cr, const PictureLayout& layout, std::string_view title) {
  set_colour(cr, ink_colour);
  cairo_set_font_size(cr, 1.1 * layout.font_px);
  draw_text(cr, title, layout.plot_left_px, layout.plot_top_px - 0.7 * layout.font_px, Align::start,
            Align::end);
}

void draw_speed_bar(cairo_t* cr, const PictureLayout& layout, double speed_top_m_s) {
  const double f = layout.font_px;
  const double left = layout.plot_right_px() + 1.6 * f;
  const double width = 1.1 * f;
  const double top = layout.plot_top_px;
  const double bottom = layout.plot_bottom_px();

  cairo_pattern_t* gradient = cairo_pattern_create_linear(0, bottom, 0, top);
  constexpr int stops = 32;
  for (int i = 0; i <= stops; ++i) {
    const double t = static_cast<double>(i) / stops;
    const Rgb c = speed_colour(speed_top_m_s > 0 ? t : 0);
    cairo_pattern_add_color_stop_rgb(gradient, t, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, left, top, width, bottom - top);
  cairo_set_source(cr, gradient);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(gradient);
  set_colour(cr, ink_colour);
  cairo_set_line_width(cr, std::max(1.0, 0.07 * f));
  cairo_stroke(cr);

  cairo_set_font_size(cr, f);
  const auto ticks =
      speed_top_m_s > 0
          ? nice_ticks(0, speed_top_m_s, std::max(2, static_cast<int>((bottom - top) / (2.5 * f))))
          : std::vector<double>{0.0};
  double widest_label_px = 0;
  for (const double v : ticks) {
    const double y = speed_top_m_s > 0 ? bottom - (bottom - top) * v / speed_top_m_s : bottom;
    cairo_move_to(cr, left + width, y);
    cairo_line_to(cr, left + width + 0.4 * f, y);
    cairo_stroke(cr);
    const std::string label = tick_label(v, step_of(ticks));
    cairo_text_extents_t extents;
    cairo_text_extents(cr, label.c_str(), &extents);
    widest_label_px = std::max(widest_label_px, extents.x_advance);
    draw_text(cr, label, left + width + 0.7 * f, y, Align::start, Align::middle);
  }
  draw_rotated_text(cr, "speed (m/s)", left + width + 1.4 * f + widest_label_px,
                    (top + bottom) / 2);
}

}  // namespace sandpile::render
