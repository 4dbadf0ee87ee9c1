#pragma once
// Recovery of strain and stress from a static solid solution.
//
// Displacement gradient by the quadratic least-squares fit over the particle's bonds
// (operators/local_fit.hpp; weights w/r^2, pair radius (re_i + re_j)/2), exact for quadratic
// fields wherever the fit is regular (surfaces included), else by the corrected MPS gradient
//   G_i = [ sum_j w (u_j - u_i)(x_j - x_i)^T / r^2 ] [ sum_j w (x_j - x_i)(x_j - x_i)^T / r^2 ]^-1,
// exact for linear fields; on the interior of a lattice both equal the MPS gradient. Strain
// eps = (G + G^T)/2;
// stress by Hooke's law sigma = lambda tr(eps) I + 2 mu eps (2D: lambda of plane stress or
// plane strain, elastic_constants.hpp; s_zz = 0 in plane stress, nu (s_xx + s_yy) in plane
// strain); von Mises s_vm = sqrt(3/2 s':s') of the full 3 x 3 stress.
#include <span>
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/neighbors/bond_list.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/symmetry_planes.hpp"

namespace ryushi::structure {

template <int dim>
using Tensor = Eigen::Matrix<Real, dim, dim>;

/// G_i of particle i over its unbroken bonds (and their images across the symmetry planes,
/// symmetry_planes.hpp); `radius`: per-particle re_i (empty: re). A particle whose bonds do not
/// span dim dimensions gets G = 0.
template <int dim>
Tensor<dim> displacement_gradient(Index i, std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
                                  const neighbors::BondList<dim>& bonds, Real re,
                                  std::span<const Real> radius = {}, std::span<const SymmetryPlane> symmetry = {});

/// The 3 x 3 stress of a (plane) strain by Hooke's law.
template <int dim>
Tensor<3> hooke_stress(const Tensor<dim>& strain, const ElasticConstants& c);

/// sqrt(3/2 s':s'), s' the deviator.
Real von_mises(const Tensor<3>& stress);

/// Writes the Strain*, Stress* (2D: xx, yy, xy and stress_zz; 3D: all six), VonMises and
/// DeformedPosition fields (structure/solid_fields.hpp) of the particles with material[i]
/// non-null, from the Displacement field and the reference positions x (those the bonds were
/// made at); others get zero (deformed position = their position).
/// Adds the fields recover_stress writes (strain, stress, von Mises stress, deformed position).
template <int dim>
void add_recovered_fields(ParticleStore<dim>& store);

/// Overwrites the Stress* and VonMises fields of the particles with in_system[i] by `stress`
/// (3 x 3 each): a stress that is not Hooke's law of the strain (an elastic-plastic return).
template <int dim>
void write_stress_fields(ParticleStore<dim>& store, const std::vector<Tensor<3>>& stress,
                         const std::vector<bool>& in_system);

/// The 3 x 3 stress of every particle from the Stress* fields (zero where absent).
template <int dim>
std::vector<Tensor<3>> read_stress_fields(const ParticleStore<dim>& store);

template <int dim>
void recover_stress(ParticleStore<dim>& store, std::span<const Vec<dim>> x, const neighbors::BondList<dim>& bonds,
                    const std::vector<const ElasticConstants*>& material, Real re,
                    std::span<const Real> radius = {}, std::span<const SymmetryPlane> symmetry = {});

}  // namespace ryushi::structure
