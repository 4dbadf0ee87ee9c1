#include "ryushi/fluid/wall_force_probe.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "ryushi/fluid/pressure_carriers.hpp"
#include "ryushi/fluid/pressure_force.hpp"

namespace ryushi::fluid {

template <int dim>
WallForceProbe<dim>::WallForceProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup)
    : name_(spec.name), spec_(setup.spec), region_(spec.region, setup.body_ids, 1e-9 * setup.l0), source_(spec.source) {}

template <int dim>
void WallForceProbe<dim>::prepare(const scheme::Context<dim>& ctx) {
  const auto& s = ctx.particles;
  scheme::require_pressure<dim>(s, source_, name_);
  warnings_.clear();
  if (!spec_) return;
  const auto& kind = s.template get<field::ParticleKind>();
  const auto& body = s.template get<field::Body>();
  std::set<int> walls;
  for (Index i : region_.select(s)) {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] == Kind::wall) walls.insert(body[k]);  // (the pressure carriers are marked later)
  }
  for (const int b : walls) {
    if (b < 0 || static_cast<std::size_t>(b) >= spec_->bodies.size()) continue;
    const io::BodySpec& w = spec_->bodies[static_cast<std::size_t>(b)];
    // Only bodies generated in layers have a known thickness (not a csv_file or a solid).
    if (w.kind != Kind::wall || w.wall_layers + w.dummy_layers == 0 || !w.csv_file.empty()) continue;
    const Real l0 = w.spacing > 0 ? w.spacing : ctx.l0;
    const int reached = static_cast<int>(std::floor(ctx.gradient.re / l0 + 1e-9));
    if (w.wall_layers < reached)
      warnings_.push_back(fmt::format(
          "{}: probe '{}' reads the force on body '{}', whose {} wall layer(s) are thinner than the pressure "
          "gradient's radius {:.3g} l0 (mps.re_gradient): a fluid particle next to the wall has partners among "
          "the dummy particles, which carry no pressure, so the force reads low (about 3 % with two layers at "
          "3.1 l0); wall_layers = {} covers it",
          source_.where(), name_, w.name, w.wall_layers, ctx.gradient.re / l0, reached));
  }
}

template <int dim>
std::vector<std::string> WallForceProbe<dim>::columns() const {
  std::vector<std::string> c = {"fx", "fy"};
  if constexpr (dim == 3) c.push_back("fz");
  return c;
}

template <int dim>
std::vector<double> WallForceProbe<dim>::sample(const scheme::Context<dim>& ctx) {
  const Vec<dim> f = force(ctx);
  return std::vector<double>(f.data(), f.data() + dim);
}

template <int dim>
Vec<dim> WallForceProbe<dim>::force(const scheme::Context<dim>& ctx) {
  const auto& s = ctx.particles;
  scheme::require_pressure<dim>(s, source_, name_);
  const auto& x = s.template get<field::Position>();
  const auto& kind = s.template get<field::ParticleKind>();
  const auto& p = s.template get<field::Pressure>();
  x_.clear();
  p_.clear();
  for (Index i : region_.select(s)) {
    const auto k = static_cast<std::size_t>(i);
    if (kind[k] != Kind::fluid && carries_pressure(s, k)) {
      x_.push_back(x[k]);
      p_.push_back(p[k]);
    }
  }
  const auto walls = static_cast<Index>(x_.size());
  for (Index i = 0; i < s.local_count(); ++i)
    if (kind[static_cast<std::size_t>(i)] == Kind::fluid) {
      x_.push_back(x[static_cast<std::size_t>(i)]);
      p_.push_back(p[static_cast<std::size_t>(i)]);
    }
  Vec<dim> total = Vec<dim>::Zero();
  if (walls == 0 || static_cast<Index>(x_.size()) == walls) return total;
  const Real re = ctx.gradient.re;
  if (!search_ || search_->radius() != re)
    search_.emplace(ctx.search.box(), re, neighbors::OutsidePolicy::exclude);
  search_->build(std::span<const Vec<dim>>(x_.data(), x_.size()), walls, pairs_);
  const std::span<const Vec<dim>> xs(x_.data(), x_.size());
  const std::span<const Real> ps(p_.data(), p_.size());
  const Real scale = pressure_force_scale<dim>(ctx.l0, ctx.gradient.lattice.n0);
  for (Index j = 0; j < walls; ++j)
    total += fluid_pressure_force_on<dim>(j, xs, ps, pairs_.of(j), re, scale, [&](Index i) { return i >= walls; });
  return total;
}

scheme::ProbeInfo wall_force_probe_info() { return scheme::probe_info<WallForceProbe>({"wall_force", {}}); }

template class WallForceProbe<2>;
template class WallForceProbe<3>;

}  // namespace ryushi::fluid
