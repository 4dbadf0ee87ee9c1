// Linear-solver backends on the 2D static-solid system: the MPS u-R-D cantilever of
// linsolve::urd_mps_cantilever_2d (square lattice, re = 2.1, 4 unknowns per particle, about
// 39 non-zeros per momentum row, left two columns clamped, mu = lambda = 1, gravity load), at
// 10^4, 10^5 and 10^6 unknowns; cg_ic (SPD only) on the 5-point Poisson matrix instead
// (the later pressure equation). One set_operator + solve per iteration; counters:
//   setup_s  factorisation / preconditioner (set_operator)
//   solve_s  the solve (back-substitution or Krylov iterations, plus the true residual)
//   iterations, residual (relative, true), unknowns, nnz_per_row
// A backend is skipped at a size where its last size's time, scaled by (n / n_last)^1.5,
// predicts more than 60 s (sparse LU fill and ILU-Krylov iterations both grow about so in 2D);
// set RYUSHI_BENCH_NO_SKIP=1 to run everything.
//
//   bench_linsolve --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>

#include "ryushi/core/error.hpp"
#include "support/model_problems.hpp"
#include "ryushi/linsolve/solver_registry.hpp"
#include "ryushi/linsolve/umfpack.hpp"

namespace ryushi::bench {
namespace {

using linsolve::SparseMatrix;
using linsolve::Vector;

struct System {
  SparseMatrix A;
  Vector b;
};

/// The cantilever with about `unknowns` unknowns (a side x side lattice), or the 5-point
/// Poisson matrix (b = 1) for the SPD backend cg_ic; cached by size.
const System& system_of(long unknowns, bool poisson) {
  static std::map<std::pair<long, bool>, System> cache;
  auto it = cache.find({unknowns, poisson});
  if (it != cache.end()) return it->second;
  System s;
  if (poisson) {
    const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(unknowns))));
    s = {linsolve::poisson_2d(side), Vector::Ones(side * side)};
  } else {
    const int side = static_cast<int>(std::lround(std::sqrt(unknowns / 4.0)));
    s = {linsolve::urd_mps_cantilever_2d(side, side, 1.0, 1.0),
         linsolve::urd_mps_gravity_2d(side, side, 1e-3)};
  }
  return cache.emplace(std::make_pair(unknowns, poisson), std::move(s)).first->second;
}

/// Last measured (unknowns, seconds per solve) of each backend, for the 60 s skip rule.
std::map<std::string, std::pair<double, double>>& last_time() {
  static std::map<std::string, std::pair<double, double>> t;
  return t;
}

void solve(benchmark::State& state, const std::string& type) {
  const long unknowns = state.range(0);
  if (type == "umfpack" && !linsolve::umfpack_available()) {
    state.SkipWithError("built without UMFPACK");
    return;
  }
  const auto last = last_time().find(type);
  if (last != last_time().end() && !std::getenv("RYUSHI_BENCH_NO_SKIP")) {
    const double predicted =
        last->second.second * std::pow(static_cast<double>(unknowns) / last->second.first, 1.5);
    if (predicted > 60 && static_cast<double>(unknowns) > last->second.first) {
      state.SkipWithError(("skipped: predicted " + std::to_string(predicted) + " s > 60 s").c_str());
      return;
    }
  }
  const System& sys = system_of(unknowns, type == "cg_ic");
  linsolve::SolverParams params;
  params.type = type;
  params.system_name = "bench cantilever";
  params.tolerance = 1e-8;
  auto solver = linsolve::make_linear_solver(params);
  linsolve::SolveReport report;
  Vector x;
  for (auto _ : state) {
    try {
      solver->set_operator(sys.A);
      report = solver->solve(sys.b, x);
    } catch (const Error& e) {
      state.SkipWithError(e.what());
      return;
    }
    benchmark::DoNotOptimize(x.data());
  }
  last_time()[type] = {static_cast<double>(sys.A.rows()), report.setup_seconds + report.solve_seconds};
  state.counters["setup_s"] = report.setup_seconds;
  state.counters["solve_s"] = report.solve_seconds;
  state.counters["iterations"] = report.iterations;
  state.counters["residual"] = report.residual;
  state.counters["converged"] = report.converged ? 1 : 0;
  state.counters["unknowns"] = static_cast<double>(sys.A.rows());
  state.counters["nnz_per_row"] = static_cast<double>(sys.A.nonZeros()) / static_cast<double>(sys.A.rows());
}

void register_all() {
  for (const std::string type : {"umfpack", "sparse_lu", "bicgstab_ilut", "gmres_ilut", "cg_ic"})
    benchmark::RegisterBenchmark(("linsolve/" + type).c_str(),
                                 [type](benchmark::State& s) { solve(s, type); })
        ->Arg(10'000)
        ->Arg(100'000)
        ->Arg(1'000'000)
        ->Iterations(1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime();
}

}  // namespace
}  // namespace ryushi::bench

int main(int argc, char** argv) {
  ryushi::bench::register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
