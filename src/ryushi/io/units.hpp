#pragma once
// Physical units of case-file values. A value in a case file is SI when it is a plain number;
// it may instead be a string "NUMBER UNIT", e.g. "210 GPa", "5 mm", "1000 kg/m^3", "200 ms".
//
// A unit is a product of factors, each a prefixed symbol with an optional integer power,
// joined by '*', '/' or a space; '/' divides by the next factor only (left to right):
//   unit   := ["1/"] factor ( ('*' | '/' | ' ') factor )*      or "" or "1" (dimensionless)
//   factor := [prefix] symbol [ '^' integer ]
//   symbol := m g s h K N Pa J W Hz  (h: hour)       prefix := G M k c m u µ n
// It evaluates to a scale to SI and a dimension (powers of kg, m, s, K):
//   value_SI = number * scale,  e.g. "5 mm" -> 0.005 with dimension m^1.
#include <array>
#include <string>
#include <string_view>

#include "ryushi/core/types.hpp"

namespace ryushi::io {

/// Powers of the SI base units kg, m, s, K.
struct Dimension {
  std::array<int, 4> power{0, 0, 0, 0};
  friend bool operator==(const Dimension&, const Dimension&) = default;
  Dimension operator*(const Dimension& o) const;
  Dimension operator/(const Dimension& o) const;
  Dimension pow(int n) const;
};

/// Dimensions that case-file keys declare.
namespace dims {
inline constexpr Dimension none{{0, 0, 0, 0}};
inline constexpr Dimension mass{{1, 0, 0, 0}};
inline constexpr Dimension length{{0, 1, 0, 0}};
inline constexpr Dimension time{{0, 0, 1, 0}};
inline constexpr Dimension temperature{{0, 0, 0, 1}};
inline constexpr Dimension velocity{{0, 1, -1, 0}};
inline constexpr Dimension acceleration{{0, 1, -2, 0}};
inline constexpr Dimension density{{1, -3, 0, 0}};
inline constexpr Dimension pressure{{1, -1, -2, 0}};       ///< also stress, Young's modulus
inline constexpr Dimension kinematic_viscosity{{0, 2, -1, 0}};
inline constexpr Dimension force{{1, 1, -2, 0}};
inline constexpr Dimension rate{{0, 0, -1, 0}};                 ///< 1/s (a strain or damage rate)
inline constexpr Dimension dynamic_viscosity{{1, -1, -1, 0}};   ///< Pa s
}  // namespace dims

/// "kg m^-3", "m s^-2", "1" (dimensionless): the dimension in base units.
std::string to_string(const Dimension& d);

/// A parsed unit: value_SI = number * scale.
struct Unit {
  Real scale = 1.0;
  Dimension dimension;
};

/// Parse a unit expression (grammar above). Throws InputError "unit 'TEXT': why" if malformed.
Unit parse_unit(std::string_view text);

/// A number with its unit, as parsed from "NUMBER UNIT" (the unit may follow without a space).
struct Quantity {
  Real number = 0;        ///< as written
  std::string unit_text;  ///< the unit as written, trimmed ("" if none)
  Unit unit;
  Real si() const { return number * unit.scale; }
};

/// Parse "NUMBER UNIT". Throws InputError "'TEXT': why" if malformed.
Quantity parse_quantity(std::string_view text);

/// Parse "NUMBER UNIT" and convert to SI, checking the dimension. Throws InputError naming the
/// unit given and the one expected, e.g. "unit 'mm' is a length (m), expected kg m^-1 s^-2".
Real parse_quantity_si(std::string_view text, const Dimension& expected);

}  // namespace ryushi::io
