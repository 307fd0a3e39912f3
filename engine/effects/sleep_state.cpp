#include "engine/effects/sleep_state.hpp"

#include <algorithm>
#include <cmath>

#include "engine/neighbors/overlapping_pairs.hpp"

namespace sandpile {

std::int32_t SleepState::sleeping_grains() const {
  return static_cast<std::int32_t>(std::count(grain_asleep_.begin(), grain_asleep_.end(), 1));
}

void SleepState::rebuild_lists(const World& w) {
  held_.resize(w.grains.size(), 0);  // a restored state: holds end with each drop, so none
  disk_asleep_.assign(static_cast<std::size_t>(w.disks.size()), 0);
  awake_disks_.clear();
  awake_grains_.clear();
  for (std::int32_t g = 0; g < w.grain_count(); ++g) {
    const auto& gr = w.grains[static_cast<std::size_t>(g)];
    const bool asleep = grain_asleep_[static_cast<std::size_t>(g)] != 0;
    if (!asleep) awake_grains_.push_back(g);
    for (std::int32_t k = gr.first_disk; k < gr.first_disk + gr.disk_count; ++k) {
      disk_asleep_[static_cast<std::size_t>(k)] = asleep ? 1 : 0;
      if (!asleep) awake_disks_.push_back(k);
    }
  }
}

void SleepState::grow(const World& w) {
  grain_asleep_.resize(w.grains.size(), 0);
  quiet_since_.resize(w.grains.size(), -1.0);
  rebuild_lists(w);
}

void SleepState::remove(const std::vector<bool>& removed, const World& w) {
  std::size_t out = 0;
  for (std::size_t g = 0; g < removed.size(); ++g) {
    if (removed[g]) continue;
    grain_asleep_[out] = grain_asleep_[g];
    quiet_since_[out] = quiet_since_[g];
    held_[out] = held_[g];
    ++out;
  }
  grain_asleep_.resize(out);
  quiet_since_.resize(out);
  held_.resize(out);
  rebuild_lists(w);
}

bool SleepState::in_balance(const World& w, const Grain& gr) const {
  const double b = params_.balance_fraction;
  if (b <= 0) return true;
  const auto& d = w.disks;
  const auto disks = d.position.middleCols(gr.first_disk, gr.disk_count);
  const auto forces = d.force.middleCols(gr.first_disk, gr.disk_count);
  const Eigen::Vector2d centre =
      disks * d.mass.segment(gr.first_disk, gr.disk_count).matrix() / gr.mass_kg;
  // The springs inside the grain are central and cancel in both sums.
  double torque = 0;
  for (Eigen::Index k = 0; k < disks.cols(); ++k) {
    const Eigen::Vector2d arm = disks.col(k) - centre;
    torque += arm.x() * forces(1, k) - arm.y() * forces(0, k);
  }
  const double weight = gr.mass_kg * gravity_;
  return forces.rowwise().sum().norm() <= b * weight && std::abs(torque) <= b * weight * gr.size_m;
}

bool SleepState::update(World& w, Spins* spins, Integrator& integ, double now_s) {
  if (now_s < awake_until_) return false;
  auto& d = w.disks;
  const double v2 = params_.sleep_speed_m_s * params_.sleep_speed_m_s;
  bool any = false;
  for (const auto g : awake_grains_) {
    const auto& gr = w.grains[static_cast<std::size_t>(g)];
    bool quiet = true;
    for (std::int32_t k = gr.first_disk; k < gr.first_disk + gr.disk_count && quiet; ++k) {
      double s2 = d.velocity.col(k).squaredNorm();
      // Spin counts as the speed of the disk's rim.
      if (spins) s2 = std::max(s2, std::pow(spins->omega[k] * d.radius[k], 2));
      quiet = s2 < v2;
    }
    auto& since = quiet_since_[static_cast<std::size_t>(g)];
    if (!quiet || held_[static_cast<std::size_t>(g)]) {
      since = -1;
      continue;
    }
    if (since < 0) since = now_s;
    if (now_s - since < params_.sleep_time_s || !in_balance(w, gr)) continue;
    grain_asleep_[static_cast<std::size_t>(g)] = 1;
    since = -1;
    any = true;
    for (std::int32_t k = gr.first_disk; k < gr.first_disk + gr.disk_count; ++k)
      fall_asleep(k, w, spins, integ);
  }
  if (!any) return false;
  // O(awake), not O(N): the lists keep their order minus the new sleepers.
  std::erase_if(awake_grains_,
                [&](std::int32_t g) { return grain_asleep_[static_cast<std::size_t>(g)]; });
  std::erase_if(awake_disks_,
                [&](std::int32_t k) { return disk_asleep_[static_cast<std::size_t>(k)]; });
  return true;
}

void SleepState::fall_asleep(std::int32_t k, World& w, Spins* spins, Integrator& integ) {
  w.disks.velocity.col(k).setZero();
  if (spins) spins->omega[k] = 0;
  integ.zero_history(k);
  disk_asleep_[static_cast<std::size_t>(k)] = 1;
}

void SleepState::clear_slots(std::int32_t k, World& w, Spins* spins) {
  w.disks.force.col(k).setZero();
  if (spins) spins->torque[k] = 0;
}
void SleepState::wake(std::int32_t k, World& w, Spins* spins) {
  disk_asleep_[static_cast<std::size_t>(k)] = 0;
  clear_slots(k, w, spins);
  awake_disks_.push_back(k);
  woken_disks_.push_back(k);
}

void SleepState::wake_request(std::int32_t disk, const World& w) {
  wake_.push_back(w.disks.grain[static_cast<std::size_t>(disk)]);
}

void SleepState::on_awake_sleeper_contact(std::int32_t i, std::int32_t j, const ContactGeometry& g,
                                          const PairForce& f, const World& w) {
  const auto sleeper = disk_asleep_[static_cast<std::size_t>(i)] != 0 ? i : j;
  // The sleeping disk's own velocity and spin are zero, so the contact's speeds are the awake
  // disk's: normal_speed negative when it closes in, positive when it leaves.
  if (-g.normal_speed > params_.wake_speed_m_s || g.normal_speed > params_.leave_speed_m_s ||
      std::abs(g.tangential_speed) > params_.slide_speed_m_s) {
    wake_request(sleeper, w);
    return;
  }
  if (params_.wake_force_factor > 0) {
    const auto& gr =
        w.grains[static_cast<std::size_t>(w.disks.grain[static_cast<std::size_t>(sleeper)])];
    if (std::abs(f.normal) > params_.wake_force_factor * gr.mass_kg * gravity_)
      wake_request(sleeper, w);
  }
}

bool SleepState::apply_wakes(World& w, Spins* spins) {
  woken_disks_.clear();
  for (const auto g : wake_) {
    auto& asleep = grain_asleep_[static_cast<std::size_t>(g)];
    if (!asleep) continue;  // asked twice in one step
    asleep = 0;
    ++wakes_;
    quiet_since_[static_cast<std::size_t>(g)] = -1;
    awake_grains_.push_back(g);
    const auto& gr = w.grains[static_cast<std::size_t>(g)];
    for (std::int32_t k = gr.first_disk; k < gr.first_disk + gr.disk_count; ++k) wake(k, w, spins);
  }
  wake_.clear();
  return !woken_disks_.empty();
}

bool SleepState::wake_all(World& w, Spins* spins) {
  for (std::size_t g = 0; g < grain_asleep_.size(); ++g)
    if (grain_asleep_[g]) wake_.push_back(static_cast<std::int32_t>(g));
  return apply_wakes(w, spins);
}

bool SleepState::wake_unbalanced(World& w, Spins* spins, double stiffness, bool wall_floor) {
  const double b = params_.balance_fraction;
  if (params_.support_fraction <= 0 && b <= 0) return false;
  if (std::find(grain_asleep_.begin(), grain_asleep_.end(), 1) == grain_asleep_.end()) return false;
  const auto& d = w.disks;
  const auto grains = static_cast<Eigen::Index>(w.grains.size());
  // The upward push of the contacts on each sleeping grain, counting only contacts that push
  // up: a load from above, which the frozen contacts below never felt, does not then read as
  // lost support. For the balance check also the whole elastic contact force and its torque
  // about the grain's centre of mass. Damping is left out: every disk is slower than v_rest
  // when this runs.
  Eigen::ArrayXd lift = Eigen::ArrayXd::Zero(grains);
  Eigen::Matrix2Xd force = Eigen::Matrix2Xd::Zero(2, grains);
  Eigen::ArrayXd torque = Eigen::ArrayXd::Zero(grains);
  const Eigen::Matrix2Xd centre = b > 0 ? grain_centres(w) : Eigen::Matrix2Xd();
  auto push = [&](std::int32_t k, const Eigen::Vector2d& f) {
    const Eigen::Index g = d.grain[static_cast<std::size_t>(k)];
    if (!grain_asleep_[static_cast<std::size_t>(g)]) return;
    lift(g) += std::max(f.y(), 0.0);
    if (b <= 0) return;
    force.col(g) += f;
    // A normal force acts along the line of centres, so the disk's centre is as good a lever
    // point as the contact point.
    const Eigen::Vector2d arm = d.position.col(k) - centre.col(g);
    torque(g) += arm.x() * f.y() - arm.y() * f.x();
  };
  support_pairs_.invalidate();
  support_pairs_.update(w, w.platform.has_value(), AllDisks{d.size()});
  for_each_overlap(
      w, support_pairs_,
      [&](std::int32_t i, std::int32_t j, const Eigen::Vector2d& offset, double dist,
          double overlap) {
        if (d.grain[static_cast<std::size_t>(i)] == d.grain[static_cast<std::size_t>(j)] ||
            !(dist > 0))
          return;
        const Eigen::Vector2d f = stiffness * overlap / dist * offset;  // on i; j gets −f
        push(i, f);
        push(j, -f);
      },
      [&](std::int32_t k, const Eigen::Vector2d& offset, double dist, double overlap) {
        if (dist > 0) push(k, stiffness * overlap / dist * offset);
      });
  if (wall_floor)
    for (std::int32_t k = 0; k < d.size(); ++k)
      if (d.position(1, k) < d.radius[k])
        push(k, Eigen::Vector2d(0, stiffness * (d.radius[k] - d.position(1, k))));
  for (Eigen::Index g = 0; g < grains; ++g) {
    if (!grain_asleep_[static_cast<std::size_t>(g)]) continue;
    const auto& gr = w.grains[static_cast<std::size_t>(g)];
    const double weight = gr.mass_kg * gravity_;
    const Eigen::Vector2d net = force.col(g) - Eigen::Vector2d(0, weight);
    const bool unsupported = lift(g) < params_.support_fraction * weight;
    const bool unbalanced =
        b > 0 && (net.norm() > b * weight || std::abs(torque(g)) > b * weight * gr.size_m);
    if (unsupported || unbalanced) {
      wake_.push_back(static_cast<std::int32_t>(g));
      if (b > 0) held_[static_cast<std::size_t>(g)] = 1;
    }
  }
  return apply_wakes(w, spins);
}

void SleepState::after_step(World& w, Spins* spins, Integrator& integ, VerletList& neighbors,
                            bool with_platform, std::int64_t step) {
  bool changed = false;
  if (apply_wakes(w, spins)) {
    neighbors.add_woken(w, with_platform, woken_disks_, awake_disk_range());
    changed = true;
  }
  if (step % check_steps_ == 0 && update(w, spins, integ, w.time_s)) {
    neighbors.drop_sleeping(awake_disk_range());
    changed = true;
  }
  if (changed) neighbors.set_fixed_body_masses(w, awake_disk_range());
}

SleepState::Settle SleepState::settle_check(World& w, Spins* spins, double stiffness,
                                            bool wall_floor) {
  // A full settle window after the refresh time, in which its grains fall asleep.
  if (w.time_s < awake_until_) return Settle::wait;
  // The refresh comes first: the grains it sets moving must settle within this drop.
  if (refresh_due_) {
    refresh_due_ = false;
    if (wake_all(w, spins)) {
      stay_awake_until(w.time_s + params_.refresh_time_s);
      return Settle::woken;
    }
  }
  return wake_unbalanced(w, spins, stiffness, wall_floor) ? Settle::woken : Settle::ok;
}

void SleepState::restored(World& w, Spins* spins) {
  if (params_.sleep_speed_m_s == 0) {
    for (std::size_t g = 0; g < grain_asleep_.size(); ++g) {
      if (!grain_asleep_[g]) continue;
      const auto& gr = w.grains[g];
      for (std::int32_t k = gr.first_disk; k < gr.first_disk + gr.disk_count; ++k)
        clear_slots(k, w, spins);
    }
    std::fill(grain_asleep_.begin(), grain_asleep_.end(), 0);
    std::fill(quiet_since_.begin(), quiet_since_.end(), -1.0);
  }
  rebuild_lists(w);
}

}  // namespace sandpile
