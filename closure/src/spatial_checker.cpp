// Spatial force closure (SPEC 3, 9): FC_Test_1, FC_Test_2, ray shooting and the Qhull hull,
// with verdicts certified exactly (spatial_certify.h) unless the caller asks for floating point.
#include "lp_solver.h"
#include "ray_shooting.h"
#include "spatial_certify.h"
#include "spatial_dense_simplex.h"
#include "spatial_exact.h"
#include "spatial_hull.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/wrench.h>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

namespace poinsot {
namespace {

/// The grasp laid out column by column: one column per primitive wrench.
struct Layout {
  std::vector<Primitive_wrench_3> sources;  // exact data of each column
  std::vector<Vector3> points;              // contact points
  std::vector<Vector3> zhat;                // unit inward normals
  std::vector<bool> frictionless;
  std::vector<std::vector<int>> own_edges;  // per contact: its pyramid edges (zero torque about itself)
  Eigen::MatrixXd wrenches;                 // 6 x N, torques about o divided by r_max
  /// The LPs scale torques by this power of two near 1 / r_max instead (exact in the certified
  /// systems too, spatial_certify.h); LP solutions and verdicts do not depend on the scale.
  double torque_scale = 1.0;
  /// 6 x N, torques about o times `torque_scale` (the equilibrium LP's matrix)
  Eigen::MatrixXd lp_wrenches;
  int pyramid_edges = 0;  ///< columns whose exact direction is their force (the shifted ones)
};

void validate(const Grasp_3& grasp, const Spatial_options& options) {
  validate_grasp(grasp, {});
  if (options.cone.edges < 3) throw Error("a friction pyramid needs at least 3 edges, got " + std::to_string(options.cone.edges));
  if (!std::isfinite(options.cone.phase)) throw Error("pyramid phase is not finite");
}

Layout lay_out(const Grasp_3& grasp, const Spatial_options& options) {
  Layout layout;
  const int n = static_cast<int>(grasp.contacts.size());
  layout.sources = primitive_wrench_sources(grasp, options.cone);
  layout.own_edges.resize(n);
  for (int i = 0; i < n; ++i) {
    layout.points.push_back(grasp.contacts[i].point);
    layout.zhat.push_back(grasp.contacts[i].normal.normalized());
    layout.frictionless.push_back(grasp.contacts[i].mu == 0.0);
  }
  const Eigen::Index columns = static_cast<Eigen::Index>(layout.sources.size());
  layout.torque_scale = std::ldexp(1.0, -std::ilogb(grasp.r_max));
  layout.wrenches.resize(6, columns);
  layout.lp_wrenches.resize(6, columns);
  for (Eigen::Index j = 0; j < columns; ++j) {
    const Primitive_wrench_3& w = layout.sources[j];
    if (w.pitch == 0.0) layout.own_edges[w.contact].push_back(static_cast<int>(j));
    if (w.pitch == 0.0 && w.direction == w.force) ++layout.pyramid_edges;
    const Vector3 torque = (w.point - grasp.origin).cross(w.force) + w.pitch * w.force;
    layout.wrenches.col(j) << w.force, torque / grasp.r_max;
    layout.lp_wrenches.col(j) << w.force, layout.torque_scale * torque;
  }
  return layout;
}

/// returns the wrench column in grasp units (torque about o, not divided by r_max).
Vector6 grasp_units_wrench(const Vector6& scaled, double r_max) {
  Vector6 wrench = scaled;
  wrench.tail<3>() *= r_max;
  return wrench;
}

/// returns, for a separator `y` of the wrenches about `reference` in grasp units (`y . w >= 0`
/// for every primitive wrench `w` taken about `reference`), the same separator for wrenches
/// about `o`, normalised: the external wrench the grasp cannot resist (SPEC 1 certificates).
Eigen::VectorXd unresisted_about_origin(const Eigen::VectorXd& y, const Vector3& reference, const Vector3& origin) {
  // w_ref = (f, t_o - (reference - o) x f), so y . w_ref = (y_f + r x y_t) . f + y_t . t_o.
  const Vector3 r = reference - origin;
  const Vector3 y_force = y.head<3>(), y_torque = y.segment<3>(3);
  Eigen::VectorXd about_origin(6);
  about_origin << y_force + r.cross(y_torque), y_torque;
  const double length = about_origin.norm();
  if (length > 0.0) about_origin /= length;
  return about_origin;
}

/// The closure decision of one method, before it becomes a Verdict.
struct Decision {
  Closure closure = Closure::not_in_equilibrium;
  std::vector<int> spanning;              // FC: columns that positively span R^6
  bool spanning_all = false;              // FC: the whole set (no smaller one was identified)
  std::optional<Eigen::VectorXd> unresisted;  // not FC: unit external wrench about o, grasp units
  std::string note;
};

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
    Eigen::VectorXd farkas;  // dense solver, infeasible: y^T A >= 0, y^T b < 0 (scaled rows)
    detail::Basis basis;     // dense solver: the final basis, for certification
    bool solved = true;      // false: both solvers failed (certified mode: the exact LP decides)
  };

  /// solves `min c^T x, A x = b, x >= 0` (the workspace members) with the configured solver.
  Lp_answer solve_standard() {
    Lp_answer answer;
    if (options.solver == Spatial_lp_solver::dense) {
      detail::Dense_result dense_result = dense.solve(A, b, c, options.tolerance);
      if (dense_result.status != detail::Dense_status::failed) {
        answer.feasible = dense_result.status == detail::Dense_status::optimal;
        answer.objective = dense_result.objective;
        answer.x = std::move(dense_result.x);
        answer.farkas = std::move(dense_result.farkas);
        answer.basis = {std::move(dense_result.basis), std::move(dense_result.basis_row_signs)};
        return answer;
      }
    }
    const detail::Lp_result result = glpk.solve(detail::Lp_problem::standard_form(A, b, c), {false, options.tolerance});
    if (result.status == detail::Lp_status::failed) {
      if (!options.certified) throw Solver_failure("spatial LP: GLPK failed to solve a closure LP");
      answer.solved = false;
      return answer;
    }
    answer.feasible = result.status == detail::Lp_status::optimal;
    answer.objective = result.objective;
    answer.x = result.x;
    answer.basis = {result.basis, {}};
    return answer;
  }

  long exact_fallbacks = 0;

  /// returns whether `A x = b, x >= 0` is feasible by CGAL's exact LP solver, unshifted.
  bool exactly_feasible(detail::Exact_system system) {
    ++exact_fallbacks;
    system.shift = 0.0;  // the exact LP answers the question itself, without the shift
    return detail::exactly_feasible(system);
  }

  /// The certified LPs at a contact ask for `x >= delta` on every column (spatial_certify.h):
  /// a solution then certifies that the torques about c_k have a strictly positive null
  /// combination over every column, so Proposition 4.4 needs only their exact rank, and a
  /// Farkas certificate shows that the wrenches do not positively span R^6. `q1` is then
  /// `min 1^T x` over `x >= delta`, which differs from the thesis's optimum by about 1e-10
  /// relative.
  static constexpr double certification_shift = 0x1p-40;

  /// Test (i) of Proposition 4.3 at contact k: do the forces through c_k positively span R^3?
  struct Span_at {
    bool spans = false;
    /// the answer is exact (certified mode) or the floating-point one (float mode); false when
    /// a floating-point infeasible LP still awaits its proof (`prove_not_spanning`)
    bool settled = true;
    double objective = 0.0;        // optimum of the LP with b = -zhat_k (the quality term)
    bool support_known = true;     // false when the exact LP decided (no basis)
    std::vector<int> support;      // columns of a non-negative null torque combination
    std::optional<Eigen::VectorXd> farkas;  // when not: a separator about c_k, grasp units
    Lp_answer pending;                      // the unproven infeasible LP and its system
    std::optional<detail::Exact_system> pending_system;
  };

  /// sets the LP at c_k into the workspace: forces and torques about c_k (times the layout's
  /// torque scale).
  void set_lp_at(const Layout& layout, int k) {
    const Eigen::Index columns = static_cast<Eigen::Index>(layout.sources.size());
    A.resize(6, columns);
    for (Eigen::Index j = 0; j < columns; ++j) {
      const Primitive_wrench_3& w = layout.sources[j];
      const Vector3 torque = (w.point - layout.points[k]).cross(w.force) + w.pitch * w.force;
      A.col(j) << w.force, layout.torque_scale * torque;
    }
    c = Eigen::VectorXd::Ones(columns);
    b.resize(6);
    edge_sum = Eigen::VectorXd::Zero(6);
    for (Eigen::Index j = 0; j < columns; ++j)
      if (layout.sources[j].pitch == 0.0 && layout.sources[j].direction == layout.sources[j].force) edge_sum += A.col(j);
  }
  Eigen::VectorXd edge_sum;  // the LP's pyramid-edge columns summed (the certification shift)

  /// returns a separator of the scaled LP rows as one in grasp units.
  static Eigen::VectorXd grasp_units_separator(Eigen::VectorXd y, const Layout& layout) {
    y.tail(3) *= layout.torque_scale;
    return y;
  }

  /// one LP at c_k with force right-hand side `force`; merges its support into `span`. With
  /// `exact_only` CGAL's exact LP decides directly.
  bool forces_reach(const Layout& layout, int k, const Vector3& force, Span_at& span, bool first, bool exact_only) {
    b << force, 0.0, 0.0, 0.0;
    const double shift = options.certified ? certification_shift : 0.0;
    const detail::Exact_system system{layout.sources, layout.points[k], false, b, shift, layout.torque_scale};
    if (exact_only) {
      span.support_known = false;
      return exactly_feasible(system);
    }
    if (shift != 0.0) b -= shift * edge_sum;
    Lp_answer answer = solve_standard();
    answer.objective += shift * static_cast<double>(layout.pyramid_edges);
    if (first) span.objective = answer.objective;
    std::vector<int> support;
    if (!answer.solved) {
      if (!exactly_feasible(system)) return false;
      span.support_known = false;
      return true;
    }
    if (!options.certified) {
      if (!answer.feasible) {
        if (answer.farkas.size() == 6) span.farkas = grasp_units_separator(answer.farkas, layout);
        return false;
      }
      for (Eigen::Index j = 0; j < answer.x.size(); ++j)
        if (answer.x[j] > options.tolerance) support.push_back(static_cast<int>(j));
    } else if (!answer.feasible) {
      span.settled = false;
      span.pending = std::move(answer);
      span.pending_system = system;
      return false;
    } else if (answer.basis.empty() || !detail::is_feasible_basis(system, answer.basis, &support)) {
      // Near the boundary the shift can make the LP infeasible although the unshifted one is
      // not: the same basis solved for b itself (its positive columns are then the support).
      detail::Exact_system unshifted = system;
      unshifted.shift = 0.0;
      support.clear();
      if (answer.basis.empty() || !detail::is_feasible_basis(unshifted, answer.basis, &support)) {
        if (!exactly_feasible(system)) return false;
        span.support_known = false;
      }
    }
    span.support.insert(span.support.end(), support.begin(), support.end());
    return true;
  }

  /// settles a span whose floating-point LP was infeasible: its phase-1 basis certified as a
  /// Farkas separator, else CGAL's exact LP. Returns true when the LP is infeasible exactly.
  bool prove_not_spanning(Span_at& span, const Layout& layout) {
    if (span.settled) return !span.spans;
    span.settled = true;
    Eigen::VectorXd y;
    if (!span.pending.basis.empty() && detail::proves_infeasible(*span.pending_system, span.pending.basis, &y)) {
      span.farkas = grasp_units_separator(y, layout);
      return true;
    }
    return !exactly_feasible(*span.pending_system);
  }

  Span_at forces_span_at(const Layout& layout, int k, bool exact_only = false) {
    set_lp_at(layout, k);
    Span_at span;
    if (!forces_reach(layout, k, -layout.zhat[k], span, true, exact_only)) return span;
    // Proposition 4.3's single LP suffices when zhat_k is strictly inside the contact's own
    // pyramid (its edges have no torque about c_k); that is an exact test on the edges.
    std::vector<Vector3> edges;
    for (int j : layout.own_edges[k]) edges.push_back(layout.sources[j].direction);
    if (layout.frictionless[k] || (options.certified && !detail::strictly_inside_pyramid(edges, layout.zhat[k]))) {
      // The contact's own cone is (about) the ray zhat_k: -zhat_k alone does not make the
      // forces span R^3. The contact's first edge and these three directions positively span
      // R^3 (3 zhat + their sum = 0; checked exactly).
      const auto [t1, t2] = tangent_frame(layout.zhat[k]);
      const double root3 = std::sqrt(3.0);
      const Vector3 directions[3] = {-layout.zhat[k] + 2.0 * t1, -layout.zhat[k] - t1 + root3 * t2,
                                     -layout.zhat[k] - t1 - root3 * t2};
      if (options.certified && !detail::positively_span_3(edges.front(), directions[0], directions[1], directions[2]))
        throw Solver_failure("spatial LP: the frictionless test directions do not span R^3 (normal too small?)");
      for (const Vector3& direction : directions)
        if (!forces_reach(layout, k, direction, span, false, exact_only)) return span;
    }
    span.spans = true;
    return span;
  }

  /// The torques about c_k that take part in (ii): every column but the contact's own pyramid
  /// edges (whose torque about c_k is exactly zero).
  static std::vector<detail::Torque_source> torques_about(const Layout& layout, int k, std::vector<int>* columns) {
    std::vector<detail::Torque_source> torques;
    for (std::size_t j = 0; j < layout.sources.size(); ++j) {
      const Primitive_wrench_3& w = layout.sources[j];
      if (w.contact == k && w.pitch == 0.0) continue;
      torques.push_back({&w, layout.points[k]});
      if (columns) columns->push_back(static_cast<int>(j));
    }
    return torques;
  }

  /// Test (ii) of Proposition 4.3 at c_k through Proposition 4.4 on the LP optimum's support.
  /// Ranks and signs are evaluated exactly on the torques of the input doubles (not on the
  /// rounded torques of the LP matrix: the torques of one contact about another lie exactly in
  /// a plane, and rounding scatters them to both sides of it, which would turn a marginal grasp
  /// -- no moment about the line c_k c_i in one sense -- into FC). On success `spanning`
  /// receives torque columns that positively span R^3; on failure `separator` a unit `u` with
  /// `u . t >= 0` for every torque about c_k.
  bool torques_span(const Span_at& span, int k, const Layout& layout, const Grasp_3& grasp, Decision& decision,
                    std::optional<double>& m_ball, std::optional<Vector3>& separator) {
    std::vector<int> all_columns;
    const std::vector<detail::Torque_source> all = torques_about(layout, k, &all_columns);
    std::vector<detail::Torque_source> support;
    std::vector<int> support_columns;
    if (span.support_known) {
      for (int j : span.support) {
        const Primitive_wrench_3& w = layout.sources[j];
        if (w.contact == k && w.pitch == 0.0) continue;
        support.push_back({&w, layout.points[k]});
        support_columns.push_back(j);
      }
    }
    const int rank = span.support_known ? detail::torque_rank(support) : -1;
    if (rank == 3) {
      decision.spanning = support_columns;
      return true;
    }
    if (rank == 2) {
      // The support torques positively span a plane; FC iff some torque lies strictly on each side.
      std::size_t first = 0;
      while (detail::torque_rank(std::span(support).subspan(first, 1)) == 0) ++first;
      std::size_t second = first + 1;
      while (detail::torque_rank(std::vector<detail::Torque_source>{support[first], support[second]}) < 2) ++second;
      int above = -1, below = -1;
      for (std::size_t t = 0; t < all.size() && (above < 0 || below < 0); ++t) {
        const int sign = detail::torque_triple_sign(support[first], support[second], all[t]);
        if (sign > 0 && above < 0) above = all_columns[t];
        if (sign < 0 && below < 0) below = all_columns[t];
      }
      if (above >= 0 && below >= 0) {
        decision.spanning = support_columns;
        decision.spanning.push_back(above);
        decision.spanning.push_back(below);
        return true;
      }
      const Vector3 normal = support[first].rounded().cross(support[second].rounded()).normalized();
      separator = below < 0 ? normal : Vector3(-normal);
      return false;
    }
    decision.note = span.support_known ? "support of rank " + std::to_string(rank) + ": torques decided by their exact hull"
                                 : "torques decided by their exact hull (the LP basis was not certified)";
    const detail::Torque_hull hull = detail::exact_torque_hull(all, grasp.r_max);
    m_ball = hull.m_ball;
    if (hull.spans) {
      decision.spanning = all_columns;
      return true;
    }
    separator = hull.separating;
    return false;
  }

  std::string not_spanning_note(int k) const {
    const std::string contact = "contact " + std::to_string(k);
    return options.certified ? "the LP at " + contact + " is infeasible: the wrenches do not positively span R^6"
                             : "the forces through " + contact + " do not positively span R^3";
  }

  /// FC_Test_1's decision (Proposition 4.3 at contact k), exact when `options.certified`.
  Decision fc1_decision(const Layout& layout, const Grasp_3& grasp, int k, Quality& quality, bool exact_only = false) {
    Decision decision;
    Span_at span = forces_span_at(layout, k, exact_only);
    if (!span.spans) {
      decision.note = not_spanning_note(k);
      classify_not_fc(decision, layout, grasp, separator_hint(span, layout, k, grasp));
      // A marginal verdict needs the proof that the grasp is not FC: the failed LP's, exactly.
      if (decision.closure == Closure::marginal && !prove_not_spanning(span, layout))
        return fc1_decision(layout, grasp, k, quality, true);
      if (span.farkas && (!decision.unresisted || decision.closure == Closure::marginal))
        decision.unresisted = unresisted_about_origin(*span.farkas, layout.points[k], grasp.origin);
      return decision;
    }
    std::optional<Vector3> separator;
    const bool fc = torques_span(span, k, layout, grasp, decision, quality.m_ball, separator);
    if (layout.frictionless[k])
      decision.note += std::string(decision.note.empty() ? "" : "; ") +
                       "contact " + std::to_string(k) + " is frictionless: four LPs show the forces through it span R^3";
    if (!fc) {
      if (decision.note.empty()) decision.note = "the torques about contact " + std::to_string(k) + " do not positively span R^3";
      if (separator) {
        Eigen::VectorXd y = Eigen::VectorXd::Zero(6);
        y.tail(3) = *separator;
        decision.unresisted = unresisted_about_origin(y, layout.points[k], grasp.origin);
      }
      classify_not_fc(decision, layout, grasp);
      return decision;
    }
    decision.closure = Closure::force_closure;
    quality.q1 = span.objective;
    // The torque columns with a positive null combination that span R^3, the LP's support and
    // the contact's own pyramid: their forces through c_k and torques both span (Prop. 4.3).
    if (span.support_known) decision.spanning.insert(decision.spanning.end(), span.support.begin(), span.support.end());
    else decision.spanning_all = true;
    decision.spanning.insert(decision.spanning.end(), layout.own_edges[k].begin(), layout.own_edges[k].end());
    return decision;
  }

  /// Status of a grasp the method found not FC: marginal (the origin of wrench space in the
  /// hull of the primitive wrenches) or not in equilibrium, by the equilibrium LP
  /// `W lambda = 0, 1^T lambda = 1, lambda >= 0`. Certified: phase 1's separator `y` has a
  /// margin (`y . w >= 1` for every wrench), so intervals prove it directly; a feasible basis is
  /// solved exactly; otherwise CGAL's exact LP. Sets the unresisted wrench of a grasp not in
  /// equilibrium when the decision has none yet.
  void classify_not_fc(Decision& decision, const Layout& layout, const Grasp_3& grasp,
                       const std::optional<Eigen::VectorXd>& hint = std::nullopt) {
    if (hint && classify_by_separator(decision, layout, grasp, *hint)) return;
    const Eigen::Index columns = layout.wrenches.cols();
    A.resize(7, columns);
    A.topRows(6) = layout.lp_wrenches;
    A.row(6).setOnes();
    b = Eigen::VectorXd::Zero(7);
    b[6] = 1.0;
    c = Eigen::VectorXd::Zero(columns);
    const Lp_answer answer = solve_standard();
    const bool has_separator = answer.solved && !answer.feasible && answer.farkas.size() == 7;
    if (!options.certified) {
      decision.closure = answer.feasible ? Closure::marginal : Closure::not_in_equilibrium;
    } else if (has_separator &&
               detail::separates_strictly(layout.sources, grasp.origin, layout.torque_scale, answer.farkas.head(6))) {
      decision.closure = Closure::not_in_equilibrium;
    } else {
      const detail::Exact_system system{layout.sources, grasp.origin, true, b, 0.0, layout.torque_scale};
      const bool feasible = answer.solved && answer.feasible && !answer.basis.empty() &&
                            detail::is_feasible_basis(system, answer.basis);
      decision.closure = feasible || exactly_feasible(system) ? Closure::marginal : Closure::not_in_equilibrium;
    }
    if (decision.closure == Closure::not_in_equilibrium && has_separator && !decision.unresisted)
      decision.unresisted = unresisted_about_origin(grasp_units_separator(answer.farkas.head(6), layout), grasp.origin,
                                                    grasp.origin);
  }

  /// returns the separator of a failed LP at c_k (`y . w >= 0` for every wrench, floating
  /// point) about `o` in the equilibrium LP's rows, if the LP gave one.
  static std::optional<Eigen::VectorXd> separator_hint(const Span_at& span, const Layout& layout, int k,
                                                       const Grasp_3& grasp) {
    Eigen::VectorXd y;
    if (span.farkas) y = *span.farkas;
    else if (span.pending.farkas.size() == 6) y = grasp_units_separator(span.pending.farkas, layout);
    else return std::nullopt;
    Eigen::VectorXd about_origin = unresisted_about_origin(y, layout.points[k], grasp.origin);
    about_origin.tail(3) /= layout.torque_scale;
    return about_origin;
  }

  /// The equilibrium question with a separator `y` in hand (`y . w >= 0` for every wrench, in
  /// floating point): a null combination can only use the wrenches on the hyperplane, so the
  /// equilibrium LP runs on those few columns. Infeasible there, its separator tilts `y` into
  /// one that is strictly positive on every wrench, proven by intervals; feasible, its basis is
  /// certified. Returns false when anything is not certified (the full LP then decides).
  bool classify_by_separator(Decision& decision, const Layout& layout, const Grasp_3& grasp, const Eigen::VectorXd& y) {
    const Eigen::RowVectorXd values = y.transpose() * layout.lp_wrenches;
    const double y_norm = y.norm();
    std::vector<int> tight;
    double least_slack = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < values.size(); ++j) {
      const double scale = 1e-9 * y_norm * layout.lp_wrenches.col(j).norm();
      if (values[j] < -scale) return false;  // not a separator after all
      if (values[j] <= scale) tight.push_back(static_cast<int>(j));
      else least_slack = std::min(least_slack, values[j]);
    }
    Eigen::VectorXd separator = y;
    if (!tight.empty()) {
      const Eigen::Index count = static_cast<Eigen::Index>(tight.size());
      A.resize(7, count);
      for (Eigen::Index t = 0; t < count; ++t) A.col(t) << layout.lp_wrenches.col(tight[t]), 1.0;
      b = Eigen::VectorXd::Zero(7);
      b[6] = 1.0;
      c = Eigen::VectorXd::Zero(count);
      const Lp_answer answer = solve_standard();
      if (!answer.solved) return false;
      if (answer.feasible) {
        if (options.certified) {
          std::vector<Primitive_wrench_3> subset;
          for (int j : tight) subset.push_back(layout.sources[j]);
          const detail::Exact_system system{subset, grasp.origin, true, b, 0.0, layout.torque_scale};
          if (answer.basis.empty() || !detail::is_feasible_basis(system, answer.basis)) return false;
        }
        decision.closure = Closure::marginal;
        return true;
      }
      if (answer.farkas.size() != 7) return false;
      const Eigen::VectorXd tilt = answer.farkas.head(6);  // tilt . w >= -farkas_7 > 0 on the tight wrenches
      const double largest = (tilt.transpose() * layout.lp_wrenches).cwiseAbs().maxCoeff();
      const double weight = std::isfinite(least_slack) && largest > 0.0 ? 0.5 * least_slack / largest : 1.0;
      separator = y + weight * tilt;
    }
    if (options.certified && !detail::separates_strictly(layout.sources, grasp.origin, layout.torque_scale, separator))
      return false;
    decision.closure = Closure::not_in_equilibrium;
    if (!decision.unresisted) {
      Eigen::VectorXd in_grasp_units = separator;
      in_grasp_units.tail(3) *= layout.torque_scale;
      decision.unresisted = unresisted_about_origin(in_grasp_units, grasp.origin, grasp.origin);
    }
    return true;
  }

  Verdict start(Method method) const {
    Verdict verdict;
    verdict.method = method;
    verdict.exact = options.certified;
    verdict.tolerance = options.certified ? 0.0 : options.tolerance;
    return verdict;
  }

  /// writes the decision into the verdict (closure, note, certificate in grasp units).
  void finish(Verdict& verdict, Decision decision, const Layout& layout, const Grasp_3& grasp) {
    verdict.closure = decision.closure;
    if (!decision.note.empty())
      verdict.note += std::string(verdict.note.empty() ? "" : "; ") + decision.note;
    if (!options.certificate) return;
    Spatial_wrench_certificate& certificate = verdict.certificate.emplace<Spatial_wrench_certificate>();
    if (decision.closure == Closure::force_closure) {
      std::vector<int>& columns = decision.spanning;
      if (decision.spanning_all) {
        columns.resize(layout.sources.size());
        for (std::size_t j = 0; j < columns.size(); ++j) columns[j] = static_cast<int>(j);
      }
      std::sort(columns.begin(), columns.end());
      columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
      for (int j : columns) certificate.spanning.push_back(grasp_units_wrench(layout.wrenches.col(j), grasp.r_max));
    } else if (decision.unresisted) {
      certificate.unresisted_wrench = *decision.unresisted;
    } else {
      // No separator came out of the deciding LPs (an exact-LP fallback): ray shooting's.
      const detail::Ray_shooting_result rays = detail::shoot_ray(layout.wrenches, glpk, {false, options.tolerance});
      if (rays.separating_normal.size() == 6)
        certificate.unresisted_wrench = -detail::grasp_units_normal(rays.separating_normal, grasp.r_max);
    }
  }

  /// The exact verdict of any method: FC_Test_1's certified decision (used by ray shooting and
  /// the hull, whose own deciders are floating point).
  Decision exact_decision(const Layout& layout, const Grasp_3& grasp) {
    Quality unused;
    return fc1_decision(layout, grasp, 0, unused);
  }
};

std::vector<std::size_t> canonical_contact_permutation(const std::vector<Contact_3>& contacts) {
  auto key = [&](std::size_t i) {
    const Contact_3& c = contacts[i];
    return std::tuple(c.point.x(), c.point.y(), c.point.z(), c.normal.x(), c.normal.y(), c.normal.z(), c.mu,
                      c.model, c.torsion);
  };
  std::vector<std::size_t> order(contacts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  return order;
}

Grasp_3 canonical_contact_order(Grasp_3 grasp) {
  const std::vector<Contact_3> contacts = std::move(grasp.contacts);
  grasp.contacts.clear();
  for (std::size_t i : canonical_contact_permutation(contacts)) grasp.contacts.push_back(contacts[i]);
  return grasp;
}

Spatial_checker::Spatial_checker(Spatial_options options) : m_impl(std::make_unique<Impl>()) {
  m_impl->options = options;
}
Spatial_checker::~Spatial_checker() = default;
Spatial_checker::Spatial_checker(Spatial_checker&&) noexcept = default;
Spatial_checker& Spatial_checker::operator=(Spatial_checker&&) noexcept = default;

long Spatial_checker::exact_fallbacks() const { return m_impl->exact_fallbacks; }

Verdict Spatial_checker::fc1(const Grasp_3& grasp) {
  Impl& impl = *m_impl;
  validate(grasp, impl.options);
  const Layout layout = lay_out(grasp, impl.options);
  Verdict verdict = impl.start(Method::fc1);
  Decision decision = impl.fc1_decision(layout, grasp, 0, verdict.quality);
  impl.finish(verdict, std::move(decision), layout, grasp);
  return verdict;
}

Verdict Spatial_checker::fc2(const Grasp_3& grasp) {
  Impl& impl = *m_impl;
  validate(grasp, impl.options);
  const Layout layout = lay_out(grasp, impl.options);
  Verdict verdict = impl.start(Method::fc2);
  const int n = static_cast<int>(grasp.contacts.size());
  Decision decision;
  bool fc = true, spanning_known = true, classified = false;
  double sum = 0.0;
  for (int k = 0; k < n && fc; ++k) {
    Impl::Span_at span = impl.forces_span_at(layout, k);
    if (!span.spans && !span.settled) {
      // Not FC in floating point: not in equilibrium needs no further proof; marginal needs
      // this LP's infeasibility proven, and an LP that is feasible exactly is re-decided.
      impl.classify_not_fc(decision, layout, grasp, impl.separator_hint(span, layout, k, grasp));
      classified = true;
      if (decision.closure == Closure::marginal && !impl.prove_not_spanning(span, layout)) {
        span = impl.forces_span_at(layout, k, true);
        classified = false;
      }
    }
    if (!span.spans) {
      fc = false;
      decision.note = impl.not_spanning_note(k);
      if (span.farkas && (!decision.unresisted || decision.closure == Closure::marginal))
        decision.unresisted = unresisted_about_origin(*span.farkas, layout.points[k], grasp.origin);
      break;
    }
    sum += span.objective;
    // Forces through three non-collinear contacts span R^6 (Prop. 4.5): each LP's support and
    // the contact's own pyramid hold them.
    if (span.support_known) decision.spanning.insert(decision.spanning.end(), span.support.begin(), span.support.end());
    else spanning_known = false;
    decision.spanning.insert(decision.spanning.end(), layout.own_edges[k].begin(), layout.own_edges[k].end());
  }
  if (fc && detail::all_collinear(layout.points)) {
    // Proposition 4.5 needs three non-collinear contacts. Pure forces through points of one
    // line resist no torque about it: hard contacts there are never FC; soft ones may resist
    // it by torsion, which Proposition 4.3 decides.
    const bool any_soft = std::any_of(grasp.contacts.begin(), grasp.contacts.end(),
                                      [](const Contact_3& contact) { return contact.model == Contact_model::soft; });
    if (!any_soft) {
      fc = false;
      decision.note = "the contacts lie on one line";
    } else {
      Quality fc1_quality;
      Decision fc1 = impl.fc1_decision(layout, grasp, 0, fc1_quality);
      fc1.note = "the contacts lie on one line: decided by FC_Test_1 (torsion of soft contacts)";
      if (fc1.closure == Closure::force_closure) verdict.quality.q2 = sum / n;
      impl.finish(verdict, std::move(fc1), layout, grasp);
      return verdict;
    }
  }
  if (fc) {
    decision.closure = Closure::force_closure;
    decision.spanning_all = !spanning_known;
    verdict.quality.q2 = sum / n;
  } else if (!classified) {
    impl.classify_not_fc(decision, layout, grasp);
  }
  impl.finish(verdict, std::move(decision), layout, grasp);
  return verdict;
}

namespace {

/// returns a note when a floating-point decider disagrees with the exact verdict.
std::string disagreement_note(const char* method, Closure floating, Closure exact) {
  if (floating == exact) return {};
  return std::string(method) + " in floating point says " + std::string(closure_name(floating)) +
         "; the exact verdict is " + std::string(closure_name(exact));
}

}  // namespace

Verdict Spatial_checker::ray_shooting(const Grasp_3& grasp) {
  Impl& impl = *m_impl;
  validate(grasp, impl.options);
  const Layout layout = lay_out(grasp, impl.options);
  Verdict verdict = impl.start(Method::rayshoot);
  const detail::Ray_shooting_result rays = detail::shoot_ray(layout.wrenches, impl.glpk, {false, impl.options.tolerance});
  if (rays.rank < 6) verdict.note = "flat wrench set (numerical rank " + std::to_string(rays.rank) + " < 6)";
  Decision decision;
  if (impl.options.certified) {
    decision = impl.exact_decision(layout, grasp);
    decision.note = disagreement_note("ray shooting", rays.closure, decision.closure);
  } else {
    decision.closure = rays.closure;
    decision.spanning_all = true;
  }
  if (!decision.unresisted && decision.closure != Closure::force_closure && rays.separating_normal.size() == 6)
    decision.unresisted = -detail::grasp_units_normal(rays.separating_normal, grasp.r_max);
  impl.finish(verdict, std::move(decision), layout, grasp);
  return verdict;
}

namespace {

/// The Linf grasp wrench space's points: one primitive wrench or nothing per contact, summed.
Eigen::MatrixXd minkowski_points(const Layout& layout, int contacts) {
  std::vector<std::vector<int>> columns_of(contacts);
  for (std::size_t j = 0; j < layout.sources.size(); ++j) columns_of[layout.sources[j].contact].push_back(static_cast<int>(j));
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
  const double tolerance = impl.options.tolerance;

  // Qhull fails on a flat point set: detect it first (numerical affine rank of the wrenches).
  const Eigen::MatrixXd centred = layout.wrenches.colwise() - layout.wrenches.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
  const Eigen::VectorXd& singular = svd.singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < singular.size(); ++i)
    if (singular[i] > tolerance * singular[0] && singular[i] > 0.0) ++rank;
  std::optional<detail::Qhull_ball> l1;
  Closure floating = Closure::not_in_equilibrium;
  if (rank < 6) {
    verdict.note = "flat wrench set (numerical affine rank " + std::to_string(rank) + " < 6): no hull interior, Qhull not run";
    verdict.quality.volume = 0.0;
  } else {
    l1 = detail::qhull_ball(layout.wrenches);
    if (!l1->ok) {
      verdict.note = l1->error + "; no hull measures";
      l1.reset();
    } else {
      verdict.quality.r_ball_l1 = l1->r_ball;
      verdict.quality.volume = l1->volume;
      floating = l1->r_ball > tolerance ? Closure::force_closure
                 : l1->r_ball >= -tolerance ? Closure::marginal
                                            : Closure::not_in_equilibrium;
      const int contacts = static_cast<int>(grasp.contacts.size());
      if (impl.options.compute_linf) {
        double points = 1.0;
        for (int i = 0; i < contacts; ++i) {
          long own = 0;
          for (const Primitive_wrench_3& w : layout.sources) own += w.contact == i;
          points *= static_cast<double>(own) + 1.0;
        }
        if (points <= static_cast<double>(impl.options.linf_max_points)) {
          const detail::Qhull_ball linf = detail::qhull_ball(minkowski_points(layout, contacts));
          if (linf.ok) verdict.quality.r_ball_linf = linf.r_ball;
        }
      }
    }
  }
  Decision decision;
  if (impl.options.certified || !l1) {
    // Without a hull the floating-point verdict would be a guess: the exact decision always.
    decision = impl.exact_decision(layout, grasp);
    decision.note = l1 ? disagreement_note("the Qhull hull", floating, decision.closure) : std::string();
  } else {
    decision.closure = floating;
    decision.spanning_all = true;
  }
  if (decision.closure == Closure::marginal && rank < 6) verdict.quality.r_ball_l1 = 0.0;
  if (!decision.unresisted && decision.closure != Closure::force_closure && l1 && floating != Closure::force_closure)
    decision.unresisted = -detail::grasp_units_normal(l1->worst_normal, grasp.r_max);
  impl.finish(verdict, std::move(decision), layout, grasp);
  return verdict;
}

Verdict Spatial_checker::check(const Grasp_3& grasp, Method method) {
  switch (method) {
    case Method::fc1: return fc1(grasp);
    case Method::fc2: return fc2(grasp);
    case Method::rayshoot: return ray_shooting(grasp);
    case Method::hull: return hull(grasp);
    default: throw Error("spatial check: " + std::string(method_name(method)) + " is a planar method");
  }
}

Verdict check_spatial(const Grasp_3& grasp, Method method, const Spatial_options& options) {
  return Spatial_checker(options).check(grasp, method);
}

}  // namespace poinsot
