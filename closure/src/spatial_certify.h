#pragma once
/// \file spatial_certify.h (private)
/// Exact answers for the small linear systems of the spatial tests (SPEC 9): a floating-point
/// simplex finds a basis; the basis system (6 or 7 unknowns) is then solved exactly and its
/// signs checked exactly -- CGAL intervals first, exact rationals when an interval straddles
/// zero -- so that the answer holds for the exact wrenches (`Primitive_wrench_3`: the given
/// doubles, torques formed exactly). A basis that the exact check rejects goes to CGAL's
/// exact LP solver (`exactly_feasible`).

#include "spatial_lp_rows.h"

#include <poinsot/geometry/wrench.h>

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace poinsot::detail {

/// The system `A x = b, x >= 0`: column `j` of `A` is the exact wrench `j` about `reference`
/// (force `direction`, torque `torque_scale ((point - reference) x direction + pitch
/// direction)`), with a seventh row of ones when `sum_row` is set; `b` holds 6 or 7 doubles.
/// `torque_scale` is a power of two near `1 / r_max`, the same as the floating-point LP's, so
/// that both systems are the same up to rounding (a phase-1 basis is a Farkas certificate for
/// one scaling of the rows only).
///
/// With `shift = delta > 0` (a power of two) the system asks for a solution with `x_j >= delta`
/// on every pyramid edge -- a column whose `direction` is its floating-point `force` and whose
/// pitch is 0 -- instead (the basis then solves `A x' = b - delta sum_edges A_j` with
/// `x' = x - delta` on the edges): a float basis of that system survives the tiny negative
/// values that rounding gives degenerate basic variables, and its solution is strictly
/// positive on every edge.
struct Exact_system {
  std::span<const Primitive_wrench_3> wrenches;
  Vector3 reference = Vector3::Zero();
  bool sum_row = false;
  Row_values b;
  double shift = 0.0;
  double torque_scale = 1.0;

  int rows() const { return sum_row ? 7 : 6; }
};

/// A simplex basis: one entry per row, a column index `j >= 0`, or `artificial(i)` for the
/// artificial unit column `row_signs[i] e_i` of row `i` (phase 1 signs each row so that its
/// right-hand side is non-negative; the sign matters for the Farkas test only).
struct Basis {
  std::vector<int> entries;
  std::vector<int> row_signs;  ///< +1 or -1 per row; empty: all +1

  bool empty() const { return entries.empty(); }
  int row_sign(int row) const { return row_signs.empty() ? 1 : row_signs[row]; }
};
constexpr int artificial(int row) { return -1 - row; }

/// returns the exact signs (-1, 0, 1) of the basic solution, one per basis entry: of
/// `delta + x'_B` for a basic column and of `x'_B` for a basic artificial, where
/// `x'_B = B^-1 (b - delta A 1)`; nothing when `B` is singular. Exact.
std::optional<std::vector<int>> basic_solution_signs(const Exact_system& system, const Basis& basis);

/// returns true when the basis is primal feasible exactly: every basic column's value is
/// `>= 0` and every basic artificial's value is `0`, so that `A x = b, x >= 0` has a solution
/// (with `x >= delta` when shifted). `support` (optional) receives the columns with a
/// strictly positive value (every column when shifted). Exact.
bool is_feasible_basis(const Exact_system& system, const Basis& basis, std::vector<int>* support = nullptr);

/// returns true when the phase-1 basis proves the system infeasible exactly: with `pi`
/// solving `B^T pi = c_B` (phase-1 costs: 1 for artificials, 0 for columns), `pi^T A_j <= 0`
/// for every column and `pi^T (b - delta A 1) > 0`, so `y = -pi` is a Farkas certificate
/// (`y^T A >= 0`, `y^T (b - delta A 1) < 0`): the cone of the columns is not R^6, and with
/// `delta = 0` it does not hold `b`. `farkas` (optional) receives `y` in floating point. Exact.
bool proves_infeasible(const Exact_system& system, const Basis& basis, Eigen::VectorXd* farkas = nullptr);

/// returns true when `y . w > 0` for every exact wrench `w` about `reference` (torques times
/// `torque_scale`): the wrenches lie strictly on one side of a hyperplane through the origin,
/// so the origin is not in their convex hull (not in equilibrium). A separator with a margin,
/// as the equilibrium LP's phase 1 gives, needs no exact basis. Exact.
bool separates_strictly(std::span<const Primitive_wrench_3> wrenches, const Vector3& reference, double torque_scale,
                         const Eigen::VectorXd& y);

/// returns true when `A x = b, x >= 0` has a solution, decided by CGAL's exact LP solver on
/// the exact entries (binary floating point of unbounded precision). Exact; slow
/// (milliseconds): the fallback for bases that `is_feasible_basis` / `proves_infeasible` reject.
bool exactly_feasible(const Exact_system& system);

/// returns the optimum of `min 1^T x, A x = b, x >= 0` by CGAL's exact LP solver (rounded to
/// double once), or nothing when it is infeasible: FC_Test_1's quality for an LP that only the
/// exact solver decided. Exact up to the final rounding; slow (milliseconds).
std::optional<double> exact_optimum(const Exact_system& system);

/// returns the rank of the exact wrenches about `reference` (6 x N). Exact (rationals).
int exact_wrench_rank(std::span<const Primitive_wrench_3> wrenches, const Vector3& reference);

}  // namespace poinsot::detail
