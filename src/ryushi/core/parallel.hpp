#pragma once
// The one place where ryushi talks to OpenMP. Stages loop with parallel_for over particles;
// each iteration writes only to its own particle, so results do not depend on the thread count.
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace ryushi {

/// Number of threads parallel loops will use.
inline int num_threads() { return omp_get_max_threads(); }

/// Set the number of threads for subsequent parallel loops (n >= 1).
inline void set_num_threads(int n) { omp_set_num_threads(std::max(1, n)); }

/// f(i) for i in [0, n), statically scheduled over threads.
template <class Index, class F>
void parallel_for(Index n, F&& f) {
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) f(static_cast<Index>(i));
}

/// Split [0, n) into one contiguous chunk per thread and call f(begin, end, chunk) once per
/// chunk, chunk in [0, chunks). Returns the number of chunks. For passes that build
/// per-thread buffers (neighbour lists) and then merge them in chunk order, so the result
/// is the same for any thread count.
template <class Index, class F>
int parallel_chunks(Index n, F&& f) {
  const int chunks = std::max(1, std::min<int>(num_threads(), static_cast<int>(std::max<Index>(n, 1))));
#pragma omp parallel for schedule(static, 1) num_threads(chunks)
  for (int c = 0; c < chunks; ++c) {
    const std::int64_t nn = static_cast<std::int64_t>(n);
    const Index begin = static_cast<Index>(nn * c / chunks);
    const Index end = static_cast<Index>(nn * (c + 1) / chunks);
    f(begin, end, c);
  }
  return chunks;
}

/// Sum of f(i) over [0, n), with the partial sums combined in a fixed order (deterministic).
template <class T, class Index, class F>
T parallel_sum(Index n, T zero, F&& f) {
  std::vector<T> partial(static_cast<std::size_t>(std::max(1, num_threads())), zero);
  const int chunks = parallel_chunks(n, [&](Index b, Index e, int c) {
    T s = zero;
    for (Index i = b; i < e; ++i) s += f(i);
    partial[static_cast<std::size_t>(c)] = s;
  });
  T total = zero;
  for (int c = 0; c < chunks; ++c) total += partial[static_cast<std::size_t>(c)];
  return total;
}

/// Maximum of f(i) over [0, n), `lowest` if n == 0.
template <class T, class Index, class F>
T parallel_max(Index n, T lowest, F&& f) {
  std::vector<T> partial(static_cast<std::size_t>(std::max(1, num_threads())), lowest);
  const int chunks = parallel_chunks(n, [&](Index b, Index e, int c) {
    T m = lowest;
    for (Index i = b; i < e; ++i) m = std::max(m, f(i));
    partial[static_cast<std::size_t>(c)] = m;
  });
  T total = lowest;
  for (int c = 0; c < chunks; ++c) total = std::max(total, partial[static_cast<std::size_t>(c)]);
  return total;
}

}  // namespace ryushi
