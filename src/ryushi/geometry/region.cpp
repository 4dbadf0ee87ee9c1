#include "ryushi/geometry/region.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "ryushi/core/error.hpp"
#include "ryushi/core/parallel.hpp"

namespace ryushi::geometry {

std::map<std::string, int> body_ids(const io::CaseSpec& spec) {
  std::map<std::string, int> ids;
  for (std::size_t i = 0; i < spec.bodies.size(); ++i) ids.emplace(spec.bodies[i].name, static_cast<int>(i));
  return ids;
}

template <int dim>
Region<dim>::Region(const io::RegionSpec& spec, const std::map<std::string, int>& body_ids, Real tolerance)
    : tolerance_(tolerance), source_(spec.source) {
  if (spec.shape) shape_ = make_shape<dim>(*spec.shape, spec.source);
  for (const auto& name : spec.bodies) {
    const auto it = body_ids.find(name);
    if (it == body_ids.end()) {
      std::string known;
      for (const auto& [n, id] : body_ids) known += (known.empty() ? "" : ", ") + n;
      throw InputError(fmt::format("{}: region names body '{}', which does not exist (bodies: {})",
                                   spec.source.where(), name, known.empty() ? "none" : known));
    }
    bodies_.push_back(it->second);
  }
  kinds_.fill(spec.kinds.empty());
  for (Kind k : spec.kinds) kinds_[static_cast<std::size_t>(k)] = true;
}

template <int dim>
bool Region<dim>::contains(const Vec<dim>& x, Kind kind, int body) const {
  if (!kinds_[static_cast<std::size_t>(kind)]) return false;
  if (!bodies_.empty() && std::find(bodies_.begin(), bodies_.end(), body) == bodies_.end()) return false;
  return !shape_ || shape_->signed_distance(x) <= tolerance_;
}

template <int dim>
std::vector<Index> Region<dim>::select(const ParticleStore<dim>& store) const {
  const Index n = store.local_count();
  const auto& x = store.template get<field::Position>();
  const auto& kind = store.template get<field::ParticleKind>();
  const auto& body = store.template get<field::Body>();
  std::vector<std::uint8_t> in(static_cast<std::size_t>(n));
  parallel_for(n, [&](Index i) { in[static_cast<std::size_t>(i)] = contains(x[i], kind[i], body[i]); });
  std::vector<Index> selected;
  for (Index i = 0; i < n; ++i)
    if (in[static_cast<std::size_t>(i)]) selected.push_back(i);
  return selected;
}

template class Region<2>;
template class Region<3>;

}  // namespace ryushi::geometry
