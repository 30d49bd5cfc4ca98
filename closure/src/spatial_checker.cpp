// Spatial force closure (SPEC 3, 9): the checker's shared steps (validation, the verdict from
// a decision), FC_Test_1 and FC_Test_2, and the dispatch by method. The decisions themselves
// are spatial_decision.h's; ray shooting and the Qhull hull are in spatial_checker_floating.cpp.
#include "ray_shooting.h"
#include "spatial_checker_impl.h"
#include "spatial_exact.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

namespace poinsot {

void Spatial_checker::Impl::validate(const Grasp_3& grasp) const {
  validate_grasp(grasp, {});
  if (options.cone.edges < 3)
    throw Error("a friction pyramid needs at least 3 edges, got " + std::to_string(options.cone.edges));
  if (!std::isfinite(options.cone.phase)) throw Error("pyramid phase is not finite");
}

const detail::Spatial_layout& Spatial_checker::Impl::lay_out(const Grasp_3& grasp) {
  detail::lay_out(grasp, options, layout);
  return layout;
}

Verdict Spatial_checker::Impl::start(Method method) const {
  Verdict verdict;
  verdict.method = method;
  verdict.exact = options.certified;
  verdict.tolerance = options.certified ? 0.0 : options.tolerance;
  return verdict;
}

void Spatial_checker::Impl::finish(Verdict& verdict, detail::Decision decision, const detail::Spatial_layout& layout,
                                   const Grasp_3& grasp) {
  verdict.closure = decision.closure;
  if (!decision.note.empty()) verdict.note += std::string(verdict.note.empty() ? "" : "; ") + decision.note;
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
    for (int j : columns)
      certificate.spanning.push_back(detail::grasp_units_wrench(layout.wrenches.col(j), grasp.r_max));
  } else if (decision.unresisted) {
    certificate.unresisted_wrench = *decision.unresisted;
  } else {
    // No separator came out of the deciding LPs (an exact-LP fallback): ray shooting's.
    const detail::Ray_shooting_result rays =
        detail::shoot_ray(layout.wrenches, decider.lp().glpk(), {false, options.tolerance});
    if (rays.separating_normal.size() == 6)
      certificate.unresisted_wrench = -detail::grasp_units_normal(rays.separating_normal, grasp.r_max);
  }
}

std::string detail::disagreement_note(const char* method, Closure floating, Closure exact) {
  if (floating == exact) return {};
  return std::string(method) + " in floating point says " + std::string(closure_name(floating)) +
         "; the exact verdict is " + std::string(closure_name(exact));
}

Spatial_checker::Spatial_checker(Spatial_options options) : m_impl(std::make_unique<Impl>(options)) {}
Spatial_checker::~Spatial_checker() = default;
Spatial_checker::Spatial_checker(Spatial_checker&&) noexcept = default;
Spatial_checker& Spatial_checker::operator=(Spatial_checker&&) noexcept = default;

long Spatial_checker::exact_fallbacks() const { return m_impl->decider.lp().exact_fallbacks(); }

Verdict Spatial_checker::fc1(const Grasp_3& grasp) {
  Impl& impl = *m_impl;
  impl.validate(grasp);
  const detail::Spatial_layout& layout = impl.lay_out(grasp);
  Verdict verdict = impl.start(Method::fc1);
  detail::Decision decision = impl.decider.fc1_decision(layout, grasp, 0, verdict.quality);
  impl.finish(verdict, std::move(decision), layout, grasp);
  return verdict;
}

Verdict Spatial_checker::fc2(const Grasp_3& grasp) {
  Impl& impl = *m_impl;
  impl.validate(grasp);
  const detail::Spatial_layout& layout = impl.lay_out(grasp);
  Verdict verdict = impl.start(Method::fc2);
  const int n = static_cast<int>(grasp.contacts.size());
  detail::Decision decision;
  bool fc = true, spanning_known = true, classified = false;
  double sum = 0.0;
  for (int k = 0; k < n && fc; ++k) {
    detail::Span_at& span = impl.span;
    impl.decider.forces_span_at(layout, k, span);
    if (!span.spans && !span.settled) {
      // Not FC in floating point: not in equilibrium needs no further proof; marginal needs
      // this LP's infeasibility proven, and an LP that is feasible exactly is re-decided.
      impl.decider.classify_not_fc(decision, layout, grasp, impl.decider.separator_hint(span, layout, k, grasp));
      classified = true;
      if (decision.closure == Closure::marginal && !impl.decider.prove_not_spanning(span, layout)) {
        impl.decider.forces_span_at(layout, k, span, true);
        classified = false;
      }
    }
    if (!span.spans) {
      fc = false;
      decision.note = impl.decider.not_spanning_note(k);
      if (span.farkas && (!decision.unresisted || decision.closure == Closure::marginal))
        decision.unresisted = detail::unresisted_about_origin(*span.farkas, layout.points[k], grasp.origin);
      break;
    }
    sum += span.objective;
    // Forces through three non-collinear contacts span R^6 (Prop. 4.5): each LP's support and
    // the contact's own pyramid hold them.
    if (span.support_known)
      decision.spanning.insert(decision.spanning.end(), span.support.begin(), span.support.end());
    else
      spanning_known = false;
    const std::span<const int> own_edges = layout.own_edges(k);
    decision.spanning.insert(decision.spanning.end(), own_edges.begin(), own_edges.end());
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
      detail::Decision fc1 = impl.decider.fc1_decision(layout, grasp, 0, fc1_quality);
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
    impl.decider.classify_not_fc(decision, layout, grasp);
  }
  impl.finish(verdict, std::move(decision), layout, grasp);
  return verdict;
}

Verdict Spatial_checker::check(const Grasp_3& grasp, Method method) {
  switch (method) {
    case Method::fc1:
      return fc1(grasp);
    case Method::fc2:
      return fc2(grasp);
    case Method::rayshoot:
      return ray_shooting(grasp);
    case Method::hull:
      return hull(grasp);
    default:
      throw Error("spatial check: " + std::string(method_name(method)) + " is a planar method");
  }
}

Verdict check_spatial(const Grasp_3& grasp, Method method, const Spatial_options& options) {
  return Spatial_checker(options).check(grasp, method);
}

}  // namespace poinsot
