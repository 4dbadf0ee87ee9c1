#pragma once
// Exact plane elasticity solutions used as boundary data and as validation references
// (references.md sections 1 and 2). One place, so boundary conditions and validation agree.
//
// Timoshenko & Goodier cantilever (references.md 1.1): x in [0, L] (x = 0 the clamped end,
// load at x = L), y in [-D/2, D/2], unit thickness, I = D^3/12, end load P along +y:
//   u_x = -P y/(6EI) [ (6L - 3x) x + (2 + nu)(y^2 - D^2/4) ]
//   u_y =  P/(6EI)   [ 3 nu y^2 (L - x) + (4 + 5nu) D^2 x/4 + (3L - x) x^2 ]
//   s_xx = -P (L - x) y / I,  s_yy = 0,  s_xy = P/(2I) (D^2/4 - y^2)
// Plane strain: E -> E/(1 - nu^2), nu -> nu/(1 - nu) in the displacements (stresses unchanged).
//
// Kirsch plate with a hole (references.md 2.1, 2.2): radius a, far-field tension s along x,
//   s_xx = s [1 - a^2/r^2 (3/2 cos2t + cos4t) + 3a^4/(2r^4) cos4t], ... ;
//   u_x = a s/(8mu) [ (r/a)(k+1) cos t + 2(a/r)((1+k) cos t + cos3t) - 2(a^3/r^3) cos3t ],
//   u_y = a s/(8mu) [ (r/a)(k-3) sin t + 2(a/r)((1-k) sin t + sin3t) - 2(a^3/r^3) sin3t ],
// k = 3 - 4nu (plane strain), (3 - nu)/(1 + nu) (plane stress).
#include <array>

#include "ryushi/core/types.hpp"

namespace ryushi::structure {

/// Plane stress tensor components (s_xx, s_yy, s_xy), Pa.
using PlaneStress = std::array<Real, 3>;

struct TimoshenkoBeam {
  Real load = 0;    ///< P, force per unit thickness (N/m), +y
  Real length = 0;  ///< L, m
  Real depth = 0;   ///< D, m
  Real young = 0;   ///< E, Pa
  Real poisson = 0; ///< nu
  bool plane_strain = false;

  Vec<2> displacement(const Vec<2>& x) const;
  PlaneStress stress(const Vec<2>& x) const;
  /// v(L, 0) = P L^3/(3EI) + (4 + 5nu) P D^2 L/(24EI) (with the plane-strain substitution).
  Real tip_deflection() const;
};

struct KirschPlate {
  Real stress_far = 0;  ///< s, Pa, along x
  Real radius = 0;      ///< a, m
  Real young = 0;       ///< E, Pa
  Real poisson = 0;     ///< nu
  bool plane_strain = false;

  Vec<2> displacement(const Vec<2>& x) const;
  PlaneStress stress(const Vec<2>& x) const;
};

}  // namespace ryushi::structure
