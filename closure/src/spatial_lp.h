#pragma once
/// \file spatial_lp.h (private)
/// The LP solvers of the spatial tests (SPEC 3, 9): standard-form LPs
/// `min c^T x, A x = b, x >= 0`, solved by the dense simplex (GLPK when it cannot finish, or
/// when asked), and the exact LP fallback with its count.

#include "lp_solver.h"
#include "spatial_certify.h"
#include "spatial_dense_simplex.h"

#include <poinsot/closure/spatial.h>

#include <Eigen/Core>

namespace poinsot::detail {

/// One standard-form LP `min c^T x, A x = b, x >= 0`. The caller keeps one per kind of LP
/// (at a contact, the equilibrium LP ...): its size then stays the same from grasp to grasp,
/// and filling it allocates nothing.
struct Lp_workspace {
  Eigen::MatrixXd A;
  Eigen::VectorXd b, c;
};

/// A floating-point LP's answer.
struct Lp_answer {
  bool feasible = false;
  double objective = 0.0;
  Eigen::VectorXd x;  ///< when feasible
  /// dense solver, infeasible: y^T A >= 0, y^T b < 0 (the LP's rows); otherwise empty
  Row_values farkas;
  Basis basis;         ///< the final basis, for certification (GLPK: no row signs)
  bool solved = true;  ///< false: both solvers failed (certified mode: the exact LP decides)
};

/// The solvers and their answer buffer, reused between LPs and grasps (one per checker, one
/// checker per thread).
class Spatial_lp {
 public:
  explicit Spatial_lp(const Spatial_options& options) : m_options(options) {}

  /// solves the LP with the configured solver; floating point. The answer stays valid until
  /// the next solve. Throws `Solver_failure` when GLPK fails in float mode; in certified mode
  /// a failure is an answer with `solved = false`.
  const Lp_answer& solve(const Lp_workspace& lp);

  /// returns whether `A x = b, x >= 0` is feasible by CGAL's exact LP solver, unshifted
  /// (exact), and counts the call in `exact_fallbacks`.
  bool exactly_feasible(Exact_system system);
  /// returns the exact optimum of `min 1^T x` (see `detail::exact_optimum`), unshifted, or
  /// nothing when infeasible; counts the call in `exact_fallbacks`.
  std::optional<double> exact_optimum(Exact_system system);

  /// returns how many LPs went to the exact LP solver so far.
  long exact_fallbacks() const { return m_exact_fallbacks; }

  /// returns the GLPK workspace (ray shooting's LP shares it).
  Lp_solver& glpk() { return m_glpk; }

 private:
  Spatial_options m_options;  // solver, tolerance, certified
  Lp_solver m_glpk;
  Dense_simplex m_dense;
  Dense_result m_dense_result;
  Lp_answer m_answer;
  long m_exact_fallbacks = 0;
};

}  // namespace poinsot::detail
