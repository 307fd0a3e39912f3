// Fixtures of the store tests.
#include "store_test_support.hpp"

#include <fmt/format.h>
#include <stdlib.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace sandpile::store::testing {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "sandpile-store-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::vector<RunSpec> sample_runs(int count) {
  std::vector<RunSpec> runs;
  for (int i = 0; i < count; ++i) {
    const double l_over_r = i % 2 == 0 ? 2.5 : 9.657;
    RunSpec run;
    run.id = fmt::format("run-{:03d}", i);
    run.params_json = fmt::format(R"({{"grain.L_over_r":{},"seed":{}}})", l_over_r, i);
    run.seed = i;
    run.model = "composite";
    run.l_over_r = l_over_r;
    run.grains = 20;
    run.spread = 0.1;
    if (i % 3 != 0) run.platform_length_m = 0.5;
    runs.push_back(std::move(run));
  }
  return runs;
}

std::vector<DropRecord> sample_drops(int count, int salt) {
  std::vector<DropRecord> drops(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    int k = 0;
    for (const DropColumn& column : drop_columns) {
      std::visit(
          [&](auto member) {
            using Value = std::remove_reference_t<decltype(drops[0].*member)>;
            if constexpr (std::is_same_v<Value, std::int64_t>) {
              drops[i].*member = 1000 * salt + 31 * i + k;
            } else {
              drops[i].*member = (salt + 1) * 0.37 * (i + 1) + 0.011 * k - 1.0 / 3.0;
            }
          },
          column.member);
      ++k;
    }
    drops[i].drop = i + 1;
  }
  return drops;
}

std::vector<RunScalar> sample_results(double slope_mean_deg) {
  return {{"slope_mean_deg", slope_mean_deg, "deg"}, {"avalanches", 17, "1"}};
}

PileSnapshot sample_snapshot(std::int64_t drop, int disks) {
  PileSnapshot s;
  s.drop = drop;
  s.time_s = 0.1 * static_cast<double>(drop) + 1e-17;
  for (int i = 0; i < disks; ++i) {
    s.x_m.push_back(0.001 * i - 0.02);
    s.y_m.push_back(std::ldexp(1.0, -i) / 3.0);
    s.radius_m.push_back(0.0011 + 1e-6 * i);
    s.vx_m_s.push_back(i % 2 == 0 ? -1e-300 : 2.5e-3);
    s.vy_m_s.push_back(-0.5 * i);
    s.grain.push_back(i / 5 - 1);
    s.omega_rad_s.push_back(i * 0.25);
  }
  s.platform_x_m = {-0.1, 0.0, 0.1};
  s.platform_y_m = {0.0, -0.0, 1e-9};
  s.platform_radius_m = {0.002, 0.002, 0.002};
  s.platform_right_m = 0.25;
  s.slope_lines = {{0.0, 0.1, 0.05, 0.01}, {-0.1, 0.0, 0.012, 0.049}};
  return s;
}

void make_store_with_data(const std::filesystem::path& path, int runs, int drops) {
  ResultStore store(path);
  store.register_study("shape", "[study]\nname = \"shape\"\n", sample_runs(runs));
  for (int i = 0; i < runs; ++i) {
    const auto claim = store.claim_next("shape", "tester", std::chrono::seconds(60));
    if (!claim) throw std::runtime_error("no run to claim");
    const auto records = sample_drops(drops, i);
    const auto results = sample_results(30.0 + i);
    store.finish_run({claim->run_id, "tester", records, results, 1.5, "host", "test"});
  }
}

bool same_record(const DropRecord& a, const DropRecord& b) {
  for (const DropColumn& column : drop_columns) {
    const bool same = std::visit(
        [&](auto member) {
          // Bit patterns, so NaN == NaN and -0.0 != 0.0.
          if constexpr (std::is_same_v<std::remove_reference_t<decltype(a.*member)>, double>) {
            return std::bit_cast<std::uint64_t>(a.*member) ==
                       std::bit_cast<std::uint64_t>(b.*member) ||
                   (std::isnan(a.*member) && std::isnan(b.*member));
          } else {
            return a.*member == b.*member;
          }
        },
        column.member);
    if (!same) return false;
  }
  return true;
}

}  // namespace sandpile::store::testing
