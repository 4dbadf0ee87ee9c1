#include "ryushi/structure/j2_plasticity.hpp"

#include <cmath>

namespace ryushi::structure {

namespace {
Tensor3 deviator(const Tensor3& t) { return t - t.trace() / 3 * Tensor3::Identity(); }
}  // namespace

Real mises(const Tensor3& stress) {
  const Tensor3 s = deviator(stress);
  return std::sqrt(1.5 * s.cwiseProduct(s).sum());
}

J2Return j2_return(const J2Material& m, const Tensor3& strain, const J2State& committed) {
  J2Return out;
  out.state = committed;
  const Tensor3 elastic = strain - committed.plastic_strain;
  const Real pressure = m.bulk * elastic.trace();
  const Tensor3 s_trial = 2 * m.mu * deviator(elastic);
  const Real q_trial = std::sqrt(1.5 * s_trial.cwiseProduct(s_trial).sum());
  const Real yield = m.yield_stress + m.hardening * committed.equivalent_plastic_strain;
  if (q_trial <= yield) {
    out.stress = s_trial + pressure * Tensor3::Identity();
    return out;
  }
  const Real d_alpha = (q_trial - yield) / (3 * m.mu + m.hardening);
  const Tensor3 direction = 1.5 * s_trial / q_trial;  // d eps_p / d alpha
  out.yielded = true;
  out.state.plastic_strain += d_alpha * direction;
  out.state.equivalent_plastic_strain += d_alpha;
  out.deviator_ratio = 1 - 3 * m.mu * d_alpha / q_trial;
  out.stress = out.deviator_ratio * s_trial + pressure * Tensor3::Identity();
  return out;
}

J2Return j2_return_plane_stress(const J2Material& m, Tensor3 strain, const J2State& committed, Real* strain_zz) {
  // sigma_zz(eps_zz) increases with eps_zz, with a slope between K + 4 mu / 3 (elastic) and
  // K + (4/3) mu H / (3 mu + H) > 0 (plastic): Newton from the elastic guess, its slope numerical.
  strain(0, 2) = strain(2, 0) = strain(1, 2) = strain(2, 1) = 0;
  const Real lambda = m.bulk - 2 * m.mu / 3;
  const Tensor3& p = committed.plastic_strain;
  strain(2, 2) = p(2, 2) - lambda / (lambda + 2 * m.mu) * (strain(0, 0) + strain(1, 1) - p(0, 0) - p(1, 1));
  J2Return r = j2_return(m, strain, committed);
  const Real tolerance = 1e-12 * std::max(m.yield_stress, 1e-300);
  for (int k = 0; k < 60 && std::abs(r.stress(2, 2)) > tolerance; ++k) {
    const Real h = 1e-7 * std::max(std::abs(strain(2, 2)), m.yield_stress / m.mu);
    Tensor3 probe = strain;
    probe(2, 2) += h;
    const Real slope = (j2_return(m, probe, committed).stress(2, 2) - r.stress(2, 2)) / h;
    strain(2, 2) -= r.stress(2, 2) / slope;
    r = j2_return(m, strain, committed);
  }
  if (strain_zz) *strain_zz = strain(2, 2);
  return r;
}

}  // namespace ryushi::structure
