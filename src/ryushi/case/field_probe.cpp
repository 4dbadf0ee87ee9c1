#include "ryushi/case/field_probe.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace ryushi::cases {
namespace {

Statistic parse_statistic(const io::ProbeSpec& spec) {
  if (spec.statistic == "mean") return Statistic::mean;
  if (spec.statistic == "min") return Statistic::min;
  if (spec.statistic == "max") return Statistic::max;
  if (spec.statistic == "sum") return Statistic::sum;
  if (spec.statistic == "count") return Statistic::count;
  throw InputError(fmt::format("{}: probe '{}': unknown statistic '{}' (mean, min, max, sum, count)",
                               spec.source.where(), spec.name, spec.statistic));
}

/// Component c of particle i of a type-erased field, as a double.
double value_at(const FieldArray& f, Index i, int c) {
  const auto k = static_cast<std::size_t>(i) * static_cast<std::size_t>(f.components()) + static_cast<std::size_t>(c);
  switch (f.scalar_type()) {
    case ScalarType::float64: return static_cast<const double*>(f.data())[k];
    case ScalarType::int64: return static_cast<double>(static_cast<const std::int64_t*>(f.data())[k]);
    case ScalarType::int32: return static_cast<double>(static_cast<const std::int32_t*>(f.data())[k]);
    case ScalarType::uint8: return static_cast<double>(static_cast<const std::uint8_t*>(f.data())[k]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

template <int dim>
FieldProbe<dim>::FieldProbe(const io::ProbeSpec& spec, const std::map<std::string, int>& body_ids, Real tolerance)
    : name_(spec.name), field_(spec.field), statistic_(parse_statistic(spec)),
      region_(spec.region, body_ids, tolerance), source_(spec.source) {
  const auto c = spec.options.find("component");
  if (c == spec.options.end() || c->second.empty() || c->second == "magnitude") return;
  component_ = c->second == "x" ? 0 : c->second == "y" ? 1 : 2;
  if (component_ >= dim)
    throw InputError(fmt::format("{}: probe '{}': key 'component': '{}' in a {}D case", spec.source.where(), spec.name,
                                 c->second, dim));
}

template <int dim>
const FieldArray& FieldProbe<dim>::find_field(const ParticleStore<dim>& particles) const {
  const FieldArray* field = nullptr;
  for (const FieldArray* f : particles.fields())
    if (f->label() == field_) field = f;
  if (!field) {
    std::string known;
    for (const FieldArray* f : particles.fields()) known += (known.empty() ? "" : ", ") + std::string(f->label());
    throw InputError(fmt::format("{}: probe '{}': no field '{}' in this run (fields: {})", source_.where(),
                                 name_, field_, known));
  }
  if (component_ >= field->components())
    throw InputError(fmt::format("{}: probe '{}': key 'component': field '{}' has {} component(s)", source_.where(),
                                 name_, field_, field->components()));
  return *field;
}

template <int dim>
double FieldProbe<dim>::sample(const ParticleStore<dim>& particles) const {
  const FieldArray* field = &find_field(particles);
  const auto selected = region_.select(particles);
  double sum = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Index i : selected) {
    double v = 0;
    if (field->components() == 1 || component_ >= 0) {
      v = value_at(*field, i, component_ >= 0 ? component_ : 0);
    } else {
      for (int c = 0; c < field->components(); ++c) v += value_at(*field, i, c) * value_at(*field, i, c);
      v = std::sqrt(v);
    }
    sum += v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  switch (statistic_) {
    case Statistic::mean: return selected.empty() ? nan : sum / static_cast<double>(selected.size());
    case Statistic::min: return selected.empty() ? nan : lo;
    case Statistic::max: return selected.empty() ? nan : hi;
    case Statistic::sum: return sum;
    case Statistic::count: return static_cast<double>(selected.size());
  }
  return nan;
}

scheme::ProbeInfo field_probe_info() {
  using V = io::KeySchema::Value;
  return scheme::probe_info<FieldProbe>(
      {"field",
       {{"field", V::string, io::dims::none, true, {}, ""},
        {"statistic", V::string, io::dims::none, false, {"mean", "min", "max", "sum", "count"}, "mean"},
        {"component", V::string, io::dims::none, false, {"magnitude", "x", "y", "z"}, "magnitude"}}});
}

template class FieldProbe<2>;
template class FieldProbe<3>;

}  // namespace ryushi::cases
