#include "ryushi/fluid/motion_law.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ryushi/core/error.hpp"
#include "ryushi/io/time_table.hpp"

namespace ryushi::fluid {

MotionLaw MotionLaw::harmonic(Real amplitude, Real omega) {
  MotionLaw m;
  m.type_ = Type::harmonic;
  m.amplitude_ = amplitude;
  m.omega_ = omega;
  return m;
}

MotionLaw MotionLaw::wave_maker(Real amplitude, Real omega) {
  MotionLaw m = harmonic(amplitude, omega);
  m.type_ = Type::wave_maker;
  return m;
}

MotionLaw MotionLaw::table(std::vector<Real> times, std::vector<Real> displacements, const std::string& source) {
  MotionLaw m;
  m.type_ = Type::table;
  m.table_.emplace(std::move(times), std::move(displacements), source, "motion table");
  return m;
}

Real MotionLaw::displacement(Real t) const {
  switch (type_) {
    case Type::harmonic: return amplitude_ * std::sin(omega_ * t);
    case Type::wave_maker: return amplitude_ * (1 - std::cos(omega_ * t));  // = A {1 + sin(omega t - pi/2)}
    case Type::table: return table_->value(t);
  }
  return 0;
}

Real MotionLaw::velocity(Real t) const {
  switch (type_) {
    case Type::harmonic: return amplitude_ * omega_ * std::cos(omega_ * t);
    case Type::wave_maker: return amplitude_ * omega_ * std::sin(omega_ * t);  // exactly 0 at t = 0
    case Type::table: return table_->slope(t);
  }
  return 0;
}

Real MotionLaw::max_speed() const {
  return type_ == Type::table ? table_->max_slope() : std::abs(amplitude_ * omega_);
}

Real MotionLaw::first_time() const {
  return type_ == Type::table ? table_->first_time() : -std::numeric_limits<Real>::infinity();
}

Real MotionLaw::last_time() const {
  return type_ == Type::table ? table_->last_time() : std::numeric_limits<Real>::infinity();
}

MotionLaw read_motion_table(const std::string& path) {
  MotionLaw m;
  m.type_ = MotionLaw::Type::table;
  m.table_ = io::read_time_table(path, "motion table", "'time, displacement' (s, m)");
  return m;
}

}  // namespace ryushi::fluid
