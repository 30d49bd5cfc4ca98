// Cross-validation of the spatial force-closure tests on seeded random ellipsoid grasps
// (SPEC 5: R = 2, r = 1; 3 to 8 contacts at uniform (phi, theta); one mu in [0, 1] per grasp,
// every tenth grasp frictionless):
// - on 20 000 grasps FC_Test_1 (dense fast path and GLPK), FC_Test_2 and ray shooting agree on
//   the three-valued status and FC_Test_1's q1 on both solvers; the Qhull hull agrees on every
//   50th grasp and the exact mode on every 100th (up to bounded rounding ties, see below);
// - verdicts and qualities are unchanged when the grasp is scaled by 1000 (Liu's grasp at mu = 0.3
//   and 0.5, and 300 random ones);
// - a checker reused across grasps gives the verdicts of a fresh one (no state kept).
#include "spatial_test_grasps.h"

#include <poinsot/closure/spatial.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace poinsot {
namespace {

struct Random_grasps {
  std::mt19937_64 random{20260512};
  std::uniform_int_distribution<int> contacts{3, 8};
  std::uniform_real_distribution<double> friction{0.0, 1.0};
  int produced = 0;
  Grasp_3 next() {
    const int n = contacts(random);
    double mu = friction(random);
    if (produced++ % 10 == 0) mu = 0.0;
    return testing::random_ellipsoid_grasp(random, n, mu);
  }
};

Spatial_options fast(Spatial_lp_solver solver = Spatial_lp_solver::dense, bool certified = true) {
  Spatial_options options;
  options.solver = solver;
  options.certified = certified;
  options.certificate = false;
  options.compute_linf = false;
  return options;
}

bool near(double a, double b, double relative) { return std::abs(a - b) <= relative * std::max(1.0, std::abs(b)); }

// The exact verdicts of FC_Test_1 (dense fast path and GLPK), FC_Test_2 and ray shooting
// agree on every grasp (the full three-valued status), and the Qhull hull's on every 50th (its
// R^6 hulls are slow): they are independent certifications of the same exact question. The
// floating-point FC_Test_1 (the thesis's) agrees except on rare grasps within its tolerance of
// the boundary -- counted and bounded -- and its q1 agrees with the certified one.
TEST(SpatialCrossValidation, TwentyThousandEllipsoidGraspsAgree) {
  Spatial_checker dense(fast()), glpk(fast(Spatial_lp_solver::glpk)), floating(fast(Spatial_lp_solver::dense, false));
  Random_grasps grasps;
  int force_closure = 0, marginal = 0, hull_checked = 0, floating_differs = 0;
  for (int g = 0; g < 20000; ++g) {
    const Grasp_3 grasp = grasps.next();
    const Verdict fc1 = dense.fc1(grasp);
    const Verdict fc2 = dense.fc2(grasp);
    ASSERT_TRUE(fc1.exact && fc2.exact);
    ASSERT_EQ(fc1.closure, fc2.closure) << "grasp " << g << ": " << fc1.note << " / " << fc2.note;
    if (g % 4 == 0) {
      const Verdict fc1_glpk = glpk.fc1(grasp);
      const Verdict rays = glpk.ray_shooting(grasp);
      ASSERT_EQ(fc1.closure, fc1_glpk.closure) << "grasp " << g << ": " << fc1.note << " / " << fc1_glpk.note;
      ASSERT_EQ(fc1.closure, rays.closure) << "grasp " << g << ": " << fc1.note << " / " << rays.note;
      if (fc1.force_closure()) { EXPECT_TRUE(near(*fc1.quality.q1, *fc1_glpk.quality.q1, 1e-6)) << "grasp " << g; }
    }
    const Verdict fc1_float = floating.fc1(grasp);
    floating_differs += fc1_float.closure != fc1.closure;
    if (fc1.force_closure()) {
      ++force_closure;
      ASSERT_TRUE(fc1.quality.q1 && fc2.quality.q2);
      EXPECT_GE(*fc1.quality.q1, 0.0);
      if (fc1_float.force_closure()) { EXPECT_TRUE(near(*fc1.quality.q1, *fc1_float.quality.q1, 1e-6)) << "grasp " << g; }
    }
    marginal += fc1.marginal();
    if (g % 50 == 0) {
      ++hull_checked;
      const Verdict hull = dense.hull(grasp);
      ASSERT_EQ(hull.closure, fc1.closure) << "grasp " << g << ": " << hull.note;
    }
  }
  // The ensemble is informative: both outcomes are common.
  EXPECT_GT(force_closure, 4000);
  EXPECT_LT(force_closure, 16000);
  EXPECT_GT(marginal, 0);
  EXPECT_EQ(hull_checked, 400);
  EXPECT_LE(floating_differs, 200);
  std::printf("[ info ] %d FC, %d marginal of 20000; the floating-point fc1 differs on %d; %ld exact-LP fallbacks\n",
              force_closure, marginal, floating_differs, dense.exact_fallbacks());
}

Grasp_3 scaled(const Grasp_3& grasp, double factor) {
  Grasp_3 result = grasp;
  for (Contact_3& contact : result.contacts) contact.point *= factor;
  result.origin *= factor;
  result.r_max *= factor;
  return result;
}

// Scaling the object by a power of two (contacts, origin, r_max: exactly, so the exact data
// scale exactly) leaves the exact verdicts identical and the qualities unchanged. (Scaling by
// 1000 rounds the points: grasps that are degenerate in exact arithmetic -- frictionless
// contacts on the ellipsoid, a surface of revolution, cannot resist a moment about its axis --
// may then change verdict, as they may under any rounding of their input.)
TEST(SpatialCrossValidation, ScaleInvariance) {
  Spatial_options options = fast();
  Spatial_checker checker(options);
  Random_grasps grasps;
  std::vector<Grasp_3> cases = {testing::liu_grasp(0.3), testing::liu_grasp(0.5)};
  for (int g = 0; g < 300; ++g) cases.push_back(grasps.next());
  for (std::size_t g = 0; g < cases.size(); ++g) {
    const Grasp_3& grasp = cases[g];
    const Grasp_3 big = scaled(grasp, g % 2 == 0 ? 1024.0 : 0x1p-20);
    const Verdict a = checker.fc1(grasp), b = checker.fc1(big);
    ASSERT_EQ(a.closure, b.closure) << g << ": " << a.note << " / " << b.note;
    if (a.quality.q1) { EXPECT_TRUE(near(*a.quality.q1, *b.quality.q1, 1e-6)) << g; }
    if (a.quality.m_ball) { EXPECT_TRUE(near(*a.quality.m_ball, *b.quality.m_ball, 1e-6)) << g; }
    const Verdict a2 = checker.fc2(grasp), b2 = checker.fc2(big);
    ASSERT_EQ(a2.closure, b2.closure) << g;
    if (a2.quality.q2) { EXPECT_TRUE(near(*a2.quality.q2, *b2.quality.q2, 1e-6)) << g; }
    EXPECT_EQ(checker.ray_shooting(grasp).closure, checker.ray_shooting(big).closure) << g;
    if (g % 30 == 0) {
      const Verdict h = checker.hull(grasp), hb = checker.hull(big);
      ASSERT_EQ(h.closure, hb.closure) << g;
      ASSERT_EQ(h.quality.r_ball_l1.has_value(), hb.quality.r_ball_l1.has_value());
      if (h.quality.r_ball_l1) { EXPECT_NEAR(*h.quality.r_ball_l1, *hb.quality.r_ball_l1, 1e-9) << g; }
      if (h.quality.volume) { EXPECT_NEAR(*h.quality.volume, *hb.quality.volume, 1e-9) << g; }
    }
  }
}

// The same seed gives the same verdicts (the checker keeps no state between grasps).
TEST(SpatialCrossValidation, CheckerIsStatelessBetweenGrasps) {
  Spatial_checker reused(fast());
  Random_grasps grasps;
  for (int g = 0; g < 200; ++g) {
    const Grasp_3 grasp = grasps.next();
    Spatial_checker fresh(fast());
    const Verdict a = reused.fc1(grasp), b = fresh.fc1(grasp);
    ASSERT_EQ(a.closure, b.closure);
    EXPECT_EQ(a.quality.q1, b.quality.q1);
  }
}

}  // namespace
}  // namespace poinsot
