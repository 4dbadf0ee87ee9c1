// Neighbour-list build and spatial reordering, 2D and 3D, on a lattice of spacing 1 with
// radius 2.1 (12 neighbours in 2D, 32 in 3D). Counter "s_per_particle": wall time per particle.
//
//   build_cell_order: particles already in Morton cell order (spatial_order applied once)
//   build_row_order:  the lattice in row-major order (axis 0 fastest)
//   spatial_order:    computing the permutation only, from a row-ordered lattice, over the
//                     cells of an existing CellGrid (a simulation reuses its search's grid)
//   reorder:          spatial_order + ParticleStore::permute of a fluid store (position, kind,
//                     body, id, velocity, pressure, number density), in the steady state where
//                     the store is already (nearly) in order
#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "bench_lattice.hpp"
#include "ryushi/core/particle_store.hpp"
#include "ryushi/neighbors/neighbor_search.hpp"
#include "ryushi/neighbors/spatial_order.hpp"

namespace ryushi::bench {
namespace {

template <int dim>
void run_build(benchmark::State& state, const std::vector<Vec<dim>>& x, int m) {
  neighbors::NeighborSearch<dim> search(lattice_box<dim>(m), radius);
  neighbors::NeighborList nl;
  const std::span<const Vec<dim>> xs(x);
  search.build(xs, static_cast<Index>(x.size()), nl);  // warm the buffers
  for (auto _ : state) {
    search.build(xs, static_cast<Index>(x.size()), nl);
    benchmark::DoNotOptimize(nl.indices.data());
    benchmark::ClobberMemory();
  }
  state.counters["particles"] = static_cast<double>(x.size());
  state.counters["neighbours"] = static_cast<double>(nl.entries()) / static_cast<double>(x.size());
  state.counters["s_per_particle"] = per_particle(state, x.size());
}

template <int dim>
void build_cell_order(benchmark::State& state) {
  const int m = lattice_side<dim>(state.range(0));
  run_build<dim>(state, ordered_lattice<dim>(m), m);
}

template <int dim>
void build_row_order(benchmark::State& state) {
  const int m = lattice_side<dim>(state.range(0));
  run_build<dim>(state, lattice<dim>(m), m);
}

template <int dim>
void spatial_order_only(benchmark::State& state) {
  const int m = lattice_side<dim>(state.range(0));
  const auto x = lattice<dim>(m);
  const neighbors::CellGrid<dim> grid(lattice_box<dim>(m), radius);
  for (auto _ : state) {
    auto order = neighbors::spatial_order<dim>(std::span<const Vec<dim>>(x), grid);
    benchmark::DoNotOptimize(order.data());
  }
  state.counters["particles"] = static_cast<double>(x.size());
  state.counters["s_per_particle"] = per_particle(state, x.size());
}

template <int dim>
void reorder(benchmark::State& state) {
  const int m = lattice_side<dim>(state.range(0));
  const auto x = lattice<dim>(m);
  const neighbors::CellGrid<dim> grid(lattice_box<dim>(m), radius);
  ParticleStore<dim> store;
  store.resize(static_cast<Index>(x.size()));
  std::copy(x.begin(), x.end(), store.template get<field::Position>().begin());
  store.template add<field::Velocity>();
  store.template add<field::Pressure>();
  store.template add<field::NumberDensity>();
  for (auto _ : state) {
    const auto& pos = store.template get<field::Position>();
    const auto order = neighbors::spatial_order<dim>(std::span<const Vec<dim>>(pos), grid);
    store.permute(order);
    benchmark::ClobberMemory();
  }
  state.counters["particles"] = static_cast<double>(x.size());
  state.counters["s_per_particle"] = per_particle(state, x.size());
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK(build_cell_order<2>)->Apply(sizes);
BENCHMARK(build_cell_order<3>)->Apply(sizes);
BENCHMARK(build_row_order<2>)->Apply(sizes);
BENCHMARK(build_row_order<3>)->Apply(sizes);
BENCHMARK(spatial_order_only<2>)->Apply(sizes);
BENCHMARK(spatial_order_only<3>)->Apply(sizes);
BENCHMARK(reorder<2>)->Apply(sizes);
BENCHMARK(reorder<3>)->Apply(sizes);

}  // namespace
}  // namespace ryushi::bench

BENCHMARK_MAIN();
