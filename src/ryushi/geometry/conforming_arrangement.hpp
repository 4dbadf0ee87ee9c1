#pragma once
// Boundary-conforming particle arrangements of 2D shapes (body key arrangement = "conforming"):
// particles lie on every edge and arc, each boundary particle knows the outward normal of the
// shape there (field::BoundaryNormal, the sum of the two edges' normals at a corner) and every
// particle its place (field::BoundaryPlace: inside, edge, corner). Every spacing is at most l0:
// a length L is cut into ceil(L / l0) equal intervals.
//
//   rectangle, convex quadrilateral (polygon of 4 vertices): a mapped grid, the bilinear image
//       of an (n_s + 1) x (n_t + 1) grid of the unit square, n_s, n_t from the longer of each
//       pair of opposite edges;
//   other polygons: a row on every edge (its vertices the corners), and inside the lattice
//       points (square, the body's lattice_offset) farther than l0/2 from every edge;
//   annulus: a polar grid, rings r_k = a + k (b - a)/n_r on the two arcs and between them, each
//       ring cut into ceil(arc / l0) equal arcs (a sector: its two radial edges are rows too,
//       their ends corners);
//   circle: rings r_k = R (1 - k/n_r), k < n_r, and one particle at the centre.
//
// field::Spacing of a particle is the square root of the area of its cell (the product of its
// two local spacings), so that re_i = (re/l0) spacing_i.
#include <limits>

#include "ryushi/geometry/particle_batch.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::geometry {

/// The particles of a conforming arrangement of `shape` at spacing l0 (all of kind `kind`).
/// Throws InputError for a shape that has none (3D shapes, lines, half spaces);
/// ParticleLimitError past `limit` particles.
ParticleBatch<2> conforming_particles(const io::ShapeSpec& shape, Kind kind, Real l0, const Vec<2>& lattice_offset,
                                      std::size_t limit = std::numeric_limits<std::size_t>::max());

}  // namespace ryushi::geometry
