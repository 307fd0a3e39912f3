// The state of a Simulation<S> between drop events or inside one, described once (describe)
// and used in both directions: checkpoint() writes it, restore() reads it back and continues
// bit-identically on the same build. Also what the state costs in memory.
#pragma once

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/protocol/drop_cursor.hpp"
#include "engine/protocol/effect_states.hpp"
#include "engine/state/byte_codec.hpp"
#include "engine/state/rng.hpp"

namespace sandpile {

struct SimulationState {
  // "SPK2": a state between drops, opening with the names of the scene's effects. "SPK1", the
  // states written before them, gave only their number; such a state still restores where the
  // number agrees. "SPK3": a state inside a drop, SPK2's fields and then the drop's own
  // (describe_drop).
  static constexpr std::uint32_t tag = 0x53504B32u;
  static constexpr std::uint32_t tag_counted = 0x53504B31u;
  static constexpr std::uint32_t tag_in_drop = 0x53504B33u;

  template <class Sim>
  static std::vector<std::byte> save(const Sim& s) {
    ByteWriter out;
    out.tag(s.drop_ ? tag_in_drop : tag);
    out.vector(joined_names<Sim>());
    SaveArchive a(out);
    describe(s, a);
    if (s.drop_) describe_drop(s, a);
    return out.take();
  }

  template <class Sim>
  static void load(Sim& s, std::span<const std::byte> bytes) {
    ByteReader in(bytes);
    const bool in_drop = check_effects<Sim>(in) == tag_in_drop;
    LoadArchive a(in);
    describe(s, a);
    typename Sim::Stage stage(s);
    restored_hooks(s.states_, stage);
    if (in_drop) {
      describe_drop(s, a);
    } else {
      s.drop_.reset();
      s.neighbors_.invalidate();
    }
    if (!in.done()) throw std::runtime_error("checkpoint: trailing bytes");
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
    describe_states(s.states_, a);
  }

  // What lasts only while a drop runs: the drop loop's cursor, the neighbour lists (which
  // between drops every new grain rebuilds) and the effects' drop state. Read after the
  // effects' restored hooks, which rebuild what they derive from describe's fields.
  template <class Sim, class Archive>
  static void describe_drop(Sim& s, Archive& a) {
    if constexpr (!Archive::saving) s.drop_.emplace();
    DropCursor::describe(*s.drop_, a);
    a.object(s.neighbors_);
    describe_drop_states(s.states_, a);
  }

  // "gravity,contact,springs": the effects of the scene, in list order.
  template <class Sim>
  static std::vector<char> joined_names() {
    std::vector<char> out;
    for (const auto name : Sim::Scene::names) {
      if (!out.empty()) out.push_back(',');
      out.insert(out.end(), name.begin(), name.end());
    }
    return out;
  }
  // Returns the state's tag.
  template <class Sim>
  static std::uint32_t check_effects(ByteReader& in) {
    const auto t = in.value<std::uint32_t>();
    if (t == tag_counted) {
      if (in.value<std::uint32_t>() != Sim::Scene::names.size())
        throw std::runtime_error("checkpoint: effects differ from the scene");
      return t;
    }
    if (t != tag && t != tag_in_drop)
      throw std::runtime_error("checkpoint: not a state of this engine");
    const auto saved = in.vector<char>();
    const auto ours = joined_names<Sim>();
    if (saved != ours)
      throw std::runtime_error(fmt::format(
          "checkpoint: saved by a scene with the effects [{}]; this scene has [{}], so it "
          "cannot continue that state",
          std::string_view(saved.data(), saved.size()),
          std::string_view(ours.data(), ours.size())));
    return t;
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
