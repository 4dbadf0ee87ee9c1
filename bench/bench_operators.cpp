// Operator passes over a neighbour list: number density (8) and the fluid Laplacian, 2D and 3D,
// on a lattice (spacing 1, radius 2.1, Morton cell order). "bytes_per_second" counts the
// compulsory traffic of a pass: per particle the CSR offset (4 B), its position (8 dim B), its
// output (8 B) and, for the Laplacian, its phi (8 B); per neighbour entry its index (4 B).
// The neighbours' positions and phi are assumed to come from cache (they are re-read by
// nearby particles). Compare with bench_stream.
#include <benchmark/benchmark.h>

#include "bench_lattice.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/neighbors/neighbor_search.hpp"
#include "ryushi/operators/laplacian.hpp"
#include "ryushi/operators/number_density.hpp"

namespace ryushi::bench {
namespace {

template <int dim>
struct Setup {
  explicit Setup(std::int64_t n) {
    const int m = lattice_side<dim>(n);
    x = ordered_lattice<dim>(m);
    neighbors::NeighborSearch<dim> search(lattice_box<dim>(m), radius);
    search.build(std::span<const Vec<dim>>(x), static_cast<Index>(x.size()), nl);
    phi.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) phi[i] = x[i].squaredNorm();
    out.resize(x.size());
  }
  std::vector<Vec<dim>> x;
  neighbors::NeighborList nl;
  std::vector<Real> phi, out;
};

template <int dim>
void report(benchmark::State& state, const Setup<dim>& s, std::size_t per_particle_bytes) {
  const double bytes = static_cast<double>(s.x.size()) * static_cast<double>(per_particle_bytes) +
                       4.0 * static_cast<double>(s.nl.entries());
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes * static_cast<double>(state.iterations())));
  state.counters["particles"] = static_cast<double>(s.x.size());
  state.counters["s_per_particle"] = per_particle(state, s.x.size());
}

template <int dim>
void number_density(benchmark::State& state) {
  Setup<dim> s(state.range(0));
  for (auto _ : state) {
    operators::number_density<dim>(std::span<const Vec<dim>>(s.x), s.nl, radius, std::span<Real>(s.out));
    benchmark::ClobberMemory();
  }
  report(state, s, 4 + 8 * dim + 8);
}

template <int dim>
void laplacian(benchmark::State& state) {
  Setup<dim> s(state.range(0));
  const auto c = kernels::lattice_constants<dim>(radius, 1.0);
  for (auto _ : state) {
    operators::laplacian<dim>(std::span<const Vec<dim>>(s.x), std::span<const Real>(s.phi), s.nl, radius,
                              c.n0, c.lambda0, std::span<Real>(s.out));
    benchmark::ClobberMemory();
  }
  report(state, s, 4 + 8 * dim + 8 + 8);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(number_density<2>)->Apply(sizes);
BENCHMARK(number_density<3>)->Apply(sizes);
BENCHMARK(laplacian<2>)->Apply(sizes);
BENCHMARK(laplacian<3>)->Apply(sizes);

}  // namespace
}  // namespace ryushi::bench

BENCHMARK_MAIN();
