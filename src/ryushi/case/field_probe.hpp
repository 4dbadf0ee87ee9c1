#pragma once
// Probe "field": a statistic (mean, min, max, sum, count) of one particle field over a region,
// sampled at every output time into probes/NAME.csv (columns: time, value). Vector fields are
// reduced to their magnitude. The region is evaluated at each sample, so moving particles are
// followed.
#include <string>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/geometry/region.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::cases {

enum class Statistic { mean, min, max, sum, count };

template <int dim>
class FieldProbe {
 public:
  FieldProbe(const io::ProbeSpec& spec, const std::map<std::string, int>& body_ids, Real tolerance);
  const std::string& name() const { return name_; }
  /// The statistic now; NaN for mean/min/max over an empty selection. Throws InputError naming
  /// the probe if the field does not exist in the store.
  double sample(const ParticleStore<dim>& particles) const;

 private:
  std::string name_;
  std::string field_;
  Statistic statistic_;
  geometry::Region<dim> region_;
  io::SourceRef source_;
};

}  // namespace ryushi::cases
