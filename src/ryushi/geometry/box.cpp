#include "ryushi/geometry/box.hpp"

#include "ryushi/core/error.hpp"

namespace ryushi::geometry {

template <int dim>
Box<dim>::Box(const Vec<dim>& min, const Vec<dim>& max) : min_(min), max_(max) {
  if (!min.allFinite() || !max.allFinite() || !(min.array() < max.array()).all())
    throw InputError(std::string(name()) + ": min must be below max on every axis");
}

template <int dim>
Real Box<dim>::signed_distance(const Vec<dim>& x) const {
  const Vec<dim> q = (min_ - x).cwiseMax(x - max_);
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

template <int dim>
Real Box<dim>::layer_distance(const Vec<dim>& x) const {
  return (min_ - x).cwiseMax(x - max_).maxCoeff();
}

template class Box<2>;
template class Box<3>;

}  // namespace ryushi::geometry
