#include "engine/neighbors/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/parallel/worker_team.hpp"
#include "engine/state/byte_codec.hpp"

namespace sandpile {

template <class Moving>
bool VerletList::update(const World& world, bool with_platform, const Moving& moving,
                        WorkerTeam* team) {
  const auto& x = world.disks.position;
  bool need = !valid_ || x.cols() != reference_.cols();
  if (!need) {
    const double limit = 0.25 * skin_ * skin_;
    auto worst_of = [&](const auto& range) {
      double worst = 0;
      for_each_disk(range, [&](std::int32_t k) {
        worst = std::max(worst, (x.col(k) - reference_.col(k)).squaredNorm());
      });
      return worst;
    };
    double worst = 0;
    if (team == nullptr || !team->shares(moving.size())) {
      worst = worst_of(moving);
    } else {
      // A maximum is the same in any order, so the slices give the serial loop's value.
      slice_worst_.assign(static_cast<std::size_t>(team->size()), 0.0);
      team->run(moving.size(), [&](std::size_t b, std::size_t e, int s) {
        slice_worst_[static_cast<std::size_t>(s)] = worst_of(slice_of(moving, b, e));
      });
      for (const double w : slice_worst_) worst = std::max(worst, w);
    }
    // NaN compares false everywhere: catch it here, where every position is read anyway.
    finite_ = std::isfinite(worst);
    need = !(worst <= limit);
  }
  if (!need) return false;
  rebuild(world, with_platform, moving);
  return true;
}

bool VerletList::bin(const World& world) {
  const auto& d = world.disks;
  const auto n = d.size();
  reference_ = d.position;
  valid_ = true;
  ++rebuilds_;
  ++pairs_version_;
  pairs_.clear();
  platform_pairs_.clear();
  finite_ = d.position.allFinite();
  if (n == 0 || !finite_) return false;

  const double r_max = d.radius.maxCoeff();
  const Eigen::Vector2d lo = d.position.rowwise().minCoeff();
  const Eigen::Vector2d hi = d.position.rowwise().maxCoeff();
  // Cells no smaller than the largest cutoff; larger when the disks are spread over a huge
  // area, so that the grid never outgrows a few cells per disk.
  const double area = (hi - lo).prod();
  double cell = 2 * r_max + skin_;
  const double budget = 4.0 * n + 1024.0;
  cell = std::max(
      {cell, std::sqrt(area / budget), (hi.x() - lo.x()) / budget, (hi.y() - lo.y()) / budget});
  const auto nx = static_cast<std::int64_t>((hi.x() - lo.x()) / cell) + 1;
  const auto ny = static_cast<std::int64_t>((hi.y() - lo.y()) / cell) + 1;
  const auto cells = nx * ny;
  nx_ = nx;
  ny_ = ny;

  cell_start_.assign(static_cast<std::size_t>(cells + 1), 0);
  disk_cell_.resize(static_cast<std::size_t>(n));
  for (std::int32_t k = 0; k < n; ++k) {
    const auto cx = static_cast<std::int64_t>((d.position(0, k) - lo.x()) / cell);
    const auto cy = static_cast<std::int64_t>((d.position(1, k) - lo.y()) / cell);
    const auto c = static_cast<std::int32_t>(cy * nx + cx);
    disk_cell_[static_cast<std::size_t>(k)] = c;
    ++cell_start_[static_cast<std::size_t>(c) + 1];
  }
  for (std::int64_t c = 0; c < cells; ++c)
    cell_start_[static_cast<std::size_t>(c + 1)] += cell_start_[static_cast<std::size_t>(c)];
  cell_disks_.resize(static_cast<std::size_t>(n));
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::int32_t k = 0; k < n; ++k)
    cell_disks_[static_cast<std::size_t>(
        fill[static_cast<std::size_t>(disk_cell_[static_cast<std::size_t>(k)])]++)] = k;
  return true;
}

// Every pair of disks within reach, through the grid with a half stencil (each unordered pair
// of cells visited once), for which keep(i, j) holds.
template <class Keep>
void VerletList::search_grid(const World& world, Keep&& keep) {
  constexpr std::int64_t stencil[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  auto consider = [&](std::int32_t i, std::int32_t j) {
    if (keep(i, j)) add_pair(world, i, j);
  };
  for (std::int64_t cy = 0; cy < ny_; ++cy)
    for (std::int64_t cx = 0; cx < nx_; ++cx) {
      const auto c = static_cast<std::size_t>(cy * nx_ + cx);
      const auto b = cell_start_[c], e = cell_start_[c + 1];
      for (auto a = b; a < e; ++a)
        for (auto a2 = a + 1; a2 < e; ++a2)
          consider(cell_disks_[static_cast<std::size_t>(a)],
                   cell_disks_[static_cast<std::size_t>(a2)]);
      for (const auto& s : stencil) {
        const auto ox = cx + s[0], oy = cy + s[1];
        if (ox < 0 || ox >= nx_ || oy >= ny_) continue;
        const auto o = static_cast<std::size_t>(oy * nx_ + ox);
        for (auto a = b; a < e; ++a)
          for (auto a2 = cell_start_[o]; a2 < cell_start_[o + 1]; ++a2)
            consider(cell_disks_[static_cast<std::size_t>(a)],
                     cell_disks_[static_cast<std::size_t>(a2)]);
      }
    }
}

void VerletList::rebuild(const World& world, bool with_platform, const AllDisks&) {
  if (!bin(world)) return;
  search_grid(world, [](std::int32_t, std::int32_t) { return true; });
  if (with_platform && world.platform)
    for (std::int32_t k = 0; k < world.disks.size(); ++k) add_platform_pairs(world, k);
}

void VerletList::rebuild(const World& world, bool with_platform, const ListedDisks& awake) {
  if (!bin(world)) return;
  const auto n = world.disks.size();
  if (static_cast<std::int32_t>(awake.list->size()) < n) {
    // Only pairs with an awake disk are wanted: search around the awake disks alone, so a
    // rebuild costs the binning of N disks plus the neighbours of the awake ones, and a heap of
    // sleepers is never searched pair by pair. (With nobody asleep the grid search lists the
    // pairs in the same order as a scene without sleeping.)
    for (const auto k : *awake.list) {
      search_around(world, k, [&](std::int32_t j) {
        // Two awake disks: listed once, from the smaller index.
        return j != k && (!awake.contains(j) || k < j);
      });
      if (with_platform && world.platform) add_platform_pairs(world, k);
    }
  } else {
    search_grid(world, [&](std::int32_t i, std::int32_t j) {
      return awake.contains(i) || awake.contains(j);
    });
    if (with_platform && world.platform)
      for (std::int32_t k = 0; k < n; ++k)
        if (awake.contains(k)) add_platform_pairs(world, k);  // a sleeping disk feels no force
  }
  set_fixed_body_masses(world, awake);
}

template <class Want>
void VerletList::search_around(const World& world, std::int32_t k, Want&& want) {
  const auto c = disk_cell_[static_cast<std::size_t>(k)];
  const auto cx = c % nx_, cy = c / nx_;
  for (auto oy = std::max<std::int64_t>(0, cy - 1); oy <= std::min(ny_ - 1, cy + 1); ++oy)
    for (auto ox = std::max<std::int64_t>(0, cx - 1); ox <= std::min(nx_ - 1, cx + 1); ++ox) {
      const auto o = static_cast<std::size_t>(oy * nx_ + ox);
      for (auto a = cell_start_[o]; a < cell_start_[o + 1]; ++a) {
        const auto j = cell_disks_[static_cast<std::size_t>(a)];
        if (want(j)) add_pair(world, k, j);
      }
    }
}

void VerletList::add_pair(const World& world, std::int32_t i, std::int32_t j) {
  const auto& d = world.disks;
  const double cutoff = d.radius[i] + d.radius[j] + skin_;
  if ((reference_.col(i) - reference_.col(j)).squaredNorm() < cutoff * cutoff) {
    pairs_.first.push_back(i);
    pairs_.second.push_back(j);
    pairs_.effective_mass.push_back(1.0 / (d.inv_mass[i] + d.inv_mass[j]));
  }
}

void VerletList::add_platform_pairs(const World& world, std::int32_t k) {
  const auto& d = world.disks;
  const auto& p = *world.platform;
  const auto& px = p.x();
  const auto& pr = p.radius();
  const double x = reference_(0, k), y = reference_(1, k), r = d.radius[k];
  const double reach = r + p.max_radius() + skin_;
  if (y > reach) return;  // platform centres lie on y = 0
  for (auto q = p.lower_index(x - reach); q < px.size() && px[q] <= x + reach; ++q) {
    const double cutoff = r + pr[q] + skin_;
    const double dx = x - px[q];
    if (dx * dx + y * y < cutoff * cutoff) {
      platform_pairs_.disk.push_back(k);
      platform_pairs_.platform.push_back(static_cast<std::int32_t>(q));
    }
  }
}

void VerletList::set_fixed_body_masses(const World& world, const ListedDisks& awake) {
  if (!valid_) return;  // the next rebuild sets them
  const auto& d = world.disks;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto i = pairs_.first[p], j = pairs_.second[p];
    const bool si = !awake.contains(i);
    const bool sj = !awake.contains(j);
    pairs_.effective_mass[p] = si   ? d.mass[j]
                               : sj ? d.mass[i]
                                    : 1.0 / (d.inv_mass[i] + d.inv_mass[j]);
  }
}

void VerletList::drop_sleeping(const ListedDisks& awake) {
  if (!valid_) return;
  ++pairs_version_;
  std::size_t out = 0;
  for (std::size_t p = 0; p < pairs_.size(); ++p) {
    const auto i = pairs_.first[p], j = pairs_.second[p];
    if (!awake.contains(i) && !awake.contains(j)) continue;
    pairs_.first[out] = i;
    pairs_.second[out] = j;
    pairs_.effective_mass[out] = pairs_.effective_mass[p];
    ++out;
  }
  pairs_.first.resize(out);
  pairs_.second.resize(out);
  pairs_.effective_mass.resize(out);
  out = 0;
  for (std::size_t p = 0; p < platform_pairs_.size(); ++p) {
    if (!awake.contains(platform_pairs_.disk[p])) continue;
    platform_pairs_.disk[out] = platform_pairs_.disk[p];
    platform_pairs_.platform[out] = platform_pairs_.platform[p];
    ++out;
  }
  platform_pairs_.disk.resize(out);
  platform_pairs_.platform.resize(out);
}

void VerletList::add_woken(const World& world, bool with_platform,
                           const std::vector<std::int32_t>& woken, const ListedDisks& awake) {
  // A build that has not happened yet, or is due (new disks), finds the pairs by itself.
  if (!valid_ || world.disks.size() != reference_.cols()) return;
  ++pairs_version_;
  woken_flag_.resize(static_cast<std::size_t>(world.disks.size()), 0);  // all zero between calls
  for (const auto k : woken) woken_flag_[static_cast<std::size_t>(k)] = 1;
  for (const auto k : woken) {
    search_around(world, k, [&](std::int32_t j) {
      // Pairs with disks awake all along are listed already; a pair of two woken disks is
      // added once.
      const bool j_woken = woken_flag_[static_cast<std::size_t>(j)] != 0;
      return j != k && (!awake.contains(j) || j_woken) && !(j_woken && j < k);
    });
    if (with_platform && world.platform) add_platform_pairs(world, k);
  }
  for (const auto k : woken) woken_flag_[static_cast<std::size_t>(k)] = 0;
}

template <class V, class Archive>
void VerletList::describe(V& v, Archive& a) {
  a.tag(0x5645524Cu);  // "VERL"
  a.value(v.valid_);
  a.value(v.finite_);
  a.value(v.rebuilds_);
  a.eigen(v.reference_);
  a.vector(v.pairs_.first);
  a.vector(v.pairs_.second);
  a.vector(v.pairs_.effective_mass);
  a.vector(v.platform_pairs_.disk);
  a.vector(v.platform_pairs_.platform);
  a.vector(v.cell_start_);
  a.vector(v.cell_disks_);
  a.vector(v.disk_cell_);
  a.value(v.nx_);
  a.value(v.ny_);
}

void VerletList::save(ByteWriter& out) const {
  SaveArchive a(out);
  describe(*this, a);
}

void VerletList::load(ByteReader& in) {
  LoadArchive a(in);
  describe(*this, a);
  ++pairs_version_;  // the pairs changed under any copy of their layout this list had
}

template bool VerletList::update(const World&, bool, const AllDisks&, WorkerTeam*);
template bool VerletList::update(const World&, bool, const ListedDisks&, WorkerTeam*);

}  // namespace sandpile
