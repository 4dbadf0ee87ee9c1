// One timed static-solid solve on a cantilever lattice, printed as one CSV line (run by
// bench/solid_scaling.sh, which loops over sizes and solvers, one process per case so the peak
// memory is that of the case, and fits the exponent of time vs N).
//
// Beam: square (cubic) lattice l0 = 1, length : depth (: width) = 4 : 1 (: 1), re = 2.1 l0,
// three clamp columns at x < 0 with u = 0 prescribed, a downward load on the tip face x = L
// (traction rows, or a body force on its particles with surface=springs), E = 2e5 Pa, nu = 0.3.
//
//   bench_solid DIM PARTICLES SOLVER ELIMINATE [key=value ...]
//     keys: re (in l0, default 2.1), tolerance, strong_threshold, aggressive_levels, nodal (0/1),
//           drop_tolerance, threads,
//           surface (traction, the solver's default | springs: the tip load as particle forces),
//           smoother (sgs | fb), coarsening (hmis | pmis), interpolation_max, gmres_restart,
//           max_iterations (SolverParams' amg_smoother, amg_coarsening, amg_interpolation_max,
//           gmres_restart, max_iterations), tip (0/1: also print the mean tip deflection,
//           u_y over the loaded face x = L, to stderr before the CSV line, as "tip_uy,<value>"),
//           amg_preconditioner (auto, the solver's default: the network in 3D with traction
//           rows and re < 3 (springs if not eliminated) | springs | network | operator: which
//           matrix the AMG hierarchy is built from, solid_solve.hpp)
//   columns: dim,particles,unknowns,nnz,solver,eliminate,bonds_s,assembly_s,elimination_s,
//            setup_s,solve_s,iterations,residual,total_s,cpu_s,peak_mib
//   (total_s: wall time of assembly + elimination + setup + solve; cpu_s: CPU time of the same,
//   all threads: on a loaded machine the better measure of the work; with the springs
//   preconditioner its assembly and elimination are in assembly_s and elimination_s)
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "ryushi/core/parallel.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/solid_solve.hpp"
#include "cantilever_lattice.hpp"
#include "process_usage.hpp"

namespace {

using namespace ryushi;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

using bench::cpu_seconds;
using bench::peak_mib;

template <int dim>
int run(long particles, const linsolve::SolverParams& params, bool eliminate, structure::SurfaceTreatment surface,
        Real re, bool print_tip, structure::AmgPreconditioner preconditioner) {
  // depth (and width) d, length 4 d: particles = 4 d^dim (+ the clamp columns).
  const int d = std::max(3, static_cast<int>(std::lround(std::pow(particles / 4.0, 1.0 / dim))));
  const int nx = 4 * d, clamp = 3;
  const auto x = bench::cantilever_lattice<dim>(d, clamp);
  const auto n = x.size();
  auto t0 = std::chrono::steady_clock::now();
  const auto bonds = neighbors::BondList<dim>::from_positions(x, re);
  const double bonds_s = since(t0);
  const auto c = structure::elastic_constants<dim>(2e5, 0.3, false);
  auto in = structure::homogeneous_solid_input<dim>(x, bonds, c.mu, c.lambda, re,
                                                    kernels::lattice_constants<dim>(re, 1).n0);
  in.surface = surface;
  if (surface == structure::SurfaceTreatment::traction) {
    in.traction_normal.assign(n, Vec<dim>::Zero());
    in.traction.assign(n, Vec<dim>::Zero());
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (x[i][0] < 0) in.fixed[i] = (1u << dim) - 1;
    if (x[i][0] > nx - 1.5) {
      if (surface == structure::SurfaceTreatment::springs) {
        in.body_force[i][1] = -1.0;
      } else {
        in.traction_normal[i] = Vec<dim>::Unit(0);
        in.traction[i][1] = -1.0;
      }
    }
  }
  t0 = std::chrono::steady_clock::now();
  const double cpu0 = cpu_seconds();
  const auto sys = structure::assemble_solid_system<dim>(in);
  const double system_assembly_s = since(t0);
  const auto from = structure::resolve_amg_preconditioner(dim, re, surface, preconditioner, params, eliminate);
  const auto r = structure::solve_solid_system<dim>(sys, params, eliminate, &in, from);
  const double assembly_s = system_assembly_s + r.preconditioner_assembly_seconds;
  const double elimination_s = r.elimination_seconds + r.preconditioner_elimination_seconds;
  if (print_tip) {  // mean u_y over the loaded face (same particles as the load above)
    using B = structure::SolidBlock<dim>;
    double sum = 0;
    long count = 0;
    for (std::size_t k = 0; k < sys.particle_of.size(); ++k) {
      if (x[static_cast<std::size_t>(sys.particle_of[k])][0] <= nx - 1.5) continue;
      sum += r.solution[static_cast<Eigen::Index>(k) * B::size + B::u(1)];
      ++count;
    }
    std::fprintf(stderr, "tip_uy,%.12e\n", count > 0 ? sum / count : 0.0);
  }
  const double total = assembly_s + elimination_s + r.report.setup_seconds + r.report.solve_seconds;
  fmt::print("{},{},{},{},{},{},{:.3f},{:.3f},{:.3f},{:.3f},{:.3f},{},{:.2e},{:.3f},{:.3f},{:.0f}\n", dim, n, r.unknowns,
             r.nonzeros, params.type, eliminate ? 1 : 0, bonds_s, assembly_s, elimination_s,
             r.report.setup_seconds, r.report.solve_seconds, r.report.iterations, r.report.residual, total,
             cpu_seconds() - cpu0, peak_mib());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: bench_solid DIM PARTICLES SOLVER ELIMINATE(0|1) [key=value ...]\n");
    return 2;
  }
  linsolve::SolverParams params;
  params.type = argv[3];
  params.tolerance = 1e-8;
  params.system_name = "static solid 'bench'";
  const int dim = std::atoi(argv[1]);
  auto surface = structure::SurfaceTreatment::traction;
  Real re = 2.1;
  bool print_tip = false;
  auto preconditioner = structure::AmgPreconditioner::automatic;
  params.amg_strong_threshold = dim == 3 ? 0.5 : 0.25;
  params.amg_nodal = dim == 2;  // as static_solid_scheme.cpp sets it for the eliminated system
  for (int a = 5; a < argc; ++a) {
    const std::string kv = argv[a];
    const auto eq = kv.find('=');
    const std::string key = kv.substr(0, eq), value = eq == std::string::npos ? "" : kv.substr(eq + 1);
    if (key == "tolerance") params.tolerance = std::stod(value);
    else if (key == "strong_threshold") params.amg_strong_threshold = std::stod(value);
    else if (key == "aggressive_levels") params.amg_aggressive_levels = std::stoi(value);
    else if (key == "nodal") params.amg_nodal = value == "1";
    else if (key == "drop_tolerance") params.amg_drop_tolerance = std::stod(value);
    else if (key == "re") re = std::stod(value);
    else if (key == "smoother" && (value == "sgs" || value == "fb"))
      params.amg_smoother = value == "sgs" ? linsolve::AmgSmoother::symmetric_gauss_seidel
                                           : linsolve::AmgSmoother::forward_backward_gauss_seidel;
    else if (key == "coarsening" && (value == "hmis" || value == "pmis"))
      params.amg_coarsening = value == "hmis" ? linsolve::AmgCoarsening::hmis : linsolve::AmgCoarsening::pmis;
    else if (key == "interpolation_max") params.amg_interpolation_max = std::stoi(value);
    else if (key == "gmres_restart") params.gmres_restart = std::stoi(value);
    else if (key == "max_iterations") params.max_iterations = std::stoi(value);
    else if (key == "tip") print_tip = value == "1";
    else if (key == "amg_preconditioner" && value == "auto") preconditioner = structure::AmgPreconditioner::automatic;
    else if (key == "amg_preconditioner" && value == "springs") preconditioner = structure::AmgPreconditioner::springs;
    else if (key == "amg_preconditioner" && value == "network") preconditioner = structure::AmgPreconditioner::network;
    else if (key == "amg_preconditioner" && value == "operator")
      preconditioner = structure::AmgPreconditioner::operator_matrix;
    else if (key == "threads") set_num_threads(std::stoi(value));
    else if (key == "surface" && (value == "traction" || value == "springs"))
      surface = value == "traction" ? structure::SurfaceTreatment::traction : structure::SurfaceTreatment::springs;
    else {
      std::fprintf(stderr, "bench_solid: unknown key '%s'\n", key.c_str());
      return 2;
    }
  }
  try {
    const long particles = std::atol(argv[2]);
    const bool eliminate = std::string(argv[4]) == "1";
    return dim == 3 ? run<3>(particles, params, eliminate, surface, re, print_tip, preconditioner)
                    : run<2>(particles, params, eliminate, surface, re, print_tip, preconditioner);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_solid: %s\n", e.what());
    return 1;
  }
}
