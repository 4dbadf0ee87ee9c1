#include "ryushi/geometry/half_space.hpp"

#include <cmath>

#include "ryushi/core/error.hpp"

namespace ryushi::geometry {

template <int dim>
HalfSpace<dim>::HalfSpace(const Vec<dim>& point, const Vec<dim>& normal) : point_(point) {
  const Real len = normal.norm();
  if (!point.allFinite() || !std::isfinite(len) || !(len > 0))
    throw InputError("half_space: normal must be a non-zero vector");
  normal_ = normal / len;
}

template class HalfSpace<2>;
template class HalfSpace<3>;

}  // namespace ryushi::geometry
