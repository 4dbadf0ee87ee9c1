#pragma once
// Shapes and regions of a case file: [bodies.NAME.shape], region = { shape, bodies, kinds }.
//
//   type = "rectangle" (2D) | "box" (3D):  min, max                  (m; min < max)
//   type = "polygon"   (2D):               vertices = [[x, y], ...]  (m; >= 3, simple)
//   type = "circle"    (2D) | "sphere" (3D): center, radius          (m; radius > 0)
//   type = "annulus"   (2D):               center, inner_radius, outer_radius (0 < inner < outer),
//                                          angles = [start, end] (degrees; a sector; default: whole)
//   type = "cylinder"  (3D):               center (base), axis (direction, -), radius, height,
//                                          inner_radius (default 0: solid; 0 <= inner < radius)
//   type = "half_space":                   point (m), normal (-): (x - point) . normal >= 0
//   type = "line":                         start, end (m; start != end)
#include <string>
#include <vector>

#include "ryushi/io/case_spec.hpp"
#include "ryushi/io/toml_table_reader.hpp"

namespace ryushi::io {

/// The case-file name of a shape's type in `dimension` ("rectangle" or "box" for a BoxShape).
std::string shape_type(const ShapeSpec& shape, int dimension);

/// Read a shape table (and finish() it). Throws InputError for a wrong key, a shape of the other
/// dimension or a degenerate shape.
ShapeSpec read_shape(TableReader& table, int dimension);

/// One named edge of a 2D shape: its spec and the piece (LineShape or ArcShape) a region
/// selects it by.
struct ShapeEdge {
  EdgeSpec spec;
  ShapeSpec piece;
};

/// The named edges of a shape (2D; none in 3D):
///   rectangle  "xmin", "xmax", "ymin", "ymax"
///   polygon    "0" .. "n-1": edge i runs from vertex i to vertex i + 1 (the last back to 0)
///   circle     "boundary"
///   annulus    "inner", "outer"; a sector also "start", "end" (its radial edges at the start
///              and end angles)
std::vector<ShapeEdge> shape_edges(const ShapeSpec& shape, int dimension);

/// Read a region table: optional shape, bodies (each must be one of `bodies`), kinds; at least
/// one of them; or `edge` (a name of shape_edges) with exactly one body. A "line" shape encloses
/// nothing and is refused.
RegionSpec read_region(TableReader& table, int dimension, const std::vector<BodySpec>& bodies);

}  // namespace ryushi::io
