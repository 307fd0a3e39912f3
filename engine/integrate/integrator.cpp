#include "engine/integrate/integrator.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace sandpile {

IntegratorChoice IntegratorChoice::parse(std::string_view name, int rotation_values) {
  IntegratorChoice c;
  c.rotation_values = rotation_values;
  if (name == "verlet") {
    c.kind = IntegratorKind::verlet;
    return c;
  }
  if (name.size() == 5 && name.substr(0, 4) == "gear" && name[4] >= '3' && name[4] <= '6') {
    c.translation_values = name[4] - '0';
    if (rotation_values < 3 || rotation_values > 6)
      throw std::invalid_argument(
          fmt::format("rotation Gear needs 3 to 6 values, got {}", rotation_values));
    return c;
  }
  throw std::invalid_argument(
      fmt::format("unknown integrator '{}': expected gear3, gear4, gear5, gear6 or verlet", name));
}

std::string IntegratorChoice::name() const {
  return kind == IntegratorKind::verlet ? "verlet" : fmt::format("gear{}", translation_values);
}

Integrator::Integrator(IntegratorChoice choice, double dt_s) : choice_(choice), dt_(dt_s) {
  if (!(dt_s > 0)) throw std::invalid_argument("time step must be positive");
}

void Integrator::resize(std::int32_t disks, bool with_spins) {
  if (choice_.kind != IntegratorKind::gear) return;
  const auto n = static_cast<std::size_t>(disks);
  translation_.resize(choice_.translation_values, 2 * n);
  if (with_spins) rotation_.resize(choice_.rotation_values, n);
}

void Integrator::compact(const std::vector<std::int32_t>& kept) {
  translation_.compact(kept, 2);
  rotation_.compact(kept, 1);
}

namespace {
template <class F>
void with_values(int q, F&& f) {
  switch (q) {
    case 3:
      f(std::integral_constant<int, 3>{});
      break;
    case 4:
      f(std::integral_constant<int, 4>{});
      break;
    case 5:
      f(std::integral_constant<int, 5>{});
      break;
    case 6:
      f(std::integral_constant<int, 6>{});
      break;
    default:
      throw std::logic_error("Gear values out of range");
  }
}

template <std::size_t Comps, class Range>
void verlet_half_kick(double* v, const double* f, const double* inv_m, const Range& range,
                      double half_dt) {
  for_each_lane_group<Comps>(range, [&]<class T>(std::size_t e) {
    store_lanes<T>(v + e, load_lanes<T>(v + e) + half_dt * load_lanes<T>(f + e) * inv_m[e / Comps]);
  });
}

template <std::size_t Comps, class Range>
void verlet_drift(double* x, const double* v, const Range& range, double dt) {
  for_each_lane_group<Comps>(range, [&]<class T>(std::size_t e) {
    store_lanes<T>(x + e, load_lanes<T>(x + e) + dt * load_lanes<T>(v + e));
  });
}
}  // namespace

void Integrator::zero_history(std::int32_t disk) {
  translation_.zero(static_cast<std::size_t>(disk), 2);
  if (!rotation_.higher.empty()) rotation_.zero(static_cast<std::size_t>(disk), 1);
}

template <class Range>
void Integrator::predict(Disks& d, Spins* spins, const Range& range) {
  if (choice_.kind == IntegratorKind::verlet) {
    verlet_half_kick<2>(d.velocity.data(), d.force.data(), d.inv_mass.data(), range, 0.5 * dt_);
    verlet_drift<2>(d.position.data(), d.velocity.data(), range, dt_);
    if (spins) {
      verlet_half_kick<1>(spins->omega.data(), spins->torque.data(), spins->inv_inertia.data(),
                          range, 0.5 * dt_);
      verlet_drift<1>(spins->angle.data(), spins->omega.data(), range, dt_);
    }
    return;
  }
  with_values(choice_.translation_values, [&](auto q) {
    gear_predict<q(), 2>(d.position.data(), d.velocity.data(), translation_, range, dt_);
  });
  if (spins)
    with_values(choice_.rotation_values, [&](auto q) {
      gear_predict<q(), 1>(spins->angle.data(), spins->omega.data(), rotation_, range, dt_);
    });
}

template <class Range>
void Integrator::correct(Disks& d, Spins* spins, const Range& range) {
  if (choice_.kind == IntegratorKind::verlet) {
    verlet_half_kick<2>(d.velocity.data(), d.force.data(), d.inv_mass.data(), range, 0.5 * dt_);
    if (spins)
      verlet_half_kick<1>(spins->omega.data(), spins->torque.data(), spins->inv_inertia.data(),
                          range, 0.5 * dt_);
    return;
  }
  const double* f = d.force.data();
  const double* inv_m = d.inv_mass.data();
  with_values(choice_.translation_values, [&](auto q) {
    gear_correct<q(), 2>(
        d.position.data(), d.velocity.data(), translation_, range, dt_,
        [&]<class T>(std::size_t e) { return load_lanes<T>(f + e) * inv_m[e >> 1]; });
  });
  if (spins) {
    const double* tau = spins->torque.data();
    const double* inv_i = spins->inv_inertia.data();
    with_values(choice_.rotation_values, [&](auto q) {
      gear_correct<q(), 1>(
          spins->angle.data(), spins->omega.data(), rotation_, range, dt_,
          [&]<class T>(std::size_t e) { return load_lanes<T>(tau + e) * inv_i[e]; });
    });
  }
}

template void Integrator::predict(Disks&, Spins*, const AllDisks&);
template void Integrator::predict(Disks&, Spins*, const ListedDisks&);
template void Integrator::correct(Disks&, Spins*, const AllDisks&);
template void Integrator::correct(Disks&, Spins*, const ListedDisks&);
template void Integrator::predict(Disks&, Spins*, const DiskInterval&);
template void Integrator::predict(Disks&, Spins*, const ListedSlice&);
template void Integrator::correct(Disks&, Spins*, const DiskInterval&);
template void Integrator::correct(Disks&, Spins*, const ListedSlice&);

}  // namespace sandpile
