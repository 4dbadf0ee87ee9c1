// assemble_row_blocks (row_assembly.hpp) against setFromTriplets: the same matrix (duplicates
// summed, columns sorted, compressed) for any thread count, with empty rows and blocks.
#include <gtest/gtest.h>

#include <vector>

#include "ryushi/core/parallel.hpp"
#include "ryushi/linsolve/row_assembly.hpp"

namespace ryushi::linsolve {
namespace {

struct Emitted {
  int row, col;
  Real value;
};

/// Deterministic pseudo-random entries of block k: rows k*3 .. k*3+2, some repeated.
std::vector<Emitted> entries_of(Index k, int cols) {
  std::vector<Emitted> e;
  if (k % 7 == 3) return e;  // an empty block
  const unsigned count = 5 + static_cast<unsigned>(k * 2654435761u) % 20;
  for (unsigned m = 0; m < count; ++m) {
    const unsigned h = (static_cast<unsigned>(k) * 40503u + m * 2246822519u) ^ (m << 7);
    const int local_row = static_cast<int>(h % 3 == 2 && k % 2 ? 0 : h % 3);  // row 2 often empty
    const int col = static_cast<int>((h / 3) % static_cast<unsigned>(cols));
    e.push_back({local_row, col, 0.25 * static_cast<Real>(m % 9) - 1.0});
    if (m % 4 == 0) e.push_back({local_row, col, 0.5});  // a duplicate
  }
  return e;
}

TEST(RowAssembly, EqualsSetFromTripletsForAnyThreadCount) {
  const Index blocks = 1000;
  const int cols = 500;
  std::vector<Eigen::Triplet<Real>> t;
  for (Index k = 0; k < blocks; ++k)
    for (const auto& e : entries_of(k, cols)) t.emplace_back(3 * k + e.row, e.col, e.value);
  SparseMatrix ref(3 * blocks, cols);
  ref.setFromTriplets(t.begin(), t.end());
  const int threads = num_threads();
  for (const int n : {1, 2, 5}) {
    set_num_threads(n);
    const SparseMatrix A = assemble_row_blocks(blocks, 3, cols, [&](Index k, RowBlockSink& sink) {
      for (const auto& e : entries_of(k, cols)) sink.add(e.row, e.col, e.value);
    });
    ASSERT_TRUE(A.isCompressed());
    ASSERT_EQ(A.rows(), ref.rows());
    ASSERT_EQ(A.cols(), ref.cols());
    ASSERT_EQ(A.nonZeros(), ref.nonZeros()) << n << " threads";
    for (Eigen::Index i = 0; i <= A.rows(); ++i) ASSERT_EQ(A.outerIndexPtr()[i], ref.outerIndexPtr()[i]);
    for (Eigen::Index p = 0; p < A.nonZeros(); ++p) {
      ASSERT_EQ(A.innerIndexPtr()[p], ref.innerIndexPtr()[p]);
      ASSERT_EQ(A.valuePtr()[p], ref.valuePtr()[p]);  // the same sums in the same order
    }
  }
  set_num_threads(threads);
}

TEST(RowAssembly, EmptyMatrix) {
  const SparseMatrix A = assemble_row_blocks(0, 4, 0, [](Index, RowBlockSink&) {});
  EXPECT_EQ(A.rows(), 0);
  EXPECT_EQ(A.nonZeros(), 0);
}

}  // namespace
}  // namespace ryushi::linsolve
