#pragma once
// TimeScheme<dim>: what a solver does to the run's Context: set up once, then (if transient)
// one step at a time. A scheme reads as a short list of stage calls. Schemes are registered
// with their case section in case/scheme_registry.cpp (scheme_info.hpp).
#include <map>
#include <string>

#include "ryushi/scheme/context.hpp"

namespace ryushi::scheme {

template <int dim>
class TimeScheme {
 public:
  virtual ~TimeScheme() = default;
  /// Called once after the particles are built and before the first snapshot.
  virtual void initialize(Context<dim>& ctx) = 0;
  /// False for schemes without a time march (a static solve, particle generation only).
  virtual bool transient() const = 0;
  /// Advance one step; returns the time step taken (s).
  virtual Real step(Context<dim>& ctx) = 0;
  /// Solver statistics for the run summary (iterations, residuals, ...).
  virtual std::map<std::string, double> statistics() const { return {}; }
};

}  // namespace ryushi::scheme
