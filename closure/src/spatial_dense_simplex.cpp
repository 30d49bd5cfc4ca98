#include "spatial_dense_simplex.h"

#include <cmath>
#include <limits>

namespace poinsot::detail {
namespace {

constexpr double pivot_tolerance = 1e-11;
constexpr double cost_tolerance = 1e-11;

}  // namespace

void Dense_simplex::pivot(int row, int column) {
  double* pivot_row = &at(row, 0);
  const double scale = 1.0 / pivot_row[column];
  for (int j = 0; j < m_width; ++j) pivot_row[j] *= scale;
  pivot_row[column] = 1.0;
  for (int i = 0; i <= m_rows; ++i) {
    if (i == row) continue;
    double* target = &at(i, 0);
    const double factor = target[column];
    if (factor == 0.0) continue;
    for (int j = 0; j < m_width; ++j) target[j] -= factor * pivot_row[j];
    target[column] = 0.0;
  }
  m_basis[row] = column;
}

// Minimises the cost row over the first `allowed_columns` columns. Dantzig's rule, switching
// to Bland's rule (no cycling) after a run of degenerate pivots. Returns false on the
// iteration cap; sets `unbounded` when a column has no positive pivot.
bool Dense_simplex::pivot_loop(int cost_row, int allowed_columns, bool& unbounded) {
  unbounded = false;
  const int rhs = m_width - 1;
  const int iteration_cap = 50 + 10 * (m_columns + m_rows);
  int degenerate_run = 0;
  for (int iteration = 0; iteration < iteration_cap; ++iteration) {
    const bool bland = degenerate_run > 2 * m_rows;
    int entering = -1;
    double best = -cost_tolerance;
    for (int j = 0; j < allowed_columns; ++j) {
      const double reduced = at(cost_row, j);
      if (reduced < best) {
        entering = j;
        if (bland) break;
        best = reduced;
      }
    }
    if (entering < 0) return true;
    int leaving = -1;
    double best_ratio = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m_rows; ++i) {
      const double a = at(i, entering);
      if (a <= pivot_tolerance) continue;
      const double ratio = std::max(at(i, rhs), 0.0) / a;
      if (ratio < best_ratio - 1e-14 ||
          (ratio <= best_ratio + 1e-14 && leaving >= 0 && m_basis[i] < m_basis[leaving])) {
        best_ratio = std::min(ratio, best_ratio);
        leaving = i;
      }
    }
    if (leaving < 0) {
      unbounded = true;
      return true;
    }
    degenerate_run = best_ratio == 0.0 ? degenerate_run + 1 : 0;
    pivot(leaving, entering);
  }
  return false;
}

void Dense_simplex::write_basis(const Eigen::VectorXd& b, Dense_result& result) const {
  result.basis.resize(static_cast<std::size_t>(m_rows));
  result.basis_row_signs.resize(static_cast<std::size_t>(m_rows));
  for (int i = 0; i < m_rows; ++i) {
    result.basis[i] = m_basis[i] < m_columns ? m_basis[i] : -1 - (m_basis[i] - m_columns);
    result.basis_row_signs[i] = b[i] < 0.0 ? -1 : 1;
  }
}

void Dense_simplex::solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
                          double tolerance, Dense_result& result) {
  result.status = Dense_status::failed;
  result.objective = 0.0;
  result.farkas.resize(0);
  result.basis.clear();
  result.basis_row_signs.clear();
  m_rows = static_cast<int>(A.rows());
  m_columns = static_cast<int>(A.cols());
  m_width = m_columns + m_rows + 1;
  const int rhs = m_width - 1;
  m_tableau.assign(static_cast<std::size_t>(m_rows + 1) * m_width, 0.0);
  m_basis.assign(m_rows, 0);
  const double b_scale = 1.0 + b.lpNorm<Eigen::Infinity>();

  // Phase 1: artificial basis, rows signed so that the right-hand side is non-negative.
  for (int i = 0; i < m_rows; ++i) {
    const double sign = b[i] < 0.0 ? -1.0 : 1.0;
    for (int j = 0; j < m_columns; ++j) at(i, j) = sign * A(i, j);
    at(i, m_columns + i) = 1.0;
    at(i, rhs) = sign * b[i];
    m_basis[i] = m_columns + i;
    for (int j = 0; j < m_columns; ++j) at(m_rows, j) -= at(i, j);
    at(m_rows, rhs) -= at(i, rhs);
  }
  bool unbounded = false;
  if (!pivot_loop(m_rows, m_columns, unbounded) || unbounded) return;
  if (-at(m_rows, rhs) > tolerance * b_scale) {
    result.status = Dense_status::infeasible;
    // Phase-1 multipliers pi (reduced cost of artificial i is 1 - pi_i) satisfy pi^T S A <= 0
    // and pi^T S b > 0 with S the row signs: y = -S pi.
    result.farkas.resize(m_rows);
    for (int i = 0; i < m_rows; ++i)
      result.farkas[i] = -(b[i] < 0.0 ? -1.0 : 1.0) * (1.0 - at(m_rows, m_columns + i));
    write_basis(b, result);
    return;
  }
  // Drive the remaining artificials out of the basis (a row with no usable pivot is redundant).
  for (int i = 0; i < m_rows; ++i) {
    if (m_basis[i] < m_columns) continue;
    int column = -1;
    double largest = 1e-9;
    for (int j = 0; j < m_columns; ++j)
      if (std::abs(at(i, j)) > largest) {
        largest = std::abs(at(i, j));
        column = j;
      }
    if (column >= 0) pivot(i, column);
  }
  // Phase 2: the true costs, reduced against the current basis (artificials cost 0 and never enter).
  for (int j = 0; j < m_width; ++j) at(m_rows, j) = j < m_columns ? c[j] : 0.0;
  for (int i = 0; i < m_rows; ++i) {
    const double cost = m_basis[i] < m_columns ? c[m_basis[i]] : 0.0;
    if (cost == 0.0) continue;
    for (int j = 0; j < m_width; ++j) at(m_rows, j) -= cost * at(i, j);
  }
  if (!pivot_loop(m_rows, m_columns, unbounded)) return;
  if (unbounded) {
    result.status = Dense_status::unbounded;
    return;
  }
  result.x.setZero(m_columns);
  for (int i = 0; i < m_rows; ++i)
    if (m_basis[i] < m_columns) result.x[m_basis[i]] = std::max(at(i, rhs), 0.0);
  // A drifted tableau is not trusted: the caller re-solves with GLPK.
  m_residual.noalias() = A * result.x;
  m_residual -= b;
  if (m_residual.lpNorm<Eigen::Infinity>() > 1e3 * tolerance * b_scale) return;
  result.objective = c.dot(result.x);
  result.status = Dense_status::optimal;
  write_basis(b, result);
}

}  // namespace poinsot::detail
