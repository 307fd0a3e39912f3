#include "sweep/cli/drops_so_far.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <variant>

#include "engine/measure/drop_record.hpp"
#include "sweep/scheduler/run_checkpoint.hpp"
#include "sweep/store/drop_table.hpp"
#include "sweep/store/sqlite_db.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::cli {

namespace {

void append(store::QueryResult& result, const DropRecord& record) {
  auto& row = result.rows.emplace_back();
  for (const auto& column : drop_columns) {
    std::visit([&](auto member) { row.emplace_back(record.*member); }, column.member);
  }
}

}  // namespace

DropsSoFar drops_so_far(store::SqliteDb& db, const std::string& run_id) {
  DropsSoFar out;
  store::Statement run = db.prepare("SELECT status, grains FROM runs WHERE id = ?1");
  run.bind_all(std::string_view(run_id));
  if (!run.step()) throw std::runtime_error(fmt::format("{}: no run {}", db.path(), run_id));
  out.status = run.column_text(0);
  out.planned = run.column_int(1);
  for (const auto& column : drop_columns) out.records.columns.emplace_back(column.name);

  if (out.status == "done") {
    store::Statement rows = db.prepare(fmt::format(
        "SELECT {} FROM drops WHERE run_id = ?1 ORDER BY \"drop\"", store::drop_column_list()));
    rows.bind_all(std::string_view(run_id));
    while (rows.step()) append(out.records, store::read_drop(rows, 0));
    return out;
  }
  store::Statement checkpoint = db.prepare("SELECT state FROM checkpoints WHERE run_id = ?1");
  checkpoint.bind_all(std::string_view(run_id));
  if (!checkpoint.step()) {
    throw std::runtime_error(
        fmt::format("{}: run {} ({}) has no drops yet: it is not done and has no checkpoint",
                    db.path(), run_id, out.status));
  }
  const auto bytes = checkpoint.column_blob(0);
  scheduler::RunCheckpoint state;
  try {
    state = scheduler::decode_checkpoint(bytes);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{}: the checkpoint of run {} cannot be read: {}",
                                         db.path(), run_id, e.what()));
  }
  out.from_checkpoint = true;
  for (const auto& record : state.drops) append(out.records, record);
  return out;
}

}  // namespace sandpile::cli
