#include "unit/case/test_scheme.hpp"

#include <fmt/format.h>

#include "ryushi/core/parallel.hpp"
#include "ryushi/geometry/body_generator.hpp"
#include "ryushi/io/toml_table_reader.hpp"

namespace ryushi::cases::test {

namespace {
/// A field of the store (per-particle state lives in fields): 1 where an anchor holds.
struct Anchored : field::ScalarField<std::uint8_t> { static constexpr std::string_view label = "anchored"; };

DriftSettings read_drift(io::TableReader& t, int dimension) {
  DriftSettings s;
  s.velocity = t.optional_vector("velocity", io::dims::velocity, dimension, io::Point(dimension, 0.0));
  s.time_step = t.optional_quantity("time_step", io::dims::time, s.time_step);
  t.check(s.time_step > 0, "time_step", fmt::format("must be > 0 (got {})", s.time_step));
  return s;
}
}  // namespace

template <int dim>
DriftScheme<dim>::DriftScheme(const io::CaseSpec& spec) {
  const auto s = spec.settings<DriftSettings>("drift");
  for (int a = 0; a < dim && a < static_cast<int>(s.velocity.size()); ++a) velocity_[a] = s.velocity[a];
  dt_ = s.time_step;
  for (const auto& b : spec.boundaries)
    if (b.type == "anchor") anchors_.emplace_back(b.region, geometry::body_ids(spec), 1e-9);
}

template <int dim>
void DriftScheme<dim>::initialize(scheme::Context<dim>& ctx) {
  auto& anchored = ctx.particles.template add<Anchored>();
  for (const auto& r : anchors_)
    for (const Index i : r.select(ctx.particles)) anchored[static_cast<std::size_t>(i)] = 1;
  for (const auto a : anchored) anchored_ += a;
}

template <int dim>
void DriftScheme<dim>::step(scheme::Context<dim>& ctx, Real dt, scheme::Exchange<dim>&) {
  auto& x = ctx.particles.template get<field::Position>();
  const auto& anchored = ctx.particles.template get<Anchored>();
  parallel_for(ctx.particles.local_count(), [&](Index i) {
    if (!anchored[static_cast<std::size_t>(i)]) x[static_cast<std::size_t>(i)] += dt * velocity_;
  });
}

scheme::SchemeInfo drift_scheme_info() {
  auto read = [](io::TableReader& t, const io::CaseSpec& spec) -> std::any {
    return read_drift(t, spec.simulation.dimension);
  };
  return scheme::scheme_info<DriftScheme>(
      {"drift", "drift", read, {{"anchor", {}}}}, "every particle moves at a constant velocity (a test scheme)");
}

template class DriftScheme<2>;
template class DriftScheme<3>;

}  // namespace ryushi::cases::test
