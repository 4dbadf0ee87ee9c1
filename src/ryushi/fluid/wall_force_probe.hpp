#pragma once
// scheme::Probe "wall_force": the total pressure force of the fluid on the region's wall particles
// (columns fx, fy[, fz]; N in 3D, N/m per unit thickness in 2D):
//
//   F = sum_{j wall in region} sum_{i fluid, r_ij < re} V0 d/n0 (P_i + P_j) (x_j - x_i)/r_ij^2 w(r_ij),
//   V0 = l0^d,  re, n0 = re_gradient and its lattice n0,  w of equation (7).
//
// This is the MPS pressure gradient in its symmetric (momentum-conserving) pair form
// (method.md section 1; the pair term of <grad P>_i with P_j - P_i replaced by P_j + P_i, which
// is the same gradient at a particle with a full neighbourhood, since sum_j (x_j - x_i)/r^2 w
// = 0 there): the force of fluid i on wall j is minus the pair's share of -V0 <grad P>_i, and
// fluid-fluid pairs cancel exactly, so F summed over every wall is the pressure force on the
// fluid, reversed. Its y-component over a flat wall is exactly P A for a uniform P, and
// exactly the integral of P along the wall face (half a spacing outside the first fluid row)
// for a P linear across it (a hydrostatic tank: the weight of the water above the floor), as
// long as the wall layers reach re deep. (The solver's minimum form, P_j - min P, has pair
// terms that do not cancel between fluid particles: their wall share is not a force on the
// wall.) Dummy particles carry no pressure and are not counted.
#include <optional>
#include <string>
#include <vector>

#include "ryushi/scheme/probe.hpp"
#include "ryushi/scheme/scheme_info.hpp"
#include "ryushi/geometry/region.hpp"

namespace ryushi::fluid {

template <int dim>
class WallForceProbe final : public scheme::Probe<dim> {
 public:
  WallForceProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup);
  const std::string& name() const override { return name_; }
  std::vector<std::string> columns() const override;
  std::vector<double> sample(const scheme::Context<dim>& ctx) override;
  /// The force now (reads field::Pressure; InputError naming the probe when it is absent).
  Vec<dim> force(const scheme::Context<dim>& ctx);

 private:
  std::string name_;
  geometry::Region<dim> region_;
  io::SourceRef source_;
  std::optional<neighbors::NeighborSearch<dim>> search_;  ///< over region walls + fluid, at re_gradient
  std::vector<Vec<dim>> x_;                               ///< the selected walls, then every fluid particle
  std::vector<Real> p_;
  neighbors::NeighborList pairs_;
};

/// The probe type "wall_force" (no keys of its own).
scheme::ProbeInfo wall_force_probe_info();

extern template class WallForceProbe<2>;
extern template class WallForceProbe<3>;

}  // namespace ryushi::fluid
