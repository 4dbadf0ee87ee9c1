#include "ryushi/io/units.hpp"

#include <gtest/gtest.h>

#include <string>

#include "ryushi/core/error.hpp"

namespace ryushi::io {
namespace {

std::string error_of(const std::string& text, const Dimension& dim) {
  try {
    parse_quantity_si(text, dim);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Units, PlainSymbolsAndPrefixes) {
  EXPECT_DOUBLE_EQ(parse_quantity_si("5 mm", dims::length), 0.005);
  EXPECT_DOUBLE_EQ(parse_quantity_si("5mm", dims::length), 0.005);
  EXPECT_DOUBLE_EQ(parse_quantity_si("2.5 cm", dims::length), 0.025);
  EXPECT_DOUBLE_EQ(parse_quantity_si("3 km", dims::length), 3000.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("7 um", dims::length), 7e-6);
  EXPECT_DOUBLE_EQ(parse_quantity_si("7 \xC2\xB5m", dims::length), 7e-6);  // micro sign
  EXPECT_DOUBLE_EQ(parse_quantity_si("7 \xCE\xBCm", dims::length), 7e-6);  // Greek mu
  EXPECT_DOUBLE_EQ(parse_quantity_si("4 nm", dims::length), 4e-9);
  EXPECT_DOUBLE_EQ(parse_quantity_si("200 ms", dims::time), 0.2);
  EXPECT_DOUBLE_EQ(parse_quantity_si("210 GPa", dims::pressure), 210e9);
  EXPECT_DOUBLE_EQ(parse_quantity_si("3 MPa", dims::pressure), 3e6);
  EXPECT_DOUBLE_EQ(parse_quantity_si("101.325 kPa", dims::pressure), 101325.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("12 kN", dims::force), 12e3);
  EXPECT_DOUBLE_EQ(parse_quantity_si("500 g", dims::mass), 0.5);
  EXPECT_DOUBLE_EQ(parse_quantity_si("2 kg", dims::mass), 2.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("300 K", dims::temperature), 300.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("-1.5e3 m", dims::length), -1500.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("+2 m", dims::length), 2.0);
}

TEST(Units, ProductsQuotientsAndPowers) {
  EXPECT_DOUBLE_EQ(parse_quantity_si("1000 kg/m^3", dims::density), 1000.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("1 g/cm^3", dims::density), 1000.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("1000 kg m^-3", dims::density), 1000.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("1000 kg*m^-3", dims::density), 1000.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("-9.81 m/s^2", dims::acceleration), -9.81);
  EXPECT_DOUBLE_EQ(parse_quantity_si("-9.81 m/s/s", dims::acceleration), -9.81);
  EXPECT_DOUBLE_EQ(parse_quantity_si("1e-6 m^2/s", dims::kinematic_viscosity), 1e-6);
  EXPECT_DOUBLE_EQ(parse_quantity_si("1 mm^2/s", dims::kinematic_viscosity), 1e-6);
  EXPECT_DOUBLE_EQ(parse_quantity_si("1 N/m^2", dims::pressure), 1.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("1 J/m^3", dims::pressure), 1.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("5 W s", Dimension{{1, 2, -2, 0}}), 5.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("50 Hz", Dimension{{0, 0, -1, 0}}), 50.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("2 m^+2", Dimension{{0, 2, 0, 0}}), 2.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("4 cm^2", Dimension{{0, 2, 0, 0}}), 4e-4);
  EXPECT_DOUBLE_EQ(parse_quantity_si("3 ms^-1", Dimension{{0, 0, -1, 0}}), 3000.0);  // per millisecond
}

TEST(Units, Dimensionless) {
  EXPECT_DOUBLE_EQ(parse_quantity_si("0.3", dims::none), 0.3);
  EXPECT_DOUBLE_EQ(parse_quantity_si("0.3 1", dims::none), 0.3);
  EXPECT_DOUBLE_EQ(parse_quantity_si("2 m/m", dims::none), 2.0);
  EXPECT_DOUBLE_EQ(parse_quantity_si("2 mm/m", dims::none), 2e-3);
  const Unit u = parse_unit("");
  EXPECT_EQ(u.scale, 1.0);
  EXPECT_EQ(u.dimension, dims::none);
}

TEST(Units, DimensionAlgebraAndNames) {
  EXPECT_EQ(parse_unit("Pa").dimension, dims::pressure);
  EXPECT_EQ(parse_unit("N").dimension, dims::mass * dims::acceleration);
  EXPECT_EQ(parse_unit("J").dimension, dims::force * dims::length);
  EXPECT_EQ(parse_unit("W").dimension, dims::force * dims::velocity);
  EXPECT_EQ(parse_unit("m^3").dimension, dims::length.pow(3));
  EXPECT_EQ(dims::density, dims::mass / dims::length.pow(3));
  EXPECT_EQ(to_string(dims::none), "1");
  EXPECT_EQ(to_string(dims::length), "m");
  EXPECT_EQ(to_string(dims::pressure), "kg m^-1 s^-2 (Pa)");
  EXPECT_EQ(to_string(Dimension{{0, 0, 0, 1}}), "K");
}

TEST(Units, WrongDimensionNamesGivenAndExpectedUnit) {
  const std::string e = error_of("5 mm", dims::pressure);
  EXPECT_NE(e.find("'mm'"), std::string::npos) << e;
  EXPECT_NE(e.find("dimension m,"), std::string::npos) << e;
  EXPECT_NE(e.find("expected kg m^-1 s^-2 (Pa)"), std::string::npos) << e;
  EXPECT_NE(error_of("1000 kg/m^2", dims::density).find("expected kg m^-3"), std::string::npos);
  EXPECT_NE(error_of("0.3", dims::length).find("unit '1' has dimension 1"), std::string::npos);
  EXPECT_NE(error_of("3 s", dims::none).find("expected 1"), std::string::npos);
}

TEST(Units, GarbageIsAnInputError) {
  for (const char* bad : {"", "abc", "mm", "5 furlongs", "5 m^", "5 m^x", "5 m/", "5 */m",
                          "5 m//s", "5 m^2.5", "5 (m)", "nan m", "inf", "5 mmm", "5 Kg",
                          "5 m,"}) {
    EXPECT_THROW(parse_quantity_si(bad, dims::length), InputError) << "'" << bad << "'";
  }
  const std::string e = error_of("5 furlongs", dims::length);
  EXPECT_NE(e.find("unknown unit 'furlongs'"), std::string::npos) << e;
  EXPECT_NE(error_of("abc", dims::length).find("not a number"), std::string::npos);
}

}  // namespace
}  // namespace ryushi::io
