#pragma once
// BondList<dim>: persistent bonds of solids, fixed from the reference configuration.
//
// A bond b joins local particles ends(b) = (i, j), i < j; bond ids are numbered in (i, j)
// order. Each particle sees all its bonds in CSR, in both directions: partners(i) (ascending)
// and bonds_of(i) (the bond id of each entry, shared by the entries i -> j and j -> i), so a
// gather loop over particle i reads every bond of i and writes only to i:
//
//   parallel_for(n, [&](Index i) { bonds.for_each_bond(i, [&](Index j, Index b) { ... }); });
//
// Per-bond state lives in typed fields (bond_fields.hpp), one std::vector per field, like the
// fields of a ParticleStore: ReferenceLength and Broken always, others added by the stages
// that need them. A broken bond stays in the list, flagged. After the particles are reordered
// with ParticleStore::permute(order) (or Context::reorder), call permute(order) (reorder(order))
// with the same order: the bonds are renumbered in the new (i, j) order and every bond field
// moves with its bond.
#include <array>
#include <memory>
#include <span>
#include <typeindex>
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/neighbors/bond_fields.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"

namespace ryushi::neighbors {

template <int dim>
class BondList {
 public:
  static_assert(SpaceDimension<dim>);
  template <class Tag>
  using value_t = typename Tag::template type<dim>;
  using Pair = std::array<Index, 2>;

  /// No particles, no bonds.
  BondList();
  /// Bonds between the pairs (in any order or orientation, duplicates merged) of particles
  /// [0, particles); reference lengths from the reference positions x (x.size() >= particles).
  BondList(Index particles, std::vector<Pair> pairs, std::span<const Vec<dim>> x);

  BondList(const BondList&) = delete;
  BondList& operator=(const BondList&) = delete;
  BondList(BondList&&) noexcept = default;
  BondList& operator=(BondList&&) noexcept = default;

  /// A bond for every pair of local particles i, j < nl.size() that are neighbours in nl
  /// (either direction) and for which keep(i, j) is true (e.g. same body).
  template <class Keep>
  static BondList from_neighbors(const NeighborList& nl, std::span<const Vec<dim>> x, Keep&& keep) {
    std::vector<Pair> pairs;
    const Index n = nl.size();
    for (Index i = 0; i < n; ++i)
      for (const Index j : nl.of(i))
        if (j < n && j != i && keep(i, j)) pairs.push_back({std::min(i, j), std::max(i, j)});
    return BondList(n, std::move(pairs), x);
  }
  static BondList from_neighbors(const NeighborList& nl, std::span<const Vec<dim>> x) {
    return from_neighbors(nl, x, [](Index, Index) { return true; });
  }
  /// A bond for every pair with (x_j - x_i).squaredNorm() < radius^2 (all of x are local).
  static BondList from_positions(std::span<const Vec<dim>> x, Real radius);

  Index particle_count() const { return static_cast<Index>(offsets_.size()) - 1; }
  Index bond_count() const { return static_cast<Index>(ends_.size()); }
  /// The particles of bond b, first < second.
  const Pair& ends(Index b) const { return ends_[static_cast<std::size_t>(b)]; }
  /// Bond partners of particle i (ascending) and the bond id of each entry.
  std::span<const Index> partners(Index i) const { return row(partner_, i); }
  std::span<const Index> bonds_of(Index i) const { return row(bond_, i); }
  /// f(j, b) for every bond b = {i, j} of particle i, broken ones included.
  template <class F>
  void for_each_bond(Index i, F&& f) const {
    const auto b = static_cast<std::size_t>(offsets_[static_cast<std::size_t>(i)]);
    const auto e = static_cast<std::size_t>(offsets_[static_cast<std::size_t>(i) + 1]);
    for (std::size_t k = b; k < e; ++k) f(partner_[k], bond_[k]);
  }

  template <class Tag>
  bool has() const {
    return find(typeid(Tag)) != nullptr;
  }
  /// Add a bond field (zero-initialised) if absent; return its values.
  template <class Tag>
  std::vector<value_t<Tag>>& add() {
    if (auto* f = find(typeid(Tag))) return typed<Tag>(*f).values;
    auto f = std::make_unique<::ryushi::detail::TypedFieldArray<Tag, value_t<Tag>>>();
    f->resize(ends_.size());
    auto& values = f->values;
    fields_.push_back(std::move(f));
    return values;
  }
  /// The values of a bond field; throws Error naming the field if it was never added.
  template <class Tag>
  std::vector<value_t<Tag>>& get() {
    return typed<Tag>(require(typeid(Tag), Tag::label)).values;
  }
  template <class Tag>
  const std::vector<value_t<Tag>>& get() const {
    return typed<Tag>(const_cast<BondList*>(this)->require(typeid(Tag), Tag::label)).values;
  }
  /// All bond fields, in the order they were added (for I/O).
  std::vector<const FieldArray*> fields() const;

  /// Follow ParticleStore::permute(order): new particle k is old particle order[k].
  void permute(std::span<const Index> order);
  /// Follow scheme::Context::reorder(order): as permute, and an order shorter than the
  /// particle count drops the particles it omits, which must have no bond (DomainError naming
  /// one otherwise).
  void reorder(std::span<const Index> order);

 private:
  void build_rows(Index particles);
  std::span<const Index> row(const std::vector<Index>& v, Index i) const {
    const auto b = static_cast<std::size_t>(offsets_[static_cast<std::size_t>(i)]);
    const auto e = static_cast<std::size_t>(offsets_[static_cast<std::size_t>(i) + 1]);
    return {v.data() + b, e - b};
  }
  FieldArray* find(std::type_index t) const;
  FieldArray& require(std::type_index t, std::string_view label);
  template <class Tag>
  static ::ryushi::detail::TypedFieldArray<Tag, value_t<Tag>>& typed(FieldArray& f) {
    return static_cast<::ryushi::detail::TypedFieldArray<Tag, value_t<Tag>>&>(f);
  }

  std::vector<Pair> ends_;      ///< bond -> (i, j), i < j, sorted
  std::vector<Index> offsets_;  ///< particle -> first CSR entry (particles + 1)
  std::vector<Index> partner_;  ///< CSR entry -> the other particle
  std::vector<Index> bond_;     ///< CSR entry -> bond id
  std::vector<std::unique_ptr<FieldArray>> fields_;
};

extern template class BondList<2>;
extern template class BondList<3>;

}  // namespace ryushi::neighbors
