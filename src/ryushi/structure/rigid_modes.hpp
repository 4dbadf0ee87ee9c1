#pragma once
// The rigid motions a body's prescribed displacement components leave free. A small rigid
// motion u(x) = t + w x (x - c) (c the body's centroid) satisfies u_a(x_i) = 0 at every
// prescribed component a of every particle i only if (t, w) lies in the null space of the
// constraint rows; the body is held when that null space is empty (2D: 2 translations and
// 1 rotation; 3D: 3 and 3). A symmetry plane prescribes u_n on its particles and counts as
// those rows. Checked before any solve, whatever the linear solver: a direct solver finds the
// system singular, an iterative one returns an arbitrary rigid motion.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "ryushi/core/types.hpp"

namespace ryushi::structure {

/// One free rigid motion of a body, in words: "translate along x", "translate along (0.6, 0.8)",
/// "rotate about the point (1, 2)" (2D), "rotate about the axis along z through (0, 0, 1)" (3D).
/// Empty when the prescribed components `fixed[i]` (bit a: u_a prescribed) of the particles
/// `particles` hold the body. The rows are scaled by the body's size, so the test does not
/// depend on the units; a motion counts as free where the constraints resist it less than
/// 1e-10 of the stiffest one.
template <int dim>
std::vector<std::string> free_rigid_motions(std::span<const Vec<dim>> x, std::span<const std::uint8_t> fixed,
                                            std::span<const Index> particles);

}  // namespace ryushi::structure
