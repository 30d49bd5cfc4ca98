// Spatial force closure by ray shooting and by the Qhull hull (SPEC 3, 7): floating-point
// deciders whose verdict, when certified, is FC_Test_1's exact decision (spatial_decision.h),
// with a note when they disagree.
#include "ray_shooting.h"
#include "spatial_checker_impl.h"
#include "spatial_hull.h"

#include <poinsot/closure/spatial.h>

#include <Eigen/SVD>

#include <optional>
#include <string>
#include <vector>

namespace poinsot {

Verdict Spatial_checker::ray_shooting(const Grasp_3& grasp) {
  Impl& impl = *m_impl;
  impl.validate(grasp);
  const detail::Spatial_layout& layout = impl.lay_out(grasp);
  Verdict verdict = impl.start(Method::rayshoot);
  const detail::Ray_shooting_result rays =
      detail::shoot_ray(layout.wrenches, impl.decider.lp().glpk(), {false, impl.options.tolerance});
  if (rays.rank < 6) verdict.note = "flat wrench set (numerical rank " + std::to_string(rays.rank) + " < 6)";
  detail::Decision decision;
  if (impl.options.certified) {
    decision = impl.decider.exact_decision(layout, grasp);
    decision.note = detail::disagreement_note("ray shooting", rays.closure, decision.closure);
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
Eigen::MatrixXd minkowski_points(const detail::Spatial_layout& layout, int contacts) {
  std::vector<std::vector<int>> columns_of(contacts);
  for (std::size_t j = 0; j < layout.sources.size(); ++j)
    columns_of[layout.sources[j].contact].push_back(static_cast<int>(j));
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
  impl.validate(grasp);
  const detail::Spatial_layout& layout = impl.lay_out(grasp);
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
    verdict.note =
        "flat wrench set (numerical affine rank " + std::to_string(rank) + " < 6): no hull interior, Qhull not run";
    verdict.quality.volume = 0.0;
  } else {
    l1 = detail::qhull_ball(layout.wrenches);
    if (!l1->ok) {
      verdict.note = l1->error + "; no hull measures";
      l1.reset();
    } else {
      verdict.quality.r_ball_l1 = l1->r_ball;
      verdict.quality.volume = l1->volume;
      floating = l1->r_ball > tolerance     ? Closure::force_closure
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
  detail::Decision decision;
  if (impl.options.certified || !l1) {
    // Without a hull the floating-point verdict would be a guess: the exact decision always.
    decision = impl.decider.exact_decision(layout, grasp);
    decision.note = l1 ? detail::disagreement_note("the Qhull hull", floating, decision.closure) : std::string();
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

}  // namespace poinsot
