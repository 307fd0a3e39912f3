// Shard stores hold the whole study but run only the positions i mod N of it, so progress is
// counted over those positions.
#include "sweep/cli/shard_progress.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <fstream>
#include <ostream>

#include "sweep/store/query.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::cli {

namespace {

ShardProgress read_one(const std::filesystem::path& path, std::int64_t index, std::int64_t count) {
  store::SqliteDb db = store::open_store_read_only(path);
  ShardProgress progress;
  progress.index = index;
  store::Statement select = db.prepare(
      "SELECT r.status, count(*), sum(r.grains), "
      "sum(CASE r.status WHEN 'done' THEN r.grains ELSE coalesce(c.\"drop\", 0) END) "
      "FROM study_runs sr JOIN runs r ON r.id = sr.run_id "
      "LEFT JOIN checkpoints c ON c.run_id = r.id "
      "WHERE sr.position % ?1 = ?2 GROUP BY r.status");
  select.bind_all(count, index);
  while (select.step()) {
    const store::RunStatus status = store::parse_run_status(select.column_text(0));
    const std::int64_t runs = select.column_int(1);
    switch (status) {
      case store::RunStatus::pending:
        progress.runs.pending = runs;
        break;
      case store::RunStatus::running:
        progress.runs.running = runs;
        break;
      case store::RunStatus::done:
        progress.runs.done = runs;
        break;
      case store::RunStatus::failed:
        progress.runs.failed = runs;
        break;
    }
    progress.drops_planned += select.column_int(2);
    if (status != store::RunStatus::failed) progress.drops_done += select.column_int(3);
  }
  store::Statement failed = db.prepare(
      "SELECT r.id, coalesce(r.error, '') FROM study_runs sr JOIN runs r ON r.id = sr.run_id "
      "WHERE sr.position % ?1 = ?2 AND r.status = 'failed' ORDER BY sr.position");
  failed.bind_all(count, index);
  while (failed.step()) progress.failed.emplace_back(failed.column_text(0), failed.column_text(1));
  return progress;
}

std::string last_line(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

}  // namespace

std::vector<ShardProgress> read_shard_progress(const SlurmLayout& layout, std::int64_t count) {
  std::vector<ShardProgress> shards;
  for (std::int64_t i = 0; i < count; ++i) {
    const std::filesystem::path path = layout.shard_store(i, count);
    if (std::filesystem::exists(path)) shards.push_back(read_one(path, i, count));
  }
  return shards;
}

std::set<std::string> finished_run_ids(const std::filesystem::path& db) {
  std::set<std::string> ids;
  if (!std::filesystem::exists(db)) return ids;
  store::SqliteDb connection = store::open_store_read_only(db);
  store::Statement select =
      connection.prepare("SELECT id FROM runs WHERE status IN ('done', 'failed')");
  while (select.step()) ids.insert(select.column_text(0));
  return ids;
}

void print_shard_status(const std::filesystem::path& db, std::ostream& out) {
  const SlurmLayout layout(db);
  const auto count = layout.existing_shard_count();
  if (!count) return;
  const std::vector<ShardProgress> shards = read_shard_progress(layout, *count);
  fmt::print(out,
             "\nshards of `sandpile submit` in {} ({} of {} started; `merge` folds them in):\n",
             layout.folder().string(), shards.size(), *count);
  store::QueryResult table;
  table.columns = {"shard", "done", "failed", "pending", "running", "drops_done", "drops"};
  for (const ShardProgress& s : shards) {
    table.rows.push_back({s.index, s.runs.done, s.runs.failed, s.runs.pending, s.runs.running,
                          s.drops_done, s.drops_planned});
  }
  store::write_result(table, store::OutputFormat::table, out);
  store::QueryResult failed;
  failed.columns = {"shard", "run_id", "error"};
  for (const ShardProgress& s : shards) {
    for (const auto& [id, error] : s.failed) failed.rows.push_back({s.index, id, error});
  }
  if (!failed.rows.empty()) {
    fmt::print(out, "\nfailed runs in the shards:\n");
    store::write_result(failed, store::OutputFormat::table, out);
  }
  const std::string submission = last_line(layout.submissions());
  if (!submission.empty()) fmt::print(out, "\nlast submission: {}\n", submission);
}

}  // namespace sandpile::cli
