#pragma once
// The loop over the neighbours of one particle that every MPS operator shares, and the size
// checks every whole-array pass makes.
//
// for_each_weighted_neighbor(i, x, neighbours, re, f) calls f(j, dx, r2, w) for each neighbour
// j of i with w = w(r_ij) > 0 (equation (7)), dx = x_j - x_i and r2 = |dx|^2. Pairs with w = 0
// (at or beyond re, or coincident particles) contribute nothing to any operator: skipped.
// Only the radius is passed, so a later per-particle re (non-uniform spacing) fits in.
#include <fmt/format.h>

#include <cmath>
#include <span>
#include <string_view>
#include <type_traits>

#include "ryushi/core/error.hpp"
#include "ryushi/core/types.hpp"
#include "ryushi/kernels/weight.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"

namespace ryushi::operators {

namespace detail {
/// Zero of a field value type: Real or an Eigen vector.
template <class T>
T zero() {
  if constexpr (std::is_arithmetic_v<T>)
    return T{0};
  else
    return T::Zero();
}

/// d/n_i, the normalisation of the pair models (10); 0 for a particle without neighbours.
template <int dim>
Real own_density_factor(Real n_i) {
  return n_i > 0 ? Real(dim) / n_i : Real{0};
}
}  // namespace detail

template <int dim, class F>
inline void for_each_weighted_neighbor(Index i, std::span<const Vec<dim>> x,
                                       std::span<const Index> neighbours, Real re, F&& f) {
  const Vec<dim> xi = x[static_cast<std::size_t>(i)];
  for (const Index j : neighbours) {
    const Vec<dim> dx = x[static_cast<std::size_t>(j)] - xi;
    const Real r2 = dx.squaredNorm();
    const Real w = kernels::weight(std::sqrt(r2), re);
    if (w > 0) f(j, dx, r2, w);
  }
}

/// Checks that a pass over the nl.size() local particles can read `fields` values (one per
/// particle of x, local and halo) and write `outputs` values. Throws DomainError naming the pass.
inline void check_pass_sizes(std::string_view pass, std::size_t positions,
                             const neighbors::NeighborList& nl, std::size_t fields,
                             std::size_t outputs) {
  const auto local = static_cast<std::size_t>(nl.size());
  if (positions < local || fields < positions || outputs < local)
    throw DomainError(fmt::format(
        "operators::{}: sizes do not fit: {} neighbour-list particles, {} positions, {} field "
        "values, {} outputs (need positions >= particles, field >= positions, outputs >= "
        "particles)",
        pass, local, positions, fields, outputs));
}

}  // namespace ryushi::operators
