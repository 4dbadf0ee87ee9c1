#pragma once
// von Mises (J2) elastic-plastic material, small strain, linear isotropic hardening (method.md
// section 4, (13); references.md 3.3, 3.4): the radial return of each particle's stress.
//
//   sigma = K tr(eps - eps_p) I + 2 mu dev(eps - eps_p)
//   yield: q = sqrt(3/2 s:s) = sigma_Y + H alpha        (alpha: the equivalent plastic strain)
//   flow:  d eps_p = d alpha 3/2 s / q                  (associated; tr eps_p = 0)
// Return from the committed state (eps_p, alpha) for a total strain eps: trial s_tr =
// 2 mu dev(eps - eps_p), q_tr; if q_tr > sigma_Y + H alpha: d alpha = (q_tr - sigma_Y - H alpha)
// / (3 mu + H), s = (1 - 3 mu d alpha / q_tr) s_tr (exact for this model: the return is radial).
// 3 x 3 tensors throughout; plane strain has eps_zz = 0, plane stress the eps_zz that makes
// sigma_zz = 0 (found by Newton on the scalar, j2_return_plane_stress).
#include "ryushi/core/types.hpp"

namespace ryushi::structure {

using Tensor3 = Eigen::Matrix<Real, 3, 3>;

struct J2Material {
  Real mu = 0;            ///< shear modulus, Pa
  Real bulk = 0;          ///< K, Pa
  Real yield_stress = 0;  ///< sigma_Y, Pa
  Real hardening = 0;     ///< H, Pa
  static J2Material of(Real young, Real poisson, Real yield_stress, Real hardening) {
    return {young / (2 * (1 + poisson)), young / (3 * (1 - 2 * poisson)), yield_stress, hardening};
  }
};

struct J2State {
  Tensor3 plastic_strain = Tensor3::Zero();
  Real equivalent_plastic_strain = 0;  ///< alpha
};

struct J2Return {
  Tensor3 stress = Tensor3::Zero();
  J2State state;          ///< after the return
  bool yielded = false;   ///< the trial stress lay outside the yield surface
  Real deviator_ratio = 1;  ///< q / q_trial: the factor the return scaled the trial deviator by
};

/// The return from `committed` for the total strain `strain`.
J2Return j2_return(const J2Material& m, const Tensor3& strain, const J2State& committed);

/// Plane stress: `strain` with its zz component found so that sigma_zz = 0 (to 1e-12 sigma_Y;
/// the xz, yz components are zero). Returns the strain used in `strain_zz`.
J2Return j2_return_plane_stress(const J2Material& m, Tensor3 strain, const J2State& committed, Real* strain_zz = nullptr);

/// sqrt(3/2 s:s) of the deviator s of `stress`.
Real mises(const Tensor3& stress);

}  // namespace ryushi::structure
