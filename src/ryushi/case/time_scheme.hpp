#pragma once
// TimeScheme<dim>: what a solver does to a Context each step. A scheme reads as a short list
// of stage calls. Schemes are chosen by the string `simulation.solver` of the case file and
// registered in register_builtin_schemes() (scheme_registry.cpp).
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "ryushi/case/context.hpp"
#include "ryushi/io/case_spec.hpp"

namespace ryushi::cases {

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

template <int dim>
using SchemeFactory = std::function<std::unique_ptr<TimeScheme<dim>>(const io::CaseSpec&)>;

/// Known solver names.
std::vector<std::string> scheme_names();

/// The scheme named by spec.simulation.solver; InputError listing the known names otherwise.
template <int dim>
std::unique_ptr<TimeScheme<dim>> make_scheme(const io::CaseSpec& spec);

}  // namespace ryushi::cases
