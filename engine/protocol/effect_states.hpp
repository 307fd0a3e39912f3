// The state of every effect of a scene, one slot per effect in list order (NoState for those
// that keep none), and the calls of the stateful hooks over them (engine/effects/effect.hpp):
// each hook is called for the effects that declare it, in list order, and compiled out for the
// rest. The simulation holds one EffectStates and hands each hook its stage (what a hook may
// touch of the running scene: Simulation's Stage).
#pragma once

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/effects/disk_contact.hpp"
#include "engine/effects/effect.hpp"
#include "engine/effects/grain_loss.hpp"
#include "engine/scene/scene.hpp"
#include "engine/state/disk_range.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

namespace effect_states_detail {
template <class E>
struct StateOf {
  using type = NoState;
};
template <class E>
requires requires {
  typename E::State;
}
struct StateOf<E> {
  using type = typename E::State;
};
}  // namespace effect_states_detail

template <class E>
using StateOf = typename effect_states_detail::StateOf<E>::type;

template <class S>
class EffectStates;

template <class... Es>
class EffectStates<Scene<Es...>> {
 public:
  template <class Config>
  EffectStates(const Config& c, double dt_s) : states_{make<Es>(c, dt_s)...} {}

  template <class E>
  StateOf<E>& of() {
    return std::get<index_of<E>()>(states_);
  }
  template <class E>
  const StateOf<E>& of() const {
    return std::get<index_of<E>()>(states_);
  }

  // f.template operator()<E>(state) for each effect, in list order.
  template <class F>
  void each(F&& f) {
    each(f, std::index_sequence_for<Es...>{});
  }
  template <class F>
  void each(F&& f) const {
    each(f, std::index_sequence_for<Es...>{});
  }

 private:
  template <class E>
  static constexpr std::size_t index_of() {
    std::size_t i = 0, found = 0;
    ((std::is_same_v<E, Es> ? found = i++ : i++), ...);
    return found;
  }
  template <class E, class Config>
  static StateOf<E> make(const Config& c, double dt_s) {
    if constexpr (requires { E::make_state(c, dt_s); })
      return E::make_state(c, dt_s);
    else
      return StateOf<E>{};
  }
  template <class F, std::size_t... I>
  void each(F& f, std::index_sequence<I...>) {
    (f.template operator()<Es>(std::get<I>(states_)), ...);
  }
  template <class F, std::size_t... I>
  void each(F& f, std::index_sequence<I...>) const {
    (f.template operator()<Es>(std::get<I>(states_)), ...);
  }

  std::tuple<StateOf<Es>...> states_;
};

// The effect of S that chooses the moving set (moving_disks), or void.
template <class S>
struct MovingSetOwner {
  using type = void;
};
template <class E, class... Es>
struct MovingSetOwner<Scene<E, Es...>> {
  using type = std::conditional_t < requires(const StateOf<E>& s) { E::moving_disks(s); }
  , E, typename MovingSetOwner<Scene<Es...>>::type > ;
};

// Once, before the scene's bodies are placed.
template <class S, class Config>
void setup_hooks(World& w, const Config& c) {
  S::for_each([&]<class E>() {
    if constexpr (requires { E::setup(w, c); }) E::setup(w, c);
  });
}

// What the stages visit: the set an effect chooses (moving_disks, moving_grains), or every
// disk and grain; and the hook that effect sets on every contact, or none.
template <class S>
auto moving_disks_of(const EffectStates<S>& states, const World& w) {
  using Owner = typename MovingSetOwner<S>::type;
  if constexpr (std::is_void_v<Owner>)
    return AllDisks{w.disks.size()};
  else
    return Owner::moving_disks(states.template of<Owner>());
}
template <class S>
auto moving_grains_of(const EffectStates<S>& states, const World& w) {
  using Owner = typename MovingSetOwner<S>::type;
  if constexpr (std::is_void_v<Owner>)
    return AllGrains{w.grain_count()};
  else
    return Owner::moving_grains(states.template of<Owner>());
}
template <class S>
auto contact_hook_of(EffectStates<S>& states, const World& w) {
  using Owner = typename MovingSetOwner<S>::type;
  if constexpr (requires { Owner::contact_hook(states.template of<Owner>(), w); })
    return Owner::contact_hook(states.template of<Owner>(), w);
  else
    return NoContactHook{};
}

// The hooks, each over the effects that declare it, in list order.
template <class S, class Stage>
void disks_added_hooks(EffectStates<S>& states, Stage&& stage) {
  states.each([&]<class E>(auto& state) {
    if constexpr (requires { E::disks_added(state, stage); }) E::disks_added(state, stage);
  });
}
template <class S, class Stage>
void grains_removed_hooks(EffectStates<S>& states, Stage&& stage, const std::vector<bool>& flags) {
  states.each([&]<class E>(auto& state) {
    if constexpr (requires { E::grains_removed(state, stage, flags); })
      E::grains_removed(state, stage, flags);
  });
}
template <class S, class Stage>
void after_step_hooks(EffectStates<S>& states, Stage&& stage) {
  states.each([&]<class E>(auto& state) {
    if constexpr (requires { E::after_step(state, stage); }) E::after_step(state, stage);
  });
}
template <class S, class Stage>
void begin_drop_hooks(EffectStates<S>& states, Stage&& stage, std::int64_t drop,
                      std::int32_t grain) {
  states.each([&]<class E>(auto& state) {
    if constexpr (requires { E::begin_drop(state, stage, drop, grain); })
      E::begin_drop(state, stage, drop, grain);
  });
}
template <class S, class Stage>
void end_drop_hooks(EffectStates<S>& states, Stage&& stage, GrainLoss& tally) {
  states.each([&]<class E>(auto& state) {
    if constexpr (requires { E::end_drop(state, stage, tally); }) E::end_drop(state, stage, tally);
  });
}
template <class S, class Stage>
void restored_hooks(EffectStates<S>& states, Stage&& stage) {
  states.each([&]<class E>(auto& state) {
    if constexpr (requires { E::restored(state, stage); }) E::restored(state, stage);
  });
}

// True if any effect changed the disks or bodies; every declared hook runs.
template <class S, class Stage>
bool after_rebuild_hooks(EffectStates<S>& states, Stage&& stage) {
  bool changed = false;
  states.each([&]<class E>(auto& state) {
    if constexpr (requires { E::after_rebuild(state, stage); })
      changed = E::after_rebuild(state, stage) || changed;
  });
  return changed;
}

// True if an effect refuses to end the drop; the first that refuses ends the question.
template <class S, class Stage>
bool settle_refused_hooks(EffectStates<S>& states, Stage&& stage) {
  bool refused = false;
  states.each([&]<class E>(auto& state) {
    if constexpr (requires { E::settle_refused(state, stage); })
      refused = refused || E::settle_refused(state, stage);
  });
  return refused;
}

template <class States, class Archive>
void describe_states(States& states, Archive& a) {
  states.each([&]<class E>(auto& state) {
    if constexpr (requires { E::describe(state, a); }) E::describe(state, a);
  });
}
template <class States, class Archive>
void describe_drop_states(States& states, Archive& a) {
  states.each([&]<class E>(auto& state) {
    if constexpr (requires { E::describe_drop(state, a); }) E::describe_drop(state, a);
  });
}

}  // namespace sandpile
