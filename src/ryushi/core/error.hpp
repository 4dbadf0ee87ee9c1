#pragma once
// Errors of ryushi. Library code throws one of these, never calls exit().
// Each carries a message a user can act on: the file and key, the particle, or the solver figures.
#include <stdexcept>
#include <string>

namespace ryushi {

/// Base of every ryushi error.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input: malformed case file, unknown key, wrong type, unit or range.
/// The message starts with "FILE:LINE: key 'a.b.c': ".
class InputError : public Error {
 public:
  using Error::Error;
};

/// A particle left the domain, or the particle set is otherwise unusable; names the particle.
class DomainError : public Error {
 public:
  using Error::Error;
};

/// A linear or nonlinear solver failed; names the system, iterations and residual. Its cause
/// lets the physics that built the system add the likely reasons in its own terms.
class SolverError : public Error {
 public:
  enum class Cause {
    other,
    not_converged,  ///< an iterative solve stopped at its iteration budget
    singular,       ///< a zero row, a zero or tiny pivot, a failed factorisation
    non_finite_rhs, ///< a NaN or infinity in the right-hand side, at row()
  };
  explicit SolverError(const std::string& message, Cause cause = Cause::other, long row = -1)
      : Error(message), cause_(cause), row_(row) {}
  Cause cause() const { return cause_; }
  /// The row of a non_finite_rhs, else -1.
  long row() const { return row_; }

 private:
  Cause cause_;
  long row_;
};

/// A NaN or infinity appeared in a field; names the field and particle.
class NumericalError : public Error {
 public:
  using Error::Error;
};

}  // namespace ryushi
