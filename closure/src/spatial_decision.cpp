// FC_Test_1's decision (SPEC 3, Proposition 4.3; SPEC 9): test (i) at a contact, then test
// (ii), then, for a grasp that is not FC, marginal or not in equilibrium.
#include "spatial_decision.h"

#include <span>
#include <string>

namespace poinsot::detail {

std::string Spatial_decider::not_spanning_note(int k) const {
  const std::string contact = "contact " + std::to_string(k);
  return m_options.certified ? "the LP at " + contact + " is infeasible: the wrenches do not positively span R^6"
                             : "the forces through " + contact + " do not positively span R^3";
}

Decision Spatial_decider::fc1_decision(const Spatial_layout& layout, const Grasp_3& grasp, int k, Quality& quality,
                                       bool exact_only) {
  Decision decision;
  Span_at& span = m_span;  // (a retry with `exact_only` below starts it afresh)
  forces_span_at(layout, k, span, exact_only);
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
    decision.note += std::string(decision.note.empty() ? "" : "; ") + "contact " + std::to_string(k) +
                     " is frictionless: four LPs show the forces through it span R^3";
  if (!fc) {
    if (decision.note.empty())
      decision.note = "the torques about contact " + std::to_string(k) + " do not positively span R^3";
    if (separator) {
      Eigen::VectorXd y = Eigen::VectorXd::Zero(6);
      y.tail(3) = *separator;
      decision.unresisted = unresisted_about_origin(y, layout.points[k], grasp.origin);
    }
    classify_not_fc(decision, layout, grasp);
    return decision;
  }
  decision.closure = Closure::force_closure;
  // The optimum of the quality LP: floating point, or CGAL's exact LP's when it decided alone
  // (FC by less than floating point resolves); absent only if neither measured it.
  if (std::isfinite(span.objective)) quality.q1 = span.objective;
  // The torque columns with a positive null combination that span R^3, the LP's support and
  // the contact's own pyramid: their forces through c_k and torques both span (Prop. 4.3).
  if (span.support_known)
    decision.spanning.insert(decision.spanning.end(), span.support.begin(), span.support.end());
  else
    decision.spanning_all = true;
  const std::span<const int> own_edges = layout.own_edges(k);
  decision.spanning.insert(decision.spanning.end(), own_edges.begin(), own_edges.end());
  return decision;
}

Decision Spatial_decider::exact_decision(const Spatial_layout& layout, const Grasp_3& grasp) {
  Quality unused;
  return fc1_decision(layout, grasp, 0, unused);
}

}  // namespace poinsot::detail
