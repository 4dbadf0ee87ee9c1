#include "ryushi/structure/solid_elimination.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"
#include "ryushi/linsolve/row_assembly.hpp"

namespace ryushi::structure {

namespace {

constexpr std::int64_t no_problem = -1;

/// Column of the (R, D) unknown `full` (c >= dim in its block) in G's row numbering.
template <int dim>
int rd_index(int full) {
  using B = SolidBlock<dim>;
  return full / B::size * (B::size - dim) + (full % B::size - dim);
}

template <int dim>
int u_index(int full) {
  using B = SolidBlock<dim>;
  return full / B::size * dim + full % B::size;
}

/// add(column, value) for each term of K's row (A's momentum row `row`, u-R-D numbering):
/// A_uu's entries, and A_uRD's times the rows of G (a column may come more than once).
template <int dim, class Add>
void for_each_k_term(const SparseMatrix& A, const SparseMatrix& G, int row, Add&& add) {
  using B = SolidBlock<dim>;
  for (SparseMatrix::InnerIterator it(A, row); it; ++it) {
    const int col = static_cast<int>(it.col());
    if (col % B::size < dim) {
      add(u_index<dim>(col), it.value());
    } else {
      for (SparseMatrix::InnerIterator jt(G, rd_index<dim>(col)); jt; ++jt)
        add(static_cast<int>(jt.col()), it.value() * jt.value());
    }
  }
}

}  // namespace

template <int dim>
EliminatedSolidSystem eliminate_rotation_divergence(const SolidSystem& sys, bool form_matrix) {
  using B = SolidBlock<dim>;
  constexpr int nrd = B::size - dim;
  const SparseMatrix& A = sys.matrix;
  if (A.rows() != A.cols() || A.rows() % B::size != 0 || sys.rhs.size() != A.rows())
    throw SolverError(fmt::format("static solid: eliminating R and D needs a square system of {} unknowns per "
                                  "particle and a matching right-hand side; got {} x {}, rhs {}",
                                  B::size, A.rows(), A.cols(), sys.rhs.size()));
  const auto blocks = static_cast<Index>(A.rows() / B::size);
  const Eigen::Index nu = static_cast<Eigen::Index>(blocks) * dim;
  EliminatedSolidSystem out;

  // G and g from the R and D rows: (R, D)_row = (rhs - sum_u a u) / diag. A row that breaks the
  // form is recorded per particle (no throw inside the parallel loop) and reported after.
  std::vector<std::int64_t> bad_row(static_cast<std::size_t>(blocks), no_problem);
  out.recovery_offset.resize(static_cast<Eigen::Index>(blocks) * nrd);
  out.recovery = linsolve::assemble_row_blocks(blocks, nrd, nu, [&](Index k, linsolve::RowBlockSink& sink) {
    for (int c = 0; c < nrd; ++c) {
      const int row = k * B::size + dim + c;
      Real diag = 0;
      bool other = false;
      for (SparseMatrix::InnerIterator it(A, row); it; ++it) {
        const int col = static_cast<int>(it.col());
        if (col == row) diag = it.value();
        else if (col % B::size >= dim) other = other || it.value() != 0;
      }
      if (other || diag == 0 || !std::isfinite(diag)) {
        if (bad_row[static_cast<std::size_t>(k)] == no_problem) bad_row[static_cast<std::size_t>(k)] = row;
        continue;
      }
      for (SparseMatrix::InnerIterator it(A, row); it; ++it) {
        const int col = static_cast<int>(it.col());
        if (col % B::size < dim) sink.add(c, u_index<dim>(col), -it.value() / diag);
      }
      out.recovery_offset[static_cast<Eigen::Index>(k) * nrd + c] = sys.rhs[row] / diag;
    }
  });
  for (Index k = 0; k < blocks; ++k)
    if (const auto row = bad_row[static_cast<std::size_t>(k)]; row != no_problem) {
      const bool rotation = row % B::size < B::divergence;
      const Index particle = sys.particle_of.size() == static_cast<std::size_t>(blocks)
                                 ? sys.particle_of[static_cast<std::size_t>(k)] : k;
      throw SolverError(fmt::format(
          "static solid: cannot eliminate R and D: the {} row {} (solid particle {}) is not of the form "
          "'{} - sum_j c_ij . u_j = g' (its own diagonal is missing or zero, or it has a non-zero on another "
          "R or D column)", rotation ? "rotation" : "divergence", row, particle, rotation ? "R_i" : "D_i"));
    }

  // b_u - A_uR g_R - A_uD g_D.
  out.rhs.resize(nu);
  parallel_for(blocks, [&](Index k) {
    for (int a = 0; a < dim; ++a) {
      const int row = k * B::size + a;
      Real b = sys.rhs[row];
      for (SparseMatrix::InnerIterator it(A, row); it; ++it)
        if (it.col() % B::size >= dim) b -= it.value() * out.recovery_offset[rd_index<dim>(static_cast<int>(it.col()))];
      out.rhs[static_cast<Eigen::Index>(k) * dim + a] = b;
    }
  });
  if (!form_matrix) return out;

  // K = A_uu + A_uRD G, straight into K's CSR arrays in two passes over its rows: the pattern
  // (each row's length), then the values (columns sorted, explicit zeros kept). A row of K
  // gathers about 26 rows of G in 2D; a dense accumulator per thread sums them. (No per-thread
  // buffers merged after: at 1e6 particles K has 1.6e8 entries, and a copy of them into freshly
  // faulted pages cost more than the whole product.)
  auto for_each_term = [&](int row, auto&& add) { for_each_k_term<dim>(A, out.recovery, row, add); };
  std::vector<int> row_start(static_cast<std::size_t>(nu) + 1, 0);
  parallel_chunks(blocks, [&](Index begin, Index end, int) {
    std::vector<std::int64_t> mark(static_cast<std::size_t>(nu), -1);
    for (Index k = begin; k < end; ++k)
      for (int a = 0; a < dim; ++a) {
        const std::int64_t tag = static_cast<std::int64_t>(k) * dim + a;
        int length = 0;
        for_each_term(k * B::size + a, [&](int col, Real) {
          if (mark[static_cast<std::size_t>(col)] != tag) {
            mark[static_cast<std::size_t>(col)] = tag;
            ++length;
          }
        });
        row_start[static_cast<std::size_t>(tag) + 1] = length;
      }
  });
  for (std::size_t r = 0; r < static_cast<std::size_t>(nu); ++r) {
    if (row_start[r + 1] > std::numeric_limits<int>::max() - row_start[r])
      throw SolverError(fmt::format("static solid: the displacement-only system has more than {} non-zeros, "
                                    "beyond 32-bit indices; solve without eliminating R and D or with fewer particles",
                                    std::numeric_limits<int>::max()));
    row_start[r + 1] += row_start[r];
  }
  out.matrix.resize(nu, nu);
  out.matrix.resizeNonZeros(row_start.back());
  std::copy(row_start.begin(), row_start.end(), out.matrix.outerIndexPtr());
  int* inner = out.matrix.innerIndexPtr();
  Real* value = out.matrix.valuePtr();
  parallel_chunks(blocks, [&](Index begin, Index end, int) {
    std::vector<Real> acc(static_cast<std::size_t>(nu), 0);
    std::vector<std::int64_t> mark(static_cast<std::size_t>(nu), -1);
    std::vector<int> touched;
    for (Index k = begin; k < end; ++k)
      for (int a = 0; a < dim; ++a) {
        const int row = k * B::size + a;
        const std::int64_t tag = static_cast<std::int64_t>(k) * dim + a;
        touched.clear();
        for_each_term(row, [&](int col, Real v) {
          const auto cc = static_cast<std::size_t>(col);
          if (mark[cc] != tag) {
            mark[cc] = tag;
            acc[cc] = 0;
            touched.push_back(col);
          }
          acc[cc] += v;
        });
        std::sort(touched.begin(), touched.end());
        int p = row_start[static_cast<std::size_t>(tag)];
        for (const int col : touched) {
          inner[p] = col;
          value[p++] = acc[static_cast<std::size_t>(col)];
        }
      }
  });
  return out;
}

template <int dim>
DenseVector recover_full_solution(const EliminatedSolidSystem& e, const DenseVector& u) {
  using B = SolidBlock<dim>;
  constexpr int nrd = B::size - dim;
  if (u.size() != e.rhs.size())
    throw SolverError(fmt::format("static solid: back-substitution of R and D got {} displacements, the "
                                  "eliminated system has {}", u.size(), e.rhs.size()));
  const auto blocks = static_cast<Index>(u.size() / dim);
  DenseVector v(static_cast<Eigen::Index>(blocks) * B::size);
  parallel_for(blocks, [&](Index k) {
    const Eigen::Index o = static_cast<Eigen::Index>(k) * B::size;
    for (int a = 0; a < dim; ++a) v[o + a] = u[static_cast<Eigen::Index>(k) * dim + a];
    for (int c = 0; c < nrd; ++c) {
      const int g = k * nrd + c;
      Real s = e.recovery_offset[g];
      for (SparseMatrix::InnerIterator it(e.recovery, g); it; ++it) s += it.value() * u[it.col()];
      v[o + dim + c] = s;
    }
  });
  return v;
}

template <int dim>
DenseVector apply_eliminated(const SolidSystem& sys, const EliminatedSolidSystem& e, const DenseVector& u) {
  using B = SolidBlock<dim>;
  const SparseMatrix& A = sys.matrix;
  const auto blocks = static_cast<Index>(u.size() / dim);
  if (u.size() != e.rhs.size() || A.rows() != static_cast<Eigen::Index>(blocks) * B::size)
    throw SolverError(fmt::format("static solid: the displacement-only operator got {} displacements for {} "
                                  "u-R-D unknowns", u.size(), A.rows()));
  // (R, D) = G u (no offset: the operator is linear), then the momentum rows of A on (u, R, D).
  DenseVector rd(e.recovery.rows());
  parallel_for(static_cast<Index>(e.recovery.rows()), [&](Index g) {
    Real s = 0;
    for (SparseMatrix::InnerIterator it(e.recovery, g); it; ++it) s += it.value() * u[it.col()];
    rd[g] = s;
  });
  DenseVector out(u.size());
  parallel_for(blocks, [&](Index k) {
    for (int a = 0; a < dim; ++a) {
      Real s = 0;
      for (SparseMatrix::InnerIterator it(A, k * B::size + a); it; ++it) {
        const int col = static_cast<int>(it.col());
        s += it.value() * (col % B::size < dim ? u[u_index<dim>(col)] : rd[rd_index<dim>(col)]);
      }
      out[static_cast<Eigen::Index>(k) * dim + a] = s;
    }
  });
  return out;
}

template <int dim>
SparseMatrix eliminated_block(const SolidSystem& sys, const EliminatedSolidSystem& e, std::span<const Index> on) {
  using B = SolidBlock<dim>;
  const auto blocks = static_cast<std::size_t>(e.rhs.size() / dim);
  std::vector<int> local(blocks, -1);
  for (std::size_t q = 0; q < on.size(); ++q) local[static_cast<std::size_t>(on[q])] = static_cast<int>(q);
  const auto m = static_cast<Index>(on.size());
  return linsolve::assemble_row_blocks(m, dim, static_cast<Eigen::Index>(m) * dim, [&](Index q, linsolve::RowBlockSink& sink) {
    for (int a = 0; a < dim; ++a)
      for_each_k_term<dim>(sys.matrix, e.recovery, on[static_cast<std::size_t>(q)] * B::size + a, [&](int col, Real v) {
        if (const int l = local[static_cast<std::size_t>(col / dim)]; l >= 0) sink.add(a, l * dim + col % dim, v);
      });
  });
}

template EliminatedSolidSystem eliminate_rotation_divergence<2>(const SolidSystem&, bool);
template EliminatedSolidSystem eliminate_rotation_divergence<3>(const SolidSystem&, bool);
template DenseVector apply_eliminated<2>(const SolidSystem&, const EliminatedSolidSystem&, const DenseVector&);
template DenseVector apply_eliminated<3>(const SolidSystem&, const EliminatedSolidSystem&, const DenseVector&);
template SparseMatrix eliminated_block<2>(const SolidSystem&, const EliminatedSolidSystem&, std::span<const Index>);
template SparseMatrix eliminated_block<3>(const SolidSystem&, const EliminatedSolidSystem&, std::span<const Index>);
template DenseVector recover_full_solution<2>(const EliminatedSolidSystem&, const DenseVector&);
template DenseVector recover_full_solution<3>(const EliminatedSolidSystem&, const DenseVector&);

}  // namespace ryushi::structure
