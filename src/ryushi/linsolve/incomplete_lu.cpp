#include "ryushi/linsolve/incomplete_lu.hpp"

#include <fmt/format.h>

#include <Eigen/IterativeLinearSolvers>

#include "ryushi/core/error.hpp"
#include "ryushi/core/timer.hpp"

namespace ryushi::linsolve {

struct IncompleteLU::Factors {
  Eigen::IncompleteLUT<Real, int> ilut;
};

IncompleteLU::IncompleteLU(const SparseMatrix& S, const SolverParams& params, const std::string& system)
    : f_(std::make_unique<Factors>()) {
  const Stopwatch clock;
  if (S.rows() != S.cols())
    throw SolverError(fmt::format("{}: incomplete LU of a {} x {} matrix", system, S.rows(), S.cols()));
  f_->ilut.setDroptol(params.ilut_drop_tolerance);
  f_->ilut.setFillfactor(params.ilut_fill_factor);
  f_->ilut.compute(S);
  if (f_->ilut.info() != Eigen::Success)
    throw SolverError(fmt::format("{}: the incomplete LU of a block of {} unknowns failed", system, S.rows()));
  setup_seconds_ = clock.seconds();
}

IncompleteLU::~IncompleteLU() = default;

Vector IncompleteLU::solve(const Vector& r) const { return f_->ilut.solve(r); }

}  // namespace ryushi::linsolve
