#pragma once
// Region<dim>: a selection of particles for boundary conditions and probes. A particle is in
// the region when all of the given filters hold:
//   shape   signed_distance(x) <= tolerance          (no shape: everywhere)
//   bodies  its body id is one of the named bodies   (none named: any body)
//   kinds   its kind is one of the listed kinds       (none listed: any kind)
// A line shape selects the points within `tolerance` of its segment. Pass tolerance = 1e-9 l0
// (as particle generation does) so particles generated on a region's boundary are selected.
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/geometry/shape.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::geometry {

/// Body name -> body id (its index in case.bodies), the map Region resolves names with.
std::map<std::string, int> body_ids(const io::CaseSpec& spec);

template <int dim>
class Region {
 public:
  /// Throws InputError starting with spec.source.where() for a shape that is invalid in `dim`
  /// dimensions or a body name that is not in `body_ids`.
  Region(const io::RegionSpec& spec, const std::map<std::string, int>& body_ids, Real tolerance = 0);

  bool contains(const Vec<dim>& x, Kind kind, int body) const;
  /// Local particles in the region, in increasing index order.
  std::vector<Index> select(const ParticleStore<dim>& store) const;

  const Shape<dim>* shape() const { return shape_.get(); }
  const io::SourceRef& source() const { return source_; }

 private:
  std::shared_ptr<const Shape<dim>> shape_;  // null: no shape filter
  std::vector<int> bodies_;                  // empty: any body
  std::array<bool, kind_count> kinds_{};     // all true when no kind filter
  Real tolerance_;
  io::SourceRef source_;
};

extern template class Region<2>;
extern template class Region<3>;

}  // namespace ryushi::geometry
