// The calibration drops composite grains on the bench heap until half a second of CPU time has
// passed and divides the disk-steps by that time; small heaps integrate slower per disk than
// large ones, so the estimate leans long. The store's rate is of wall time, as its runs had it. The
// cache is one line per build; a failure to read or write it only costs the calibration again.
#include "sweep/cli/cost_rate.hpp"

#include <fmt/format.h>

#include <time.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <stdexcept>

#include "engine/protocol/runner.hpp"
#include "sweep/cli/bench_scenes.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::cli {

namespace {

#ifdef SANDPILE_VERSION
constexpr const char* build_version = SANDPILE_VERSION;
#else
constexpr const char* build_version = "unknown";
#endif

// Enough engine time in done runs to trust their rate over a calibration.
constexpr double store_rate_min_wall_s = 0.2;
constexpr double calibration_cpu_s = 0.5;
constexpr const char* rate_variable = "SANDPILE_DISK_STEPS_PER_S";

std::filesystem::path cache_file() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::filesystem::path(xdg) / "sandpile" / "disk_steps_per_s";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "sandpile" / "disk_steps_per_s";
  return {};
}

double cached_rate(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string version;
  double rate = 0;
  while (in >> version >> rate) {
    if (version == build_version && rate > 0) return rate;
  }
  return 0;
}

// CPU time of this thread, s: the rate of one core, not of whatever else the machine runs.
double thread_cpu_s() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double calibrate() {
  auto runner = make_runner(heap_scene(1000, 7, "gear6"));
  double disk_steps = 0;
  const double start = thread_cpu_s();
  while (thread_cpu_s() - start < calibration_cpu_s && runner->drops_done() < 1000) {
    disk_steps += runner->drop_one().disk_steps;
  }
  const double seconds = thread_cpu_s() - start;
  return seconds > 0 ? disk_steps / seconds : 0;
}

// Disk-steps as study_check counts them (every grain of the heap moves in every step) over
// the wall time of the drops of done runs.
CostRate store_rate(const std::filesystem::path& database) {
  std::error_code missing;
  if (database.empty() || !std::filesystem::exists(database, missing)) return {};
  store::SqliteDb db = store::open_store_read_only(database);
  store::Statement rate = db.prepare(
      "SELECT sum(d.steps * d.grains_in_heap * CASE r.model WHEN 'composite' THEN 5 ELSE 1 END), "
      "sum(d.wall_s), count(DISTINCT r.id) FROM drops d JOIN runs r ON r.id = d.run_id "
      "WHERE r.status = 'done'");
  if (!rate.step() || rate.column_is_null(1)) return {};
  const double disk_steps = rate.column_double(0), wall_s = rate.column_double(1);
  if (wall_s < store_rate_min_wall_s || disk_steps <= 0) return {};
  return {disk_steps / wall_s,
          fmt::format("the drops of {} done run(s) in {}", rate.column_int(2), database.string())};
}

// A rate given by the user must mean one: "3e7x", "inf", "0" or "-5" would bypass the guard.
std::optional<double> rate_from_environment() {
  const char* given = std::getenv(rate_variable);
  if (given == nullptr || *given == '\0') return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double rate = std::strtod(given, &end);
  if (end == given || *end != '\0' || errno == ERANGE || !std::isfinite(rate) || rate <= 0)
    throw std::runtime_error(fmt::format(
        "{}='{}': expected a finite number of disk-steps per second > 0 (e.g. 2e7); unset it "
        "to use the store's rate or a calibration",
        rate_variable, given));
  return rate;
}

CostRate calibration_rate() {
  const std::filesystem::path file = cache_file();
  if (const double rate = file.empty() ? 0 : cached_rate(file); rate > 0) {
    return {rate, fmt::format("measured on this build, cached in {}", file.string())};
  }
  const double rate = calibrate();
  if (file.empty()) return {rate, "measured on this build just now (no cache folder: HOME unset)"};
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  std::ofstream cache(file, std::ios::app);
  cache << build_version << ' ' << rate << '\n';
  cache.flush();
  if (!cache)
    return {rate, fmt::format("measured on this build just now (not cached: {} cannot "
                              "be written)",
                              file.string())};
  return {rate, fmt::format("measured on this build just now, cached in {}", file.string())};
}

}  // namespace

CostRate cost_rate(const std::filesystem::path& database) {
  if (const auto given = rate_from_environment()) return {*given, rate_variable};
  // The lower of the two: a store's runs may have been faster per counted disk-step than the
  // study at hand (sleeping grains are counted but skipped; another dt or model), and a guard
  // that leans short lets a 13-day study start as a 6-day one.
  CostRate calibrated = calibration_rate();
  if (CostRate from_store = store_rate(database);
      from_store.disk_steps_per_s > 0 &&
      from_store.disk_steps_per_s < calibrated.disk_steps_per_s) {
    return from_store;
  }
  return calibrated;
}

WallTime wall_time(double disk_steps_min, double disk_steps_max, const CostRate& rate) {
  if (rate.disk_steps_per_s <= 0) return {};
  return {disk_steps_min / rate.disk_steps_per_s, disk_steps_max / rate.disk_steps_per_s};
}

}  // namespace sandpile::cli
