// gnuplot is run with posix_spawnp rather than system() so that no shell parses file names, and
// with its output captured in a log file that the error message can quote.
#include "analysis/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include <fmt/format.h>

extern char** environ;

namespace sandpile::analysis {
namespace {

// gnuplot single-quoted strings take everything literally except '' for a quote.
std::string gnuplot_string(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    if (c == '\n') c = ' ';
    out += c;
  }
  return out + "'";
}

std::string number(double v) {
  return std::isfinite(v) ? fmt::format("{:.17g}", v) : "NaN";
}

Status check_lengths(const std::string& title, std::size_t n, std::size_t m, const char* what) {
  if (m != 0 && m != n)
    return AnalysisError{
        fmt::format("plot series '{}': {} x values but {} {} values", title, n, m, what)};
  return {};
}

std::string read_tail(const std::filesystem::path& path, std::size_t max_chars = 600) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.size() > max_chars) text = "…" + text.substr(text.size() - max_chars);
  return text;
}

Status run_gnuplot(const std::string& program, const std::filesystem::path& script,
                   const std::filesystem::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::string program_arg = program, script_arg = script.string();
  char* argv[] = {program_arg.data(), script_arg.data(), nullptr};
  pid_t pid = 0;
  const int spawn_error = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0)
    return AnalysisError{fmt::format(
        "cannot run '{}' for {}: {}{}", program, script.string(), std::strerror(spawn_error),
        spawn_error == ENOENT ? " (install gnuplot, Debian package gnuplot-nox)" : "")};
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      return AnalysisError{
          fmt::format("waiting for '{}' failed: {}", program, std::strerror(errno))};
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return AnalysisError{fmt::format("'{}' failed on {} (exit status {}): {}", program,
                                     script.string(), WIFEXITED(status) ? WEXITSTATUS(status) : -1,
                                     read_tail(log))};
  return {};
}

}  // namespace

Result<PlotFiles> write_plot(const PlotSpec& spec, const std::filesystem::path& prefix,
                             const PlotOptions& options) {
  PlotFiles files;
  auto with = [&](const char* ext) { return std::filesystem::path(prefix.string() + ext); };
  files.data = with(".dat"), files.script = with(".gp"), files.log = with(".gnuplot.log");
  files.png = with(".png"), files.svg = with(".svg");
  if (prefix.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(prefix.parent_path(), ec);
    if (ec)
      return AnalysisError{fmt::format("cannot create directory {}: {}",
                                       prefix.parent_path().string(), ec.message())};
  }

  // Data: one gnuplot index block per non-empty series, separated by two blank lines.
  std::string data;
  std::vector<std::string> plot_items;
  int index = 0, colour = 1;
  auto floor_for_log = [&](double low, double y) {
    // A lower error bar through zero cannot be drawn on a log axis; stop it just above zero.
    return spec.log_y && low <= 0 ? y * 1e-3 : low;
  };
  for (const auto& s : spec.points) {
    if (auto st = check_lengths(s.title, s.x.size(), s.y.size(), "y"); !st) return st.error();
    if (auto st = check_lengths(s.title, s.x.size(), s.y_error.size(), "error"); !st)
      return st.error();
    if (s.x.empty()) continue;
    data += fmt::format("# {}\n", s.title);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (s.y_error.empty()) {
        data += fmt::format("{} {}\n", number(s.x[i]), number(s.y[i]));
      } else {
        const double low = floor_for_log(s.y[i] - s.y_error[i], s.y[i]);
        data += fmt::format("{} {} {} {}\n", number(s.x[i]), number(s.y[i]), number(low),
                            number(s.y[i] + s.y_error[i]));
      }
    }
    data += "\n\n";
    plot_items.push_back(
        fmt::format("data index {} using 1:2{} with {} pt 7 ps 0.7 lc {} title {} noenhanced",
                    index, s.y_error.empty() ? "" : ":3:4",
                    s.y_error.empty() ? "points" : "yerrorbars", colour, gnuplot_string(s.title)));
    ++index, ++colour;
  }
  for (const auto& s : spec.lines) {
    if (auto st = check_lengths(s.title, s.x.size(), s.y.size(), "y"); !st) return st.error();
    if (auto st = check_lengths(s.title, s.x.size(), s.y_low.size(), "band low"); !st)
      return st.error();
    if (auto st = check_lengths(s.title, s.x.size(), s.y_high.size(), "band high"); !st)
      return st.error();
    if (s.x.empty()) continue;
    const bool band = !s.y_low.empty() && !s.y_high.empty();
    data += fmt::format("# {}\n", s.title);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      data += fmt::format("{} {}", number(s.x[i]), number(s.y[i]));
      if (band) data += fmt::format(" {} {}", number(s.y_low[i]), number(s.y_high[i]));
      data += "\n";
    }
    data += "\n\n";
    const int lc = s.colour > 0 ? s.colour : colour;
    if (band)
      plot_items.push_back(fmt::format(
          "data index {} using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc {} "
          "notitle",
          index, lc));
    plot_items.push_back(
        fmt::format("data index {} using 1:2 with lines lw 2 lc {} title {} noenhanced", index, lc,
                    gnuplot_string(s.title)));
    ++index, ++colour;
  }
  if (plot_items.empty())
    return AnalysisError{fmt::format("plot {}: no series has any points", prefix.string())};

  std::string script;
  script += fmt::format("# Generated by sandpile analysis; render with: gnuplot {}\n",
                        files.script.filename().string());
  script += fmt::format("data = {}\n", gnuplot_string(files.data.string()));
  script += fmt::format("set terminal pngcairo size {},{} enhanced font ',11'\n", options.width_px,
                        options.height_px);
  script += fmt::format("set output {}\n", gnuplot_string(files.png.string()));
  script += fmt::format("set title {} noenhanced\n", gnuplot_string(spec.title));
  script += fmt::format("set xlabel {} noenhanced\nset ylabel {} noenhanced\n",
                        gnuplot_string(spec.x_label), gnuplot_string(spec.y_label));
  if (spec.log_x) script += "set logscale x\nset format x '10^{%L}'\n";
  if (spec.log_y) script += "set logscale y\nset format y '10^{%L}'\n";
  if (spec.x_range)
    script += fmt::format("set xrange [{}:{}]\n", number(spec.x_range->first),
                          number(spec.x_range->second));
  if (spec.y_range)
    script += fmt::format("set yrange [{}:{}]\n", number(spec.y_range->first),
                          number(spec.y_range->second));
  script += "set grid\nset key top right box opaque\nset bmargin 6\n";
  if (!spec.caption.empty())
    script += fmt::format("set label 1 {} at screen 0.01, screen 0.02 left font ',9' noenhanced\n",
                          gnuplot_string(spec.caption));
  script += "plot ";
  for (std::size_t i = 0; i < plot_items.size(); ++i)
    script += (i ? ", \\\n     " : "") + plot_items[i];
  script += "\n";
  script +=
      fmt::format("set terminal svg size {},{} enhanced font 'Sans,11' background '#ffffff'\n",
                  options.width_px, options.height_px);
  script +=
      fmt::format("set output {}\nreplot\nunset output\n", gnuplot_string(files.svg.string()));

  for (const auto& [path, text] :
       {std::pair{files.data, &data}, std::pair{files.script, &script}}) {
    std::ofstream out(path);
    out << *text;
    if (!out.good()) return AnalysisError{fmt::format("cannot write {}", path.string())};
  }
  if (auto st = run_gnuplot(options.gnuplot, files.script, files.log); !st) return st.error();
  for (const auto& path : {files.png, files.svg}) {
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) == 0 || ec)
      return AnalysisError{
          fmt::format("gnuplot reported success but {} is missing or empty; log: {}", path.string(),
                      read_tail(files.log))};
  }
  return files;
}

}  // namespace sandpile::analysis
