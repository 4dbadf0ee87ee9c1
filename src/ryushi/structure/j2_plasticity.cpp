#include "ryushi/structure/j2_plasticity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ryushi::structure {

namespace {

Tensor3 deviator(const Tensor3& t) { return t - t.trace() / 3 * Tensor3::Identity(); }

/// d alpha of a creep step: the root of g(x) = x - dt creep_rate(q_tr - 3 mu x) on
/// [0, q_tr / (3 mu)]. g is increasing and concave, so Newton from x = 0 approaches the root
/// from below and never leaves the interval.
Real creep_increment(const J2Material& m, Real q_trial, Real damage, Real dt) {
  const Real k = 3 * m.mu, upper = q_trial / k;
  Real x = 0;
  for (int it = 0; it < 100; ++it) {
    const Real q = std::max(q_trial - k * x, 0.0);
    const Real rate = creep_rate(m, damage, q);
    const Real slope = 1 + (q > 0 ? dt * m.creep_exponent * k * rate / q : 0);  // g'(x)
    const Real next = std::min(x - (x - dt * rate) / slope, upper);
    if (std::abs(next - x) <= 1e-14 * std::max(upper, 1e-300)) return next;
    x = next;
  }
  return x;
}

}  // namespace

Real mises(const Tensor3& stress) {
  const Tensor3 s = deviator(stress);
  return std::sqrt(1.5 * s.cwiseProduct(s).sum());
}

Real stress_scale(const J2Material& m) {
  return m.flow == InelasticFlow::creep ? m.reference_stress : m.yield_stress;
}

J2Return j2_return(const J2Material& m, const Tensor3& strain, const J2State& committed, Real time_step) {
  J2Return out;
  out.state = committed;
  const Tensor3 elastic = strain - committed.plastic_strain;
  const Real pressure = m.bulk * elastic.trace();
  const Tensor3 s_trial = 2 * m.mu * deviator(elastic);
  const Real q_trial = std::sqrt(1.5 * s_trial.cwiseProduct(s_trial).sum());
  const Real overstress = q_trial - m.yield_stress - m.hardening * committed.equivalent_plastic_strain;
  Real d_alpha = 0;
  switch (m.flow) {
    case InelasticFlow::plastic:
      if (overstress > 0) d_alpha = overstress / (3 * m.mu + m.hardening);
      break;
    case InelasticFlow::viscoplastic:
      if (overstress > 0) d_alpha = overstress / (3 * m.mu + m.hardening / 2 + m.viscosity / time_step);
      break;
    case InelasticFlow::creep:
      if (q_trial > 0 && time_step > 0) d_alpha = creep_increment(m, q_trial, committed.damage, time_step);
      break;
  }
  if (!(d_alpha > 0)) {
    out.stress = s_trial + pressure * Tensor3::Identity();
    return out;
  }
  const Tensor3 direction = 1.5 * s_trial / q_trial;  // d eps_p / d alpha
  out.yielded = true;
  out.state.plastic_strain += d_alpha * direction;
  out.state.equivalent_plastic_strain += d_alpha;
  out.deviator_ratio = 1 - 3 * m.mu * d_alpha / q_trial;
  out.stress = out.deviator_ratio * s_trial + pressure * Tensor3::Identity();
  return out;
}

J2Return j2_return_plane_stress(const J2Material& m, Tensor3 strain, const J2State& committed, Real time_step,
                                Real* strain_zz) {
  // sigma_zz(eps_zz) increases with eps_zz, with a slope between K + 4 mu / 3 (elastic) and
  // K + (4/3) mu H / (3 mu + H) > 0 (plastic), with a kink where the return starts: Newton from
  // the elastic guess, its slope numerical, kept inside a bracket of the root (bisection where
  // a step would leave it, as across the kink).
  strain(0, 2) = strain(2, 0) = strain(1, 2) = strain(2, 1) = 0;
  const Real lambda = m.bulk - 2 * m.mu / 3;
  const Tensor3& p = committed.plastic_strain;
  strain(2, 2) = p(2, 2) - lambda / (lambda + 2 * m.mu) * (strain(0, 0) + strain(1, 1) - p(0, 0) - p(1, 1));
  J2Return r = j2_return(m, strain, committed, time_step);
  const Real scale = stress_scale(m);
  const Real tolerance = 1e-12 * std::max(scale, 1e-300);
  Real lo = -std::numeric_limits<Real>::infinity(), hi = std::numeric_limits<Real>::infinity();
  for (int k = 0; k < 200 && std::abs(r.stress(2, 2)) > tolerance; ++k) {
    (r.stress(2, 2) < 0 ? lo : hi) = strain(2, 2);
    const Real h = 1e-7 * std::max(std::abs(strain(2, 2)), scale / m.mu);
    Tensor3 probe = strain;
    probe(2, 2) += h;
    const Real slope = (j2_return(m, probe, committed, time_step).stress(2, 2) - r.stress(2, 2)) / h;
    Real next = strain(2, 2) - r.stress(2, 2) / slope;
    if (!(slope > 0) || !(next > lo && next < hi)) {
      if (std::isfinite(lo) && std::isfinite(hi)) next = 0.5 * (lo + hi);
      else next = strain(2, 2) - r.stress(2, 2) / (m.bulk + 4 * m.mu / 3);  // the elastic slope
    }
    if (next == strain(2, 2)) break;
    strain(2, 2) = next;
    r = j2_return(m, strain, committed, time_step);
  }
  if (strain_zz) *strain_zz = strain(2, 2);
  return r;
}

Real damage_rate(const J2Material& m, Real damage, Real q) {
  if (m.flow != InelasticFlow::creep || m.damage_rate <= 0) return 0;
  return m.damage_rate * std::pow(q / m.reference_stress, m.damage_stress_exponent) /
         std::pow(std::max(1 - damage, 1e-12), m.damage_exponent);
}

Real creep_rate(const J2Material& m, Real damage, Real q) {
  if (m.flow != InelasticFlow::creep) return 0;
  return m.creep_rate * std::pow(q / (m.reference_stress * std::max(1 - damage, 1e-12)), m.creep_exponent);
}

Real damage_after(const J2Material& m, Real damage, Real q, Real time_step) {
  if (m.flow != InelasticFlow::creep || m.damage_rate <= 0 || time_step <= 0) return damage;
  const Real phi1 = m.damage_exponent + 1;
  const Real left = std::pow(1 - damage, phi1) -
                    phi1 * m.damage_rate * std::pow(q / m.reference_stress, m.damage_stress_exponent) * time_step;
  return left <= 0 ? 1.0 : 1 - std::pow(left, 1 / phi1);
}

}  // namespace ryushi::structure
