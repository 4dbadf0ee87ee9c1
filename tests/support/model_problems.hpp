#pragma once
// Model linear systems with known structure, for the linsolve tests and benchmarks (the
// linear-algebra counterpart of the brute-force neighbour oracle). All on the unit square or a
// unit lattice, all in the row-major SparseMatrix of sparse_matrix.hpp.
#include "ryushi/core/types.hpp"
#include "ryushi/linsolve/sparse_matrix.hpp"

namespace ryushi::linsolve {

/// -Laplacian by the 5-point stencil on an n x n grid of interior points of the unit square,
/// h = 1/(n+1), zero Dirichlet values outside: (4 u_ij - u_i+-1,j - u_i,j+-1) / h^2. SPD;
/// eigenvalues (4/h^2) (sin^2(pi k h/2) + sin^2(pi l h/2)), k, l = 1..n. Row = i + n j.
SparseMatrix poisson_2d(int n);

/// Smallest eigenvalue of poisson_2d(n): (8/h^2) sin^2(pi h/2).
Real poisson_2d_min_eigenvalue(int n);

/// -Laplacian with Neumann (zero-flux) walls on an n x n grid: singular (constants in the
/// null space).
SparseMatrix neumann_poisson_2d(int n);

/// -Laplacian + (a, b) . grad by central differences, same grid as poisson_2d; the cell Peclet
/// number |a| h / 2 sets how non-symmetric it is.
SparseMatrix convection_diffusion_2d(int n, Real a, Real b);

/// A u-R-D shaped block system by finite differences (method.md eq. 5, 6), 4 unknowns per
/// node (u, v, R, D), row/column 4 k + c for node k = i + nx j, zero values outside the grid
/// (spacing 1):
///   2 mu L u + mu dy R + lambda dx D = b_u,   2 mu L v - mu dx R + lambda dy D = b_v,
///   R - (dx v - dy u) = b_R,                  D - (dx u + dy v) = b_D,
/// L the 5-point Laplacian, dx, dy central differences. Non-symmetric, regular.
SparseMatrix urd_block_2d(int nx, int ny, Real mu, Real lambda);

/// The MPS static-solid system (method.md eq. 10, 11) of an nx x ny lattice beam (spacing 1,
/// re = 2.1, w = re/r - 1, 12 neighbours inside), 4 unknowns per particle as urd_block_2d.
/// Particles with ix < clamped_columns are clamped (identity rows: u = v = R = D = 0); the
/// other sides are free surfaces. Non-symmetric, about 39 non-zeros per momentum row. With
/// clamped_columns = 0 the body is free: rigid translations and the rigid rotation are in the
/// null space (the matrix is singular).
SparseMatrix urd_mps_cantilever_2d(int nx, int ny, Real mu, Real lambda, int clamped_columns = 2);

/// Right-hand side of urd_mps_cantilever_2d for a body force (0, -g) on the free particles.
Vector urd_mps_gravity_2d(int nx, int ny, Real g, int clamped_columns = 2);

}  // namespace ryushi::linsolve
