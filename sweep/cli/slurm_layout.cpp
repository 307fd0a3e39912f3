// Shard store names carry the shard count, parsed back here.
#include "sweep/cli/slurm_layout.hpp"

#include <fmt/format.h>

#include <charconv>
#include <set>
#include <stdexcept>
#include <string_view>

namespace sandpile::cli {

namespace {

// "shard-0003-of-0016.sqlite" -> {3, 16}.
std::optional<std::pair<std::int64_t, std::int64_t>> parse_shard_name(std::string_view name) {
  constexpr std::string_view prefix = "shard-", middle = "-of-", suffix = ".sqlite";
  if (!name.starts_with(prefix) || !name.ends_with(suffix)) return std::nullopt;
  name = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  const auto split = name.find(middle);
  if (split == std::string_view::npos) return std::nullopt;
  const auto number = [](std::string_view text) -> std::optional<std::int64_t> {
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc{} || end != text.data() + text.size()) {
      return std::nullopt;
    }
    return value;
  };
  const auto index = number(name.substr(0, split));
  const auto count = number(name.substr(split + middle.size()));
  if (!index || !count || *index < 0 || *index >= *count) return std::nullopt;
  return std::pair{*index, *count};
}

}  // namespace

SlurmLayout::SlurmLayout(const std::filesystem::path& db)
    : db_(std::filesystem::absolute(db)),
      folder_(db_.parent_path() / (db_.stem().string() + ".slurm")) {}

std::filesystem::path SlurmLayout::shard_store(std::int64_t index, std::int64_t count) const {
  return folder_ / fmt::format("shard-{:04d}-of-{:04d}.sqlite", index, count);
}

std::string SlurmLayout::shard_store_pattern(std::int64_t count) {
  return fmt::format("shard-*-of-{:04d}.sqlite", count);
}

std::optional<std::int64_t> SlurmLayout::existing_shard_count() const {
  std::set<std::int64_t> counts;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder_, error)) {
    if (const auto shard = parse_shard_name(entry.path().filename().string())) {
      counts.insert(shard->second);
    }
  }
  if (counts.empty()) return std::nullopt;
  if (counts.size() > 1) {
    throw std::runtime_error(fmt::format(
        "{}: holds shard stores of {} different shard counts ({}, {}, ...); keep the one split "
        "the study was submitted with and move the others away",
        folder_.string(), counts.size(), *counts.begin(), *std::next(counts.begin())));
  }
  return *counts.begin();
}

std::vector<std::filesystem::path> SlurmLayout::existing_shard_stores(std::int64_t count) const {
  std::vector<std::filesystem::path> stores;
  for (std::int64_t i = 0; i < count; ++i) {
    if (std::filesystem::exists(shard_store(i, count))) stores.push_back(shard_store(i, count));
  }
  return stores;
}

}  // namespace sandpile::cli
