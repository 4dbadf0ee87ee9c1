// Memory-bandwidth yardstick: b[i] = a[i] over a large double array with parallel_for
// (OMP_NUM_THREADS threads). Bytes counted as in STREAM "copy": 16 per element (read + write).
#include <benchmark/benchmark.h>

#include <vector>

#include "ryushi/core/parallel.hpp"
#include "ryushi/core/types.hpp"

namespace {

void stream_copy(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<ryushi::Real> a(n), b(n);
  // First touch by the same threads that copy.
  ryushi::parallel_for(n, [&](std::size_t i) {
    a[i] = static_cast<ryushi::Real>(i);
    b[i] = 0;
  });
  const ryushi::Real* src = a.data();
  ryushi::Real* dst = b.data();
  for (auto _ : state) {
    ryushi::parallel_for(n, [&](std::size_t i) { dst[i] = src[i]; });
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n) * 16);
  state.counters["threads"] = ryushi::num_threads();
}

BENCHMARK(stream_copy)->Arg(1 << 24)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
