#include "ryushi/geometry/ball.hpp"

#include <cmath>

#include "ryushi/core/error.hpp"

namespace ryushi::geometry {

template <int dim>
Ball<dim>::Ball(const Vec<dim>& center, Real radius) : center_(center), radius_(radius) {
  if (!center.allFinite() || !std::isfinite(radius) || !(radius > 0))
    throw InputError(std::string(name()) + ": radius must be > 0");
}

template class Ball<2>;
template class Ball<3>;

}  // namespace ryushi::geometry
