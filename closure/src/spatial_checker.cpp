// Spatial force closure (SPEC 3): FC_Test_1, FC_Test_2, ray shooting and the Qhull hull.
#include "lp_solver.h"
#include "ray_shooting.h"
#include "spatial_dense_simplex.h"
#include "spatial_exact.h"
#include "spatial_hull.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/wrench.h>

#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace poinsot {
namespace {

/// The grasp laid out column by column: one column per cone edge.
struct Layout {
  std::vector<Vector3> edge;     // v_ij, v . zhat = 1
  std::vector<int> contact;      // contact index of each column
  std::vector<Vector3> points;   // contact points
  std::vector<Vector3> zhat;     // unit inward normals
  std::vector<bool> frictionless;
  Eigen::MatrixXd wrenches;      // 6 x N, torques about o divided by r_max
};

void validate(const Grasp_3& grasp, const Spatial_options& options) {
  if (grasp.contacts.empty()) throw Error("grasp has no contacts");
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i)
    validate_contact(grasp.contacts[i], "contact " + std::to_string(i));
  if (!grasp.origin.allFinite()) throw Error("origin has a coordinate that is not finite");
  if (!(std::isfinite(grasp.r_max) && grasp.r_max > 0.0)) throw Error("r_max must be finite and positive");
  if (options.cone.edges < 3) throw Error("a friction pyramid needs at least 3 edges, got " + std::to_string(options.cone.edges));
  if (!std::isfinite(options.cone.phase)) throw Error("pyramid phase is not finite");
}

Layout lay_out(const Grasp_3& grasp, const Spatial_options& options) {
  Layout layout;
  const int n = static_cast<int>(grasp.contacts.size());
  layout.points.reserve(n);
  layout.zhat.reserve(n);
  for (int i = 0; i < n; ++i) {
    const Contact_3& contact = grasp.contacts[i];
    layout.points.push_back(contact.point);
    layout.zhat.push_back(contact.normal.normalized());
    layout.frictionless.push_back(contact.mu == 0.0);
    for (const Vector3& v : cone_edges(contact, options.cone)) {
      layout.edge.push_back(v);
      layout.contact.push_back(i);
    }
  }
  const Eigen::Index columns = static_cast<Eigen::Index>(layout.edge.size());
  layout.wrenches.resize(6, columns);
  for (Eigen::Index j = 0; j < columns; ++j) {
    const Vector3 lever = (layout.points[layout.contact[j]] - grasp.origin) / grasp.r_max;
    layout.wrenches.col(j) << layout.edge[j], lever.cross(layout.edge[j]);
  }
  return layout;
}

/// Wrench columns in grasp units (torque about o, not divided by r_max).
Eigen::VectorXd grasp_units_wrench(const Eigen::VectorXd& scaled, double r_max) {
  Eigen::VectorXd wrench = scaled;
  wrench.tail(3) *= r_max;
  return wrench;
}

}  // namespace

struct Spatial_checker::Impl {
  Spatial_options options;
  detail::Lp_solver glpk;
  detail::Dense_simplex dense;
  Eigen::MatrixXd A;
  Eigen::VectorXd b, c;

  struct Lp_answer {
    bool feasible = false;
    double objective = 0.0;
    Eigen::VectorXd x;
    Eigen::VectorXd farkas;  // dense solver, infeasible: y^T A >= 0, y^T b < 0
  };
  // The wrench matrix (about the contact of the failing spanning test) and the Farkas vector
  // of the LP that failed there, when the dense solver gave one: it restricts the equilibrium
  // LP to the wrenches on the separating hyperplane.
  Eigen::MatrixXd farkas_frame;
  Eigen::VectorXd farkas;

  detail::Lp_options lp_options() const { return {options.exact, options.tolerance}; }

  /// solves `min c^T x, A x = b, x >= 0` (the workspace members) with the configured solver.
  Lp_answer solve_standard(bool exact) {
    Lp_answer answer;
    if (!exact && options.solver == Spatial_lp_solver::dense) {
      detail::Dense_result dense_result = dense.solve(A, b, c, options.tolerance);
      if (dense_result.status != detail::Dense_status::failed) {
        answer.feasible = dense_result.status == detail::Dense_status::optimal;
        answer.objective = dense_result.objective;
        answer.x = std::move(dense_result.x);
        answer.farkas = std::move(dense_result.farkas);
        return answer;
      }
    }
    const detail::Lp_result result =
        glpk.solve(detail::Lp_problem::standard_form(A, b, c), {exact, options.tolerance});
    if (result.status == detail::Lp_status::failed) throw Error("spatial LP: GLPK failed to solve a closure LP");
    answer.feasible = result.status == detail::Lp_status::optimal;
    answer.objective = result.objective;
    answer.x = result.x;
    return answer;
  }

  /// Test (i) of Proposition 4.3 at contact k: do the forces through c_k positively span R^3?
  struct Span_at {
    bool spans = false;
    double objective = 0.0;      // optimum of the LP with b = -zhat_k (the quality term)
    Eigen::VectorXd support;     // sum of the LP solutions (a non-negative null torque combination)
  };

  Span_at forces_span_at(const Layout& layout, const Grasp_3& grasp, int k) {
    const Eigen::Index columns = static_cast<Eigen::Index>(layout.edge.size());
    A.resize(6, columns);
    for (Eigen::Index j = 0; j < columns; ++j) {
      const int i = layout.contact[j];
      const Vector3 torque =
          i == k ? Vector3::Zero() : Vector3(((layout.points[i] - layout.points[k]) / grasp.r_max).cross(layout.edge[j]));
      A.col(j) << layout.edge[j], torque;
    }
    c = Eigen::VectorXd::Ones(columns);
    b.resize(6);
    b << -layout.zhat[k], 0.0, 0.0, 0.0;
    Span_at span;
    farkas.resize(0);
    Lp_answer answer = solve_standard(options.exact);
    if (!answer.feasible) {
      if (answer.farkas.size() == 6) {
        farkas_frame = A;
        farkas = answer.farkas;
      }
      return span;
    }
    span.objective = answer.objective;
    span.support = answer.x;
    if (layout.frictionless[k]) {
      // The contact's own cone is the ray zhat_k: -zhat_k alone does not make the forces span
      // R^3. zhat_k and these three directions positively span R^3 (3 zhat + sum = 0).
      const auto [t1, t2] = tangent_frame(layout.zhat[k]);
      const double root3 = std::sqrt(3.0);
      const Vector3 directions[3] = {-layout.zhat[k] + 2.0 * t1, -layout.zhat[k] - t1 + root3 * t2,
                                     -layout.zhat[k] - t1 - root3 * t2};
      for (const Vector3& direction : directions) {
        b << direction, 0.0, 0.0, 0.0;
        answer = solve_standard(options.exact);
        if (!answer.feasible) return span;
        span.support += answer.x;
      }
    }
    span.spans = true;
    return span;
  }

  /// Test (ii) of Proposition 4.3 at c_k through Proposition 4.4 on the LP optimum's support.
  /// Ranks and signs are evaluated exactly on the torques `(c_i - c_k) x v_ij` of the input
  /// doubles (not on the rounded torques of the LP matrix: the torques of one contact about
  /// another lie exactly in a plane, and rounding scatters them to both sides of it, which
  /// would turn a marginal grasp -- no moment about the line c_k c_i in one sense -- into FC).
  bool torques_span(const Span_at& span, int k, const Layout& layout, const Grasp_3& grasp,
                    std::optional<double>& m_ball, std::string& note) {
    std::vector<detail::Torque_source> support, all;
    const double threshold = options.exact ? 0.0 : options.tolerance;
    for (std::size_t j = 0; j < layout.edge.size(); ++j) {
      const int i = layout.contact[j];
      if (i == k) continue;
      const detail::Torque_source torque{layout.points[k], layout.points[i], layout.edge[j]};
      all.push_back(torque);
      if (span.support[static_cast<Eigen::Index>(j)] > threshold) support.push_back(torque);
    }
    const int rank = detail::torque_rank(support);
    if (rank == 3) return true;
    if (rank == 2) {
      // The support torques positively span a plane; FC iff some torque lies strictly on each side.
      std::size_t first = 0;
      while (detail::torque_rank(std::span(support).subspan(first, 1)) == 0) ++first;
      std::size_t second = first + 1;
      while (detail::torque_rank(std::vector<detail::Torque_source>{support[first], support[second]}) < 2) ++second;
      bool above = false, below = false;
      for (const detail::Torque_source& t : all) {
        const int sign = detail::torque_triple_sign(support[first], support[second], t);
        above = above || sign > 0;
        below = below || sign < 0;
        if (above && below) return true;
      }
      return false;
    }
    note = "support of rank " + std::to_string(rank) + ": torques decided by their exact hull";
    const detail::Torque_hull hull = detail::exact_torque_hull(all, grasp.r_max);
    m_ball = hull.m_ball;
    return hull.spans;
  }

  /// Exact mode's guard against rounding artefacts. The exact simplex decides on the wrench
  /// matrix as rounded to doubles; a wrench set that is flat in exact arithmetic (frictionless
  /// contacts on a surface of revolution: no moment about its axis) is, once rounded, of full
  /// rank by ~1e-16, and the exact LP may then find it FC. A relative singular value below
  /// `rounding_guard` is indistinguishable from rounding: such a set is not FC.
  static constexpr double rounding_guard = 1e-12;
  bool flat_within_rounding(const Layout& layout, std::string& note) const {
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(layout.wrenches);
    const Eigen::VectorXd& singular = svd.singularValues();
    if (singular.size() == 6 && singular[5] > rounding_guard * singular[0]) return false;
    note = "wrench set flat within rounding (relative singular value below " + std::to_string(rounding_guard) +
           "): not FC although the exact LP on the rounded wrenches finds it so";
    return true;
  }

  Verdict start(Method method) {
    farkas.resize(0);
    Verdict verdict;
    verdict.method = method;
    verdict.exact = options.exact;
    verdict.tolerance = options.exact ? 0.0 : options.tolerance;
    return verdict;
  }

  /// Status and certificate of a grasp the method found not FC: marginal or not in equilibrium.
  /// Decided in floating point with `tolerance` in every mode: an exactly marginal grasp is
  /// seldom exactly marginal once its wrenches are rounded, so only a tolerance can call it so.
  void classify_not_fc(Verdict& verdict, const Layout& layout, const Grasp_3& grasp) {
    if (options.certificate) {
      const detail::Ray_shooting_result rays =
          detail::shoot_ray(layout.wrenches, glpk, {false, options.tolerance});
      verdict.closure = rays.closure == Closure::not_in_equilibrium ? Closure::not_in_equilibrium : Closure::marginal;
      if (rays.separating_normal.size() == 6)
        verdict.certificate.unresisted_wrench = -detail::grasp_units_normal(rays.separating_normal, grasp.r_max);
      return;
    }
    // Equilibrium LP: is the origin a convex combination of the primitive wrenches? With a
    // separating y (y^T w >= 0 for every wrench), only the wrenches with y^T w = 0 can take part.
    Eigen::MatrixXd candidates;
    if (farkas.size() == 6) {
      std::vector<Eigen::Index> tight;
      const double y_norm = farkas.norm();
      bool separating = true;
      for (Eigen::Index j = 0; j < farkas_frame.cols() && separating; ++j) {
        const double slack = farkas.dot(farkas_frame.col(j)), scale = 1e-7 * y_norm * farkas_frame.col(j).norm();
        if (slack < -scale) separating = false;  // not a valid separator: use every wrench
        if (slack <= scale) tight.push_back(j);
      }
      if (!separating) tight.clear();
      candidates.resize(6, static_cast<Eigen::Index>(tight.size()));
      for (std::size_t t = 0; t < tight.size(); ++t) candidates.col(static_cast<Eigen::Index>(t)) = farkas_frame.col(tight[t]);
      if (separating && candidates.cols() == 0) {
        verdict.closure = Closure::not_in_equilibrium;
        return;
      }
      if (!separating) candidates = layout.wrenches;
    } else {
      candidates = layout.wrenches;
    }
    const Eigen::Index columns = candidates.cols();
    A.resize(7, columns);
    A.topRows(6) = candidates;
    A.row(6).setOnes();
    b = Eigen::VectorXd::Zero(7);
    b[6] = 1.0;
    c = Eigen::VectorXd::Zero(columns);
    verdict.closure = solve_standard(false).feasible ? Closure::marginal : Closure::not_in_equilibrium;
  }

  /// Certificate of an FC grasp: wrenches (grasp units) whose cone holds the seven directions
  /// e_1..e_6, -(e_1+..+e_6) of a positive basis, hence positively spanning R^6.
  void spanning_certificate(Verdict& verdict, const Layout& layout, const Grasp_3& grasp) {
    if (!options.certificate) return;
    const Eigen::Index columns = layout.wrenches.cols();
    std::vector<bool> used(columns, false);
    bool complete = true;
    for (int l = 0; l <= 6 && complete; ++l) {
      const Eigen::VectorXd direction =
          l < 6 ? Eigen::VectorXd(Eigen::VectorXd::Unit(6, l)) : Eigen::VectorXd(-Eigen::VectorXd::Ones(6));
      const detail::Lp_result result = glpk.solve(
          detail::Lp_problem::standard_form(layout.wrenches, direction, Eigen::VectorXd::Ones(columns)), {false, options.tolerance});
      if (result.status != detail::Lp_status::optimal) {
        complete = false;
        break;
      }
      for (Eigen::Index j = 0; j < columns; ++j) used[j] = used[j] || result.x[j] > 0.0;
    }
    for (Eigen::Index j = 0; j < columns; ++j)
      if (used[j] || !complete) verdict.certificate.spanning.push_back(grasp_units_wrench(layout.wrenches.col(j), grasp.r_max));
  }
};

Spatial_checker::Spatial_checker(Spatial_options options) : m_impl(std::make_unique<Impl>()) {
  m_impl->options = options;
}
Spatial_checker::~Spatial_checker() = default;
Spatial_checker::Spatial_checker(Spatial_checker&&) noexcept = default;
Spatial_checker& Spatial_checker::operator=(Spatial_checker&&) noexcept = default;

Verdict Spatial_checker::fc1(const Grasp_3& grasp) {
  Impl& impl = *m_impl;
  validate(grasp, impl.options);
  const Layout layout = lay_out(grasp, impl.options);
  Verdict verdict = impl.start(Method::fc1);
  const Impl::Span_at span = impl.forces_span_at(layout, grasp, 0);
  bool fc = span.spans;
  if (!fc) {
    verdict.note = "the forces through contact 0 do not positively span R^3";
  } else {
    std::optional<double> m_ball;
    fc = impl.torques_span(span, 0, layout, grasp, m_ball, verdict.note);
    verdict.quality.m_ball = m_ball;
    if (!fc && verdict.note.empty()) verdict.note = "the torques about contact 0 do not positively span R^3";
  }
  if (fc && impl.options.exact && impl.flat_within_rounding(layout, verdict.note)) fc = false;
  if (layout.frictionless[0] && span.spans)
    verdict.note += std::string(verdict.note.empty() ? "" : "; ") +
                    "contact 0 is frictionless: four LPs show the forces through it span R^3";
  if (fc) {
    verdict.closure = Closure::force_closure;
    verdict.quality.q1 = span.objective;
    impl.spanning_certificate(verdict, layout, grasp);
  } else {
    impl.classify_not_fc(verdict, layout, grasp);
  }
  return verdict;
}

Verdict Spatial_checker::fc2(const Grasp_3& grasp) {
  Impl& impl = *m_impl;
  validate(grasp, impl.options);
  const Layout layout = lay_out(grasp, impl.options);
  Verdict verdict = impl.start(Method::fc2);
  const int n = static_cast<int>(grasp.contacts.size());
  bool fc = true;
  double sum = 0.0;
  for (int k = 0; k < n && fc; ++k) {
    const Impl::Span_at span = impl.forces_span_at(layout, grasp, k);
    if (!span.spans) {
      fc = false;
      verdict.note = "the forces through contact " + std::to_string(k) + " do not positively span R^3";
    }
    sum += span.objective;
  }
  if (fc && detail::all_collinear(layout.points)) {
    fc = false;
    verdict.note = "the contacts lie on one line";
  }
  if (fc && impl.options.exact && impl.flat_within_rounding(layout, verdict.note)) fc = false;
  if (fc) {
    verdict.closure = Closure::force_closure;
    verdict.quality.q2 = sum / n;
    impl.spanning_certificate(verdict, layout, grasp);
  } else {
    impl.classify_not_fc(verdict, layout, grasp);
  }
  return verdict;
}

Verdict Spatial_checker::ray_shooting(const Grasp_3& grasp) {
  Impl& impl = *m_impl;
  validate(grasp, impl.options);
  const Layout layout = lay_out(grasp, impl.options);
  Verdict verdict = impl.start(Method::rayshoot);
  verdict.exact = false;
  verdict.tolerance = impl.options.tolerance;
  const detail::Ray_shooting_result rays = detail::shoot_ray(layout.wrenches, impl.glpk, impl.lp_options());
  verdict.closure = rays.closure;
  if (rays.rank < 6) verdict.note = "flat wrench set (rank " + std::to_string(rays.rank) + " < 6)";
  if (rays.closure == Closure::force_closure) {
    impl.spanning_certificate(verdict, layout, grasp);
  } else if (impl.options.certificate && rays.separating_normal.size() == 6) {
    verdict.certificate.unresisted_wrench = -detail::grasp_units_normal(rays.separating_normal, grasp.r_max);
  }
  return verdict;
}

namespace {

/// The Linf grasp wrench space's points: one primitive wrench or nothing per contact, summed.
Eigen::MatrixXd minkowski_points(const Layout& layout, int contacts) {
  std::vector<std::vector<int>> columns_of(contacts);
  for (std::size_t j = 0; j < layout.contact.size(); ++j) columns_of[layout.contact[j]].push_back(static_cast<int>(j));
  long total = 1;
  for (const auto& columns : columns_of) total *= static_cast<long>(columns.size()) + 1;
  Eigen::MatrixXd points(6, total);
  std::vector<int> choice(contacts, 0);  // 0 = nothing, c = column c - 1 of the contact
  for (long p = 0; p < total; ++p) {
    Vector6 sum = Vector6::Zero();
    for (int i = 0; i < contacts; ++i)
      if (choice[i] > 0) sum += layout.wrenches.col(columns_of[i][choice[i] - 1]);
    points.col(p) = sum;
    for (int i = 0; i < contacts; ++i) {
      if (++choice[i] <= static_cast<int>(columns_of[i].size())) break;
      choice[i] = 0;
    }
  }
  return points;
}

}  // namespace

Verdict Spatial_checker::hull(const Grasp_3& grasp) {
  Impl& impl = *m_impl;
  validate(grasp, impl.options);
  const Layout layout = lay_out(grasp, impl.options);
  Verdict verdict = impl.start(Method::hull);
  verdict.exact = false;
  verdict.tolerance = impl.options.tolerance;
  const double tolerance = impl.options.tolerance;

  // Qhull fails on a flat point set: detect it first (affine rank of the wrenches).
  const Eigen::MatrixXd centred = layout.wrenches.colwise() - layout.wrenches.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
  const Eigen::VectorXd& singular = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < singular.size(); ++i)
    if (singular[i] > tolerance * singular[0] && singular[i] > 0.0) ++rank;
  if (rank < 6) {
    verdict.note = "flat wrench set (affine rank " + std::to_string(rank) + " < 6): no hull interior, Qhull not run";
    impl.classify_not_fc(verdict, layout, grasp);
    verdict.quality.volume = 0.0;
    if (verdict.closure == Closure::marginal) verdict.quality.r_ball_l1 = 0.0;
    return verdict;
  }
  const detail::Qhull_ball l1 = detail::qhull_ball(layout.wrenches);
  if (!l1.ok) {
    // Never a silent answer: say Qhull failed and decide by ray shooting.
    verdict.note = l1.error + "; verdict from ray shooting";
    const detail::Ray_shooting_result rays = detail::shoot_ray(layout.wrenches, impl.glpk, impl.lp_options());
    verdict.closure = rays.closure;
    if (rays.closure == Closure::force_closure) impl.spanning_certificate(verdict, layout, grasp);
    else if (impl.options.certificate && rays.separating_normal.size() == 6)
      verdict.certificate.unresisted_wrench = -detail::grasp_units_normal(rays.separating_normal, grasp.r_max);
    return verdict;
  }
  verdict.quality.r_ball_l1 = l1.r_ball;
  verdict.quality.volume = l1.volume;
  const int contacts = static_cast<int>(grasp.contacts.size());
  if (impl.options.compute_linf) {
    double points = 1.0;
    for (int i = 0; i < contacts; ++i) points *= (layout.frictionless[i] ? 1.0 : impl.options.cone.edges) + 1.0;
    if (points <= static_cast<double>(impl.options.linf_max_points)) {
      const detail::Qhull_ball linf = detail::qhull_ball(minkowski_points(layout, contacts));
      if (linf.ok) verdict.quality.r_ball_linf = linf.r_ball;
    }
  }
  if (l1.r_ball > tolerance) {
    verdict.closure = Closure::force_closure;
    impl.spanning_certificate(verdict, layout, grasp);
    return verdict;
  }
  // The origin is on or outside the hull: the facet nearest the origin separates it.
  verdict.closure = l1.r_ball >= -tolerance ? Closure::marginal : Closure::not_in_equilibrium;
  if (impl.options.certificate)
    verdict.certificate.unresisted_wrench = -detail::grasp_units_normal(l1.worst_normal, grasp.r_max);
  return verdict;
}

}  // namespace poinsot
