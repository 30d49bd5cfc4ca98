// Exact spatial verdicts (SPEC 9): exactly degenerate grasps on dyadic data and the same
// grasps nudged by one part in 2^40, the peers' failure cases, and soft contacts. Every
// method's default (certified) verdict must be the exact one.
#include "spatial_test_grasps.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>

namespace poinsot {
namespace {

using testing::every_method;
using testing::Method_case;

/// expects every method's certified verdict to be `expected`, and exact.
void expect_every_method(const Grasp_3& grasp, Closure expected, const std::string& what) {
  for (Spatial_lp_solver solver : {Spatial_lp_solver::dense, Spatial_lp_solver::glpk}) {
    Spatial_options options;
    options.solver = solver;
    Spatial_checker checker(options);
    for (const Method_case& method : every_method()) {
      const Verdict verdict = method.run(checker, grasp);
      EXPECT_EQ(closure_name(verdict.closure), closure_name(expected)) << what << ", " << method.name << ": " << verdict.note;
      EXPECT_TRUE(verdict.exact) << what << ", " << method.name;
    }
  }
}

/// Seven frictionless locators on the cube [-1, 1]^3, the last at (x, 0, -1) pushing up. On
/// these dyadic inputs every wrench is exact; the wrench matrix has rank 6 and its null
/// vector is (1, 1, 1, 1, 4x, 4x + 1, 1) (by hand, or any computer algebra system): form
/// closure iff x > 0, marginal at x = 0 exactly, not in equilibrium for -1/4 < x < 0.
Grasp_3 box_locators(double x) {
  return make_grasp(std::vector<Contact_3>{{{-1, 0, 0.25}, {1, 0, 0}, 0},
                                           {{1, 0.5, -0.25}, {-1, 0, 0}, 0},
                                           {{0, -1, -0.25}, {0, 1, 0}, 0},
                                           {{0.5, 1, 0.25}, {0, -1, 0}, 0},
                                           {{-0.75, 0.5, -1}, {0, 0, 1}, 0},
                                           {{-0.5, 0.5, 1}, {0, 0, -1}, 0},
                                           {{x, 0, -1}, {0, 0, 1}, 0}});
}

TEST(SpatialExact, DyadicBoxLocatorsAtAndAroundTheBoundary) {
  const double nudge = 0x1p-40;
  expect_every_method(box_locators(0.0), Closure::marginal, "x = 0");
  expect_every_method(box_locators(nudge), Closure::force_closure, "x = 2^-40");
  expect_every_method(box_locators(-nudge), Closure::not_in_equilibrium, "x = -2^-40");
  // The same with the nudge scaled with the whole part (exact powers of two).
  for (double scale : {0x1p-30, 0x1p30}) {
    Grasp_3 grasp = box_locators(nudge);
    for (Contact_3& contact : grasp.contacts) contact.point *= scale;
    grasp.r_max *= scale;
    grasp.origin *= scale;
    expect_every_method(grasp, Closure::force_closure, "scaled by " + std::to_string(scale));
  }
}

TEST(SpatialExact, FloatingPointVerdictsMissTheNudge) {
  // The thesis's tests with a tolerance call the nudged-out grasp marginal: the exact ones
  // do not (this is the difference the certification makes).
  Spatial_options floating;
  floating.certified = false;
  Spatial_checker checker(floating);
  const Verdict verdict = checker.fc1(box_locators(-0x1p-40));
  EXPECT_FALSE(verdict.exact);
  EXPECT_NE(verdict.closure, Closure::not_in_equilibrium);
}

TEST(SpatialExact, TwoHardAntipodalContactsAreMarginalTwoSoftAreForceClosure) {
  for (double mu : {0.2, 0.5, 1.0}) {
    std::vector<Contact_3> pinch = {{{-1, 0, 0}, {1, 0, 0}, mu}, {{1, 0, 0}, {-1, 0, 0}, mu}};
    expect_every_method(make_grasp(pinch), Closure::marginal, "hard pinch mu " + std::to_string(mu));
    for (Contact_3& contact : pinch) {
      contact.model = Contact_model::soft;
      contact.torsion = 0.05;
    }
    expect_every_method(make_grasp(pinch), Closure::force_closure, "soft pinch mu " + std::to_string(mu));
  }
  // Soft but outside each other's cones (skewed normals): not in equilibrium.
  std::vector<Contact_3> skew = {{{-1, 0, 0}, {1, 0, 0}, 0.2, Contact_model::soft, 0.05},
                                 {{1, 0, 0}, {-1, 1, 0}, 0.2, Contact_model::soft, 0.05}};
  expect_every_method(make_grasp(skew), Closure::not_in_equilibrium, "skewed soft pinch");
}

TEST(SpatialExact, PeersFailureCases) {
  // Two opposed frictionless contacts on one line.
  expect_every_method(make_grasp(std::vector<Contact_3>{{{-1, 0, 0}, {1, 0, 0}, 0}, {{1, 0, 0}, {-1, 0, 0}, 0}}),
                      Closure::marginal, "opposed frictionless pair");
  // Three coplanar frictionless contacts whose normals meet at the centre: they balance in
  // the plane and resist no torque at all.
  expect_every_method(make_grasp(std::vector<Contact_3>{{{1, 0, 0}, {-1, 0, 0}, 0},
                                                        {{-0.5, 1, 0}, {0.5, -1, 0}, 0},
                                                        {{-0.5, -1, 0}, {0.5, 1, 0}, 0}}),
                      Closure::marginal, "three coplanar frictionless");
  // An antipodal pair with friction and a third contact whose cone has moments of one sign
  // about the pair's line (every edge pushes down at y = 1): it resists that moment in one
  // sense only.
  expect_every_method(make_grasp(std::vector<Contact_3>{{{-1, 0, 0}, {1, 0, 0}, 0.5},
                                                        {{1, 0, 0}, {-1, 0, 0}, 0.5},
                                                        {{0, 1, 0}, {0, -1, -1}, 0.5}}),
                      Closure::marginal, "pair plus one-sided third contact");
}

// Soft contacts cross-validated like hard ones: random ellipsoid grasps with 2 to 5 contacts,
// some soft; every method's exact verdict agrees, and soft contacts never make a grasp worse.
TEST(SpatialExact, SoftContactsCrossValidate) {
  std::mt19937_64 random(91);
  std::uniform_int_distribution<int> count(2, 5);
  std::bernoulli_distribution soft(0.5);
  Spatial_options options;
  options.certificate = false;
  options.compute_linf = false;
  Spatial_checker checker(options);
  int force_closure = 0, soft_helped = 0;
  for (int g = 0; g < 400; ++g) {
    Grasp_3 grasp = testing::random_ellipsoid_grasp(random, count(random), 0.4);
    const Verdict hard = checker.fc1(grasp);
    for (Contact_3& contact : grasp.contacts)
      if (soft(random)) {
        contact.model = Contact_model::soft;
        contact.torsion = 0.1;
      }
    const Verdict fc1 = checker.fc1(grasp), fc2 = checker.fc2(grasp), rays = checker.ray_shooting(grasp);
    ASSERT_EQ(fc1.closure, fc2.closure) << g << ": " << fc1.note << " / " << fc2.note;
    ASSERT_EQ(fc1.closure, rays.closure) << g << ": " << rays.note;
    if (g % 20 == 0) { ASSERT_EQ(fc1.closure, checker.hull(grasp).closure) << g; }
    if (hard.force_closure()) { EXPECT_TRUE(fc1.force_closure()) << g; }
    force_closure += fc1.force_closure();
    soft_helped += fc1.force_closure() && !hard.force_closure();
  }
  EXPECT_GT(force_closure, 50);
  EXPECT_GT(soft_helped, 0);
}

TEST(SpatialExact, SoftContactNeedsPositiveTorsion) {
  std::vector<Contact_3> pinch = {{{-1, 0, 0}, {1, 0, 0}, 0.5, Contact_model::soft, 0.0},
                                  {{1, 0, 0}, {-1, 0, 0}, 0.5, Contact_model::soft, 0.1}};
  Spatial_checker checker;
  EXPECT_THROW((void)checker.fc1(Grasp_3{pinch, Vector3::Zero(), 1.0}), Error);
  pinch[0].torsion = std::nan("");
  EXPECT_THROW((void)checker.hull(Grasp_3{pinch, Vector3::Zero(), 1.0}), Error);
}

}  // namespace
}  // namespace poinsot

namespace poinsot {
namespace {

TEST(SpatialExact, OneShotFormsEqualTheChecker) {
  Spatial_checker checker;
  const Grasp_3 grasp = testing::liu_grasp(0.5);
  EXPECT_EQ(check_spatial(grasp, Method::fc1).quality.q1, checker.fc1(grasp).quality.q1);
  EXPECT_EQ(check_spatial(grasp, Method::fc2).quality.q2, checker.fc2(grasp).quality.q2);
  EXPECT_EQ(check_spatial(grasp, Method::rayshoot).closure, Closure::force_closure);
  EXPECT_THROW((void)check_spatial(grasp, Method::geometric), Error);
}

}  // namespace
}  // namespace poinsot
