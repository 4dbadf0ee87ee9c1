#pragma once
// Probe "crack_length" (2D): the length of a body's crack (body key `cracks`) as it grows,
//   length = max(|b - a|, max s) - min(0, min s),   s = (x_j - a) . e,  e = (b - a)/|b - a|,
// over the ruptured particles j (field::Ruptured = 1) of the probe's region within `width`
// (default 1.5 l0) of the crack's line: the extent along the line of the initial crack and the ruptured particles'
// centres beside it. Column `length` (m); the initial length before any rupture.
#include <string>

#include "ryushi/geometry/region.hpp"
#include "ryushi/scheme/probe.hpp"
#include "ryushi/scheme/scheme_info.hpp"

namespace ryushi::structure {

template <int dim>
class CrackLengthProbe final : public scheme::Probe<dim> {
 public:
  /// InputError naming the probe for an unknown or ambiguous crack, a width <= 0, or 3D.
  CrackLengthProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup);
  const std::string& name() const override { return name_; }
  std::vector<std::string> columns() const override { return {"length"}; }
  std::vector<double> sample(const scheme::Context<dim>& ctx) override { return {length(ctx.particles)}; }
  double length(const ParticleStore<dim>& particles) const;

 private:
  std::string name_;
  geometry::Region<dim> region_;
  Vec<dim> from_ = Vec<dim>::Zero(), direction_ = Vec<dim>::Zero();
  Real initial_ = 0, width_ = 0;
};

scheme::ProbeInfo crack_length_probe_info();

extern template class CrackLengthProbe<2>;
extern template class CrackLengthProbe<3>;

}  // namespace ryushi::structure
