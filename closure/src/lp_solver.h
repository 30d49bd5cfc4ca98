#pragma once
/// \file lp_solver.h (private)
/// A small GLPK wrapper for the closure LPs (SPEC 2, 3): a dense problem in, status and
/// solution out. One `Lp_solver` keeps its GLPK workspace between solves (the hot loop of a
/// checker solves thousands of 3- or 6-row LPs). Not thread-safe: one solver per thread.

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <vector>

namespace poinsot::detail {

/// A dense LP: optimise `objective^T x` subject to `row_lower <= A x <= row_upper` and
/// `column_lower <= x <= column_upper`; infinite bounds mean "no bound", equal bounds fix.
struct Lp_problem {
  Eigen::MatrixXd A;
  Eigen::VectorXd row_lower, row_upper;
  Eigen::VectorXd column_lower, column_upper;
  Eigen::VectorXd objective;
  bool maximize = false;

  /// returns the standard form `min c^T x, A x = b, x >= 0`.
  static Lp_problem standard_form(Eigen::MatrixXd A, const Eigen::VectorXd& b, Eigen::VectorXd c);
};

enum class Lp_status { optimal, infeasible, unbounded, failed };

struct Lp_result {
  Lp_status status = Lp_status::failed;
  double objective = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd x;          ///< primal solution (when optimal)
  Eigen::VectorXd row_duals;  ///< dual values of the rows (when optimal)
  /// the final basis, one entry per row (when optimal or infeasible): a basic column's index,
  /// or `-1 - i` when row `i`'s auxiliary variable is basic (an artificial unit column)
  std::vector<int> basis;
};

struct Lp_options {
  /// re-solve with GLPK's exact rational simplex (glp_exact) after the floating-point one.
  bool exact = false;
  /// primal feasibility tolerance of the floating-point simplex (GLPK's tol_bnd).
  double tolerance = 1e-9;
};

class Lp_solver {
 public:
  Lp_solver();
  ~Lp_solver();
  Lp_solver(const Lp_solver&) = delete;
  Lp_solver& operator=(const Lp_solver&) = delete;

  /// solves the problem; an infeasible or unbounded LP is a status, not an error. Throws
  /// `Error` when `options.tolerance` is not in (0, 1) (GLPK would abort the process).
  Lp_result solve(const Lp_problem& problem, const Lp_options& options = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace poinsot::detail
