// The state of a Simulation<S> between drop events, described once (describe) and used in
// both directions: checkpoint() writes it, restore() reads it back and continues
// bit-identically on the same build. Also what the state costs in memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "engine/state/byte_codec.hpp"
#include "engine/state/rng.hpp"

namespace sandpile {

struct SimulationState {
  static constexpr std::uint32_t tag = 0x53504B31u;  // "SPK1"

  template <class Sim>
  static std::vector<std::byte> save(const Sim& s) {
    ByteWriter out;
    SaveArchive a(out);
    describe(s, a);
    return out.take();
  }

  template <class Sim>
  static void load(Sim& s, std::span<const std::byte> bytes) {
    ByteReader in(bytes);
    LoadArchive a(in);
    describe(s, a);
    if constexpr (Sim::sleeping) s.sleep_.restored(s.world_, s.spin_ptr());
    if (!in.done()) throw std::runtime_error("checkpoint: trailing bytes");
    s.neighbors_.invalidate();
  }

  // Heap bytes of the state, the integrator history and the neighbour lists.
  template <class Sim>
  static std::size_t memory_bytes(const Sim& s) {
    const auto& d = s.world_.disks;
    std::size_t b =
        sizeof(double) *
            static_cast<std::size_t>(d.position.size() + d.velocity.size() + d.force.size() +
                                     d.radius.size() + d.mass.size() + d.inv_mass.size()) +
        sizeof(std::int32_t) * d.grain.capacity() + sizeof(Grain) * s.world_.grains.capacity() +
        s.world_.springs.size() * (2 * sizeof(std::int32_t) + 2 * sizeof(double));
    for (const auto* h : {&s.integrator_.translation_history(), &s.integrator_.rotation_history()})
      for (const auto& v : h->higher) b += sizeof(double) * v.capacity();
    if constexpr (Sim::spinning)
      b += sizeof(double) * 4 * static_cast<std::size_t>(s.spins_.omega.size());
    // The two-pass contacts' arrays exist only with a team of threads (empty with one).
    return b + s.neighbors_.memory_bytes() + s.split_contacts_.memory_bytes();
  }

 private:
  // The fields, in checkpoint order. Sim is Simulation<S> or const Simulation<S>.
  template <class Sim, class Archive>
  static void describe(Sim& s, Archive& a) {
    using Plain = std::remove_const_t<Sim>;
    a.tag(tag);
    a.expect(static_cast<std::uint32_t>(Plain::Scene::names.size()),
             "effects differ from the scene");
    a.object(s.world_);
    if constexpr (Plain::spinning) {
      a.eigen(s.spins_.angle);
      a.eigen(s.spins_.omega);
      a.eigen(s.spins_.torque);
      a.eigen(s.spins_.inv_inertia);
    }
    a.vectors(s.integrator_.translation_history().higher);
    a.vectors(s.integrator_.rotation_history().higher);
    rng(a, s.placement_.size_rng());
    rng(a, s.placement_.placement_rng());
    a.value(s.steps_);
    a.value(s.drops_);
    if constexpr (Plain::sleeping) {
      a.vector(s.sleep_.grain_asleep());
      a.vector(s.sleep_.quiet_since());
    }
  }

  template <class R, class Archive>
  static void rng(Archive& a, R& r) {
    if constexpr (Archive::saving) {
      a.vector(r.state());
    } else {
      std::vector<unsigned char> state;
      a.vector(state);
      r.set_state(state);
    }
  }
};

}  // namespace sandpile
