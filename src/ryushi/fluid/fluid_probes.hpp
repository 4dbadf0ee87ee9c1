#pragma once
// The free-surface flow probes (one column each, NaN when no particle qualifies). Every one
// looks only at the particles of its region (so a region shape can exclude splashes):
//
//   "pressure"  (point p, radius r):
//       P = mean of P_j over the region's particles with a pressure (fluid, wall) and
//           |x_j - p| <= r;                       [Pa]; the region's `kinds` choose fluid and/or wall
//   "surface_elevation"  (point p, width b = l0 by default):
//       eta = max over the region's fluid particles j with |(x_j - p) - ((x_j - p).e) e| <= b
//             of (x_j . e) + l0/2,                 [m]
//       e = -g/|g| the vertical (the last axis when gravity is zero): the top of the highest
//       fluid particle in the vertical band of half-width b through p (the particle fills l0
//       around its centre, so a resting layer of N rows on a floor at 0 gives eta = N l0);
//       p's vertical component does not matter. With `follow` = the name of a [boundary] of
//       type "motion", p moves with that boundary, p(t) = p + d(t) e (a probe at the wall of a
//       shaken tank).
//       `method = "kernel"` (radius R = 3 l0 by default) reads instead the kernel wave gauge of
//       fluid/kernel_gauge.hpp on that line (the fluid particles within R of it): continuous
//       in the particles' positions, so it resolves waves smaller than a spacing; `width`
//       then does not apply.
//   "surge_front"  (direction d):
//       Z = max over the region's fluid particles j of (x_j . d/|d|) + l0/2   [m]
//       (the leading edge of the front; a region of a thin layer near the floor gives the
//       front of the flow along it, without the splash above).
#include <optional>
#include <string>
#include <vector>

#include "ryushi/scheme/probe.hpp"
#include "ryushi/scheme/scheme_info.hpp"
#include "ryushi/fluid/motion_law.hpp"
#include "ryushi/geometry/region.hpp"

namespace ryushi::fluid {

template <int dim>
class PressureProbe final : public scheme::Probe<dim> {
 public:
  PressureProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup);
  const std::string& name() const override { return name_; }
  std::vector<std::string> columns() const override { return {"pressure"}; }
  void prepare(const scheme::Context<dim>& ctx) override { scheme::require_pressure<dim>(ctx.particles, source_, name_); }
  std::vector<double> sample(const scheme::Context<dim>& ctx) override { return {pressure(ctx.particles)}; }
  /// Mean pressure (Pa) around the point; NaN when no particle is within the radius. Throws
  /// InputError naming the probe when the store has no pressure field.
  double pressure(const ParticleStore<dim>& particles) const;

 private:
  std::string name_;
  geometry::Region<dim> region_;
  Vec<dim> point_;
  Real radius_;
  io::SourceRef source_;
};

template <int dim>
class SurfaceElevationProbe final : public scheme::Probe<dim> {
 public:
  SurfaceElevationProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup);
  const std::string& name() const override { return name_; }
  std::vector<std::string> columns() const override { return {"elevation"}; }
  std::vector<double> sample(const scheme::Context<dim>& ctx) override { return {elevation(ctx.particles, ctx.time)}; }
  /// Free-surface elevation (m, along up()) at time t; NaN when no fluid particle is in the band.
  double elevation(const ParticleStore<dim>& particles, Real time = 0) const;
  const Vec<dim>& up() const { return up_; }

 private:
  std::string name_;
  geometry::Region<dim> region_;
  Vec<dim> point_;
  Vec<dim> up_;
  Real width_;
  Real l0_;
  bool kernel_ = false;  ///< method "kernel" (else "top")
  Real radius_;          ///< the kernel gauge's radius
  std::optional<fluid::MotionLaw> follow_;  ///< the followed boundary's d(t)
  Vec<dim> follow_direction_ = Vec<dim>::Zero();
};

template <int dim>
class SurgeFrontProbe final : public scheme::Probe<dim> {
 public:
  SurgeFrontProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup);
  const std::string& name() const override { return name_; }
  std::vector<std::string> columns() const override { return {"front"}; }
  std::vector<double> sample(const scheme::Context<dim>& ctx) override { return {front(ctx.particles)}; }
  /// Front position (m, along the direction); NaN when the region holds no fluid particle.
  double front(const ParticleStore<dim>& particles) const;

 private:
  std::string name_;
  geometry::Region<dim> region_;
  Vec<dim> direction_;
  Real l0_;
};

/// The probe types "pressure", "surface_elevation" and "surge_front" with their keys.
scheme::ProbeInfo pressure_probe_info();
scheme::ProbeInfo surface_elevation_probe_info();
scheme::ProbeInfo surge_front_probe_info();

extern template class PressureProbe<2>;
extern template class PressureProbe<3>;
extern template class SurfaceElevationProbe<2>;
extern template class SurfaceElevationProbe<3>;
extern template class SurgeFrontProbe<2>;
extern template class SurgeFrontProbe<3>;

}  // namespace ryushi::fluid
