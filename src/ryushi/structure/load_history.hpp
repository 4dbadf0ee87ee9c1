#pragma once
// The load history of a solid's boundary (keys `history`, `ramp_time`, `file` of the types
// "displacement" and "traction"): its prescribed displacement or traction is the value the
// boundary gives times a factor f(t) of the simulated time (the load parameter):
//   "constant"  f = 1 from t = 0 (the default: a static solid's loads);
//   "ramp"      f = min(t / ramp_time, 1), ramp_time (s) > 0, default simulation.end_time;
//   "table"     f piecewise linear through the rows (t, f) of `file` (CSV `time, factor`,
//               io/time_table.hpp: times strictly increasing), which must cover
//               [0, simulation.end_time].
// Gravity is constant. The static solid solves one equilibrium per time step of these loads
// (static_solid_scheme.hpp).
#include <optional>
#include <string>

#include "ryushi/io/time_table.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::structure {

class LoadHistory {
 public:
  enum class Type { constant, ramp, table };

  /// The history of boundary `b` (InputError naming its key for a ramp_time <= 0, a key of
  /// another history, a missing or unreadable file, a table that does not increase in time or
  /// does not cover [0, end_time]).
  static LoadHistory of(const io::BoundarySpec& b, Real end_time);

  Type type() const { return type_; }
  Real factor(Real t) const;
  /// Two boundaries with the same history share one right-hand side (equal descriptions).
  std::string description() const;

 private:
  Type type_ = Type::constant;
  Real ramp_time_ = 0;
  std::optional<io::TimeTable> table_;
  std::string file_;
};

}  // namespace ryushi::structure
