// The inelastic steels of the structure tests, as case-file material keys (density and
// poisson are the template's): the viscoplastic one of references.md 4.1's suggested set
// (tau = 1/(gamma H) = 0.05 s) and a creep one whose rupture time at its reference stress is
// 1000/7 h (references.md 4.3).
#pragma once

#include <string_view>

namespace ryushi::structure::test {

inline constexpr std::string_view viscoplastic_steel = R"(model = "viscoplastic"
young = "200 GPa"
yield_stress = "200 MPa"
hardening = "20 GPa"
viscosity = "1e9 Pa s")";

inline constexpr std::string_view creep_steel = R"(model = "creep"
young = "160 GPa"
reference_stress = "250 MPa"
creep_rate = "1e-5 1/h"
creep_exponent = 5
damage_rate = "1e-3 1/h"
damage_stress_exponent = 4
damage_exponent = 6)";

}  // namespace ryushi::structure::test
