// Marginal or not in equilibrium (SPEC 1, 9): the equilibrium LP of a grasp that the spatial
// test found not FC, certified exactly unless the options ask for floating point.
#include "spatial_decision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace poinsot::detail {

void Spatial_decider::classify_not_fc(Decision& decision, const Spatial_layout& layout, const Grasp_3& grasp,
                                      const std::optional<Eigen::VectorXd>& hint) {
  if (hint && classify_by_separator(decision, layout, grasp, *hint)) return;
  const Eigen::Index columns = layout.wrenches.cols();
  Lp_workspace& lp = m_equilibrium_lp;
  lp.A.resize(7, columns);
  lp.A.topRows(6) = layout.lp_wrenches;
  lp.A.row(6).setOnes();
  lp.b.setZero(7);
  lp.b[6] = 1.0;
  lp.c.setZero(columns);
  const Lp_answer& answer = m_lp.solve(lp);
  const bool has_separator = answer.solved && !answer.feasible && answer.farkas.size() == 7;
  if (!m_options.certified) {
    decision.closure = answer.feasible ? Closure::marginal : Closure::not_in_equilibrium;
  } else if (has_separator &&
             separates_strictly(layout.sources, grasp.origin, layout.torque_scale, answer.farkas.head(6))) {
    decision.closure = Closure::not_in_equilibrium;
  } else {
    const Exact_system system{layout.sources, grasp.origin, true, lp.b, 0.0, layout.torque_scale};
    const bool feasible =
        answer.solved && answer.feasible && !answer.basis.empty() && is_feasible_basis(system, answer.basis);
    decision.closure = feasible || m_lp.exactly_feasible(system) ? Closure::marginal : Closure::not_in_equilibrium;
  }
  if (decision.closure == Closure::not_in_equilibrium && has_separator && !decision.unresisted)
    decision.unresisted =
        unresisted_about_origin(grasp_units_separator(answer.farkas.head(6), layout), grasp.origin, grasp.origin);
}

std::optional<Eigen::VectorXd> Spatial_decider::separator_hint(const Span_at& span, const Spatial_layout& layout, int k,
                                                               const Grasp_3& grasp) {
  Eigen::VectorXd y;
  if (span.farkas)
    y = *span.farkas;
  else if (span.pending.farkas.size() == 6)
    y = grasp_units_separator(span.pending.farkas, layout);
  else
    return std::nullopt;
  Eigen::VectorXd about_origin = unresisted_about_origin(y, layout.points[k], grasp.origin);
  about_origin.tail(3) /= layout.torque_scale;
  return about_origin;
}

/// The equilibrium question with a separator `y` in hand (`y . w >= 0` for every wrench, in
/// floating point): a null combination can only use the wrenches on the hyperplane, so the
/// equilibrium LP runs on those few columns. Infeasible there, its separator tilts `y` into
/// one that is strictly positive on every wrench, proven by intervals; feasible, its basis is
/// certified. Returns false when anything is not certified (the full LP then decides).
bool Spatial_decider::classify_by_separator(Decision& decision, const Spatial_layout& layout, const Grasp_3& grasp,
                                            const Eigen::VectorXd& y) {
  const Eigen::RowVectorXd values = y.transpose() * layout.lp_wrenches;
  const double y_norm = y.norm();
  std::vector<int> tight;
  double least_slack = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < values.size(); ++j) {
    const double scale = 1e-9 * y_norm * layout.lp_wrenches.col(j).norm();
    if (values[j] < -scale) return false;  // not a separator after all
    if (values[j] <= scale)
      tight.push_back(static_cast<int>(j));
    else
      least_slack = std::min(least_slack, values[j]);
  }
  Eigen::VectorXd separator = y;
  if (!tight.empty()) {
    const Eigen::Index count = static_cast<Eigen::Index>(tight.size());
    m_tight_lp.A.resize(7, count);
    for (Eigen::Index t = 0; t < count; ++t) m_tight_lp.A.col(t) << layout.lp_wrenches.col(tight[t]), 1.0;
    m_tight_lp.b = Eigen::VectorXd::Zero(7);
    m_tight_lp.b[6] = 1.0;
    m_tight_lp.c = Eigen::VectorXd::Zero(count);
    const Lp_answer& answer = m_lp.solve(m_tight_lp);
    if (!answer.solved) return false;
    if (answer.feasible) {
      if (m_options.certified) {
        std::vector<Primitive_wrench_3> subset;
        for (int j : tight) subset.push_back(layout.sources[j]);
        const Exact_system system{subset, grasp.origin, true, m_tight_lp.b, 0.0, layout.torque_scale};
        if (answer.basis.empty() || !is_feasible_basis(system, answer.basis)) return false;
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
  if (m_options.certified && !separates_strictly(layout.sources, grasp.origin, layout.torque_scale, separator))
    return false;
  decision.closure = Closure::not_in_equilibrium;
  if (!decision.unresisted) {
    Eigen::VectorXd in_grasp_units = separator;
    in_grasp_units.tail(3) *= layout.torque_scale;
    decision.unresisted = unresisted_about_origin(in_grasp_units, grasp.origin, grasp.origin);
  }
  return true;
}

}  // namespace poinsot::detail
