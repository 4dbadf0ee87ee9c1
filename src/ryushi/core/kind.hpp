#pragma once
// What a particle is. Strings are used in case files and output; the enum in code.
#include <cstdint>
#include <optional>
#include <string_view>

namespace ryushi {

enum class Kind : std::uint8_t {
  fluid = 0,      ///< incompressible fluid (MPS)
  wall = 1,       ///< wall particle: takes part in the pressure solve
  dummy = 2,      ///< behind the wall: counts only toward number density
  solid = 3,      ///< thick elastic / plastic solid
  thin_wall = 4,  ///< one row of particles of a thin-walled structure
};

inline constexpr int kind_count = 5;

constexpr std::string_view to_string(Kind k) {
  switch (k) {
    case Kind::fluid: return "fluid";
    case Kind::wall: return "wall";
    case Kind::dummy: return "dummy";
    case Kind::solid: return "solid";
    case Kind::thin_wall: return "thin_wall";
  }
  return "unknown";
}

/// Parse a kind name; nullopt if it is not one.
constexpr std::optional<Kind> kind_from_string(std::string_view s) {
  for (int k = 0; k < kind_count; ++k)
    if (to_string(static_cast<Kind>(k)) == s) return static_cast<Kind>(k);
  return std::nullopt;
}

}  // namespace ryushi
