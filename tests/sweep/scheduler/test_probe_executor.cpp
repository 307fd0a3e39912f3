// Explicit-body scenes as runs of the sweep (sweep/scheduler/probe_executor.hpp): through
// `sandpile run` into the store with their scalars and samples, and in-process, sampled at the
// same instants whatever the step.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <map>

#include "engine/measure/restitution.hpp"
#include "memory_sink.hpp"
#include "scheduler_test_support.hpp"
#include "sweep/scheduler/probe_executor.hpp"
#include "sweep/scheduler/run_executor.hpp"
#include "sweep/study/study.hpp"

namespace sandpile::scheduler {
namespace {

// One pair of equal disks (r = 1.5 mm) closing at 0.2 m/s across a 0.4 mm gap: free flight
// until t = 2 ms, contact for about 0.1 ms, apart again well before run.until = 4 ms.
std::string pair_study(const std::string& steps) {
  return fmt::format(R"(
[study]
name = "pair"
[scene]
model = "disk"
effects = ["contact"]
integrator = "gear6"
[run]
until = 4e-3
[sweep]
"scene.steps_per_contact" = [{}]
[[body]]
kind = "disk"
x = [0.0, 0.0]
v = [0.1, 0.0]
r = 1.5e-3
[[body]]
kind = "disk"
x = [3.4e-3, 0.0]
v = [-0.1, 0.0]
r = 1.5e-3
)",
                     steps);
}

using test::MemorySink;

double result(const RunOutcome& outcome, const std::string& name) {
  for (const auto& r : outcome.results)
    if (r.name == name) return r.value;
  ADD_FAILURE() << "no result " << name;
  return 0;
}

TEST(ProbeExecutor, ExplicitBodyRunThroughTheSweepStoresItsScalarsAndSamples) {
  test::TempDir dir;
  const auto study = test::write_file(dir / "pair.toml", pair_study("40, 80"));
  const auto db = dir / "r.sqlite";
  const auto run = test::run_sandpile({"run", study.string(), "--db", db.string()}, dir);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(test::count(db, "SELECT count(*) FROM runs WHERE status = 'done'"), 2);
  EXPECT_EQ(test::count(db, "SELECT count(*) FROM drops"), 0);
  EXPECT_EQ(test::count(db, "SELECT count(*) FROM snapshots"), 2 * probe_samples);
  // The pair's restitution is the analytic 0.477 to better than 1 % at t_c/40 and t_c/80.
  EXPECT_EQ(test::count(db,
                        "SELECT count(*) FROM results WHERE name = 'restitution_error_abs_mean' "
                        "AND value < 0.01"),
            2);
  EXPECT_EQ(test::count(db,
                        "SELECT count(*) FROM results WHERE name = 'restitution_analytic' "
                        "AND abs(value - 0.477) < 5e-4"),
            2);
  // t_c/dt as stored is the requested one (these steps are far below the stability bound).
  EXPECT_EQ(test::count(db,
                        "SELECT count(*) FROM results WHERE name = 'contact_steps' AND "
                        "(abs(value - 40) < 1e-9 OR abs(value - 80) < 1e-9)"),
            2);
  EXPECT_EQ(test::count(db,
                        "SELECT count(*) FROM results WHERE name = 'steps_total' AND "
                        "value > 0"),
            2);
}

TEST(ProbeExecutor, SamplesLandOnTheSameInstantsWhateverTheStep) {
  const sweep::Study study = sweep::load_study_text(pair_study("17, 40"), "pair.toml");
  ASSERT_EQ(study.runs.size(), 2u);
  for (const sweep::RunPlan& plan : study.runs) {
    MemorySink sink;
    const RunOutcome outcome = execute_run(plan, {}, std::nullopt, sink, [] { return false; });
    ASSERT_EQ(outcome.kind, OutcomeKind::finished) << outcome.reason;
    EXPECT_EQ(sink.checkpoints, 0);
    ASSERT_EQ(sink.snapshots.size(), static_cast<std::size_t>(probe_samples));
    for (int k = 1; k <= probe_samples; ++k)
      EXPECT_DOUBLE_EQ(sink.snapshots.at(k).time_s, 4e-3 * k / probe_samples);
    // At 1 ms the disks are still in free flight, so the interpolated state is exact: x = x0 + v t
    // although no step of either run ends at 1 ms.
    const PileSnapshot& first = sink.snapshots.at(1);
    EXPECT_NEAR(first.x_m[0], 0.1 * 1e-3, 1e-12) << plan.label;
    EXPECT_NEAR(first.x_m[1], 3.4e-3 - 0.1 * 1e-3, 1e-12) << plan.label;
    EXPECT_NEAR(first.vx_m_s[0], 0.1, 1e-9) << plan.label;
    const double dt = result(outcome, "dt_s");
    EXPECT_GT(std::abs(std::remainder(1e-3, dt)), 1e-3 * dt) << "a step ends at the sample";
    // Without damping or gravity a pair's energy only changes during contact; with the paper's
    // γ it loses 1 − e² of its kinetic energy there.
    const double e = result(outcome, "restitution");
    EXPECT_NEAR(result(outcome, "energy_drift_rel"), e * e - 1, 1e-3);
  }
}

TEST(ProbeExecutor, ARunStoresWhetherTheStabilityBoundCutItsStep) {
  // t_c/1 lies far above Gear-6's bound, so the step is cut below it; t_c/40 lies under it.
  const sweep::Study study = sweep::load_study_text(pair_study("1, 40"), "pair.toml");
  ASSERT_EQ(study.runs.size(), 2u);
  std::map<double, double> capped;  // by steps_per_contact
  for (const sweep::RunPlan& plan : study.runs) {
    MemorySink sink;
    const RunOutcome outcome = execute_run(plan, {}, std::nullopt, sink, [] { return false; });
    ASSERT_EQ(outcome.kind, OutcomeKind::finished) << outcome.reason;
    capped[plan.scene.steps_per_contact] = result(outcome, "dt_capped");
    if (plan.scene.steps_per_contact == 1) {
      EXPECT_GT(result(outcome, "contact_steps"), 2);
    }
  }
  EXPECT_EQ(capped.at(1), 1);
  EXPECT_EQ(capped.at(40), 0);
}

}  // namespace
}  // namespace sandpile::scheduler
