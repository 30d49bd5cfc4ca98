#include "exact_matrix.h"

#include <numeric>
#include <utility>

namespace poinsot::detail {

Rational_matrix Rational_matrix::transposed() const {
  Rational_matrix result(columns(), rows());
  for (std::size_t i = 0; i < rows(); ++i)
    for (std::size_t j = 0; j < columns(); ++j) result(j, i) = (*this)(i, j);
  return result;
}

Rational_matrix Rational_matrix::operator*(const Rational_matrix& other) const {
  Rational_matrix result(rows(), other.columns());
  for (std::size_t i = 0; i < rows(); ++i)
    for (std::size_t k = 0; k < columns(); ++k) {
      const Rational& factor = (*this)(i, k);
      if (CGAL::is_zero(factor)) continue;
      for (std::size_t j = 0; j < other.columns(); ++j) result(i, j) += factor * other(k, j);
    }
  return result;
}

Row_echelon reduced_row_echelon(const Rational_matrix& matrix, std::vector<std::size_t> column_order) {
  if (column_order.empty()) {
    column_order.resize(matrix.columns());
    std::iota(column_order.begin(), column_order.end(), std::size_t{0});
  }
  Rational_matrix work = matrix;
  const std::size_t rows = work.rows(), columns = work.columns();
  std::vector<std::size_t> pivots;
  std::size_t next_row = 0;
  for (const std::size_t column : column_order) {
    if (next_row == rows) break;
    std::size_t pivot_row = next_row;
    while (pivot_row < rows && CGAL::is_zero(work(pivot_row, column))) ++pivot_row;
    if (pivot_row == rows) continue;
    for (std::size_t j = 0; j < columns; ++j) std::swap(work(pivot_row, j), work(next_row, j));
    const Rational pivot = work(next_row, column);
    for (std::size_t j = 0; j < columns; ++j) work(next_row, j) /= pivot;
    for (std::size_t i = 0; i < rows; ++i) {
      if (i == next_row || CGAL::is_zero(work(i, column))) continue;
      const Rational factor = work(i, column);
      for (std::size_t j = 0; j < columns; ++j) work(i, j) -= factor * work(next_row, j);
    }
    pivots.push_back(column);
    ++next_row;
  }
  Row_echelon result;
  result.rows = Rational_matrix(next_row, columns);
  for (std::size_t i = 0; i < next_row; ++i)
    for (std::size_t j = 0; j < columns; ++j) result.rows(i, j) = work(i, j);
  result.pivots = std::move(pivots);
  return result;
}

Rational_matrix null_space(const Rational_matrix& matrix, const std::vector<std::size_t>& column_order) {
  const Row_echelon echelon = reduced_row_echelon(matrix);
  const std::size_t columns = matrix.columns();
  std::vector<bool> is_pivot(columns, false);
  for (const std::size_t pivot : echelon.pivots) is_pivot[pivot] = true;
  Rational_matrix basis(columns - echelon.pivots.size(), columns);
  std::size_t row = 0;
  for (std::size_t free = 0; free < columns; ++free) {
    if (is_pivot[free]) continue;
    basis(row, free) = 1;
    for (std::size_t i = 0; i < echelon.pivots.size(); ++i) basis(row, echelon.pivots[i]) = -echelon.rows(i, free);
    ++row;
  }
  if (basis.rows() == 0) return basis;
  return reduced_row_echelon(basis, column_order).rows;
}

std::optional<Rational_matrix> inverse(const Rational_matrix& matrix) {
  const std::size_t n = matrix.rows();
  Rational_matrix augmented(n, 2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) augmented(i, j) = matrix(i, j);
    augmented(i, n + i) = 1;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  const Row_echelon echelon = reduced_row_echelon(augmented, order);
  if (echelon.pivots.size() < n || echelon.pivots.back() >= n) return std::nullopt;
  Rational_matrix result(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) result(i, j) = echelon.rows(i, n + j);
  return result;
}

Rational determinant(const Rational_matrix& matrix) {
  Rational_matrix work = matrix;
  const std::size_t n = work.rows();
  Rational result(1);
  for (std::size_t column = 0; column < n; ++column) {
    std::size_t pivot_row = column;
    while (pivot_row < n && CGAL::is_zero(work(pivot_row, column))) ++pivot_row;
    if (pivot_row == n) return Rational(0);
    if (pivot_row != column) {
      for (std::size_t j = 0; j < n; ++j) std::swap(work(pivot_row, j), work(column, j));
      result = -result;
    }
    result *= work(column, column);
    for (std::size_t i = column + 1; i < n; ++i) {
      if (CGAL::is_zero(work(i, column))) continue;
      const Rational factor = work(i, column) / work(column, column);
      for (std::size_t j = column; j < n; ++j) work(i, j) -= factor * work(column, j);
    }
  }
  return result;
}

}  // namespace poinsot::detail
