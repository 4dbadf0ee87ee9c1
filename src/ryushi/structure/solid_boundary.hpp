#pragma once
// Boundary conditions of a static solid from [boundary.NAME] specs (docs/case-format.md):
//
//   type = "displacement"  prescribed u on the region's solid particles: `value` (m, default 0)
//                          or `function` = "timoshenko" | "kirsch" (references.md 1.1, 2.2);
//                          `components` = "all" | "x" | "y" | "z" | "xy" | "xz" | "yz".
//   type = "traction"      traction t (Pa) on a face with outward normal n: a flat face (`normal`)
//                          or a curved one, n radial to `center` (`normal_from` =
//                          "radial_inward" | "radial_outward"; 3D: about the line through
//                          `center` along `axis` if given); t = `value` or sigma_exact . n
//                          (`function`), minus `pressure` n. Springs forces by
//                          traction_load.hpp (flat) or t(x_i) l0^(dim-1) (curved).
//   type = "symmetry"      a plane of mirror symmetry through the region's particles, normal to a
//                          coordinate axis (`normal`: the outward normal of the cut face): u_n = 0
//                          on them, and the solver adds the mirror images of the bonds that
//                          reach across (symmetry_planes.hpp). Every solid particle on the plane
//                          must be selected, none may lie beyond it.
//
// Function keys: timoshenko: load P (N/m), length L, depth D (m); E, nu and plane from the
// material of the region's body. kirsch: stress (Pa), radius (m). Both are 2D only.
// hydrostatic (traction only, 2D and 3D): density (kg/m^3), level (m): the pressure of a liquid
// at rest whose surface is at height `level` along -gravity, p = density |g| max(0, level - h).
#include <map>
#include <string>
#include <vector>

#include "ryushi/core/particle_store.hpp"
#include "ryushi/io/case_schema.hpp"
#include "ryushi/io/case_spec.hpp"
#include "ryushi/structure/elastic_constants.hpp"
#include "ryushi/structure/symmetry_planes.hpp"

namespace ryushi::structure {

/// The keys of the boundary types "displacement", "traction" and "symmetry".
std::vector<io::TypeSchema> solid_boundary_schemas();

/// What the boundary conditions do to the solid's particles (indexed by particle).
template <int dim>
struct SolidLoads {
  std::vector<std::uint8_t> fixed;       ///< bit a: component a prescribed
  std::vector<Vec<dim>> fixed_value;     ///< m
  std::vector<Vec<dim>> body_force;      ///< N/m^3: gravity
  /// Tractions for the surface treatment "springs": F_i / l0^dim (N/m^3), F_i the integral of
  /// t over the particle's tributary face (traction_load.hpp).
  std::vector<Vec<dim>> traction_force;
  /// For "traction": the outward unit normal n and traction t (Pa) at the particle, zero where
  /// no traction boundary acts. A particle on several traction faces (a corner) gets
  /// n = N/|N|, t = T/|N| with N, T the sums of the faces' normals and tractions, so that
  /// sigma n = t holds when sigma n_k = t_k holds on every face k.
  std::vector<Vec<dim>> traction_normal, traction;
  std::map<std::string, Index> selected; ///< boundary name -> solid particles it acts on
  std::vector<SymmetryPlane> symmetry;   ///< of the "symmetry" boundaries, distinct axes
  std::vector<std::string> symmetry_names;
};

/// `material[i]`: the constants of solid particle i (nullptr for the other particles).
/// Gravity (rho g) is added for solid particles of body density `density[i]`.
/// Throws InputError naming the boundary and key for a missing or meaningless key, a
/// region with no solid particle, or a 3D function.
template <int dim>
SolidLoads<dim> build_solid_loads(const io::CaseSpec& spec, const ParticleStore<dim>& particles,
                                  const std::vector<const ElasticConstants*>& material,
                                  const std::vector<Real>& density, Real l0);

}  // namespace ryushi::structure
