#pragma once
// Probe<dim>: one CSV time series (probes/NAME.csv: time, then the probe's columns), sampled
// from the run's Context at the cadence of [output] probe_interval (case/particle_run.cpp).
// A probe type lives beside the physics it reads (fluid/fluid_probes.hpp, ...) and is
// registered with its keys in case/probe_registry.cpp. A probe selects its particles at every
// sample (particles move and are reordered).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/scheme/context.hpp"

namespace ryushi::scheme {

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
  /// After every scheme's prepare(), before the first sample: the probe's input checks that
  /// need the run's particles and fields (a field name looked up).
  virtual void prepare(const Context<dim>&) {}
  /// After prepare(): what makes the probe's reading doubtful in this run (ryushi check and the
  /// run's log print them); empty when nothing does.
  virtual std::vector<std::string> warnings() const { return {}; }
  /// Column names after "time".
  virtual std::vector<std::string> columns() const = 0;
  /// One value per column, now.
  virtual std::vector<double> sample(const Context<dim>& ctx) = 0;
};

/// Numeric key `key` of spec (its first component), or `fallback` when absent.
inline Real probe_number(const io::ProbeSpec& spec, const std::string& key, Real fallback) {
  const auto it = spec.values.find(key);
  return it == spec.values.end() || it->second.empty() ? fallback : it->second.front();
}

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

}  // namespace ryushi::scheme
