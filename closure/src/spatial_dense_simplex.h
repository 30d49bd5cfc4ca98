#pragma once
/// \file spatial_dense_simplex.h (private)
/// A dense two-phase tableau simplex for the tiny standard-form LPs of the spatial tests
/// (SPEC 3: 6 or 7 equality rows, `n m` columns): `min c^T x, A x = b, x >= 0`. It is the
/// fast path of `Spatial_checker`; GLPK stays the reference. Floating point: feasibility is
/// decided with the tolerance given. When the simplex cannot finish cleanly (iteration cap,
/// vanishing pivots) it answers `failed` and the caller re-solves with GLPK.

#include "spatial_lp_rows.h"

#include <Eigen/Core>

#include <vector>

namespace poinsot::detail {

enum class Dense_status { optimal, infeasible, unbounded, failed };

struct Dense_result {
  Dense_status status = Dense_status::failed;
  double objective = 0.0;
  Eigen::VectorXd x;  ///< primal solution when optimal
  /// when infeasible: a Farkas vector `y` with `y^T A >= 0` (up to rounding) and `y^T b < 0`,
  /// read off the phase-1 simplex multipliers; otherwise empty.
  Row_values farkas;
  /// the final basis, one entry per row (optimal: phase 2's; infeasible: phase 1's): a
  /// column index, or `-1 - i` for the artificial column `basis_row_signs[i] e_i` of row `i`,
  /// so that the answer can be certified exactly (spatial_certify.h).
  std::vector<int> basis;
  std::vector<int> basis_row_signs;  ///< phase 1's row signs: -1 where `b_i < 0`, else +1
};

/// Reusable workspace (one per thread): solving allocates nothing once warm.
class Dense_simplex {
 public:
  /// solves `min c^T x, A x = b, x >= 0` (at most 7 rows) into `result`, whose buffers are
  /// reused (a caller that keeps it between solves of one size allocates nothing);
  /// `tolerance` is the primal feasibility tolerance (relative to `1 + |b|_inf`). Not exact.
  void solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c, double tolerance,
             Dense_result& result);

 private:
  bool pivot_loop(int cost_row, int allowed_columns, bool& unbounded);
  void pivot(int row, int column);
  void write_basis(const Eigen::VectorXd& b, Dense_result& result) const;

  int m_rows = 0, m_columns = 0, m_width = 0;  // width = columns + rows (artificials) + 1 (rhs)
  std::vector<double> m_tableau;               // (rows + 1) x width, row-major; last row = costs
  std::vector<int> m_basis;
  Row_values m_residual;  // A x - b of a solution, to check the tableau's drift
  double at(int i, int j) const { return m_tableau[static_cast<std::size_t>(i) * m_width + j]; }
  double& at(int i, int j) { return m_tableau[static_cast<std::size_t>(i) * m_width + j]; }
};

}  // namespace poinsot::detail
