#include "ryushi/structure/exact_solutions.hpp"

#include <cmath>

namespace ryushi::structure {

namespace {
/// (E, nu) that enter the plane-stress displacement formulas.
std::array<Real, 2> effective(Real young, Real poisson, bool plane_strain) {
  if (!plane_strain) return {young, poisson};
  return {young / (1 - poisson * poisson), poisson / (1 - poisson)};
}
}  // namespace

Vec<2> TimoshenkoBeam::displacement(const Vec<2>& p) const {
  const auto [e, nu] = effective(young, poisson, plane_strain);
  const Real i = depth * depth * depth / 12, x = p.x(), y = p.y(), d2 = depth * depth;
  const Real c = load / (6 * e * i);
  return {-c * y * ((6 * length - 3 * x) * x + (2 + nu) * (y * y - d2 / 4)),
          c * (3 * nu * y * y * (length - x) + (4 + 5 * nu) * d2 * x / 4 + (3 * length - x) * x * x)};
}

PlaneStress TimoshenkoBeam::stress(const Vec<2>& p) const {
  const Real i = depth * depth * depth / 12, x = p.x(), y = p.y();
  return {-load * (length - x) * y / i, 0.0, load / (2 * i) * (depth * depth / 4 - y * y)};
}

Real TimoshenkoBeam::tip_deflection() const { return displacement(Vec<2>(length, 0)).y(); }

Vec<2> KirschPlate::displacement(const Vec<2>& p) const {
  const Real mu = young / (2 * (1 + poisson));
  const Real k = plane_strain ? 3 - 4 * poisson : (3 - poisson) / (1 + poisson);
  const Real r = p.norm(), t = std::atan2(p.y(), p.x()), a = radius, q = a / r;
  const Real c = a * stress_far / (8 * mu);
  return {c * ((r / a) * (k + 1) * std::cos(t) + 2 * q * ((1 + k) * std::cos(t) + std::cos(3 * t)) -
               2 * q * q * q * std::cos(3 * t)),
          c * ((r / a) * (k - 3) * std::sin(t) + 2 * q * ((1 - k) * std::sin(t) + std::sin(3 * t)) -
               2 * q * q * q * std::sin(3 * t))};
}

PlaneStress KirschPlate::stress(const Vec<2>& p) const {
  const Real r = p.norm(), t = std::atan2(p.y(), p.x()), q2 = radius * radius / (r * r), q4 = q2 * q2;
  const Real s = stress_far;
  return {s * (1 - q2 * (1.5 * std::cos(2 * t) + std::cos(4 * t)) + 1.5 * q4 * std::cos(4 * t)),
          s * (-q2 * (0.5 * std::cos(2 * t) - std::cos(4 * t)) - 1.5 * q4 * std::cos(4 * t)),
          s * (-q2 * (0.5 * std::sin(2 * t) + std::sin(4 * t)) + 1.5 * q4 * std::sin(4 * t))};
}

}  // namespace ryushi::structure
