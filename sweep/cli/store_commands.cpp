// The commands that read or combine result stores without running anything: status, query,
// export, merge and snapshot. All but merge open the file read-only.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/render/particle_dump.hpp"
#include "engine/render/pile_picture.hpp"
#include "sweep/cli/commands.hpp"
#include "sweep/cli/drops_so_far.hpp"
#include "sweep/cli/number_checks.hpp"
#include "sweep/cli/output_file.hpp"
#include "sweep/cli/output_guard.hpp"
#include "sweep/cli/output_path.hpp"
#include "sweep/cli/resolve_run.hpp"
#include "sweep/cli/shard_progress.hpp"
#include "sweep/cli/summary_json.hpp"
#include "sweep/store/json_dump.hpp"
#include "sweep/store/merge.hpp"
#include "sweep/store/query.hpp"
#include "sweep/store/read_interrupt.hpp"
#include "sweep/store/schema.hpp"
#include "sweep/store/snapshot_codec.hpp"
#include "sweep/store/statement.hpp"

namespace sandpile::cli {

namespace {

store::OutputFormat output_format(bool csv, bool json) {
  return csv    ? store::OutputFormat::csv
         : json ? store::OutputFormat::json
                : store::OutputFormat::table;
}

// The whole store at a glance: progress per study, then the runs that need attention.
struct StoreStatus {
  store::QueryResult studies, failed, running;
};

StoreStatus read_status(store::SqliteDb& db) {
  return {store::run_query(db, "SELECT * FROM study_progress ORDER BY study"),
          store::run_query(db,
                           "SELECT id AS run_id, study, attempts, error FROM runs WHERE status = "
                           "'failed' ORDER BY study, id"),
          store::run_query(
              db,
              "SELECT id AS run_id, study, lease_owner, datetime(lease_expires, 'unixepoch') AS "
              "lease_expires_utc, (SELECT \"drop\" FROM checkpoints c WHERE c.run_id = runs.id) "
              "AS checkpoint_drop FROM runs WHERE status = 'running' ORDER BY study, id")};
}

// {"store": path, "studies": [study_progress rows], "failed_runs": [...], "running_runs": [...]}
void status_json(const std::string& path) {
  store::SqliteDb db = store::open_store_read_only(path);
  const StoreStatus s = read_status(db);
  const store::Json status = {{"store", path},
                              {"studies", store::json_rows(s.studies)},
                              {"failed_runs", store::json_rows(s.failed)},
                              {"running_runs", store::json_rows(s.running)}};
  fmt::print("{}\n", store::dump_json(status, 2));
}

void status(const std::string& path) {
  store::SqliteDb db = store::open_store_read_only(path);
  const StoreStatus s = read_status(db);
  fmt::print("{}\n", path);
  store::write_result(s.studies, store::OutputFormat::table, std::cout);
  if (!s.failed.rows.empty()) {
    fmt::print("\nfailed runs (--retry-failed runs them again):\n");
    store::write_result(s.failed, store::OutputFormat::table, std::cout);
  }
  if (!s.running.rows.empty()) {
    fmt::print("\nrunning runs (a lease not renewed by its expiry is taken over):\n");
    store::write_result(s.running, store::OutputFormat::table, std::cout);
  }
  print_shard_status(path, std::cout);
}

struct QueryOptions {
  std::string db, sql;
  bool csv = false, json = false;
  std::optional<double> timeout_s;
};

void query(const QueryOptions& o) {
  store::SqliteDb db = store::open_store_read_only(o.db);
  std::optional<store::ReadDeadline> deadline;
  if (o.timeout_s)
    deadline.emplace(db.handle(), std::chrono::milliseconds(
                                      static_cast<std::int64_t>(std::ceil(*o.timeout_s * 1000))));
  OutputFile out("-");
  try {
    store::write_query(db, o.sql, output_format(o.csv, o.json), out.stream());
    out.commit();
  } catch (const store::StoreError&) {
    if (deadline && deadline->timed_out())
      throw std::runtime_error(
          fmt::format("{}: the query ran longer than --timeout {} s and was "
                      "stopped; what it printed is incomplete",
                      o.db, *o.timeout_s));
    throw;
  }
}

struct ExportOptions {
  std::string db, table, output;
  bool force = false;
};

void export_command(const ExportOptions& o) {
  refuse_output_over_inputs(o.output, "-o", {o.db}, o.force);
  store::SqliteDb db = store::open_store_read_only(o.db);
  make_parent_folders(o.output);
  OutputFile out(o.output);
  store::export_table(db, o.table, out.stream());
  out.commit();
}

void merge(const std::string& out, const std::vector<std::string>& shards, bool json) {
  const std::vector<std::filesystem::path> paths(shards.begin(), shards.end());
  make_parent_folders(out);
  const store::MergeStats stats = store::merge_shards(out, paths);
  if (json) {
    fmt::print("{}\n", merge_stats_json(stats, out));
    return;
  }
  fmt::print("merged {} shard(s) into {}: {} run(s) added, {} newly done, {} newly failed\n",
             stats.shards, out, stats.runs_added, stats.runs_finished, stats.runs_failed);
}

struct SnapshotOptions {
  std::string db, run, output, colour = "grain";
  std::optional<std::int64_t> drop;
  int width_px = 1200;
  bool force = false;
};

struct StatusOptions {
  std::string db, run;
  bool csv = false, json = false;
};

// One run's drops so far; the line that says where they come from goes to stderr, so that
// the CSV or JSON on stdout stays clean.
void run_status(const StatusOptions& o) {
  store::SqliteDb db = store::open_store_read_only(o.db);
  const std::string run = resolve_run(db, o.run);
  const DropsSoFar drops = drops_so_far(db, run);
  fmt::print(stderr, "run {} ({}): {} of {} drops{}\n", run, drops.status,
             drops.records.rows.size(), drops.planned,
             drops.from_checkpoint ? ", from its latest checkpoint" : "");
  store::write_result(drops.records, output_format(o.csv, o.json), std::cout);
}

std::vector<std::int64_t> snapshot_drops(store::SqliteDb& db, const std::string& run) {
  store::Statement select =
      db.prepare("SELECT \"drop\" FROM snapshots WHERE run_id = ?1 ORDER BY \"drop\"");
  select.bind_all(std::string_view(run));
  std::vector<std::int64_t> drops;
  while (select.step()) drops.push_back(select.column_int(0));
  return drops;
}

void snapshot(const SnapshotOptions& o) {
  store::SqliteDb db = store::open_store_read_only(o.db);
  const std::string run = resolve_run(db, o.run);
  const std::vector<std::int64_t> drops = snapshot_drops(db, run);
  const bool have = o.drop && std::find(drops.begin(), drops.end(), *o.drop) != drops.end();
  if (!have) {
    const std::string listing =
        drops.empty() ? std::string("none (the study's snapshot drops decide which are stored)")
                      : fmt::format("{}", fmt::join(drops, ", "));
    if (!o.drop) {
      fmt::print("run {}: snapshots at drops {}\n", run, listing);
      return;
    }
    throw std::runtime_error(fmt::format("{}: run {} has no snapshot at drop {}; stored: {}", o.db,
                                         run, *o.drop, listing));
  }
  if (o.output.empty())
    throw std::runtime_error("snapshot: -o FILE (.png, .svg, .dump or .xyz) is required");
  refuse_output_over_inputs(o.output, "-o", {o.db}, o.force);
  store::Statement select =
      db.prepare("SELECT state FROM snapshots WHERE run_id = ?1 AND \"drop\" = ?2");
  select.bind_all(std::string_view(run), *o.drop);
  select.step();
  const PileSnapshot pile = store::decode_snapshot(select.column_blob(0));
  make_parent_folders(o.output);
  OutputFile out(o.output, OutputFile::Kind::by_path);
  std::optional<render::RenderError> error;
  if (render::dump_format_of(o.output)) {
    error = render::write_dump_frame(pile, out.write_path(), false);
  } else {
    render::PictureOptions picture;
    picture.width_px = o.width_px;
    picture.colour =
        o.colour == "speed" ? render::ColourMode::by_speed : render::ColourMode::by_grain;
    error = render::write_pile_picture(pile, out.write_path(), picture);
  }
  if (error) throw std::runtime_error(with_target_name(error->message, out));
  out.commit();
  fmt::print(stderr, "wrote {} (run {}, drop {})\n", o.output, run, *o.drop);
}

}  // namespace

void register_store_commands(CLI::App& app) {
  auto st = std::make_shared<StatusOptions>();
  auto* status_cmd = app.add_subcommand(
      "status", "Summarise the studies and runs of a store; with --run, one run's drops so far");
  status_cmd->add_option("db", st->db, "Result store (SQLite)")
      ->required()
      ->check(CLI::ExistingFile);
  auto* status_run =
      status_cmd
          ->add_option("--run", st->run,
                       "Run id or unique prefix: its drops so far, from the stored rows or, "
                       "while it runs or after an interruption, from its latest checkpoint")
          ->check(non_empty("a run id or a unique prefix of one"));
  auto* status_csv = status_cmd->add_flag("--csv", st->csv, "With --run: CSV")->needs(status_run);
  status_cmd
      ->add_flag("--json", st->json,
                 "JSON: with --run its drops; without, the whole store (studies, failed and "
                 "running runs)")
      ->excludes(status_csv);
  status_cmd->callback([st, status_run] {
    if (status_run->count() > 0)
      run_status(*st);
    else if (st->json)
      status_json(st->db);
    else
      status(st->db);
  });

  auto q = std::make_shared<QueryOptions>();
  auto* query_cmd = app.add_subcommand("query", "Run one read-only SQL statement on a store");
  query_cmd->add_option("db", q->db, "Result store (SQLite)")->required()->check(CLI::ExistingFile);
  query_cmd->add_option("sql", q->sql, "SQL (SELECT ...); statements that write are refused")
      ->required();
  auto* csv = query_cmd->add_flag("--csv", q->csv, "CSV instead of an aligned table");
  query_cmd->add_flag("--json", q->json, "JSON (an array of objects)")->excludes(csv);
  query_cmd
      ->add_option("--timeout", q->timeout_s,
                   "Stop the query after this many seconds (exit 1); Ctrl-C stops it too (130)")
      ->check(positive_number());
  query_cmd->callback([q] { query(*q); });

  auto e = std::make_shared<ExportOptions>();
  auto* export_cmd = app.add_subcommand("export", "Write a table or view of a store as CSV");
  export_cmd->add_option("db", e->db, "Result store (SQLite)")
      ->required()
      ->check(CLI::ExistingFile);
  export_cmd->add_option("table", e->table, "Table or view, e.g. drops, run_summary")->required();
  export_cmd->add_option("-o,--output", e->output,
                         "CSV file (default stdout), replaced only once complete; missing "
                         "folders are made");
  export_cmd->add_flag("--force", e->force,
                       "Write -o even over the store itself or another SQLite file");
  export_cmd->callback([e] { export_command(*e); });

  auto out = std::make_shared<std::string>();
  auto shards = std::make_shared<std::vector<std::string>>();
  auto merge_json = std::make_shared<bool>(false);
  auto* merge_cmd = app.add_subcommand(
      "merge", "Fold shard stores into one (idempotent: merging a shard again changes nothing)");
  merge_cmd->add_option("output", *out, "Merged store, created when missing")->required();
  merge_cmd->add_option("shards", *shards, "Shard stores")->required()->check(CLI::ExistingFile);
  merge_cmd->add_flag("--json", *merge_json, "The counts as one JSON object on stdout");
  merge_cmd->callback([out, shards, merge_json] { merge(*out, *shards, *merge_json); });

  auto s = std::make_shared<SnapshotOptions>();
  auto* snap_cmd = app.add_subcommand(
      "snapshot", "Draw a stored pile snapshot as PNG or SVG; without --drop, list the drops");
  snap_cmd->add_option("db", s->db, "Result store (SQLite)")->required()->check(CLI::ExistingFile);
  snap_cmd->add_option("--run", s->run, "Run id, or a unique prefix of it")
      ->required()
      ->check(non_empty("a run id or a unique prefix of one"));
  snap_cmd->add_option("--drop", s->drop, "Drop count of the snapshot")->check(integer_at_least(0));
  snap_cmd->add_option("-o,--output", s->output,
                       "Picture (.png, .svg) or particle dump (.dump, .lammpstrj: LAMMPS text; "
                       ".xyz, .extxyz: extended XYZ)");
  snap_cmd->add_flag("--force", s->force, "Write -o even over the store or another SQLite file");
  snap_cmd->add_option("--colour", s->colour, "Disk colours: grain or speed")
      ->check(CLI::IsMember({"grain", "speed"}));
  snap_cmd->add_option("--width", s->width_px, "Picture width in pixels")
      ->check(CLI::Range(render::min_picture_width_px, render::max_picture_width_px));
  snap_cmd->callback([s] { snapshot(*s); });
}

}  // namespace sandpile::cli
