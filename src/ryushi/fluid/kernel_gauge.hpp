#pragma once
// The kernel wave gauge of the `surface_elevation` probe (method = "kernel"): where the fluid's
// kernel sum on a vertical line falls to half its value inside the water, the threshold of
// the SPH wave gauges (e.g. DualSPHysics' MeasureTool). Along the line q + z e,
//
//   S(z)  = sum_j W(|x_j - (q + z e)| / R),   W(s) = (1 - s)^4 (1 + 4 s) for s < 1 (Wendland C2),
//   S_ref = the mean of S at the line's points at least R inside the water's column (whose
//           kernel the floor and the surface do not cut; the largest S where the column is
//           shallower than 2R),
//   eta   = the highest z with S(z) = S_ref / 2,
//
// over the fluid particles j within R of the line. S is continuous in the particles'
// positions, so eta moves by fractions of a spacing (the highest-particle reading moves in
// whole rows where the surface tilts); a drop above the surface (S well below S_ref / 2) is
// not read as the surface; and a vertical wall that cuts the kernel cuts S and S_ref alike,
// so a gauge on the water's edge at a wall reads the elevation there. On a flat resting layer
// eta sits within a fraction of a spacing of the cells' top (tests/unit/fluid/kernel_gauge_test.cpp).
#include <vector>

#include "ryushi/core/types.hpp"

namespace ryushi::fluid {

/// A fluid particle seen from the gauge's line: its squared distance from the line and its
/// height along it.
struct GaugeParticle {
  Real horizontal2;
  Real height;
};

/// eta (m) of the particles `near` (those within `radius` of the line) for the kernel radius
/// `radius`, S sampled every `step` and the crossing found by bisection; NaN when `near` is
/// empty.
double kernel_surface_height(const std::vector<GaugeParticle>& near, Real radius, Real step);

}  // namespace ryushi::fluid
