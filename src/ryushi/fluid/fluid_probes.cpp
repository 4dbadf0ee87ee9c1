#include "ryushi/fluid/fluid_probes.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "ryushi/fluid/kernel_gauge.hpp"
#include "ryushi/fluid/pressure_carriers.hpp"
#include "ryushi/fluid/wall_motion.hpp"

namespace ryushi::fluid {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string probe_where(const io::ProbeSpec& spec) {
  return fmt::format("{}: probe '{}'", spec.source.where(), spec.name);
}

/// The unit vector opposite gravity; the last axis when gravity is zero or absent.
template <int dim>
Vec<dim> vertical(const io::Point& gravity) {
  Vec<dim> g = Vec<dim>::Zero();
  for (int k = 0; k < dim && k < static_cast<int>(gravity.size()); ++k)
    g[k] = gravity[static_cast<std::size_t>(k)];
  if (g.norm() > 0) return -g / g.norm();
  Vec<dim> up = Vec<dim>::Zero();
  up[dim - 1] = 1;
  return up;
}

}  // namespace

template <int dim>
PressureProbe<dim>::PressureProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup)
    : name_(spec.name),
      region_(spec.region, setup.body_ids, 1e-9 * setup.l0),
      point_(scheme::probe_vector<dim>(spec, "point")),
      radius_(scheme::probe_number(spec, "radius", 0)),
      source_(spec.source) {
  if (!(radius_ > 0))
    throw InputError(fmt::format("{}: key 'radius' must be > 0 (got {})", probe_where(spec), radius_));
}

template <int dim>
double PressureProbe<dim>::pressure(const ParticleStore<dim>& particles) const {
  scheme::require_pressure<dim>(particles, source_, name_);
  const auto& x = particles.template get<field::Position>();
  const auto& p = particles.template get<field::Pressure>();
  double sum = 0;
  long count = 0;
  for (Index i : region_.select(particles)) {
    const auto k = static_cast<std::size_t>(i);
    if (carries_pressure(particles, k) && (x[k] - point_).norm() <= radius_) {
      sum += p[k];
      ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : nan;
}

template <int dim>
SurfaceElevationProbe<dim>::SurfaceElevationProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup)
    : name_(spec.name),
      region_(spec.region, setup.body_ids, 1e-9 * setup.l0),
      point_(scheme::probe_vector<dim>(spec, "point")),
      up_(vertical<dim>(setup.gravity)),
      width_(scheme::probe_number(spec, "width", setup.l0)),
      l0_(setup.l0),
      radius_(scheme::probe_number(spec, "radius", 3 * setup.l0)) {
  if (!(width_ > 0))
    throw InputError(fmt::format("{}: key 'width' must be > 0 (got {})", probe_where(spec), width_));
  const auto method = spec.options.find("method");
  if (method != spec.options.end() && !method->second.empty()) {
    if (method->second != "top" && method->second != "kernel")
      throw InputError(fmt::format("{}: key 'method' must be \"top\" or \"kernel\" (got \"{}\")", probe_where(spec),
                                   method->second));
    kernel_ = method->second == "kernel";
  }
  if (!(radius_ > 0))
    throw InputError(fmt::format("{}: key 'radius' must be > 0 (got {})", probe_where(spec), radius_));
  const auto follow = spec.options.find("follow");
  if (follow == spec.options.end() || follow->second.empty()) return;
  if (setup.spec)
    for (const auto& m : fluid::wall_motions<dim>(*setup.spec))
      if (m.name == follow->second) {
        follow_ = m.law;
        follow_direction_ = m.direction;
      }
  if (!follow_)
    throw InputError(fmt::format("{}: key 'follow': no [boundary.{}] of type \"motion\" in the case",
                                 probe_where(spec), follow->second));
}

template <int dim>
double SurfaceElevationProbe<dim>::elevation(const ParticleStore<dim>& particles, Real time) const {
  const Vec<dim> point = follow_ ? Vec<dim>(point_ + follow_->displacement(time) * follow_direction_) : point_;
  const auto& x = particles.template get<field::Position>();
  const auto& kind = particles.template get<field::ParticleKind>();
  double top = -std::numeric_limits<double>::infinity();
  std::vector<GaugeParticle> near;
  for (Index i : region_.select(particles)) {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] != Kind::fluid) continue;
    const Vec<dim> d = x[k] - point;
    const Real horizontal = (d - d.dot(up_) * up_).norm();
    if (kernel_) {
      if (horizontal < radius_) near.push_back({horizontal * horizontal, x[k].dot(up_)});
    } else if (horizontal <= width_) {
      top = std::max(top, x[k].dot(up_));
    }
  }
  if (kernel_) return kernel_surface_height(near, radius_, 0.25 * std::min(l0_, radius_));
  return std::isfinite(top) ? top + 0.5 * l0_ : nan;
}

template <int dim>
SurgeFrontProbe<dim>::SurgeFrontProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup)
    : name_(spec.name),
      region_(spec.region, setup.body_ids, 1e-9 * setup.l0),
      direction_(scheme::probe_vector<dim>(spec, "direction")),
      l0_(setup.l0) {
  if (!(direction_.norm() > 0))
    throw InputError(fmt::format("{}: key 'direction' must not be zero", probe_where(spec)));
  direction_.normalize();
}

template <int dim>
double SurgeFrontProbe<dim>::front(const ParticleStore<dim>& particles) const {
  const auto& x = particles.template get<field::Position>();
  const auto& kind = particles.template get<field::ParticleKind>();
  double front = -std::numeric_limits<double>::infinity();
  for (Index i : region_.select(particles))
    if (kind[static_cast<std::size_t>(i)] == Kind::fluid)
      front = std::max(front, x[static_cast<std::size_t>(i)].dot(direction_));
  return std::isfinite(front) ? front + 0.5 * l0_ : nan;
}

scheme::ProbeInfo pressure_probe_info() {
  using V = io::KeySchema::Value;
  return scheme::probe_info<PressureProbe>(
      {"pressure", {{"point", V::vector, io::dims::length, true, {}, ""}, {"radius", V::number, io::dims::length, true, {}, ""}}});
}

scheme::ProbeInfo surface_elevation_probe_info() {
  using V = io::KeySchema::Value;
  return scheme::probe_info<SurfaceElevationProbe>(
      {"surface_elevation",
       {{"point", V::vector, io::dims::length, true, {}, ""},
        {"width", V::number, io::dims::length, false, {}, ""},
        {"follow", V::string, io::dims::none, false, {}, ""},
        {"method", V::string, io::dims::none, false, {"top", "kernel"}, "top"},
        {"radius", V::number, io::dims::length, false, {}, ""}}});
}

scheme::ProbeInfo surge_front_probe_info() {
  using V = io::KeySchema::Value;
  return scheme::probe_info<SurgeFrontProbe>(
      {"surge_front", {{"direction", V::vector, io::dims::none, true, {}, ""}}});
}

template class PressureProbe<2>;
template class PressureProbe<3>;
template class SurfaceElevationProbe<2>;
template class SurfaceElevationProbe<3>;
template class SurgeFrontProbe<2>;
template class SurgeFrontProbe<3>;

}  // namespace ryushi::fluid
