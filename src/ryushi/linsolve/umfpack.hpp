#pragma once
// "umfpack": SuiteSparse UMFPACK (multifrontal LU, AMD/COLAMD ordering, BLAS-3 kernels)
// through Eigen's UmfPackSupport. Built when CMake finds libumfpack (Debian libsuitesparse-dev;
// it then defines RYUSHI_HAVE_UMFPACK); otherwise make_umfpack throws InputError saying so.
// Note: UMFPACK is GPL-2+, unlike the rest of ryushi's dependencies. See direct_solver.hpp for
// the singular-matrix checks.
#include <memory>

#include "ryushi/linsolve/linear_solver.hpp"

namespace ryushi::linsolve {

/// True when this build has UMFPACK.
bool umfpack_available();

std::unique_ptr<LinearSolver> make_umfpack(const SolverParams& params);

}  // namespace ryushi::linsolve
