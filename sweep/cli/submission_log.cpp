// Lines look like "2026-12-19T19:04:05Z array=12 merge=13 shards=0-3 of 4".
#include "sweep/cli/submission_log.hpp"

#include <fmt/format.h>

#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sandpile::cli {

void append_submission(const SlurmLayout& layout, const Submission& s) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::string line = fmt::format("{:04d}-{:02d}-{:02d}T{:02d}:{:02d}:{:02d}Z", utc.tm_year + 1900,
                                 utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec);
  if (!s.array.empty()) line += " array=" + s.array;
  if (!s.merge.empty()) line += " merge=" + s.merge;
  if (!s.mpi.empty()) line += " mpi=" + s.mpi;
  if (!s.shards.empty()) line += " shards=" + s.shards;
  std::ofstream out(layout.submissions(), std::ios::app);
  out << line << '\n';
  if (!out.flush()) {
    throw std::runtime_error(fmt::format("cannot write '{}'", layout.submissions().string()));
  }
}

std::vector<std::string> last_submission_jobs(const SlurmLayout& layout) {
  std::ifstream in(layout.submissions());
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  std::vector<std::string> ids;
  std::istringstream words(last);
  for (std::string word; words >> word;) {
    for (const std::string_view key : {"array=", "merge=", "mpi="}) {
      if (word.starts_with(key)) ids.push_back(word.substr(key.size()));
    }
  }
  return ids;
}

}  // namespace sandpile::cli
