// Ray shooting (Liu 1999, Zheng & Qian 2005; SPEC 3): the dimension-generic core on 6D
// wrench sets (full, flat, boundary, outside, unbounded, mean at the origin) and the planar
// `check_ray_shooting` on SPEC 5's Trinkle rectangle and ellipse grasps against the exact hull.

#include "../../closure/src/ray_shooting.h"  // the private core, tested directly
#include "planar_baselines_test_grasps.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/geometry/error.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace poinsot {
namespace {

using test::antipodal;
using test::contact;
using test::ellipse_grasp;
using test::trinkle;

/// The 2d columns +-e_i of R^d, without the ones listed in `skip` (column indices).
Eigen::MatrixXd cross_polytope(int d, std::vector<int> skip = {}) {
  Eigen::MatrixXd all(d, 2 * d);
  all << Eigen::MatrixXd::Identity(d, d), -Eigen::MatrixXd::Identity(d, d);
  Eigen::MatrixXd kept(d, 2 * d - static_cast<int>(skip.size()));
  for (int j = 0, k = 0; j < 2 * d; ++j)
    if (std::find(skip.begin(), skip.end(), j) == skip.end()) kept.col(k++) = all.col(j);
  return kept;
}

void expect_separating(const Eigen::MatrixXd& wrenches, const detail::Ray_shooting_result& result, bool strict) {
  ASSERT_EQ(result.separating_normal.size(), wrenches.rows());
  EXPECT_NEAR(result.separating_normal.norm(), 1.0, 1e-12);
  const Eigen::VectorXd products = wrenches.transpose() * result.separating_normal;
  EXPECT_LE(products.maxCoeff(), 1e-9);
  if (strict) { EXPECT_LT(products.maxCoeff(), 0.0); }
}

TEST(ray_shooting_core, cross_polytope_in_6d_is_fc_with_the_mean_at_the_origin) {
  detail::Lp_solver solver;
  const detail::Ray_shooting_result result = detail::shoot_ray(cross_polytope(6), solver);
  EXPECT_EQ(result.closure, Closure::force_closure);
  EXPECT_EQ(result.rank, 6);
  EXPECT_EQ(result.value, 0.0);
  EXPECT_EQ(result.separating_normal.size(), 0);
}

TEST(ray_shooting_core, shifted_interior_point_goes_through_the_lp) {
  // Add e_1 twice: the mean moves off the origin, the origin stays strictly inside.
  Eigen::MatrixXd w(6, 14);
  w << cross_polytope(6), Eigen::VectorXd::Unit(6, 0), Eigen::VectorXd::Unit(6, 0);
  detail::Lp_solver solver;
  const detail::Ray_shooting_result result = detail::shoot_ray(w, solver);
  EXPECT_EQ(result.closure, Closure::force_closure);
  EXPECT_GT(result.value, 0.0);
  EXPECT_LT(result.value, 1.0);
}

TEST(ray_shooting_core, missing_direction_puts_the_origin_on_a_facet) {
  // Without -e_6 the origin is on the facet x_6 = 0 of the hull: marginal, unresisted e_6 ... i.e.
  // the normal -e_6 has w^T n <= 0 for all.
  const Eigen::MatrixXd w = cross_polytope(6, {11});
  detail::Lp_solver solver;
  const detail::Ray_shooting_result result = detail::shoot_ray(w, solver);
  EXPECT_EQ(result.closure, Closure::marginal);
  EXPECT_NEAR(result.value, 1.0, 1e-9);
  expect_separating(w, result, false);
  EXPECT_NEAR(result.separating_normal[5], -1.0, 1e-9);
}

TEST(ray_shooting_core, flat_set_containing_the_origin_is_marginal) {
  // +-e_1..e_5 in R^6: the mean is the origin, rank 5.
  Eigen::MatrixXd w = cross_polytope(6, {5, 11});
  detail::Lp_solver solver;
  detail::Ray_shooting_result result = detail::shoot_ray(w, solver);
  EXPECT_EQ(result.closure, Closure::marginal);
  EXPECT_EQ(result.rank, 5);
  expect_separating(w, result, false);
  EXPECT_NEAR(std::abs(result.separating_normal[5]), 1.0, 1e-12);
  // The same flat set with an extra e_1 (mean off the origin, origin still relatively inside).
  Eigen::MatrixXd shifted(6, w.cols() + 1);
  shifted << w, Eigen::VectorXd::Unit(6, 0);
  result = detail::shoot_ray(shifted, solver);
  EXPECT_EQ(result.closure, Closure::marginal);
  EXPECT_LT(result.value, 1.0);
}

TEST(ray_shooting_core, simplex_missing_the_origin_is_not_in_equilibrium) {
  Eigen::MatrixXd w(6, 7);
  w << Eigen::MatrixXd::Identity(6, 6), Eigen::VectorXd::Ones(6);
  detail::Lp_solver solver;
  const detail::Ray_shooting_result result = detail::shoot_ray(w, solver);
  EXPECT_EQ(result.closure, Closure::not_in_equilibrium);
  EXPECT_GT(result.value, 1.0);
  expect_separating(w, result, true);
}

TEST(ray_shooting_core, flat_set_off_the_origin_makes_the_lp_unbounded) {
  Eigen::MatrixXd w(3, 3);
  w << 1, 0, -1, 0, 1, -1, 1, 1, 1;  // the plane z = 1
  detail::Lp_solver solver;
  const detail::Ray_shooting_result result = detail::shoot_ray(w, solver);
  EXPECT_EQ(result.closure, Closure::not_in_equilibrium);
  EXPECT_TRUE(std::isinf(result.value));
  expect_separating(w, result, true);
}

TEST(ray_shooting_core, exact_mode_agrees) {
  detail::Lp_solver solver;
  const detail::Lp_options exact{.exact = true};
  EXPECT_EQ(detail::shoot_ray(cross_polytope(6, {11}), solver, exact).closure, Closure::marginal);
  Eigen::MatrixXd w(6, 14);
  w << cross_polytope(6), Eigen::VectorXd::Unit(6, 0), Eigen::VectorXd::Unit(6, 0);
  EXPECT_EQ(detail::shoot_ray(w, solver, exact).closure, Closure::force_closure);
}

TEST(ray_shooting_core, rejects_bad_shapes_and_values) {
  detail::Lp_solver solver;
  EXPECT_THROW(detail::shoot_ray(Eigen::MatrixXd::Identity(4, 4), solver), Error);
  EXPECT_THROW(detail::shoot_ray(Eigen::MatrixXd(3, 0), solver), Error);
  Eigen::MatrixXd w = cross_polytope(3);
  w(0, 0) = std::nan("");
  EXPECT_THROW(detail::shoot_ray(w, solver), Error);
}

TEST(ray_shooting_core, grasp_units_normal_rescales_torques) {
  Eigen::VectorXd n(3);
  n << 0, 0, 2;
  EXPECT_NEAR(detail::grasp_units_normal(n, 4.0)[2], 1.0, 1e-15);
  Eigen::VectorXd m = Eigen::VectorXd::Ones(6);
  const Eigen::VectorXd scaled = detail::grasp_units_normal(m, 2.0);
  EXPECT_NEAR(scaled[0] / scaled[3], 2.0, 1e-15);
  EXPECT_NEAR(scaled.norm(), 1.0, 1e-15);
}

// ---- planar -------------------------------------------------------------------------------

TEST(planar_ray_shooting, trinkle_sweep_and_ends) {
  const double lower = std::atan(7.0 / 4.0), upper = std::numbers::pi / 2;
  for (int i = 1; i < 20; ++i) {
    const double a = lower + (upper - lower) * i / 20.0;
    const Verdict verdict = check_ray_shooting(trinkle({-std::cos(a), -std::sin(a)}));
    EXPECT_EQ(verdict.closure, Closure::force_closure) << a;
    EXPECT_FALSE(verdict.exact);
    EXPECT_EQ(verdict.tolerance, 1e-9);
  }
  for (double a : {lower - 0.01, upper + 0.01})
    EXPECT_EQ(check_ray_shooting(trinkle({-std::cos(a), -std::sin(a)})).closure, Closure::not_in_equilibrium);
  // At the exact ends the rounded unit wrenches put the origin within rounding error of a
  // facet: the LP value is 1 within the tolerance, so ray shooting says marginal too. It
  // cannot see a perturbation of one ulp (the exact hull can).
  for (const Vector2& end : {Vector2(-4, -7), Vector2(0, -1)})
    EXPECT_EQ(check_ray_shooting(trinkle(end)).closure, Closure::marginal) << end.transpose();
  EXPECT_EQ(check_ray_shooting(trinkle({std::nextafter(-4.0, 0.0), -7})).closure, Closure::marginal);
}

TEST(planar_ray_shooting, opposed_frictionless_contacts_are_marginal) {
  const Verdict verdict = check_ray_shooting(antipodal(0.0));
  EXPECT_EQ(verdict.closure, Closure::marginal);
  EXPECT_FALSE(verdict.note.empty());
  EXPECT_EQ(check_ray_shooting(antipodal(0.3)).closure, Closure::force_closure);
}

TEST(planar_ray_shooting, agrees_with_the_exact_hull_on_random_grasps_and_certifies) {
  std::mt19937_64 random(21);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi), friction(0.05, 1.0);
  int fc = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<double> angles;
    for (int i = 0; i < 2 + trial % 7; ++i) angles.push_back(angle(random));
    const Grasp_2 grasp = ellipse_grasp(angles, trial % 4 == 0 ? 0.0 : friction(random));
    const Verdict verdict = check_ray_shooting(grasp);
    const Verdict hull = check_hull(grasp);
    EXPECT_EQ(verdict.closure, hull.closure) << trial;
    if (verdict.force_closure()) {
      ++fc;
      continue;
    }
    const std::optional<Vector3>& unresisted = std::get<Planar_wrench_certificate>(verdict.certificate).unresisted_wrench;
    ASSERT_TRUE(unresisted.has_value());
    const Vector3 n = -*unresisted;
    for (const Contact_2& c : grasp.contacts)
      for (double sense : {1.0, -1.0}) {
        const Vector2 v = (c.normal + sense * c.mu * perp(c.normal)).normalized();
        EXPECT_LE(n.dot(Eigen::Vector3d(v.x(), v.y(), cross(c.point - grasp.origin, v))), 1e-9);
      }
  }
  EXPECT_GT(fc, 50);
}

TEST(planar_ray_shooting, bad_input_throws_error) {
  Grasp_2 grasp = antipodal(0.5);
  grasp.contacts[1].mu = std::numeric_limits<double>::infinity();
  EXPECT_THROW(check_ray_shooting(grasp), Error);
  EXPECT_THROW(check_ray_shooting(antipodal(0.5), {.tolerance = 0.0}), Error);
}

}  // namespace
}  // namespace poinsot
