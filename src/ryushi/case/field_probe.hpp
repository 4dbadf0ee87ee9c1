#pragma once
// Probe "field": a statistic (mean, min, max, sum, count) of one particle field over a region,
// sampled into probes/NAME.csv (columns: time, value) at the probe cadence (probe.hpp). Vector
// fields are reduced to their magnitude, or to one component (`component` = "x", "y", "z": e.g.
// the mean x of a body's positions, its centre of mass when the particles have equal mass).
// The region is evaluated at each sample, so moving particles are followed.
#include <string>

#include "ryushi/scheme/probe.hpp"
#include "ryushi/scheme/scheme_info.hpp"
#include "ryushi/core/particle_store.hpp"
#include "ryushi/geometry/region.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::cases {

enum class Statistic { mean, min, max, sum, count };

template <int dim>
class FieldProbe final : public scheme::Probe<dim> {
 public:
  FieldProbe(const io::ProbeSpec& spec, const std::map<std::string, int>& body_ids, Real tolerance);
  FieldProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup)
      : FieldProbe(spec, setup.body_ids, 1e-9 * setup.l0) {}
  const std::string& name() const override { return name_; }
  std::vector<std::string> columns() const override { return {"value"}; }
  /// The field and component exist in the run (InputError naming the probe and the fields there are).
  void prepare(const scheme::Context<dim>& ctx) override { find_field(ctx.particles); }
  std::vector<double> sample(const scheme::Context<dim>& ctx) override { return {sample(ctx.particles)}; }
  /// The statistic now; NaN for mean/min/max over an empty selection. Throws InputError naming
  /// the probe if the field does not exist in the store.
  double sample(const ParticleStore<dim>& particles) const;

 private:
  const FieldArray& find_field(const ParticleStore<dim>& particles) const;

  std::string name_;
  std::string field_;
  int component_ = -1;  ///< -1: the magnitude of a vector field
  Statistic statistic_;
  geometry::Region<dim> region_;
  io::SourceRef source_;
};

/// The probe type "field" with its keys.
scheme::ProbeInfo field_probe_info();

}  // namespace ryushi::cases
