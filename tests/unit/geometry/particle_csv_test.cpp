#include "ryushi/geometry/particle_csv.hpp"

#include <filesystem>
#include <fstream>

#include "ryushi/geometry/body_generator.hpp"
#include "unit/geometry/test_support.hpp"

namespace ryushi::geometry {
namespace {

using test::body;
using test::input_error;

std::string temp_path(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / ("ryushi_geometry_" + name)).string();
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name);
  std::ofstream(path) << text;
  return path;
}

TEST(ParticleCsv, RoundTripThroughACsvBody) {
  // A tank and its water, written as one CSV file and read back as one body.
  ParticleStore<2> s;
  auto tank = body("tank", Kind::wall, io::BoxShape{{0, 0}, {0.3, 0.2}});
  tank.placement = io::Placement::outside;
  tank.wall_layers = 1;
  tank.dummy_layers = 2;
  generate_body<2>(body("water", Kind::fluid, io::LineShape{{0.01, 0.03}, {0.29, 0.17}}), 0, 0.037, s);
  generate_body<2>(tank, 0, 0.1, s);
  const std::string path = temp_path("round_trip.csv");
  write_particle_csv<2>(path, s);

  io::BodySpec from_csv;
  from_csv.name = "imported";
  from_csv.csv_file = path;
  from_csv.source = {"/nowhere/case.toml", 3, "bodies.imported"};
  ParticleStore<2> t;
  t.add_particle(Vec<2>(9, 9), Kind::solid, 0);
  const auto r = generate_body<2>(from_csv, 4, 0.5, t);
  EXPECT_EQ(r.first, 1);
  ASSERT_EQ(r.total(), s.local_count());
  for (Kind k : {Kind::fluid, Kind::wall, Kind::dummy}) {
    Index n = 0;
    for (Index i = 0; i < s.local_count(); ++i) n += s.get<field::ParticleKind>()[i] == k;
    EXPECT_EQ(r.count(k), n);
  }
  for (Index i = 0; i < s.local_count(); ++i) {
    EXPECT_EQ(t.get<field::Position>()[i + 1], s.get<field::Position>()[i]);  // exact: round-trip format
    EXPECT_EQ(t.get<field::ParticleKind>()[i + 1], s.get<field::ParticleKind>()[i]);
    EXPECT_EQ(t.get<field::Spacing>()[i + 1], s.get<field::Spacing>()[i]);
    EXPECT_EQ(t.get<field::Body>()[i + 1], 4);  // the csv body owns every row
  }
}

TEST(ParticleCsv, ThreeDimensionsAnyColumnOrderDefaultSpacing) {
  const auto path =
      write_file("3d.csv", "# exported by hand\n\nkind, z, y, x\nfluid, 3, 2, 1\r\n+1e-1,0,0,\n");
  const auto m = input_error([&] { read_particle_csv<3>(path, 0.1); });
  EXPECT_NE(m.find(":5: "), std::string::npos) << m;  // the malformed row, counting skipped lines
  const auto ok =
      write_file("3d_ok.csv", "# exported by hand\n\nkind, z, y, x\nfluid, 3, 2, 1\r\nwall,+1e-1,0,-0\n");
  const auto b = read_particle_csv<3>(ok, 0.25);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b.positions[0], Vec<3>(1, 2, 3));
  EXPECT_EQ(b.positions[1], Vec<3>(0, 0, 0.1));
  EXPECT_EQ(b.kinds[1], Kind::wall);
  EXPECT_EQ(b.spacings[0], 0.25);
}

struct BadFile {
  std::string name, text, expected;  // expected: "NAME:LINE: ..." fragment
};

TEST(ParticleCsv, EveryErrorNamesFileAndLine) {
  const std::vector<BadFile> cases = {
      {"columns.csv", "x,y,kind,body,spacing\n0,0,fluid,0,0.1\n0,0,fluid,0\n",
       ":3: expected 5 columns, got 4"},
      {"number.csv", "x,y,kind\n0,0,fluid\n0,abc,fluid\n", ":3: column 'y': 'abc' is not a number"},
      {"trailing.csv", "x,y,kind\n0,1.5x,fluid\n", ":2: column 'y': '1.5x' is not a number"},
      {"empty_cell.csv", "x,y,kind\n,1,fluid\n", ":2: column 'x': '' is not a number"},
      {"nan.csv", "x,y,kind\n\n# c\nnan,0,fluid\n", ":4: column 'x': 'nan' is not finite"},
      {"inf.csv", "x,y,kind\n0,inf,fluid\n", ":2: column 'y': 'inf' is not finite"},
      {"kind.csv", "x,y,kind\n0,0,flud\n", ":2: unknown kind 'flud'"},
      {"body.csv", "x,y,kind,body\n0,0,wall,1.5\n", ":2: column 'body': '1.5' is not an integer"},
      {"spacing.csv", "x,y,kind,spacing\n0,0,wall,0\n", ":2: column 'spacing': 0 must be > 0"},
      {"z_in_2d.csv", "x,y,z,kind\n0,0,0,wall\n", ":1: column 'z' in a 2D case (wrong dimension)"},
      {"missing.csv", "# header next\nx,kind\n", ":2: missing column 'y'"},
      {"no_kind.csv", "x,y\n0,0\n", ":1: missing column 'kind'"},
      {"unknown.csv", "x,y,kind,colour\n", ":1: unknown column 'colour'"},
      {"twice.csv", "x,y,x,kind\n", ":1: column 'x' appears twice"},
      {"empty.csv", "# nothing\n", ": empty file"},
      {"no_rows.csv", "x,y,kind\n", ": no particle rows"},
  };
  for (const auto& c : cases) {
    const std::string path = write_file(c.name, c.text);
    const auto m = input_error([&] { read_particle_csv<2>(path, 0.1); });
    EXPECT_EQ(m.rfind(path + c.expected, 0), 0u) << "got: " << m << "\nexpected: " << path + c.expected;
  }
  const std::string path = write_file("2d_in_3d.csv", "x,y,kind\n0,0,fluid\n");
  EXPECT_EQ(input_error([&] { read_particle_csv<3>(path, 0.1); }).rfind(path + ":1: missing column 'z'", 0),
            0u);
  EXPECT_NE(input_error([&] { read_particle_csv<2>(temp_path("absent.csv"), 0.1); }).find("cannot open"),
            std::string::npos);
}

TEST(ParticleCsv, ErrorsThroughABodyNameTheBodyAndLeaveTheStore) {
  io::BodySpec b;
  b.name = "imported";
  b.csv_file = write_file("body_error.csv", "x,y,kind\n0,0,fluid\n1,1,fluids\n");
  b.source = {"case.toml", 9, "bodies.imported"};
  ParticleStore<2> s;
  const auto m = input_error([&] { generate_body<2>(b, 0, 0.1, s); });
  EXPECT_EQ(m.rfind(b.csv_file + ":3: unknown kind 'fluids'", 0), 0u) << m;
  EXPECT_NE(m.find("case.toml:9"), std::string::npos) << m;
  EXPECT_EQ(s.local_count(), 0);
}

}  // namespace
}  // namespace ryushi::geometry
