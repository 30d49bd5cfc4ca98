// Test (i) of FC_Test_1 (SPEC 3, Proposition 4.3) at a contact c_k: the LPs whose
// feasibility shows that the forces through c_k positively span R^3, certified exactly
// (SPEC 9, spatial_certify.h) unless the options ask for floating point.
#include "spatial_decision.h"
#include "spatial_exact.h"

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/friction_cone.h>

#include <cmath>
#include <limits>
#include <utility>

namespace poinsot::detail {

/// sets the LP at c_k into the workspace: forces and torques about c_k (times the layout's
/// torque scale).
void Spatial_decider::set_lp_at(const Spatial_layout& layout, int k) {
  const Eigen::Index columns = static_cast<Eigen::Index>(layout.sources.size());
  m_contact_lp.A.resize(6, columns);
  for (Eigen::Index j = 0; j < columns; ++j) {
    const Primitive_wrench_3& w = layout.sources[j];
    const Vector3 torque = (w.point - layout.points[k]).cross(w.force) + w.pitch * w.force;
    m_contact_lp.A.col(j) << w.force, layout.torque_scale * torque;
  }
  m_contact_lp.c.setOnes(columns);
  m_contact_lp.b.resize(6);
  m_edge_sum.setZero(6);
  for (Eigen::Index j = 0; j < columns; ++j)
    if (layout.sources[j].pitch == 0.0 && layout.sources[j].direction == layout.sources[j].force)
      m_edge_sum += m_contact_lp.A.col(j);
}

/// one LP at c_k with force right-hand side `force`; merges its support into `span`. With
/// `exact_only` CGAL's exact LP decides directly.
bool Spatial_decider::forces_reach(const Spatial_layout& layout, int k, const Vector3& force, Span_at& span, bool first,
                                   bool exact_only) {
  m_contact_lp.b << force, 0.0, 0.0, 0.0;
  const double shift = m_options.certified ? certification_shift : 0.0;
  const Exact_system system{layout.sources, layout.points[k], false, m_contact_lp.b, shift, layout.torque_scale};
  // The exact LP decides alone; for the quality LP (b = -zhat_k) it also gives the optimum.
  auto exactly = [&] {
    if (!first) return m_lp.exactly_feasible(system);
    const std::optional<double> optimum = m_lp.exact_optimum(system);
    if (optimum) span.objective = *optimum;
    return optimum.has_value();
  };
  if (exact_only) {
    span.support_known = false;
    return exactly();
  }
  if (shift != 0.0) m_contact_lp.b -= shift * m_edge_sum;
  const Lp_answer& answer = m_lp.solve(m_contact_lp);
  const double objective = answer.objective + shift * static_cast<double>(layout.pyramid_edges);
  if (first) span.objective = answer.solved ? objective : std::numeric_limits<double>::quiet_NaN();
  std::vector<int>& support = m_support;
  support.clear();
  if (!answer.solved) {
    if (!exactly()) return false;
    span.support_known = false;
    return true;
  }
  if (!m_options.certified) {
    if (!answer.feasible) {
      if (answer.farkas.size() == 6) span.farkas = grasp_units_separator(answer.farkas, layout);
      return false;
    }
    for (Eigen::Index j = 0; j < answer.x.size(); ++j)
      if (answer.x[j] > m_options.tolerance) support.push_back(static_cast<int>(j));
  } else if (!answer.feasible) {
    span.settled = false;
    span.pending = answer;
    span.pending.objective = objective;
    span.pending_system = system;
    return false;
  } else if (answer.basis.empty() || !is_feasible_basis(system, answer.basis, &support)) {
    // Near the boundary the shift can make the LP infeasible although the unshifted one is
    // not: the same basis solved for b itself (its positive columns are then the support).
    Exact_system unshifted = system;
    unshifted.shift = 0.0;
    support.clear();
    if (answer.basis.empty() || !is_feasible_basis(unshifted, answer.basis, &support)) {
      if (!m_lp.exactly_feasible(system)) return false;
      span.support_known = false;
    }
  }
  span.support.insert(span.support.end(), support.begin(), support.end());
  return true;
}

bool Spatial_decider::prove_not_spanning(Span_at& span, const Spatial_layout& layout) {
  if (span.settled) return !span.spans;
  span.settled = true;
  Eigen::VectorXd y;
  if (!span.pending.basis.empty() && proves_infeasible(*span.pending_system, span.pending.basis, &y)) {
    span.farkas = grasp_units_separator(y, layout);
    return true;
  }
  return !m_lp.exactly_feasible(*span.pending_system);
}

void Spatial_decider::forces_span_at(const Spatial_layout& layout, int k, Span_at& span, bool exact_only) {
  set_lp_at(layout, k);
  span.reset();
  if (!forces_reach(layout, k, -layout.zhat[k], span, true, exact_only)) return;
  // Proposition 4.3's single LP suffices when zhat_k is strictly inside the contact's own
  // pyramid (its edges have no torque about c_k); that is an exact test on the edges.
  std::vector<Vector3>& edges = m_edges;
  edges.clear();
  if (m_options.certified)
    for (int j : layout.own_edges(k)) edges.push_back(layout.sources[j].direction);
  if (layout.frictionless[k] || (m_options.certified && !strictly_inside_pyramid(edges, layout.zhat[k]))) {
    // The contact's own cone is (about) the ray zhat_k: -zhat_k alone does not make the
    // forces span R^3. The contact's first edge and these three directions positively span
    // R^3 (3 zhat + their sum = 0; checked exactly).
    const auto [t1, t2] = tangent_frame(layout.zhat[k]);
    const double root3 = std::sqrt(3.0);
    const Vector3 directions[3] = {-layout.zhat[k] + 2.0 * t1, -layout.zhat[k] - t1 + root3 * t2,
                                   -layout.zhat[k] - t1 - root3 * t2};
    if (m_options.certified && !positively_span_3(edges.front(), directions[0], directions[1], directions[2]))
      throw Solver_failure("spatial LP: the frictionless test directions do not span R^3 (normal too small?)");
    for (const Vector3& direction : directions)
      if (!forces_reach(layout, k, direction, span, false, exact_only)) return;
  }
  span.spans = true;
}

}  // namespace poinsot::detail
