#pragma once
/// \file error.h
/// The one project exception type. Library code throws `Error` for bad input (a malformed
/// file, a zero normal, a non-simple polygon ...); the message is one line naming the problem
/// and where it is. Expected outcomes (an infeasible LP, a ray that misses) are return values.
/// A solver that fails on valid input throws `Solver_failure`, derived from `Error`.

#include <stdexcept>
#include <string>

namespace poinsot {

/// Bad input: the message names the problem and its location ("contact 3: zero normal").
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Not bad input: a numerical solver (GLPK, Qhull, CGAL) failed on input that was valid. It
/// derives from `Error` so that one handler catches every project error; the command line
/// reports it as an internal failure (exit status 1), not as bad input (2).
class Solver_failure : public Error {
 public:
  using Error::Error;
};

}  // namespace poinsot
