#pragma once
// von Mises (J2) inelastic materials, small strain (method.md section 4, (13), (15)-(17);
// references.md 3.3, 3.4, 4.1, 4.3): the radial return of each particle's stress.
//
//   sigma = K tr(eps - eps_p) I + 2 mu dev(eps - eps_p)
//   q = sqrt(3/2 s:s);  flow: d eps_p = d alpha 3/2 s / q  (associated; tr eps_p = 0)
// Trial s_tr = 2 mu dev(eps - eps_p), q_tr; the returned s = (1 - 3 mu d alpha / q_tr) s_tr, where
// the increment d alpha of the equivalent inelastic strain alpha over the step dt is, by flow:
//   plastic (rate-independent, linear isotropic hardening; yield q = sigma_Y + H alpha):
//     d alpha = (q_tr - sigma_Y - H alpha) / (3 mu + H)                       where positive
//   viscoplastic, the seed's (17) (overstress, eta = 1/gamma; hardening by the trapezoid rule):
//     d alpha / dt = (q - sigma_Y - H (alpha + d alpha / 2)) / eta  ->
//     d alpha = (q_tr - sigma_Y - H alpha) / (3 mu + H / 2 + eta / dt)        where positive
//   creep (Norton, the damage w of the step's start):
//     d alpha = dt rate (q / (sigma_ref (1 - w)))^n, q = q_tr - 3 mu d alpha  (Newton; g concave)
// Each is exact for its model within the step (the return is radial). The damage w grows at the
// step's end with the returned q held over the step (Kachanov-Rabotnov, integrated exactly):
//   (1 - w1)^(phi+1) = (1 - w0)^(phi+1) - (phi + 1) damage_rate (q / sigma_ref)^chi dt.
// 3 x 3 tensors throughout; plane strain has eps_zz = 0, plane stress the eps_zz that makes
// sigma_zz = 0 (found by Newton on the scalar, j2_return_plane_stress).
#include "ryushi/core/types.hpp"
#include "ryushi/structure/elastic_constants.hpp"

namespace ryushi::structure {

using Tensor3 = Eigen::Matrix<Real, 3, 3>;

enum class InelasticFlow { plastic, viscoplastic, creep };

struct J2Material {
  InelasticFlow flow = InelasticFlow::plastic;
  Real mu = 0;            ///< shear modulus, Pa
  Real bulk = 0;          ///< K, Pa
  Real yield_stress = 0;  ///< sigma_Y, Pa (plastic, viscoplastic)
  Real hardening = 0;     ///< H, Pa (plastic, viscoplastic)
  Real viscosity = 0;     ///< eta, Pa s (viscoplastic)
  Real creep_rate = 0;    ///< 1/s at reference_stress (creep)
  Real reference_stress = 1;  ///< Pa (creep)
  Real creep_exponent = 1;    ///< n (creep)
  Real damage_rate = 0;       ///< 1/s at reference_stress (creep; 0: no damage)
  Real damage_stress_exponent = 1;  ///< chi
  Real damage_exponent = 0;         ///< phi
  Real critical_damage = 1;         ///< w at which a particle has ruptured
  static J2Material of(Real young, Real poisson, Real yield_stress, Real hardening) {
    J2Material m;
    m.mu = young / (2 * (1 + poisson));
    m.bulk = bulk_modulus(young, poisson);
    m.yield_stress = yield_stress;
    m.hardening = hardening;
    return m;
  }
};

struct J2State {
  Tensor3 plastic_strain = Tensor3::Zero();
  Real equivalent_plastic_strain = 0;  ///< alpha
  Real damage = 0;                     ///< w (creep), in [0, 1]
};

struct J2Return {
  Tensor3 stress = Tensor3::Zero();
  J2State state;          ///< after the return
  bool yielded = false;   ///< the trial stress lay outside the yield surface
  Real deviator_ratio = 1;  ///< q / q_trial: the factor the return scaled the trial deviator by
};

/// The return from `committed` for the total strain `strain` at the end of a step of length
/// `time_step` (s; used by the rate forms, which need it > 0).
J2Return j2_return(const J2Material& m, const Tensor3& strain, const J2State& committed, Real time_step = 0);

/// Plane stress: `strain` with its zz component found so that sigma_zz = 0 (to 1e-12 of the
/// stress scale; the xz, yz components are zero). Returns the strain used in `strain_zz`.
J2Return j2_return_plane_stress(const J2Material& m, Tensor3 strain, const J2State& committed, Real time_step = 0,
                                Real* strain_zz = nullptr);

/// The damage at the end of a step of `time_step` at von Mises stress q from `damage` (creep;
/// unchanged for the other flows), capped at 1.
Real damage_after(const J2Material& m, Real damage, Real q, Real time_step);

/// The damage rate dw/dt at von Mises stress q and damage w (creep; 0 for the other flows).
Real damage_rate(const J2Material& m, Real damage, Real q);

/// The creep rate d alpha/dt at von Mises stress q and damage w (creep; 0 for the other flows).
Real creep_rate(const J2Material& m, Real damage, Real q);

/// The stress scale of the material for tolerances: sigma_Y, or the creep reference stress.
Real stress_scale(const J2Material& m);

/// sqrt(3/2 s:s) of the deviator s of `stress`.
Real mises(const Tensor3& stress);

}  // namespace ryushi::structure
