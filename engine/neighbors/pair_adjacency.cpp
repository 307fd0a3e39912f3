#include "engine/neighbors/pair_adjacency.hpp"

#include "engine/neighbors/verlet_list.hpp"

namespace sandpile {

void PairAdjacency::build(const PairList& pairs, std::int32_t disks, std::uint64_t version) {
  const auto n = static_cast<std::size_t>(disks);
  const auto np = pairs.size();
  start.assign(n + 1, 0);
  for (std::size_t p = 0; p < np; ++p) {
    ++start[static_cast<std::size_t>(pairs.first[p]) + 1];
    ++start[static_cast<std::size_t>(pairs.second[p]) + 1];
  }
  for (std::size_t k = 0; k < n; ++k) start[k + 1] += start[k];
  entry.resize(2 * np);
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t p = 0; p < np; ++p) {
    const auto code = static_cast<std::int32_t>(p << 1);
    entry[static_cast<std::size_t>(fill[static_cast<std::size_t>(pairs.first[p])]++)] = code;
    entry[static_cast<std::size_t>(fill[static_cast<std::size_t>(pairs.second[p])]++)] = code | 1;
  }
  built_for = version;
}

}  // namespace sandpile
