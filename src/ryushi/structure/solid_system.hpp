#pragma once
// The static u-R-D system of a thick elastic solid (method.md section 3, seed equations (6),
// (10), (11); Chikazawa, Koshizuka & Oka 2001), assembled from the persistent bond list of the
// reference configuration.
//
// Unknowns per particle (6): u (dim), R (1 in 2D, 3 in 3D), D: 4 in 2D, 7 in 3D, in that order.
// For a bond i-j: r = |x_j - x_i|, t = (x_j - x_i)/r, s = (-t_y, t_x) (2D), w = re/r - 1, and
// n_i = sum_j w_ij over the bonds of i (the particle's own number density). Rows of i:
//
//   R_i - d/n_i sum_j ((u_j - u_i).s)/r w = 0          2D, (10)
//   R_i - d/n_i sum_j (t x (u_j - u_i))/r w = 0         3D, R = curl u
//   D_i - d/n_i sum_j ((u_j - u_i).t)/r w = 0           (10)
//   2d/n0 sum_j w [ 2mu (u_j - u_i)/r^2 + mu ROT_ij/r + lambda (D_i + D_j)/2 t/r ] = -f_i   (11)
//     ROT_ij = -(R_i + R_j)/2 s (2D),  t x (R_i + R_j)/2 (3D),
//
// (the factor d/n_i is the seed's form; RotationDivergenceForm below replaces d/n_i w t/r by a
// corrected weight q_ij that is exact at free surfaces too), the discrete form of
// 2mu lap u + mu curl R + lambda grad D = -f (5), which with R = curl u,
// D = div u is the Navier equation mu lap u + (lambda + mu) grad div u = -f (4). Every pair term
// of (11) is antisymmetric in i, j, so internal forces sum to zero (momentum is conserved), and
// for a linear field u = A x the pair force is w/r sigma t (sigma from Hooke's law): an interior
// particle of the lattice has zero residual. A free-surface particle has fewer bonds and no
// other treatment. f is a force per volume (N/m^3): gravity rho g, or a traction force F_i
// spread over the particle's volume l0^dim.
//
// Surface treatment (SurfaceTreatment below). `springs` is the seed's: every particle has row
// (11), a free-surface particle simply has fewer springs, and a traction enters as the force
// F_i / l0^dim. The row then enforces sigma . n = 0 only to O(l0) (its truncated sums leave
// O(1) consistency errors in the outer rows), and the solution converges at first order.
// `traction` makes the near-surface rows consistent: with m_i = sum_j w dx/r^2 (zero on a full
// lattice neighbourhood) and n_i the outward normal (minus the sum of the unit bond vectors of
// the nearest shell, bonds < 1.5 x the particle's shortest; -m_i/|m_i| if that sum vanishes),
//   - full neighbourhood (|m_i| re / n_i < 1e-8): row (11) as above;
//   - a surface particle (a traction boundary acts on it, or no bond lies within 60 degrees of
//     n_i): the traction condition sigma_i . n = t_i with the quadratic-fit gradient
//     (operators/local_fit.hpp),
//       lambda D_i n + 2 mu sum_j (u_j - u_i)(g_j . n) - mu R_i n_perp = t       (2D, n_perp = (-n_y, n_x))
//       lambda D_i n + 2 mu sum_j (u_j - u_i)(g_j . n) - mu R_i x n     = t       (3D),
//     (t = 0 on a free surface), since sigma n = lambda D n + 2 mu grad u n - mu (curl u) x n;
//   - otherwise (truncated, not outermost): (5) with quadratic-fit derivatives,
//       2 mu lap u + mu curl R + lambda grad D = -f;
//   and the R and D rows (10) of every truncated particle use the quadratic fit.
// The fits of these rows are quadratic over the particle's bonds (surface_fit_order = 2, the
// default) or cubic (3) over its extended neighbourhood (its bonds and its partners' bonds
// closer than re_i + its shortest bond; bond_neighbourhood.hpp: a face particle's own bonds at
// re = 2.1 or 3.0 l0 lie on three lattice lines and do not determine a cubic), quadratic where
// that is singular. Both treatments are exact for linear fields; `traction` is exact for
// quadratic fields at every row and, with cubic fits, for cubic fields at every near-surface
// row; with form = cubic as well, at every row, so a cubic solution (the Timoshenko
// cantilever) is reproduced to round-off. Cubic fits are not the default: on a smooth field
// both converge at second order (the interior rows' O(l0^2) error dominates), and where a
// traction face meets a free face with incompatible data (a uniform end shear on a clamped
// beam) the cubic rows converge more slowly and make the beam more flexible
// (validation/cantilever/README.md has the measurements).
//
// Symmetry planes (`symmetry`): a particle near one has, beside its bonds, the mirror images of
// its partners (symmetry_planes.hpp) in every sum above, so its rows are those of the whole
// mirrored body; particles on the plane get full neighbourhoods. (The extended neighbourhood of
// the cubic fits does not include images.)
//
// Non-uniform spacing: with per-particle radii re_i (`radius`), a bond uses re_ij =
// (re_i + re_j)/2 in w (symmetric pair weights); n0 is the same for every particle (w is
// scale-free, so n0 depends only on re_i / l_i).
//
// Several materials (moduli that differ from particle to particle: bodies bonded across an
// interface, later yielded particles): the seed's springs, each with its own constants. A bond's
// moduli are the harmonic means mu_ij = 2 mu_i mu_j / (mu_i + mu_j) (lambda_ij alike), those of
// two half-springs in series, and every term of (11) takes them (not mu_i): each bond term is
// then w/r^2 sigma_ij dx for a uniform strain, so layers of one nu side by side under a uniform
// strain are exact at every pair row, and the flux of a series bar through an interface midway
// between particles is exact. A fit row whose partners differ in moduli takes the same bond
// form with the fit's Laplacian weight l_e in place of 2d/n0 w/r^2 (exact for linear u); where
// they agree it is the fit row above. A traction row keeps the particle's own moduli, and at a
// bonded interface its gradient comes from its own body's partners (`body`). Rows whose fits
// cross an interface near a free face keep an O(1) residual: first order there
// (tests/unit/structure/two_materials_test.cpp). Why not the divergence of the particle
// stresses: the strain of a particle is not an unknown (only R and D are), and the wider
// two-step stencil has zero-energy modes the springs suppress.
//
// Prescribed displacement: the momentum row of each prescribed component a of u_i is replaced
// by u_i,a = g_a (the R and D rows stay). Momentum rows are scaled by -re^2/(2 mu_i) (so that
// every row has a positive diagonal, as algebraic multigrid wants) and traction
// rows by re/(2 mu_i), so every row of the system is of order one.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "ryushi/linsolve/sparse_matrix.hpp"
#include "ryushi/neighbors/bond_list.hpp"
#include "ryushi/structure/symmetry_planes.hpp"

namespace ryushi::structure {

using SparseMatrix = linsolve::SparseMatrix;  ///< row-major
using DenseVector = linsolve::Vector;

/// How the R and D rows (10) turn the bond differences into a gradient:
///   mps        the seed's d/n_i sum_j ... w/r (exact for linear u at interior particles);
///   corrected  d/n_i replaced by the inverse of sum_j w (x_j - x_i)(x_j - x_i)^T / r^2, the
///              corrected MPS gradient: identical on the interior of the lattice (where that
///              sum is n_i/d I), and exact for linear u at free-surface particles too;
///   quadratic  the linear part of a weighted least-squares fit of u_j - u_i by linear and
///              quadratic terms (weights w/r^2): on the interior of the lattice the odd moments
///              vanish and it equals the other two; at free surfaces and corners it is exact
///              for quadratic u (pure bending), which removes the O(l0) surface error of the
///              other forms (falls back to corrected where the fit is singular);
///   cubic      the linear part of a cubic fit (operators/local_fit.hpp): exact for cubic u at
///              every particle, interior ones included (where it differs from the seed's form by
///              the O(l0^2) third-order bias); falls back to quadratic where singular. Applies
///              to the particles with a full neighbourhood; see surface_fit_order for the others.
enum class RotationDivergenceForm { mps, corrected, quadratic, cubic };

/// Rows of the particles near a free surface or a traction boundary (see the file comment).
enum class SurfaceTreatment { springs, traction };

/// Unknowns of one particle in the system vector.
template <int dim>
struct SolidBlock {
  static constexpr int rotation_components = dim == 2 ? 1 : 3;
  static constexpr int size = dim + rotation_components + 1;  ///< 4 in 2D, 7 in 3D
  static constexpr int u(int a) { return a; }
  static constexpr int rotation(int c) { return dim + c; }
  static constexpr int divergence = dim + rotation_components;
};

template <int dim>
struct SolidSystemInput {
  std::span<const Vec<dim>> x;            ///< reference positions (indexed like the bond list)
  const neighbors::BondList<dim>* bonds = nullptr;  ///< bonds of the solid; broken ones skipped
  std::vector<Index> unknown;             ///< particle -> block number, -1 if not in the system
  std::vector<Real> mu, lambda;           ///< per particle, Pa (bonds: their harmonic means, above)
  std::vector<Vec<dim>> body_force;       ///< per particle, N/m^3 (empty: none)
  std::vector<std::uint8_t> fixed;        ///< per particle: bit a set = component a prescribed
  std::vector<Vec<dim>> fixed_value;      ///< per particle: the prescribed displacement, m
  /// surface = traction: per particle, the outward unit normal of the traction boundary acting
  /// on it (zero: none; the particle may still be a free surface) and the traction, Pa.
  /// surface = springs: unused (tractions come as body_force).
  std::vector<Vec<dim>> traction_normal, traction;
  /// surface = traction: where each particle lies in its body's shape (field::BoundaryPlace;
  /// empty: unknown for all) and the shape's outward normal there (field::BoundaryNormal). On an
  /// edge or corner: the traction row with that normal (t = 0 unless a traction boundary acts);
  /// inside: the fit row wherever its neighbourhood is truncated or off the lattice (a
  /// conforming arrangement is not the lattice); unknown: detected from its bonds as above.
  std::vector<std::uint8_t> boundary_place;
  std::vector<Vec<dim>> boundary_normal;
  /// Per particle: its body (empty: all one). Where a traction row's bonds reach another body
  /// (two bodies bonded across their interface, meeting a surface), its gradient comes from the
  /// partners of its own body only: one-sided, exact for a displacement kinked at the interface
  /// (the R and D rows keep every partner: one-sided they made a layered plate 5x worse).
  std::vector<std::int32_t> body;
  std::vector<Real> radius;               ///< per particle re_i, m (empty: re for all)
  Real re = 0;                            ///< m
  /// re_i of particle i (radius, or re where radius is empty).
  Real radius_of(Index i) const { return radius.empty() ? re : radius[static_cast<std::size_t>(i)]; }
  Real n0 = 0;                            ///< of the reference lattice at re
  RotationDivergenceForm form = RotationDivergenceForm::quadratic;
  SurfaceTreatment surface = SurfaceTreatment::springs;
  /// Planes of mirror symmetry (distinct axes; symmetry_planes.hpp): the particles near one
  /// also see their partners' images. The caller prescribes u_axis = 0 on the plane's particles.
  std::vector<SymmetryPlane> symmetry;
  int surface_fit_order = 2;  ///< fits of the traction and fit rows: 2 (quadratic) or 3 (cubic; see above)
  /// A particle without a bond, or whose bonds do not span the basis, is a DomainError; with
  /// this set (a body that fractures) it is listed in SolidSystem::degenerate instead.
  bool list_degenerate = false;
};

/// What kind of momentum row each particle got (for output and tests).
enum class SolidRow : std::uint8_t { pair, fit, traction };

struct SolidSystem {
  SparseMatrix matrix;
  DenseVector rhs;
  std::vector<Index> particle_of;  ///< block number -> particle (follows the particles' reordering)
  std::vector<SolidRow> row_kind;  ///< per block
  /// Per block: the factor its momentum rows take a force per volume by, or its traction rows
  /// a traction by (external_load_rhs), and its prescribed components (bit a).
  std::vector<Real> load_scale;
  std::vector<std::uint8_t> prescribed;
  /// Per block: the outward unit normal of its traction row (zero for the other rows; 2D: z = 0).
  std::vector<std::array<Real, 3>> normal;
  /// With SolidSystemInput::list_degenerate: the particles whose rows are undefined (no bond, or
  /// bonds that do not span the basis); the system is then not to be solved.
  std::vector<Index> degenerate;
};

/// Block numbers for the particles with in_system[i] true, in index order (-1 for the others).
std::vector<Index> number_unknowns(const std::vector<bool>& in_system);

/// The input of one homogeneous body over every particle of x: each particle an unknown, the
/// same mu and lambda (Pa), zero body force, nothing prescribed, radius re (m) and n0. Callers
/// then set the loads, prescribed components, form and surface treatment. x and bonds are
/// referenced and must outlive the input.
template <int dim>
SolidSystemInput<dim> homogeneous_solid_input(std::span<const Vec<dim>> x, const neighbors::BondList<dim>& bonds,
                                              Real mu, Real lambda, Real re, Real n0);

/// Assemble (6), (10), (11) with the prescribed rows. Each particle writes only its own rows
/// (deterministic for any thread count). Throws DomainError naming a particle of the system
/// that has no bond.
template <int dim>
SolidSystem assemble_solid_system(const SolidSystemInput<dim>& in);

/// The right-hand side, in the layout of sys.rhs, that adds the external force F_i (N, per unit
/// thickness in 2D) of each particle i of the system: F_i / h_i^dim on a momentum row, F_i /
/// h_i^(dim-1) (a traction over the particle's face) on a traction row, h_i = spacing[i] (l0
/// when empty). A prescribed component takes nothing (its support carries it). `applied` gets
/// the sum of F over the free components, `on_supports` over the prescribed ones.
template <int dim>
DenseVector external_load_rhs(const SolidSystem& sys, std::span<const Vec<dim>> force, std::span<const Real> spacing,
                              Real l0, Vec<dim>* applied = nullptr, Vec<dim>* on_supports = nullptr);

/// The right-hand side, in the layout of sys.rhs, that the loads give as the assembly does: a
/// prescribed component its value, a traction row its traction (surface = traction), a momentum
/// row its force per volume (N/m^3; surface = springs: with the tractions' forces in it). Spans
/// indexed by particle; an empty one is zero. Linear in the loads: the static solid scales each
/// boundary's part by its load history.
template <int dim>
DenseVector load_rhs(const SolidSystem& sys, std::span<const Vec<dim>> fixed_value, std::span<const Vec<dim>> traction,
                     std::span<const Vec<dim>> body_force);

/// The system vector of the fields u, R, D of the particles (R: Real in 2D, Vec<3> in 3D).
template <int dim, class RotationT>
DenseVector pack_unknowns(const std::vector<Index>& particle_of, std::span<const Vec<dim>> u,
                          std::span<const RotationT> rotation, std::span<const Real> divergence) {
  using B = SolidBlock<dim>;
  DenseVector v(static_cast<Eigen::Index>(particle_of.size()) * B::size);
  for (std::size_t k = 0; k < particle_of.size(); ++k) {
    const auto i = static_cast<std::size_t>(particle_of[k]);
    const Eigen::Index o = static_cast<Eigen::Index>(k) * B::size;
    for (int a = 0; a < dim; ++a) v[o + B::u(a)] = u[i][a];
    if constexpr (dim == 2) v[o + B::rotation(0)] = rotation[i];
    else for (int c = 0; c < 3; ++c) v[o + B::rotation(c)] = rotation[i][c];
    v[o + B::divergence] = divergence[i];
  }
  return v;
}

}  // namespace ryushi::structure
