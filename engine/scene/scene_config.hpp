// A scene as data: everything a scene file (or a study's parameter set) says. Parsed and
// validated by scene_file.cpp; turned into a running Scene<...> by the catalogue.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/effects/effect_list.hpp"
#include "engine/integrate/integrator.hpp"
#include "engine/state/material.hpp"
#include "engine/state/platform.hpp"

namespace sandpile {

struct GrainParams {
  double size_m = 3e-3;          // composite: mean L; disk: mean radius r̄ (SPEC 2.4)
  double l_over_r = 4;           // composite: L/r, ≥ 2 (Eq. 1)
  double relative_spread = 0.1;  // σ / mean of the Gaussian sizes (SPEC 2.4)
  double clip_sigmas = 3;        // sizes clipped to mean ± clip·σ (and kept positive)
};

struct DropParams {
  std::int64_t grains = 0;         // N drop events
  double height_m = 6e-3;          // release height of the grain's lowest point above the heap top
  double offset_m = 1.5e-3;        // drop position uniform in ±offset around the drop axis
  double v_rest_m_s = 5e-3;        // settled when every disk is slower than this …
  double settle_window_s = 5e-3;   // … for this long (bridges the apex of a bounce)
  double max_time_s = 1.0;         // cap per drop event; the event is then recorded unsettled
  double check_interval_s = 2e-4;  // how often the settle test runs
};

struct GuardParams {
  double max_overlap_fraction = 0.5;  // of the smaller radius
  double energy_growth_factor = 1e3;  // kinetic energy above this × the energy budget is a blow-up
};

// How the per-drop measurements are taken (SPEC 5); 0 means "the documented default".
struct MeasureParams {
  double bin_width_m = 0;           // surface profile bins; default half the mean grain size
  double flank_top_fraction = 0.2;  // line fit of h(x): part of the half-base excluded at the top …
  double flank_toe_fraction = 0.2;  // … and at the toe
  double avalanche_threshold_m =
      0;  // displacement that counts a grain as moved; default ¼ grain size
};

// A body placed explicitly by the scene (explicit-body protocol, or an initial setup).
struct BodySpec {
  enum class Kind { disk, grain } kind = Kind::disk;
  Eigen::Vector2d position{0, 0};  // m; for a grain its centre
  Eigen::Vector2d velocity{0, 0};  // m/s
  double radius_m = 0;             // disk
  double side_m = 0;               // grain: L
  double l_over_r = 4;             // grain
  double angle_rad = 0;
  double omega_rad_s = 0;
};

struct SceneConfig {
  std::string source = "<scene>";  // file the scene came from, for messages
  GrainModel model = GrainModel::composite;
  unsigned effects = 0;  // mask of effect_bit<E>() (effect_list.hpp); contact is implied
  IntegratorChoice integrator;
  std::optional<double> dt_s;  // user step; otherwise contact time / steps_per_contact
  double steps_per_contact = 20;
  double skin_fraction = 0.1;  // Verlet skin as a fraction of the mean disk diameter
  std::uint64_t seed = 1;
  Material material;
  ContactParams contact;
  GrainParams grain;
  PlatformParams platform;
  WallParams walls;
  DropParams drop;
  GuardParams guard;
  MeasureParams measure;
  SleepParams sleep;
  std::vector<BodySpec> bodies;
  std::optional<double> run_until_s;  // explicit-body protocol

  bool has(unsigned bit) const { return (effects & bit) != 0; }
  bool drops() const { return drop.grains > 0; }
  // m: L / (L/r) for composite grains, r̄ for disks (the Verlet skin is a fraction of it).
  double mean_disk_radius_m() const {
    return model == GrainModel::composite ? grain.size_m / grain.l_over_r : grain.size_m;
  }
  // The grain size a physicist quotes: L for composite grains, the diameter for disks.
  double mean_grain_size_m() const {
    return model == GrainModel::composite ? grain.size_m : 2 * grain.size_m;
  }
};

}  // namespace sandpile
