#pragma once
// MpsFluidParams: the validated settings of the semi-implicit MPS fluid (solver "mps_fluid"),
// gathered once from the case: the fluid's material, gravity, the [mps] radii and threshold and
// the [mps_fluid] table. Every stage of the step reads the part it needs.
#include <algorithm>
#include <string>

#include "ryushi/io/case_spec.hpp"
#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::fluid {

template <int dim>
struct MpsFluidParams {
  Real density = 1000;          ///< rho, kg/m^3
  Real viscosity = 0;           ///< nu, m^2/s
  Vec<dim> gravity = Vec<dim>::Zero();  ///< m/s^2
  Real beta = 0.97;             ///< free surface where n_i < beta n0
  /// simulation.outside_domain = "remove_fluid": fluid particles that leave the domain are
  /// removed (outside_domain.hpp) instead of stopping the run
  bool remove_fluid_outside_domain = false;
  /// with remove_fluid_outside_domain: the run stops once more than this fraction of the
  /// initial fluid particles has been removed
  Real max_fluid_removed = 0.05;
  Real surface_neighbor_beta = 0;  ///< also where N_i < this N0 (free_surface.hpp); 0 = off
  std::string pressure_source = "number_density";
  Real relaxation = 0.05;       ///< gamma of the mixed source (per step; see relaxation_time)
  /// s; > 0: the mixed source's gamma is dt / relaxation_time (at most 1) each step, so the
  /// density error relaxes at the rate 1/relaxation_time whatever the step (0: gamma = relaxation)
  Real relaxation_time = 0;
  Real source_relaxation = 0.2; ///< factor on the number_density source (1 = Koshizuka & Oka 1996)
  Real compressibility = 0;     ///< Pa^-1
  bool clamp_negative_pressure = true;
  Real collision_distance = 0.5;  ///< units of l0
  Real restitution = 0.2;
  /// pressure_gradient.hpp: "minimum", "symmetric", "symmetric_corrected" or "symmetric_relative" (case key
  /// [mps_fluid] pressure_gradient);
  /// "corrected", "minimum_corrected", "surface_corrected" for diagnostics only.
  std::string pressure_gradient = "minimum";
  /// Settled start: this many steps before t = 0 with the fluid velocities zeroed after each
  /// (mps_fluid_scheme.hpp); 0 = off.
  int settle_steps = 0;
  /// d/l0 of the dynamic stabilization (dynamic_stabilization.hpp; 0 = off).
  Real dynamic_stabilization = 0;
  Real shifting = 0;            ///< a of the particle shifting (0 = off; shifting.hpp); not a case key yet
  /// Every this many steps the particles are put back in the neighbour search's spatial
  /// (Morton cell) order (ParticleStore::permute), so the search takes its sorted fast path and
  /// neighbours stay close in memory; 0 = never. Not a case key: it changes the results only at
  /// round-off (the order of the sums over neighbours and of the pressure unknowns).
  int reorder_interval = 10;
  Real fixed_time_step = 0;     ///< s; 0 = from courant and diffusion_number
  Real courant = 0.2;
  Real diffusion_number = 0.2;
  Real end_time = 0;            ///< s: the last step is shortened to land on it
  linsolve::SolverParams solver; ///< pressure solve (type, tolerance, max_iterations)
};

/// gamma of the mixed source for a step of length dt: dt / relaxation_time (at most 1) when
/// relaxation_time is set, the fixed per-step relaxation otherwise.
template <int dim>
Real relaxation_per_step(const MpsFluidParams<dim>& p, Real dt) {
  return p.relaxation_time > 0 ? std::min<Real>(1, dt / p.relaxation_time) : p.relaxation;
}

/// The fluid settings of a case. InputError (naming the file and key) when the case has no
/// fluid body, a fluid body's material is not a "fluid", or fluid bodies use materials of
/// different density or viscosity (one fluid per case, for now).
template <int dim>
MpsFluidParams<dim> fluid_params(const io::CaseSpec& spec);

}  // namespace ryushi::fluid

namespace ryushi::fluid {

/// Particles that carry a pressure: fluid and wall (wall particles take part in the pressure
/// solve). Dummy particles behind the walls only count toward the number density.
constexpr bool has_pressure(Kind k) { return k == Kind::fluid || k == Kind::wall; }

}  // namespace ryushi::fluid
