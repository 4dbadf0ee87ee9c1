// One timed run of the MPS fluid step (solver "mps_fluid") on a dam break, rescaled to a given
// number of fluid particles, printed as one CSV line.
//
//   bench_fluid FLUID_PARTICLES [key=value ...]
//     keys: case (a case file, default cases/dam_break_2d/case.toml; 3D: bench/cases/
//           dam_break_3d.toml), solver (cg_ic | cg_amg | ..., default the case's), tolerance,
//           steps (timed, default 3), warmup (untimed steps first, default 3), threads,
//           re_laplacian (l0), strong_threshold, aggressive_levels, drop_tolerance,
//           coarsening (hmis | pmis), interpolation_max, smoother (sgs | fb: forward down,
//           backward up), setup_reuse (BoomerAMG, SolverParams::amg_*), reorder_interval,
//           eigen_threads (threads of Eigen's own parallel loops), stat (median | mean: of the
//           timed steps, for every *_ms column), header
//   columns: dim,particles,fluid,unknowns,solver,threads,steps,l0,init_s,neighbors_ms,
//            explicit_ms,density_ms,assembly_ms,setup_ms,solve_ms,correction_ms,step_ms,
//            iterations_mean,iterations_max,cpu_step_ms,peak_mib
//   (*_ms: wall milliseconds per step of each part, each the median over the timed steps;
//   step_ms: the median of the steps' totals; cpu_step_ms: the median CPU time of all threads
//   per step, the better measure of the work on a loaded machine; init_s: wall seconds to
//   build the particles and initialize the scheme; setup_ms is the preconditioner set-up of
//   the pressure solve, solve_ms its iterations)
//
// The spacing is the case's l0 (n_case / FLUID_PARTICLES)^(1/dim), n_case the fluid count at
// the case's own spacing; walls and dummies scale with it. The steps start from the column at
// rest, so the flow is the first milliseconds of the collapse: the pressure is hydrostatic-
// like, the neighbourhoods full.
#include <fmt/format.h>

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "ryushi/scheme/context.hpp"
#include "ryushi/case/particle_setup.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/fluid/fluid_params.hpp"
#include "ryushi/fluid/mps_fluid_scheme.hpp"
#include "ryushi/case/registry.hpp"
#include "process_usage.hpp"

namespace {

using namespace ryushi;

using bench::cpu_seconds;
using bench::peak_mib;
using Clock = std::chrono::steady_clock;
using Options = std::map<std::string, std::string>;

template <int dim>
scheme::Radius make_radius(Real re_over_l0, Real l0) {
  return scheme::Radius{re_over_l0 * l0, kernels::lattice_constants<dim>(re_over_l0, l0)};
}

template <int dim>
Index fluid_count(const ParticleStore<dim>& s) {
  Index n = 0;
  for (const Kind k : s.template get<field::ParticleKind>()) n += k == Kind::fluid ? 1 : 0;
  return n;
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (const double x : v) sum += x;
  return v.empty() ? 0 : sum / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

template <int dim>
int run(long fluid, const std::string& case_file, const Options& kv) {
  auto get = [&](const std::string& k, const std::string& fallback) {
    const auto it = kv.find(k);
    return it == kv.end() ? fallback : it->second;
  };
  const io::CaseSpec base = cases::read_case(case_file, {"simulation.solver=mps_fluid"});
  const Index n_case = fluid_count<dim>(cases::build_particles<dim>(base).particles);
  const Real l0 = base.simulation.particle_spacing *
                  std::pow(static_cast<double>(n_case) / static_cast<double>(fluid), 1.0 / dim);
  std::vector<std::string> overrides{"simulation.solver=mps_fluid", fmt::format("simulation.particle_spacing={}", l0),
                                     "simulation.end_time=10"};
  if (kv.count("solver")) overrides.push_back("mps_fluid.linear_solver=\"" + get("solver", "") + "\"");
  if (kv.count("tolerance")) overrides.push_back("mps_fluid.tolerance=" + get("tolerance", ""));
  if (kv.count("re_laplacian")) overrides.push_back("mps.re_laplacian=" + get("re_laplacian", ""));
  // compressibility=ALPHA (Pa^-1) and dt_per_l0=S (s/m: a fixed step S l0 at the rescaled
  // spacing), e.g. PolyMPS's own equation: compressibility=1e-6 dt_per_l0=0.05 (bench/README.md).
  if (kv.count("compressibility")) overrides.push_back("mps_fluid.compressibility=" + get("compressibility", ""));
  if (kv.count("dt_per_l0"))
    overrides.push_back(fmt::format("simulation.time_step={}", std::stod(get("dt_per_l0", "")) * l0));
  const io::CaseSpec spec = cases::read_case(case_file, overrides);
  const int steps = std::stoi(get("steps", "3"));
  const int warmup = std::stoi(get("warmup", "3"));

  const auto t_init = Clock::now();
  auto setup = cases::build_particles<dim>(spec);
  const auto& m = spec.mps;
  scheme::Context<dim> ctx(std::move(setup.particles),
                           neighbors::NeighborSearch<dim>(cases::domain_box<dim>(spec), cases::neighbor_radius(spec)),
                           l0, make_radius<dim>(m.re_number_density, l0), make_radius<dim>(m.re_gradient, l0),
                           make_radius<dim>(m.re_laplacian, l0));
  auto params = fluid::fluid_params<dim>(spec);
  if (kv.count("strong_threshold")) params.solver.amg_strong_threshold = std::stod(get("strong_threshold", ""));
  if (kv.count("aggressive_levels")) params.solver.amg_aggressive_levels = std::stoi(get("aggressive_levels", ""));
  if (kv.count("drop_tolerance")) params.solver.amg_drop_tolerance = std::stod(get("drop_tolerance", ""));
  if (kv.count("coarsening"))
    params.solver.amg_coarsening = get("coarsening", "") == "pmis" ? linsolve::AmgCoarsening::pmis : linsolve::AmgCoarsening::hmis;
  if (kv.count("interpolation_max")) params.solver.amg_interpolation_max = std::stoi(get("interpolation_max", ""));
  if (kv.count("smoother"))
    params.solver.amg_smoother = get("smoother", "") == "fb" ? linsolve::AmgSmoother::forward_backward_gauss_seidel
                                                             : linsolve::AmgSmoother::symmetric_gauss_seidel;
  if (kv.count("setup_reuse")) params.solver.amg_setup_reuse = std::stoi(get("setup_reuse", ""));
  if (kv.count("reorder_interval")) params.reorder_interval = std::stoi(get("reorder_interval", ""));
  fluid::MpsFluidScheme<dim> scheme(params);
  ryushi::scheme::start(scheme, ctx);
  const double init_s = std::chrono::duration<double>(Clock::now() - t_init).count();
  auto advance = [&] { scheme::step_alone<dim>(scheme, ctx, params.fixed_time_step, params.end_time); };
  for (int s = 0; s < warmup; ++s) advance();

  const char* parts[] = {"seconds_neighbor_search", "seconds_explicit",      "seconds_number_density",
                         "seconds_assembly",        "seconds_solver_setup",  "seconds_pressure_solve",
                         "seconds_correction"};
  constexpr int n_parts = sizeof parts / sizeof parts[0];
  std::vector<std::vector<double>> part_ms(n_parts);
  std::vector<double> step_ms, cpu_ms, iterations;
  for (int s = 0; s < steps; ++s) {
    const auto before = scheme.statistics();
    const double cpu0 = cpu_seconds();
    advance();
    cpu_ms.push_back(1e3 * (cpu_seconds() - cpu0));
    const auto after = scheme.statistics();
    double total = 0;
    for (int p = 0; p < n_parts; ++p) {
      part_ms[p].push_back(1e3 * (after.at(parts[p]) - before.at(parts[p])));
      total += part_ms[p].back();
    }
    step_ms.push_back(total);
    iterations.push_back(scheme.last_solve().iterations);
  }
  // stat=mean: means over the timed steps instead of medians (the cost of a hierarchy kept for
  // several steps, setup_reuse, is in the mean, not in the median).
  const bool use_mean = get("stat", "median") == "mean";
  auto summary = [&](const std::vector<double>& v) { return use_mean ? mean(v) : median(v); };
  std::string cols;
  for (const auto& v : part_ms) cols += fmt::format("{:.3f},", summary(v));
  double it_sum = 0;
  for (double i : iterations) it_sum += i;
  const auto stats = scheme.statistics();
  std::printf("%s\n", fmt::format("{},{},{},{},{},{},{},{:.6g},{:.2f},{}{:.3f},{:.2f},{},{:.3f},{:.1f}", dim,
                                  ctx.particles.local_count(), fluid_count<dim>(ctx.particles),
                                  static_cast<long>(stats.at("pressure_unknowns_max")), params.solver.type,
                                  num_threads(), steps, l0, init_s, cols, summary(step_ms),
                                  steps ? it_sum / steps : 0.0,
                                  iterations.empty() ? 0 : *std::max_element(iterations.begin(), iterations.end()),
                                  summary(cpu_ms), peak_mib())
                          .c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_fluid FLUID_PARTICLES [case=FILE] [solver=cg_ic|cg_amg] [steps=3] "
                         "[warmup=3] [threads=N] [tolerance=1e-9] [re_laplacian=3.1] [compressibility=ALPHA] "
                         "[dt_per_l0=S] [header=1]\n");
    return 2;
  }
  Options kv;
  for (int a = 2; a < argc; ++a) {
    const std::string s = argv[a];
    const auto eq = s.find('=');
    if (eq == std::string::npos) {
      std::fprintf(stderr, "bench_fluid: expected key=value, got '%s'\n", argv[a]);
      return 2;
    }
    kv[s.substr(0, eq)] = s.substr(eq + 1);
  }
  if (kv.count("threads")) set_num_threads(std::stoi(kv["threads"]));
  // eigen_threads=1: Eigen's own OpenMP loops (the sparse matrix-vector product inside the
  // Krylov iterations) serial, the stages still on `threads`.
  if (kv.count("eigen_threads")) Eigen::setNbThreads(std::stoi(kv["eigen_threads"]));
  if (kv.count("header"))
    std::printf("dim,particles,fluid,unknowns,solver,threads,steps,l0,init_s,neighbors_ms,explicit_ms,density_ms,"
                "assembly_ms,setup_ms,solve_ms,correction_ms,step_ms,iterations_mean,iterations_max,cpu_step_ms,"
                "peak_mib\n");
  try {
    const std::string case_file =
        kv.count("case") ? kv["case"] : std::string(RYUSHI_SOURCE_DIR "/cases/dam_break_2d/case.toml");
    const int dim = cases::read_case(case_file, {"simulation.solver=mps_fluid"}).simulation.dimension;
    const long fluid = std::stol(argv[1]);
    return dim == 3 ? run<3>(fluid, case_file, kv) : run<2>(fluid, case_file, kv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_fluid: %s\n", e.what());
    return 1;
  }
}
