#pragma once
// Building the row-major SparseMatrix (CSR) directly, one block of rows at a time, in parallel,
// instead of collecting triplets and calling setFromTriplets (which sorts all nnz entries
// through a column-major transpose on one thread: the bottleneck of a 10^6-particle assembly).
//
//   // particle k owns rows k*4 .. k*4+3; fill emits (local row, column, value), duplicates summed
//   SparseMatrix A = linsolve::assemble_row_blocks(blocks, 4, n_cols,
//       [&](Index k, linsolve::RowBlockSink& sink) { sink.add(0, col, value); ... });
//
// Each chunk of blocks (one per thread) writes its rows into its own buffers, sorted by column
// with duplicates summed (exact zeros are kept: the pattern does not depend on values); the
// chunks are then copied into place in order, so the matrix is the same for any thread count.
// fill must not throw (it runs inside a parallel loop): record the problem and throw after.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "ryushi/core/parallel.hpp"
#include "ryushi/core/types.hpp"
#include "ryushi/linsolve/sparse_matrix.hpp"

namespace ryushi::linsolve {

/// Rows of consecutive blocks built by one thread: per row its length, then columns and values.
struct ChunkRows {
  std::vector<int> length;
  std::vector<int> column;
  std::vector<Real> value;
};

/// Stitch per-chunk rows (chunk c holds the rows after those of chunks 0..c-1) into a
/// compressed row-major matrix of the given size. Copies in parallel.
inline SparseMatrix merge_chunk_rows(Eigen::Index rows, Eigen::Index cols, const std::vector<ChunkRows>& chunks) {
  SparseMatrix A(rows, cols);
  std::vector<std::int64_t> row_start(chunks.size() + 1, 0), nnz_start(chunks.size() + 1, 0);
  for (std::size_t c = 0; c < chunks.size(); ++c) {
    row_start[c + 1] = row_start[c] + static_cast<std::int64_t>(chunks[c].length.size());
    nnz_start[c + 1] = nnz_start[c] + static_cast<std::int64_t>(chunks[c].column.size());
  }
  A.resizeNonZeros(static_cast<Eigen::Index>(nnz_start.back()));
  int* outer = A.outerIndexPtr();
  int* inner = A.innerIndexPtr();
  Real* val = A.valuePtr();
  outer[0] = 0;
  parallel_for(static_cast<Index>(chunks.size()), [&](Index ci) {
    const auto c = static_cast<std::size_t>(ci);
    std::int64_t offset = nnz_start[c];
    for (std::size_t r = 0; r < chunks[c].length.size(); ++r) {
      offset += chunks[c].length[r];
      outer[row_start[c] + static_cast<std::int64_t>(r) + 1] = static_cast<int>(offset);
    }
    std::copy(chunks[c].column.begin(), chunks[c].column.end(), inner + nnz_start[c]);
    std::copy(chunks[c].value.begin(), chunks[c].value.end(), val + nnz_start[c]);
  });
  return A;
}

/// Receives the entries of one block of rows.
class RowBlockSink {
 public:
  /// a_(row0 + local_row, col) += value; local_row in [0, rows_per_block).
  void add(int local_row, int col, Real value) { entries_.push_back({local_row, col, value}); }

 private:
  struct Entry {
    int row, col;
    Real value;
  };
  template <class Fill>
  friend SparseMatrix assemble_row_blocks(Index blocks, int rows_per_block, Eigen::Index cols, Fill&& fill);
  std::vector<Entry> entries_;
};

/// The matrix of blocks * rows_per_block rows and `cols` columns whose block k (rows
/// k*rows_per_block ...) fill(k, sink) emits. Entries outside [0, rows_per_block) x [0, cols)
/// are ignored by contract: the caller must not emit them (checked only in debug builds).
template <class Fill>
SparseMatrix assemble_row_blocks(Index blocks, int rows_per_block, Eigen::Index cols, Fill&& fill) {
  std::vector<ChunkRows> chunks(static_cast<std::size_t>(std::max(1, num_threads())));
  const int used = parallel_chunks(blocks, [&](Index begin, Index end, int c) {
    ChunkRows& out = chunks[static_cast<std::size_t>(c)];
    RowBlockSink sink;
    out.length.reserve(static_cast<std::size_t>(end - begin) * static_cast<std::size_t>(rows_per_block));
    for (Index k = begin; k < end; ++k) {
      sink.entries_.clear();
      fill(k, sink);
      auto& e = sink.entries_;
      std::sort(e.begin(), e.end(), [](const auto& a, const auto& b) {
        return a.row != b.row ? a.row < b.row : a.col < b.col;
      });
      std::size_t p = 0;
      for (int r = 0; r < rows_per_block; ++r) {
        int len = 0;
        while (p < e.size() && e[p].row < r) ++p;  // (negative rows: contract violation, skipped)
        while (p < e.size() && e[p].row == r) {
          const int col = e[p].col;
          Real sum = 0;
          for (; p < e.size() && e[p].row == r && e[p].col == col; ++p) sum += e[p].value;
          if (col < 0 || col >= cols) continue;
          out.column.push_back(col);
          out.value.push_back(sum);
          ++len;
        }
        out.length.push_back(len);
      }
      // Room for the chunk's rows at twice the first block's count: growing the buffers by
      // copies cost a third of a 3D assembly (pages reserved and never touched cost nothing).
      if (k == begin) {
        const std::size_t room = 2 * out.column.size() * static_cast<std::size_t>(end - begin);
        out.column.reserve(room);
        out.value.reserve(room);
      }
    }
  });
  chunks.resize(static_cast<std::size_t>(used));
  return merge_chunk_rows(static_cast<Eigen::Index>(blocks) * rows_per_block, cols, chunks);
}

}  // namespace ryushi::linsolve
