// write_vtu: parse the file back with an independent reader and compare every value bit for bit.
#include "ryushi/io/vtu_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "unit/io_output/test_support.hpp"

namespace ryushi::io {
namespace {

using test::ScratchDir;
using test::VtuFile;

/// Awkward doubles: a denormal, negative zero, extremes, non-terminating binary fractions.
double tricky(int i) {
  const double values[] = {0.1, -0.0, 1.0 / 3.0, 5e-324, -1.7976931348623157e308, 2.2250738585072014e-308,
                           3.141592653589793, -2.5e-7};
  return values[i % 8] * (1 + i / 8);
}

template <int dim>
void fill(ParticleStore<dim>& s, int n) {
  auto& v = s.template add<field::Velocity>();
  (void)v;
  s.template add<field::Pressure>();
  s.template add<field::FreeSurface>();
  s.template add<field::Rotation>();
  for (int i = 0; i < n; ++i) {
    Vec<dim> x;
    for (int d = 0; d < dim; ++d) x[d] = tricky(3 * i + d + 1);
    s.add_particle(x, static_cast<Kind>(i % kind_count), i % 3 - 1, 1000000000000LL + 7 * i);
  }
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < dim; ++d) s.template get<field::Velocity>()[i][d] = tricky(5 * i + d);
    s.template get<field::Pressure>()[i] = tricky(i + 2) * 1e5;
    s.template get<field::FreeSurface>()[i] = static_cast<std::uint8_t>(i % 2);
    if constexpr (dim == 2) s.template get<field::Rotation>()[i] = tricky(i + 4);
    else s.template get<field::Rotation>()[i] = Vec<3>(tricky(i), tricky(i + 1), tricky(i + 2));
  }
}

/// The file holds exactly the local particles, every field (or the `want`ed ones), bit for bit.
template <int dim>
void expect_matches(const VtuFile& f, const ParticleStore<dim>& s, double time, std::vector<std::string> want = {}) {
  const auto n = static_cast<std::size_t>(s.local_count());
  EXPECT_EQ(f.root.at("type"), "UnstructuredGrid");
  EXPECT_EQ(f.root.at("byte_order"), "LittleEndian");
  EXPECT_EQ(f.root.at("header_type"), "UInt64");
  EXPECT_EQ(f.points, static_cast<long>(n));
  EXPECT_EQ(f.cells, static_cast<long>(n));
  EXPECT_EQ(f.trailer, "\n  </AppendedData>\n</VTKFile>\n");

  const auto* t = f.find("FieldData", "TIME");
  ASSERT_NE(t, nullptr);
  const double read_time = std::strtod(std::string(t->bytes.begin(), t->bytes.end()).c_str(), nullptr);
  EXPECT_EQ(std::memcmp(&read_time, &time, sizeof time), 0) << "TIME " << read_time;

  std::vector<std::string> expected_names;
  for (const FieldArray* field : s.fields()) {
    const std::string label(field->label());
    const bool is_points = label == "position";
    if (!is_points && !want.empty() && std::find(want.begin(), want.end(), label) == want.end()) continue;
    if (!is_points) expected_names.push_back(label);
    const auto* a = f.find(is_points ? "Points" : "PointData", label);
    ASSERT_NE(a, nullptr) << label;
    EXPECT_EQ(a->attr.at("type"), vtk_type_name(field->scalar_type())) << label;
    const int c_in = field->components();
    const int c_out = c_in == 1 ? 1 : 3;
    EXPECT_EQ(a->components(), c_out) << label;
    const std::size_t sz = scalar_bytes(field->scalar_type());
    ASSERT_EQ(a->bytes.size(), n * static_cast<std::size_t>(c_out) * sz) << label;
    const char* src = static_cast<const char*>(field->data());
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < c_out; ++c) {
        const char* got = a->bytes.data() + (i * static_cast<std::size_t>(c_out) + static_cast<std::size_t>(c)) * sz;
        if (c < c_in) {
          EXPECT_EQ(std::memcmp(got, src + (i * static_cast<std::size_t>(c_in) + static_cast<std::size_t>(c)) * sz, sz), 0)
              << label << " particle " << i << " component " << c;
        } else {
          const double zero = 0.0;  // +0, the 2D padding
          EXPECT_EQ(std::memcmp(got, &zero, sz), 0) << label << " particle " << i << " padding";
        }
      }
  }
  EXPECT_EQ(f.names("PointData"), expected_names);
  EXPECT_EQ(f.names("Points"), std::vector<std::string>{"position"});
  EXPECT_EQ(f.names("Cells"), (std::vector<std::string>{"connectivity", "offsets", "types"}));
  const auto* conn = f.find("Cells", "connectivity");
  const auto* offs = f.find("Cells", "offsets");
  const auto* types = f.find("Cells", "types");
  ASSERT_EQ(conn->bytes.size(), n * 4);
  ASSERT_EQ(offs->bytes.size(), n * 4);
  ASSERT_EQ(types->bytes.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(conn->at<std::int32_t>(i), static_cast<std::int32_t>(i));
    EXPECT_EQ(offs->at<std::int32_t>(i), static_cast<std::int32_t>(i + 1));
    EXPECT_EQ(types->at<std::uint8_t>(i), 1);  // VTK_VERTEX
  }
}

TEST(VtuWriter, TwoDimensionalStoreRoundTripsBitForBitWithoutHalo) {
  ScratchDir dir;
  ParticleStore<2> s;
  fill(s, 23);
  s.add_halo_particle(s, 4);  // must not be written
  s.add_halo_particle(s, 7);
  const double time = 0.1 + 0.2;
  write_vtu(dir / "a.vtu", s, time);
  expect_matches(test::read_vtu(dir / "a.vtu"), s, time);
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"a.vtu"});
}

TEST(VtuWriter, ThreeDimensionalStoreRoundTripsBitForBit) {
  ScratchDir dir;
  ParticleStore<3> s;
  fill(s, 31);
  s.add<field::Displacement>()[30] = Vec<3>(1, -2, std::numeric_limits<double>::denorm_min());
  const double time = 1234.5678e-9;
  write_vtu(dir / "b.vtu", s, time);
  expect_matches(test::read_vtu(dir / "b.vtu"), s, time);
}

TEST(VtuWriter, EmptyStoreGivesAValidEmptyGrid) {
  ScratchDir dir;
  ParticleStore<3> s;
  write_vtu(dir / "empty.vtu", s, 0.0);
  expect_matches(test::read_vtu(dir / "empty.vtu"), s, 0.0);
}

TEST(VtuWriter, FilterWritesOnlyTheListedFieldsAndAlwaysThePoints) {
  ScratchDir dir;
  ParticleStore<2> s;
  fill(s, 9);
  const std::vector<std::string> want = {"pressure", "kind", "position"};
  write_vtu(dir / "f.vtu", s, 2.0, want);
  const VtuFile f = test::read_vtu(dir / "f.vtu");
  expect_matches(f, s, 2.0, want);
  EXPECT_EQ(f.names("PointData"), (std::vector<std::string>{"kind", "pressure"}));  // store order
}

TEST(VtuWriter, UnknownFieldInFilterIsAnErrorNamingItAndWritesNothing) {
  ScratchDir dir;
  ParticleStore<2> s;
  fill(s, 3);
  const std::vector<std::string> want = {"pressure", "presure"};
  try {
    write_vtu(dir / "g.vtu", s, 0.0, want);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'presure'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("g.vtu"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir.listing().empty());
}

}  // namespace
}  // namespace ryushi::io
