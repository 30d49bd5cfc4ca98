#include "fixture_common.h"
#include "lp_solver.h"

#include <poinsot/geometry/error.h>

#include <cmath>
#include <string>

namespace poinsot::fixture_detail {

template <int D>
void validate_layout(const Fixture_layout<D>& layout) {
  if (!layout.origin.allFinite()) throw Error("fixture: origin has a coordinate that is not finite");
  bool any_locator = false;
  for (std::size_t i = 0; i < layout.contacts.size(); ++i) {
    const Fixture_contact<D>& contact = layout.contacts[i];
    const std::string where = "fixture: contacts[" + std::to_string(i) + "]: ";
    if (!contact.point.allFinite()) throw Error(where + "point has a coordinate that is not finite");
    if (!contact.normal.allFinite()) throw Error(where + "normal has a coordinate that is not finite");
    if ((contact.normal.array() == 0.0).all()) throw Error(where + "normal is zero");
    any_locator = any_locator || contact.role == Fixture_role::locator;
  }
  if (!any_locator) throw Error("fixture: the layout has no locator (every contact is a clamp)");
}

template <int D>
std::vector<std::size_t> contacts_with_role(const Fixture_layout<D>& layout, Fixture_role role) {
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < layout.contacts.size(); ++i)
    if (layout.contacts[i].role == role) indices.push_back(i);
  return indices;
}

template <int D>
Rational_matrix exact_rows(const Fixture_layout<D>& layout, const std::vector<std::size_t>& indices, bool unit_normals) {
  Rational_matrix rows(indices.size(), twist_size<D>);
  for (std::size_t row = 0; row < indices.size(); ++row) {
    const Fixture_contact<D>& contact = layout.contacts[indices[row]];
    const Vector<D> normal = unit_normals ? Vector<D>(contact.normal.stableNormalized()) : contact.normal;
    Rational r[D], n[D];
    for (int k = 0; k < D; ++k) {
      r[k] = Rational(contact.point[k]) - Rational(layout.origin[k]);
      n[k] = Rational(normal[k]);
      rows(row, k) = n[k];
    }
    if constexpr (D == 2) {
      rows(row, 2) = r[0] * n[1] - r[1] * n[0];
    } else {
      rows(row, 3) = r[1] * n[2] - r[2] * n[1];
      rows(row, 4) = r[2] * n[0] - r[0] * n[2];
      rows(row, 5) = r[0] * n[1] - r[1] * n[0];
    }
  }
  return rows;
}

template <int D>
Eigen::MatrixXd floating_rows(const Fixture_layout<D>& layout, const std::vector<std::size_t>& indices, bool unit_normals,
                              double rotation_scale) {
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(indices.size()), static_cast<Eigen::Index>(twist_size<D>));
  for (std::size_t row = 0; row < indices.size(); ++row) {
    const Fixture_contact<D>& contact = layout.contacts[indices[row]];
    const Vector<D> normal = unit_normals ? Vector<D>(contact.normal.stableNormalized()) : contact.normal;
    const Vector<D> r = contact.point - layout.origin;
    const auto i = static_cast<Eigen::Index>(row);
    rows.row(i).head<D>() = normal.transpose();
    if constexpr (D == 2) {
      rows(i, 2) = (r.x() * normal.y() - r.y() * normal.x()) / rotation_scale;
    } else {
      rows.row(i).tail<3>() = r.cross(normal).transpose() / rotation_scale;
    }
  }
  return rows;
}

template <int D>
double rotation_scale(const Fixture_layout<D>& layout) {
  double scale = 0.0;
  for (const Fixture_contact<D>& contact : layout.contacts) scale = std::max(scale, (contact.point - layout.origin).norm());
  return scale > 0.0 && std::isfinite(scale) ? scale : 1.0;
}

template <int D>
Part_motion exact_motion(const std::vector<Rational>& twist, const Vector<D>& origin) {
  Part_motion motion;
  motion.twist.resize(static_cast<Eigen::Index>(twist.size()));
  for (std::size_t k = 0; k < twist.size(); ++k) motion.twist[static_cast<Eigen::Index>(k)] = CGAL::to_double(twist[k]);
  motion.point.head<D>() = origin;
  if constexpr (D == 2) {
    const Rational& w = twist[2];
    if (CGAL::is_zero(w)) {
      motion.kind = Part_motion::Kind::translation;
      motion.direction = Eigen::Vector3d(motion.twist[0], motion.twist[1], 0.0).stableNormalized();
    } else {
      // The velocity of o under a rotation w about p is w z x (o - p), so p = o + (-v_y, v_x) / w.
      motion.kind = Part_motion::Kind::rotation;
      motion.point.x() = CGAL::to_double(Rational(origin.x()) - twist[1] / w);
      motion.point.y() = CGAL::to_double(Rational(origin.y()) + twist[0] / w);
      motion.direction = Eigen::Vector3d(0.0, 0.0, CGAL::is_positive(w) ? 1.0 : -1.0);
    }
  } else {
    const Rational v[3] = {twist[0], twist[1], twist[2]}, w[3] = {twist[3], twist[4], twist[5]};
    const Rational w_squared = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    if (CGAL::is_zero(w_squared)) {
      motion.kind = Part_motion::Kind::translation;
      motion.direction = motion.twist.head<3>().stableNormalized();
    } else {
      // v = w x (o - p) + pitch w with p the axis point nearest o: p = o + (w x v) / |w|^2.
      const Rational w_cross_v[3] = {w[1] * v[2] - w[2] * v[1], w[2] * v[0] - w[0] * v[2], w[0] * v[1] - w[1] * v[0]};
      for (int k = 0; k < 3; ++k) motion.point[k] = CGAL::to_double(Rational(origin[k]) + w_cross_v[k] / w_squared);
      const Rational pitch = (w[0] * v[0] + w[1] * v[1] + w[2] * v[2]) / w_squared;
      motion.kind = CGAL::is_zero(pitch) ? Part_motion::Kind::rotation : Part_motion::Kind::screw;
      motion.pitch = CGAL::to_double(pitch);
      motion.direction = motion.twist.tail<3>().stableNormalized();
    }
  }
  return motion;
}

template <int D>
std::optional<Part_motion> opening_motion(const Eigen::MatrixXd& rows, const Eigen::VectorXd& objective, double scale,
                                          const Vector<D>& origin) {
  constexpr Eigen::Index rotations = static_cast<Eigen::Index>(twist_size<D>) - D;
  detail::Lp_problem problem;
  problem.A = rows;
  problem.row_lower = Eigen::VectorXd::Zero(rows.rows());
  problem.row_upper = Eigen::VectorXd::Constant(rows.rows(), std::numeric_limits<double>::infinity());
  problem.objective = objective;
  problem.maximize = true;
  detail::Lp_solver solver;
  for (const bool translation_only : {true, false}) {
    problem.column_lower = Eigen::VectorXd::Constant(rows.cols(), -1.0);
    problem.column_upper = Eigen::VectorXd::Constant(rows.cols(), 1.0);
    if (translation_only) {
      problem.column_lower.tail(rotations).setZero();
      problem.column_upper.tail(rotations).setZero();
    }
    const detail::Lp_result result = solver.solve(problem);
    if (result.status != detail::Lp_status::optimal) throw Solver_failure("fixture: GLPK failed on a motion LP");
    if (!(result.objective > lp_tolerance)) continue;
    Eigen::VectorXd twist = result.x;
    twist.tail(rotations) /= scale;
    std::vector<Rational> exact(twist_size<D>);
    for (std::size_t k = 0; k < exact.size(); ++k) exact[k] = Rational(twist[static_cast<Eigen::Index>(k)]);
    return exact_motion<D>(exact, origin);
  }
  return std::nullopt;
}

#define POINSOT_FIXTURE_COMMON(D)                                                                                     \
  template void validate_layout<D>(const Fixture_layout<D>&);                                                        \
  template std::vector<std::size_t> contacts_with_role<D>(const Fixture_layout<D>&, Fixture_role);                   \
  template Rational_matrix exact_rows<D>(const Fixture_layout<D>&, const std::vector<std::size_t>&, bool);            \
  template Eigen::MatrixXd floating_rows<D>(const Fixture_layout<D>&, const std::vector<std::size_t>&, bool, double); \
  template double rotation_scale<D>(const Fixture_layout<D>&);                                                       \
  template Part_motion exact_motion<D>(const std::vector<Rational>&, const Vector<D>&);                              \
  template std::optional<Part_motion> opening_motion<D>(const Eigen::MatrixXd&, const Eigen::VectorXd&, double,        \
                                                        const Vector<D>&);
POINSOT_FIXTURE_COMMON(2)
POINSOT_FIXTURE_COMMON(3)
#undef POINSOT_FIXTURE_COMMON

}  // namespace poinsot::fixture_detail
