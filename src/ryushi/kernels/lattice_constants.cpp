#include "ryushi/kernels/lattice_constants.hpp"

#include <fmt/format.h>

#include <cmath>

#include "ryushi/core/error.hpp"
#include "ryushi/kernels/weight.hpp"

namespace ryushi::kernels {

template <int dim>
requires SpaceDimension<dim> LatticeConstants lattice_constants(Real re_over_l0, Real l0) {
  if (!(re_over_l0 > 1))
    throw InputError(fmt::format(
        "kernels::lattice_constants: re/l0 = {} leaves no neighbours on the lattice (needs > 1)",
        re_over_l0));
  if (!(l0 > 0))
    throw InputError(fmt::format("kernels::lattice_constants: spacing l0 = {} must be > 0", l0));

  // Sum in lattice units (offsets k in Z^dim, r = |k| l0): w is scale invariant, so n0 and the
  // neighbour set do not depend on l0 and lambda0 = l0^2 * (sum |k|^2 w / sum w).
  const int m = static_cast<int>(std::ceil(re_over_l0));
  const Real re2 = re_over_l0 * re_over_l0;
  Real sum_w = 0, sum_r2w = 0;
  int count = 0;
  const int kz_max = dim == 3 ? m : 0;
  for (int kz = -kz_max; kz <= kz_max; ++kz)
    for (int ky = -m; ky <= m; ++ky)
      for (int kx = -m; kx <= m; ++kx) {
        const Real r2 = Real(kx * kx + ky * ky + kz * kz);
        if (r2 == 0 || !(r2 < re2)) continue;
        const Real w = weight(std::sqrt(r2), re_over_l0);
        sum_w += w;
        sum_r2w += r2 * w;
        ++count;
      }
  return {sum_w, l0 * l0 * sum_r2w / sum_w, count};
}

template LatticeConstants lattice_constants<2>(Real, Real);
template LatticeConstants lattice_constants<3>(Real, Real);

}  // namespace ryushi::kernels
