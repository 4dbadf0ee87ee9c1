#include "ryushi/kernels/lattice_constants.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "ryushi/core/error.hpp"
#include "ryushi/kernels/weight.hpp"

namespace ryushi::kernels {

std::string_view to_string(Packing packing) {
  return packing == Packing::hexagonal ? "hexagonal" : "square";
}

template <int dim>
requires SpaceDimension<dim> PackingLattice<dim> packing_lattice(Packing packing, Real l0) {
  if (!(l0 > 0)) throw InputError(fmt::format("kernels::packing_lattice: spacing l0 = {} must be > 0", l0));
  if (packing == Packing::square) return {Vec<dim>::Constant(l0), false};
  if constexpr (dim == 2) {
    const Real a = l0 * std::sqrt(2 / std::sqrt(Real(3)));
    return {Vec<2>(a / 2, a * std::sqrt(Real(3)) / 2), true};
  } else {
    return {Vec<3>::Constant(std::cbrt(Real(4)) * l0 / 2), true};
  }
}

template <int dim>
requires SpaceDimension<dim> LatticeConstants lattice_constants(Real re_over_l0, Real l0, Packing packing) {
  if (!(re_over_l0 > 1))
    throw InputError(fmt::format(
        "kernels::lattice_constants: re/l0 = {} leaves no neighbours on the lattice (needs > 1)",
        re_over_l0));
  if (!(re_over_l0 <= max_radius_over_l0))
    throw InputError(fmt::format("kernels::lattice_constants: re/l0 = {} exceeds {}", re_over_l0, max_radius_over_l0));
  if (!(l0 > 0))
    throw InputError(fmt::format("kernels::lattice_constants: spacing l0 = {} must be > 0", l0));

  // Sum in units of l0 (offsets s k, r = |s k|): w is scale invariant, so n0 and the neighbour
  // set do not depend on l0 and lambda0 = l0^2 * (sum r^2 w / sum w).
  const PackingLattice<dim> lattice = packing_lattice<dim>(packing, 1);
  std::array<int, 3> m{0, 0, 0};
  for (int a = 0; a < dim; ++a) m[static_cast<std::size_t>(a)] = static_cast<int>(std::ceil(re_over_l0 / lattice.step[a]));
  const Real re2 = re_over_l0 * re_over_l0;
  Real sum_w = 0, sum_r2w = 0;
  int count = 0;
  for (int kz = -m[2]; kz <= m[2]; ++kz)
    for (int ky = -m[1]; ky <= m[1]; ++ky)
      for (int kx = -m[0]; kx <= m[0]; ++kx) {
        if (lattice.even_sum && (kx + ky + kz) % 2 != 0) continue;
        Vec<dim> r;
        r[0] = kx * lattice.step[0];
        r[1] = ky * lattice.step[1];
        if constexpr (dim == 3) r[2] = kz * lattice.step[2];
        const Real r2 = r.squaredNorm();
        if (r2 == 0 || !(r2 < re2)) continue;
        const Real w = weight(std::sqrt(r2), re_over_l0);
        sum_w += w;
        sum_r2w += r2 * w;
        ++count;
      }
  if (count == 0)
    throw InputError(fmt::format("kernels::lattice_constants: re/l0 = {} leaves no neighbours on the {} lattice",
                                 re_over_l0, to_string(packing)));
  return {sum_w, l0 * l0 * sum_r2w / sum_w, count};
}

template PackingLattice<2> packing_lattice<2>(Packing, Real);
template PackingLattice<3> packing_lattice<3>(Packing, Real);
template LatticeConstants lattice_constants<2>(Real, Real, Packing);
template LatticeConstants lattice_constants<3>(Real, Real, Packing);

}  // namespace ryushi::kernels
