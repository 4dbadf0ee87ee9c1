#include "ryushi/fluid/fluid_params.hpp"

#include <fmt/format.h>

#include "ryushi/core/error.hpp"

namespace ryushi::fluid {

template <int dim>
MpsFluidParams<dim> fluid_params(const io::CaseSpec& spec) {
  MpsFluidParams<dim> p;
  const io::MaterialSpec* fluid = nullptr;
  for (const auto& b : spec.bodies) {
    if (b.kind != Kind::fluid) continue;
    const io::MaterialSpec* m = spec.find_material(b.material);
    if (!m || m->model != "fluid")
      throw InputError(fmt::format("{}: body '{}': solver 'mps_fluid' needs a material of model \"fluid\" "
                                   "(key 'bodies.{}.material')", spec.file, b.name, b.name));
    if (fluid && (m->density != fluid->density || m->kinematic_viscosity != fluid->kinematic_viscosity))
      throw InputError(fmt::format("{}: body '{}': material '{}' differs from '{}': solver 'mps_fluid' "
                                   "takes one fluid (same density and viscosity) per case",
                                   spec.file, b.name, m->name, fluid->name));
    fluid = m;
  }
  if (!fluid)
    throw InputError(fmt::format("{}: key 'simulation.solver': 'mps_fluid' needs at least one body of kind 'fluid'",
                                 spec.file));
  p.density = fluid->density;
  p.viscosity = fluid->kinematic_viscosity;
  for (int a = 0; a < dim && a < static_cast<int>(spec.simulation.gravity.size()); ++a)
    p.gravity[a] = spec.simulation.gravity[static_cast<std::size_t>(a)];
  p.beta = spec.mps.surface_threshold;
  p.surface_neighbor_beta = spec.mps.surface_neighbor_threshold;
  p.remove_fluid_outside_domain = spec.simulation.outside_domain == "remove_fluid";
  p.max_fluid_removed = spec.simulation.max_fluid_removed;
  const auto& f = spec.mps_fluid;
  p.pressure_source = f.pressure_source;
  p.pressure_gradient = f.pressure_gradient;
  p.relaxation = f.relaxation;
  p.relaxation_time = f.relaxation_time;
  p.source_relaxation = f.source_relaxation;
  p.compressibility = f.compressibility;
  p.clamp_negative_pressure = f.clamp_negative_pressure;
  p.collision_distance = f.collision_distance;
  p.restitution = f.restitution;
  p.settle_steps = f.settle_steps;
  p.dynamic_stabilization = f.dynamic_stabilization;
  p.fixed_time_step = spec.simulation.time_step;
  p.courant = f.courant;
  p.diffusion_number = f.diffusion_number;
  p.end_time = spec.simulation.end_time;
  p.solver.type = f.linear_solver;
  p.solver.tolerance = f.tolerance;
  p.solver.max_iterations = f.max_iterations;
  p.solver.warm_start = true;
  // BoomerAMG (the *_amg backends) for the pressure Poisson matrix: strong threshold 0.5, one
  // level of aggressive coarsening, couplings below 5 % of the row's largest dropped into the
  // diagonal for the hierarchy. The 2D dam break (bench/bench_fluid.cpp, re_laplacian 3.1) at
  // 1e5 particles: setup 0.52 -> 0.20 s, solve 0.24 s either way (8 -> 13 iterations).
  p.solver.amg_strong_threshold = 0.5;
  p.solver.amg_aggressive_levels = 1;
  p.solver.amg_drop_tolerance = 0.05;
  p.solver.system_name = "pressure Poisson equation";
  return p;
}

template MpsFluidParams<2> fluid_params<2>(const io::CaseSpec&);
template MpsFluidParams<3> fluid_params<3>(const io::CaseSpec&);

}  // namespace ryushi::fluid
