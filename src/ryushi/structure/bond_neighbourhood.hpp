#pragma once
// The neighbourhood of one solid particle as the local fits see it: its bond vectors
// dx_j = x_j - x_i and MPS weights w_j = w(|dx_j|, re_ij) (kernels/pair_radius.hpp), in
// bond-list order, with w_j = 0 for the bonds `usable(j, b)` rejects (broken bonds, partners
// outside the system). Shared by the system assembly and the stress recovery.
#include <span>
#include <vector>

#include "ryushi/core/types.hpp"
#include "ryushi/kernels/pair_radius.hpp"
#include "ryushi/neighbors/bond_list.hpp"

namespace ryushi::structure {

/// Fills dxs and ws (cleared first). radius_of(Index k) is particle k's re; usable(j, b) says whether
/// bond b to particle j counts.
template <int dim, class RadiusOf, class Usable>
void bond_neighbourhood(Index i, std::span<const Vec<dim>> x, const neighbors::BondList<dim>& bonds,
                        RadiusOf&& radius_of, Usable&& usable, std::vector<Vec<dim>>& dxs, std::vector<Real>& ws) {
  dxs.clear();
  ws.clear();
  const auto ii = static_cast<std::size_t>(i);
  bonds.for_each_bond(i, [&](Index j, Index b) {
    const auto jj = static_cast<std::size_t>(j);
    const Vec<dim> dx = x[jj] - x[ii];
    dxs.push_back(dx);
    ws.push_back(usable(j, b) ? kernels::pair_weight(dx.norm(), radius_of(i), radius_of(j)) : Real{0});
  });
}

}  // namespace ryushi::structure
