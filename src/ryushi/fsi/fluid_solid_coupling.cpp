#include "ryushi/fsi/fluid_solid_coupling.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/fluid/pressure_carriers.hpp"
#include "ryushi/fluid/pressure_force.hpp"
#include "ryushi/io/toml_table_reader.hpp"
#include "ryushi/structure/solid_fields.hpp"

namespace ryushi::fsi {

// (The bodies are read after the sections: their names are checked when the coupling is built.)
FluidSolidSettings read_fluid_solid_settings(io::TableReader& t, const io::CaseSpec&) {
  FluidSolidSettings s;
  s.source = t.ref();
  s.two_way = t.optional<bool>("two_way", s.two_way);
  s.relaxation = t.optional_quantity("relaxation", io::dims::none, s.relaxation);
  t.check(s.relaxation > 0 && s.relaxation <= 1, "relaxation", fmt::format("must be in (0, 1] (got {})", s.relaxation));
  s.bodies = t.optional<std::vector<std::string>>("bodies", s.bodies);
  return s;
}

template <int dim>
FluidSolidCoupling<dim>::FluidSolidCoupling(const io::CaseSpec& spec)
    : settings_(std::any_cast<const FluidSolidSettings&>(spec.coupling_settings)),
      body_coupled_(spec.bodies.size(), false) {
  for (const auto& name : settings_.bodies) {
    const int id = spec.body_id(name);
    if (id < 0)
      throw InputError(fmt::format("{}: key 'coupling.bodies': no body '{}'", settings_.source.where(), name));
    if (spec.bodies[static_cast<std::size_t>(id)].kind != Kind::solid)
      throw InputError(fmt::format("{}: key 'coupling.bodies': body '{}' is of kind '{}', not 'solid'",
                                   settings_.source.where(), name,
                                   to_string(spec.bodies[static_cast<std::size_t>(id)].kind)));
    body_coupled_[static_cast<std::size_t>(id)] = true;
  }
  if (settings_.bodies.empty())
    for (std::size_t b = 0; b < spec.bodies.size(); ++b) body_coupled_[b] = spec.bodies[b].kind == Kind::solid;
}

template <int dim>
std::vector<std::uint8_t> FluidSolidCoupling<dim>::coupled(const scheme::Context<dim>& ctx) const {
  const auto& kind = ctx.particles.template get<field::ParticleKind>();
  const auto& body = ctx.particles.template get<field::Body>();
  std::vector<std::uint8_t> out(static_cast<std::size_t>(ctx.particles.local_count()));
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = kind[k] == Kind::solid && body_coupled_[static_cast<std::size_t>(body[k])];
  return out;
}

template <int dim>
void FluidSolidCoupling<dim>::prepare(scheme::Context<dim>& ctx) {
  auto& store = ctx.particles;
  store.template add<field::ExternalForce>();
  if (!settings_.two_way) return;
  auto& reference = store.template add<structure::field::ReferencePosition>();
  const auto& x = store.template get<field::Position>();
  for (std::size_t k = 0; k < reference.size(); ++k) reference[k] = x[k];
  store.template add<field::CouplingResidual>();
}

template <int dim>
void FluidSolidCoupling<dim>::initialize(scheme::Context<dim>& ctx) {
  if (settings_.two_way) move_solids(ctx, 0, true);
}

template <int dim>
scheme::SchemeState FluidSolidCoupling<dim>::checkpoint_state() const {
  std::vector<double> total(total_.data(), total_.data() + dim);
  return {{"relaxation", {omega_, static_cast<double>(moves_), static_cast<double>(wet_)}}, {"total", total}};
}

template <int dim>
void FluidSolidCoupling<dim>::resume(scheme::Context<dim>&, const scheme::SchemeState& state) {
  const auto& r = scheme::state_entry(state, "relaxation", 3);
  omega_ = r[0];
  moves_ = static_cast<long>(r[1]);
  wet_ = static_cast<Index>(r[2]);
  const auto& t = scheme::state_entry(state, "total", dim);
  for (int a = 0; a < dim; ++a) total_[a] = t[static_cast<std::size_t>(a)];
}

template <int dim>
void FluidSolidCoupling<dim>::exchange(scheme::ExchangePoint point, scheme::Context<dim>& ctx, Real dt) {
  if (point == scheme::ExchangePoint::pressure_solved) load_solids(ctx);
  else if (point == scheme::ExchangePoint::structure_solved && settings_.two_way) move_solids(ctx, dt, false);
}

template <int dim>
void FluidSolidCoupling<dim>::load_solids(scheme::Context<dim>& ctx) {
  auto& store = ctx.particles;
  auto& force = store.template get<field::ExternalForce>();
  const auto& carrier = fluid::pressure_carriers(store);
  const auto& kind = store.template get<field::ParticleKind>();
  const auto& p = store.template get<field::Pressure>();
  const auto x = ctx.positions();
  const std::span<const Real> ps(p.data(), p.size());
  const Real re = ctx.gradient.re;
  const Real scale = fluid::pressure_force_scale<dim>(ctx.l0, ctx.gradient.lattice.n0);
  const std::vector<std::uint8_t> coupled_now = coupled(ctx);
  parallel_for(store.local_count(), [&](Index j) {
    const auto k = static_cast<std::size_t>(j);
    if (!coupled_now[k]) return;
    force[k] = carrier[k] ? fluid::fluid_pressure_force_on<dim>(j, x, ps, ctx.neighbors.of(j), re, scale,
                                                                [&](Index i) { return kind[static_cast<std::size_t>(i)] == Kind::fluid; })
                          : Vec<dim>::Zero();
  });
  total_.setZero();
  wet_ = 0;
  for (Index j = 0; j < store.local_count(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (!coupled_now[k]) continue;
    total_ += force[k];
    wet_ += carrier[k];
  }
}

template <int dim>
void FluidSolidCoupling<dim>::move_solids(scheme::Context<dim>& ctx, Real dt, bool initial) {
  auto& store = ctx.particles;
  if (!store.template has<field::Displacement>()) return;
  auto& x = store.template get<field::Position>();
  const auto& reference = store.template get<structure::field::ReferencePosition>();
  const auto& u = store.template get<field::Displacement>();
  auto& last = store.template get<field::CouplingResidual>();
  const Index n = store.local_count();
  const std::vector<std::uint8_t> coupled_now = coupled(ctx);
  // Aitken's omega from this residual and the last one (global sums, one pass each).
  Real omega = initial ? 1 : settings_.relaxation;
  if (!initial && moves_ > 0) {
    const Real numerator = parallel_sum(n, Real{0}, [&](Index j) {
      const auto k = static_cast<std::size_t>(j);
      if (!coupled_now[k]) return Real{0};
      const Vec<dim> r = reference[k] + u[k] - x[k];
      return last[k].dot(r - last[k]);
    });
    const Real denominator = parallel_sum(n, Real{0}, [&](Index j) {
      const auto k = static_cast<std::size_t>(j);
      if (!coupled_now[k]) return Real{0};
      return (reference[k] + u[k] - x[k] - last[k]).squaredNorm();
    });
    omega = denominator > 0 ? std::clamp<Real>(-omega_ * numerator / denominator, 1e-3, 1) : omega_;
  }
  auto* velocity = store.template has<field::Velocity>() ? &store.template get<field::Velocity>() : nullptr;
  parallel_for(n, [&](Index j) {
    const auto k = static_cast<std::size_t>(j);
    if (!coupled_now[k]) return;
    const Vec<dim> r = reference[k] + u[k] - x[k];
    const Vec<dim> moved = x[k] + omega * r;
    if (velocity && dt > 0) (*velocity)[k] = (moved - x[k]) / dt;
    x[k] = moved;
    last[k] = r;
  });
  omega_ = omega;
  if (!initial) ++moves_;
}

template <int dim>
std::map<std::string, double> FluidSolidCoupling<dim>::statistics() const {
  std::map<std::string, double> s;
  for (int a = 0; a < dim; ++a) s[fmt::format("fluid_force_{}", "xyz"[a])] = total_[a];
  s["wet_solid_particles"] = static_cast<double>(wet_);
  if (settings_.two_way) s["coupling_relaxation"] = omega_;
  return s;
}

scheme::CouplingInfo fluid_solid_coupling_info() {
  return scheme::coupling_info<FluidSolidCoupling>(
      {"fluid_solid", {"mps_fluid", "static_solid"}, "coupling",
       [](io::TableReader& t, const io::CaseSpec& spec) -> std::any { return read_fluid_solid_settings(t, spec); }},
      "the fluid's pressure loads the solids; with two_way their displacement moves the fluid's wall");
}

template class FluidSolidCoupling<2>;
template class FluidSolidCoupling<3>;

}  // namespace ryushi::fsi
