#include "ryushi/geometry/line_segment.hpp"

#include "ryushi/core/error.hpp"

namespace ryushi::geometry {

template <int dim>
LineSegment<dim>::LineSegment(const Vec<dim>& start, const Vec<dim>& end) : start_(start), end_(end) {
  if (!start.allFinite() || !end.allFinite() || !((end - start).norm() > 0))
    throw InputError("line: start and end must be distinct finite points");
}

template class LineSegment<2>;
template class LineSegment<3>;

}  // namespace ryushi::geometry
