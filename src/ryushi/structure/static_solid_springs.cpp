// Solver "static_solid": the load steps of the seed's springs (plasticity = "springs",
// inelastic_solid.hpp) and the large deformation that moves the particles after each.
#include <Eigen/LU>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/neighbors/domain_box.hpp"
#include "ryushi/structure/solid_fields.hpp"
#include "ryushi/structure/solid_recovery.hpp"
#include "ryushi/structure/static_solid_parts.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::structure {

using namespace detail;

template <int dim>
void StaticSolidScheme<dim>::move_particles(scheme::Context<dim>& ctx, const ParticleGradient<dim>& gradient,
                                            const std::vector<bool>& solid, std::span<const Vec<dim>> du) {
  // Each particle's local frame must survive the step: det(I + grad du) > 0 (an inverted
  // neighbourhood), and not below 1/10 (a collapsed one), else the run stops naming it.
  auto& store = ctx.particles;
  auto& x = store.template get<ryushi::field::Position>();
  for (std::size_t i = 0; i < solid.size(); ++i) {
    if (!solid[i]) continue;
    const Tensor<dim> f = Tensor<dim>::Identity() + gradient.of(static_cast<Index>(i), du);
    const Real j = f.determinant();
    if (!(j > 0.1))
      throw NumericalError(fmt::format(
          "static solid, large deformation: the neighbourhood of particle {} of body '{}' at {} {} in the load step "
          "(det(I + grad du) = {:.3g}): the step is too large for the deformation there, or the material has "
          "collapsed; take more increments", store.template get<ryushi::field::Id>()[i],
          spec_.bodies[static_cast<std::size_t>(store.template get<ryushi::field::Body>()[i])].name,
          neighbors::format_point<dim>(x[i]), j > 0 ? "collapsed" : "inverted", j));
  }
  for (std::size_t i = 0; i < solid.size(); ++i)
    if (solid[i]) x[i] += du[i];
}

template <int dim>
bool StaticSolidScheme<dim>::advance_springs(scheme::Context<dim>& ctx, Real t0, Real t1, int depth) {
  using B = SolidBlock<dim>;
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
  const Real dt = t1 - t0;
  const StressField<dim> committed = read_stress_fields<dim>(store);
  const std::vector<J2State> state0 = read_plastic_state<dim>(store);
  const auto viscous = [&](std::size_t i) { return plastic[i] && plastic[i]->flow == InelasticFlow::viscoplastic; };
  std::vector<std::uint8_t> yielded(n, 0);
  if (store.template has<field::Yielded>()) {
    const auto& y = store.template get<field::Yielded>();
    yielded.assign(y.begin(), y.end());
  }
  // Viscoplastic particles flow where their committed stress is past sigma_off, in its direction.
  std::vector<Tensor3> direction(n, Tensor3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    if (!viscous(i)) continue;
    const Real q = mises(committed[i]);
    if (q > 0) direction[i] = (committed[i] - committed[i].trace() / 3 * Tensor3::Identity()) / q;
    yielded[i] = q > plastic[i]->yield_stress + plastic[i]->hardening * state0[i].equivalent_plastic_strain;
  }
  std::vector<ElasticConstants> tangent(n);
  std::vector<const ElasticConstants*> tangent_of(n, nullptr);
  std::vector<ViscoplasticSpring> spring(n);
  std::vector<Index> switching;
  std::vector<std::uint8_t> switched(n, 0);
  for (int k = 0; k < ps.max_iterations; ++k) {
    // The moduli of the step: a yielded particle's springs nearly give way (E_y, nu_y); a
    // viscoplastic one's are in series with its viscoplastic spring, which carries an eigenstrain.
    std::vector<Tensor<dim>> eigenstress(n, Tensor<dim>::Zero());
    for (std::size_t i = 0; i < n; ++i) {
      if (!material[i]) continue;
      if (yielded[i] && viscous(i)) {
        spring[i] = viscoplastic_spring<dim>(*material[i], *plastic[i], state0[i], committed[i], direction[i], dt);
        tangent[i] = spring[i].moduli;
        eigenstress[i] = spring[i].eigenstress.template topLeftCorner<dim, dim>();
      } else if (yielded[i] && plastic[i]) {
        tangent[i] = elastic_constants<dim>(ps.yielded_stiffness * material[i]->young, ps.yielded_poisson,
                                            dim == 2 && material[i]->plane_strain);
      } else {
        tangent[i] = *material[i];
      }
      tangent_of[i] = &tangent[i];
    }
    const SolidSystemInput<dim> in = system_input<dim>(ctx, bonds_, solid, tangent_of, loads, radius, settings_, n0_);
    const SolidSystem sys = assemble_solid_system<dim>(in);
    DenseVector increment = stress_correction_rhs<dim>(sys, gradient, eigenstress) - sys.rhs;
    // From the unloaded body at the first solve (a constant load is applied then).
    for (const auto& [h, part] : by_history)
      increment += (h.factor(t1) - (loaded_ ? h.factor(t0) : 0)) * rhs_of<dim>(sys, part, settings_.surface);
    SolidSolveResult solved;
    try {
      SolidSolver<dim> solver(sys, params, settings_.eliminate);
      solved = solver.solve(increment);
    } catch (const SolverError& e) {
      throw with_reasons(e, settings_);
    }
    ++plastic_iterations_;
    ++solves_;
    // The stress increment of each particle with its step's moduli, and the yield set it gives.
    std::vector<Vec<dim>> du(n, Vec<dim>::Zero());
    for (std::size_t b = 0; b < sys.particle_of.size(); ++b)
      for (int a = 0; a < dim; ++a)
        du[static_cast<std::size_t>(sys.particle_of[b])][a] = solved.solution[static_cast<Eigen::Index>(b) * B::size + B::u(a)];
    StressField<dim> stress(n, Tensor3::Zero());
    std::vector<J2State> state = state0;
    std::vector<Index> unloading, overshooting, starting;
    for (std::size_t i = 0; i < n; ++i) {
      if (!material[i]) continue;
      const Tensor3 de = particle_strain<dim>(gradient, static_cast<Index>(i), std::span<const Vec<dim>>(du));
      const Tensor<dim> de_plane = de.template topLeftCorner<dim, dim>();
      stress[i] = committed[i] + hooke_stress<dim>(de_plane, tangent[i]);
      if (!plastic[i]) continue;
      const Real q = mises(stress[i]), q0 = mises(committed[i]);
      const Real yield = plastic[i]->yield_stress + plastic[i]->hardening * state0[i].equivalent_plastic_strain;
      if (viscous(i)) {
        // A viscoplastic particle changes between elastic and flowing at most once in a step,
        // so the set settles (coupled neighbours made it cycle); one that turned flowing and
        // ends the step a little below sigma_off keeps its stress and gains no flow.
        if (!yielded[i]) {
          if (q > yield && !switched[i]) {  // flows in this step after all: in its trial direction
            starting.push_back(static_cast<Index>(i));
            direction[i] = (stress[i] - stress[i].trace() / 3 * Tensor3::Identity()) / q;
          }
          continue;
        }
        stress[i] -= spring[i].eigenstress;
        const Real q1 = mises(stress[i]);
        const Real d_alpha = spring[i].compliance * (q1 - spring[i].offset);
        if (d_alpha < 0) {
          if (!switched[i]) unloading.push_back(static_cast<Index>(i));
          continue;
        }
        const Tensor3 s1 = stress[i] - stress[i].trace() / 3 * Tensor3::Identity();
        state[i].plastic_strain += 1.5 * spring[i].compliance * (s1 - spring[i].offset * direction[i]);
        state[i].equivalent_plastic_strain += d_alpha;
      } else if (yielded[i]) {
        const Tensor3 dev = de - de.trace() / 3 * Tensor3::Identity();
        state[i].equivalent_plastic_strain += std::sqrt(2.0 / 3.0 * dev.cwiseProduct(dev).sum());
        if (q < q0) unloading.push_back(static_cast<Index>(i));
      } else if (q > (1 + ps.yield_overshoot) * yield) {
        overshooting.push_back(static_cast<Index>(i));
      }
    }
    switching.clear();
    for (const Index i : overshooting.empty() ? unloading : overshooting)
      switching.push_back(store.template get<ryushi::field::Id>()[static_cast<std::size_t>(i)]);
    if (!overshooting.empty()) break;  // the step crosses the yield surface too far: halve it
    if (unloading.empty() && starting.empty()) {
      // Commit: u, R, D grow by the increment; the stress, the state; the particles on the
      // yield surface now are the yielded ones of the next step.
      require_bounded_stress<dim>(spec_, store, stress, material, t1);
      write_solution<dim>(store, sys, solved.solution, true);
      if (settings_.large_deformation) move_particles(ctx, gradient, solid, std::span<const Vec<dim>>(du));
      for (std::size_t i = 0; i < n; ++i)
        if (plastic[i] && !viscous(i))
          yielded[i] = mises(stress[i]) >= (1 - ps.yield_overshoot) *
                                               (plastic[i]->yield_stress +
                                                plastic[i]->hardening * state[i].equivalent_plastic_strain);
      write_plastic_state<dim>(store, state, yielded);
      recover_stress<dim>(store, reference_positions(ctx), bonds_, material, re_, radius, symmetry_);
      write_stress_fields<dim>(store, stress, solid);
      stats_["yielded_particles"] = static_cast<double>(std::count(yielded.begin(), yielded.end(), std::uint8_t{1}));
      stats_["last_step_iterations"] = k + 1;
      loaded_ = true;
      return true;
    }
    for (const Index i : unloading) {  // elastic again
      yielded[static_cast<std::size_t>(i)] = 0;
      if (viscous(static_cast<std::size_t>(i))) switched[static_cast<std::size_t>(i)] = 1;
    }
    for (const Index i : starting) yielded[static_cast<std::size_t>(i)] = switched[static_cast<std::size_t>(i)] = 1;
  }
  if (depth >= ps.step_halvings || t1 <= t0) {
    std::string ids;
    for (std::size_t k = 0; k < switching.size() && k < 10; ++k) ids += (k ? ", " : "") + std::to_string(switching[k]);
    event_ = scheme::RunEvent{
        "no_equilibrium",
        fmt::format("the load step to t = {:.6g} s found no settled yield state after {} halvings: particles "
                    "{}{} cross the yield surface by more than yield_overshoot or keep unloading", t1, depth, ids,
                    switching.size() > 10 ? fmt::format(" and {} more", switching.size() - 10) : ""),
        t0};
    return false;
  }
  ++halvings_;
  const Real tm = 0.5 * (t0 + t1);
  return advance_springs(ctx, t0, tm, depth + 1) && advance_springs(ctx, tm, t1, depth + 1);
}

template bool StaticSolidScheme<2>::advance_springs(scheme::Context<2>&, Real, Real, int);
template bool StaticSolidScheme<3>::advance_springs(scheme::Context<3>&, Real, Real, int);
template void StaticSolidScheme<2>::move_particles(scheme::Context<2>&, const ParticleGradient<2>&,
                                                  const std::vector<bool>&, std::span<const Vec<2>>);
template void StaticSolidScheme<3>::move_particles(scheme::Context<3>&, const ParticleGradient<3>&,
                                                  const std::vector<bool>&, std::span<const Vec<3>>);

}  // namespace ryushi::structure
