#pragma once
// The cantilever of the static-solid benchmarks: a d^(dim-1) x 4d lattice of spacing 1 (axis 0
// along the beam), plus `clamp` columns at x < 0 (the clamp), in row-major order.
#include <vector>

#include "ryushi/core/types.hpp"

namespace ryushi::bench {

template <int dim>
std::vector<Vec<dim>> cantilever_lattice(int d, int clamp = 3) {
  const int nx = 4 * d;
  std::vector<Vec<dim>> x;
  for (int k = 0; k < (dim == 3 ? d : 1); ++k)
    for (int j = 0; j < d; ++j)
      for (int i = -clamp; i < nx; ++i) {
        Vec<dim> p;
        p[0] = i;
        p[1] = j;
        if constexpr (dim == 3) p[2] = k;
        x.push_back(p);
      }
  return x;
}

}  // namespace ryushi::bench
