#pragma once
// Probe "wall_force": the total pressure force of the fluid on the region's boundary particles
// (those that carry a pressure and are not fluid: wall particles, a solid's wet face; columns
// fx, fy[, fz]; N in 3D, N/m per unit thickness in 2D): the sum of F_j of pressure_force.hpp.
// (The solver's minimum form, P_j - min P, has pair terms that do not cancel between fluid
// particles: their wall share is not a force on the wall.) Dummy particles carry no pressure
// and are not counted. A wall body thinner than the gradient's radius (fewer wall layers than
// floor(re_gradient / l0): a fluid particle one spacing from the wall has partners among the
// dummies behind it) reads low, about 3 % with two layers at re = 3.1 l0: a warning().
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
  void prepare(const scheme::Context<dim>& ctx) override;
  std::vector<std::string> warnings() const override { return warnings_; }
  std::vector<double> sample(const scheme::Context<dim>& ctx) override;
  /// The force now (reads field::Pressure; InputError naming the probe when it is absent).
  Vec<dim> force(const scheme::Context<dim>& ctx);

 private:
  std::string name_;
  const io::CaseSpec* spec_;
  geometry::Region<dim> region_;
  std::vector<std::string> warnings_;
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
