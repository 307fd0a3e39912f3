// gnuplot produces real PNG and SVG files, and failures come back as errors that say why.
#include "analysis/plot.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "temp_dir.hpp"

namespace sandpile::analysis {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

PlotSpec example() {
  PlotSpec spec;
  spec.title = "test plot";
  spec.x_label = "N_A";
  spec.y_label = "h(N_A)";
  spec.caption = "data: synthetic test values (it's quoted)";
  spec.log_x = spec.log_y = true;
  PointSeries points{
      "points", {1, 2, 4, 8, 16}, {1, 0.3, 0.1, 0.02, 0.005}, {0.1, 0.05, 0.1, 0.01, 0.001}};
  LineSeries line{"fit", {1, 16}, {1, 0.004}, {0.8, 0.003}, {1.2, 0.005}};
  spec.points.push_back(points);
  spec.lines.push_back(line);
  return spec;
}

TEST(Plot, WritesPngAndSvgThroughGnuplot) {
  testing::TempDir dir;
  const auto files = write_plot(example(), dir.path() / "sub" / "plot");
  ASSERT_TRUE(files) << files.error().message;
  const std::string png = slurp(files->png);
  ASSERT_GT(png.size(), 2000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const std::string svg = slurp(files->svg);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("synthetic test values"), std::string::npos);  // the caption is drawn
  EXPECT_NE(slurp(files->script).find("set logscale x"), std::string::npos);
  EXPECT_NE(slurp(files->data).find("# points"), std::string::npos);
}

TEST(Plot, MissingGnuplotIsAClearError) {
  testing::TempDir dir;
  const auto files = write_plot(example(), dir.path() / "plot", {.gnuplot = "no-such-gnuplot-xyz"});
  ASSERT_FALSE(files);
  EXPECT_NE(files.error().message.find("no-such-gnuplot-xyz"), std::string::npos);
  EXPECT_NE(files.error().message.find("gnuplot-nox"), std::string::npos) << files.error().message;
}

TEST(Plot, FailingPlotterIsAnError) {
  // `false` stands in for a gnuplot that rejects the script: it runs and exits with status 1.
  testing::TempDir dir;
  const auto files = write_plot(example(), dir.path() / "plot", {.gnuplot = "false"});
  ASSERT_FALSE(files);
  EXPECT_NE(files.error().message.find("exit status 1"), std::string::npos)
      << files.error().message;
}

TEST(Plot, GnuplotErrorsAreQuoted) {
  testing::TempDir dir;
  PlotSpec spec;
  spec.log_y = true;
  spec.points.push_back({"non-positive", {1, 2}, {0, -1}, {}});  // nothing to draw on a log axis
  const auto files = write_plot(spec, dir.path() / "plot");
  ASSERT_FALSE(files);
  EXPECT_NE(files.error().message.find("plot.gp"), std::string::npos) << files.error().message;
  EXPECT_NE(files.error().message.find("undefined"), std::string::npos) << files.error().message;
}

TEST(Plot, MismatchedSeriesIsAnError) {
  testing::TempDir dir;
  PlotSpec spec = example();
  spec.points[0].y.pop_back();
  const auto files = write_plot(spec, dir.path() / "plot");
  ASSERT_FALSE(files);
  EXPECT_NE(files.error().message.find("points"), std::string::npos);
}

}  // namespace
}  // namespace sandpile::analysis
