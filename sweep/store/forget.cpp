// The runs to remove are collected in a temporary table, so every count and every DELETE is one
// statement over it, whatever the size of the study.
#include "sweep/store/forget.hpp"

#include <fmt/format.h>

#include "sweep/store/statement.hpp"

namespace sandpile::store {

namespace {

std::vector<std::string> column_texts(SqliteDb& db, std::string_view sql) {
  Statement select = db.prepare(sql);
  std::vector<std::string> out;
  while (select.step()) out.push_back(select.column_text(0));
  return out;
}

std::int64_t count(SqliteDb& db, std::string_view sql) {
  Statement select = db.prepare(sql);
  select.step();
  return select.column_int(0);
}

// The temporary tables forget_runs (to remove) and forget_shared (the study's runs kept).
void collect(SqliteDb& db, const ForgetTarget& target) {
  db.exec(
      "CREATE TEMP TABLE IF NOT EXISTS forget_runs (id TEXT PRIMARY KEY);"
      "CREATE TEMP TABLE IF NOT EXISTS forget_shared (id TEXT PRIMARY KEY);"
      "DELETE FROM forget_runs; DELETE FROM forget_shared;");
  if (target.kind == ForgetTarget::Kind::run) {
    Statement exists = db.prepare("SELECT 1 FROM runs WHERE id = ?1");
    exists.bind_all(target.name);
    if (!exists.step()) throw_store_error(db.path(), fmt::format("no run {}", target.name));
    db.prepare("INSERT INTO forget_runs VALUES (?1)").bind_all(target.name).run();
    return;
  }
  Statement exists = db.prepare("SELECT 1 FROM studies WHERE name = ?1");
  exists.bind_all(target.name);
  if (!exists.step()) {
    const auto names = column_texts(db, "SELECT name FROM studies ORDER BY name");
    std::string listing;
    for (const auto& n : names) listing += (listing.empty() ? "" : ", ") + n;
    throw_store_error(db.path(), fmt::format("no study '{}'; the studies are: {}", target.name,
                                             listing.empty() ? "none" : listing));
  }
  // Its runs that no other study lists, and those that only name it as their first study.
  db.prepare(
        "INSERT INTO forget_runs SELECT r.id FROM runs r WHERE "
        "(r.id IN (SELECT run_id FROM study_runs WHERE study = ?1) OR r.study = ?1) AND NOT "
        "EXISTS (SELECT 1 FROM study_runs o WHERE o.run_id = r.id AND o.study != ?1)")
      .bind_all(target.name)
      .run();
  db.prepare(
        "INSERT INTO forget_shared SELECT run_id FROM study_runs WHERE study = ?1 AND run_id NOT "
        "IN (SELECT id FROM forget_runs)")
      .bind_all(target.name)
      .run();
}

ForgetPlan describe(SqliteDb& db, const ForgetTarget& target, Clock::time_point now) {
  ForgetPlan plan;
  if (target.kind == ForgetTarget::Kind::study) plan.studies.push_back(target.name);
  plan.runs = column_texts(db, "SELECT id FROM temp.forget_runs ORDER BY id");
  plan.shared = column_texts(db, "SELECT id FROM temp.forget_shared ORDER BY id");
  Statement busy = db.prepare(
      "SELECT id FROM runs WHERE id IN (SELECT id FROM temp.forget_runs) AND status = 'running' "
      "AND lease_expires > ?1 ORDER BY id");
  busy.bind_all(unix_seconds(now));
  while (busy.step()) plan.busy.push_back(busy.column_text(0));
  const auto rows = [&](const char* table) {
    return count(db, fmt::format("SELECT count(*) FROM {} WHERE run_id IN (SELECT id FROM "
                                 "temp.forget_runs)",
                                 table));
  };
  plan.drops = rows("drops");
  plan.results = rows("results");
  plan.checkpoints = rows("checkpoints");
  plan.snapshots = rows("snapshots");
  plan.analyses = count(db,
                        "SELECT count(*) FROM analyses a WHERE EXISTS (SELECT 1 FROM "
                        "json_each(a.run_ids_json) j WHERE j.value IN (SELECT id FROM "
                        "temp.forget_runs))");
  return plan;
}

}  // namespace

ForgetPlan plan_forget(SqliteDb& db, const ForgetTarget& target, Clock::time_point now) {
  collect(db, target);
  return describe(db, target, now);
}

ForgetPlan forget(SqliteDb& db, const ForgetTarget& target, Clock::time_point now) {
  Transaction transaction(db);
  collect(db, target);
  ForgetPlan plan = describe(db, target, now);
  if (!plan.busy.empty()) {
    throw_store_error(db.path(),
                      fmt::format("run {} is running in a live process (its lease has not "
                                  "expired); stop it first; nothing was removed",
                                  plan.busy.front()));
  }
  // Children before parents: the writer connection enforces the foreign keys.
  db.exec(
      "DELETE FROM analyses WHERE EXISTS (SELECT 1 FROM json_each(analyses.run_ids_json) j "
      "WHERE j.value IN (SELECT id FROM temp.forget_runs));"
      "DELETE FROM drops WHERE run_id IN (SELECT id FROM temp.forget_runs);"
      "DELETE FROM results WHERE run_id IN (SELECT id FROM temp.forget_runs);"
      "DELETE FROM checkpoints WHERE run_id IN (SELECT id FROM temp.forget_runs);"
      "DELETE FROM snapshots WHERE run_id IN (SELECT id FROM temp.forget_runs);"
      "DELETE FROM study_runs WHERE run_id IN (SELECT id FROM temp.forget_runs);");
  if (target.kind == ForgetTarget::Kind::study) {
    db.prepare("DELETE FROM study_runs WHERE study = ?1").bind_all(target.name).run();
    // A kept run first registered by this study now names another study that lists it.
    db.prepare(
          "UPDATE runs SET study = (SELECT min(study) FROM study_runs o WHERE o.run_id = runs.id) "
          "WHERE study = ?1 AND id IN (SELECT id FROM temp.forget_shared)")
        .bind_all(target.name)
        .run();
  }
  db.exec("DELETE FROM runs WHERE id IN (SELECT id FROM temp.forget_runs);");
  if (target.kind == ForgetTarget::Kind::study) {
    db.prepare("DELETE FROM studies WHERE name = ?1").bind_all(target.name).run();
  }
  transaction.commit();
  db.exec("DROP TABLE temp.forget_runs; DROP TABLE temp.forget_shared;");
  return plan;
}

}  // namespace sandpile::store
