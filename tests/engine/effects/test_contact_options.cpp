// The contact options of [contact] (engine/effects/contact_params.hpp): the onset and release of a
// contact resolved inside the step, and the normal damping as printed in the paper.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "engine/integrate/time_step.hpp"
#include "engine/measure/restitution.hpp"
#include "engine/scene/scene_error.hpp"
#include "engine/scene/scene_file.hpp"
#include "tests/engine/scene_fixtures.hpp"

namespace sandpile {
namespace {

constexpr double r = 1.5e-3;

// The restitution of a head-on collision of two equal disks closing at 0.2 m/s from a gap of
// `gap_over_r` radii: the gap sets where in a step the contact begins.
double restitution(const std::string& integrator, ContactCrossing crossing, double gap_over_r,
                   double steps_per_contact, ContactDamping damping = ContactDamping::normal) {
  auto c = test::disk_scene(0, integrator);
  params_of<NormalContact>(c).crossing = crossing;
  params_of<NormalContact>(c).damping = damping;
  Material mat;
  const PairKind pair{"", mat.normal_stiffness, mat.normal_damping, disk_mass(r, mat.density) / 2};
  c.dt_s = pair.contact_time() / steps_per_contact;
  const double speed = 0.2, gap = gap_over_r * r;
  c.bodies = {test::disk_at(0, 0, r, speed / 2), test::disk_at(2 * r + gap, 0, r, -speed / 2)};
  auto run = make_runner(c);
  test::run_for(*run, gap / speed + 3 * pair.contact_time());
  const auto& v = run->world().disks.velocity;
  return (v(0, 1) - v(0, 0)) / speed;
}

double paper_restitution() {
  Material mat;
  return sandpile::analytic_restitution(mat, disk_mass(r, mat.density) / 2);
}

// e/e_analytic − 1 over 24 phases of the contact's start within a step.
std::vector<double> phase_errors(const std::string& integrator, ContactCrossing crossing,
                                 double steps_per_contact) {
  std::vector<double> out;
  for (int k = 0; k < 24; ++k)
    out.push_back(restitution(integrator, crossing, 0.1 + 0.01 * k / 24.0, steps_per_contact) /
                      paper_restitution() -
                  1);
  return out;
}

double worst(const std::vector<double>& v) {
  double w = 0;
  for (double e : v) w = std::max(w, std::abs(e));
  return w;
}
double spread(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}

// Gear-6's default step is its stability cap, t_c/24.7 for this pair: there a contact's first
// and last force, taken as if they had acted the whole step, set the restitution off by up to
// 4.5 % depending on the phase (studies/accuracy/README.md). Resolved, it is within 0.1 %.
TEST(ContactCrossing, ResolvedGearSixRestitutionIsWithinHalfAPercentOverPhasesAtItsDefaultStep) {
  const double cap = 24.74;
  EXPECT_GT(worst(phase_errors("gear6", ContactCrossing::step, cap)), 0.02);
  EXPECT_LT(worst(phase_errors("gear6", ContactCrossing::resolved, cap)), 0.005);
}

// Verlet at t_c/10: resolved, the restitution no longer depends on the phase (8 % of spread
// before); what is left is the error of a contact inside, the same at every phase, and of first
// order in the step (the damping reads the velocity half a step old), so it halves with it.
TEST(ContactCrossing, ResolvedVerletErrorNoLongerDependsOnThePhaseAndHalvesWithTheStep) {
  const auto step = phase_errors("verlet", ContactCrossing::step, 10);
  const auto coarse = phase_errors("verlet", ContactCrossing::resolved, 10);
  const auto fine = phase_errors("verlet", ContactCrossing::resolved, 20);
  EXPECT_GT(spread(step), 0.1);
  EXPECT_LT(spread(coarse), 0.01);
  const double mean_coarse = std::accumulate(coarse.begin(), coarse.end(), 0.0) / 24;
  const double mean_fine = std::accumulate(fine.begin(), fine.end(), 0.0) / 24;
  EXPECT_LT(mean_coarse, -0.015);
  EXPECT_NEAR(mean_fine / mean_coarse, 0.58, 0.1);
}

// Inside a contact the resolved law is the step law bit for bit: the window lies wholly in the
// contact, so the fraction is 1 and the middle is the evaluation itself.
TEST(ContactCrossing, ForcesInsideAContactAreTheStepLawsBitForBit) {
  auto forces = [](ContactCrossing crossing, unsigned effects) {
    auto c = test::disk_scene(effects, "gear6");
    params_of<NormalContact>(c).crossing = crossing;
    c.dt_s = 1e-7;
    // Overlapping by 0.1 r and closing slowly: deep inside the contact for the whole run.
    c.bodies = {test::disk_at(0, 0, r, 0.01, 0.002, 3), test::disk_at(1.9 * r, 0, r, -0.01)};
    auto run = make_runner(c);
    run->advance(50);
    return std::vector<double>{run->world().disks.force(0, 0), run->world().disks.force(1, 0),
                               run->world().disks.velocity(0, 1),
                               run->world().disks.velocity(1, 1)};
  };
  for (const unsigned effects : {0u, effect_friction}) {
    const auto a = forces(ContactCrossing::step, effects);
    const auto b = forces(ContactCrossing::resolved, effects);
    ASSERT_NE(a[0], 0.0);
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << k;
  }
}

// Two disks that touch in the second half of the window around an evaluation: today they feel
// nothing until the next step, resolved they feel part of the damping's push already.
TEST(ContactCrossing, DisksAboutToTouchFeelPartOfTheContactForce) {
  auto first_force = [](ContactCrossing crossing) {
    auto c = test::disk_scene(0, "verlet");
    params_of<NormalContact>(c).crossing = crossing;
    c.dt_s = 1e-5;
    // Closing at 0.2 m/s, a gap of 0.5 µm: it closes 1 µm in half a step.
    c.bodies = {test::disk_at(0, 0, r, 0.1), test::disk_at(2 * r + 0.5e-6 + 2e-6, 0, r, -0.1)};
    auto run = make_runner(c);
    run->advance(1);  // the drift closes 2 µm
    return run->world().disks.force(0, 0);
  };
  EXPECT_EQ(first_force(ContactCrossing::step), 0.0);
  EXPECT_LT(first_force(ContactCrossing::resolved), 0.0);  // pushes disk 1 back (−x)
}

// An oblique collision of round disks with friction (offset 1.2 r across), and the same in
// LAMMPS gran/hooke, the law of SPEC 2.3 (lammps/oblique_friction.in, its final.dump), both with
// velocity Verlet. At t_c/2000 the step law is LAMMPS's at that step, to rounding; the resolved
// one is LAMMPS's at t_c/20000 (the converged collision) to 5e-5 of the closing speed, closer
// than LAMMPS's own at t_c/2000, which carries the onset and release error.
TEST(ContactCrossing, ObliqueFrictionalCollisionsEqualLammpsAtAFineStep) {
  struct Out {
    double vx, vy, spin;  // disk 1 after; both disks spin alike
  };
  const Out lammps_2000{-0.0063731739367578928, -0.054925953082236398, 26.671538763136979};
  const Out lammps_20000{-0.0063593610723183865, -0.054915610203179081, 26.671465734853754};
  auto collide = [](ContactCrossing crossing) {
    auto c = test::disk_scene(effect_friction, "verlet");
    params_of<NormalContact>(c).crossing = crossing;
    Material mat;
    const PairKind pair{"", mat.normal_stiffness, mat.normal_damping,
                        disk_mass(r, mat.density) / 2};
    c.dt_s = pair.contact_time() / 2000;
    const double offset = 1.2 * r, along = std::sqrt(4 * r * r - offset * offset) + 0.1 * r;
    c.bodies = {test::disk_at(0, 0, r, 0.1), test::disk_at(along, offset, r, -0.1)};
    auto run = make_runner(c);
    run->advance(21186);
    const auto& d = run->world().disks;
    EXPECT_EQ(run->spins()->omega[0], run->spins()->omega[1]);
    return Out{d.velocity(0, 0), d.velocity(1, 0), run->spins()->omega[0]};
  };
  const Out step = collide(ContactCrossing::step);
  EXPECT_NEAR(step.vx, lammps_2000.vx, 1e-12);
  EXPECT_NEAR(step.vy, lammps_2000.vy, 1e-12);
  EXPECT_NEAR(step.spin, lammps_2000.spin, 1e-10);
  const Out resolved = collide(ContactCrossing::resolved);
  const double speed = 0.2;
  EXPECT_NEAR(resolved.vx, lammps_20000.vx, 5e-5 * speed);
  EXPECT_NEAR(resolved.vy, lammps_20000.vy, 5e-5 * speed);
  EXPECT_NEAR(resolved.spin, lammps_20000.spin, 1e-5 * lammps_20000.spin);
  EXPECT_LT(std::abs(resolved.vx - lammps_20000.vx), 0.5 * std::abs(step.vx - lammps_20000.vx));
}

// Eq. 3 as printed, F_N = Y ξ − γ m_eff |v_i − v_j|, is even in time: a head-on collision runs
// the same forwards and backwards and gives back all of its speed, against exp(−γ t_c/2) = 0.48
// with the damping along the normal.
TEST(ContactDamping, PrintedFormMakesAHeadOnCollisionElastic) {
  const double ours = restitution("gear6", ContactCrossing::step, 0.1, 200);
  const double printed =
      restitution("gear6", ContactCrossing::step, 0.1, 200, ContactDamping::printed);
  EXPECT_NEAR(ours, paper_restitution(), 0.005);
  EXPECT_NEAR(printed, 1.0, 0.005);
}

// The printed damping pulls the disks together while they approach (ours pushes them apart)
// and while they slide past each other (ours ignores the tangential motion).
TEST(ContactDamping, PrintedFormPullsWhileDisksApproachOrSlide) {
  auto first_force = [](ContactDamping damping, double vx, double vy) {
    auto c = test::disk_scene(0, "gear6");
    params_of<NormalContact>(c).damping = damping;
    c.dt_s = 1e-8;
    // Overlap 1 µm: the elastic push Y ξ = 0.01 N is below the damping's γ m_eff |v| ≈ 0.026 N.
    c.bodies = {test::disk_at(0, 0, r, vx, vy), test::disk_at(2 * r - 1e-6, 0, r, -vx, -vy)};
    auto run = make_runner(c);
    run->advance(1);
    return run->world().disks.force(0, 0);  // along x, the normal: > 0 pulls disk 1 to disk 2
  };
  EXPECT_LT(first_force(ContactDamping::normal, 0.1, 0), 0.0);
  EXPECT_GT(first_force(ContactDamping::printed, 0.1, 0), 0.0);
  EXPECT_LT(first_force(ContactDamping::normal, 0, 0.1), 0.0);  // the elastic push only
  EXPECT_GT(first_force(ContactDamping::printed, 0, 0.1), 0.0);
}

TEST(ContactOptions, SceneFilesNameThemInTheContactTable) {
  const auto c = parse_scene_text(R"([scene]
model = "disk"
effects = ["contact"]
[contact]
crossing = "resolved"
damping = "printed"
[run]
until = 1e-3
[[body]]
kind = "disk"
x = [0.0, 0.0]
r = 1e-3
)",
                                  "mem.toml");
  EXPECT_EQ(params_of<NormalContact>(c).crossing, ContactCrossing::resolved);
  EXPECT_EQ(params_of<NormalContact>(c).damping, ContactDamping::printed);
  const SceneConfig defaults;
  EXPECT_TRUE(params_of<NormalContact>(defaults).is_default());
  EXPECT_THROW(
      parse_scene_text("[scene]\nmodel = \"disk\"\neffects = [\"contact\"]\n[contact]\n"
                       "crossing = \"sub\"\n[run]\nuntil = 1e-3\n[[body]]\nkind = \"disk\"\n"
                       "x = [0.0, 0.0]\nr = 1e-3\n",
                       "mem.toml"),
      SceneError);
}

}  // namespace
}  // namespace sandpile
