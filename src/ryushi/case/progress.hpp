#pragma once
// A progress line for long runs: step, simulated time, wall time and estimated time left.
// On a terminal the line is redrawn in place; otherwise one line is printed every few seconds.
#include <iosfwd>
#include <string>

#include "ryushi/core/timer.hpp"
#include "ryushi/core/types.hpp"

namespace ryushi::cases {

class ProgressLine {
 public:
  /// `end_time` is the simulated time at which the run ends; `enabled = false` prints nothing.
  ProgressLine(std::ostream& out, Real end_time, bool enabled, bool terminal);
  /// Report that `step` has finished at simulated time `time`; prints when due.
  void update(long step, Real time, const std::string& note = "");
  /// The final line (always printed when enabled).
  void finish(long step, Real time);

  /// Wall seconds since construction.
  double elapsed() const;
  /// "1 h 02 min", "3 min 05 s", "12.3 s".
  static std::string format_duration(double seconds);

 private:
  void print(long step, Real time, bool final, const std::string& note = "");

  std::ostream& out_;
  Real end_time_;
  bool enabled_;
  bool terminal_;
  Stopwatch clock_;
  double last_print_ = -1e30;
};

}  // namespace ryushi::cases
