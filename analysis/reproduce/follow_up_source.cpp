#include "analysis/reproduce/follow_up_source.hpp"

#include <filesystem>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "engine/scene/scene_error.hpp"

namespace sandpile::reproduce {

FollowUpSection follow_up_unavailable(const FollowUpStudy& study, std::size_t planned,
                                      const std::string& why) {
  FollowUpSection s;
  s.id = study.id;
  s.heading = std::string(study.title);
  s.planned = planned;
  s.body = fmt::format("Study `studies/paper/why/{}.toml`, store `{}`: {}.\n", study.key,
                       follow_up_store_name(study), why);
  return s;
}

FollowUpSection follow_up_not_run(const FollowUpStudy& study) {
  FollowUpSection s;
  s.id = study.id;
  s.heading = std::string(study.title);
  s.not_run = true;
  std::vector<std::string_view> files{study.key};
  files.insert(files.end(), study.more_study_files.begin(), study.more_study_files.end());
  for (const auto& f : files)
    s.body += fmt::format(
        "Not yet run: `studies/paper/why/{0}.toml`, `build/sandpile run studies/paper/why/{0}.toml "
        "--db {1}`.\n",
        f, follow_up_store_name(study));
  return s;
}

std::variant<FollowUpSource, FollowUpSection> open_follow_up(const FollowUpContext& ctx,
                                                             const FollowUpStudy& study) {
  FollowUpSource source;
  try {
    source.plan = sweep::load_study(follow_up_study_file(ctx.studies_dir, study).string());
  } catch (const SceneError& e) {
    return follow_up_unavailable(study, 0,
                                 fmt::format("the study file cannot be read ({})", e.what()));
  }
  const auto planned = source.plan.runs.size();
  const auto store = follow_up_store(ctx.why_dir, study);
  if (!std::filesystem::exists(store))
    return follow_up_unavailable(
        study, planned,
        fmt::format("the store is not in the repository yet, so none of its {} runs is reported",
                    planned));
  auto reader = analysis::db::ResultsReader::open(store);
  if (!reader) return follow_up_unavailable(study, planned, reader.error().message);
  source.reader.emplace(std::move(*reader));
  return source;
}

}  // namespace sandpile::reproduce
