#include "ryushi/structure/particle_gradient.hpp"

#include "ryushi/operators/local_fit.hpp"
#include "ryushi/structure/bond_neighbourhood.hpp"

namespace ryushi::structure {

template <int dim>
ParticleGradient<dim>::ParticleGradient(std::span<const Vec<dim>> x, const neighbors::BondList<dim>& bonds,
                                        const std::vector<bool>& in_system, Real re, std::span<const Real> radius,
                                        std::span<const SymmetryPlane> symmetry) {
  const auto& broken = bonds.template get<neighbors::bond_field::Broken>();
  auto radius_of = [&](Index k) { return radius.empty() ? re : radius[static_cast<std::size_t>(k)]; };
  auto usable = [&](Index, Index b) { return !broken[static_cast<std::size_t>(b)]; };
  first_.assign(1, 0);
  std::vector<Vec<dim>> dxs;
  std::vector<Real> ws;
  std::vector<MirrorPartner<dim>> mirrors;
  for (std::size_t i = 0; i < in_system.size(); ++i) {
    if (in_system[i]) {
      const auto ii = static_cast<Index>(i);
      bond_neighbourhood<dim>(ii, x, bonds, radius_of, usable, dxs, ws);
      std::vector<Index> partners;
      bonds.for_each_bond(ii, [&](Index j, Index) { partners.push_back(j); });
      std::vector<std::uint8_t> flips(partners.size(), 0);
      mirror_partners<dim>(ii, x, bonds, symmetry, radius_of, usable, mirrors);
      for (const auto& m : mirrors) {
        dxs.push_back(m.dx);
        ws.push_back(m.w);
        partners.push_back(m.source);
        flips.push_back(m.flips);
      }
      operators::LocalFitWeights<dim> fit;
      const bool ok = operators::quadratic_fit_weights<dim>(dxs, ws, radius_of(ii), fit) ||
                      operators::linear_fit_weights<dim>(dxs, ws, fit);
      for (std::size_t e = 0; ok && e < partners.size(); ++e) {
        if (ws[e] == 0) continue;
        partner_.push_back(partners[e]);
        flips_.push_back(flips[e]);
        weight_.push_back(fit.gradient[e]);
      }
    }
    first_.push_back(partner_.size());
  }
}

template <int dim>
Tensor<dim> ParticleGradient<dim>::of(Index i, std::span<const Vec<dim>> u) const {
  const auto ii = static_cast<std::size_t>(i);
  Tensor<dim> g = Tensor<dim>::Zero();
  for (std::size_t e = first_[ii]; e < first_[ii + 1]; ++e) {
    Vec<dim> uj = u[static_cast<std::size_t>(partner_[e])];
    for (int a = 0; a < dim; ++a) uj[a] *= displacement_sign(flips_[e], a);
    g += (uj - u[ii]) * weight_[e].transpose();
  }
  return g;
}

template <int dim>
Vec<dim> ParticleGradient<dim>::divergence(Index i, std::span<const Tensor<dim>> s) const {
  const auto ii = static_cast<std::size_t>(i);
  Vec<dim> d = Vec<dim>::Zero();
  for (std::size_t e = first_[ii]; e < first_[ii + 1]; ++e) {
    Tensor<dim> sj = s[static_cast<std::size_t>(partner_[e])];
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b) sj(a, b) *= displacement_sign(flips_[e], a) * displacement_sign(flips_[e], b);
    d += (sj - s[ii]) * weight_[e];
  }
  return d;
}

template class ParticleGradient<2>;
template class ParticleGradient<3>;

}  // namespace ryushi::structure
