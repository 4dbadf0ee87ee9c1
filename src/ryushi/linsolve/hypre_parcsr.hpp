#pragma once
// hypre's ParCSR matrix and vector built directly from ryushi's CSR (one MPI rank), for the
// BoomerAMG backends. Internal, header-only: included by hypre_amg.cpp alone, the one source file
// the build gives hypre's and MPI's include paths (RYUSHI_HAVE_HYPRE; top-level CMakeLists.txt).
//
// hypre's IJ interface copies the rows into its own buffers, sorts them and moves the diagonal
// to the front (its Gauss-Seidel smoothers read a_ii as the first entry of row i); on the MPS
// pressure matrix at 1e5 unknowns that took 50-230 ms per copy on the 2-core VM, on the 2D solid
// at 1e6 particles (1.6e8 non-zeros) 29 s. Here the
// ParCSR "diag" block (the whole matrix on one rank, no "offd" part) is filled in one parallel
// pass: row i = a_ii first, then the other entries in column order. With drop_tolerance > 0 the
// same pass builds the sparsified matrix of linsolve::drop_small_couplings (the same rule:
// a_ij, j != i, with |a_ij| < drop_tolerance * min(m_i, m_j), m_i the largest off-diagonal
// magnitude of row i, is added to a_ii instead; rows without a diagonal kept whole), without
// the intermediate Eigen copy.
#ifdef RYUSHI_HAVE_HYPRE
#define OMPI_SKIP_MPICXX 1  // the C API of MPI only
#define MPICH_SKIP_MPICXX 1
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>
// hypre's internal header (the ParCSR struct): its inline helpers trip C++20's -Wvolatile.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wvolatile"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <_hypre_parcsr_mv.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "ryushi/core/parallel.hpp"
#include "ryushi/linsolve/sparse_matrix.hpp"

namespace ryushi::linsolve::hypre_detail {


static_assert(sizeof(HYPRE_Int) == sizeof(int) && sizeof(HYPRE_BigInt) == sizeof(int) &&
                  sizeof(HYPRE_Real) == sizeof(Real),
              "hypre built with 64-bit indices or another precision: convert the CSR arrays");

/// A new ParCSR matrix (HYPRE_ParCSRMatrixDestroy frees it) holding A, or A with its small
/// couplings dropped into the diagonal when drop_tolerance > 0. A must be square.
inline HYPRE_ParCSRMatrix make_parcsr(const SparseMatrix& A, Real drop_tolerance = 0) {
  const auto n = static_cast<Index>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const Real* value = A.valuePtr();
  const bool drop = drop_tolerance > 0;
  // Per row: position of the diagonal (-1: none) and, when dropping, the largest off-diagonal.
  std::vector<int> diagonal(static_cast<std::size_t>(n), -1);
  std::vector<Real> largest(drop ? static_cast<std::size_t>(n) : 0, 0);
  parallel_for(n, [&](Index i) {
    Real m = 0;
    for (int k = outer[i]; k < outer[i + 1]; ++k) {
      if (inner[k] == i) diagonal[static_cast<std::size_t>(i)] = k;
      else m = std::max(m, std::abs(value[k]));
    }
    if (drop) largest[static_cast<std::size_t>(i)] = m;
  });
  const auto dropped = [&](Index i, int k) {
    const int j = inner[k];
    return drop && j != i && diagonal[static_cast<std::size_t>(i)] >= 0 &&
           std::abs(value[k]) < drop_tolerance * std::min(largest[static_cast<std::size_t>(i)],
                                                          largest[static_cast<std::size_t>(j)]);
  };
  std::vector<int> start(static_cast<std::size_t>(n) + 1, 0);
  if (drop) {
    parallel_for(n, [&](Index i) {
      int count = 0;
      for (int k = outer[i]; k < outer[i + 1]; ++k) count += dropped(i, k) ? 0 : 1;
      start[static_cast<std::size_t>(i) + 1] = count;
    });
    for (Index i = 0; i < n; ++i) start[static_cast<std::size_t>(i) + 1] += start[static_cast<std::size_t>(i)];
  } else {
    std::copy(outer, outer + n + 1, start.begin());
  }
  const int nnz = start.back();

  HYPRE_BigInt range[2] = {0, n};
  hypre_ParCSRMatrix* M = hypre_ParCSRMatrixCreate(MPI_COMM_SELF, n, n, range, range, 0, nnz, 0);
  hypre_ParCSRMatrixInitialize(M);
  hypre_CSRMatrix* d = hypre_ParCSRMatrixDiag(M);
  HYPRE_Int* di = hypre_CSRMatrixI(d);
  HYPRE_Int* dj = hypre_CSRMatrixJ(d);
  HYPRE_Real* dv = hypre_CSRMatrixData(d);
  std::memcpy(di, start.data(), sizeof(int) * (static_cast<std::size_t>(n) + 1));
  // Row i: a_ii (plus what is dropped) first, then the kept off-diagonals in column order.
  parallel_for(n, [&](Index i) {
    const int diag_at = diagonal[static_cast<std::size_t>(i)];
    int out = start[static_cast<std::size_t>(i)];
    Real sum_dropped = 0;
    if (diag_at >= 0) {
      dj[out] = i;
      dv[out++] = value[diag_at];
    }
    for (int k = outer[i]; k < outer[i + 1]; ++k) {
      if (k == diag_at) continue;
      if (dropped(i, k)) {
        sum_dropped += value[k];
        continue;
      }
      dj[out] = inner[k];
      dv[out++] = value[k];
    }
    if (diag_at >= 0) dv[start[static_cast<std::size_t>(i)]] += sum_dropped;
  });
  hypre_ParCSRMatrixSetNumNonzeros(M);
  hypre_MatvecCommPkgCreate(M);
  return reinterpret_cast<HYPRE_ParCSRMatrix>(M);
}

/// A ParCSR matrix that views A's CSR arrays without copying them (for the Krylov method's
/// matrix-vector products, which do not need the diagonal first; not for a smoother). A must
/// stay alive and unchanged while it is used; free it with destroy_parcsr_view.
inline HYPRE_ParCSRMatrix make_parcsr_view(const SparseMatrix& A) {
  const auto n = static_cast<Index>(A.rows());
  HYPRE_BigInt range[2] = {0, n};
  hypre_ParCSRMatrix* M = hypre_ParCSRMatrixCreate(MPI_COMM_SELF, n, n, range, range, 0, 0, 0);
  hypre_CSRMatrixInitialize(hypre_ParCSRMatrixOffd(M));  // empty: row pointers only
  hypre_CSRMatrix* d = hypre_ParCSRMatrixDiag(M);
  hypre_CSRMatrixI(d) = const_cast<int*>(A.outerIndexPtr());
  hypre_CSRMatrixJ(d) = const_cast<int*>(A.innerIndexPtr());
  hypre_CSRMatrixData(d) = const_cast<Real*>(A.valuePtr());
  hypre_CSRMatrixNumNonzeros(d) = static_cast<HYPRE_Int>(A.nonZeros());
  hypre_CSRMatrixOwnsData(d) = 0;
  hypre_ParCSRMatrixSetNumNonzeros(M);
  hypre_MatvecCommPkgCreate(M);
  return reinterpret_cast<HYPRE_ParCSRMatrix>(M);
}

/// Frees a make_parcsr_view matrix (not the arrays it views).
inline void destroy_parcsr_view(HYPRE_ParCSRMatrix view) {
  hypre_CSRMatrix* d = hypre_ParCSRMatrixDiag(reinterpret_cast<hypre_ParCSRMatrix*>(view));
  hypre_CSRMatrixI(d) = nullptr;
  hypre_CSRMatrixJ(d) = nullptr;
  hypre_CSRMatrixData(d) = nullptr;
  hypre_CSRMatrixNumNonzeros(d) = 0;
  HYPRE_ParCSRMatrixDestroy(view);
}

/// A new ParVector of n entries, zero (HYPRE_ParVectorDestroy frees it).
inline HYPRE_ParVector make_par_vector(Index n) {
  HYPRE_BigInt range[2] = {0, n};
  hypre_ParVector* v = hypre_ParVectorCreate(MPI_COMM_SELF, n, range);
  hypre_ParVectorInitialize(v);
  hypre_ParVectorSetConstantValues(v, 0.0);
  return reinterpret_cast<HYPRE_ParVector>(v);
}

inline Real* data_of(HYPRE_ParVector x) {
  return hypre_VectorData(hypre_ParVectorLocalVector(reinterpret_cast<hypre_ParVector*>(x)));
}

/// Copies v into / out of the ParVector (same size).
inline void copy_to(const Vector& v, HYPRE_ParVector x) {
  std::memcpy(data_of(x), v.data(), sizeof(Real) * static_cast<std::size_t>(v.size()));
}

inline void copy_from(HYPRE_ParVector x, Vector& v) {
  std::memcpy(v.data(), data_of(x), sizeof(Real) * static_cast<std::size_t>(v.size()));
}

/// Rows of a ParCSR matrix.
inline Index parcsr_rows(HYPRE_ParCSRMatrix A) {
  return static_cast<Index>(hypre_ParCSRMatrixGlobalNumRows(reinterpret_cast<hypre_ParCSRMatrix*>(A)));
}

}  // namespace ryushi::linsolve::hypre_detail
#endif
