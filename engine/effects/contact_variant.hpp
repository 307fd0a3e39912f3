// The scene's pair laws under a contact treatment other than the default (contact_params.hpp):
// the same laws, with the normal damping as printed in the paper and/or the contact's onset and
// release resolved inside the step. A separate type with its own loops (variant_contacts.hpp),
// so that the default laws and their loops stay as they are.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "engine/effects/contact_params.hpp"
#include "engine/effects/pair_laws.hpp"

namespace sandpile {

struct NormalContact;

// Eq. 3 and 8 as printed: F_N = Y ξ − γ m_eff |v_i − v_j|. The damping term does not change sign
// with the motion: it pulls while the disks approach as while they separate.
inline double printed_normal_force(const ContactGeometry& g, double relative_speed,
                                   const Material& m) {
  return m.normal_stiffness * g.overlap_m - m.normal_damping * g.effective_mass * relative_speed;
}

// A contact's geometry and what the variants read besides: the magnitude of the relative
// velocity of the disks' centres (the printed damping) and half the window the force stands
// for (a step: the force of one evaluation acts for one step).
struct VariantGeometry {
  ContactGeometry contact;
  double relative_speed;  // |v_i − v_j|, m/s
  double half_window_s;
};

// The part of the window [−h, h] around the evaluation in which the disks overlap, along the
// straight path ξ(τ) = ξ − ṡ τ (ṡ the normal speed): the fraction of the window and its middle τ
// (s). Fraction 1 and middle 0 when the whole window is in contact.
struct ContactWindow {
  double fraction, middle_s;
};

inline ContactWindow contact_window(double overlap_m, double normal_speed, double half_s) {
  double a = -half_s, b = half_s;
  if (normal_speed < 0)
    a = std::max(a, overlap_m / normal_speed);  // approaching: in contact after the crossing
  else if (normal_speed > 0)
    b = std::min(b, overlap_m / normal_speed);  // separating: in contact before it
  else if (!(overlap_m > 0))
    return {0, 0};
  if (!(b > a)) return {0, 0};
  if (a == -half_s && b == half_s) return {1, 0};
  return {(b - a) / (2 * half_s), 0.5 * (a + b)};
}

template <class Laws, ContactCrossing Crossing, ContactDamping Damping>
struct ContactVariant;

template <ContactCrossing Crossing, ContactDamping Damping, class... Ls>
struct ContactVariant<PairLaws<Ls...>, Crossing, Damping> {
  using Base = PairLaws<Ls...>;
  static constexpr bool needs_rotation = Base::needs_rotation;
  using SpinState = typename Base::SpinState;
  static constexpr bool resolved = Crossing == ContactCrossing::resolved;
  static constexpr bool printed = Damping == ContactDamping::printed;

  // The laws in list order, NormalContact's in the chosen damping form; under resolved
  // crossing, at the middle of the window's contact part and scaled by its fraction (every law
  // of a scene is linear in the overlap or, as the Coulomb limit, proportional to a force that
  // is, so this is the window's mean force to the order of the path's curvature).
  static PairForce evaluate(const VariantGeometry& vg, const Material& m) {
    PairForce f;
    ContactGeometry g = vg.contact;
    double fraction = 1;
    if constexpr (resolved) {
      const auto w = contact_window(g.overlap_m, g.normal_speed, vg.half_window_s);
      if (w.fraction == 0) return f;
      fraction = w.fraction;
      g.overlap_m -= g.normal_speed * w.middle_s;
    }
    (law<Ls>(g, vg.relative_speed, m, f), ...);
    if constexpr (resolved) {
      f.normal *= fraction;
      f.tangential *= fraction;
    }
    return f;
  }

  // How far apart (m) two disks may be and still feel a force at this evaluation: the distance
  // the gap closes or opens in half a window.
  static double reach_margin(double normal_speed, double half_s) {
    if constexpr (resolved)
      return std::abs(normal_speed) * half_s;
    else
      return 0;
  }

 private:
  template <class L>
  static void law(const ContactGeometry& g, double relative_speed, const Material& m,
                  PairForce& f) {
    if constexpr (printed && std::is_same_v<L, NormalContact>)
      f.normal = printed_normal_force(g, relative_speed, m);
    else
      L::pair_force(g, m, f);
  }
};

// Calls f.template operator()<V>() with the variant of Laws the parameters choose; never with
// the default (the caller runs the default laws itself).
template <class Laws, class F>
void with_contact_variant(const ContactParams& p, F&& f) {
  using C = ContactCrossing;
  using D = ContactDamping;
  if (p.crossing == C::resolved && p.damping == D::printed)
    f.template operator()<ContactVariant<Laws, C::resolved, D::printed>>();
  else if (p.crossing == C::resolved)
    f.template operator()<ContactVariant<Laws, C::resolved, D::normal>>();
  else
    f.template operator()<ContactVariant<Laws, C::step, D::printed>>();
}

}  // namespace sandpile
