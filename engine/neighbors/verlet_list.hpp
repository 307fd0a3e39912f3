// Candidate contact pairs within r_i + r_j + skin, found through a cell grid and kept until
// some disk has moved more than half the skin: O(N) per rebuild, and most steps only check
// displacements. Pairs with platform disks are listed separately, for PlatformContact.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "engine/state/disk_range.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

class WorkerTeam;

struct PairList {
  std::vector<std::int32_t> first, second;
  std::vector<double> effective_mass;  // kg, m_i m_j/(m_i + m_j), computed once per rebuild
  std::size_t size() const { return first.size(); }
  void clear() {
    first.clear();
    second.clear();
    effective_mass.clear();
  }
};

// Disk k against platform disk p; the platform is fixed, so m_eff = m_k (SPEC 2.5).
struct PlatformPairList {
  std::vector<std::int32_t> disk, platform;
  std::size_t size() const { return disk.size(); }
  void clear() {
    disk.clear();
    platform.clear();
  }
};

class VerletList {
 public:
  explicit VerletList(double skin_m) : skin_(skin_m) {}

  // Rebuilds when forced, when the disk count changed, or when a disk of `moving` moved more
  // than half the skin since the last build. Returns true on a rebuild. `moving` is AllDisks,
  // or with sleeping the awake disks (ListedDisks): only they can move, and pairs of two disks
  // outside the set are left out. A team of several threads shares the displacement check.
  template <class Moving>
  bool update(const World& world, bool with_platform, const Moving& moving,
              WorkerTeam* team = nullptr);
  void invalidate() { valid_ = false; }

  // Sleeping, between rebuilds, at a cost of the disks concerned rather than of all N:
  // grains fell asleep, so the pairs that now join two sleeping disks (and the platform pairs
  // of sleeping disks) go; …
  void drop_sleeping(const ListedDisks& awake);
  // … disks woke, so their pairs with disks that were asleep until now come in, found through
  // the grid of the last build (a sleeping disk has not moved since, and the pair test uses the
  // build's positions, as a rebuild would). `awake` is the set after the wake.
  void add_woken(const World& world, bool with_platform, const std::vector<std::int32_t>& woken,
                 const ListedDisks& awake);
  // A sleeping disk is a fixed body to an awake one, as the platform is: m_eff of such a pair
  // is the awake disk's mass (SPEC 2.5), not the reduced mass of two free disks. Called after
  // every change of the awake set; O(pairs).
  void set_fixed_body_masses(const World& world, const ListedDisks& awake);

  const PairList& pairs() const { return pairs_; }
  const PlatformPairList& platform_pairs() const { return platform_pairs_; }
  std::int64_t rebuilds() const { return rebuilds_; }
  // Changes whenever the disk pairs may have changed (a build, a sleep, a wake): what a copy
  // of their layout (engine/neighbors/pair_adjacency.hpp) checks before it is reused.
  std::uint64_t pairs_version() const { return pairs_version_; }
  double skin() const { return skin_; }
  // False when the last update() met a NaN or infinite position.
  bool positions_finite() const { return finite_; }
  // Its state, for a checkpoint taken inside a drop (engine/protocol/simulation_state.hpp):
  // the lists and the grid of the last build, so that the pairs keep their order (the order
  // of the force sums) and the next rebuild comes at the same step. Between drops the lists
  // are built afresh anyway, as every new grain forces a build.
  void save(class ByteWriter& out) const;
  void load(class ByteReader& in);

  // Heap bytes held by the lists and the cell grid.
  std::size_t memory_bytes() const {
    return sizeof(double) * static_cast<std::size_t>(reference_.size()) +
           sizeof(std::int32_t) *
               (pairs_.first.capacity() + pairs_.second.capacity() +
                platform_pairs_.disk.capacity() + platform_pairs_.platform.capacity() +
                cell_start_.capacity() + cell_disks_.capacity() + disk_cell_.capacity()) +
           sizeof(double) * pairs_.effective_mass.capacity();
  }

 private:
  void rebuild(const World& world, bool with_platform, const AllDisks& all);
  void rebuild(const World& world, bool with_platform, const ListedDisks& awake);
  // Bins every disk into the grid; false when a position is not finite.
  bool bin(const World& world);
  template <class Keep>
  void search_grid(const World& world, Keep&& keep);
  void add_platform_pairs(const World& world, std::int32_t k);
  void add_pair(const World& world, std::int32_t i, std::int32_t j);
  // Adds (k, j) for the disks j in k's cell and the eight around it for which want(j) holds.
  template <class Want>
  void search_around(const World& world, std::int32_t k, Want&& want);
  template <class V, class Archive>
  static void describe(V& v, Archive& a);

  double skin_;
  bool valid_ = false;
  bool finite_ = true;
  std::int64_t rebuilds_ = 0;
  std::uint64_t pairs_version_ = 0;
  std::vector<double> slice_worst_;  // scratch of update() with a team
  Eigen::Matrix2Xd reference_;
  PairList pairs_;
  PlatformPairList platform_pairs_;
  std::vector<std::int32_t> cell_start_, cell_disks_, disk_cell_;
  std::int64_t nx_ = 0, ny_ = 0;          // the grid of the last build
  std::vector<std::uint8_t> woken_flag_;  // scratch of add_woken
};

}  // namespace sandpile
