#pragma once
// Lame constants of an elastic solid (method.md section 3):
//   mu = E / (2 (1 + nu))
//   lambda = nu E / ((1 + nu)(1 - 2 nu))   3D and 2D plane strain
//   lambda = nu E / ((1 + nu)(1 - nu))     2D plane stress (the seed's value)
#include "ryushi/core/types.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::structure {

struct ElasticConstants {
  Real young = 0;    ///< E, Pa
  Real poisson = 0;  ///< nu
  bool plane_strain = false;  ///< 2D only; 3D always uses the 3D lambda
  Real mu = 0;       ///< Pa
  Real lambda = 0;   ///< Pa, the value that enters the (plane) Navier equation (4)
};

/// K = E / (3 (1 - 2 nu)), the 3D bulk modulus (what plastic flow leaves unchanged).
inline Real bulk_modulus(Real young, Real poisson) { return young / (3 * (1 - 2 * poisson)); }
inline Real bulk_modulus(const ElasticConstants& c) { return bulk_modulus(c.young, c.poisson); }

/// Constants for E, nu in `dim` dimensions (2D: plane strain or plane stress).
template <int dim>
ElasticConstants elastic_constants(Real young, Real poisson, bool plane_strain) {
  ElasticConstants c{young, poisson, plane_strain, young / (2 * (1 + poisson)), 0};
  const bool three_d_lambda = dim == 3 || plane_strain;
  c.lambda = three_d_lambda ? poisson * young / ((1 + poisson) * (1 - 2 * poisson))
                            : poisson * young / ((1 + poisson) * (1 - poisson));
  if constexpr (dim == 3) c.plane_strain = false;
  return c;
}

/// Constants of an "elastic" material spec (plane = "stress" | "strain").
template <int dim>
ElasticConstants elastic_constants(const io::MaterialSpec& m) {
  return elastic_constants<dim>(m.young, m.poisson, m.plane == "strain");
}

}  // namespace ryushi::structure
