#pragma once
// The bonds of the solids: pairs of solid particles of the same body (or of two bodies bonded by
// the body key bonded_to) closer than their pair
// radius in the reference configuration, re_ij = (re_i + re_j)/2 with re_i = (re/l0) spacing_i
// (kernels/pair_radius.hpp; re = mps.re_laplacian l0). Fixed from then on (neighbors::BondList).
#include <functional>
#include <string>
#include <vector>

#include "ryushi/neighbors/bond_list.hpp"
#include "ryushi/scheme/context.hpp"

namespace ryushi::structure {

/// re_i of every local particle when the solid particles' spacings (field::Spacing) differ from
/// l0 (empty: uniform, re for all). InputError naming `case_file`, the particle and
/// simulation.particle_spacing when a solid particle's spacing exceeds l0 (the neighbour
/// search covers re only).
template <int dim>
std::vector<Real> particle_radii(const ParticleStore<dim>& store, const std::vector<bool>& in_system, Real re,
                                 Real l0, const std::string& case_file);

/// The bonds between the particles with in_system[i] of the same body or of two bonded bodies
/// (`bonded(a, b)` of their body ids), from ctx.neighbors (which must be current: built at the
/// reference positions), but for those `cut(i, j)` (an initial crack) refuses.
template <int dim>
neighbors::BondList<dim> solid_bonds(const scheme::Context<dim>& ctx, const std::vector<bool>& in_system,
                                     std::span<const Real> radius, const std::function<bool(int, int)>& bonded,
                                     const std::function<bool(Index, Index)>& cut = {});

}  // namespace ryushi::structure
