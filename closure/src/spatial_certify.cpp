#include "spatial_certify.h"

#include "exact_wrench.h"

#include "exact_numbers.h"

#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <array>
#include <stdexcept>
#include <cmath>

namespace poinsot::detail {
namespace {


constexpr int max_rows = 7;
template <class Number>
using Column = std::array<Number, max_rows>;

/// returns column `entry` of the basis matrix (a wrench column or a signed unit column) in
/// `Number`: exact for rationals and Gmpzf, an enclosure for intervals.
template <class Number>
Column<Number> basis_column(const Exact_system& system, int entry, int artificial_sign = 1) {
  Column<Number> column;
  column.fill(Number(0));
  if (entry < 0) {
    column[-1 - entry] = Number(artificial_sign);
    return column;
  }
  const Primitive_wrench_3& w = system.wrenches[entry];
  const std::array<Number, 3> torque = exact_torque<Number>(w, system.reference);
  column[0] = Number(w.direction.x());
  column[1] = Number(w.direction.y());
  column[2] = Number(w.direction.z());
  for (int i = 0; i < 3; ++i) column[3 + i] = torque[i];
  if (system.torque_scale != 1.0) {
    const Number scale(system.torque_scale);
    for (int i = 3; i < 6; ++i) column[i] = column[i] * scale;
  }
  if (system.sum_row) column[6] = Number(1);
  return column;
}

/// Signs: certain for rationals; nothing when an interval straddles zero.
std::optional<int> certain_sign(const Rational& x) { return static_cast<int>(CGAL::sign(x)); }
std::optional<int> certain_sign(const Interval& x) {
  if (x.inf() > 0.0) return 1;
  if (x.sup() < 0.0) return -1;
  if (x.inf() == 0.0 && x.sup() == 0.0) return 0;
  return std::nullopt;
}

/// Pivot quality: a lower bound of |x| (intervals) or whether x is non-zero (rationals).
double pivot_magnitude(const Interval& x) { return CGAL::abs(x).inf(); }
double pivot_magnitude(const Rational& x) { return CGAL::is_zero(x) ? 0.0 : 1.0; }

/// solves the k x k system `M z = r` (M given by columns) by Gaussian elimination with partial
/// pivoting; nothing when no pivot is certainly non-zero (intervals: unknown; rationals: M is
/// singular).
template <class Number>
std::optional<Column<Number>> solve(const std::array<Column<Number>, max_rows>& columns, Column<Number> r, int k) {
  std::array<Column<Number>, max_rows> a;  // a[row][column]
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) a[i][j] = columns[j][i];
  for (int step = 0; step < k; ++step) {
    int pivot = -1;
    double best = 0.0;
    for (int i = step; i < k; ++i) {
      const double magnitude = pivot_magnitude(a[i][step]);
      if (magnitude > best) {
        best = magnitude;
        pivot = i;
      }
    }
    if (pivot < 0) return std::nullopt;
    std::swap(a[pivot], a[step]);
    std::swap(r[pivot], r[step]);
    for (int i = step + 1; i < k; ++i) {
      if (certain_sign(a[i][step]) == 0) continue;
      const Number factor = a[i][step] / a[step][step];
      for (int j = step + 1; j < k; ++j) a[i][j] = a[i][j] - factor * a[step][j];
      r[i] = r[i] - factor * r[step];
    }
  }
  Column<Number> z;
  for (int i = k - 1; i >= 0; --i) {
    Number sum = r[i];
    for (int j = i + 1; j < k; ++j) sum = sum - a[i][j] * z[j];
    z[i] = sum / a[i][i];
  }
  return z;
}

template <class Number>
std::array<Column<Number>, max_rows> basis_matrix(const Exact_system& system, const Basis& basis) {
  std::array<Column<Number>, max_rows> columns;
  for (std::size_t l = 0; l < basis.entries.size(); ++l) {
    const int entry = basis.entries[l];
    columns[l] = basis_column<Number>(system, entry, entry < 0 ? basis.row_sign(-1 - entry) : 1);
  }
  return columns;
}

/// returns true for the columns the shift applies to: pyramid edges, whose exact data and
/// floating-point force are the same doubles (see `Exact_system`).
bool is_shifted(const Primitive_wrench_3& w) { return w.pitch == 0.0 && w.direction == w.force; }

/// returns `b - delta sum_{shifted j} A_j`, exactly.
Column<Rational> right_hand_side(const Exact_system& system, Rational) {
  Column<Rational> r;
  r.fill(Rational(0));
  const int k = system.rows();
  for (int i = 0; i < k; ++i) r[i] = Rational(system.b[i]);
  if (system.shift == 0.0) return r;
  const Rational shift(system.shift);
  for (std::size_t j = 0; j < system.wrenches.size(); ++j) {
    if (!is_shifted(system.wrenches[j])) continue;
    const Column<Rational> a = basis_column<Rational>(system, static_cast<int>(j));
    for (int i = 0; i < k; ++i) r[i] -= shift * a[i];
  }
  return r;
}

/// returns an enclosure of `b - delta sum_{shifted j} A_j` computed in doubles with an a-priori
/// error bound (u = 2^-53): a torque component `e_a v_b - e_c v_d` (e = point - reference,
/// one rounding; two products and a difference) is within 3 u (|e_a v_b| + |e_c v_d|) + O(u^2)
/// <= 4 u |e|_inf |v|_1 of the exact one (the power-of-two torque scale is exact), a force
/// component is exact, and a running sum of N terms is within (N - 1) u sum |term| (1 + O(u))
/// of the exact sum of those terms. The bounds are doubled for the O(u^2) terms; `delta` is a
/// power of two, so `delta S` is exact, and the final subtraction adds u |result|.
Column<Interval> right_hand_side(const Exact_system& system, Interval) {
  Column<Interval> r;
  r.fill(Interval(0));
  const int k = system.rows();
  if (system.shift == 0.0) {
    for (int i = 0; i < k; ++i) r[i] = Interval(system.b[i]);
    return r;
  }
  constexpr double u = 0x1p-53;
  std::array<double, max_rows> sum{}, magnitude{};
  double torque_bound = 0.0;
  int count = 0;
  for (const Primitive_wrench_3& w : system.wrenches) {
    if (!is_shifted(w)) continue;
    ++count;
    const Vector3 e = w.point - system.reference;
    const Vector3 t = system.torque_scale * e.cross(w.direction);
    torque_bound += system.torque_scale * e.lpNorm<Eigen::Infinity>() * w.direction.lpNorm<1>();
    for (int i = 0; i < 3; ++i) {
      sum[i] += w.direction[i];
      magnitude[i] += std::abs(w.direction[i]);
      sum[3 + i] += t[i];
      magnitude[3 + i] += std::abs(t[i]);
    }
    if (system.sum_row) {
      sum[6] += 1.0;
      magnitude[6] += 1.0;
    }
  }
  for (int i = 0; i < k; ++i) {
    const double error = 2.0 * (count * u * magnitude[i] + (i >= 3 && i < 6 ? 4.0 * u * torque_bound : 0.0));
    const double value = system.b[i] - system.shift * sum[i];
    const double radius = system.shift * error + 2.0 * u * std::abs(value) + 0x1p-1074;
    r[i] = Interval(value) + Interval(-radius, radius);
  }
  return r;
}

/// The signs of x_B in `Number`; nothing when undecided (intervals) or singular (rationals).
template <class Number>
std::optional<std::vector<int>> solution_signs(const Exact_system& system, const Basis& basis) {
  const int k = system.rows();
  const std::optional<Column<Number>> x = solve<Number>(basis_matrix<Number>(system, basis), right_hand_side(system, Number()), k);
  if (!x) return std::nullopt;
  std::vector<int> signs(k);
  const Number shift(system.shift);
  for (int l = 0; l < k; ++l) {
    const int entry = basis.entries[l];
    const bool shifted = entry >= 0 && is_shifted(system.wrenches[entry]);
    const std::optional<int> sign = certain_sign(shifted ? Number((*x)[l] + shift) : (*x)[l]);
    if (!sign) return std::nullopt;
    signs[l] = *sign;
  }
  return signs;
}

/// The Farkas test in `Number`: true / false when decided, nothing when undecided.
template <class Number>
std::optional<bool> farkas_holds(const Exact_system& system, const Basis& basis, Eigen::VectorXd* farkas) {
  const int k = system.rows();
  // B^T pi = c_B: the rows of B^T are the basis columns.
  std::array<Column<Number>, max_rows> transposed;  // given by columns: column i = row i of B
  const std::array<Column<Number>, max_rows> columns = basis_matrix<Number>(system, basis);
  for (int i = 0; i < k; ++i)
    for (int l = 0; l < k; ++l) transposed[i][l] = columns[l][i];
  Column<Number> costs;
  costs.fill(Number(0));
  for (int l = 0; l < k; ++l)
    if (basis.entries[l] < 0) costs[l] = Number(1);
  const std::optional<Column<Number>> pi = solve<Number>(transposed, costs, k);
  if (!pi) return std::nullopt;
  const Column<Number> rhs = right_hand_side(system, Number());
  Number objective(0);  // pi^T (b - delta sum of the shifted columns)
  for (int i = 0; i < k; ++i) objective = objective + (*pi)[i] * rhs[i];
  std::vector<bool> basic(system.wrenches.size(), false);
  for (int entry : basis.entries)
    if (entry >= 0) basic[entry] = true;
  for (std::size_t j = 0; j < system.wrenches.size(); ++j) {
    if (basic[j]) continue;  // reduced cost exactly 0 by construction
    const Column<Number> a = basis_column<Number>(system, static_cast<int>(j));
    Number product(0);
    for (int i = 0; i < k; ++i) product = product + (*pi)[i] * a[i];
    const std::optional<int> sign = certain_sign(product);
    if (!sign) return std::nullopt;
    if (*sign > 0) return false;
  }
  const std::optional<int> objective_sign = certain_sign(objective);
  if (!objective_sign) return std::nullopt;
  if (*objective_sign <= 0) return false;
  if (farkas) {
    farkas->resize(k);
    for (int i = 0; i < k; ++i) (*farkas)[i] = -CGAL::to_double((*pi)[i]);
  }
  return true;
}

}  // namespace

std::optional<std::vector<int>> basic_solution_signs(const Exact_system& system, const Basis& basis) {
  {
    Protect_rounding upward;
    if (std::optional<std::vector<int>> signs = solution_signs<Interval>(system, basis)) return signs;
  }
  return solution_signs<Rational>(system, basis);
}

bool is_feasible_basis(const Exact_system& system, const Basis& basis, std::vector<int>* support) {
  const std::optional<std::vector<int>> signs = basic_solution_signs(system, basis);
  if (!signs) return false;
  if (support) support->clear();
  for (std::size_t l = 0; l < basis.entries.size(); ++l) {
    const int entry = basis.entries[l], sign = (*signs)[l];
    if (entry < 0 ? sign != 0 : sign < 0) return false;
    if (support && entry >= 0 && sign > 0 && !(system.shift != 0.0 && is_shifted(system.wrenches[entry])))
      support->push_back(entry);
  }
  if (support && system.shift != 0.0)
    for (int j = 0; j < static_cast<int>(system.wrenches.size()); ++j)
      if (is_shifted(system.wrenches[j])) support->push_back(j);
  return true;
}

bool proves_infeasible(const Exact_system& system, const Basis& basis, Eigen::VectorXd* farkas) {
  {
    Protect_rounding upward;
    if (const std::optional<bool> holds = farkas_holds<Interval>(system, basis, farkas)) return *holds;
  }
  return farkas_holds<Rational>(system, basis, farkas).value_or(false);
}

namespace {

/// returns whether `y . w > 0` is certain for every wrench from doubles with an a-priori error
/// bound (u = 2^-53): the torque components are within 4 u |e|_inf |d|_1 + 2 u |pitch| |d|_inf
/// of the exact ones times the exact power-of-two scale (as in `right_hand_side`), so `y . w`
/// is within |y_t|_1 times that bound plus the six-term dot product's own rounding, at most
/// 7 u sum |y_i w_i|; the bounds are doubled for the O(u^2) terms. A false answer is "not
/// certain", never "not separated".
bool separates_by_static_filter(std::span<const Primitive_wrench_3> wrenches, const Vector3& reference,
                                double torque_scale, const Eigen::VectorXd& y) {
  constexpr double u = 0x1p-53;
  const Vector3 y_force = y.head<3>(), y_torque = y.tail<3>();
  const double y_torque_norm = y_torque.lpNorm<1>();
  for (const Primitive_wrench_3& w : wrenches) {
    const Vector3 e = w.point - reference;
    const Vector3 torque = torque_scale * (e.cross(w.direction) + w.pitch * w.direction);
    const double value = y_force.dot(w.direction) + y_torque.dot(torque);
    const double magnitude = y_force.cwiseAbs().dot(w.direction.cwiseAbs()) + y_torque.cwiseAbs().dot(torque.cwiseAbs());
    const double torque_error = torque_scale * (4.0 * u * e.lpNorm<Eigen::Infinity>() * w.direction.lpNorm<1>() +
                                                2.0 * u * std::abs(w.pitch) * w.direction.lpNorm<Eigen::Infinity>());
    const double bound = 2.0 * (y_torque_norm * torque_error + 7.0 * u * magnitude) + 0x1p-1000;
    if (!(value > bound)) return false;
  }
  return true;
}

}  // namespace

bool separates_strictly(std::span<const Primitive_wrench_3> wrenches, const Vector3& reference, double torque_scale,
                         const Eigen::VectorXd& y) {
  if (y.allFinite() && separates_by_static_filter(wrenches, reference, torque_scale, y)) return true;
  const Exact_system system{wrenches, reference, false, Eigen::VectorXd::Zero(6), 0.0, torque_scale};
  auto holds = [&](auto zero) -> std::optional<bool> {
    using Number = decltype(zero);
    for (std::size_t j = 0; j < wrenches.size(); ++j) {
      const Column<Number> a = basis_column<Number>(system, static_cast<int>(j));
      Number product(0);
      for (int i = 0; i < 6; ++i) product = product + Number(y[i]) * a[i];
      const std::optional<int> sign = certain_sign(product);
      if (!sign) return std::nullopt;
      if (*sign <= 0) return false;
    }
    return true;
  };
  {
    Protect_rounding upward;
    if (const std::optional<bool> result = holds(Interval())) return *result;
  }
  return holds(Rational()).value_or(false);
}

namespace {

/// solves `min c^T x, A x = b, x >= 0` (c = 1 with `unit_costs`, else 0) with CGAL's exact LP
/// solver on the exact entries of an unshifted system, and returns `read(solution)` (the
/// solution refers to the program, so it is read while the program lives).
template <class Read>
auto solve_exactly(const Exact_system& system, bool unit_costs, Read read) {
  using Number = Exact_lp_number;
  if (system.shift != 0.0) throw std::logic_error("exact LP: it takes unshifted systems");
  CGAL::Quadratic_program<Number> program(CGAL::EQUAL, true, Number(0), false, Number(0));
  const int k = system.rows();
  for (std::size_t j = 0; j < system.wrenches.size(); ++j) {
    const Column<Number> a = basis_column<Number>(system, static_cast<int>(j));
    for (int i = 0; i < k; ++i)
      if (!CGAL::is_zero(a[i])) program.set_a(static_cast<int>(j), i, a[i]);
    if (unit_costs) program.set_c(static_cast<int>(j), Number(1));
  }
  for (int i = 0; i < k; ++i) program.set_b(i, Number(system.b[i]));
  return read(CGAL::solve_linear_program(program, Number()));
}

}  // namespace

bool exactly_feasible(const Exact_system& system) {
  return solve_exactly(system, false, [](const auto& solution) { return !solution.is_infeasible(); });
}

std::optional<double> exact_optimum(const Exact_system& system) {
  return solve_exactly(system, true, [](const auto& solution) -> std::optional<double> {
    if (solution.is_infeasible()) return std::nullopt;
    return CGAL::to_double(solution.objective_value());
  });
}

int exact_wrench_rank(std::span<const Primitive_wrench_3> wrenches, const Vector3& reference) {
  const Exact_system system{wrenches, reference, false, Eigen::VectorXd::Zero(6)};
  const int columns = static_cast<int>(wrenches.size());
  std::vector<Column<Rational>> a(columns);  // a[column][row]
  for (int j = 0; j < columns; ++j) a[j] = basis_column<Rational>(system, j);
  int rank = 0;
  for (int row = 0; row < 6 && rank < columns; ++row) {
    // Eliminate by columns: find a column (from `rank` on) with a non-zero entry in this row.
    int pivot = -1;
    for (int j = rank; j < columns; ++j)
      if (!CGAL::is_zero(a[j][row])) {
        pivot = j;
        break;
      }
    if (pivot < 0) continue;
    std::swap(a[pivot], a[rank]);
    for (int j = rank + 1; j < columns; ++j) {
      if (CGAL::is_zero(a[j][row])) continue;
      const Rational factor = a[j][row] / a[rank][row];
      for (int i = row; i < 6; ++i) a[j][i] -= factor * a[rank][i];
    }
    ++rank;
  }
  return rank;
}

}  // namespace poinsot::detail
