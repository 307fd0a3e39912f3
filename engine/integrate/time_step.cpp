#include "engine/integrate/time_step.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sandpile {

double PairKind::omega0() const {
  return std::sqrt(stiffness / effective_mass);
}

double PairKind::contact_time() const {
  const double w0 = omega0();
  const double beta = damping_rate / 2;
  if (w0 > beta) return M_PI / std::sqrt(w0 * w0 - beta * beta);
  // No oscillation: the fastest relaxation rate of ẍ = −ω0² x − γ ẋ sets the time scale.
  const double fast = beta + std::sqrt(std::max(beta * beta - w0 * w0, 0.0));
  return M_PI / fast;
}

TimeStep time_step_from_pairs(const std::vector<PairKind>& kinds, double steps_per_contact) {
  if (kinds.empty()) throw std::invalid_argument("no pair kinds to derive a time step from");
  // The first kind is always a normal contact (pair_kinds puts it first).
  if (!(steps_per_contact >= 1))
    throw std::invalid_argument("steps per contact time must be at least 1");
  TimeStep best{
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), {}};
  for (const auto& k : kinds) {
    if (k.mode != PairKind::Mode::normal || k.stability_only)
      continue;  // bounded by stability only
    const double tc = k.contact_time();
    if (tc < best.contact_time_s) best = {tc / steps_per_contact, tc, k.name};
  }
  return best;
}

namespace {

// The linear test system of a kind: channels c with ẍ_c = −Σ K_cd x_d − Σ C_cd ẋ_d, each
// integrated by its own Gear order (translation or rotation), or all by Verlet.
struct TestSystem {
  Eigen::MatrixXd K, C;
  std::vector<int> values;  // Gear q per channel
};

TestSystem test_system(const IntegratorChoice& choice, const PairKind& kind) {
  TestSystem s;
  if (kind.mode == PairKind::Mode::tangential) {
    // Sliding contact of two disks with I = m r²/2 (SPEC 2.3): relative translation u along t
    // and the rolling coordinate φ (rate r_i ω_i + r_j ω_j), coupled through F_S = −γ_s m_eff v_t:
    // ü = −γ_s (u̇ − φ̇), φ̈ = 2 γ_s (u̇ − φ̇).
    const double g = kind.damping_rate;
    s.K = Eigen::MatrixXd::Zero(2, 2);
    s.C.resize(2, 2);
    s.C << g, -g, -2 * g, 2 * g;
    s.values = {choice.translation_values, choice.rotation_values};
  } else if (kind.mode == PairKind::Mode::spin) {
    // φ̈ = −γ φ̇, φ = r ω: the damping rate already sums the disk's contacts.
    s.K = Eigen::MatrixXd::Zero(1, 1);
    s.C = Eigen::MatrixXd::Constant(1, 1, kind.damping_rate);
    s.values = {choice.rotation_values};
  } else {
    s.K = Eigen::MatrixXd::Constant(1, 1, kind.stiffness / kind.effective_mass);
    s.C = Eigen::MatrixXd::Constant(1, 1, kind.damping_rate);
    s.values = {choice.translation_values};
  }
  return s;
}

// The corrector coefficients of gear.hpp, for a q known only at run time.
Eigen::VectorXd gear_coefficient_vector(int q) {
  Eigen::VectorXd c(q);
  auto fill = [&](const auto& coeff) {
    for (int i = 0; i < q; ++i) c[i] = coeff[static_cast<std::size_t>(i)];
  };
  switch (q) {
    case 3:
      fill(gear_coefficients<3>());
      break;
    case 4:
      fill(gear_coefficients<4>());
      break;
    case 5:
      fill(gear_coefficients<5>());
      break;
    case 6:
      fill(gear_coefficients<6>());
      break;
    default:
      throw std::logic_error("Gear values out of range");
  }
  return c;
}

// One Gear step on scaled derivatives: predictor P (Pascal, per channel), then
// r ← r_p + c_c Δ_c with Δ_c = (dt²/2) a_c(r_p) − r_{2,c}^p.
Eigen::MatrixXd gear_step_matrix(const TestSystem& s, double dt) {
  const auto channels = static_cast<int>(s.values.size());
  std::vector<int> offset(static_cast<std::size_t>(channels) + 1, 0);
  for (int c = 0; c < channels; ++c) offset[c + 1] = offset[c] + s.values[c];
  const int n = offset[channels];
  Eigen::MatrixXd pascal = Eigen::MatrixXd::Zero(n, n), corr = Eigen::MatrixXd::Zero(n, channels),
                  e = Eigen::MatrixXd::Zero(channels, n);
  for (int c = 0; c < channels; ++c) {
    const int q = s.values[c], o = offset[c];
    for (int i = 0; i < q; ++i) {
      double binom = 1;
      for (int j = i; j < q; ++j) {
        pascal(o + i, o + j) = binom;  // C(j, i)
        binom = binom * (j + 1) / (j + 1 - i);
      }
    }
    corr.block(o, c, q, 1) = gear_coefficient_vector(q);
    for (int d = 0; d < channels; ++d) {
      e(c, offset[d]) = -0.5 * dt * dt * s.K(c, d);  // r_0 = x
      e(c, offset[d] + 1) = -0.5 * dt * s.C(c, d);   // r_1 = ẋ dt
    }
    e(c, o + 2) -= 1;
  }
  return (Eigen::MatrixXd::Identity(n, n) + corr * e) * pascal;
}

// Velocity Verlet as LAMMPS runs it, on scaled (x, ẋ dt, ẍ dt²) per channel: half kick,
// drift, forces from x(t+dt) and the half-step velocity, half kick.
Eigen::MatrixXd verlet_step_matrix(const TestSystem& s, double dt) {
  const auto c = static_cast<int>(s.values.size());
  const int n = 3 * c;
  auto X = [](int ch) { return 3 * ch; };
  auto V = [](int ch) { return 3 * ch + 1; };
  auto A = [](int ch) { return 3 * ch + 2; };
  Eigen::MatrixXd half = Eigen::MatrixXd::Identity(n, n), drift = half, force = half;
  for (int ch = 0; ch < c; ++ch) {
    half(V(ch), A(ch)) = 0.5;
    drift(X(ch), V(ch)) = 1;
    force(A(ch), A(ch)) = 0;
    for (int d = 0; d < c; ++d) {
      force(A(ch), X(d)) = -dt * dt * s.K(ch, d);
      force(A(ch), V(d)) = -dt * s.C(ch, d);
    }
  }
  return half * force * drift * half;
}

}  // namespace

double amplification_radius(const IntegratorChoice& choice, const PairKind& kind, double dt) {
  const auto s = test_system(choice, kind);
  Eigen::MatrixXd m =
      choice.kind == IntegratorKind::verlet ? verlet_step_matrix(s, dt) : gear_step_matrix(s, dt);
  if (s.K.isZero()) {
    // Without a restoring force the positions feed back into nothing; their neutral (and
    // defective) eigenvalue 1 would only add rounding noise, so keep the velocity block.
    std::vector<int> keep;
    int index = 0;
    for (int q :
         choice.kind == IntegratorKind::verlet ? std::vector<int>(s.values.size(), 3) : s.values) {
      for (int k = 1; k < q; ++k) keep.push_back(index + k);
      index += q;
    }
    m = m(keep, keep).eval();
  }
  return Eigen::EigenSolver<Eigen::MatrixXd>(m, false).eigenvalues().cwiseAbs().maxCoeff();
}

double stability_bound(const IntegratorChoice& choice, const PairKind& kind) {
  // Gear-5 grows undamped oscillations at every step (by about h⁶ per step): "stable" means
  // growth per step below 1e-9, i.e. under 0.1 % over a million steps.
  constexpr double tolerance = 1e-9;
  const double rate = std::max(kind.omega0(), kind.damping_rate);
  if (!(rate > 0)) return std::numeric_limits<double>::infinity();
  auto stable = [&](double dt) { return amplification_radius(choice, kind, dt) <= 1 + tolerance; };
  // Walk up from a step far inside the stable region to the first unstable one, then bisect.
  double lo = 1e-3 / rate;
  if (!stable(lo)) throw std::logic_error("integrator unstable at the smallest step tried");
  double hi = lo;
  while (stable(hi)) {
    lo = hi;
    hi *= 1.05;
    if (hi > 1e3 / rate) return hi;
  }
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

double stability_bound(const IntegratorChoice& choice, const std::vector<PairKind>& kinds,
                       std::string* which) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& k : kinds) {
    const double b = stability_bound(choice, k);
    if (b < best) {
      best = b;
      if (which) *which = k.name;
    }
  }
  return best;
}

}  // namespace sandpile
