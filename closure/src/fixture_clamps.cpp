/// \file fixture_clamps.cpp
/// Clamp planning (SPEC 11): the smallest fixed clamp preloads for which every external load
/// is resisted by non-negative locator reactions (an LP), or the load no clamp force can
/// resist and the motion it drives the part along (the Farkas alternative).

#include "fixture_common.h"
#include "lp_solver.h"

#include <poinsot/closure/fixture.h>
#include <poinsot/geometry/error.h>

#include <cmath>
#include <limits>
#include <string>

namespace poinsot {

using namespace fixture_detail;

template <int D>
Eigen::VectorXd load_wrench(const Fixture_load<D>& load, const Eigen::Matrix<double, D, 1>& origin) {
  Eigen::VectorXd wrench(static_cast<Eigen::Index>(twist_size<D>));
  const Vector<D> r = load.point - origin;
  wrench.head<D>() = load.force;
  if constexpr (D == 2) {
    wrench[2] = r.x() * load.force.y() - r.y() * load.force.x() + load.torque[0];
  } else {
    wrench.tail<3>() = r.cross(load.force) + load.torque;
  }
  return wrench;
}

template <int D>
Fixture_load<D> gravity_load(double mass, const Eigen::Matrix<double, D, 1>& centre_of_mass,
                             const Eigen::Matrix<double, D, 1>& acceleration) {
  Fixture_load<D> load;
  load.name = "gravity";
  load.force = mass * acceleration;
  load.point = centre_of_mass;
  return load;
}

namespace {

/// returns a motion along which `wrench` does positive work while every contact opens or
/// slides (see `opening_motion`), or nothing when the contacts can resist the wrench with some
/// non-negative forces (Farkas).
template <int D>
std::optional<Part_motion> escape_motion(const Fixture_layout<D>& layout, const Eigen::VectorXd& scaled_wrench,
                                         double scale) {
  std::vector<std::size_t> every(layout.contacts.size());
  for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
  return opening_motion<D>(floating_rows<D>(layout, every, true, scale), scaled_wrench, scale, layout.origin);
}

}  // namespace

template <int D>
Clamp_plan plan_clamps(const Fixture_layout<D>& layout, const std::vector<Fixture_load<D>>& loads,
                       const Clamp_limits& limits) {
  validate_layout<D>(layout);
  if (!(limits.clamp_force >= 0.0)) throw Error("fixture: the clamp force limit must be >= 0");
  if (!(limits.locator_reaction >= 0.0)) throw Error("fixture: the locator reaction limit must be >= 0");
  for (std::size_t l = 0; l < loads.size(); ++l)
    if (!loads[l].force.allFinite() || !loads[l].point.allFinite() || !loads[l].torque.allFinite())
      throw Error("fixture: loads[" + std::to_string(l) + "] has a coordinate that is not finite");
  const std::vector<std::size_t> locators = contacts_with_role<D>(layout, Fixture_role::locator);
  const std::vector<std::size_t> clamps = contacts_with_role<D>(layout, Fixture_role::clamp);
  const double scale = rotation_scale<D>(layout);
  const Eigen::MatrixXd locator_rows = floating_rows<D>(layout, locators, true, scale);
  const Eigen::MatrixXd clamp_rows = floating_rows<D>(layout, clamps, true, scale);
  auto scaled_wrench = [&](const Fixture_load<D>& load) {
    Eigen::VectorXd wrench = load_wrench<D>(load, layout.origin);
    wrench.tail<twist_size<D> - D>() /= scale;
    return wrench;
  };

  Clamp_plan plan;
  plan.forces.assign(clamps.size(), 0.0);
  if (loads.empty()) {
    plan.feasible = true;
    return plan;
  }
  // Columns: the clamp preloads, then each load's locator reactions; rows: each load's
  // equilibrium, sum_j c_j g_j + sum_i lambda_li g_i = -w_l (torque rows divided by `scale`).
  const Eigen::Index d = static_cast<Eigen::Index>(twist_size<D>);
  const Eigen::Index nc = static_cast<Eigen::Index>(clamps.size()), nl = static_cast<Eigen::Index>(locators.size());
  const Eigen::Index load_count = static_cast<Eigen::Index>(loads.size());
  detail::Lp_problem problem;
  problem.A = Eigen::MatrixXd::Zero(d * load_count, nc + nl * load_count);
  problem.row_lower.resize(d * load_count);
  for (Eigen::Index l = 0; l < load_count; ++l) {
    problem.A.block(l * d, 0, d, nc) = clamp_rows.transpose();
    problem.A.block(l * d, nc + l * nl, d, nl) = locator_rows.transpose();
    problem.row_lower.segment(l * d, d) = -scaled_wrench(loads[static_cast<std::size_t>(l)]);
  }
  problem.row_upper = problem.row_lower;
  problem.column_lower = Eigen::VectorXd::Zero(problem.A.cols());
  problem.column_upper.resize(problem.A.cols());
  problem.column_upper.head(nc).setConstant(limits.clamp_force);
  problem.column_upper.tail(nl * load_count).setConstant(limits.locator_reaction);
  problem.objective = Eigen::VectorXd::Zero(problem.A.cols());
  problem.objective.head(nc).setOnes();
  detail::Lp_solver solver;
  const detail::Lp_result result = solver.solve(problem);
  if (result.status == detail::Lp_status::failed) throw Solver_failure("fixture: GLPK failed on the clamp LP");
  if (result.status == detail::Lp_status::optimal) {
    plan.feasible = true;
    for (Eigen::Index j = 0; j < nc; ++j) plan.forces[static_cast<std::size_t>(j)] = std::max(0.0, result.x[j]);
    for (Eigen::Index l = 0; l < load_count; ++l) {
      std::vector<double> reactions(static_cast<std::size_t>(nl));
      for (Eigen::Index i = 0; i < nl; ++i) reactions[static_cast<std::size_t>(i)] = std::max(0.0, result.x[nc + l * nl + i]);
      plan.reactions.push_back(std::move(reactions));
    }
    for (const double force : plan.forces) plan.total_force += force;
    return plan;
  }
  // Infeasible: a load the contacts cannot resist at all, or the limits / one preload for all.
  for (std::size_t l = 0; l < loads.size(); ++l) {
    if (std::optional<Part_motion> motion = escape_motion<D>(layout, scaled_wrench(loads[l]), scale)) {
      plan.unresisted_load = l;
      plan.escape_motion = std::move(motion);
      plan.reason = "no clamp force resists load " + std::to_string(l) +
                    (loads[l].name.empty() ? std::string() : " (" + loads[l].name + ")") +
                    ": it drives the part along a motion that opens or slides every contact";
      return plan;
    }
  }
  const bool limited = std::isfinite(limits.clamp_force) || std::isfinite(limits.locator_reaction);
  plan.reason = limited ? "each load alone can be resisted, but not within the clamp force and locator reaction limits"
                        : "each load alone can be resisted, but no single set of clamp preloads resists every load";
  return plan;
}

template Eigen::VectorXd load_wrench<2>(const Fixture_load<2>&, const Eigen::Matrix<double, 2, 1>&);
template Eigen::VectorXd load_wrench<3>(const Fixture_load<3>&, const Eigen::Matrix<double, 3, 1>&);
template Fixture_load<2> gravity_load<2>(double, const Eigen::Matrix<double, 2, 1>&, const Eigen::Matrix<double, 2, 1>&);
template Fixture_load<3> gravity_load<3>(double, const Eigen::Matrix<double, 3, 1>&, const Eigen::Matrix<double, 3, 1>&);
template Clamp_plan plan_clamps<2>(const Fixture_layout<2>&, const std::vector<Fixture_load<2>>&, const Clamp_limits&);
template Clamp_plan plan_clamps<3>(const Fixture_layout<3>&, const std::vector<Fixture_load<3>>&, const Clamp_limits&);

}  // namespace poinsot
