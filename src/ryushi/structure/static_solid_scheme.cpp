#include "ryushi/structure/static_solid_scheme.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <set>

#include "ryushi/core/error.hpp"
#include "ryushi/kernels/pair_radius.hpp"
#include "ryushi/io/toml_table_reader.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "ryushi/structure/solid_boundary.hpp"
#include "ryushi/structure/solid_recovery.hpp"
#include "ryushi/structure/solid_solve.hpp"
#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// re_i = (re/l0) spacing_i of the solid particles when their spacings differ from l0 (empty:
/// uniform). The neighbour search covers re, so no spacing may exceed l0.
template <int dim>
std::vector<Real> particle_radii(const ParticleStore<dim>& store, const std::vector<bool>& in_system,
                                 Real re, Real l0, const std::string& case_file) {
  if (!store.template has<ryushi::field::Spacing>()) return {};
  const auto& spacing = store.template get<ryushi::field::Spacing>();
  bool uniform = true;
  for (std::size_t i = 0; i < in_system.size(); ++i) {
    if (!in_system[i]) continue;
    if (spacing[i] > l0 * (1 + 1e-9))
      throw InputError(fmt::format("{}: key 'simulation.particle_spacing': solid particle {} (id {}) has spacing {} m, "
                                   "larger than particle_spacing = {} m: set particle_spacing to the largest spacing "
                                   "of the arrangement (it sets the neighbour search radius)", case_file, i,
                                   store.template get<ryushi::field::Id>()[i], spacing[i], l0));
    uniform = uniform && std::abs(spacing[i] - l0) <= 1e-9 * l0;
  }
  if (uniform) return {};
  std::vector<Real> radius(in_system.size(), re);
  for (std::size_t i = 0; i < in_system.size(); ++i)
    if (in_system[i]) radius[i] = kernels::particle_radius(re / l0, spacing[i]);
  return radius;
}

}  // namespace

const io::EnumNames<RotationDivergenceForm>& gradient_form_names() {
  static const io::EnumNames<RotationDivergenceForm> names = {{"mps", RotationDivergenceForm::mps},
                                                              {"corrected", RotationDivergenceForm::corrected},
                                                              {"quadratic", RotationDivergenceForm::quadratic},
                                                              {"cubic", RotationDivergenceForm::cubic}};
  return names;
}

const io::EnumNames<SurfaceTreatment>& surface_treatment_names() {
  static const io::EnumNames<SurfaceTreatment> names = {{"springs", SurfaceTreatment::springs},
                                                        {"traction", SurfaceTreatment::traction}};
  return names;
}

const io::EnumNames<AmgPreconditioner>& amg_preconditioner_names() {
  static const io::EnumNames<AmgPreconditioner> names = {{"auto", AmgPreconditioner::automatic},
                                                         {"springs", AmgPreconditioner::springs},
                                                         {"operator", AmgPreconditioner::operator_matrix}};
  return names;
}

StaticSolidSettings read_static_solid_settings(io::TableReader& t) {
  StaticSolidSettings s;
  s.source = t.ref();
  s.solver.type = t.optional_choice("linear_solver", linsolve::builtin_solver_names(), s.solver.type);
  s.solver.tolerance = t.optional_quantity("tolerance", io::dims::none, s.solver.tolerance);
  t.check(s.solver.tolerance > 0 && s.solver.tolerance < 1, "tolerance",
          fmt::format("must be in (0, 1) (got {})", s.solver.tolerance));
  s.solver.max_iterations = t.optional<int>("max_iterations", s.solver.max_iterations);
  t.check(s.solver.max_iterations >= 1, "max_iterations", fmt::format("must be >= 1 (got {})", s.solver.max_iterations));
  s.gradient = t.optional_enum("gradient", gradient_form_names(), s.gradient);
  s.surface = t.optional_enum("surface", surface_treatment_names(), s.surface);
  static const io::EnumNames<int> fits = {{"quadratic", 2}, {"cubic", 3}};
  s.surface_fit_order = t.optional_enum("surface_fit", fits, s.surface_fit_order);
  s.eliminate = t.optional<bool>("eliminate", s.eliminate);
  s.amg_preconditioner = t.optional_enum("amg_preconditioner", amg_preconditioner_names(), s.amg_preconditioner);
  return s;
}

scheme::SchemeInfo static_solid_scheme_info() {
  return scheme::scheme_info<StaticSolidScheme>(
      {"static_solid", "static_solid", [](io::TableReader& t, const io::CaseSpec&) -> std::any { return read_static_solid_settings(t); },
       solid_boundary_schemas()},
      "thick elastic solids solved statically: one sparse system in u, R, D per particle");
}

template <int dim>
void StaticSolidScheme<dim>::initialize(scheme::Context<dim>& ctx) {
  using B = SolidBlock<dim>;
  const auto t0 = std::chrono::steady_clock::now();
  auto& store = ctx.particles;
  const Index n = store.local_count();
  const auto& kind = store.template get<ryushi::field::ParticleKind>();
  const auto& body = store.template get<ryushi::field::Body>();

  // Materials of the solid bodies.
  std::vector<ElasticConstants> body_constants(spec_.bodies.size());
  std::vector<Real> body_density(spec_.bodies.size(), 0.0);
  for (std::size_t b = 0; b < spec_.bodies.size(); ++b)
    if (spec_.bodies[b].kind == Kind::solid) {
      const io::MaterialSpec* m = spec_.find_material(spec_.bodies[b].material);
      if (!m || m->model != "elastic")
        throw InputError(fmt::format("{}: body '{}': solver 'static_solid' needs an elastic material",
                                     spec_.file, spec_.bodies[b].name));
      body_constants[b] = elastic_constants<dim>(*m);
      body_density[b] = m->density;
    }
  std::vector<const ElasticConstants*> material(static_cast<std::size_t>(n), nullptr);
  std::vector<Real> density(static_cast<std::size_t>(n), 0.0);
  std::vector<bool> in_system(static_cast<std::size_t>(n), false);
  std::set<int> solid_bodies;
  for (Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] != Kind::solid) continue;
    const auto b = static_cast<std::size_t>(body[k]);
    material[k] = &body_constants[b];
    density[k] = body_density[b];
    in_system[k] = true;
    solid_bodies.insert(body[k]);
  }
  if (solid_bodies.empty())
    throw InputError(fmt::format("{}: key 'simulation.solver': 'static_solid' needs at least one body of kind 'solid'", spec_.file));

  // 1. Bonds within re_ij = (re_i + re_j)/2, re_i = (re/l0) spacing_i, between solid particles
  // of the same body.
  ctx.update_neighbors();
  const Real re = ctx.laplacian.re;
  const auto x = ctx.positions();
  const std::vector<Real> radius = particle_radii(store, in_system, re, ctx.l0, spec_.file);
  auto radius_of = [&](std::size_t i) { return radius.empty() ? re : radius[i]; };
  auto bonds = neighbors::BondList<dim>::from_neighbors(ctx.neighbors, x, [&](Index i, Index j) {
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    return in_system[a] && in_system[b] && body[a] == body[b] &&
           kernels::within_pair_radius((x[b] - x[a]).norm(), radius_of(a), radius_of(b));
  });

  // 2. Loads and constraints; every solid body must be held.
  const SolidLoads<dim> loads = build_solid_loads<dim>(spec_, store, material, density, ctx.l0);
  for (const int b : solid_bodies) {
    bool held = false;
    for (Index i = 0; i < n && !held; ++i)
      held = body[static_cast<std::size_t>(i)] == b && loads.fixed[static_cast<std::size_t>(i)] != 0;
    if (!held)
      throw InputError(fmt::format("{}: body '{}' is not held against rigid motion: prescribe a "
                                   "displacement on some of its particles ([boundary.NAME] type = "
                                   "\"displacement\")", spec_.file, spec_.bodies[static_cast<std::size_t>(b)].name));
  }

  // 3. Assembly and solve.
  SolidSystemInput<dim> in;
  in.x = x;
  in.bonds = &bonds;
  in.unknown = number_unknowns(in_system);
  in.mu.assign(static_cast<std::size_t>(n), 0.0);
  in.lambda.assign(static_cast<std::size_t>(n), 0.0);
  for (Index i = 0; i < n; ++i)
    if (const auto* c = material[static_cast<std::size_t>(i)]) {
      in.mu[static_cast<std::size_t>(i)] = c->mu;
      in.lambda[static_cast<std::size_t>(i)] = c->lambda;
    }
  in.surface = settings_.surface;
  in.body_force = loads.body_force;
  if (in.surface == SurfaceTreatment::springs) {
    for (std::size_t i = 0; i < in.body_force.size(); ++i) in.body_force[i] += loads.traction_force[i];
  } else {
    in.traction_normal = loads.traction_normal;
    in.traction = loads.traction;
  }
  in.radius = radius;
  in.fixed = loads.fixed;
  in.fixed_value = loads.fixed_value;
  in.re = re;
  in.n0 = ctx.laplacian.lattice.n0;
  in.form = settings_.gradient;
  in.surface_fit_order = settings_.surface_fit_order;
  in.symmetry = loads.symmetry;
  const SolidSystem sys = assemble_solid_system<dim>(in);
  stats_["assembly_seconds"] = seconds_since(t0);

  std::string names;
  for (const int b : solid_bodies) names += (names.empty() ? "'" : ", '") + spec_.bodies[static_cast<std::size_t>(b)].name + "'";
  linsolve::SolverParams params = settings_.solver;
  // AMG on the 2D displacement-only system: nodal coarsening (both components of a particle
  // coarsened as one) takes 26 iterations where the unknown-based approach takes 58 (1e5 particles,
  // bench/bench_solid.cpp); in 3D it is the other way round (1759 vs 88 at 1e3, re = 3 l0).
  params.amg_nodal = settings_.eliminate && dim == 2;
  // 2D eliminated system: forward Gauss-Seidel down, backward up (2 sweeps a level instead of 4)
  // and strength threshold 0.4: the same 31-32 iterations, a V-cycle ~21 % cheaper; the 1e6
  // cantilever in 55-58 s instead of 62-70 s on the idle VM (bench/README.md, "Static solid 2D
  // 1e6: solver configurations"). The fluid sets its own AMG settings (fluid_params.cpp).
  if (settings_.eliminate && dim == 2) {
    params.amg_strong_threshold = 0.4;
    params.amg_smoother = linsolve::AmgSmoother::forward_backward_gauss_seidel;
  }
  params.system_name = "static solid " + names;
  // The AMG hierarchy from the springs system of the same bodies where the traction rows would
  // make the V-cycle diverge (3D, re < 3 l0; solid_solve.hpp, bench/solid_3d_amg.md).
  const AmgPreconditioner choice = settings_.amg_preconditioner;
  const bool springs_preconditioner = use_springs_preconditioner(dim, re / ctx.l0, in.surface, choice, params);
  if (choice == AmgPreconditioner::springs && in.surface == SurfaceTreatment::traction && !springs_preconditioner)
    throw InputError(fmt::format("{}: key 'static_solid.amg_preconditioner': \"springs\" needs an AMG linear_solver "
                                 "(gmres_amg, bicgstab_amg), got '{}'", spec_.file, params.type));
  SolidSolveResult solved;
  try {
    solved = solve_solid_system<dim>(sys, params, settings_.eliminate, springs_preconditioner ? &in : nullptr);
  } catch (const SolverError& e) {
    throw SolverError(std::string(e.what()) +
                      " (a singular system usually means a body is not held against rigid motion: "
                      "prescribe enough displacement components to stop every translation and rotation)");
  }
  const DenseVector& v = solved.solution;
  const linsolve::SolveReport& report = solved.report;

  // 4. Fields.
  auto& u = store.template add<ryushi::field::Displacement>();
  auto& rot = store.template add<ryushi::field::Rotation>();
  auto& div = store.template add<ryushi::field::Divergence>();
  for (std::size_t k = 0; k < sys.particle_of.size(); ++k) {
    const auto i = static_cast<std::size_t>(sys.particle_of[k]);
    const Eigen::Index o = static_cast<Eigen::Index>(k) * B::size;
    for (int a = 0; a < dim; ++a) u[i][a] = v[o + B::u(a)];
    if constexpr (dim == 2) rot[i] = v[o + B::rotation(0)];
    else for (int c = 0; c < 3; ++c) rot[i][c] = v[o + B::rotation(c)];
    div[i] = v[o + B::divergence];
  }
  recover_stress<dim>(store, bonds, material, re, radius, loads.symmetry);

  stats_["unknowns"] = static_cast<double>(sys.matrix.rows());
  stats_["non_zeros"] = static_cast<double>(sys.matrix.nonZeros());
  stats_["solved_unknowns"] = static_cast<double>(solved.unknowns);  // after elimination, if any
  stats_["solved_non_zeros"] = static_cast<double>(solved.nonzeros);
  stats_["elimination_seconds"] = solved.elimination_seconds;
  stats_["preconditioner_seconds"] = solved.preconditioner_assembly_seconds + solved.preconditioner_elimination_seconds;
  stats_["preconditioner_non_zeros"] = static_cast<double>(solved.preconditioner_nonzeros);  // 0: the operator's
  stats_["bonds"] = static_cast<double>(bonds.bond_count());
  double traction_rows = 0, fit_rows = 0;
  for (const SolidRow r : sys.row_kind) {
    traction_rows += r == SolidRow::traction;
    fit_rows += r == SolidRow::fit;
  }
  stats_["surface_particles"] = traction_rows;  // traction-condition rows (surface = traction)
  stats_["fit_particles"] = fit_rows;           // least-squares rows at truncated neighbourhoods
  stats_["solve_seconds"] = report.setup_seconds + report.solve_seconds;
  stats_["iterations"] = report.iterations;
  stats_["residual"] = report.residual;
  for (const auto& [name, count] : loads.selected) stats_["boundary_particles." + name] = count;
}

template class StaticSolidScheme<2>;
template class StaticSolidScheme<3>;

}  // namespace ryushi::structure
