#pragma once
// Wall-clock timing of the parts of a step or a solve, for the run summary and the benchmarks.
//
//   Stopwatch w;            ... w.seconds()       seconds since it started (or restart())
//   { ScopedTimer t(total); ... }                 adds the seconds of the scope to `total`
#include <chrono>

namespace ryushi {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

/// Adds the wall seconds between its construction and its destruction to `total`.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& total) : total_(total) {}
  ~ScopedTimer() { total_ += watch_.seconds(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;
  /// Seconds so far.
  double seconds() const { return watch_.seconds(); }

 private:
  double& total_;
  Stopwatch watch_;
};

}  // namespace ryushi
