#pragma once
// The integer lattice (l0 = 1) points of a box, for the static-solid tests.
#include <vector>

#include "ryushi/core/types.hpp"

namespace ryushi::structure::test {

/// The points with lo <= x_a <= hi in every coordinate a, x fastest, then y (then z).
template <int dim>
std::vector<Vec<dim>> lattice_box(int lo, int hi) {
  std::vector<Vec<dim>> x;
  for (int k = (dim == 3 ? lo : 0); k <= (dim == 3 ? hi : 0); ++k)
    for (int j = lo; j <= hi; ++j)
      for (int i = lo; i <= hi; ++i) {
        Vec<dim> p;
        p[0] = i;
        p[1] = j;
        if constexpr (dim == 3) p[2] = k;
        x.push_back(p);
      }
  return x;
}

}  // namespace ryushi::structure::test
