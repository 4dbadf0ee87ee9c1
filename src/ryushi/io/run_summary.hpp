#pragma once
// Run summary: one small JSON object written at the end of a run (summary.json), for scripts
// and regression checks:
//
//   {"status": "done", "case_file": "...", "case_name": "...", "version": "0.1.0", "wall_time_s": 1.5,
//    "simulated_time": 0.2, "steps": 400, "particles": 1234,
//    "statistics": {"pressure_iterations_max": 87, ...}, "info": {"solver": "...", ...}}
//
// Numbers are written in the shortest decimal that reads back to the same double; NaN and
// infinities (not JSON) are written as null. Strings are escaped per RFC 8259 (quote,
// backslash, control characters); other bytes (UTF-8) pass through.
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

namespace ryushi::io {

struct RunSummary {
  /// "done": the run reached its end; "interrupted": stopped by SIGINT/SIGTERM at simulated_time;
  /// the name of an event that ended it early (scheme::RunEvent: "no_equilibrium", ...), with
  /// info["event"] saying why.
  std::string status = "done";
  std::string case_file;
  std::string case_name;
  std::string version;
  double wall_time_s = 0;
  double simulated_time = 0;  ///< s
  long steps = 0;
  long particles = 0;
  /// Solver statistics: iterations, residuals, ... by name.
  std::map<std::string, double> statistics;
  /// Free-form text: solver names, host, start time, ...
  std::map<std::string, std::string> info;
};

/// The summary as a JSON document (pretty-printed, ending in a newline).
std::string to_json(const RunSummary& summary);

/// Write `to_json(summary)` to `path` atomically.
void write_run_summary(const std::filesystem::path& path, const RunSummary& summary);

/// `s` as a JSON string literal, quotes included.
std::string json_quote(std::string_view s);

/// `x` as a JSON number (shortest round-trip decimal), or null if it is not finite.
std::string json_number(double x);

}  // namespace ryushi::io
