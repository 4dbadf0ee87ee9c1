// Moving walls: the motion laws against their closed forms, the walls of a shaken tank
// against x0 + d(t) e, and the errors of [boundary.*] type = "motion".
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "ryushi/case/particle_run.hpp"
#include "ryushi/case/particle_setup.hpp"
#include "ryushi/core/error.hpp"
#include "ryushi/fluid/motion_law.hpp"
#include "ryushi/fluid/time_step.hpp"
#include "ryushi/fluid/wall_motion.hpp"
#include "ryushi/case/registry.hpp"
#include "unit/fluid/fluid_test_support.hpp"
#include "unit/fluid/water_tank_case.hpp"

namespace ryushi::fluid {
namespace {

constexpr Real pi = std::numbers::pi;

/// d'(t) of `law` against a central difference of d (error O(h^2 d''')), away from kinks.
void expect_velocity_is_derivative(const MotionLaw& law, Real t, Real tolerance) {
  const Real h = 1e-5;
  const Real fd = (law.displacement(t + h) - law.displacement(t - h)) / (2 * h);
  EXPECT_NEAR(law.velocity(t), fd, tolerance) << "t = " << t;
}

TEST(MotionLaw, HarmonicIsASineAndItsDerivative) {
  const Real a = 0.005, omega = 2 * pi / 1.2;
  const auto law = MotionLaw::harmonic(a, omega);
  for (const Real t : {0.0, 0.1, 0.3, 0.7, 1.2, 5.55}) {
    EXPECT_NEAR(law.displacement(t), a * std::sin(omega * t), 1e-16) << t;
    EXPECT_NEAR(law.velocity(t), a * omega * std::cos(omega * t), 1e-16) << t;
    expect_velocity_is_derivative(law, t, 1e-10);  // h^2 A omega^3 / 6 ~ 2e-12
  }
  EXPECT_EQ(law.displacement(0), 0);
  EXPECT_NEAR(law.displacement(0.3), a, 1e-16);  // a quarter period
  EXPECT_NEAR(law.max_speed(), a * omega, 1e-16);
}

TEST(MotionLaw, WaveMakerStartsAtRestAndSwingsToTwiceTheAmplitude) {
  // (21): x = A {1 + sin(2 pi t/T - pi/2)} = A (1 - cos(2 pi t/T)).
  const Real a = 0.02, period = 0.8, omega = 2 * pi / period;
  const auto law = MotionLaw::wave_maker(a, omega);
  EXPECT_NEAR(law.displacement(0), 0, 1e-18);
  EXPECT_NEAR(law.velocity(0), 0, 1e-17);
  EXPECT_NEAR(law.displacement(period / 2), 2 * a, 1e-16);
  EXPECT_NEAR(law.displacement(period), 0, 1e-16);
  for (const Real t : {0.05, 0.2, 0.45, 1.3}) {
    EXPECT_NEAR(law.displacement(t), a * (1 - std::cos(omega * t)), 1e-16) << t;
    EXPECT_NEAR(law.velocity(t), a * omega * std::sin(omega * t), 1e-15) << t;
    expect_velocity_is_derivative(law, t, 1e-9);
  }
  EXPECT_NEAR(law.max_speed(), a * omega, 1e-16);
}

TEST(MotionLaw, TableIsPiecewiseLinearWithTheSegmentSlope) {
  const auto law = MotionLaw::table({0.0, 0.5, 1.0, 2.0}, {0.0, 0.01, -0.01, -0.01}, "motion.csv");
  EXPECT_EQ(law.displacement(0.0), 0.0);
  EXPECT_NEAR(law.displacement(0.25), 0.005, 1e-17);
  EXPECT_NEAR(law.displacement(0.5), 0.01, 1e-17);
  EXPECT_NEAR(law.displacement(0.75), 0.0, 1e-17);
  EXPECT_NEAR(law.displacement(1.5), -0.01, 1e-17);
  EXPECT_NEAR(law.displacement(2.0), -0.01, 1e-17);
  EXPECT_NEAR(law.velocity(0.25), 0.02, 1e-15);
  EXPECT_NEAR(law.velocity(0.5), -0.04, 1e-15);  // a breakpoint takes the segment after it
  EXPECT_NEAR(law.velocity(0.75), -0.04, 1e-15);
  EXPECT_EQ(law.velocity(1.5), 0.0);
  EXPECT_EQ(law.velocity(2.0), 0.0);  // the last point: the last segment
  for (const Real t : {0.1, 0.3, 0.7, 0.9, 1.7}) expect_velocity_is_derivative(law, t, 1e-9);
  EXPECT_NEAR(law.max_speed(), 0.04, 1e-15);
  EXPECT_THROW(law.displacement(-0.1), DomainError);  // outside: an error, not held
  EXPECT_THROW(law.velocity(2.1), DomainError);
  EXPECT_THROW(MotionLaw::table({0.0, 1.0, 1.0}, {0, 0, 0}, "t.csv"), InputError);
  EXPECT_THROW(MotionLaw::table({0.0}, {0}, "t.csv"), InputError);
}

std::string write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(MotionLaw, ReadsATableWithHeaderCommentsAndBlanks) {
  const auto path = write_file("ryushi_motion_ok.csv", "time, displacement\n# ramp\n0, 0\n0.5 0.002\n\n1.0,0.004 # end\n");
  const auto law = read_motion_table(path);
  EXPECT_NEAR(law.displacement(0.75), 0.003, 1e-17);
  EXPECT_NEAR(law.velocity(0.75), 0.004, 1e-15);
  auto message = [](const std::string& file) {
    try {
      read_motion_table(file);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto bad_row = write_file("ryushi_motion_row.csv", "t,d\n0,0\n0.5,oops\n");
  EXPECT_NE(message(bad_row).find("ryushi_motion_row.csv:3: motion table"), std::string::npos) << message(bad_row);
  const auto back = write_file("ryushi_motion_back.csv", "0,0\n0.5,0\n0.4,0\n");
  EXPECT_NE(message(back).find(":3: motion table: times must strictly increase"), std::string::npos) << message(back);
  EXPECT_NE(message("/nonexistent/m.csv").find("cannot open"), std::string::npos);
}

TEST(TimeStep, WallSpeedEntersTheCourantLimit) {
  auto ctx = test::lattice_context(4, 4, 0.01);
  auto params = test::water();
  params.viscosity = 0;
  params.gravity = Vec<2>(0, -9.81);
  const Real floor = params.gravity_number * 0.01 / std::sqrt(9.81 * 0.01);
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 0), floor, 1e-15);
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 0, 0.1), floor, 1e-15);  // below sqrt(g l0)
  EXPECT_NEAR(time_step<2>(ctx.particles, params, 0.01, 0, 2.0), 0.2 * 0.01 / 2.0, 1e-15);
}

TEST(WallMotion, ReferencePositionsFollowAPermutation) {
  // Two wall rows under a fluid block; the walls move by 3 mm along (3, 4)/5. After the store
  // is reversed, moving again puts every wall particle at its own x0 + d e (matched by id).
  auto ctx = test::lattice_context(6, 3, 0.01, 1, 1);
  io::CaseSpec spec;
  io::RegionSpec region;
  region.kinds = {Kind::wall, Kind::dummy};
  std::vector<WallMotion<2>> motions{
      {"shake", geometry::Region<2>(region, {}), Vec<2>(0.6, 0.8), MotionLaw::harmonic(0.003, 2 * pi), {}}};
  std::map<std::int64_t, Vec<2>> start;
  for (Index i = 0; i < ctx.particles.local_count(); ++i)
    start[ctx.particles.get<field::Id>()[i]] = ctx.particles.get<field::Position>()[i];
  attach_wall_motions<2>(ctx.particles, motions, 0.0);
  std::vector<Index> reversed(static_cast<std::size_t>(ctx.particles.local_count()));
  for (std::size_t k = 0; k < reversed.size(); ++k) reversed[k] = static_cast<Index>(reversed.size() - 1 - k);
  ctx.particles.permute(reversed);
  move_walls<2>(ctx.particles, motions, 0.25);  // d = 3 mm, d' = 0
  const auto& s = ctx.particles;
  int walls = 0;
  for (Index i = 0; i < s.local_count(); ++i) {
    const Vec<2> x0 = start.at(s.get<field::Id>()[i]);
    const bool moves = s.get<field::ParticleKind>()[i] != Kind::fluid;
    const Vec<2> expected = moves ? Vec<2>(x0 + 0.003 * Vec<2>(0.6, 0.8)) : x0;
    EXPECT_LT((s.get<field::Position>()[i] - expected).norm(), 1e-15) << "id " << s.get<field::Id>()[i];
    EXPECT_LT(s.get<field::Velocity>()[i].norm(), 1e-15);
    walls += moves ? 1 : 0;
  }
  EXPECT_EQ(walls, 12);
}

TEST(WallMotion, WaveMakerMovesAThreeDimensionalPaddle) {
  // A paddle of 2 x 2 wall and 2 dummy particles beside a fluid particle, driven by (21)
  // along z with A = 1 cm, T = 2 s: at t = T/4, d = A and d' = A pi/T (the midpoint of the
  // swing); the fluid particle stays where it is.
  ParticleStore<3> store;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) store.add_particle(Vec<3>(0.01 * i, 0.01 * j, 0), Kind::wall, 0);
  store.add_particle(Vec<3>(-0.01, 0, 0), Kind::dummy, 0);
  store.add_particle(Vec<3>(-0.01, 0.01, 0), Kind::dummy, 0);
  store.add_particle(Vec<3>(0.05, 0, 0), Kind::fluid, 1);
  io::RegionSpec region;
  region.kinds = {Kind::wall, Kind::dummy};
  const std::vector<WallMotion<3>> motions{
      {"paddle", geometry::Region<3>(region, {}), Vec<3>(0, 0, 1), MotionLaw::wave_maker(0.01, pi), {}}};
  attach_wall_motions<3>(store, motions, 0.0);
  for (Index i = 0; i < 6; ++i) EXPECT_EQ(store.get<field::Velocity>()[i].norm(), 0.0);  // starts at rest
  move_walls<3>(store, motions, 0.5);
  const auto& x = store.get<field::Position>();
  const auto& u = store.get<field::Velocity>();
  for (Index i = 0; i < 6; ++i) {
    EXPECT_NEAR(x[i].z(), 0.01, 1e-17) << i;
    EXPECT_EQ(x[i].head<2>(), store.get<field::WallReferencePosition>()[i].head<2>()) << i;
    EXPECT_NEAR(u[i].z(), 0.01 * pi, 1e-16) << i;
    EXPECT_EQ(u[i].head<2>().norm(), 0.0) << i;
  }
  EXPECT_EQ(x[6], Vec<3>(0.05, 0, 0));
  EXPECT_EQ(u[6].norm(), 0.0);
  EXPECT_EQ(store.get<field::WallMotionIndex>()[6], 0);
}

std::string shaken_tank(const std::string& boundary, const std::string& end_time = "0.25") {
  ryushi::test::WaterTank t;
  t.end_time = end_time;
  t.water_height = 0.06;
  t.tank_height = 0.12;
  t.tables = "[boundary.shake]\ntype = \"motion\"\nregion = { bodies = [\"tank\"] }\n" + boundary;
  return ryushi::test::water_tank_case(t);
}

const std::string harmonic = "law = \"harmonic\"\ndirection = [2.0, 0.0]\namplitude = \"5 mm\"\nperiod = \"1 s\"\n";

TEST(WallMotion, ShakenTankWallsFollowTheLawAndCarryTheFluid) {
  // A 10 x 6 water block in a 0.1 m tank (first sloshing mode omega_1 = 15.9 rad/s) shaken at
  // omega = 2 pi rad/s, far below it, for a quarter period: the tank reaches d = A = 5 mm at
  // rest (d' = 0). Every wall and dummy particle must sit at x0 + A sin(omega t) e exactly
  // (matched by id with a fresh build of the same case), with velocity A omega cos(omega t) e.
  // The fluid must stay inside the moved tank, and (slow forcing: the fluid moves nearly
  // rigidly with the tank) its mean x-shift must be close to A: without the wall motion
  // reaching the fluid it would be 0.
  const std::string text = shaken_tank(harmonic);
  const auto spec = cases::parse_case(text, "shaken.toml", {});
  const auto initial = cases::build_particles<2>(spec).particles;
  std::map<std::int64_t, Vec<2>> start;
  for (Index i = 0; i < initial.local_count(); ++i) start[initial.get<field::Id>()[i]] = initial.get<field::Position>()[i];

  auto sim = cases::make_simulation(spec);
  std::ostringstream log;
  cases::RunOptions options;
  options.output_dir = std::filesystem::temp_directory_path() / "ryushi_fluid_shaken";
  options.progress = false;
  options.log = &log;
  const auto summary = sim->run(options).summary;
  const auto& ctx = dynamic_cast<const cases::ParticleRun<2>&>(*sim).context();
  const auto& s = ctx.particles;
  const Real t = ctx.time, a = 0.005, omega = 2 * pi;
  ASSERT_NEAR(t, 0.25, 1e-12);
  const Real d = a * std::sin(omega * t), v = a * omega * std::cos(omega * t);
  Real shift = 0, fluid_speed = 0;
  int walls = 0, fluid = 0;
  for (Index i = 0; i < s.local_count(); ++i) {
    const auto id = s.get<field::Id>()[i];
    const Vec<2>& x = s.get<field::Position>()[i];
    if (s.get<field::ParticleKind>()[i] == Kind::fluid) {
      EXPECT_GT(x.x(), d) << "id " << id;
      EXPECT_LT(x.x(), 0.1 + d) << "id " << id;
      EXPECT_GT(x.y(), 0.0) << "id " << id;
      shift += x.x() - start.at(id).x();
      fluid_speed = std::max(fluid_speed, s.get<field::Velocity>()[i].norm());
      ++fluid;
      continue;
    }
    EXPECT_LT((x - start.at(id) - Vec<2>(d, 0)).norm(), 1e-15) << "id " << id;
    EXPECT_LT((s.get<field::Velocity>()[i] - Vec<2>(v, 0)).norm(), 1e-15) << "id " << id;
    ++walls;
  }
  shift /= fluid;
  std::printf("%d steps, mean fluid x-shift %.4g mm (tank %.4g mm), max fluid speed %.3g m/s\n",
              static_cast<int>(summary.steps), 1e3 * shift, 1e3 * d, fluid_speed);
  int fluid_at_start = 0;
  for (Index i = 0; i < initial.local_count(); ++i) fluid_at_start += initial.get<field::ParticleKind>()[i] == Kind::fluid;
  EXPECT_EQ(fluid, fluid_at_start);  // none lost
  EXPECT_GT(fluid, 50);
  EXPECT_GT(walls, 100);
  EXPECT_NEAR(shift, d, 0.2 * d);
}

/// The InputError message of building the case (reading it and making the scheme, and for
/// region errors running its initialization), or "no error".
std::string error_of(const std::string& boundary, const std::string& end_time = "0.25") {
  try {
    const std::string text = shaken_tank(boundary, end_time);
    auto sim = cases::make_simulation(cases::parse_case(text, "bad.toml", {}));
    std::ostringstream log;
    cases::RunOptions options;
    options.output_dir = std::filesystem::temp_directory_path() / "ryushi_fluid_bad_motion";
    options.progress = false;
    options.log = &log;
    sim->run(options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

void expect_error(const std::string& boundary, const std::string& fragment, const std::string& end_time = "0.0") {
  const std::string m = error_of(boundary, end_time);
  EXPECT_NE(m.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << m;
}

TEST(WallMotion, CaseErrorsNameTheKey) {
  const std::string dir = "direction = [1.0, 0.0]\n";
  expect_error("law = \"harmonic\"\n" + dir + "period = 1.0\n", "key 'boundary.shake.amplitude': missing");
  expect_error("law = \"harmonic\"\n" + dir + "amplitude = 0.001\n", "key 'boundary.shake.period': missing");
  expect_error("law = \"harmonic\"\n" + dir + "amplitude = 0.001\nperiod = 1.0\nfrequency = \"2 Hz\"\n",
               "key 'boundary.shake.frequency': give only one of");
  expect_error("law = \"wave_maker\"\n" + dir + "amplitude = -0.001\nperiod = 1.0\n",
               "key 'boundary.shake.amplitude': must be > 0");
  expect_error("law = \"harmonic\"\n" + dir + "amplitude = 0.001\nangular_frequency = 0.0\n",
               "key 'boundary.shake.angular_frequency': must be > 0");
  expect_error("law = \"harmonic\"\ndirection = [0.0, 0.0]\namplitude = 0.001\nperiod = 1.0\n",
               "key 'boundary.shake.direction': must be a non-zero vector");
  expect_error("law = \"harmonic\"\n" + dir + "amplitude = \"1 s\"\nperiod = 1.0\n", "amplitude");  // wrong unit
  expect_error("law = \"harmonic\"\n" + dir + "amplitud = 0.001\nperiod = 1.0\n", "did you mean 'amplitude'");
  expect_error("law = \"sawtooth\"\n" + dir, "key 'boundary.shake.law'");
  expect_error("law = \"harmonic\"\n" + dir + "amplitude = 0.001\nperiod = 1.0\nfile = \"m.csv\"\n",
               "key 'boundary.shake.file': only law 'table'");
  expect_error("law = \"table\"\n" + dir, "key 'boundary.shake.file': missing");
  expect_error("law = \"table\"\n" + dir + "file = \"m.csv\"\namplitude = 0.001\n",
               "key 'boundary.shake.amplitude': not used by law 'table'");
  const auto back = write_file("ryushi_motion_case_back.csv", "0,0\n0.5,0\n0.5,0.001\n");
  expect_error("law = \"table\"\n" + dir + "file = \"" + back + "\"\n", ":3: motion table: times must strictly increase");
  const auto short_table = write_file("ryushi_motion_case_short.csv", "0,0\n0.1,0.001\n");
  expect_error("law = \"table\"\n" + dir + "file = \"" + short_table + "\"\n",
               "key 'boundary.shake.file': table", "0.25");
  // A region with fluid in it, and one with nothing in it.
  const auto with_region = [&](const std::string& region) {
    std::string text = "law = \"harmonic\"\n" + dir + "amplitude = 0.001\nperiod = 1.0\n";
    return text + "[boundary.second]\ntype = \"motion\"\n" + region + "\n" + text;
  };
  expect_error(with_region("region = { bodies = [\"water\"] }"), "boundary 'second' (motion) selects a fluid particle");
  expect_error(with_region("region = { kinds = [\"dummy\"] }"), "selects particle");  // shared with 'shake'
  expect_error(with_region("region = { bodies = [\"tank\"], shape = { type = \"circle\", center = [5.0, 5.0], "
                           "radius = 0.01 } }"),
               "boundary 'second' (motion) selects no particle");
}

TEST(WallMotion, TableFileIsRelativeToTheCaseFile) {
  const auto dir = std::filesystem::temp_directory_path() / "ryushi_motion_rel";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "motion.csv") << "time,displacement\n0,0\n1,0.001\n";
  const auto spec = cases::parse_case(shaken_tank("law = \"table\"\ndirection = [1.0, 0.0]\nfile = \"motion.csv\"\n"),
                                   (dir / "case.toml").string(), {});
  const auto motions = wall_motions<2>(spec);
  ASSERT_EQ(motions.size(), 1u);
  EXPECT_NEAR(motions[0].law.displacement(0.5), 0.0005, 1e-17);
  EXPECT_EQ(motions[0].law.type(), MotionLaw::Type::table);
}

}  // namespace
}  // namespace ryushi::fluid
