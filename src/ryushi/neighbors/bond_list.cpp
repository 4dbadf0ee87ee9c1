#include "ryushi/neighbors/bond_list.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <string>

#include "ryushi/core/error.hpp"
#include "ryushi/neighbors/neighbor_search.hpp"
#include "ryushi/neighbors/spatial_order.hpp"

namespace ryushi::neighbors {

template <int dim>
BondList<dim>::BondList() : offsets_(1, 0) {
  add<bond_field::ReferenceLength>();
  add<bond_field::Broken>();
}

template <int dim>
BondList<dim>::BondList(Index particles, std::vector<Pair> pairs, std::span<const Vec<dim>> x) {
  if (particles < 0 || static_cast<std::size_t>(particles) > x.size())
    throw DomainError(fmt::format("bond list: {} particles but {} reference positions", particles, x.size()));
  for (auto& p : pairs) {
    if (p[0] > p[1]) std::swap(p[0], p[1]);
    if (p[0] < 0 || p[1] >= particles || p[0] == p[1])
      throw DomainError(fmt::format("bond list: bond ({}, {}) is not a pair of distinct particles in [0, {})",
                                    p[0], p[1], particles));
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  ends_ = std::move(pairs);
  build_rows(particles);
  auto& length = add<bond_field::ReferenceLength>();
  add<bond_field::Broken>();
  for (std::size_t b = 0; b < ends_.size(); ++b)
    length[b] = (x[static_cast<std::size_t>(ends_[b][1])] - x[static_cast<std::size_t>(ends_[b][0])]).norm();
}

template <int dim>
BondList<dim> BondList<dim>::from_positions(std::span<const Vec<dim>> x, Real radius) {
  DomainBox<dim> box;
  if (!x.empty()) {
    box.min = box.max = x[0];
    for (const auto& p : x) {
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
  }
  NeighborSearch<dim> search(box, radius);
  NeighborList nl;
  search.build(x, static_cast<Index>(x.size()), nl);
  return from_neighbors(nl, x);
}

// CSR rows of both directions; filled in bond order, so each row is ascending in partner.
template <int dim>
void BondList<dim>::build_rows(Index particles) {
  offsets_.assign(static_cast<std::size_t>(particles) + 1, 0);
  for (const auto& p : ends_) {
    ++offsets_[static_cast<std::size_t>(p[0]) + 1];
    ++offsets_[static_cast<std::size_t>(p[1]) + 1];
  }
  std::partial_sum(offsets_.begin(), offsets_.end(), offsets_.begin());
  partner_.resize(2 * ends_.size());
  bond_.resize(2 * ends_.size());
  std::vector<Index> cursor(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t b = 0; b < ends_.size(); ++b) {
    const auto [i, j] = ends_[b];
    const auto ki = static_cast<std::size_t>(cursor[static_cast<std::size_t>(i)]++);
    const auto kj = static_cast<std::size_t>(cursor[static_cast<std::size_t>(j)]++);
    partner_[ki] = j;
    bond_[ki] = static_cast<Index>(b);
    partner_[kj] = i;
    bond_[kj] = static_cast<Index>(b);
  }
}

template <int dim>
void BondList<dim>::permute(std::span<const Index> order) {
  const Index n = particle_count();
  if (static_cast<Index>(order.size()) != n)
    throw DomainError(
        fmt::format("bond list: permutation of {} particles for a list of {}", order.size(), n));
  reorder(order);
}

template <int dim>
void BondList<dim>::reorder(std::span<const Index> order) {
  const std::vector<Index> new_index = new_indices(order, particle_count());
  const auto n = static_cast<Index>(order.size());
  std::vector<Pair> renamed(ends_.size());  // the list is left as it was if this throws
  for (std::size_t b = 0; b < ends_.size(); ++b) {
    const Pair& old = ends_[b];
    Pair p = {new_index[static_cast<std::size_t>(old[0])], new_index[static_cast<std::size_t>(old[1])]};
    if (p[0] < 0 || p[1] < 0)
      throw DomainError(fmt::format("bond list: particle {} is dropped but has the bond {}-{}",
                                    p[0] < 0 ? old[0] : old[1], old[0], old[1]));
    if (p[0] > p[1]) std::swap(p[0], p[1]);
    renamed[b] = p;
  }
  // Renumber the bonds in the new (i, j) order; every bond field follows its bond.
  std::vector<Index> bond_order(ends_.size());
  std::iota(bond_order.begin(), bond_order.end(), Index{0});
  std::sort(bond_order.begin(), bond_order.end(), [&](Index a, Index b) {
    return renamed[static_cast<std::size_t>(a)] < renamed[static_cast<std::size_t>(b)];
  });
  std::vector<Pair> sorted(ends_.size());
  for (std::size_t b = 0; b < ends_.size(); ++b) sorted[b] = renamed[static_cast<std::size_t>(bond_order[b])];
  ends_.swap(sorted);
  for (auto& f : fields_) f->gather(bond_order);
  build_rows(n);
}

template <int dim>
std::vector<const FieldArray*> BondList<dim>::fields() const {
  std::vector<const FieldArray*> out;
  for (const auto& f : fields_) out.push_back(f.get());
  return out;
}

template <int dim>
FieldArray* BondList<dim>::find(std::type_index t) const {
  for (const auto& f : fields_)
    if (f->tag() == t) return f.get();
  return nullptr;
}

template <int dim>
FieldArray& BondList<dim>::require(std::type_index t, std::string_view label) {
  if (auto* f = find(t)) return *f;
  throw Error("BondList: bond field '" + std::string(label) + "' is not present");
}

template class BondList<2>;
template class BondList<3>;

}  // namespace ryushi::neighbors
