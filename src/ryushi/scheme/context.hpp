#pragma once
// Context<dim>: the state every scheme of a run works on: one particle store, its neighbour
// lists, the MPS radii with their lattice constants, and the clock. Plain data; what a scheme
// keeps between steps lives in particle fields, or in members that follow reorder().
//
// Particles that leave the domain are an error unless a scheme lets their kind leave
// (let_leave_domain: the fluid's simulation.outside_domain = "remove_fluid"); the scheme that
// lets them leave removes them (with reorder(), at the start of its step).
#include <fmt/format.h>

#include <array>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ryushi/core/error.hpp"
#include "ryushi/core/fields.hpp"
#include "ryushi/core/particle_store.hpp"
#include "ryushi/kernels/lattice_constants.hpp"
#include "ryushi/neighbors/neighbor_list.hpp"
#include "ryushi/neighbors/neighbor_search.hpp"

namespace ryushi::scheme {

/// An MPS interaction radius with the constants of its reference lattice.
struct Radius {
  Real re = 0;                        ///< m
  kernels::LatticeConstants lattice;  ///< n0, lambda0 (m^2), neighbour count at this re
};

template <int dim>
struct Context {
  Context(ParticleStore<dim> store, neighbors::NeighborSearch<dim> neighbor_search, Real spacing,
          Radius number_density_radius, Radius gradient_radius, Radius laplacian_radius)
      : particles(std::move(store)),
        search(std::move(neighbor_search)),
        l0(spacing),
        number_density(number_density_radius),
        gradient(gradient_radius),
        laplacian(laplacian_radius) {}

  ParticleStore<dim> particles;
  neighbors::NeighborSearch<dim> search;  ///< at the largest radius below
  neighbors::NeighborList neighbors;      ///< for local particles, radius = search.radius()
  Real l0 = 0;                            ///< reference particle spacing, m
  Radius number_density;                  ///< re for n_i and the free surface
  Radius gradient;                        ///< re for gradients
  Radius laplacian;                       ///< re for Laplacians
  Real time = 0;                          ///< s
  long step = 0;

  /// Rebuild the neighbour lists from the current positions. A particle outside the domain is
  /// a DomainError naming it, unless its kind may leave (let_leave_domain): then it has no
  /// neighbours and is nobody's neighbour until its scheme removes it. A non-finite coordinate
  /// is always an error.
  void update_neighbors() {
    const auto& x = particles.template get<field::Position>();
    search.build(std::span<const Vec<dim>>(x.data(), x.size()), particles.local_count(), neighbors);
    if (search.excluded().empty()) return;
    const auto& kind = particles.template get<field::ParticleKind>();
    for (const Index i : search.excluded()) {
      const auto k = static_cast<std::size_t>(i);
      const bool local = i < particles.local_count();
      const bool allowed = local && may_leave(kind[k]);
      if (!allowed || !x[k].allFinite())
        throw DomainError(fmt::format("particle {} ({}) at {} left the domain {}{}", i,
                                      local ? std::string(to_string(kind[k])) : std::string("halo"),
                                      neighbors::format_point<dim>(x[k]), neighbors::format_box<dim>(search.box()),
                                      allowed || leave_rule_.empty() ? "" : " (" + leave_rule_ + ")"));
    }
  }

  /// Particles of kind `k` may leave the domain (they are excluded from the neighbour lists
  /// instead of stopping the run); `rule` names the setting that allows it, for the error a
  /// particle of another kind gets.
  void let_leave_domain(Kind k, std::string rule) {
    leaving_[static_cast<std::size_t>(k)] = true;
    leave_rule_ = std::move(rule);
    search.set_policy(neighbors::OutsidePolicy::exclude);
  }
  bool may_leave(Kind k) const { return leaving_[static_cast<std::size_t>(k)]; }

  /// Reorder the local particles (new particle k is old particle order[k]); a shorter `order`
  /// also drops the particles it omits. Every field moves with its particle, and every
  /// listener (a scheme member indexed by particle, a bond list) is told the same order. The
  /// neighbour lists are stale afterwards. The halo must be empty.
  void reorder(std::span<const Index> order) {
    if (static_cast<Index>(order.size()) == particles.local_count()) {
      particles.permute(order);
    } else {
      std::vector<bool> keep(static_cast<std::size_t>(particles.local_count()), false);
      for (const Index i : order) keep[static_cast<std::size_t>(i)] = true;
      const std::vector<Index> kept = particles.compact(keep);
      if (!std::equal(kept.begin(), kept.end(), order.begin(), order.end()))
        throw Error("Context::reorder: a shortened order must keep the particles in their order");
    }
    for (const auto& f : reorder_listeners_) f(order);
  }
  /// f(order) is called after every reorder().
  void on_reorder(std::function<void(std::span<const Index>)> f) { reorder_listeners_.push_back(std::move(f)); }

  std::span<const Vec<dim>> positions() const {
    const auto& x = particles.template get<field::Position>();
    return {x.data(), x.size()};
  }

 private:
  std::array<bool, kind_count> leaving_{};
  std::string leave_rule_;
  std::vector<std::function<void(std::span<const Index>)>> reorder_listeners_;
};

}  // namespace ryushi::scheme
