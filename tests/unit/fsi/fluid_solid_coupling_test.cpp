// The fluid-solid coupling: the load the solid receives is the force the fluid exerts; one way
// leaves the wall in place, two way moves it; the exchange order; errors of [coupling].
#include "ryushi/fsi/fluid_solid_coupling.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "ryushi/case/particle_run.hpp"
#include "ryushi/case/particle_setup.hpp"
#include "ryushi/case/registry.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/fluid/pressure_carriers.hpp"
#include "ryushi/structure/solid_fields.hpp"
#include "ryushi/structure/static_solid_scheme.hpp"

namespace ryushi::fsi {
namespace {

std::string wall_case() {
  std::ifstream in(std::string(RYUSHI_SOURCE_DIR) + "/cases/elastic_wall_2d/case.toml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The wall case for `end` seconds after a settled start of 50 steps, run to its end.
std::unique_ptr<cases::ParticleRun<2>> run_wall(const std::vector<std::string>& set, io::RunSummary& summary,
                                                const std::string& name) {
  std::vector<std::string> all = {"simulation.end_time=0.03", "mps_fluid.settle_steps=50", "output.picture=false"};
  all.insert(all.end(), set.begin(), set.end());
  const auto spec = cases::parse_case(wall_case(), "elastic_wall.toml", all);
  auto run = std::make_unique<cases::ParticleRun<2>>(spec);
  std::ostringstream log;
  cases::RunOptions options;
  options.output_dir = std::filesystem::temp_directory_path() / ("ryushi_fsi_" + name);
  options.progress = false;
  options.log = &log;
  summary = run->run(options).summary;
  return run;
}

TEST(FluidSolidCoupling, TheSolidReceivesTheForceTheFluidExerts) {
  io::RunSummary s;
  run_wall({}, s, "one_way");
  const auto& st = s.statistics;
  // The coupling's total of the last exchange is what the solid took as load: on its free
  // components plus on its held ones (the clamp carries those).
  for (const char* a : {"x", "y"}) {
    const double fluid = st.at(std::string("fluid_force_") + a);
    const double solid = st.at(std::string("external_load_") + a) + st.at(std::string("external_load_on_supports_") + a);
    EXPECT_NEAR(solid, fluid, 1e-12 * std::abs(fluid) + 1e-12) << a;
  }
  // And it is the water's weight on the wall: rho g H^2 / 2 = 196.2 N/m, to within the l0/2 the
  // discrete free surface leaves (l0 / H = 5 %).
  EXPECT_NEAR(st.at("fluid_force_x"), 196.2, 0.05 * 196.2);
  EXPECT_GT(st.at("wet_solid_particles"), 2 * 20 - 1);  // two columns along the 20 water rows
  EXPECT_EQ(st.at("solves"), 31);                       // the first solve and one a step (30 steps)
}

TEST(FluidSolidCoupling, OneWayKeepsTheWallTwoWayMovesItTowardItsDisplacement) {
  io::RunSummary s;
  for (const bool two_way : {false, true}) {
    auto run = run_wall({two_way ? "coupling.two_way=true" : "coupling.two_way=false", "simulation.end_time=0.05"}, s,
                        two_way ? "two_way" : "one_way_moves");
    const auto& store = run->context().particles;
    const auto& kind = store.get<field::ParticleKind>();
    const auto& x = store.get<field::Position>();
    const auto& u = store.get<field::Displacement>();
    Real top_u = 0, top_moved = 0;
    for (Index i = 0; i < store.local_count(); ++i) {
      if (kind[i] != Kind::solid || x[i].y() < 0.29) continue;
      top_u = std::max(top_u, u[i].x());
      if (two_way) {
        const Vec<2> reference = store.get<structure::field::ReferencePosition>()[i];
        top_moved = std::max(top_moved, x[i].x() - reference.x());
      } else {
        EXPECT_FALSE(store.has<structure::field::ReferencePosition>());  // nothing moves the plate
      }
    }
    EXPECT_GT(top_u, 1e-4);  // the top deflects outward, ~0.3 mm
    // After 50 relaxed moves (omega from 0.1, then Aitken's) the wall has taken its displacement
    // to within the noise of the water's pressure.
    if (two_way) {
      EXPECT_NEAR(top_moved, top_u, 0.1 * top_u);
    }
  }
}

TEST(FluidSolidCoupling, EachSchemeTakesTheReferenceDensityOfItsOwnPacking) {
  // Water and tank on the hexagonal packing beside the square plate: the plate's rows keep the
  // square packing's n0 at re_laplacian = 3.1 l0 (the fluid's n0 is the hexagonal one's).
  io::RunSummary s;
  run_wall({"bodies.water.lattice=\"hexagonal\"", "bodies.tank.lattice=\"hexagonal\"", "mps_fluid.settle_steps=0",
            "simulation.end_time=0.002"},
           s, "hexagonal_water");
  const Real square = kernels::lattice_constants<2>(3.1, 1, kernels::Packing::square).n0;
  const Real hexagonal = kernels::lattice_constants<2>(3.1, 1, kernels::Packing::hexagonal).n0;
  EXPECT_GT(std::abs(hexagonal - square), 1e-3 * square);  // 0.35 % apart (l0^2 a particle in both)
  EXPECT_DOUBLE_EQ(s.statistics.at("solid_n0"), square);
  io::RunSummary alone;
  run_wall({"mps_fluid.settle_steps=0", "simulation.end_time=0.002"}, alone, "square_water");
  EXPECT_DOUBLE_EQ(alone.statistics.at("solid_n0"), square);
}

TEST(FluidSolidCoupling, DrySolidParticlesAreDummiesToTheFluid) {
  const auto spec = cases::parse_case(wall_case(), "elastic_wall.toml", {"mps_fluid.settle_steps=0"});
  auto setup = cases::build_particles<2>(spec);
  auto ctx = cases::make_context<2>(spec, std::move(setup.particles));
  ctx.update_neighbors();
  const Index wet = fluid::mark_pressure_carriers<2>(ctx, 2.5 * ctx.l0);
  // Within 2.5 l0 of the water's last column (x = 0.195 m, rows 0.005 ... 0.195 m): the plate's
  // first column (1 l0 away) over the 20 water rows and 2 rows beyond each end (dy < 2.29 l0),
  // its second (2 l0) over them and 1 row beyond each end (dy < 1.5 l0): 24 + 22.
  EXPECT_EQ(wet, 46);
  const auto& kind = ctx.particles.get<field::ParticleKind>();
  const auto& carrier = fluid::pressure_carriers(ctx.particles);
  const auto& x = ctx.particles.get<field::Position>();
  for (Index i = 0; i < ctx.particles.local_count(); ++i)
    if (kind[i] == Kind::solid && (x[i].x() > 0.22 || x[i].y() > 0.23)) {
      EXPECT_EQ(carrier[i], 0) << x[i].transpose();
    }
}

TEST(FluidSolidCoupling, CouplingSectionErrorsNameTheKey) {
  auto error = [](const std::vector<std::string>& set) {
    try {
      const auto spec = cases::parse_case(wall_case(), "elastic_wall.toml", set);
      cases::make_simulation(spec);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({"coupling.relaxation=0"}).find("key 'coupling.relaxation': must be in (0, 1]"), std::string::npos);
  EXPECT_NE(error({"coupling.bodies=[\"tank\"]"}).find("body 'tank' is of kind 'wall', not 'solid'"), std::string::npos);
  EXPECT_NE(error({"coupling.bodies=[\"plates\"]"}).find("no body 'plates'"), std::string::npos);
  EXPECT_NE(error({"coupling.two_wey=true"}).find("did you mean 'two_way'"), std::string::npos);
  // A coupling's section in a run of one solver, and two solvers no coupling joins.
  EXPECT_NE(error({"simulation.solver=\"mps_fluid\""}).find("[coupling] holds the settings of the coupling 'fluid_solid'"),
            std::string::npos);
  EXPECT_NE(error({"simulation.solver=[\"none\", \"mps_fluid\"]"}).find("no coupling joins the solvers none + mps_fluid"),
            std::string::npos);
}

}  // namespace
}  // namespace ryushi::fsi
