#pragma once
// Probe<dim>: one CSV time series (probes/NAME.csv: time, then the probe's columns), sampled
// from the run's Context at the cadence of [output] probe_interval (particle_run.cpp). Types
// are named by [probes.NAME] type and built by make_probe() (probe_registry.cpp):
//   "field"              FieldProbe          (field_probe.hpp)        column value
//   "pressure"           PressureProbe       (fluid_probes.hpp)       column pressure
//   "surface_elevation"  SurfaceElevationProbe (fluid_probes.hpp)     column elevation
//   "surge_front"        SurgeFrontProbe     (fluid_probes.hpp)       column front
//   "wall_force"         WallForceProbe      (wall_force_probe.hpp)   columns fx, fy[, fz]
// A probe selects its particles at every sample (particles move and are reordered).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ryushi/case/context.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::cases {

/// What every probe is built from besides its own spec.
struct ProbeSetup {
  std::map<std::string, int> body_ids;  ///< body name -> id (geometry::body_ids)
  Real l0 = 0;                          ///< m, simulation.particle_spacing
  io::Point gravity;                    ///< m/s^2; the vertical of surface_elevation is -gravity
  const io::CaseSpec* spec = nullptr;   ///< the case (motion boundaries a probe may follow)
};

template <int dim>
class Probe {
 public:
  virtual ~Probe() = default;
  virtual const std::string& name() const = 0;
  /// Column names after "time".
  virtual std::vector<std::string> columns() const = 0;
  /// One value per column, now.
  virtual std::vector<double> sample(const Context<dim>& ctx) = 0;
};

/// The probe of spec.type; InputError naming the probe for invalid keys (a non-positive
/// radius, a zero direction, ...). Key presence and vector lengths are checked by the reader.
template <int dim>
std::unique_ptr<Probe<dim>> make_probe(const io::ProbeSpec& spec, const ProbeSetup& setup);

/// Numeric key `key` of spec (its first component), or `fallback` when absent.
Real probe_number(const io::ProbeSpec& spec, const std::string& key, Real fallback);

/// Vector key `key` of spec as a Vec<dim>; InputError naming the probe when absent.
template <int dim>
Vec<dim> probe_vector(const io::ProbeSpec& spec, const std::string& key) {
  const auto it = spec.values.find(key);
  if (it == spec.values.end() || it->second.size() != static_cast<std::size_t>(dim))
    throw InputError(spec.source.where() + ": probe '" + spec.name + "': key '" + key +
                     "' must be a vector of " + std::to_string(dim) + " components");
  Vec<dim> v;
  for (int k = 0; k < dim; ++k) v[k] = it->second[static_cast<std::size_t>(k)];
  return v;
}

/// InputError naming probe `name` when the run has no pressure field (a fluid solver writes it).
template <int dim>
void require_pressure(const ParticleStore<dim>& particles, const io::SourceRef& source, const std::string& name) {
  if (!particles.template has<field::Pressure>())
    throw InputError(source.where() + ": probe '" + name + "': no field 'pressure' in this run (a fluid solver writes it)");
}

}  // namespace ryushi::cases
