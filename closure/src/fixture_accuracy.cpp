/// \file fixture_accuracy.cpp
/// Locating accuracy (SPEC 11; Asada & By 1985): `dq = G^+ dd` for locator errors `dd` along
/// the unit normals, D-optimality, the condition number and the worst cases over the
/// tolerance box `|dd_i| <= eps`, at the origin and at datum points.

#include "fixture_common.h"

#include <poinsot/closure/fixture.h>
#include <poinsot/geometry/error.h>

#include <Eigen/QR>
#include <Eigen/SVD>

#include <bit>
#include <cmath>
#include <string>

namespace poinsot {

using namespace fixture_detail;

namespace {

/// A dense row-major matrix of doubles or exact rationals: the one code path of the worst
/// cases for both.
template <class S>
struct Dense {
  std::size_t rows = 0, columns = 0;
  std::vector<S> entries;
  Dense(std::size_t r, std::size_t c) : rows(r), columns(c), entries(r * c, S(0)) {}
  S& operator()(std::size_t i, std::size_t j) { return entries[i * columns + j]; }
  const S& operator()(std::size_t i, std::size_t j) const { return entries[i * columns + j]; }
};

/// The largest `|M s|^2` over the sign vectors `s` in {-1, 1}^k, and one `s` that reaches it:
/// the worst case of a linear error over the unit tolerance box (a convex function is largest
/// at a vertex). Gray-code order (one column added or removed per vertex), `s_0 = +1` by
/// symmetry. Exact for rationals.
template <class S>
struct Worst_vertex {
  S squared = S(0);
  std::vector<int> signs;
};

template <class S>
Worst_vertex<S> worst_vertex(const Dense<S>& m) {
  const std::size_t k = m.columns;
  std::vector<int> signs(k, 1);
  std::vector<S> y(m.rows, S(0));
  for (std::size_t i = 0; i < m.rows; ++i)
    for (std::size_t j = 0; j < k; ++j) y[i] += m(i, j);
  auto squared_norm = [&] {
    S sum(0);
    for (const S& value : y) sum += value * value;
    return sum;
  };
  Worst_vertex<S> best{squared_norm(), signs};
  const unsigned long long vertices = k > 1 ? 1ull << (k - 1) : 1ull;
  for (unsigned long long g = 1; g < vertices; ++g) {
    const std::size_t flip = static_cast<std::size_t>(std::countr_zero(g)) + 1;
    signs[flip] = -signs[flip];
    for (std::size_t i = 0; i < m.rows; ++i) {
      if (signs[flip] > 0) y[i] += 2 * m(i, flip);
      else y[i] -= 2 * m(i, flip);
    }
    S value = squared_norm();
    if (value > best.squared) best = {std::move(value), signs};
  }
  return best;
}

/// returns each column's share of the worst vertex's error (its component along the worst
/// error, over the worst error's length squared: the shares sum to 1), and the largest.
template <class S>
std::vector<double> shares(const Dense<S>& m, const Worst_vertex<S>& worst) {
  std::vector<double> result(m.columns, 0.0);
  if (CGAL::is_zero(worst.squared)) return result;
  std::vector<S> y(m.rows, S(0));
  for (std::size_t i = 0; i < m.rows; ++i)
    for (std::size_t j = 0; j < m.columns; ++j) y[i] += worst.signs[j] > 0 ? m(i, j) : S(-m(i, j));
  for (std::size_t j = 0; j < m.columns; ++j) {
    S along(0);
    for (std::size_t i = 0; i < m.rows; ++i) along += (worst.signs[j] > 0 ? m(i, j) : S(-m(i, j))) * y[i];
    result[j] = CGAL::to_double(along / worst.squared);
  }
  return result;
}

std::size_t largest(const std::vector<double>& values) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < values.size(); ++i)
    if (values[i] > values[best]) best = i;
  return best;
}

/// returns rows `first .. first + count - 1` of `m`.
template <class S>
Dense<S> row_block(const Dense<S>& m, std::size_t first, std::size_t count) {
  Dense<S> block(count, m.columns);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = 0; j < m.columns; ++j) block(i, j) = m(first + i, j);
  return block;
}

/// returns the map from locator errors to the error `dp = dt + dtheta x (p - o)` at `p`.
template <class S, int D>
Dense<S> datum_map(const Dense<S>& pinv, const Vector<D>& point, const Vector<D>& origin) {
  S r[D];
  for (int k = 0; k < D; ++k) r[k] = S(point[k]) - S(origin[k]);
  Dense<S> map(D, pinv.columns);
  for (std::size_t j = 0; j < pinv.columns; ++j) {
    if constexpr (D == 2) {
      map(0, j) = pinv(0, j) - r[1] * pinv(2, j);
      map(1, j) = pinv(1, j) + r[0] * pinv(2, j);
    } else {
      const S &wx = pinv(3, j), &wy = pinv(4, j), &wz = pinv(5, j);
      map(0, j) = pinv(0, j) + wy * r[2] - wz * r[1];
      map(1, j) = pinv(1, j) + wz * r[0] - wx * r[2];
      map(2, j) = pinv(2, j) + wx * r[1] - wy * r[0];
    }
  }
  return map;
}

template <class S>
double component_worst(const Dense<S>& m, std::size_t row, double tolerance) {
  S sum(0);
  for (std::size_t j = 0; j < m.columns; ++j) sum += CGAL::abs(m(row, j));
  return tolerance * CGAL::to_double(sum);
}

/// fills the worst cases of `accuracy` from the pseudo-inverse `pinv` (twist x locators).
template <class S, int D>
void fill_worst_cases(const Dense<S>& pinv, const Fixture_layout<D>& layout, const std::vector<std::size_t>& locators,
                      const std::vector<Vector<D>>& datum_points, Locating_accuracy& accuracy) {
  const double eps = accuracy.tolerance;
  const std::size_t size = twist_size<D>;
  accuracy.worst_components.resize(static_cast<Eigen::Index>(size));
  for (std::size_t j = 0; j < size; ++j) accuracy.worst_components[static_cast<Eigen::Index>(j)] = component_worst(pinv, j, eps);
  const Dense<S> translation = row_block(pinv, 0, D);
  const Worst_vertex<S> worst = worst_vertex(translation);
  accuracy.worst_translation = eps * std::sqrt(CGAL::to_double(worst.squared));
  const std::vector<double> locator_shares = shares(translation, worst);
  const Worst_vertex<S> rotation = worst_vertex(row_block(pinv, D, size - D));
  accuracy.worst_rotation = eps * std::sqrt(CGAL::to_double(rotation.squared));
  accuracy.locator_shares = locator_shares;
  accuracy.dominant_locator = locators[largest(locator_shares)];
  for (const Vector<D>& point : datum_points) {
    const Dense<S> map = datum_map<S, D>(pinv, point, layout.origin);
    const Worst_vertex<S> at = worst_vertex(map);
    Datum_point_error error;
    error.point.head<D>() = point;
    error.worst = eps * std::sqrt(CGAL::to_double(at.squared));
    for (int k = 0; k < D; ++k) error.worst_components[k] = component_worst(map, static_cast<std::size_t>(k), eps);
    error.locator_shares = shares(map, at);
    error.dominant_locator = locators[largest(error.locator_shares)];
    accuracy.datum_points.push_back(std::move(error));
  }
  accuracy.sensitivity.resize(static_cast<Eigen::Index>(pinv.rows), static_cast<Eigen::Index>(pinv.columns));
  for (std::size_t i = 0; i < pinv.rows; ++i)
    for (std::size_t j = 0; j < pinv.columns; ++j)
      accuracy.sensitivity(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = CGAL::to_double(pinv(i, j));
}

/// Locators up to which the worst cases are enumerated in exact rationals (2^9 vertices).
constexpr std::size_t exact_locators = 10;
/// Locators up to which the worst cases are enumerated at all (2^19 vertices).
constexpr std::size_t enumerated_locators = 20;

}  // namespace

template <int D>
Locating_accuracy locating_accuracy(const Fixture_layout<D>& layout, double tolerance,
                                    const std::vector<Eigen::Matrix<double, D, 1>>& datum_points) {
  validate_layout<D>(layout);
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw Error("fixture: the locator tolerance must be finite and >= 0, got " + std::to_string(tolerance));
  for (std::size_t i = 0; i < datum_points.size(); ++i)
    if (!datum_points[i].allFinite()) throw Error("fixture: datum point " + std::to_string(i) + " is not finite");
  const std::vector<std::size_t> locators = contacts_with_role<D>(layout, Fixture_role::locator);
  const std::size_t size = twist_size<D>;
  const Rational_matrix exact_g = exact_rows<D>(layout, locators, true);
  if (detail::reduced_row_echelon(exact_g).pivots.size() < size)
    throw Error("fixture: the locators do not fix the part (rank below " + std::to_string(size) +
                "): no locating accuracy");
  if (locators.size() > enumerated_locators)
    throw Error("fixture: the accuracy's worst cases are enumerated for at most " + std::to_string(enumerated_locators) +
                " locators, got " + std::to_string(locators.size()));
  Locating_accuracy accuracy;
  accuracy.tolerance = tolerance;
  const Eigen::MatrixXd g = floating_rows<D>(layout, locators, true);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(g);
  const Eigen::VectorXd singular = svd.singularValues();
  accuracy.condition_number = singular[0] / singular[singular.size() - 1];
  const std::size_t k = locators.size();
  if (k <= exact_locators) {
    const Rational_matrix gt = exact_g.transposed();
    const Rational_matrix normal_matrix = gt * exact_g;
    accuracy.d_optimality = CGAL::to_double(detail::determinant(normal_matrix));
    const Rational_matrix pinv_exact = *detail::inverse(normal_matrix) * gt;
    Dense<Rational> pinv(size, k);
    for (std::size_t i = 0; i < size; ++i)
      for (std::size_t j = 0; j < k; ++j) pinv(i, j) = pinv_exact(i, j);
    fill_worst_cases<Rational, D>(pinv, layout, locators, datum_points, accuracy);
    accuracy.exact = true;
  } else {
    accuracy.d_optimality = (g.transpose() * g).determinant();
    const Eigen::MatrixXd pinv_floating = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(g).pseudoInverse();
    Dense<double> pinv(size, k);
    for (std::size_t i = 0; i < size; ++i)
      for (std::size_t j = 0; j < k; ++j)
        pinv(i, j) = pinv_floating(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    fill_worst_cases<double, D>(pinv, layout, locators, datum_points, accuracy);
  }
  return accuracy;
}

template Locating_accuracy locating_accuracy<2>(const Fixture_layout<2>&, double, const std::vector<Eigen::Matrix<double, 2, 1>>&);
template Locating_accuracy locating_accuracy<3>(const Fixture_layout<3>&, double, const std::vector<Eigen::Matrix<double, 3, 1>>&);

}  // namespace poinsot
