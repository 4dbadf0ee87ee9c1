#pragma once
// The inner loop of the neighbour search (neighbor_search.cpp only): for a particle x_i, append
// every entry s of a range of the cell-sorted position arrays with
//
//   (x_s - x_i).squaredNorm() < r^2,
//
// summed as Eigen's squaredNorm does, ((d0 d0 + d1 d1) + d2 d2), in IEEE double arithmetic
// whichever code runs: scalar, SSE2 (two entries at a time) or AVX2 (four at a time, chosen at
// run time, no FMA), so every variant accepts the same pairs. The branch-free loops write every
// candidate and advance the output only for accepted ones.
#include <array>
#include <cstdint>

#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#define RYUSHI_NEIGHBORS_AVX2 1
#include <immintrin.h>
#endif

#include "ryushi/core/types.hpp"

namespace ryushi::neighbors::detail {

/// A stencil cell: its range of the sorted arrays and its offset code (see NeighborSearch::stencil).
struct Cell {
  Index begin, end;
  int offset;
};

/// Squared distance from a particle to the cells at offset -1, 0, +1 along each axis.
template <int dim>
using Gap2 = std::array<std::array<Real, 3>, dim>;

/// Whether the stencil cell with this offset code can hold a neighbour of the particle.
template <int dim>
inline bool near(int offset, const Gap2<dim>& gap2, Real prune2) {
  Real d2 = gap2[0][offset % 3] + gap2[1][(offset / 3) % 3];
  if constexpr (dim == 3) d2 += gap2[2][offset / 9];
  return d2 <= prune2;
}

/// Append to out[k..] the particle of every sorted entry s in [b, e) with
/// (x_s - xi).squaredNorm() < r2. The distance is summed in the same order as Eigen's
/// squaredNorm, ((d0 d0 + d1 d1) + d2 d2), two entries at a time with SSE2 where available
/// (IEEE double arithmetic either way, so the same pairs are accepted).
template <int dim, bool identity>
inline std::size_t scan(const std::array<const Real*, dim>& sx, const Index* id, Index b, Index e,
                        const Vec<dim>& xi, Real r2, Index* out, std::size_t k) {
  Index s = b;
#ifdef __SSE2__
  {
    const __m128d r2v = _mm_set1_pd(r2);
    const __m128d x0 = _mm_set1_pd(xi[0]);
    const __m128d x1 = _mm_set1_pd(xi[1]);
    const __m128d x2 = _mm_set1_pd(xi[dim - 1]);
    for (; s + 2 <= e; s += 2) {
      const __m128d d0 = _mm_sub_pd(_mm_loadu_pd(sx[0] + s), x0);
      const __m128d d1 = _mm_sub_pd(_mm_loadu_pd(sx[1] + s), x1);
      __m128d d2 = _mm_add_pd(_mm_mul_pd(d0, d0), _mm_mul_pd(d1, d1));
      if constexpr (dim == 3) {
        const __m128d dz = _mm_sub_pd(_mm_loadu_pd(sx[2] + s), x2);
        d2 = _mm_add_pd(d2, _mm_mul_pd(dz, dz));
      }
      const int mask = _mm_movemask_pd(_mm_cmplt_pd(d2, r2v));
      out[k] = identity ? s : id[s];
      k += static_cast<std::size_t>(mask & 1);
      out[k] = identity ? s + 1 : id[s + 1];
      k += static_cast<std::size_t>(mask >> 1);
    }
  }
#endif
  for (; s < e; ++s) {
    Real d2 = 0;
    if constexpr (dim == 2) {
      const Real d0 = sx[0][s] - xi[0], d1 = sx[1][s] - xi[1];
      d2 = d0 * d0 + d1 * d1;
    } else {
      const Real d0 = sx[0][s] - xi[0], d1 = sx[1][s] - xi[1], dz = sx[2][s] - xi[2];
      d2 = d0 * d0 + d1 * d1 + dz * dz;
    }
    out[k] = identity ? s : id[s];
    k += static_cast<std::size_t>(d2 < r2);
  }
  return k;
}

#ifdef RYUSHI_NEIGHBORS_AVX2
/// For each 4-bit mask of accepted lanes: the byte shuffle that packs those int32 lanes to the
/// front, and how many there are.
struct CompressTable {
  alignas(16) std::uint8_t shuffle[16][16];
  std::uint8_t count[16];
};
constexpr CompressTable make_compress_table() {
  CompressTable t{};
  for (int m = 0; m < 16; ++m) {
    int n = 0;
    for (int lane = 0; lane < 4; ++lane)
      if (m & (1 << lane)) {
        for (int byte = 0; byte < 4; ++byte)
          t.shuffle[m][4 * n + byte] = static_cast<std::uint8_t>(4 * lane + byte);
        ++n;
      }
    for (int p = 4 * n; p < 16; ++p) t.shuffle[m][p] = 0x80;  // zero
    t.count[m] = static_cast<std::uint8_t>(n);
  }
  return t;
}
inline constexpr CompressTable compress_table = make_compress_table();

/// One group of four entries s .. s + 3 with AVX2 (no FMA, so the distances are rounded
/// exactly as in scan()); lanes not in `keep` are dropped. Writes 4 entries at out + k.
template <int dim, bool identity>
__attribute__((target("avx2"), always_inline)) inline std::size_t group_avx2(
    const Real* p0, const Real* p1, const Real* p2, const Index* id, Index s, int keep, __m256d x0,
    __m256d x1, __m256d x2, __m256d r2v, Index* out, std::size_t k) {
  const __m256d d0 = _mm256_sub_pd(_mm256_loadu_pd(p0 + s), x0);
  const __m256d d1 = _mm256_sub_pd(_mm256_loadu_pd(p1 + s), x1);
  __m256d d2 = _mm256_add_pd(_mm256_mul_pd(d0, d0), _mm256_mul_pd(d1, d1));
  if constexpr (dim == 3) {
    const __m256d dz = _mm256_sub_pd(_mm256_loadu_pd(p2 + s), x2);
    d2 = _mm256_add_pd(d2, _mm256_mul_pd(dz, dz));
  }
  const int mask = _mm256_movemask_pd(_mm256_cmp_pd(d2, r2v, _CMP_LT_OQ)) & keep;
  __m128i j = identity ? _mm_add_epi32(_mm_set1_epi32(s), _mm_setr_epi32(0, 1, 2, 3))
                       : _mm_loadu_si128(reinterpret_cast<const __m128i*>(id + s));
  j = _mm_shuffle_epi8(j, _mm_load_si128(reinterpret_cast<const __m128i*>(compress_table.shuffle[mask])));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k), j);
  return k + compress_table.count[mask];
}

/// The accepted entries of [b, e), four at a time; the last group may reach up to 3 entries
/// past e (the sorted arrays are padded) and drops them. Writes up to 4 entries past the
/// accepted ones.
template <int dim, bool identity>
__attribute__((target("avx2"), always_inline)) inline std::size_t range_avx2(
    const Real* p0, const Real* p1, const Real* p2, const Index* id, Index b, Index e, __m256d x0, __m256d x1,
    __m256d x2, __m256d r2v, Index* out, std::size_t k) {
  Index s = b;
  for (; s + 4 <= e; s += 4) k = group_avx2<dim, identity>(p0, p1, p2, id, s, 0xF, x0, x1, x2, r2v, out, k);
  if (s < e) k = group_avx2<dim, identity>(p0, p1, p2, id, s, (1 << (e - s)) - 1, x0, x1, x2, r2v, out, k);
  return k;
}

/// range_avx2 over [b, e) without the entry `self` (the particle itself).
template <int dim, bool identity>
__attribute__((target("avx2"), always_inline)) inline std::size_t scan_avx2(
    const Real* p0, const Real* p1, const Real* p2, const Index* id, Index b, Index e, Index self, __m256d x0,
    __m256d x1, __m256d x2, __m256d r2v, Index* out, std::size_t k) {
  if (self < b || self >= e) return range_avx2<dim, identity>(p0, p1, p2, id, b, e, x0, x1, x2, r2v, out, k);
  k = range_avx2<dim, identity>(p0, p1, p2, id, b, self, x0, x1, x2, r2v, out, k);
  return range_avx2<dim, identity>(p0, p1, p2, id, self + 1, e, x0, x1, x2, r2v, out, k);
}

/// collect() with the AVX2 scan.
template <int dim, bool identity>
__attribute__((target("avx2"))) inline std::size_t collect_avx2(const Cell* cells, int n_cells,
                                                                const Gap2<dim>& gap2, Real prune2,
                                                                const std::array<const Real*, dim>& sx,
                                                                const Index* id, Index self,
                                                                const Vec<dim>& xi, Real r2, Index* out,
                                                                std::size_t k) {
  const Real* p0 = sx[0];
  const Real* p1 = sx[1];
  const Real* p2 = sx[dim - 1];
  const __m256d x0 = _mm256_set1_pd(xi[0]);
  const __m256d x1 = _mm256_set1_pd(xi[1]);
  const __m256d x2 = _mm256_set1_pd(xi[dim - 1]);
  const __m256d r2v = _mm256_set1_pd(r2);
  Index rb = 0, re = 0;
  for (int p = 0; p < n_cells; ++p) {
    if (!near<dim>(cells[p].offset, gap2, prune2)) continue;
    if (cells[p].begin == re) {
      re = cells[p].end;
      continue;
    }
    if (re > rb) k = scan_avx2<dim, identity>(p0, p1, p2, id, rb, re, self, x0, x1, x2, r2v, out, k);
    rb = cells[p].begin;
    re = cells[p].end;
  }
  if (re > rb) k = scan_avx2<dim, identity>(p0, p1, p2, id, rb, re, self, x0, x1, x2, r2v, out, k);
  return k;
}

#endif

/// scan over [b, e) without the sorted entry `self` (the particle itself).
template <int dim, bool identity>
inline std::size_t scan_without(const std::array<const Real*, dim>& sx, const Index* id, Index b, Index e,
                                Index self, const Vec<dim>& xi, Real r2, Index* out, std::size_t k) {
  if (self < b || self >= e) return scan<dim, identity>(sx, id, b, e, xi, r2, out, k);
  k = scan<dim, identity>(sx, id, b, self, xi, r2, out, k);
  return scan<dim, identity>(sx, id, self + 1, e, xi, r2, out, k);
}

/// Append the neighbours of xi from the stencil cells within reach of it (cells adjacent in
/// the sorted arrays merged into one range).
template <int dim, bool identity>
inline std::size_t collect(const Cell* cells, int n_cells, const Gap2<dim>& gap2, Real prune2,
                           const std::array<const Real*, dim>& sx, const Index* id, Index self,
                           const Vec<dim>& xi, Real r2, Index* out, std::size_t k) {
  Index rb = 0, re = 0;
  for (int p = 0; p < n_cells; ++p) {
    if (!near<dim>(cells[p].offset, gap2, prune2)) continue;
    if (cells[p].begin == re) {
      re = cells[p].end;
      continue;
    }
    if (re > rb) k = scan_without<dim, identity>(sx, id, rb, re, self, xi, r2, out, k);
    rb = cells[p].begin;
    re = cells[p].end;
  }
  if (re > rb) k = scan_without<dim, identity>(sx, id, rb, re, self, xi, r2, out, k);
  return k;
}

}  // namespace ryushi::neighbors::detail
