#pragma once
// Test helpers: a Context on a square lattice of fluid particles (optionally with wall rows
// below), with its radii and the fluid settings of water.
#include "ryushi/scheme/context.hpp"
#include "ryushi/fluid/fluid_params.hpp"
#include "ryushi/fluid/pressure_carriers.hpp"

namespace ryushi::fluid::test {

/// nx x ny fluid particles at (i + 0.5, j + 0.5) l0 above `wall_rows` wall rows and
/// `dummy_rows` dummy rows (y < 0), all with velocity and pressure fields.
inline scheme::Context<2> lattice_context(int nx, int ny, Real l0, int wall_rows = 0, int dummy_rows = 0) {
  ParticleStore<2> store;
  for (int j = -(wall_rows + dummy_rows); j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Kind k = j >= 0 ? Kind::fluid : (j >= -wall_rows ? Kind::wall : Kind::dummy);
      store.add_particle(Vec<2>((i + 0.5) * l0, (j + 0.5) * l0), k, 0);
    }
  store.add<field::Velocity>();
  store.add<field::Pressure>();
  store.add<field::NumberDensity>();
  auto radius = [&](Real r) { return scheme::Radius{r * l0, kernels::lattice_constants<2>(r, l0)}; };
  neighbors::DomainBox<2> box;
  box.min = Vec<2>(-10 * l0, -10 * l0 - (wall_rows + dummy_rows) * l0);
  box.max = Vec<2>((nx + 10) * l0, (ny + 10) * l0);
  scheme::Context<2> ctx(std::move(store), neighbors::NeighborSearch<2>(box, 4.0 * l0), l0, radius(2.1), radius(2.1),
                         radius(4.0));
  ctx.update_neighbors();
  mark_pressure_carriers<2>(ctx, 2.5 * l0);
  return ctx;
}

inline MpsFluidParams<2> water() {
  MpsFluidParams<2> p;
  p.density = 1000;
  p.viscosity = 1e-6;
  p.solver.type = "cg_ic";
  p.solver.tolerance = 1e-12;
  p.solver.max_iterations = 5000;
  return p;
}

}  // namespace ryushi::fluid::test
