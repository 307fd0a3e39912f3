// Which disks (and grains) a loop visits: all of them, or only the awake ones of a scene with
// sleeping (Box2D's awake set). Loops take the range as a type, so scenes without sleeping
// keep their plain loops and no stage is handed a pointer that may be null.
#pragma once

#include <cstdint>
#include <type_traits>
#include <vector>

namespace sandpile {

struct AllDisks {
  std::int32_t count;
  bool contains(std::int32_t) const { return true; }
  std::size_t size() const { return static_cast<std::size_t>(count); }
};

// The listed disks; `left_out` flags, per disk, those not in the list (the sleeping ones).
struct ListedDisks {
  const std::vector<std::int32_t>* list;
  const std::vector<std::uint8_t>* left_out = nullptr;
  bool contains(std::int32_t k) const { return !(*left_out)[static_cast<std::size_t>(k)]; }
  std::size_t size() const { return list->size(); }
};

// A slice of a range for one thread of a WorkerTeam (engine/parallel/worker_team.hpp): a
// contiguous block of disks [first, last), or a piece of the awake list.
struct DiskInterval {
  std::int32_t first, last;
  bool contains(std::int32_t k) const { return k >= first && k < last; }
  std::size_t size() const { return static_cast<std::size_t>(last - first); }
};

struct ListedSlice {
  const std::int32_t* first;
  const std::int32_t* last;
  std::size_t size() const { return static_cast<std::size_t>(last - first); }
};

// Items [begin, end) of a range, as a slice.
inline DiskInterval slice_of(const AllDisks&, std::size_t begin, std::size_t end) {
  return {static_cast<std::int32_t>(begin), static_cast<std::int32_t>(end)};
}
inline ListedSlice slice_of(const ListedDisks& r, std::size_t begin, std::size_t end) {
  return {r.list->data() + begin, r.list->data() + end};
}

struct AllGrains {
  std::int32_t count;
};

struct ListedGrains {
  const std::vector<std::int32_t>* list;
};

// Whether a range is every disk, so that a loop may be written over whole arrays.
template <class R>
inline constexpr bool covers_all_disks = std::is_same_v<std::decay_t<R>, AllDisks>;

template <class F>
inline void for_each_disk(const AllDisks& r, F&& f) {
  for (std::int32_t k = 0; k < r.count; ++k) f(k);
}

template <class F>
inline void for_each_disk(const ListedDisks& r, F&& f) {
  for (const auto k : *r.list) f(k);
}

template <class F>
inline void for_each_disk(const DiskInterval& r, F&& f) {
  for (std::int32_t k = r.first; k < r.last; ++k) f(k);
}

template <class F>
inline void for_each_disk(const ListedSlice& r, F&& f) {
  for (const auto* k = r.first; k != r.last; ++k) f(*k);
}

// Elements of per-disk arrays with `comps` components each (2 for positions, 1 for spins).
template <class F>
inline void for_each_element(const AllDisks& r, std::size_t comps, F&& f) {
  const auto n = static_cast<std::size_t>(r.count) * comps;
  for (std::size_t e = 0; e < n; ++e) f(e);
}

template <class F>
inline void for_each_element(const ListedDisks& r, std::size_t comps, F&& f) {
  for (const auto k : *r.list)
    for (std::size_t c = 0; c < comps; ++c) f(static_cast<std::size_t>(k) * comps + c);
}

template <class F>
inline void for_each_element(const DiskInterval& r, std::size_t comps, F&& f) {
  const auto last = static_cast<std::size_t>(r.last) * comps;
  for (std::size_t e = static_cast<std::size_t>(r.first) * comps; e < last; ++e) f(e);
}

template <class F>
inline void for_each_element(const ListedSlice& r, std::size_t comps, F&& f) {
  for (const auto* k = r.first; k != r.last; ++k)
    for (std::size_t c = 0; c < comps; ++c) f(static_cast<std::size_t>(*k) * comps + c);
}

}  // namespace sandpile
