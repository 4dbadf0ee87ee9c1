#pragma once
// The SolverParams of the linear-solver tests: a backend by name, tolerance 1e-10 unless given.
#include <string>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve::test {

inline SolverParams params_for(const std::string& type, Real tolerance = 1e-10) {
  SolverParams p;
  p.type = type;
  p.tolerance = tolerance;
  p.system_name = "test system";
  return p;
}

}  // namespace ryushi::linsolve::test
