#include "ryushi/structure/solid_recovery.hpp"

#include <cmath>
#include <vector>

#include "ryushi/core/parallel.hpp"
#include "ryushi/operators/local_fit.hpp"
#include "ryushi/structure/bond_neighbourhood.hpp"
#include "ryushi/structure/solid_fields.hpp"
#include "ryushi/structure/symmetry_planes.hpp"

namespace ryushi::structure {

template <int dim>
Tensor<dim> displacement_gradient(Index i, std::span<const Vec<dim>> x, std::span<const Vec<dim>> u,
                                  const neighbors::BondList<dim>& bonds, Real re, std::span<const Real> radius,
                                  std::span<const SymmetryPlane> symmetry) {
  const auto& broken = bonds.template get<neighbors::bond_field::Broken>();
  const auto ii = static_cast<std::size_t>(i);
  auto radius_of = [&](Index k) { return radius.empty() ? re : radius[static_cast<std::size_t>(k)]; };
  std::vector<Vec<dim>> dxs, dus;
  std::vector<Real> ws;
  bond_neighbourhood<dim>(i, x, bonds, radius_of, [&](Index, Index b) { return !broken[static_cast<std::size_t>(b)]; },
                          dxs, ws);
  bonds.for_each_bond(i, [&](Index j, Index) { dus.push_back(u[static_cast<std::size_t>(j)] - u[ii]); });
  std::vector<MirrorPartner<dim>> mirrors;
  mirror_partners<dim>(i, x, bonds, symmetry, radius_of,
                       [&](Index, Index b) { return !broken[static_cast<std::size_t>(b)]; }, mirrors);
  for (const auto& m : mirrors) {
    Vec<dim> image = u[static_cast<std::size_t>(m.source)];
    for (int a = 0; a < dim; ++a) image[a] *= displacement_sign(m.flips, a);
    dxs.push_back(m.dx);
    ws.push_back(m.w);
    dus.push_back(image - u[ii]);
  }
  operators::LocalFitWeights<dim> fit;
  if (!operators::quadratic_fit_weights<dim>(dxs, ws, radius_of(i), fit) &&
      !operators::linear_fit_weights<dim>(dxs, ws, fit))
    return Tensor<dim>::Zero();
  Tensor<dim> g = Tensor<dim>::Zero();
  for (std::size_t k = 0; k < dxs.size(); ++k) g += dus[k] * fit.gradient[k].transpose();
  return g;
}

template <int dim>
Tensor<3> hooke_stress(const Tensor<dim>& strain, const ElasticConstants& c) {
  Tensor<3> s = Tensor<3>::Zero();
  const Real tr = strain.trace();
  s.template topLeftCorner<dim, dim>() = c.lambda * tr * Tensor<dim>::Identity() + 2 * c.mu * strain;
  if constexpr (dim == 2)
    if (c.plane_strain) s(2, 2) = c.poisson * (s(0, 0) + s(1, 1));
  return s;
}

Real von_mises(const Tensor<3>& s) {
  const Tensor<3> dev = s - s.trace() / 3 * Tensor<3>::Identity();
  return std::sqrt(1.5 * dev.cwiseProduct(dev).sum());
}

template <int dim>
void write_stress_fields(ParticleStore<dim>& store, const std::vector<Tensor<3>>& stress,
                         const std::vector<bool>& in_system) {
  using namespace structure::field;
  for (std::size_t i = 0; i < in_system.size(); ++i) {
    if (!in_system[i]) continue;
    const Tensor<3>& t = stress[i];
    store.template get<StressXX>()[i] = t(0, 0);
    store.template get<StressYY>()[i] = t(1, 1);
    store.template get<StressZZ>()[i] = t(2, 2);
    store.template get<StressXY>()[i] = t(0, 1);
    if constexpr (dim == 3) {
      store.template get<StressYZ>()[i] = t(1, 2);
      store.template get<StressXZ>()[i] = t(0, 2);
    }
    store.template get<VonMises>()[i] = von_mises(t);
  }
}

template <int dim>
std::vector<Tensor<3>> read_stress_fields(const ParticleStore<dim>& store) {
  using namespace structure::field;
  std::vector<Tensor<3>> out(static_cast<std::size_t>(store.local_count()), Tensor<3>::Zero());
  if (!store.template has<StressXX>()) return out;
  for (std::size_t i = 0; i < out.size(); ++i) {
    Tensor<3>& t = out[i];
    t(0, 0) = store.template get<StressXX>()[i];
    t(1, 1) = store.template get<StressYY>()[i];
    t(2, 2) = store.template get<StressZZ>()[i];
    t(0, 1) = t(1, 0) = store.template get<StressXY>()[i];
    if constexpr (dim == 3) {
      t(1, 2) = t(2, 1) = store.template get<StressYZ>()[i];
      t(0, 2) = t(2, 0) = store.template get<StressXZ>()[i];
    }
  }
  return out;
}

template <int dim>
void add_recovered_fields(ParticleStore<dim>& store) {
  using namespace structure::field;
  store.template add<StrainXX>();
  store.template add<StrainYY>();
  store.template add<StrainXY>();
  store.template add<StressXX>();
  store.template add<StressYY>();
  store.template add<StressZZ>();
  store.template add<StressXY>();
  if constexpr (dim == 3) {
    store.template add<StrainZZ>();
    store.template add<StrainYZ>();
    store.template add<StrainXZ>();
    store.template add<StressYZ>();
    store.template add<StressXZ>();
  }
  store.template add<VonMises>();
  store.template add<DeformedPosition>();
}

template <int dim>
void recover_stress(ParticleStore<dim>& store, std::span<const Vec<dim>> x, const neighbors::BondList<dim>& bonds,
                    const std::vector<const ElasticConstants*>& material, Real re,
                    std::span<const Real> radius, std::span<const SymmetryPlane> symmetry) {
  using namespace structure::field;
  const auto& us = store.template get<ryushi::field::Displacement>();
  const auto& position = store.template get<ryushi::field::Position>();
  std::span<const Vec<dim>> u(us.data(), us.size());
  add_recovered_fields(store);
  auto& exx = store.template get<StrainXX>();
  auto& eyy = store.template get<StrainYY>();
  auto& exy = store.template get<StrainXY>();
  auto& sxx = store.template get<StressXX>();
  auto& syy = store.template get<StressYY>();
  auto& szz = store.template get<StressZZ>();
  auto& sxy = store.template get<StressXY>();
  Real* ezz = nullptr; Real* eyz = nullptr; Real* exz = nullptr; Real* syz = nullptr; Real* sxz = nullptr;
  if constexpr (dim == 3) {
    ezz = store.template get<StrainZZ>().data();
    eyz = store.template get<StrainYZ>().data();
    exz = store.template get<StrainXZ>().data();
    syz = store.template get<StressYZ>().data();
    sxz = store.template get<StressXZ>().data();
  }
  auto& vm = store.template get<VonMises>();
  auto& deformed = store.template get<DeformedPosition>();
  parallel_for(store.local_count(), [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    deformed[k] = position[k];
    const ElasticConstants* c = material[k];
    if (!c) return;
    deformed[k] = x[k] + u[k];
    const Tensor<dim> g = displacement_gradient<dim>(i, x, u, bonds, re, radius, symmetry);
    const Tensor<dim> e = (g + g.transpose()) / 2;
    const Tensor<3> s = hooke_stress<dim>(e, *c);
    exx[k] = e(0, 0); eyy[k] = e(1, 1); exy[k] = e(0, 1);
    sxx[k] = s(0, 0); syy[k] = s(1, 1); szz[k] = s(2, 2); sxy[k] = s(0, 1);
    if constexpr (dim == 3) {
      ezz[k] = e(2, 2); eyz[k] = e(1, 2); exz[k] = e(0, 2);
      syz[k] = s(1, 2); sxz[k] = s(0, 2);
    }
    vm[k] = von_mises(s);
  });
}

template Tensor<2> displacement_gradient<2>(Index, std::span<const Vec<2>>, std::span<const Vec<2>>,
                                            const neighbors::BondList<2>&, Real, std::span<const Real>,
                                            std::span<const SymmetryPlane>);
template Tensor<3> displacement_gradient<3>(Index, std::span<const Vec<3>>, std::span<const Vec<3>>,
                                            const neighbors::BondList<3>&, Real, std::span<const Real>,
                                            std::span<const SymmetryPlane>);
template Tensor<3> hooke_stress<2>(const Tensor<2>&, const ElasticConstants&);
template Tensor<3> hooke_stress<3>(const Tensor<3>&, const ElasticConstants&);
template void add_recovered_fields<2>(ParticleStore<2>&);
template void add_recovered_fields<3>(ParticleStore<3>&);
template void recover_stress<2>(ParticleStore<2>&, std::span<const Vec<2>>, const neighbors::BondList<2>&,
                                const std::vector<const ElasticConstants*>&, Real, std::span<const Real>,
                                std::span<const SymmetryPlane>);
template void recover_stress<3>(ParticleStore<3>&, std::span<const Vec<3>>, const neighbors::BondList<3>&,
                                const std::vector<const ElasticConstants*>&, Real, std::span<const Real>,
                                std::span<const SymmetryPlane>);

template std::vector<Tensor<3>> read_stress_fields<2>(const ParticleStore<2>&);
template std::vector<Tensor<3>> read_stress_fields<3>(const ParticleStore<3>&);
template void write_stress_fields<2>(ParticleStore<2>&, const std::vector<Tensor<3>>&, const std::vector<bool>&);
template void write_stress_fields<3>(ParticleStore<3>&, const std::vector<Tensor<3>>&, const std::vector<bool>&);

}  // namespace ryushi::structure
