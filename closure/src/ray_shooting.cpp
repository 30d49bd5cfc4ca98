#include "ray_shooting.h"

#include <poinsot/geometry/error.h>

#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <string>

namespace poinsot::detail {
namespace {

/// The polar LP `max (-p)^T x, (w_i - p)^T x <= 1, x free`, optionally capped by
/// `(-p)^T x <= cap` (which makes it bounded).
Lp_problem polar_problem(const Eigen::MatrixXd& centred, const Eigen::VectorXd& p, double cap) {
  const Eigen::Index dimension = centred.rows(), count = centred.cols();
  const bool capped = std::isfinite(cap);
  const double infinity = std::numeric_limits<double>::infinity();
  Lp_problem problem;
  problem.A.resize(count + (capped ? 1 : 0), dimension);
  problem.A.topRows(count) = centred.transpose();
  problem.row_lower = Eigen::VectorXd::Constant(problem.A.rows(), -infinity);
  problem.row_upper = Eigen::VectorXd::Ones(problem.A.rows());
  if (capped) {
    problem.A.row(count) = -p.transpose();
    problem.row_upper[count] = cap;
  }
  problem.column_lower = Eigen::VectorXd::Constant(dimension, -infinity);
  problem.column_upper = Eigen::VectorXd::Constant(dimension, infinity);
  problem.objective = -p;
  problem.maximize = true;
  return problem;
}

Lp_result solve_or_throw(Lp_solver& solver, const Lp_problem& problem, const Lp_options& options) {
  Lp_result result = solver.solve(problem, options);
  if (result.status == Lp_status::failed) throw Solver_failure("ray shooting: GLPK failed to solve the polar LP");
  return result;
}

}  // namespace

Ray_shooting_result shoot_ray(const Eigen::MatrixXd& wrenches, Lp_solver& solver, const Lp_options& options) {
  const Eigen::Index dimension = wrenches.rows(), count = wrenches.cols();
  if ((dimension != 3 && dimension != 6) || count == 0)
    throw Error("ray shooting: wrenches must be 3 or 6 rows and at least one column");
  if (!wrenches.allFinite()) throw Error("ray shooting: a wrench has a coordinate that is not finite");
  if (!(options.tolerance > 0.0 && options.tolerance < 1.0))
    throw Error("ray shooting: tolerance must be in (0, 1), got " + std::to_string(options.tolerance));

  Ray_shooting_result result;
  result.interior_point = wrenches.rowwise().mean();
  const Eigen::VectorXd& p = result.interior_point;
  const Eigen::MatrixXd centred = wrenches.colwise() - p;

  // Numerical rank of the centred wrenches: the hull is full-dimensional iff it is `dimension`.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeFullU);
  const Eigen::VectorXd& singular = svd.singularValues();
  const double largest = singular.size() > 0 ? singular[0] : 0.0;
  result.rank = 0;
  for (Eigen::Index i = 0; i < singular.size(); ++i)
    if (singular[i] > options.tolerance * largest && singular[i] > 0.0) ++result.rank;
  const bool full = result.rank == dimension;
  // A normal of the flat hull's affine span, oriented so that p^T u <= 0.
  auto flat_normal = [&] {
    Eigen::VectorXd u = svd.matrixU().col(dimension - 1);
    if (p.dot(u) > 0.0) u = -u;
    return u;
  };

  if ((p.array() == 0.0).all()) {
    // The mean is the origin: it lies in the relative interior of the hull. (A mean merely
    // close to the origin needs no special case: the LP's objective is then small.)
    result.value = 0.0;
    result.closure = full ? Closure::force_closure : Closure::marginal;
    if (!full) result.separating_normal = flat_normal();
    return result;
  }

  const double infinity = std::numeric_limits<double>::infinity();
  Lp_result lp = solve_or_throw(solver, polar_problem(centred, p, infinity), options);
  if (lp.status == Lp_status::unbounded) {
    // The origin is off the hull's affine span (the polar is unbounded towards -p): capping
    // the objective at 2 gives x* with w_i^T x* <= 1 + p^T x* = -1 for every wrench.
    result.value = infinity;
    result.closure = Closure::not_in_equilibrium;
    lp = solve_or_throw(solver, polar_problem(centred, p, 2.0), options);
    if (lp.status != Lp_status::optimal) throw Solver_failure("ray shooting: GLPK failed on the capped polar LP");
    result.separating_normal = lp.x.normalized();
    return result;
  }
  if (lp.status != Lp_status::optimal)  // x = 0 is always feasible: anything else is a failure
    throw Solver_failure("ray shooting: GLPK reported the polar LP infeasible");
  result.value = lp.objective;
  if (result.value < 1.0 - options.tolerance) {
    // The origin is in the relative interior of the hull.
    result.closure = full ? Closure::force_closure : Closure::marginal;
    if (!full) result.separating_normal = flat_normal();
    return result;
  }
  // value >= 1: w_i^T x* <= 1 + p^T x* = 1 - value <= 0 for every wrench.
  result.closure = result.value <= 1.0 + options.tolerance ? Closure::marginal : Closure::not_in_equilibrium;
  result.separating_normal = lp.x.normalized();
  return result;
}

Eigen::VectorXd grasp_units_normal(const Eigen::VectorXd& normal, double r_max) {
  Eigen::VectorXd result = normal;
  const Eigen::Index torques = normal.size() == 3 ? 1 : 3;
  result.tail(torques) /= r_max;
  const double length = result.norm();
  if (length > 0.0) result /= length;
  return result;
}

}  // namespace poinsot::detail
