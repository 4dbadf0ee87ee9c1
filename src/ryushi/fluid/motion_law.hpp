#pragma once
// MotionLaw: a prescribed displacement d(t) (m) along a direction, and its rate d'(t) (m/s),
// the time functions of [boundary.NAME] type = "motion" (wall_motion.hpp):
//
//   "harmonic"    d(t) = A sin(omega t),                    d'(t) = A omega cos(omega t)
//   "wave_maker"  d(t) = A {1 + sin(2 pi t/T - pi/2)}       (21) of the seed (method.md 6.3),
//                 d'(t) = A (2 pi/T) cos(2 pi t/T - pi/2)   (starts at rest at d = 0, swings 0..2A;
//                 evaluated as A (1 - cos(omega t)) and A omega sin(omega t), exact at t = 0)
//   "table"       d(t) piecewise linear through (t_k, d_k) (io/time_table.hpp), d'(t) its slope;
//                 outside the table it is an error (DomainError): the case reader checks that
//                 the table covers [0, simulation.end_time].
//
// omega = 2 pi / T = 2 pi f for both periodic laws.
#include <optional>
#include <string>
#include <vector>

#include "ryushi/core/types.hpp"
#include "ryushi/io/time_table.hpp"

namespace ryushi::fluid {

class MotionLaw {
 public:
  enum class Type { harmonic, wave_maker, table };

  /// A sin(omega t). Requires omega > 0 (not checked here: the case reader does).
  static MotionLaw harmonic(Real amplitude, Real omega);
  /// A {1 + sin(omega t - pi/2)}, omega = 2 pi / T.
  static MotionLaw wave_maker(Real amplitude, Real omega);
  /// Piecewise linear through (times[k], displacements[k]); InputError naming `source` unless
  /// there are >= 2 points, times strictly increase and every value is finite.
  static MotionLaw table(std::vector<Real> times, std::vector<Real> displacements, const std::string& source);

  Type type() const { return type_; }
  Real displacement(Real t) const;  ///< d(t), m
  Real velocity(Real t) const;      ///< d'(t), m/s
  /// An upper bound of |d'(t)| over all t (A omega, or the largest slope of the table): the
  /// wall speed that enters the Courant limit of the time step.
  Real max_speed() const;
  /// The time range where the law is defined: (-inf, inf) for the periodic laws.
  Real first_time() const;
  Real last_time() const;

 private:
  friend MotionLaw read_motion_table(const std::string& path);
  Type type_ = Type::harmonic;
  Real amplitude_ = 0, omega_ = 0;
  std::optional<io::TimeTable> table_;
};

/// Reads a two-column CSV table `time, displacement` (SI: s, m; io::read_time_table).
MotionLaw read_motion_table(const std::string& path);

}  // namespace ryushi::fluid
