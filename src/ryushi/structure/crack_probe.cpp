#include "ryushi/structure/crack_probe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "ryushi/core/error.hpp"
#include "ryushi/structure/solid_fields.hpp"

namespace ryushi::structure {

template <int dim>
CrackLengthProbe<dim>::CrackLengthProbe(const io::ProbeSpec& spec, const scheme::ProbeSetup& setup)
    : name_(spec.name), region_(spec.region, setup.body_ids, 1e-9 * setup.l0) {
  const std::string where = fmt::format("{}: probe '{}'", spec.source.where(), spec.name);
  if constexpr (dim == 3) {
    throw InputError(where + ": type 'crack_length' is 2D only (a 3D crack's front is not one length)");
  } else {
    const auto it = spec.options.find("crack");
    const std::string crack = it == spec.options.end() ? "" : it->second;
    std::vector<std::string> known;
    const io::CrackSpec* found = nullptr;
    for (std::size_t b = 0; setup.spec && b < setup.spec->bodies.size(); ++b)
      for (const auto& c : setup.spec->bodies[b].cracks) {
        known.push_back(c.name);
        if (c.name != crack) continue;
        if (found) throw InputError(fmt::format("{}: key 'crack': two bodies have a crack '{}'; rename one", where, crack));
        found = &c;
      }
    if (!found)
      throw InputError(fmt::format("{}: key 'crack': no crack '{}' (the cracks of the bodies: {})", where, crack,
                                   known.empty() ? "none" : fmt::format("{}", fmt::join(known, ", "))));
    const Vec<2> a(found->points[0][0], found->points[0][1]), b(found->points[1][0], found->points[1][1]);
    from_ = a;
    initial_ = (b - a).norm();
    direction_ = (b - a) / initial_;
    width_ = scheme::probe_number(spec, "width", 1.5 * setup.l0);
    if (!(width_ > 0)) throw InputError(fmt::format("{}: key 'width' must be > 0 (got {})", where, width_));
  }
}

template <int dim>
double CrackLengthProbe<dim>::length(const ParticleStore<dim>& particles) const {
  if constexpr (dim == 3) {
    return 0;
  } else {
    Real lo = 0, hi = initial_;
    if (!particles.template has<field::Ruptured>()) return hi - lo;
    const auto& x = particles.template get<ryushi::field::Position>();
    const auto& ruptured = particles.template get<field::Ruptured>();
    const Vec<2> normal(-direction_[1], direction_[0]);
    for (const Index k : region_.select(particles)) {
      const auto i = static_cast<std::size_t>(k);
      if (ruptured[i] != 1) continue;
      const Vec<2> d = x[i] - from_;
      if (std::abs(d.dot(normal)) > width_) continue;
      lo = std::min(lo, d.dot(direction_));
      hi = std::max(hi, d.dot(direction_));
    }
    return hi - lo;
  }
}

scheme::ProbeInfo crack_length_probe_info() {
  using V = io::KeySchema::Value;
  return scheme::probe_info<CrackLengthProbe>(
      {"crack_length",
       {{"crack", V::string, io::dims::none, true, {}, ""}, {"width", V::number, io::dims::length, false, {}, ""}}});
}

template class CrackLengthProbe<2>;
template class CrackLengthProbe<3>;

}  // namespace ryushi::structure
