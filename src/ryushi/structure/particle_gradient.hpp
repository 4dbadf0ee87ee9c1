#pragma once
// ParticleGradient<dim>: the quadratic-fit gradient of every solid particle over its bonds and
// their images across the symmetry planes, as weights (operators/local_fit.hpp; the corrected
// MPS gradient where the quadratic fit is singular, as in solid_recovery.hpp):
//   grad f_i = sum_e (f_j(e) - f_i) g_e^T,        div S_i = sum_e (S_j(e) - S_i) g_e,
// an image's value reflected (u -> M u, S -> M S M, M the mirror). Built from the reference
// positions for one increment of the inelastic solid (structure/inelastic_solid.hpp) and thrown
// away after it, so it never has to follow a reordering of the particles.
#include <span>
#include <vector>

#include "ryushi/neighbors/bond_list.hpp"
#include "ryushi/structure/solid_recovery.hpp"
#include "ryushi/structure/symmetry_planes.hpp"

namespace ryushi::structure {

template <int dim>
class ParticleGradient {
 public:
  /// Weights of the particles with in_system[i]; `radius`: per-particle re_i (empty: re).
  ParticleGradient(std::span<const Vec<dim>> x, const neighbors::BondList<dim>& bonds, const std::vector<bool>& in_system,
                   Real re, std::span<const Real> radius, std::span<const SymmetryPlane> symmetry);

  /// grad u at particle i (zero for a particle not in the system or whose bonds do not span dim).
  Tensor<dim> of(Index i, std::span<const Vec<dim>> u) const;
  /// div S at particle i of a symmetric tensor field S.
  Vec<dim> divergence(Index i, std::span<const Tensor<dim>> s) const;

 private:
  std::vector<std::size_t> first_;  ///< per particle: its first entry (size: particles + 1)
  std::vector<Index> partner_;
  std::vector<std::uint8_t> flips_;
  std::vector<Vec<dim>> weight_;
};

extern template class ParticleGradient<2>;
extern template class ParticleGradient<3>;

}  // namespace ryushi::structure
