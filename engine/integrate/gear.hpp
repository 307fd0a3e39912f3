// Gear predictor–corrector for second-order equations (Allen & Tildesley, appendix E), on
// flat arrays of unknowns in terms of scaled derivatives r_k = dt^k/k! · d^k x/dt^k. The value
// and the velocity live in the caller's arrays (positions, velocities); r_2 … r_{q−1} here.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "engine/state/disk_range.hpp"
#include "engine/state/lanes.hpp"

namespace sandpile {

// Corrector coefficients for q values (SPEC 3).
template <int Q>
constexpr std::array<double, Q> gear_coefficients() {
  static_assert(Q >= 3 && Q <= 6, "Gear with 3 to 6 values");
  if constexpr (Q == 3) return {0.0, 1.0, 1.0};
  if constexpr (Q == 4) return {1.0 / 6, 5.0 / 6, 1.0, 1.0 / 3};
  if constexpr (Q == 5) return {19.0 / 120, 3.0 / 4, 1.0, 1.0 / 2, 1.0 / 12};
  if constexpr (Q == 6) return {3.0 / 16, 251.0 / 360, 1.0, 11.0 / 18, 1.0 / 6, 1.0 / 60};
}

// The higher scaled derivatives r_2 … r_{q−1} of n unknowns.
struct GearHistory {
  std::vector<std::vector<double>> higher;  // higher[k − 2][e]

  void resize(int values, std::size_t n) {
    higher.resize(static_cast<std::size_t>(values - 2));
    for (auto& h : higher) h.resize(n, 0.0);
  }
  // A disk that falls asleep restarts from rest: no stale higher derivatives when it wakes.
  void zero(std::size_t disk, std::size_t comps) {
    for (auto& h : higher)
      for (std::size_t c = 0; c < comps; ++c) h[disk * comps + c] = 0;
  }
  template <class Kept>
  void compact(const Kept& kept, std::size_t components) {
    for (auto& h : higher) {
      std::vector<double> out;
      out.reserve(kept.size() * components);
      for (auto k : kept)
        for (std::size_t c = 0; c < components; ++c)
          out.push_back(h[static_cast<std::size_t>(k) * components + c]);
      h = std::move(out);
    }
  }
};

// Calls f.template operator()<T>(e) for the first element e of each group of unknowns of the
// range: the two coordinates of a disk together when there are two per disk.
template <std::size_t Comps, class Range, class F>
void for_each_lane_group(const Range& range, F&& f) {
  static_assert(Comps == 1 || Comps == 2);
  if constexpr (Comps == 2)
    for_each_disk(range, [&](std::int32_t k) {
      f.template operator()<Lanes2>(2 * static_cast<std::size_t>(k));
    });
  else
    for_each_element(range, 1, [&](std::size_t e) { f.template operator()<double>(e); });
}

// Taylor predictor: r_k ← Σ_{j ≥ k} C(j, k) r_j, applied in place as repeated partial sums
// (the Pascal triangle), with additions only.
// Comps unknowns per disk: 2 for positions, 1 for angles.
template <int Q, std::size_t Comps, class Range>
void gear_predict(double* x, double* v, GearHistory& hist, const Range& range, double dt) {
  std::array<double*, Q> col{};
  for (int k = 2; k < Q; ++k)
    col[static_cast<std::size_t>(k)] = hist.higher[static_cast<std::size_t>(k - 2)].data();
  const double inv_dt = 1.0 / dt;
  for_each_lane_group<Comps>(range, [&]<class T>(std::size_t e) {
    std::array<T, Q> s;
    s[0] = load_lanes<T>(x + e);
    s[1] = load_lanes<T>(v + e) * dt;
    for (int k = 2; k < Q; ++k)
      s[static_cast<std::size_t>(k)] = load_lanes<T>(col[static_cast<std::size_t>(k)] + e);
    for (int k = 0; k < Q - 1; ++k)
      for (int j = Q - 2; j >= k; --j)
        s[static_cast<std::size_t>(j)] += s[static_cast<std::size_t>(j + 1)];
    store_lanes<T>(x + e, s[0]);
    store_lanes<T>(v + e, s[1] * inv_dt);
    for (int k = 2; k < Q; ++k)
      store_lanes<T>(col[static_cast<std::size_t>(k)] + e, s[static_cast<std::size_t>(k)]);
  });
}

// Corrector: Δ = a dt²/2 − r_2^p; r_k ← r_k^p + c_k Δ. accel<T>(e) is the acceleration of the
// unknowns from e on (as load_lanes) from the forces at the predicted positions and velocities.
template <int Q, std::size_t Comps, class Range, class Accel>
void gear_correct(double* x, double* v, GearHistory& hist, const Range& range, double dt,
                  Accel accel) {
  constexpr auto c = gear_coefficients<Q>();
  double* r2 = hist.higher[0].data();
  std::array<double*, Q> col{};
  for (int k = 2; k < Q; ++k)
    col[static_cast<std::size_t>(k)] = hist.higher[static_cast<std::size_t>(k - 2)].data();
  const double half_dt2 = 0.5 * dt * dt;
  const double c1_over_dt = c[1] / dt;
  for_each_lane_group<Comps>(range, [&]<class T>(std::size_t e) {
    const T delta = accel.template operator()<T>(e) * half_dt2 - load_lanes<T>(r2 + e);
    store_lanes<T>(x + e, load_lanes<T>(x + e) + c[0] * delta);
    store_lanes<T>(v + e, load_lanes<T>(v + e) + c1_over_dt * delta);
    for (int k = 2; k < Q; ++k) {
      double* h = col[static_cast<std::size_t>(k)] + e;
      store_lanes<T>(h, load_lanes<T>(h) + c[static_cast<std::size_t>(k)] * delta);
    }
  });
}

}  // namespace sandpile
