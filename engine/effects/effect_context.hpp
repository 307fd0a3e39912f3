// What the hooks of an effect are handed (effect.hpp): one force evaluation's context, the
// context of an energy sum, and the masses of a scene for the kinds of pair that bound its step.
#pragma once

#include "engine/effects/pair_laws.hpp"
#include "engine/neighbors/verlet_list.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

class WorkerTeam;
struct SplitContactScratch;

// One evaluation of the forces: the state, the scene (Config is SceneConfig; a parameter so
// that effects do not depend on the scene's data type), the neighbour lists, the disks and
// grains that move (AllDisks/AllGrains, or the awake ones) and the hook that watches every
// contact (sleeping's wake test, or nothing), and the team of threads the loops may share
// (one thread by default; engine/parallel/worker_team.hpp).
template <class Laws_, class Config, class DiskRange, class GrainRange, class Hook>
struct ForceContext {
  using Laws = Laws_;
  World& world;
  typename Laws::SpinState& spins;
  const Config& config;
  const VerletList& neighbors;
  OverlapGuard& guard;
  DiskRange disks;
  GrainRange grains;
  Hook& contact_hook;
  WorkerTeam& team;
  SplitContactScratch& split_contacts;
  double dt_s;  // the step: how long each evaluation's forces act
};

template <class Config>
struct EnergyContext {
  const World& world;
  const VerletList& neighbors;
  const Config& config;
};

// The lightest disks and grains a scene can hold (from its size law and its bodies), kg: what
// the kinds of pair are made of (engine/scene/pair_kinds.cpp).
struct SceneMasses {
  double lightest_disk;  // infinite when the scene holds no disk
  double lightest_spring_pair;
  double corner, centre;  // the disks of the lightest composite grain
};

}  // namespace sandpile
