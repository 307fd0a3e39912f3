// Plots through gnuplot (Debian gnuplot-nox): a data file and a generated script are written
// next to the images, so every figure can be re-rendered or restyled by hand later. gnuplot was
// chosen over drawing our own axes because log axes, error bars and bands come done right.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/result.hpp"

namespace sandpile::analysis {

struct PointSeries {
  std::string title;
  std::vector<double> x, y;
  std::vector<double> y_error;  // empty: no error bars; otherwise one symmetric error per point
};

struct LineSeries {
  std::string title;  // empty: no key entry
  std::vector<double> x, y;
  std::vector<double> y_low, y_high;  // empty: no band; otherwise a shaded band per point
  int colour = 0;  // gnuplot colour index, so that several series share one; 0: the next in turn
};

struct PlotSpec {
  std::string title;
  std::string x_label, y_label;
  std::string caption;  // one line under the plot naming the data source (database, runs, file)
  bool log_x = false, log_y = false;
  std::optional<std::pair<double, double>> x_range, y_range;
  std::vector<PointSeries> points;
  std::vector<LineSeries> lines;
};

struct PlotOptions {
  std::string gnuplot = "gnuplot";  // program name (searched on PATH) or path
  int width_px = 960, height_px = 680;
};

struct PlotFiles {
  std::filesystem::path data, script, log, png, svg;  // prefix + .dat, .gp, .log, .png, .svg
};

// Writes prefix.dat and prefix.gp and runs gnuplot on the script to make prefix.png (pngcairo)
// and prefix.svg. Errors name the file or the program and quote gnuplot's complaint.
Result<PlotFiles> write_plot(const PlotSpec& spec, const std::filesystem::path& prefix,
                             const PlotOptions& options = {});

}  // namespace sandpile::analysis
