#pragma once
// The neighbourhood of one solid particle as the local fits see it: its bond vectors
// dx_j = x_j - x_i and MPS weights w_j = w(|dx_j|, re_ij) (kernels/pair_radius.hpp), in
// bond-list order, with w_j = 0 for the bonds `usable(j, b)` rejects (broken bonds, partners
// outside the system). Shared by the system assembly and the stress recovery.
#include <algorithm>
#include <limits>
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

/// The wider neighbourhood of a truncated particle for a cubic fit that its own bonds do not
/// determine: at re = 3 l0 a face particle's bonds lie on three lattice lines, on which
/// y (y - l0) (y - 2 l0) vanishes, so the cubic term normal to the face is undetermined. Takes
/// the particle's bonds and its partners' bonds (usable ones, i excluded, each particle once)
/// closer than radius = re_i + its shortest bond, in increasing particle order, with weights
/// w(|dx|, radius) (the MPS weight of that radius). Fills partners, dxs and ws (cleared first);
/// returns the radius.
template <int dim, class RadiusOf, class Usable>
Real extended_neighbourhood(Index i, std::span<const Vec<dim>> x, const neighbors::BondList<dim>& bonds,
                            RadiusOf&& radius_of, Usable&& usable, std::vector<Index>& partners,
                            std::vector<Vec<dim>>& dxs, std::vector<Real>& ws) {
  const auto ii = static_cast<std::size_t>(i);
  Real shortest = std::numeric_limits<Real>::max();
  partners.clear();
  bonds.for_each_bond(i, [&](Index j, Index b) {
    if (!usable(j, b)) return;
    shortest = std::min(shortest, (x[static_cast<std::size_t>(j)] - x[ii]).norm());
    partners.push_back(j);
    bonds.for_each_bond(j, [&](Index k, Index c) {
      if (k != i && usable(k, c)) partners.push_back(k);
    });
  });
  std::sort(partners.begin(), partners.end());
  partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
  const Real radius = radius_of(i) + shortest;
  std::size_t kept = 0;
  dxs.clear();
  ws.clear();
  for (const Index k : partners) {
    const Vec<dim> dx = x[static_cast<std::size_t>(k)] - x[ii];
    const Real w = kernels::pair_weight(dx.norm(), radius, radius);
    if (!(w > 0)) continue;
    partners[kept++] = k;
    dxs.push_back(dx);
    ws.push_back(w);
  }
  partners.resize(kept);
  return radius;
}

}  // namespace ryushi::structure
