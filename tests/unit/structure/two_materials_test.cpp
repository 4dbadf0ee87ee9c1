// Solids of several materials in one system (solid_system.hpp: the bond modulus in the springs,
// the pair averages of mu R and lambda D), where the answer is exact:
//   - a bar of two materials in series under end traction, nu = 0: u_x piecewise linear;
//   - a plate of two layers side by side (in parallel) stretched along them, one nu: the
//     strain is uniform, the stress jumps at the interface;
// in 2D (plane stress) and 3D; and bodies that touch stay apart unless bonded_to says so.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <cmath>

#include "ryushi/case/particle_setup.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::structure {
namespace {

constexpr Real e_soft = 1.0e9, e_stiff = 4.0e9, sigma = 1.0e6, strain = 1.0e-3;

/// A box [lo, hi] in dim dimensions as a shape table.
std::string box(int dim, std::array<Real, 3> lo, std::array<Real, 3> hi) {
  if (dim == 2)
    return fmt::format(R"({{ type = "rectangle", min = [{}, {}], max = [{}, {}] }})", lo[0], lo[1], hi[0], hi[1]);
  return fmt::format(R"({{ type = "box", min = [{}, {}, {}], max = [{}, {}, {}] }})", lo[0], lo[1], lo[2], hi[0], hi[1],
                     hi[2]);
}

std::string header(int dim, Real l0, Real nu) {
  const std::string plane = dim == 2 ? "plane = \"stress\"\n" : "";
  return fmt::format(R"(
[simulation]
dimension = {0}
solver = "static_solid"
particle_spacing = {1}
domain_min = [-0.5, -0.5{2}]
domain_max = [1.5, 0.5{3}]
[mps]
re_laplacian = 3.0
[static_solid]
linear_solver = "{8}"
[materials.soft]
model = "elastic"
density = 1.0
young = {4}
poisson = {6}
{7}[materials.stiff]
model = "elastic"
density = 1.0
young = {5}
poisson = {6}
{7})",
                     dim, l0, dim == 3 ? ", -0.5" : "", dim == 3 ? ", 0.5" : "", e_soft, e_stiff, nu, plane,
                     dim == 3 ? "bicgstab_ilut" : "sparse_lu");
}

/// Runs the case and returns max |u - exact| / max |exact| over the solid particles.
template <int dim, class Exact>
Real solve_error(const std::string& text, Exact&& exact) {
  const auto spec = cases::parse_case(text, "two.toml");
  auto ctx = cases::make_context<dim>(spec, cases::build_particles<dim>(spec).particles);
  StaticSolidScheme<dim> solid(spec);
  ryushi::scheme::start(solid, ctx);
  const auto& u = ctx.particles.template get<field::Displacement>();
  const auto& x = ctx.particles.template get<field::Position>();
  Real worst = 0, largest = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec<dim> e = exact(x[i]);
    worst = std::max(worst, (u[i] - e).norm());
    largest = std::max(largest, e.norm());
  }
  return worst / largest;
}

/// The series bar [0, 1] x [0, h] (x [0, h]): soft for x < 1/2, stiff beyond, the first column held,
/// traction sigma on x = 1.
template <int dim>
std::string series_bar(Real l0) {
  const Real h = 0.2;
  return header(dim, l0, 0.0) + fmt::format(R"(
[bodies.left]
kind = "solid"
material = "soft"
shape = {0}
{2}
[bodies.right]
kind = "solid"
material = "stiff"
shape = {1}
[boundary.held]
type = "displacement"
region = {{ shape = {3} }}
[boundary.pull]
type = "traction"
normal = [1.0{4}]
value = [{5}{4}]
region = {{ shape = {6} }}
)",
      box(dim, {0, 0, 0}, {0.5, h, h}), box(dim, {0.5, 0, 0}, {1, h, h}), "bonded_to = [\"right\"]",
      box(dim, {-1, -1, -1}, {l0, 1, 1}), dim == 3 ? ", 0.0, 0.0" : ", 0.0", sigma, box(dim, {1 - l0, -1, -1}, {2, 1, 1}));
}

/// Two layers [0, 1] x [0, h/2] (soft) and [0, 1] x [h/2, h] (stiff; x [0, h] in 3D), bonded,
/// stretched to `strain` along x by displacements of their end columns; one particle held across.
template <int dim>
std::string parallel_plate(Real l0, Real nu) {
  const Real h = 0.2;
  return header(dim, l0, nu) + fmt::format(R"(
[bodies.bottom]
kind = "solid"
material = "soft"
bonded_to = ["top"]
shape = {0}
[bodies.top]
kind = "solid"
material = "stiff"
shape = {1}
[boundary.left]
type = "displacement"
components = "x"
region = {{ shape = {2} }}
[boundary.right]
type = "displacement"
components = "x"
value = [{3}{4}]
region = {{ shape = {5} }}
[boundary.pin]
type = "displacement"
components = "{6}"
region = {{ shape = {7} }}
{8})",
      box(dim, {0, 0, 0}, {1, h / 2, h}), box(dim, {0, h / 2, 0}, {1, h, h}), box(dim, {-1, -1, -1}, {l0, 1, 1}),
      strain * (1 - l0), dim == 3 ? ", 0.0, 0.0" : ", 0.0", box(dim, {1 - l0, -1, -1}, {2, 1, 1}),
      dim == 3 ? "yz" : "y", box(dim, {-1, -1, -1}, {l0, l0, l0}),
      dim == 2 ? "" : "[boundary.pin_top]\ntype = \"displacement\"\ncomponents = \"z\"\nregion = { shape = " +
                          box(dim, {-1, h - l0, -1}, {l0, 1, l0}) + " }\n");
}

template <int dim>
Real series_error(Real l0) {
  const Real x0 = l0 / 2;  // the held column (cell-centred lattice)
  return solve_error<dim>(series_bar<dim>(l0), [&](const Vec<dim>& x) {
    Vec<dim> u = Vec<dim>::Zero();
    u.x() = x.x() < 0.5 ? sigma * (x.x() - x0) / e_soft : sigma * (0.5 - x0) / e_soft + sigma * (x.x() - 0.5) / e_stiff;
    return u;
  });
}

template <int dim>
Real parallel_error(Real l0) {
  const Real x0 = l0 / 2, nu = 0.3;
  return solve_error<dim>(parallel_plate<dim>(l0, nu), [&](const Vec<dim>& x) {
    Vec<dim> u = (-nu * strain) * (x - Vec<dim>::Constant(x0));
    u.x() = strain * (x.x() - x0);
    return u;
  });
}

// The rows whose fits cross the interface (near the free faces) carry an O(1) residual there,
// so the error is first order in l0: it must halve (to 15 %) when l0 does. Measured (max error
// over the largest displacement; 2D, l0 = 0.05 .. 0.00625): series 0.83, 0.21, 0.11, 0.046 %;
// parallel 7.3, 1.0, 0.31, 0.15 %; 3D (l0 = 0.05, 0.025): series 1.25, 0.45 %; parallel 5.0, 1.4 %.
void expect_first_order(Real coarse, Real fine, const char* what) {
  EXPECT_GE(coarse / fine, 1.7) << what << ": " << coarse << " -> " << fine;
  std::printf("%s: max error %.3g %% -> %.3g %%\n", what, 100 * coarse, 100 * fine);
}

TEST(TwoMaterials, SeriesBarIsPiecewiseLinear2D) {
  expect_first_order(series_error<2>(0.025), series_error<2>(0.0125), "series 2D");
}

TEST(TwoMaterials, ParallelLayersStretchUniformly2D) {
  expect_first_order(parallel_error<2>(0.025), parallel_error<2>(0.0125), "parallel 2D");
}

TEST(TwoMaterials, SeriesBarIsPiecewiseLinear3D) {
  expect_first_order(series_error<3>(0.05), series_error<3>(0.025), "series 3D");
}

TEST(TwoMaterials, ParallelLayersStretchUniformly3D) {
  expect_first_order(parallel_error<3>(0.05), parallel_error<3>(0.025), "parallel 3D");
}

TEST(TwoMaterials, TouchingBodiesStayApartUnlessBonded) {
  // Without bonded_to the right half has no bond to the held left half.
  std::string apart = series_bar<2>(0.05);
  apart.replace(apart.find("bonded_to = [\"right\"]"), std::string("bonded_to = [\"right\"]").size(), "");
  try {
    solve_error<2>(apart, [](const Vec<2>&) { return Vec<2>(1, 0); });
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("body 'right' is not held against rigid motion"), std::string::npos) << e.what();
  }
  // Bad bonded_to values name the key.
  const std::string bonded = series_bar<2>(0.05);
  for (const auto& [value, message] : std::vector<std::pair<std::string, std::string>>{
           {"[\"rigth\"]", "key 'bodies.left.bonded_to': no body 'rigth'"},
           {"[\"left\"]", "a body is bonded to itself already"}}) {
    std::string text = bonded;
    text.replace(text.find("[\"right\"]"), 9, value);
    try {
      cases::parse_case(text, "two.toml");
      FAIL() << "expected InputError for " << value;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  // Bonded bodies share one plane assumption.
  std::string strain_plane = bonded;
  strain_plane.replace(strain_plane.rfind("plane = \"stress\""), 16, "plane = \"strain\"");
  try {
    solve_error<2>(strain_plane, [](const Vec<2>&) { return Vec<2>(1, 0); });
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be bonded: one plane assumption"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ryushi::structure
