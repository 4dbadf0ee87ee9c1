#pragma once
// TimeTable: a function of time given by the rows (t_k, v_k) of a table, piecewise linear,
// t_0 < t_1 < ... strictly; its slope on [t_k, t_{k+1}) is that segment's (the last point takes
// the last segment's). Outside [t_0, t_last] it is an error (DomainError): readers check that a
// table covers the times it is asked for. Used by the wall motion of the fluid
// (fluid/motion_law.hpp) and the load history of the solid (structure/load_history.hpp).
//
// read_time_table reads a two-column CSV `time, value`: commas, semicolons or blanks between the
// columns, '#' starts a comment, one optional header line (a first row that is not numeric).
#include <string>
#include <vector>

#include "ryushi/core/types.hpp"

namespace ryushi::io {

class TimeTable {
 public:
  /// InputError "SOURCE: WHAT: ..." unless there are >= 2 rows, every value is finite and the
  /// times strictly increase. `what` names the table in messages ("motion table").
  TimeTable(std::vector<Real> times, std::vector<Real> values, std::string source, std::string what);

  Real value(Real t) const;
  Real slope(Real t) const;
  /// The largest |slope| of a segment.
  Real max_slope() const;
  Real first_time() const { return times_.front(); }
  Real last_time() const { return times_.back(); }

 private:
  std::vector<Real> times_, values_;
  std::string source_, what_;
  /// Index k of the segment [t_k, t_{k+1}] used at t; DomainError outside the table.
  std::size_t segment(Real t) const;
};

/// The table of the CSV file `path`. InputError "FILE:LINE: WHAT: ..." for an unreadable file, a
/// malformed row (not two numbers: `columns` says which, e.g. "'time, displacement' (s, m)"),
/// fewer than two rows or times that do not strictly increase.
TimeTable read_time_table(const std::string& path, const std::string& what, const std::string& columns);

}  // namespace ryushi::io
