// Solver "static_solid": its load steps (static_solid_scheme.hpp, "Load steps"): the
// elastic-plastic equilibrium of a step (inelastic_solid.hpp) and the breaking of bonds.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "ryushi/core/error.hpp"
#include "ryushi/linsolve/matrix_free_gmres.hpp"
#include "ryushi/neighbors/domain_box.hpp"
#include "ryushi/structure/fracture.hpp"
#include "ryushi/structure/solid_bonds.hpp"
#include "ryushi/structure/solid_fields.hpp"
#include "ryushi/structure/solid_recovery.hpp"
#include "ryushi/structure/static_solid_parts.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::structure {

using namespace detail;

namespace {

// Newton-Krylov of a load step (advance_plastic): GMRES evaluations of G per direction, and the
// iterations over which the correction must halve.
constexpr int kNewtonKrylovBudget = 50;
constexpr std::size_t kNewtonStallWindow = 5;
// Fixed point: iterations a set of secant rows is kept.
constexpr int kSecantRefresh = 10;

/// u of every particle from a system vector v (zero for the particles not in it).
template <int dim>
std::vector<Vec<dim>> displacements_of(const SolidSystem& sys, const DenseVector& v, std::size_t particles) {
  using B = SolidBlock<dim>;
  std::vector<Vec<dim>> u(particles, Vec<dim>::Zero());
  for (std::size_t k = 0; k < sys.particle_of.size(); ++k)
    for (int a = 0; a < dim; ++a)
      u[static_cast<std::size_t>(sys.particle_of[k])][a] = v[static_cast<Eigen::Index>(k) * B::size + B::u(a)];
  return u;
}

template <int dim>
Real max_displacement(const DenseVector& v) {
  using B = SolidBlock<dim>;
  Real m = 0;
  for (Eigen::Index o = 0; o < v.size(); o += B::size)
    for (int a = 0; a < dim; ++a) m = std::max(m, std::abs(v[o + B::u(a)]));
  return m;
}

}  // namespace

template <int dim>
bool StaticSolidScheme<dim>::advance_plastic(scheme::Context<dim>& ctx, const DenseVector& extra, Real t0, Real t1,
                                             int depth) {
  // Elastic-plastic bodies take no external (coupling) forces yet: refused, not ignored.
  if (extra.size() > 0 && extra.cwiseAbs().maxCoeff() > 0)
    throw InputError(fmt::format("{}: an elastic-plastic body under external forces (field external_force, a "
                                 "coupling's): not supported yet; make its material elastic", spec_.file));
  if (settings_.plasticity.method == PlasticityMethod::springs) return advance_springs(ctx, t0, t1, depth);
  auto& store = ctx.particles;
  const PlasticitySettings& ps = settings_.plasticity;
  StepSetup setup = step_setup(ctx);
  const auto& material = setup.material;
  const auto& solid = setup.solid;
  const auto& plastic = setup.plastic;
  const auto& radius = setup.radius;
  const ParticleGradient<dim>& gradient = *setup.gradient;
  const auto& loads = setup.loads;
  const auto& by_history = setup.by_history;
  const linsolve::SolverParams& params = setup.params;
  const std::size_t n = material.size();
  const std::vector<J2State> committed = read_plastic_state<dim>(store);
  // Large deformation (updated Lagrangian): v is the step's increment on the moved particles,
  // the rows are assembled there and solved for the loads' increment, each return starts from
  // the committed stress (the strain it stands for, strain_offset) and its excess is that of
  // the step's stress increment; at the end the stress turns with the material. Equilibrium is
  // kept by increments, as the seed's springs keep it: a divergence of the whole committed
  // stress against the compact rows would feed their difference back step by step.
  const bool moving = settings_.large_deformation;
  bool plane_stress_flow = false;
  for (std::size_t i = 0; i < n; ++i) plane_stress_flow = plane_stress_flow || (plastic[i] && !material[i]->plane_strain);
  if (moving && dim == 2 && plane_stress_flow)
    throw InputError(fmt::format("{}: key 'static_solid.large_deformation': with plasticity = \"return_mapping\" "
                                 "a 2D inelastic body must be in plane strain (plane = \"strain\")", spec_.file));
  // Creep flows at the damage of the step's middle (from the committed stress), a midpoint rule.
  std::vector<J2State> at_step = committed;
  const StressField<dim> stress0 =
      damaging_ || moving ? read_stress_fields<dim>(store) : StressField<dim>(n, Tensor3::Zero());
  std::vector<Tensor3> offset;
  std::unique_ptr<SolidSystem> moved_sys;
  std::unique_ptr<SolidSolver<dim>> moved_solver;
  if (moving) {
    offset.assign(n, Tensor3::Zero());
    for (std::size_t i = 0; i < n; ++i)
      if (material[i]) offset[i] = strain_offset(*material[i], stress0[i], committed[i]);
    const SolidSystemInput<dim> moved_in = system_input<dim>(ctx, bonds_, solid, material, loads, radius, settings_, n0_);
    moved_sys = std::make_unique<SolidSystem>(assemble_solid_system<dim>(moved_in));
    try {
      moved_solver = make_solver(*moved_sys, moved_in, params);
    } catch (const SolverError& e) {
      throw with_reasons(e, settings_);
    }
  }
  const SolidSystem& rows = moving ? *moved_sys : system_;
  SolidSolver<dim>& rows_solver = moving ? *moved_solver : *solver_;
  stats_["preconditioner_non_zeros"] = static_cast<double>(rows_solver.setup().preconditioner_nonzeros);
  const std::span<const Tensor3> from(offset);
  // The loads of the step beyond sys.rhs (which the solver adds): the histories' at t1; with
  // large deformation their increment over the step (from the unloaded body at the first).
  const auto step_loads = [&](const SolidSystem& sys) {
    DenseVector rhs = -sys.rhs;
    for (const auto& [h, part] : by_history)
      rhs += (h.factor(t1) - (moving && loaded_ ? h.factor(t0) : 0)) * rhs_of<dim>(sys, part, settings_.surface);
    return rhs;
  };
  // Large deformation: the excess of an inelastic particle is that of its stress increment.
  const auto add_committed = [&](std::vector<Tensor<dim>>& rest) {
    if (!moving) return;
    for (std::size_t i = 0; i < n; ++i)
      if (plastic[i]) rest[i] += stress0[i].template topLeftCorner<dim, dim>();
  };
  if (damaging_) {
    for (std::size_t i = 0; i < n; ++i)
      if (plastic[i]) at_step[i].damage = damage_after(*plastic[i], committed[i].damage, mises(stress0[i]), (t1 - t0) / 2);
  }
  const auto& u0 = store.template get<ryushi::field::Displacement>();
  const auto& r0 = store.template get<ryushi::field::Rotation>();
  const auto& d0 = store.template get<ryushi::field::Divergence>();
  DenseVector v = moving ? DenseVector(DenseVector::Zero(rows.rhs.size()))
                         : pack_unknowns<dim>(system_.particle_of, std::span<const Vec<dim>>(u0.data(), u0.size()),
                                              std::span<const typename ryushi::field::Rotation::template type<dim>>(
                                                  r0.data(), r0.size()),
                                              std::span<const Real>(d0.data(), d0.size()));
  std::vector<ElasticConstants> secant(n);
  std::vector<const ElasticConstants*> secant_of(n, nullptr);
  const DenseVector elastic_loads = moving ? step_loads(rows) : history_loads(t1);
  // Converged at v: the state and stress of the displacement kept.
  const auto commit = [&](const DenseVector& v) {
    const auto uf = displacements_of<dim>(rows, v, n);
    ParticleReturn<dim> fin = return_at_particles<dim>(rows, std::span<const Vec<dim>>(uf), gradient, material,
                                                       plastic, at_step, t1 - t0, from);
    if (moving)
      for (std::size_t i = 0; i < n; ++i) {
        if (!material[i]) continue;
        const Tensor3 q = hughes_winget_rotation<dim>(gradient.of(static_cast<Index>(i), std::span<const Vec<dim>>(uf)));
        fin.stress[i] = q * fin.stress[i] * q.transpose();
        fin.state[i].plastic_strain = q * fin.state[i].plastic_strain * q.transpose();
      }
    // Creep damage grows with the step's stress, the larger of its start and end (a particle
    // whose own creep relaxes it within the step, at rupture, keeps the damage its stress
    // drove); a particle that reaches critical_damage has ruptured (fracture.hpp).
    std::vector<std::size_t> ruptured;
    for (std::size_t i = 0; i < n; ++i) {
      if (!plastic[i]) continue;
      const Real q = std::max(mises(fin.stress[i]), damaging_ ? mises(stress0[i]) : 0.0);
      fin.state[i].damage = damage_after(*plastic[i], committed[i].damage, q, t1 - t0);
      if (fin.state[i].damage >= plastic[i]->critical_damage) {
        ruptured.push_back(i);
        fin.stress[i].setZero();
      }
    }
    require_bounded_stress<dim>(spec_, store, fin.stress, material, t1);
    write_solution<dim>(store, rows, v, moving);
    write_plastic_state<dim>(store, fin.state, fin.yielded);
    recover_stress<dim>(store, reference_positions(ctx), bonds_, material, re_, radius, symmetry_);
    write_stress_fields<dim>(store, fin.stress, solid);
    stats_["yielded_particles"] = static_cast<double>(std::count(fin.yielded.begin(), fin.yielded.end(), std::uint8_t{1}));
    stats_["secant_switches"] = static_cast<double>(secant_switches_);
    loaded_ = true;
    if (moving) move_particles(ctx, gradient, solid, std::span<const Vec<dim>>(uf));
    if (!ruptured.empty()) break_bonds(ctx, ruptured, t1);
    return !event_;
  };
  // Not converged: the step is halved, or the run ends with an event.
  const auto fail = [&](int iterations, Real correction) {
    if ((depth >= ps.step_halvings || t1 <= t0) && ruptured_ > 0) {
      // Not called a rupture: the body has not separated (that is Separation's), the step only
      // did not converge, which near the end of a crack's run may be either.
      event_ = scheme::RunEvent{"no_equilibrium",
                                fmt::format("after {} particles ruptured, the load step to t = {:.6g} s found no "
                                            "equilibrium of what is left ({} halvings, {} iterations left a correction "
                                            "of {:.3g} of max |u|), though its bonds still join it to its supports",
                                            ruptured_, t1, depth, iterations, correction),
                                t0};
      return false;
    }
    if (depth >= ps.step_halvings || t1 <= t0) {
      event_ = scheme::RunEvent{"no_equilibrium",
                                fmt::format("the load step to t = {:.6g} s found no equilibrium after {} halvings: {} "
                                            "iterations left a correction of {:.3g} of max |u| (under load control, a "
                                            "collapse: the load exceeds the limit load)",
                                            t1, depth, iterations, correction),
                                t0};
      return false;
    }
    ++halvings_;
    const Real tm = 0.5 * (t0 + t1);
    return advance_plastic(ctx, extra, t0, tm, depth + 1) && advance_plastic(ctx, extra, tm, t1, depth + 1);
  };
  // Newton-Krylov on the fixed point v = G(v) of the elastic rows (G below: the return, the
  // stress the rows carry in excess of it as a load, one back-substitution): (I - G'(v)) dv =
  // G(v) - v by GMRES, G' by a difference of G, so the tangent is the return's consistent one
  // (plane stress and the rate forms included); a backtracking line search on |v - G(v)|.
  const auto fixed_point_map = [&](const DenseVector& at, bool* finite) {
    const auto u = displacements_of<dim>(rows, at, n);
    const ParticleReturn<dim> ret = return_at_particles<dim>(rows, std::span<const Vec<dim>>(u), gradient, material,
                                                             plastic, at_step, t1 - t0, from);
    std::vector<Tensor<dim>> rest =
        excess_stress<dim>(gradient, std::span<const Vec<dim>>(u), material, plastic, ret.stress);
    add_committed(rest);
    if (finite)
      *finite = std::all_of(ret.stress.begin(), ret.stress.end(), [](const Tensor3& t) { return t.allFinite(); });
    ++solves_;
    try {
      return DenseVector(rows_solver.solve(DenseVector(stress_correction_rhs<dim>(rows, gradient, rest) + elastic_loads)).solution);
    } catch (const SolverError& e) {
      // The rows of a body that cracks can get too ill-conditioned to solve to the tolerance:
      // then the step is cut (and, at the end of the halvings, it is the event's); before any
      // rupture the rows are the case's, and their failure is its error.
      if (ruptured_ == 0) throw with_reasons(e, settings_);
      if (finite) *finite = false;
      return DenseVector(DenseVector::Constant(at.size(), std::numeric_limits<Real>::quiet_NaN()));
    }
  };
  if (ps.solver == PlasticSolver::newton) {
    bool finite = true;
    DenseVector residual = fixed_point_map(v, &finite) - v;
    Real correction = 0;
    int iterations = 0;
    std::vector<Real> corrections;
    for (int k = 0; k < ps.max_iterations && finite; ++k) {
      iterations = k + 1;
      correction = max_displacement<dim>(residual) / std::max(max_displacement<dim>(v), 1e-300);
      if (!std::isfinite(correction)) break;
      if (correction <= ps.tolerance) {
        stats_["last_step_iterations"] = k;
        return commit(v);
      }
      // Stalled: Newton converges fast or not at all; a correction not halved in 5 iterations
      // (past the limit load the line search creeps down a residual with no zero) goes on as
      // the fixed point below. Not where a rate form flows: its step has an equilibrium, and
      // near a creep rupture Newton gets there slowly where the fixed point does not.
      corrections.push_back(correction);
      if (rate_independent_ && corrections.size() > kNewtonStallWindow &&
          correction > 0.5 * corrections[corrections.size() - 1 - kNewtonStallWindow]) {
        ++newton_stalls_;
        break;
      }
      const DenseVector g0 = residual + v;
      const Real v_norm = v.norm();
      const auto jacobian = [&](const DenseVector& w) {  // (I - G'(v)) w
        const Real w_norm = w.norm();
        if (w_norm == 0) return DenseVector(w);
        const Real h = 1e-7 * (1 + v_norm) / w_norm;
        ++krylov_iterations_;
        return DenseVector(w - (fixed_point_map(DenseVector(v + h * w), nullptr) - g0) / h);
      };
      DenseVector dv;
      // One GMRES cycle at most: a direction it cannot find in kNewtonKrylovBudget evaluations of G
      // is still tried by the line search (an inexact Newton step); where G is a back-substitution
      // of 1e4+ particles, 200 evaluations cost more than the fixed point's whole step.
      linsolve::matrix_free_gmres(jacobian, residual, dv, 1e-3, kNewtonKrylovBudget, kNewtonKrylovBudget);
      // Backtracking: the longest step of 1, 1/2, ... that lowers |v - G(v)|.
      const Real r0 = residual.norm();
      bool lowered = false;
      for (Real lambda = 1; lambda > 1e-3; lambda /= 2) {
        DenseVector trial = v + lambda * dv;
        DenseVector r = fixed_point_map(trial, &finite) - trial;
        if (finite && r.norm() < (1 - 1e-4 * lambda) * r0) {
          v = std::move(trial);
          residual = std::move(r);
          lowered = true;
          break;
        }
      }
      ++plastic_iterations_;
      if (!lowered) break;
    }
    // Newton stalled (a direction GMRES could not find to its tolerance, near a relaxed region):
    // the fixed point below goes on from where it got, before the step is cut.
    if (!finite) return fail(iterations, correction);
    ++newton_fallbacks_;
  }
  Real correction = 0, omega = 1;
  std::vector<Real> history;
  DenseVector previous_r;
  int iterations = 0, growing = 0;
  bool use_secant = false;  // the elastic rows, factorised once, until the iteration grows
  // Secant rows are kept (moduli, factorisation and loads) for kSecantRefresh iterations, or until
  // a correction grows: any rows have the same fixed point, and a factorisation of 1e4+ particles
  // costs 100x a back-substitution (near the limit load the secant iteration takes ~100 steps).
  // A rate form's are rebuilt every iteration: near a creep rupture its moduli change within the
  // step, and kept rows changed which steps were cut (creep_cracked_plate, l0 = 2.5 mm: 585
  // steps instead of 449, t_f +0.4 %).
  const int secant_refresh = rate_independent_ ? kSecantRefresh : 1;
  int since_refresh = secant_refresh;  // iterations on the current secant rows (none yet)
  SolidSystem secant_sys;
  std::unique_ptr<SolidSolver<dim>> secant_solver;
  DenseVector secant_loads;
  for (int k = 0; k < ps.max_iterations; ++k) {
    iterations = k + 1;
    const auto u = displacements_of<dim>(rows, v, n);
    const ParticleReturn<dim> ret = return_at_particles<dim>(rows, std::span<const Vec<dim>>(u), gradient, material,
                                                             plastic, at_step, t1 - t0, from);
    if (!std::all_of(ret.stress.begin(), ret.stress.end(), [](const Tensor3& t) { return t.allFinite(); })) {
      correction = std::numeric_limits<Real>::infinity();
      break;
    }
    // The rows' moduli (elastic, or each particle's secant at the last refresh), and the stress
    // they carry in excess of the returned one.
    const bool rebuild = use_secant && (growing > 0 || since_refresh >= secant_refresh);
    if (!use_secant || rebuild)
      for (std::size_t i = 0; i < n; ++i) {
        if (!material[i]) continue;
        secant[i] = plastic[i] && use_secant
                        ? secant_constants<dim>(*material[i], std::max(ret.ratio[i], ps.yielded_stiffness))
                        : *material[i];
        secant_of[i] = &secant[i];
      }
    std::vector<Tensor<dim>> rest =
        excess_stress<dim>(gradient, std::span<const Vec<dim>>(u), secant_of, plastic, ret.stress);
    add_committed(rest);
    DenseVector next;
    try {
      if (rebuild) {
        const SolidSystemInput<dim> secant_in = system_input<dim>(ctx, bonds_, solid, secant_of, loads, radius, settings_, n0_);
        secant_sys = assemble_solid_system<dim>(secant_in);
        secant_solver = make_solver(secant_sys, secant_in, params);
        // The loads at t1 beyond sys.rhs: the elastic rows' are the histories' (history_loads);
        // secant rows scale the rows differently, so theirs are built for them.
        secant_loads = step_loads(secant_sys);
        since_refresh = 0;
        ++secant_factorisations_;
      }
      const SolidSystem& sys = use_secant ? secant_sys : rows;
      DenseVector rhs = stress_correction_rhs<dim>(sys, gradient, rest);
      rhs += use_secant ? secant_loads : elastic_loads;
      next = (use_secant ? *secant_solver : rows_solver).solve(rhs).solution;
    } catch (const SolverError& e) {
      // The elastic rows are those of the first solve: their failure is the case's. Secant rows
      // of a nearly relaxed region can be too ill-conditioned to solve: the step is cut.
      if (!use_secant) throw with_reasons(e, settings_);
      correction = std::numeric_limits<Real>::infinity();
      break;
    }
    if (!use_secant) {
      // Aitken's relaxation of the elastic rows' fixed-point correction; three growing
      // corrections in a row switch to the secant rows (a fully plastic region can make the
      // elastic iteration diverge: the compact rows and the two-step divergence differ there).
      DenseVector r = next - v;
      if (previous_r.size() == r.size()) {
        const DenseVector dr = r - previous_r;
        const Real dd = dr.squaredNorm();
        if (dd > 0) omega = std::clamp(-omega * previous_r.dot(dr) / dd, 0.05, 20.0);
      }
      const Real c = max_displacement<dim>(r) / std::max(max_displacement<dim>(next), 1e-300);
      growing = !history.empty() && c > history.back() ? growing + 1 : 0;
      if (growing >= 3) {
        use_secant = true;
        history.clear();
        previous_r.resize(0);
        ++secant_switches_;
        continue;
      }
      next = v + omega * r;
      previous_r = std::move(r);
    }
    ++plastic_iterations_;
    ++solves_;
    correction = max_displacement<dim>(DenseVector(next - v)) / std::max(max_displacement<dim>(next), 1e-300);
    if (!use_secant) correction = max_displacement<dim>(previous_r) / std::max(max_displacement<dim>(next), 1e-300);
    v = std::move(next);
    if (!std::isfinite(correction)) break;
    // Secant rows: three growing corrections in a row end the step where the flow is
    // rate-independent (past the limit load they do not turn back); a growing one, or
    // secant_refresh iterations, rebuilds them.
    if (use_secant) {
      growing = !history.empty() && correction > history.back() ? growing + 1 : 0;
      if (rate_independent_ && growing >= 3) break;
      ++since_refresh;
    }
    // Stalled: the correction did not fall by a tenth in the last 10 iterations (past the limit
    // load it shrinks ever more slowly, or grows). The elastic rows go on as secant rows first
    // (where the material is much softer than elastic, creep near rupture, they contract slowly).
    history.push_back(correction);
    const std::size_t window = use_secant ? 5 : 10;  // secant iterations each refactorise
    if (history.size() > 2 * window && correction > 0.9 * history[history.size() - window - 1]) {
      if (use_secant) break;
      use_secant = true;
      history.clear();
      previous_r.resize(0);
      ++secant_switches_;
      continue;
    }
    if (correction > ps.tolerance) continue;
    stats_["last_step_iterations"] = k + 1;
    return commit(v);
  }
  return fail(iterations, correction);
}

template <int dim>
void StaticSolidScheme<dim>::break_bonds(scheme::Context<dim>& ctx, const std::vector<std::size_t>& ruptured, Real t) {
  auto& store = ctx.particles;
  auto& flag = store.template add<field::Ruptured>();
  for (const std::size_t i : ruptured) flag[i] = 1;
  ruptured_ += static_cast<long>(ruptured.size());
  stats_["ruptured_particles"] = static_cast<double>(ruptured_);
  const auto& ids = store.template get<ryushi::field::Id>();
  const std::string first = fmt::format("particle {} at {}", ids[ruptured.front()],
                                        neighbors::format_point<dim>(ctx.positions()[ruptured.front()]));
  // Without them the rest is built again; where it can no longer carry its load, the body has
  // separated: the rupture of the specimen.
  std::string why;
  try {
    build(ctx);
    return;
  } catch (const Separation& e) {
    why = e.what();
  } catch (const InputError& e) {
    why = e.what();
  } catch (const SolverError& e) {
    why = e.what();
  }
  event_ = scheme::RunEvent{
      "rupture",
      fmt::format("at t = {:.6g} s {} particles reached the critical damage ({} first), {} in all: {}", t,
                  ruptured.size(), first, ruptured_, why),
      t};
}

namespace detail {

// The right-hand side of `loads` in the layout of `sys` (surface = springs: tractions as forces).
template <int dim>
DenseVector rhs_of(const SolidSystem& sys, const SolidLoads<dim>& loads, SurfaceTreatment surface) {
  std::vector<Vec<dim>> force = loads.body_force;
  if (surface == SurfaceTreatment::springs)
    for (std::size_t i = 0; i < force.size(); ++i) force[i] += loads.traction_force[i];
  return load_rhs<dim>(sys, std::span<const Vec<dim>>(loads.fixed_value), std::span<const Vec<dim>>(loads.traction),
                       std::span<const Vec<dim>>(force));
}

// Writes u, R, D of the system vector v into the fields.
template <int dim>
void write_solution(ParticleStore<dim>& store, const SolidSystem& sys, const DenseVector& v, bool add) {
  using B = SolidBlock<dim>;
  auto& u = store.template get<ryushi::field::Displacement>();
  auto& rot = store.template get<ryushi::field::Rotation>();
  auto& div = store.template get<ryushi::field::Divergence>();
  const Real keep = add ? 1 : 0;
  for (std::size_t k = 0; k < sys.particle_of.size(); ++k) {
    const auto i = static_cast<std::size_t>(sys.particle_of[k]);
    const Eigen::Index o = static_cast<Eigen::Index>(k) * B::size;
    for (int a = 0; a < dim; ++a) u[i][a] = keep * u[i][a] + v[o + B::u(a)];
    if constexpr (dim == 2) rot[i] = keep * rot[i] + v[o + B::rotation(0)];
    else for (int c = 0; c < 3; ++c) rot[i][c] = keep * rot[i][c] + v[o + B::rotation(c)];
    div[i] = keep * div[i] + v[o + B::divergence];
  }
}

template DenseVector rhs_of<2>(const SolidSystem&, const SolidLoads<2>&, SurfaceTreatment);
template DenseVector rhs_of<3>(const SolidSystem&, const SolidLoads<3>&, SurfaceTreatment);
template <int dim>
void require_bounded_stress(const io::CaseSpec& spec, const ParticleStore<dim>& store, const StressField<dim>& stress,
                            const std::vector<const ElasticConstants*>& material, Real t) {
  for (std::size_t i = 0; i < material.size(); ++i) {
    if (!material[i]) continue;
    const Real q = mises(stress[i]);
    if (q <= material[i]->young) continue;
    throw NumericalError(fmt::format(
        "static solid: the load step to t = {:.6g} s diverged: particle {} of body '{}' at {} has a von Mises stress "
        "of {:.3g} Pa, above its Young's modulus {:.3g} Pa (an elastic strain above 1). A sharp re-entrant corner "
        "can do this to the return mapping (validation/notched_column/README.md); the output up to the step before "
        "is complete", t, store.template get<ryushi::field::Id>()[i],
        spec.bodies[static_cast<std::size_t>(store.template get<ryushi::field::Body>()[i])].name,
        neighbors::format_point<dim>(store.template get<ryushi::field::Position>()[i]), q, material[i]->young));
  }
}

template void require_bounded_stress<2>(const io::CaseSpec&, const ParticleStore<2>&, const StressField<2>&,
                                        const std::vector<const ElasticConstants*>&, Real);
template void require_bounded_stress<3>(const io::CaseSpec&, const ParticleStore<3>&, const StressField<3>&,
                                        const std::vector<const ElasticConstants*>&, Real);
template void write_solution<2>(ParticleStore<2>&, const SolidSystem&, const DenseVector&, bool);
template void write_solution<3>(ParticleStore<3>&, const SolidSystem&, const DenseVector&, bool);

}  // namespace detail

template bool StaticSolidScheme<2>::advance_plastic(scheme::Context<2>&, const DenseVector&, Real, Real, int);
template bool StaticSolidScheme<3>::advance_plastic(scheme::Context<3>&, const DenseVector&, Real, Real, int);
template void StaticSolidScheme<2>::break_bonds(scheme::Context<2>&, const std::vector<std::size_t>&, Real);
template void StaticSolidScheme<3>::break_bonds(scheme::Context<3>&, const std::vector<std::size_t>&, Real);

}  // namespace ryushi::structure
