// Solver "static_solid": the loads of its load steps (static_solid_scheme.hpp, "Load steps"):
// the load histories' right-hand sides, a step's set-up (moduli, loads, solver parameters), and
// the step's length (the damage rate of creep).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/neighbors/domain_box.hpp"
#include "ryushi/structure/solid_bonds.hpp"
#include "ryushi/structure/solid_fields.hpp"
#include "ryushi/structure/static_solid_parts.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::structure {

using namespace detail;

template <int dim>
Real StaticSolidScheme<dim>::stable_time_step(const scheme::Context<dim>& ctx) const {
  if (!incremental_) return std::numeric_limits<Real>::infinity();
  const Real step = spec_.simulation.end_time / settings_.increments;
  if (!damaging_ || !ctx.particles.template has<field::Damage>()) return step;
  // The fastest damage rate now (the stress of the last step held).
  const auto& store = ctx.particles;
  const auto& body = store.template get<ryushi::field::Body>();
  const auto& damage = store.template get<field::Damage>();
  const StressField<dim> stress = read_stress_fields<dim>(store);
  // The largest of: the damage rate over damage_increment, and the creep rate over the strain
  // q / (3 mu n) in which the creep relaxes the stress (the load step's iteration contracts
  // by about 3 mu n d alpha / q per particle: kept below 1).
  const Real fastest = parallel_max(store.local_count(), Real{0}, [&](Index k) {
    const auto i = static_cast<std::size_t>(k);
    const auto b = static_cast<std::size_t>(body[i]);
    if (b >= plastic_.size() || !plastic_[b] || damage[i] >= plastic_[b]->critical_damage) return Real{0};
    const J2Material& m = *plastic_[b];
    const Real q = mises(stress[i]);
    const Real creep = q > 0 ? creep_rate(m, damage[i], q) * 3 * m.mu * m.creep_exponent / q : 0;
    return std::max(damage_rate(m, damage[i], q) / settings_.damage_increment, creep);
  });
  return fastest > 0 ? std::min(step, 1 / fastest) : step;
}

template <int dim>
DenseVector StaticSolidScheme<dim>::history_loads(Real t) const {
  DenseVector extra = DenseVector::Zero(system_.rhs.size());
  for (const auto& [h, rhs] : history_rhs_) extra += (h.factor(t) - 1) * rhs;
  return extra;
}

namespace {

/// The loads of each load history of the case (the boundaries that share it; gravity with the
/// constant one), at full value.
template <int dim>
std::vector<std::pair<LoadHistory, SolidLoads<dim>>> loads_by_history(
    const io::CaseSpec& spec, const std::map<std::string, LoadHistory>& history, const ParticleStore<dim>& store,
    const std::vector<const ElasticConstants*>& material, const std::vector<Real>& density, Real l0) {
  std::map<std::string, std::vector<std::string>> groups;  // description -> boundaries
  std::map<std::string, LoadHistory> of_group;
  groups["constant"];  // gravity goes with the constant loads
  of_group.emplace("constant", LoadHistory::of(io::BoundarySpec{}, spec.simulation.end_time));
  for (const auto& [name, h] : history) {
    groups[h.description()].push_back(name);
    of_group.emplace(h.description(), h);
  }
  std::vector<std::pair<LoadHistory, SolidLoads<dim>>> out;
  for (const auto& [key, names] : groups) {
    io::CaseSpec part = spec;
    part.boundaries.clear();
    for (const auto& b : spec.boundaries)
      if (b.type == "symmetry" || std::find(names.begin(), names.end(), b.name) != names.end())
        part.boundaries.push_back(b);
    if (key != "constant") part.simulation.gravity.assign(part.simulation.gravity.size(), 0.0);
    out.emplace_back(of_group.at(key), build_solid_loads<dim>(part, store, material, density, l0));
  }
  return out;
}

}  // namespace

template <int dim>
void StaticSolidScheme<dim>::split_loads_by_history(scheme::Context<dim>& ctx,
                                                    const std::vector<const ElasticConstants*>& material) {
  history_rhs_.clear();
  if (!incremental_) return;
  const auto& store = ctx.particles;
  DenseVector sum = DenseVector::Zero(system_.rhs.size());
  for (auto& [h, loads] : loads_by_history<dim>(spec_, history_, store, material, materials_.densities(store), ctx.l0)) {
    DenseVector rhs = rhs_of<dim>(system_, loads, settings_.surface);
    sum += rhs;
    history_rhs_.emplace_back(h, std::move(rhs));
  }
  // The parts must add up to the assembled right-hand side (a corner shared by tractions of two
  // histories would not: their normals are combined over both).
  for (Eigen::Index r = 0; r < sum.size(); ++r) {
    const Real scale = std::max(std::abs(system_.rhs[r]), 1e-12 * system_.rhs.cwiseAbs().maxCoeff());
    if (std::abs(sum[r] - system_.rhs[r]) > 1e-9 * scale) {
      const auto i = static_cast<std::size_t>(system_.particle_of[static_cast<std::size_t>(r / SolidBlock<dim>::size)]);
      throw InputError(fmt::format("{}: solid particle {} at {} is loaded by boundaries of different load histories "
                                   "that meet there (two tractions on a corner); give them one history",
                                   spec_.file, store.template get<ryushi::field::Id>()[i],
                                   neighbors::format_point<dim>(ctx.positions()[i])));
    }
  }
}

template <int dim>
typename StaticSolidScheme<dim>::StepSetup StaticSolidScheme<dim>::step_setup(scheme::Context<dim>& ctx) const {
  const auto& store = ctx.particles;
  StepSetup s;
  s.material = materials_.of_particles(store);
  s.solid = in_system(s.material);
  const auto& body = store.template get<ryushi::field::Body>();
  s.plastic.assign(s.material.size(), nullptr);
  for (std::size_t i = 0; i < s.material.size(); ++i)
    if (s.material[i] && plastic_[static_cast<std::size_t>(body[i])]) s.plastic[i] = &*plastic_[static_cast<std::size_t>(body[i])];
  s.radius = particle_radii<dim>(store, s.solid, re_, ctx.l0, spec_.file);
  s.gradient = std::make_unique<ParticleGradient<dim>>(reference_positions(ctx), bonds_, s.solid, re_, s.radius, symmetry_);
  const std::vector<Real> density = materials_.densities(store);
  {
    // Large deformation: the boundaries select their particles, and take their normals, where
    // the particles started (x - u): a load stays on the particles it acted on (a dead load).
    auto& x = ctx.particles.template get<ryushi::field::Position>();
    std::vector<Vec<dim>> current;
    if (settings_.large_deformation && store.template has<ryushi::field::Displacement>()) {
      current = x;
      const auto& u = store.template get<ryushi::field::Displacement>();
      for (std::size_t i = 0; i < x.size(); ++i)
        if (s.solid[i]) x[i] -= u[i];
    }
    struct Restore {
      std::vector<Vec<dim>>& x;
      std::vector<Vec<dim>>& saved;
      ~Restore() {
        if (!saved.empty()) x.swap(saved);
      }
    } restore{x, current};
    s.loads = build_solid_loads<dim>(spec_, store, s.material, density, ctx.l0);
    s.by_history = loads_by_history<dim>(spec_, history_, store, s.material, density, ctx.l0);
  }
  s.params = solver_params<dim>(spec_, settings_, solid_bodies(ctx));
  return s;
}

template typename StaticSolidScheme<2>::StepSetup StaticSolidScheme<2>::step_setup(scheme::Context<2>&) const;
template typename StaticSolidScheme<3>::StepSetup StaticSolidScheme<3>::step_setup(scheme::Context<3>&) const;
template Real StaticSolidScheme<2>::stable_time_step(const scheme::Context<2>&) const;
template Real StaticSolidScheme<3>::stable_time_step(const scheme::Context<3>&) const;
template DenseVector StaticSolidScheme<2>::history_loads(Real) const;
template DenseVector StaticSolidScheme<3>::history_loads(Real) const;
template void StaticSolidScheme<2>::split_loads_by_history(scheme::Context<2>&, const std::vector<const ElasticConstants*>&);
template void StaticSolidScheme<3>::split_loads_by_history(scheme::Context<3>&, const std::vector<const ElasticConstants*>&);

}  // namespace ryushi::structure
