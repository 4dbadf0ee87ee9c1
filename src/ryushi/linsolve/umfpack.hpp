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

/// The direct solver a system gets by default: "umfpack" where built (its BLAS-3 factorisation,
/// with Debian's OpenBLAS, is 8x Eigen's on a 2D solid of 15k particles: bench/README.md), else
/// "sparse_lu".
inline const char* default_direct_solver() { return umfpack_available() ? "umfpack" : "sparse_lu"; }

}  // namespace ryushi::linsolve
