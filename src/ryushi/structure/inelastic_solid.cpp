#include "ryushi/structure/inelastic_solid.hpp"

#include <Eigen/LU>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ryushi/core/parallel.hpp"
#include "ryushi/structure/solid_fields.hpp"
#include "ryushi/structure/solid_recovery.hpp"
#include "ryushi/structure/solid_system.hpp"

namespace ryushi::structure {

const io::EnumNames<PlasticityMethod>& plasticity_method_names() {
  static const io::EnumNames<PlasticityMethod> names = {{"return_mapping", PlasticityMethod::return_mapping},
                                                        {"springs", PlasticityMethod::springs}};
  return names;
}

const io::EnumNames<PlasticSolver>& plastic_solver_names() {
  static const io::EnumNames<PlasticSolver> names = {{"newton", PlasticSolver::newton},
                                                     {"fixed_point", PlasticSolver::fixed_point}};
  return names;
}

std::vector<std::optional<J2Material>> plastic_materials(const io::CaseSpec& spec) {
  std::vector<std::optional<J2Material>> out(spec.bodies.size());
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    if (spec.bodies[b].kind != Kind::solid) continue;
    const io::MaterialSpec* m = spec.find_material(spec.bodies[b].material);
    if (!m || !m->inelastic()) continue;
    J2Material j = J2Material::of(m->young, m->poisson, m->yield_stress, m->hardening);
    if (m->model == "viscoplastic") {
      j.flow = InelasticFlow::viscoplastic;
      j.viscosity = m->viscosity;
    } else if (m->model == "creep") {
      j.flow = InelasticFlow::creep;
      j.creep_rate = m->creep_rate;
      j.reference_stress = m->reference_stress;
      j.creep_exponent = m->creep_exponent;
      j.damage_rate = m->damage_rate;
      j.damage_stress_exponent = m->damage_stress_exponent;
      j.damage_exponent = m->damage_exponent;
      j.critical_damage = m->critical_damage;
    }
    out[b] = j;
  }
  return out;
}

template <int dim>
void add_plastic_fields(ParticleStore<dim>& store) {
  using namespace structure::field;
  store.template add<PlasticStrainXX>();
  store.template add<PlasticStrainYY>();
  store.template add<PlasticStrainZZ>();
  store.template add<PlasticStrainXY>();
  if constexpr (dim == 3) {
    store.template add<PlasticStrainYZ>();
    store.template add<PlasticStrainXZ>();
  }
  store.template add<EquivalentPlasticStrain>();
  store.template add<Damage>();
  store.template add<Ruptured>();
  store.template add<Yielded>();
}

template <int dim>
std::vector<J2State> read_plastic_state(const ParticleStore<dim>& store) {
  using namespace structure::field;
  std::vector<J2State> out(static_cast<std::size_t>(store.local_count()));
  if (!store.template has<EquivalentPlasticStrain>()) return out;
  const auto& xx = store.template get<PlasticStrainXX>();
  const auto& yy = store.template get<PlasticStrainYY>();
  const auto& zz = store.template get<PlasticStrainZZ>();
  const auto& xy = store.template get<PlasticStrainXY>();
  const auto& alpha = store.template get<EquivalentPlasticStrain>();
  const auto& damage = store.template get<Damage>();
  for (std::size_t i = 0; i < out.size(); ++i) {
    Tensor3& p = out[i].plastic_strain;
    p(0, 0) = xx[i];
    p(1, 1) = yy[i];
    p(2, 2) = zz[i];
    p(0, 1) = p(1, 0) = xy[i];
    if constexpr (dim == 3) {
      p(1, 2) = p(2, 1) = store.template get<PlasticStrainYZ>()[i];
      p(0, 2) = p(2, 0) = store.template get<PlasticStrainXZ>()[i];
    }
    out[i].equivalent_plastic_strain = alpha[i];
    out[i].damage = damage[i];
  }
  return out;
}

template <int dim>
void write_plastic_state(ParticleStore<dim>& store, const std::vector<J2State>& state,
                         const std::vector<std::uint8_t>& yielded) {
  using namespace structure::field;
  add_plastic_fields(store);
  for (std::size_t i = 0; i < state.size(); ++i) {
    const Tensor3& p = state[i].plastic_strain;
    store.template get<PlasticStrainXX>()[i] = p(0, 0);
    store.template get<PlasticStrainYY>()[i] = p(1, 1);
    store.template get<PlasticStrainZZ>()[i] = p(2, 2);
    store.template get<PlasticStrainXY>()[i] = p(0, 1);
    if constexpr (dim == 3) {
      store.template get<PlasticStrainYZ>()[i] = p(1, 2);
      store.template get<PlasticStrainXZ>()[i] = p(0, 2);
    }
    store.template get<EquivalentPlasticStrain>()[i] = state[i].equivalent_plastic_strain;
    store.template get<Damage>()[i] = state[i].damage;
    store.template get<Yielded>()[i] = yielded[i];
  }
}

template <int dim>
Tensor3 particle_strain(const ParticleGradient<dim>& gradient, Index i, std::span<const Vec<dim>> u) {
  const Tensor<dim> g = gradient.of(i, u);
  Tensor3 e = Tensor3::Zero();
  e.template topLeftCorner<dim, dim>() = 0.5 * (g + g.transpose());
  return e;
}

template <int dim>
ParticleReturn<dim> return_at_particles(const SolidSystem& sys, std::span<const Vec<dim>> u,
                                        const ParticleGradient<dim>& gradient,
                                        const std::vector<const ElasticConstants*>& elastic,
                                        const std::vector<const J2Material*>& plastic,
                                        const std::vector<J2State>& committed, Real time_step,
                                        std::span<const Tensor3> strain_offset) {
  const std::size_t n = elastic.size();
  ParticleReturn<dim> out;
  out.state = committed;
  out.stress.assign(n, Tensor3::Zero());
  out.yielded.assign(n, 0);
  out.ratio.assign(n, 1.0);
  parallel_for(static_cast<Index>(sys.particle_of.size()), [&](Index k) {
    const Index i = sys.particle_of[static_cast<std::size_t>(k)];
    const auto ii = static_cast<std::size_t>(i);
    Tensor3 strain = particle_strain<dim>(gradient, i, u);
    if (!strain_offset.empty()) strain += strain_offset[ii];
    if (!plastic[ii]) {
      out.stress[ii] = hooke_stress<dim>(Tensor<dim>(strain.template topLeftCorner<dim, dim>()), *elastic[ii]);
      return;
    }
    const bool plane_stress = dim == 2 && !elastic[ii]->plane_strain;
    const J2Return r = plane_stress ? j2_return_plane_stress(*plastic[ii], strain, committed[ii], time_step)
                                    : j2_return(*plastic[ii], strain, committed[ii], time_step);
    out.stress[ii] = r.stress;
    out.state[ii] = r.state;
    out.yielded[ii] = r.yielded ? 1 : 0;
    out.ratio[ii] = r.deviator_ratio;
  });
  return out;
}

template <int dim>
std::vector<Tensor<dim>> excess_stress(const ParticleGradient<dim>& gradient, std::span<const Vec<dim>> u,
                                       const std::vector<const ElasticConstants*>& rows,
                                       const std::vector<const J2Material*>& plastic, const StressField<dim>& returned) {
  std::vector<Tensor<dim>> rest(plastic.size(), Tensor<dim>::Zero());
  for (std::size_t i = 0; i < plastic.size(); ++i) {
    if (!plastic[i]) continue;
    const Tensor<dim> strain = particle_strain<dim>(gradient, static_cast<Index>(i), u).template topLeftCorner<dim, dim>();
    rest[i] = hooke_stress<dim>(strain, *rows[i]).template topLeftCorner<dim, dim>() -
              returned[i].template topLeftCorner<dim, dim>();
  }
  return rest;
}

template <int dim>
ElasticConstants secant_constants(const ElasticConstants& c, Real ratio) {
  if (ratio >= 1) return c;
  const Real bulk = bulk_modulus(c);
  const Real mu = ratio * c.mu;
  return elastic_constants<dim>(9 * bulk * mu / (3 * bulk + mu), (3 * bulk - 2 * mu) / (2 * (3 * bulk + mu)),
                                c.plane_strain);
}

template <int dim>
ViscoplasticSpring viscoplastic_spring(const ElasticConstants& c, const J2Material& m, const J2State& state,
                                       const Tensor3& stress, const Tensor3& direction, Real time_step) {
  ViscoplasticSpring out;
  out.compliance = time_step / (m.viscosity + time_step * m.hardening / 2);
  out.offset = m.yield_stress + m.hardening * state.equivalent_plastic_strain;
  out.moduli = secant_constants<dim>(c, 1 / (1 + 3 * c.mu * out.compliance));
  const Tensor3 dev = stress - stress.trace() / 3 * Tensor3::Identity();
  out.eigenstrain = 1.5 * out.compliance * (dev - out.offset * direction);
  if (dim == 2 && !c.plane_strain)  // plane stress: eps_zz is free, the in-plane stress of the in-plane part
    out.eigenstress = hooke_stress<dim>(Tensor<dim>(out.eigenstrain.template topLeftCorner<dim, dim>()), out.moduli);
  else
    out.eigenstress = 2 * out.moduli.mu * out.eigenstrain;
  return out;
}

template <int dim>
DenseVector stress_correction_rhs(const SolidSystem& sys, const ParticleGradient<dim>& gradient,
                                  const std::vector<Tensor<dim>>& s) {
  using B = SolidBlock<dim>;
  DenseVector rhs = DenseVector::Zero(static_cast<Eigen::Index>(sys.particle_of.size()) * B::size);
  const std::span<const Tensor<dim>> field(s);
  parallel_for(static_cast<Index>(sys.particle_of.size()), [&](Index k) {
    const auto kk = static_cast<std::size_t>(k);
    const Index i = sys.particle_of[kk];
    Vec<dim> f;
    if (sys.row_kind[kk] == SolidRow::traction) {
      Vec<dim> n;
      for (int a = 0; a < dim; ++a) n[a] = sys.normal[kk][static_cast<std::size_t>(a)];
      f = s[static_cast<std::size_t>(i)] * n;
    } else {
      f = -gradient.divergence(i, field);
    }
    for (int a = 0; a < dim; ++a)
      if (!(sys.prescribed[kk] & (1u << a))) rhs[k * B::size + B::u(a)] = sys.load_scale[kk] * f[a];
  });
  return rhs;
}

template std::vector<J2State> read_plastic_state<2>(const ParticleStore<2>&);
template std::vector<J2State> read_plastic_state<3>(const ParticleStore<3>&);
template void write_plastic_state<2>(ParticleStore<2>&, const std::vector<J2State>&, const std::vector<std::uint8_t>&);
template void write_plastic_state<3>(ParticleStore<3>&, const std::vector<J2State>&, const std::vector<std::uint8_t>&);
template void add_plastic_fields<2>(ParticleStore<2>&);
template void add_plastic_fields<3>(ParticleStore<3>&);
template Tensor3 particle_strain<2>(const ParticleGradient<2>&, Index, std::span<const Vec<2>>);
template Tensor3 particle_strain<3>(const ParticleGradient<3>&, Index, std::span<const Vec<3>>);
Tensor3 strain_offset(const ElasticConstants& c, const Tensor3& stress, const J2State& state) {
  const Real bulk = bulk_modulus(c);
  const Real p = stress.trace() / 3;
  return state.plastic_strain + (stress - p * Tensor3::Identity()) / (2 * c.mu) + p / (3 * bulk) * Tensor3::Identity();
}

template <int dim>
Tensor3 hughes_winget_rotation(const Tensor<dim>& g) {
  Tensor3 w = Tensor3::Zero();
  w.template topLeftCorner<dim, dim>() = 0.5 * (g - g.transpose());
  const Tensor3 id = Tensor3::Identity();
  return (id - 0.5 * w).inverse() * (id + 0.5 * w);
}

template Tensor3 hughes_winget_rotation<2>(const Tensor<2>&);
template Tensor3 hughes_winget_rotation<3>(const Tensor<3>&);
template ParticleReturn<2> return_at_particles<2>(const SolidSystem&, std::span<const Vec<2>>, const ParticleGradient<2>&,
                                                  const std::vector<const ElasticConstants*>&,
                                                  const std::vector<const J2Material*>&, const std::vector<J2State>&, Real, std::span<const Tensor3>);
template ParticleReturn<3> return_at_particles<3>(const SolidSystem&, std::span<const Vec<3>>, const ParticleGradient<3>&,
                                                  const std::vector<const ElasticConstants*>&,
                                                  const std::vector<const J2Material*>&, const std::vector<J2State>&, Real, std::span<const Tensor3>);
template std::vector<Tensor<2>> excess_stress<2>(const ParticleGradient<2>&, std::span<const Vec<2>>,
                                                 const std::vector<const ElasticConstants*>&,
                                                 const std::vector<const J2Material*>&, const StressField<2>&);
template std::vector<Tensor<3>> excess_stress<3>(const ParticleGradient<3>&, std::span<const Vec<3>>,
                                                 const std::vector<const ElasticConstants*>&,
                                                 const std::vector<const J2Material*>&, const StressField<3>&);
template ElasticConstants secant_constants<2>(const ElasticConstants&, Real);
template ElasticConstants secant_constants<3>(const ElasticConstants&, Real);
template ViscoplasticSpring viscoplastic_spring<2>(const ElasticConstants&, const J2Material&, const J2State&,
                                                   const Tensor3&, const Tensor3&, Real);
template ViscoplasticSpring viscoplastic_spring<3>(const ElasticConstants&, const J2Material&, const J2State&,
                                                   const Tensor3&, const Tensor3&, Real);
template DenseVector stress_correction_rhs<2>(const SolidSystem&, const ParticleGradient<2>&, const std::vector<Tensor<2>>&);
template DenseVector stress_correction_rhs<3>(const SolidSystem&, const ParticleGradient<3>&, const std::vector<Tensor<3>>&);

}  // namespace ryushi::structure
