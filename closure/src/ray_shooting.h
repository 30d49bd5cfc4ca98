#pragma once
/// \file ray_shooting.h (private)
/// The ray-shooting force-closure test (Liu 1999, simplified by Zheng & Qian 2005; SPEC 3),
/// generic over the wrench space's dimension: planar wrenches (3 rows) and spatial ones
/// (6 rows) go through the same code. Used by `check_ray_shooting` (planar) and by the
/// spatial checker.
///
/// The test. With `p` the mean of the primitive wrenches `w_i` (a point of the relative
/// interior of their convex hull `H`), the polar of `H - p` is
/// `P = { x : (w_i - p)^T x <= 1 for all i }`, and the origin lies in `H` iff the point `-p`
/// of `H - p` satisfies `max_{x in P} (-p)^T x <= 1`. So, with `value` that maximum:
/// * `value < 1`: the origin is in the relative interior of `H`; it is force closure iff `H`
///   is full-dimensional (the numerical rank of the `w_i - p` is the dimension), otherwise
///   the hull is flat and the grasp is marginal;
/// * `value == 1` (within the tolerance): the origin is on the boundary: marginal;
/// * `value > 1` or the LP is unbounded: the origin is outside `H`: not in equilibrium.
/// `p == 0` is handled without an LP: the origin is then the mean itself, inside the relative
/// interior, and only the rank decides (force closure or marginal).
///
/// Exactness: not exact. The LP is solved by GLPK's floating-point simplex (optionally
/// followed by its exact rational simplex on the rounded wrenches, `Lp_options::exact`), the
/// boundary band `|value - 1| <= tolerance` and the rank test (singular values relative to
/// the largest, below `tolerance`) both use `tolerance`.

#include "lp_solver.h"

#include <poinsot/closure/verdict.h>

#include <Eigen/Core>

namespace poinsot::detail {

struct Ray_shooting_result {
  Closure closure = Closure::not_in_equilibrium;
  /// `max (-p)^T x` over the polar; `+inf` when the LP is unbounded, 0 when `p == 0`.
  double value = 0.0;
  /// numerical rank of the centred wrenches `w_i - p` (full rank = the hull has an interior).
  int rank = 0;
  /// the interior point `p` (mean wrench).
  Eigen::VectorXd interior_point;
  /// when not force closure: a unit normal `n` with `w_i^T n <= 0` for every wrench (within
  /// the tolerance; strictly negative when not in equilibrium), so the external wrench `-n`
  /// cannot be resisted (its opposite `n` is not a non-negative combination of the `w_i`).
  /// In the coordinates of the input wrenches; see `grasp_units_normal`. Empty when FC.
  Eigen::VectorXd separating_normal;
};

/// decides force closure of the wrenches (columns of `wrenches`, 3 or 6 rows, at least one
/// column, all finite) by ray shooting; `solver` is reused between calls (one per thread),
/// `options.tolerance` is GLPK's feasibility tolerance and the boundary/rank tolerance (see
/// the file comment), `options.exact` re-solves with GLPK's exact simplex. An infeasible or
/// unbounded LP is a result, not an error; throws `Error` on a bad shape, a non-finite wrench,
/// a tolerance outside (0, 1), or when GLPK itself fails.
Ray_shooting_result shoot_ray(const Eigen::MatrixXd& wrenches, Lp_solver& solver, const Lp_options& options = {});

/// returns a normal of wrench space expressed for wrenches whose torques are NOT divided by
/// `r_max`: the torque components (the last one of 3, the last three of 6) are divided by
/// `r_max`, then the vector is normalised. If `n^T w <= 0` for every scaled wrench `w`, the
/// result has the same property for the unscaled wrenches, so that its opposite is an
/// unresisted external wrench in grasp units (force, torque about `o`).
Eigen::VectorXd grasp_units_normal(const Eigen::VectorXd& normal, double r_max);

}  // namespace poinsot::detail
