#pragma once
/// \file exact_matrix.h (private)
/// Small dense linear algebra in exact rationals for the fixture analysis (SPEC 11): reduced
/// row echelon form, rank, null space and inverse of matrices with a handful of columns
/// (3 in 2D, 6 in 3D). Every result is exact.

#include "exact_numbers.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace poinsot::detail {

/// A dense matrix of rationals, row-major.
class Rational_matrix {
 public:
  Rational_matrix() = default;
  Rational_matrix(std::size_t rows, std::size_t columns) : m_columns(columns), m_entries(rows * columns, Rational(0)) {}

  [[nodiscard]] std::size_t rows() const { return m_columns == 0 ? 0 : m_entries.size() / m_columns; }
  [[nodiscard]] std::size_t columns() const { return m_columns; }
  Rational& operator()(std::size_t row, std::size_t column) { return m_entries[row * m_columns + column]; }
  const Rational& operator()(std::size_t row, std::size_t column) const { return m_entries[row * m_columns + column]; }

  [[nodiscard]] Rational_matrix transposed() const;
  [[nodiscard]] Rational_matrix operator*(const Rational_matrix& other) const;

 private:
  std::size_t m_columns = 0;
  std::vector<Rational> m_entries;
};

/// The reduced row echelon form of a matrix, its columns eliminated in `column_order`: each
/// non-zero row has a leading 1 in its pivot column (taken in that order) and zeros in every
/// other pivot column. Exact.
struct Row_echelon {
  Rational_matrix rows;              ///< the non-zero rows only (`rank` of them)
  std::vector<std::size_t> pivots;   ///< pivot column of each row
};

/// returns the reduced row echelon form of `matrix` with columns taken in `column_order` (a
/// permutation of its columns; empty: natural order). Exact.
Row_echelon reduced_row_echelon(const Rational_matrix& matrix, std::vector<std::size_t> column_order = {});

/// returns a basis of the null space `{x : matrix x = 0}`, one vector per row of the result,
/// in reduced row echelon form for `column_order` (so the basis is canonical: it depends on
/// the null space only). Exact.
Rational_matrix null_space(const Rational_matrix& matrix, const std::vector<std::size_t>& column_order = {});

/// returns the inverse of a square matrix, or nothing when it is singular. Exact.
std::optional<Rational_matrix> inverse(const Rational_matrix& matrix);

/// returns the determinant of a square matrix. Exact.
Rational determinant(const Rational_matrix& matrix);

}  // namespace poinsot::detail
