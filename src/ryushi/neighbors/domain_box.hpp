#pragma once
// DomainBox<dim>: the axis-aligned box particles must stay in, and what the neighbour search
// does with a particle that leaves it (OutsidePolicy).
//
// A position x is inside when min_k <= x_k <= max_k for every component k (closed box). A NaN
// component compares false, so a NaN position is never inside.
#include <fmt/format.h>

#include <string>

#include "ryushi/core/types.hpp"

namespace ryushi::neighbors {

template <int dim>
struct DomainBox {
  Vec<dim> min = Vec<dim>::Zero();
  Vec<dim> max = Vec<dim>::Ones();

  bool contains(const Vec<dim>& x) const {
    for (int k = 0; k < dim; ++k)
      if (!(x[k] >= min[k] && x[k] <= max[k])) return false;
    return true;
  }
};

/// What a neighbour search does with a particle outside the box (or with a NaN coordinate).
enum class OutsidePolicy {
  error,    ///< throw DomainError naming the particle, its position and the box
  exclude,  ///< the particle gets no neighbours and is nobody's neighbour; reported by excluded()
};

/// "(1.2, -0.4)"
template <int dim>
std::string format_point(const Vec<dim>& x) {
  std::string s = "(";
  for (int k = 0; k < dim; ++k) s += fmt::format("{}{}", k ? ", " : "", x[k]);
  return s + ")";
}

/// "[0, 1]x[0, 1]"
template <int dim>
std::string format_box(const DomainBox<dim>& box) {
  std::string s;
  for (int k = 0; k < dim; ++k) s += fmt::format("{}[{}, {}]", k ? "x" : "", box.min[k], box.max[k]);
  return s;
}

}  // namespace ryushi::neighbors
