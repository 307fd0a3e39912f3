// `sandpile forget DB --study NAME | --run PREFIX [--yes]`: removes a study (its runs that no
// other study lists) or one run, with every row of theirs, in one transaction. Without --yes
// it says what it would remove and changes nothing (exit 5, exit_codes.hpp).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "sweep/cli/commands.hpp"
#include "sweep/cli/exit_codes.hpp"
#include "sweep/cli/resolve_run.hpp"
#include "sweep/cli/subcommand.hpp"
#include "sweep/store/forget.hpp"
#include "sweep/store/schema.hpp"

namespace sandpile::cli {

namespace {

struct ForgetOptions {
  std::string db, study, run;
  bool yes = false;
};

std::string listing(const std::vector<std::string>& ids) {
  constexpr std::size_t shown = 6;
  std::string text;
  for (std::size_t k = 0; k < ids.size() && k < shown; ++k)
    text += (k ? ", " : "") + ids[k].substr(0, 12);
  if (ids.size() > shown) text += fmt::format(", … {} more", ids.size() - shown);
  return text;
}

std::string plan_text(const store::ForgetPlan& plan) {
  std::string text;
  if (!plan.studies.empty()) text += fmt::format("study '{}', ", plan.studies.front());
  text += fmt::format(
      "{} run(s) ({}) with {} drop rows, {} results, {} checkpoints, {} snapshots and {} "
      "cached analyses",
      plan.runs.size(), listing(plan.runs), plan.drops, plan.results, plan.checkpoints,
      plan.snapshots, plan.analyses);
  if (!plan.shared.empty()) {
    text += fmt::format("; {} run(s) another study also lists stay ({})", plan.shared.size(),
                        listing(plan.shared));
  }
  return text;
}

void forget(const ForgetOptions& o) {
  store::ForgetTarget target;
  if (!o.study.empty()) {
    target = {store::ForgetTarget::Kind::study, o.study};
  } else {
    store::SqliteDb reader = store::open_store_read_only(o.db);
    target = {store::ForgetTarget::Kind::run, resolve_run(reader, o.run)};
  }
  if (!o.yes) {
    store::SqliteDb reader = store::open_store_read_only(o.db);
    const store::ForgetPlan plan = store::plan_forget(reader, target, store::Clock::now());
    fmt::print("{}: would remove {}. Nothing was changed; add --yes to remove them\n", o.db,
               plan_text(plan));
    if (!plan.busy.empty()) {
      fmt::print("(run {} is running in a live process: stop it first)\n",
                 plan.busy.front().substr(0, 12));
    }
    throw CLI::RuntimeError(exit_code::not_confirmed);
  }
  store::SqliteDb db = store::open_store(o.db);
  const store::ForgetPlan plan = store::forget(db, target);
  fmt::print("{}: removed {}\n", o.db, plan_text(plan));
}

}  // namespace

void register_forget_command(CLI::App& app) {
  const auto [cmd, o] = add_subcommand_with<ForgetOptions>(
      app, "forget",
      "Remove a study (with its runs no other study lists) or one run from a store, with all "
      "their rows, in one transaction; without --yes, only say what would be removed (exit 5)",
      [](const ForgetOptions& options) {
        if (options.study.empty() && options.run.empty())
          throw CLI::RequiredError("forget needs --study NAME or --run PREFIX");
        forget(options);
      });
  cmd->add_option("db", o->db, "Result store (SQLite)")->required()->check(CLI::ExistingFile);
  auto* study = cmd->add_option("--study", o->study, "Study name ([study] name)");
  auto* run = cmd->add_option("--run", o->run, "Run id, or a unique prefix of it");
  study->excludes(run);
  run->excludes(study);
  for (auto* option : {study, run}) {
    option->check(CLI::Validator(
        [](std::string& value) {
          return value.empty() ? std::string("must not be empty") : std::string();
        },
        "NONEMPTY"));
  }
  cmd->add_flag("--yes", o->yes, "Remove them (without: only list what would be removed)");
}

}  // namespace sandpile::cli
