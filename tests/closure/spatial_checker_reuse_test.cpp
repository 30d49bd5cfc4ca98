// A Spatial_checker keeps its layout, LP workspaces and buffers between grasps (no heap
// allocation in the hot loop): reused across grasps of different sizes, contact models and
// methods, in every mode, it must answer exactly what a fresh checker answers.

#include "spatial_test_grasps.h"

#include <poinsot/closure/spatial.h>

#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <string>
#include <variant>
#include <vector>

namespace poinsot {
namespace {

/// returns grasps of 2 to 8 contacts on the ellipsoid, some frictionless or soft, in an order
/// that changes the column count from one grasp to the next, and Liu's grasps.
std::vector<Grasp_3> mixed_grasps() {
  std::mt19937_64 random(2026);
  std::vector<Grasp_3> grasps = {testing::liu_grasp(0.3), testing::liu_grasp(0.5)};
  for (int g = 0; g < 60; ++g) {
    Grasp_3 grasp = testing::random_ellipsoid_grasp(random, 2 + (g * 5) % 7, g % 3 == 0 ? 0.8 : 0.4);
    for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
      if ((g + i) % 5 == 0) grasp.contacts[i].mu = 0.0;
      if ((g + i) % 7 == 0) {
        grasp.contacts[i].model = Contact_model::soft;
        grasp.contacts[i].torsion = 0.05;
      }
    }
    grasps.push_back(grasp);
  }
  return grasps;
}

void expect_same_certificate(const Certificate& a, const Certificate& b, const std::string& label) {
  ASSERT_EQ(a.index(), b.index()) << label;
  const auto* x = std::get_if<Spatial_wrench_certificate>(&a);
  const auto* y = std::get_if<Spatial_wrench_certificate>(&b);
  if (!x) return;
  ASSERT_EQ(x->spanning.size(), y->spanning.size()) << label;
  for (std::size_t j = 0; j < x->spanning.size(); ++j) EXPECT_EQ(x->spanning[j], y->spanning[j]) << label;
  ASSERT_EQ(x->unresisted_wrench.has_value(), y->unresisted_wrench.has_value()) << label;
  if (x->unresisted_wrench) {
    EXPECT_EQ(*x->unresisted_wrench, *y->unresisted_wrench) << label;
  }
}

void expect_same_verdict(const Verdict& a, const Verdict& b, const std::string& label) {
  EXPECT_EQ(a.closure, b.closure) << label;
  EXPECT_EQ(a.exact, b.exact) << label;
  EXPECT_EQ(a.note, b.note) << label;
  EXPECT_EQ(a.quality.q1, b.quality.q1) << label;
  EXPECT_EQ(a.quality.q2, b.quality.q2) << label;
  EXPECT_EQ(a.quality.m_ball, b.quality.m_ball) << label;
  EXPECT_EQ(a.quality.r_ball_l1, b.quality.r_ball_l1) << label;
  expect_same_certificate(a.certificate, b.certificate, label);
}

TEST(SpatialCheckerReuse, ReusedCheckerAnswersWhatAFreshOneAnswers) {
  Spatial_options floating, glpk, verdict_only;
  floating.certified = false;
  glpk.solver = Spatial_lp_solver::glpk;
  verdict_only.certificate = false;
  const std::vector<Grasp_3> grasps = mixed_grasps();
  int fc = 0, marginal = 0, not_in_equilibrium = 0;
  for (Spatial_options options : {Spatial_options{}, floating, glpk, verdict_only}) {
    options.compute_linf = false;
    Spatial_checker reused(options);
    for (std::size_t g = 0; g < grasps.size(); ++g)
      for (const testing::Method_case& method : testing::every_method()) {
        if (method.name == "hull" && g % 15 != 0) continue;  // Qhull is slow: a few grasps suffice
        Spatial_checker fresh(options);
        const Verdict a = method.run(reused, grasps[g]);
        const Verdict b = method.run(fresh, grasps[g]);
        expect_same_verdict(a, b, method.name + " grasp " + std::to_string(g));
        ++(a.force_closure() ? fc : a.marginal() ? marginal : not_in_equilibrium);
      }
  }
  // Every status came up, so every path of the decision reused its buffers.
  EXPECT_GT(fc, 0);
  EXPECT_GT(marginal, 0);
  EXPECT_GT(not_in_equilibrium, 0);
}

}  // namespace
}  // namespace poinsot
