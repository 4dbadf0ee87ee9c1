#include "ryushi/structure/fracture.hpp"

#include <numeric>

#include "ryushi/structure/rigid_modes.hpp"

namespace ryushi::structure {

template <int dim>
std::vector<LooseFragment> loose_fragments(const neighbors::BondList<dim>& bonds, const std::vector<bool>& in_system,
                                           std::span<const Vec<dim>> x, const SolidLoads<dim>& loads) {
  // Union-find over the bonds.
  std::vector<Index> parent(in_system.size());
  std::iota(parent.begin(), parent.end(), Index{0});
  const auto root = [&](Index i) {
    while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  };
  for (Index b = 0; b < bonds.bond_count(); ++b) {
    const auto [i, j] = bonds.ends(b);
    const Index ri = root(i), rj = root(j);
    if (ri != rj) parent[static_cast<std::size_t>(std::max(ri, rj))] = std::min(ri, rj);
  }
  std::vector<std::vector<Index>> parts(in_system.size());
  for (std::size_t i = 0; i < in_system.size(); ++i)
    if (in_system[i]) parts[static_cast<std::size_t>(root(static_cast<Index>(i)))].push_back(static_cast<Index>(i));
  std::vector<LooseFragment> out;
  for (auto& part : parts) {
    if (part.empty()) continue;
    auto free = free_rigid_motions<dim>(x, loads.fixed, part);
    if (free.empty()) continue;
    LooseFragment f;
    for (const Index i : part) {
      const auto k = static_cast<std::size_t>(i);
      f.loaded = f.loaded || loads.traction[k].squaredNorm() > 0 || loads.body_force[k].squaredNorm() > 0 ||
                 loads.traction_force[k].squaredNorm() > 0;
    }
    f.particles = std::move(part);
    f.free = std::move(free);
    out.push_back(std::move(f));
  }
  return out;
}

template std::vector<LooseFragment> loose_fragments<2>(const neighbors::BondList<2>&, const std::vector<bool>&,
                                                       std::span<const Vec<2>>, const SolidLoads<2>&);
template std::vector<LooseFragment> loose_fragments<3>(const neighbors::BondList<3>&, const std::vector<bool>&,
                                                       std::span<const Vec<3>>, const SolidLoads<3>&);

}  // namespace ryushi::structure
