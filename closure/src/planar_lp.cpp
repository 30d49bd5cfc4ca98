/// The planar central-axis LP variant (SPEC 2, eq. 3.9-3.10) with GLPK; exact moment signs;
/// the exact hull for what the LP cannot tell.

#include "lp_solver.h"
#include "planar_exact_wrenches.h"
#include "planar_grasp_validation.h"
#include "planar_hull_exact.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/geometry/friction_cone.h>
#include <poinsot/geometry/wrench.h>

#include <poinsot/geometry/error.h>

#include <optional>
#include <string>
#include <vector>

namespace poinsot {
namespace {

/// The unit cone edges of every contact in `cone_edges` order, with their contact.
struct Unit_edge {
  int contact = 0;
  Vector2 direction;
};

std::vector<Unit_edge> unit_edges(const Grasp_2& grasp) {
  std::vector<Unit_edge> edges;
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
    const Cone_edges_2 cone = unit_cone_edges(grasp.contacts[i]);
    for (int j = 0; j < cone.count; ++j) edges.push_back({static_cast<int>(i), cone.edges[j]});
  }
  return edges;
}

/// The planar wrench of a force `force` applied at `point`, torque about `o` (grasp units).
Vector3 wrench_at(const Vector2& point, const Vector2& force, const Vector2& origin) {
  return {force.x(), force.y(), cross(point - origin, force)};
}

/// The LP of eq. 3.10 at contact k.
detail::Lp_problem contact_problem(const Grasp_2& grasp, const std::vector<Unit_edge>& edges, int k) {
  const Eigen::Index count = static_cast<Eigen::Index>(edges.size());
  const Vector2& c_k = grasp.contacts[k].point;
  Eigen::MatrixXd A(3, count);
  Eigen::VectorXd objective(count);
  const double own_weight = static_cast<double>(grasp.contacts.size());
  for (Eigen::Index column = 0; column < count; ++column) {
    const Unit_edge& edge = edges[column];
    const bool own = edge.contact == k;
    const Vector2 lever = (grasp.contacts[edge.contact].point - c_k) / grasp.r_max;
    A(0, column) = edge.direction.x();
    A(1, column) = edge.direction.y();
    A(2, column) = own ? 0.0 : cross(lever, edge.direction);
    objective[column] = own ? own_weight : 1.0;
  }
  Eigen::VectorXd b(3);
  b << -unit_normal(grasp.contacts[k]), 0.0;
  return detail::Lp_problem::standard_form(std::move(A), b, std::move(objective));
}

/// Moment signs of the exact cone edges about `about`: (some positive, some negative).
std::pair<bool, bool> moment_signs(const Grasp_2& grasp, const std::vector<detail::Exact_cone_edge>& edges,
                                   const Vector2& about, int* positive_edge = nullptr, int* negative_edge = nullptr) {
  bool positive = false, negative = false;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const CGAL::Sign sign = detail::exact_moment_sign(grasp.contacts[edges[e].contact].point, edges[e], about);
    if (sign == CGAL::POSITIVE && !positive) {
      positive = true;
      if (positive_edge) *positive_edge = static_cast<int>(e);
    }
    if (sign == CGAL::NEGATIVE && !negative) {
      negative = true;
      if (negative_edge) *negative_edge = static_cast<int>(e);
    }
  }
  return {positive, negative};
}

/// The forces through contact k that a feasible LP at k proves to be in the wrench cone:
/// k's own cone edges and `-z_k` (grasp units).
void append_forces_through(const Grasp_2& grasp, const std::vector<Unit_edge>& edges, int k,
                           std::vector<Vector3>& spanning) {
  const Vector2& c_k = grasp.contacts[k].point;
  for (const Unit_edge& edge : edges)
    if (edge.contact == k) spanning.push_back(wrench_at(c_k, edge.direction, grasp.origin));
  spanning.push_back(wrench_at(c_k, -unit_normal(grasp.contacts[k]), grasp.origin));
}

/// Completes a non-FC verdict (or a rule that cannot apply) from the exact hull.
void apply_hull(const detail::Exact_hull_decision& decision, Verdict& verdict, Planar_wrench_certificate& certificate) {
  verdict.closure = decision.closure;
  if (decision.closure != Closure::force_closure) certificate.unresisted_wrench = -decision.separating_normal;
}

}  // namespace

struct Planar_lp_checker::Impl {
  detail::Lp_solver solver;
};

Planar_lp_checker::Planar_lp_checker(Planar_lp_options options)
    : m_options(options), m_impl(std::make_unique<Impl>()) {}
Planar_lp_checker::~Planar_lp_checker() = default;
Planar_lp_checker::Planar_lp_checker(Planar_lp_checker&&) noexcept = default;
Planar_lp_checker& Planar_lp_checker::operator=(Planar_lp_checker&&) noexcept = default;

Verdict check_lp(const Grasp_2& grasp, const Planar_lp_options& options) { return Planar_lp_checker(options).check(grasp); }

Verdict Planar_lp_checker::check(const Grasp_2& grasp) {
  const Planar_lp_options& options = m_options;
  detail::validate_planar_grasp(grasp, "lp");
  const std::vector<Unit_edge> edges = unit_edges(grasp);
  const std::vector<detail::Exact_cone_edge> exact_edges = detail::exact_cone_edges(grasp);
  const int n = static_cast<int>(grasp.contacts.size());
  std::vector<int> frictional;
  for (int i = 0; i < n; ++i)
    if (grasp.contacts[i].mu > 0.0) frictional.push_back(i);

  Verdict verdict;
  verdict.method = Method::lp;
  verdict.exact = false;
  verdict.tolerance = options.tolerance;
  Planar_wrench_certificate& certificate = verdict.certificate.emplace<Planar_wrench_certificate>();
  const detail::Lp_options lp_options{options.exact, options.tolerance};
  detail::Lp_solver& solver = m_impl->solver;

  // The LP at each contact, solved on demand: optimum, or nullopt when infeasible.
  std::vector<std::optional<std::optional<double>>> solved(n);
  auto optimum_at = [&](int k) -> std::optional<double> {
    if (!solved[k]) {
      const detail::Lp_result result = solver.solve(contact_problem(grasp, edges, k), lp_options);
      if (result.status == detail::Lp_status::failed) throw Solver_failure("lp: GLPK failed at contact " + std::to_string(k));
      solved[k] = result.status == detail::Lp_status::optimal ? std::optional<double>(result.objective) : std::nullopt;
    }
    return *solved[k];
  };

  bool decided = false, force_closure = false;
  if (options.rule == Planar_lp_rule::proposition_3_2) {
    if (!frictional.empty()) {
      const int k = frictional.front();
      const auto [positive_o, negative_o] = moment_signs(grasp, exact_edges, grasp.origin);
      int positive_edge = -1, negative_edge = -1;
      const auto [positive_k, negative_k] =
          moment_signs(grasp, exact_edges, grasp.contacts[k].point, &positive_edge, &negative_edge);
      decided = true;
      force_closure = positive_o && negative_o && positive_k && negative_k && optimum_at(k).has_value();
      if (force_closure) {
        append_forces_through(grasp, edges, k, certificate.spanning);
        for (int e : {positive_edge, negative_edge})
          certificate.spanning.push_back(
              wrench_at(grasp.contacts[edges[e].contact].point, edges[e].direction, grasp.origin));
      }
    }
  } else {
    bool distinct = false;
    for (std::size_t a = 0; a < frictional.size() && !distinct; ++a)
      for (std::size_t b = a + 1; b < frictional.size() && !distinct; ++b)
        distinct = grasp.contacts[frictional[a]].point != grasp.contacts[frictional[b]].point;
    if (distinct) {
      decided = true;
      int first_feasible = -1;
      for (int k : frictional) {
        if (!optimum_at(k)) continue;
        if (first_feasible < 0) {
          first_feasible = k;
        } else if (grasp.contacts[k].point != grasp.contacts[first_feasible].point) {
          force_closure = true;
          append_forces_through(grasp, edges, first_feasible, certificate.spanning);
          append_forces_through(grasp, edges, k, certificate.spanning);
          break;
        }
      }
    }
  }

  if (!decided) {
    // No rule applies (too few contacts with friction): the exact hull decides.
    const detail::Exact_hull_decision decision = detail::decide_planar_hull(grasp);
    apply_hull(decision, verdict, certificate);
    verdict.exact = true;
    verdict.tolerance = 0.0;
    verdict.note = "frictionless contacts: the LP alone cannot decide; decided by the exact hull";
    if (decision.closure == Closure::force_closure)
      for (int edge : decision.vertex_edges)
        certificate.spanning.push_back(
            wrench_at(grasp.contacts[edges[edge].contact].point, edges[edge].direction, grasp.origin));
    force_closure = decision.closure == Closure::force_closure;
  } else if (force_closure) {
    verdict.closure = Closure::force_closure;
  } else {
    const detail::Exact_hull_decision decision = detail::decide_planar_hull(grasp);
    apply_hull(decision, verdict, certificate);
    if (decision.closure == Closure::force_closure) {
      // Only near the threshold, where GLPK's tolerance decided otherwise than exact arithmetic.
      verdict.closure = Closure::marginal;
      certificate.unresisted_wrench.reset();
      verdict.note = "the LP found no closure but the exact hull does: within the LP tolerance of marginal";
    }
  }

  if (force_closure && options.compute_quality) {
    double sum = 0.0;
    int feasible = 0;
    for (int k : frictional)
      if (const std::optional<double> optimum = optimum_at(k)) sum += *optimum, ++feasible;
    if (feasible > 0) verdict.quality.lp_mean = sum / feasible;
  }
  return verdict;
}

}  // namespace poinsot
