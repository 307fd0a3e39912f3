// The scheduler's view of the result store: studies and their runs, leases on runs, and the
// single transaction that makes a run's drops, results and `done` status visible together.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/measure/drop_record.hpp"
#include "engine/state/pile_snapshot.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/sqlite_db.hpp"
#include "sweep/store/timestamps.hpp"

namespace sandpile::store {

enum class RunStatus { pending, running, done, failed };
std::string_view to_string(RunStatus status);
RunStatus parse_run_status(std::string_view text);

// One run as the study expansion describes it; the common parameters become columns.
struct RunSpec {
  std::string id;
  std::string params_json;  // the full canonical parameter set
  std::int64_t seed = 0;
  std::string model;
  double l_over_r = 0;                      // L/r, 1
  std::int64_t grains = 0;                  // N
  double spread = 0;                        // σ, 1
  std::optional<double> platform_length_m;  // none: an unbounded platform
};

struct RunInfo {
  std::string id;
  RunStatus status = RunStatus::pending;
  std::int64_t seed = 0;
  std::int64_t attempts = 0;
  std::optional<std::string> error;
  std::optional<std::string> lease_owner;
  std::optional<double> wall_s;
};

// A deterministic share of a study for cluster job arrays (--shard i/N): the runs whose
// registration position is index modulo count.
struct Shard {
  std::int64_t index = 0;
  std::int64_t count = 1;
};

// What claim_next hands a worker: the run is `running` under its owner until lease_expires.
struct Claim {
  std::string run_id;
  std::string params_json;
  std::int64_t seed = 0;
  std::int64_t attempt = 0;  // 1 on the first claim, more after a failure, expiry or retry
  Clock::time_point lease_expires;
};

struct RunScalar {
  std::string name;  // e.g. "slope_mean_deg", read by the mean_slope_by_l_over_r view
  double value = 0;  // NaN is stored as NULL and read back as NaN
  std::string unit;  // SI, "1" for counts
};

struct FinishedRun {
  std::string run_id;
  std::string owner;  // must still hold the lease
  std::span<const DropRecord> drops;
  std::span<const RunScalar> results;
  double wall_s = 0;  // wall-clock time of the whole run, s
  std::string host;
  std::string code_version;
};

struct StatusCounts {
  std::int64_t pending = 0, running = 0, done = 0, failed = 0;
  std::int64_t total() const { return pending + running + done + failed; }
  friend bool operator==(const StatusCounts&, const StatusCounts&) = default;
};

struct Checkpoint {
  std::int64_t drop = 0;         // drop events completed in the saved state
  std::vector<std::byte> state;  // the engine's own serialisation
};

struct AnalysisRecord {
  std::string key;  // caller's identity of (analysis, options, runs)
  std::string analysis;
  std::string options_json;
  std::string run_ids_json;
  std::string result_json;
};

// Every operation is one transaction and is safe to call from several threads (a mutex
// serialises them on the one connection); several processes may each hold a ResultStore on
// the same file, and the leases keep them off each other's runs.
class ResultStore {
 public:
  explicit ResultStore(const std::filesystem::path& path, const OpenOptions& options = {});
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  // Idempotent: a run already in the file keeps its status and rows; a known study gets the
  // new text. Runs are claimed in the order given here.
  void register_study(std::string_view name, std::string_view study_text,
                      std::span<const RunSpec> runs, Clock::time_point now = Clock::now());

  // Removes these runs from the study's list (their rows stay): the study lists them under new
  // ids (sweep/study/study_identity.hpp, renamed_runs).
  void drop_members(std::string_view study, std::span<const std::string> run_ids);

  // The first pending run of the study (in the shard), or a running one whose lease expired
  // (its process died); nullopt when there is none. Two callers never get the same run.
  std::optional<Claim> claim_next(std::string_view study, std::string_view owner,
                                  std::chrono::seconds lease, Clock::time_point now = Clock::now(),
                                  Shard shard = {});
  // False when the lease was lost (expired and taken by another owner, or the run finished).
  bool renew_lease(std::string_view run_id, std::string_view owner, std::chrono::seconds lease,
                   Clock::time_point now = Clock::now());
  // Back to pending (an interrupted run); its checkpoint stays for the next claim.
  void release_run(std::string_view run_id, std::string_view owner);

  // Drops, results and status `done` in one transaction; the checkpoint is deleted with it.
  // Throws StoreError, leaving nothing written, when the owner lost the lease or a row fails.
  void finish_run(const FinishedRun& run, Clock::time_point now = Clock::now());
  void fail_run(std::string_view run_id, std::string_view owner, std::string_view reason,
                Clock::time_point now = Clock::now());
  // --retry-failed: failed runs of the study become pending again, without their checkpoints.
  std::int64_t reset_failed(std::string_view study);

  // The latest checkpoint only; the owner must hold the lease.
  void save_checkpoint(std::string_view run_id, std::string_view owner, std::int64_t drop,
                       std::span<const std::byte> state, Clock::time_point now = Clock::now());
  std::optional<Checkpoint> load_checkpoint(std::string_view run_id);

  // Keyed by (run, snapshot.drop); saving the same drop again replaces it.
  void save_snapshot(std::string_view run_id, const PileSnapshot& snapshot,
                     Clock::time_point now = Clock::now());
  std::optional<PileSnapshot> load_snapshot(std::string_view run_id, std::int64_t drop);
  std::vector<std::int64_t> snapshot_drops(std::string_view run_id);

  void save_analysis(const AnalysisRecord& record, Clock::time_point now = Clock::now());
  std::optional<AnalysisRecord> load_analysis(std::string_view key);

  std::vector<RunInfo> list_runs(std::string_view study);
  // Over the study's runs, or over every run in the file when study is empty.
  StatusCounts count_by_status(std::string_view study = {});
  std::vector<DropRecord> load_drops(std::string_view run_id);
  std::vector<RunScalar> load_results(std::string_view run_id);

  // The underlying connection, for read-only queries; not guarded by the store's mutex.
  SqliteDb& db() { return db_; }

 private:
  std::mutex mutex_;
  SqliteDb db_;
};

}  // namespace sandpile::store
