#include "ryushi/structure/static_solid_scheme.hpp"
#include "ryushi/structure/static_solid_parts.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "ryushi/core/error.hpp"
#include "ryushi/core/timer.hpp"
#include "ryushi/neighbors/domain_box.hpp"
#include "ryushi/neighbors/spatial_order.hpp"
#include "ryushi/io/toml_table_reader.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "ryushi/structure/fracture.hpp"
#include "ryushi/structure/solid_bonds.hpp"
#include "ryushi/structure/solid_boundary.hpp"
#include "ryushi/structure/solid_fields.hpp"
#include "ryushi/structure/rigid_modes.hpp"
#include "ryushi/structure/solid_recovery.hpp"
#include "ryushi/structure/solid_solve.hpp"
#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {

namespace detail {
SolverError with_reasons(const SolverError& e, const StaticSolidSettings& settings) {
  using Cause = SolverError::Cause;
  std::string reasons;
  if (e.cause() == Cause::singular)
    reasons = " (every body was held against rigid motion, checked before the solve; a singular matrix then "
              "usually comes from, in order: a particle with too few solid neighbours within re, in a strip or spike "
              "one particle wide or standing alone; particles nearly on top of each other; a Poisson ratio near 0.5)";
  else if (e.cause() == Cause::not_converged)
    reasons = fmt::format(" (static_solid.max_iterations = {}: raise it, or use a direct solver, sparse_lu or "
                          "umfpack, or an AMG one, gmres_amg)", settings.solver.max_iterations);
  return SolverError(std::string(e.what()) + reasons, e.cause(), e.row());
}

/// InputError naming the first solid body of `bodies` that its prescribed displacements and
/// symmetry planes leave free to move rigidly, and the free motions (rigid_modes.hpp).
template <int dim>
void require_held(const io::CaseSpec& spec, const ParticleStore<dim>& store, const SolidLoads<dim>& loads,
                  const std::set<int>& bodies, const std::vector<int>& group) {
  const auto& body = store.template get<ryushi::field::Body>();
  const auto x = store.template get<ryushi::field::Position>();
  std::set<int> checked;  // bodies bonded together move as one: checked once, as a group
  for (const int b : bodies) {
    const int g = group[static_cast<std::size_t>(b)];
    if (!checked.insert(g).second) continue;
    std::vector<Index> particles;
    for (std::size_t i = 0; i < loads.fixed.size(); ++i)
      if (group[static_cast<std::size_t>(body[i])] == g && bodies.count(body[i])) particles.push_back(static_cast<Index>(i));
    const auto free = free_rigid_motions<dim>(std::span<const Vec<dim>>(x.data(), x.size()), loads.fixed, particles);
    if (free.empty()) continue;
    throw InputError(fmt::format(
        "{}: body '{}'{} is not held against rigid motion: its prescribed displacements{} leave it free to {}; "
        "prescribe more displacement components ([boundary.NAME] type = \"displacement\")",
        spec.file, spec.bodies[static_cast<std::size_t>(b)].name,
        std::count(group.begin(), group.end(), g) > 1 ? " (with the bodies bonded to it)" : "",
        loads.symmetry.empty() ? "" : " and symmetry planes",
        fmt::join(free, ", ")));
  }
}

/// The shape's boundary at each particle (field::BoundaryPlace, BoundaryNormal), as the
/// mirrored body sees it: a particle on a symmetry plane is not on that edge (the plane's
/// outward normal is taken off its normal), so an edge particle there is inside and a corner
/// one on its other edge.
template <int dim>
void shape_boundary(const ParticleStore<dim>& particles, const std::vector<SymmetryPlane>& planes, Real l0,
                    std::vector<std::uint8_t>& place, std::vector<Vec<dim>>& normal) {
  namespace bp = ryushi::field::boundary_place;
  place = particles.template get<ryushi::field::BoundaryPlace>();
  normal = particles.template get<ryushi::field::BoundaryNormal>();
  const auto& x = particles.template get<ryushi::field::Position>();
  for (std::size_t i = 0; i < place.size(); ++i)
    for (const SymmetryPlane& plane : planes) {
      const auto a = static_cast<Eigen::Index>(plane.axis);
      if ((place[i] != bp::edge && place[i] != bp::corner) || std::abs(x[i][a] - plane.position) > 1e-6 * l0 ||
          std::abs(normal[i][a]) < 0.5)
        continue;
      normal[i][a] -= normal[i][a] > 0 ? 1 : -1;
      place[i] = place[i] == bp::corner ? bp::edge : bp::inside;
      if (place[i] == bp::inside) normal[i].setZero();
    }
}

template <int dim>
SolidSystemInput<dim> system_input(const scheme::Context<dim>& ctx, const neighbors::BondList<dim>& bonds,
                                   const std::vector<bool>& in_system,
                                   const std::vector<const ElasticConstants*>& material, const SolidLoads<dim>& loads,
                                   std::vector<Real> radius, const StaticSolidSettings& settings, Real n0) {
  const std::size_t n = material.size();
  SolidSystemInput<dim> in;
  in.x = ctx.positions();
  in.bonds = &bonds;
  in.unknown = number_unknowns(in_system);
  in.mu.assign(n, 0.0);
  in.lambda.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (const auto* c = material[i]) {
      in.mu[i] = c->mu;
      in.lambda[i] = c->lambda;
    }
  in.surface = settings.surface;
  in.body_force = loads.body_force;
  if (in.surface == SurfaceTreatment::springs) {
    for (std::size_t i = 0; i < in.body_force.size(); ++i) in.body_force[i] += loads.traction_force[i];
  } else {
    in.traction_normal = loads.traction_normal;
    in.traction = loads.traction;
  }
  in.radius = std::move(radius);
  in.fixed = loads.fixed;
  in.fixed_value = loads.fixed_value;
  in.re = ctx.laplacian.re;
  in.n0 = n0;
  in.form = settings.gradient;
  in.surface_fit_order = settings.surface_fit_order;
  in.symmetry = loads.symmetry;
  const auto& body = ctx.particles.template get<ryushi::field::Body>();
  in.body.assign(body.begin(), body.end());
  if (in.surface == SurfaceTreatment::traction && ctx.particles.template has<ryushi::field::BoundaryPlace>())
    shape_boundary<dim>(ctx.particles, loads.symmetry, ctx.l0, in.boundary_place, in.boundary_normal);
  return in;
}

template <int dim>
linsolve::SolverParams solver_params(const io::CaseSpec& spec, const StaticSolidSettings& settings,
                                     const std::set<int>& bodies) {
  linsolve::SolverParams params = settings.solver;
  // AMG on the 2D displacement-only system: nodal coarsening (both components of a particle
  // coarsened as one) takes half the iterations of the unknown-based approach; in 3D it is the
  // other way round (bench/README.md).
  params.amg_nodal = settings.eliminate && dim == 2;
  // 2D eliminated system: forward Gauss-Seidel down, backward up and strength threshold 0.4: the
  // same iterations, a cheaper V-cycle (bench/README.md). The fluid sets its own AMG settings
  // (fluid_params.cpp).
  if (settings.eliminate && dim == 2) {
    params.amg_strong_threshold = 0.4;
    params.amg_smoother = linsolve::AmgSmoother::forward_backward_gauss_seidel;
  }
  // 3D eliminated system (the spring network's hierarchy by default): strength threshold 0.25,
  // PMIS with one level of aggressive coarsening: with the V-cycle alone the same iterations
  // (185 against 180), a V-cycle 1.8x cheaper, 2e5 particles solved in 73 s against 110 s
  // (bench/README.md).
  if (settings.eliminate && dim == 3) {
    params.amg_strong_threshold = 0.25;
    params.amg_aggressive_levels = 1;
    params.amg_coarsening = linsolve::AmgCoarsening::pmis;
  }
  std::string names;
  for (const int b : bodies) names += (names.empty() ? "'" : ", '") + spec.bodies[static_cast<std::size_t>(b)].name + "'";
  params.system_name = "static solid " + names;
  return params;
}

template SolidSystemInput<2> system_input<2>(const scheme::Context<2>&, const neighbors::BondList<2>&,
                                             const std::vector<bool>&, const std::vector<const ElasticConstants*>&,
                                             const SolidLoads<2>&, std::vector<Real>, const StaticSolidSettings&, Real);
template SolidSystemInput<3> system_input<3>(const scheme::Context<3>&, const neighbors::BondList<3>&,
                                             const std::vector<bool>&, const std::vector<const ElasticConstants*>&,
                                             const SolidLoads<3>&, std::vector<Real>, const StaticSolidSettings&, Real);
template linsolve::SolverParams solver_params<2>(const io::CaseSpec&, const StaticSolidSettings&, const std::set<int>&);
template linsolve::SolverParams solver_params<3>(const io::CaseSpec&, const StaticSolidSettings&, const std::set<int>&);

}  // namespace detail

using namespace detail;

scheme::SchemeInfo static_solid_scheme_info() {
  return scheme::scheme_info<StaticSolidScheme>(
      {"static_solid", "static_solid", [](io::TableReader& t, const io::CaseSpec&) -> std::any { return read_static_solid_settings(t); },
       solid_boundary_schemas()},
      "thick elastic solids solved statically: one sparse system in u, R, D per particle");
}

template <int dim>
StaticSolidScheme<dim>::StaticSolidScheme(const io::CaseSpec& spec)
    : spec_(spec),
      settings_(spec.settings<StaticSolidSettings>("static_solid")),
      materials_(solid_materials<dim>(spec, "static_solid")),
      plastic_(plastic_materials(spec)) {
  n0_ = kernels::lattice_constants<dim>(spec.mps.re_laplacian, 1,
                                        spec.packing_of(Kind::solid).value_or(kernels::Packing::square))
            .n0;
  for (const auto& b : spec.boundaries)
    if (b.type == "displacement" || b.type == "traction") {
      const LoadHistory h = LoadHistory::of(b, spec.simulation.end_time);
      incremental_ = incremental_ || h.type() != LoadHistory::Type::constant;
      history_.emplace(b.name, h);
    }
  for (std::size_t b = 0; b < spec.bodies.size(); ++b)
    for (const auto& c : spec.bodies[b].cracks) {
      cracks_.emplace_back(crack_names_.size(), geometry::Crack<dim>(c));
      crack_names_.push_back(c.name);
      crack_body_.push_back(static_cast<int>(b));
      crack_source_.push_back(c.source);
    }
  if (settings_.large_deformation && !spec.coupling.empty())
    throw InputError(fmt::format("{}: key 'static_solid.large_deformation': not with a coupling", spec.file));
  incremental_ = incremental_ || settings_.large_deformation;
  for (const auto& p : plastic_) {
    incremental_ = incremental_ || p.has_value();
    damaging_ = damaging_ || (p && p->flow == InelasticFlow::creep && p->damage_rate > 0);
    rate_independent_ = rate_independent_ && (!p || p->flow == InelasticFlow::plastic);
    if (p && p->flow == InelasticFlow::creep && settings_.plasticity.method == PlasticityMethod::springs)
      throw InputError(fmt::format("{}: key 'static_solid.plasticity': \"springs\" has no creep; a creep material "
                                   "needs \"return_mapping\"", spec.file));
  }
  if (incremental_ && !(spec.simulation.end_time > 0))
    throw InputError(fmt::format("{}: key 'simulation.end_time': load steps (an elastic-plastic material or a load "
                                 "history) need end_time > 0, the end of the load path", spec.file));
}

template <int dim>
std::span<const Vec<dim>> StaticSolidScheme<dim>::reference_positions(const scheme::Context<dim>& ctx) const {
  const auto& store = ctx.particles;
  if (!store.template has<field::ReferencePosition>()) return ctx.positions();
  const auto& x = store.template get<field::ReferencePosition>();
  return {x.data(), x.size()};
}

template <int dim>
std::unique_ptr<SolidSolver<dim>> StaticSolidScheme<dim>::make_solver(const SolidSystem& sys,
                                                                      const SolidSystemInput<dim>& in,
                                                                      const linsolve::SolverParams& params) const {
  return std::make_unique<SolidSolver<dim>>(sys, params, settings_.eliminate, &in, hierarchy_from_);
}

template <int dim>
std::set<int> StaticSolidScheme<dim>::solid_bodies(const scheme::Context<dim>& ctx) const {
  std::set<int> bodies = materials_.bodies_present(ctx.particles);
  if (bodies.empty())
    throw InputError(fmt::format("{}: key 'simulation.solver': 'static_solid' needs at least one body of kind 'solid'", spec_.file));
  return bodies;
}

template <int dim>
void StaticSolidScheme<dim>::prepare(scheme::Context<dim>& ctx) {
  auto& store = ctx.particles;
  const std::vector<const ElasticConstants*> material = materials_.of_particles(store);
  const std::set<int> bodies = solid_bodies(ctx);
  const SolidLoads<dim> loads = build_solid_loads<dim>(spec_, store, material, materials_.densities(store), ctx.l0);
  require_held<dim>(spec_, store, loads, bodies, materials_.group);
  const linsolve::SolverParams params = solver_params<dim>(spec_, settings_, bodies);
  if (linsolve::needs_symmetric_matrix(params.type))
    throw InputError(fmt::format(
        "{}: key 'static_solid.linear_solver': '{}' needs a symmetric positive definite matrix, and the solid's "
        "system is not symmetric; use sparse_lu, umfpack, bicgstab_ilut, gmres_ilut, gmres_amg or bicgstab_amg",
        spec_.file, params.type));
  const auto amg_choice = settings_.amg_preconditioner;
  if (amg_choice == AmgPreconditioner::network && !settings_.eliminate)
    throw InputError(fmt::format("{}: key 'static_solid.amg_preconditioner': \"network\" is built for the "
                                 "eliminated system; set static_solid.eliminate = true or choose \"springs\"",
                                 spec_.file));
  // An unknown backend, or one this build lacks, is an InputError here.
  const bool takes_preconditioner = linsolve::make_linear_solver(params)->accepts_preconditioner_matrix();
  const bool other_matrix = amg_choice == AmgPreconditioner::springs || amg_choice == AmgPreconditioner::network;
  if (other_matrix && settings_.surface == SurfaceTreatment::traction && !takes_preconditioner)
    throw InputError(fmt::format("{}: key 'static_solid.amg_preconditioner': \"{}\" needs an AMG linear_solver "
                                 "(gmres_amg, bicgstab_amg), got '{}'", spec_.file,
                                 io::name_of(amg_preconditioner_names(), amg_choice), params.type));
  store.template add<ryushi::field::Displacement>();
  store.template add<ryushi::field::Rotation>();
  store.template add<ryushi::field::Divergence>();
  add_recovered_fields<dim>(store);
  if (std::any_of(plastic_.begin(), plastic_.end(), [](const auto& p) { return p.has_value(); }))
    add_plastic_fields<dim>(store);
}

template <int dim>
void StaticSolidScheme<dim>::initialize(scheme::Context<dim>& ctx) {
  build(ctx);
  // 5-6. The first solve and the recovery of the fields.
  solve(ctx, ctx.time);
  if (event_)
    throw NumericalError(fmt::format("static solid: no equilibrium under the loads at t = {} s: {}", ctx.time,
                                     event_->message));
}

template <int dim>
scheme::SchemeState StaticSolidScheme<dim>::checkpoint_state() const {
  scheme::SchemeState state{{"solves", {static_cast<double>(solves_), solve_seconds_}},
                            {"plastic", {static_cast<double>(plastic_iterations_), static_cast<double>(halvings_)}}};
  for (const auto& [key, value] : stats_) state["statistic." + key] = {value};
  return state;
}

template <int dim>
void StaticSolidScheme<dim>::resume(scheme::Context<dim>& ctx, const scheme::SchemeState& state) {
  build(ctx);
  const auto& solves = scheme::state_entry(state, "solves", 2);
  solves_ = static_cast<long>(solves[0]);
  solve_seconds_ = solves[1];
  const auto& plastic = scheme::state_entry(state, "plastic", 2);
  plastic_iterations_ = static_cast<long>(plastic[0]);
  halvings_ = static_cast<long>(plastic[1]);
  loaded_ = true;
  stats_.clear();
  for (const auto& [key, values] : state)
    if (key.rfind("statistic.", 0) == 0 && values.size() == 1) stats_[key.substr(10)] = values[0];
}

template <int dim>
void StaticSolidScheme<dim>::build(scheme::Context<dim>& ctx) {
  // Where something moves the solid's particles (a two-way coupling), the bonds, loads and
  // system are those of the reference configuration: built with the particles put back there.
  auto& store = ctx.particles;
  if (!store.template has<field::ReferencePosition>()) return build_at_reference(ctx);
  // Swapped back on the way out, also when the build throws.
  struct Swapped {
    std::vector<Vec<dim>>& a;
    std::vector<Vec<dim>>& b;
    Swapped(std::vector<Vec<dim>>& x, std::vector<Vec<dim>>& y) : a(x), b(y) { a.swap(b); }
    ~Swapped() { a.swap(b); }
  } swapped(store.template get<ryushi::field::Position>(), store.template get<field::ReferencePosition>());
  build_at_reference(ctx);
}

template <int dim>
void StaticSolidScheme<dim>::build_at_reference(scheme::Context<dim>& ctx) {
  auto& store = ctx.particles;
  std::vector<const ElasticConstants*> material = materials_.of_particles(store);
  std::vector<bool> solid = in_system(material);
  const std::set<int> bodies = solid_bodies(ctx);
  Stopwatch assembly;

  // 1. Bonds of the reference configuration (solid_bonds.hpp), none across a crack.
  ctx.update_neighbors();
  re_ = ctx.laplacian.re;
  const std::vector<Real> radius = particle_radii<dim>(store, solid, re_, ctx.l0, spec_.file);
  bonds_ = crack_free_bonds(ctx, solid, radius);

  // 2. Loads and constraints (solid_boundary.hpp; prepare() found every body held).
  SolidLoads<dim> loads = build_solid_loads<dim>(spec_, store, material, materials_.densities(store), ctx.l0);
  // Ruptured particles (fracture.hpp): the parts that broke loose without a load leave the
  // system; a loaded one is the separation of the body (Separation).
  if (store.template has<field::Ruptured>()) {
    for (;;) {
      const std::vector<bool> live = in_system(materials_.of_particles(store));
      const auto loose = loose_fragments<dim>(bonds_, live, ctx.positions(), loads);
      if (loose.empty()) break;
      auto& ruptured = store.template get<field::Ruptured>();
      for (const LooseFragment& f : loose) {
        if (f.loaded) {
          Vec<dim> centre = Vec<dim>::Zero();
          for (const Index i : f.particles) centre += ctx.positions()[static_cast<std::size_t>(i)];
          throw Separation(fmt::format("the part of {} particles around {} has no bond left to what holds it: it "
                                       "is free to {} under its load", f.particles.size(),
                                       neighbors::format_point<dim>(centre / static_cast<Real>(f.particles.size())),
                                       fmt::join(f.free, ", ")));
        }
        for (const Index i : f.particles) ruptured[static_cast<std::size_t>(i)] = 2;
      }
      material = materials_.of_particles(store);
      solid = in_system(material);
      bonds_ = crack_free_bonds(ctx, solid, particle_radii<dim>(store, solid, re_, ctx.l0, spec_.file));
      loads = build_solid_loads<dim>(spec_, store, material, materials_.densities(store), ctx.l0);
    }
  }
  symmetry_ = loads.symmetry;

  // 3. Assembly (solid_system.hpp). In a body that fractures, a particle left with too few
  // bonds for its rows breaks loose as well (a loaded one: the separation).
  SolidSystemInput<dim> in = system_input<dim>(ctx, bonds_, solid, material, loads, radius, settings_, n0_);
  in.list_degenerate = store.template has<field::Ruptured>();
  system_ = assemble_solid_system<dim>(in);
  if (!system_.degenerate.empty()) {
    auto& ruptured = store.template get<field::Ruptured>();
    for (const Index i : system_.degenerate) {
      const auto k = static_cast<std::size_t>(i);
      if (loads.traction[k].squaredNorm() > 0 || loads.traction_force[k].squaredNorm() > 0)
        throw Separation(fmt::format("particle {} at {}, which carries a traction, has too few bonds left for its "
                                     "rows", store.template get<ryushi::field::Id>()[k],
                                     neighbors::format_point<dim>(ctx.positions()[k])));
      ruptured[k] = 2;
    }
    return build_at_reference(ctx);
  }
  stats_["assembly_seconds"] = assembly.seconds();

  // 4. The solver, set up once for every solve to come (solid_solve.hpp); its AMG hierarchy
  // from the springs system of the same bodies where the traction rows would make the V-cycle
  // diverge (3D, re < 3 l0).
  const linsolve::SolverParams params = solver_params<dim>(spec_, settings_, bodies);
  hierarchy_from_ = resolve_amg_preconditioner(dim, re_ / ctx.l0, in.surface, settings_.amg_preconditioner, params,
                                               settings_.eliminate);
  solver_.reset();
  try {
    solver_ = make_solver(system_, in, params);
  } catch (const SolverError& e) {
    throw with_reasons(e, settings_);
  }

  // The system's block -> particle map and the bonds follow the particles when a scheme
  // reorders them (the fluid does, every few steps).
  if (!follows_reorder_) {
    ctx.on_reorder([this](std::span<const Index> order) {
      const auto index = neighbors::new_indices(order, bonds_.particle_count());  // the count before
      bonds_.reorder(order);
      for (auto& p : system_.particle_of) p = index[static_cast<std::size_t>(p)];
    });
    follows_reorder_ = true;
  }

  stats_["unknowns"] = static_cast<double>(system_.matrix.rows());
  stats_["non_zeros"] = static_cast<double>(system_.matrix.nonZeros());
  stats_["bonds"] = static_cast<double>(bonds_.bond_count());
  stats_["solid_n0"] = n0_;  // of the solid bodies' packing, whatever the fluid's
  double traction_rows = 0, fit_rows = 0;
  for (const SolidRow r : system_.row_kind) {
    traction_rows += r == SolidRow::traction;
    fit_rows += r == SolidRow::fit;
  }
  stats_["surface_particles"] = traction_rows;  // traction-condition rows (surface = traction)
  stats_["fit_particles"] = fit_rows;           // least-squares rows at truncated neighbourhoods
  for (const auto& [name, count] : loads.selected) stats_["boundary_particles." + name] = count;
  split_loads_by_history(ctx, material);
}

template <int dim>
neighbors::BondList<dim> StaticSolidScheme<dim>::crack_free_bonds(const scheme::Context<dim>& ctx,
                                                                  const std::vector<bool>& solid,
                                                                  std::span<const Real> radius) {
  const auto& body = ctx.particles.template get<ryushi::field::Body>();
  const auto x = ctx.positions();
  std::vector<long> cut_bonds(crack_names_.size(), 0);
  const auto cut = [&](Index i, Index j) {
    const int a = body[static_cast<std::size_t>(i)], b = body[static_cast<std::size_t>(j)];
    for (const auto& [c, crack] : cracks_)
      if ((crack_body_[c] == a || crack_body_[c] == b) &&
          crack.cuts(x[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(j)])) {
        ++cut_bonds[c];
        return true;
      }
    return false;
  };
  auto bonds = solid_bonds<dim>(ctx, solid, radius, [this](int a, int b) { return materials_.bonded(a, b); },
                                cracks_.empty() ? std::function<bool(Index, Index)>{} : cut);
  // An initial crack that cuts no bond of its body lies outside it (checked on the first build:
  // later, ruptured particles may have taken every bond it cut).
  if (!cracks_checked_)
    for (std::size_t c = 0; c < crack_names_.size(); ++c)
      if (cut_bonds[c] == 0)
        throw InputError(fmt::format("{}: crack '{}' of body '{}' cuts no bond of the body: it lies outside it, or "
                                     "between its particles' bonds (shorter than a spacing)",
                                     crack_source_[c].where(), crack_names_[c],
                                     spec_.bodies[static_cast<std::size_t>(crack_body_[c])].name));
  cracks_checked_ = true;
  return bonds;
}

template <int dim>
void StaticSolidScheme<dim>::step(scheme::Context<dim>& ctx, Real dt, scheme::Exchange<dim>& exchange) {
  solve(ctx, ctx.time + dt);
  if (event_) return;
  exchange.reached(scheme::ExchangePoint::structure_solved, ctx, dt);
}

template <int dim>
void StaticSolidScheme<dim>::solve(scheme::Context<dim>& ctx, Real t) {
  using B = SolidBlock<dim>;
  auto& store = ctx.particles;
  // External forces (field::ExternalForce, a coupling's) on the loads of the boundaries.
  DenseVector extra;
  if (store.template has<ryushi::field::ExternalForce>()) {
    const auto& f = store.template get<ryushi::field::ExternalForce>();
    std::span<const Real> spacing;
    if (store.template has<ryushi::field::Spacing>()) {
      const auto& h = store.template get<ryushi::field::Spacing>();
      spacing = {h.data(), h.size()};
    }
    Vec<dim> applied, held;
    extra = external_load_rhs<dim>(system_, std::span<const Vec<dim>>(f.data(), f.size()), spacing, ctx.l0, &applied,
                                   &held);
    for (int a = 0; a < dim; ++a) {
      stats_[fmt::format("external_load_{}", "xyz"[a])] = applied[a];
      stats_[fmt::format("external_load_on_supports_{}", "xyz"[a])] = held[a];
    }
  }
  const DenseVector external = extra;
  if (incremental_) {
    const DenseVector h = history_loads(t);
    extra = extra.size() == h.size() ? DenseVector(extra + h) : h;
  }
  require_finite_loads(ctx, extra);
  if (settings_.large_deformation ||
      std::any_of(plastic_.begin(), plastic_.end(), [](const auto& p) { return p.has_value(); })) {
    note_.clear();
    const long before = plastic_iterations_;
    advance_plastic(ctx, external, ctx.time, t, 0);
    note_ = fmt::format("load step: {} iterations", plastic_iterations_ - before);
    stats_["plastic_iterations"] = static_cast<double>(plastic_iterations_);
    stats_["step_halvings"] = static_cast<double>(halvings_);
    stats_["secant_factorisations"] = static_cast<double>(secant_factorisations_);
    if (settings_.plasticity.solver == PlasticSolver::newton) {
      stats_["krylov_iterations"] = static_cast<double>(krylov_iterations_);
      stats_["newton_fallbacks"] = static_cast<double>(newton_fallbacks_);
      stats_["newton_stalls"] = static_cast<double>(newton_stalls_);
    }
    return;
  }
  SolidSolveResult solved;
  try {
    solved = solver_->solve(extra);
  } catch (const SolverError& e) {
    throw with_reasons(e, settings_);
  }
  const DenseVector& v = solved.solution;
  auto& u = store.template add<ryushi::field::Displacement>();
  auto& rot = store.template add<ryushi::field::Rotation>();
  auto& div = store.template add<ryushi::field::Divergence>();
  for (std::size_t k = 0; k < system_.particle_of.size(); ++k) {
    const auto i = static_cast<std::size_t>(system_.particle_of[k]);
    const Eigen::Index o = static_cast<Eigen::Index>(k) * B::size;
    for (int a = 0; a < dim; ++a) u[i][a] = v[o + B::u(a)];
    if constexpr (dim == 2) rot[i] = v[o + B::rotation(0)];
    else for (int c = 0; c < 3; ++c) rot[i][c] = v[o + B::rotation(c)];
    div[i] = v[o + B::divergence];
  }
  const std::vector<const ElasticConstants*> material = materials_.of_particles(store);
  const std::vector<Real> radius = particle_radii<dim>(store, in_system(material), re_, ctx.l0, spec_.file);
  recover_stress<dim>(store, reference_positions(ctx), bonds_, material, re_, radius, symmetry_);

  const linsolve::SolveReport& report = solved.report;
  // The set-up (factorisation, hierarchy) happened once, before the first solve.
  solve_seconds_ += report.solve_seconds + (solves_ == 0 ? report.setup_seconds : 0);
  ++solves_;
  stats_["solved_unknowns"] = static_cast<double>(solved.unknowns);  // after elimination, if any
  stats_["solved_non_zeros"] = static_cast<double>(solved.nonzeros);
  stats_["elimination_seconds"] = solved.elimination_seconds;
  stats_["preconditioner_seconds"] = solved.preconditioner_assembly_seconds + solved.preconditioner_elimination_seconds;
  stats_["preconditioner_non_zeros"] = static_cast<double>(solved.preconditioner_nonzeros);  // 0: the operator's
  stats_["solve_seconds"] = solve_seconds_;
  stats_["iterations"] = report.iterations;
  stats_["residual"] = report.residual;
  if (solves_ > 1) stats_["solves"] = static_cast<double>(solves_);
}

template <int dim>
void StaticSolidScheme<dim>::require_finite_loads(const scheme::Context<dim>& ctx, const DenseVector& extra) const {
  using B = SolidBlock<dim>;
  for (Eigen::Index r = 0; r < system_.rhs.size(); ++r) {
    const Real value = system_.rhs[r] + (extra.size() == system_.rhs.size() ? extra[r] : 0);
    if (std::isfinite(value)) continue;
    const auto block = static_cast<std::size_t>(r / B::size);
    const auto i = static_cast<std::size_t>(system_.particle_of[block]);
    const auto& store = ctx.particles;
    throw NumericalError(fmt::format(
        "static solid: the load on particle {} of body '{}' at {} is {}: a boundary's value or function, the "
        "gravity, or a coupling's force (field external_force) is not finite there",
        store.template get<ryushi::field::Id>()[i],
        spec_.bodies[static_cast<std::size_t>(store.template get<ryushi::field::Body>()[i])].name,
        neighbors::format_point<dim>(ctx.positions()[i]), value));
  }
}

template class StaticSolidScheme<2>;
template class StaticSolidScheme<3>;

}  // namespace ryushi::structure
