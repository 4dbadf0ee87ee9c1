#pragma once
// Planes of mirror symmetry of a static solid (`[boundary.NAME] type = "symmetry"`): a model cut
// by a plane across which body, loads and solution are mirror images (a quarter plate, half a
// beam). The plane is x_a = c, normal to a coordinate axis a. A particle i near it sees, beside
// its bond partners j, their mirror images j', x_j' = x_j - 2 (x_j,a - c) e_a, closer than
// re_ij, carrying the mirrored unknowns of j:
//
//   u_j' = M u_j (M = I - 2 e_a e_a^T),  R_j' = det(M) M R_j (R is a pseudovector; in 2D the
//   scalar R_j' = -R_j),  D_j' = D_j,
//
// so the rows of i are those of the whole (mirrored) body for a mirror-symmetric solution: a
// particle on the plane gets a full neighbourhood (pair rows, no one-sided fit), and u_a = 0 is
// prescribed there. Several planes (distinct axes: a quarter, an eighth) give the images of every
// non-empty set of them (a corner particle also sees the images of the images). Every image
// within re of i is that of a bond partner of i (or of i itself): reflecting a particle of the
// body's side across the plane moves it no closer to any particle on that side. A source on one
// of the planes of the set is its own image there and is skipped (it is already a partner).
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "ryushi/core/types.hpp"
#include "ryushi/kernels/pair_radius.hpp"
#include "ryushi/neighbors/bond_list.hpp"

namespace ryushi::structure {

/// The plane x_axis = position.
struct SymmetryPlane {
  int axis = 0;
  Real position = 0;
};

/// The image of bond partner (or of the particle itself) `source` across a set of planes.
template <int dim>
struct MirrorPartner {
  Index source = -1;
  Vec<dim> dx = Vec<dim>::Zero();  ///< image position - x_i
  Real w = 0;                      ///< MPS weight w(|dx|, re_ij)
  std::uint8_t flips = 0;          ///< bit a: the planes' axes, u_a changes sign
};

/// +1 or -1: component a of u of an image with these flips.
inline Real displacement_sign(std::uint8_t flips, int a) { return (flips >> a) & 1u ? -1.0 : 1.0; }

/// +1 or -1: rotation component c of an image (det M in 2D, det M times M_cc in 3D).
template <int dim>
Real rotation_sign(std::uint8_t flips, int c) {
  const Real det = std::popcount(static_cast<unsigned>(flips)) % 2 ? -1.0 : 1.0;
  return dim == 2 ? det : det * displacement_sign(flips, c);
}

/// The mirror partners of particle i (cleared first). usable(j, b) says whether bond b to j
/// counts; radius_of(k) is particle k's re; a particle is on a plane within 1e-9 re_i.
template <int dim, class RadiusOf, class Usable>
void mirror_partners(Index i, std::span<const Vec<dim>> x, const neighbors::BondList<dim>& bonds,
                     std::span<const SymmetryPlane> planes, RadiusOf&& radius_of, Usable&& usable,
                     std::vector<MirrorPartner<dim>>& out) {
  out.clear();
  if (planes.empty()) return;
  const auto ii = static_cast<std::size_t>(i);
  const Real re_i = radius_of(i), on_plane = 1e-9 * re_i;
  auto add_images = [&](Index j) {
    const Vec<dim>& xj = x[static_cast<std::size_t>(j)];
    for (unsigned set = 1; set < (1u << planes.size()); ++set) {
      Vec<dim> image = xj;
      std::uint8_t flips = 0;
      bool own_image = false;
      for (std::size_t p = 0; p < planes.size(); ++p) {
        if (!((set >> p) & 1u)) continue;
        const int a = planes[p].axis;
        own_image = own_image || std::abs(xj[a] - planes[p].position) < on_plane;
        image[a] = 2 * planes[p].position - xj[a];
        flips = static_cast<std::uint8_t>(flips | (1u << a));
      }
      if (own_image) continue;
      const Vec<dim> dx = image - x[ii];
      const Real w = kernels::pair_weight(dx.norm(), re_i, radius_of(j));
      if (w > 0) out.push_back({j, dx, w, flips});
    }
  };
  add_images(i);
  bonds.for_each_bond(i, [&](Index j, Index b) {
    if (usable(j, b)) add_images(j);
  });
}

}  // namespace ryushi::structure
