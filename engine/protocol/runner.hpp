// The one interface the rest of the toolkit sees of a running scene, whatever its effects:
// one virtual call per drop event or per batch of steps, never per pair.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "engine/scene/scene_config.hpp"
#include "engine/state/pile_snapshot.hpp"
#include "engine/state/world.hpp"

namespace sandpile {

// What the integration of one drop event did (measurements are taken by the caller).
struct DropEvent {
  std::int64_t drop = 0;  // 1-based
  bool settled = false;
  double settle_time_s = 0;  // from release to settling, or to the cap
  std::int64_t steps = 0;
  double wall_s = 0;
  std::int64_t grains_lost = 0;
  double mass_lost_kg = 0;
  std::int32_t new_grain = -1;  // index of the dropped grain after the event (−1 if it was lost)
  double disk_steps = 0;        // Σ over steps of the disks integrated (all, or the awake ones)
  bool cut = false;  // stopped before its end (Runner::cut_drops_on): only drop, steps and
                     // disk_steps so far are set, and the next drop_one() continues it
};

// Where a drop event stands while it integrates, for a progress display. The event's course
// does not depend on whether anyone watches.
struct DropProgress {
  std::int64_t drop = 0;     // 1-based, the event under way
  double elapsed_s = 0;      // simulated time since the release
  std::int64_t steps = 0;    // steps of this event so far
  double max_speed_m_s = 0;  // of the fastest awake disk, against the rest speed
  bool finished = false;     // the event's last call
};
using DropWatcher = std::function<void(const DropProgress&)>;

class Runner {
 public:
  virtual ~Runner() = default;

  virtual const SceneConfig& config() const = 0;
  virtual const World& world() const = 0;
  virtual const Spins* spins() const = 0;  // null in scenes without rotation
  virtual double dt() const = 0;
  virtual std::int64_t steps() const = 0;
  virtual std::int64_t drops_done() const = 0;

  // Integrates n steps (explicit-body protocol). Throws InstabilityError.
  virtual void advance(std::int64_t n) = 0;
  // One drop-and-relax event (SPEC 4), or the rest of the one under way. Throws
  // InstabilityError.
  virtual DropEvent drop_one() = 0;
  // From now on drop_one() asks `stop` about every 10 ms of wall time and, once it holds,
  // returns between two steps with the event marked cut; the drop is then under way until a
  // later drop_one() ends it. An empty function (the default) never cuts.
  virtual void cut_drops_on(std::function<bool()> stop) = 0;
  virtual bool drop_under_way() const = 0;
  // Called within drop_one at every rest check (every drop.check_interval of simulated time)
  // and once at its end; an empty function watches nothing.
  virtual void watch_drops(DropWatcher watcher) = 0;
  // Threads inside this pile from now on (1 at first): the step's loops of at least min_share
  // items are shared by a team of this many threads, and the results are the same bits
  // whatever the number. Throws std::invalid_argument below 1.
  void set_threads(int threads) { set_threads(threads, default_min_share); }
  virtual void set_threads(int threads, std::size_t min_share) = 0;
  // Shorter loops than this cost more to hand over than they take (engine/parallel/).
  static constexpr std::size_t default_min_share = 4096;
  virtual int threads() const = 0;

  virtual double kinetic_energy() const = 0;  // J, translational + rotational
  // J: elastic energy of overlaps (disks, platform, walls) and springs, plus m g y.
  virtual double potential_energy() = 0;
  virtual PileSnapshot snapshot() const = 0;
  // Heap bytes of the state, integrator history and neighbour lists (for memory per disk).
  virtual std::size_t memory_bytes() const = 0;

  // The full engine state, between drop events or inside a cut one, as bytes. restore() on a
  // runner made from the same scene continues bit-identically to a run that was never
  // interrupted (same build), the drop under way included.
  virtual std::vector<std::byte> checkpoint() const = 0;
  virtual void restore(std::span<const std::byte> state) = 0;
};

// Builds the Scene<...> that computes exactly the configured effects. Throws SceneError
// (scene_file.hpp) for an impossible combination or a step above the stability bound.
std::unique_ptr<Runner> make_runner(const SceneConfig& config);

}  // namespace sandpile
