// The planar central-axis LP variant (SPEC 2, eq. 3.9-3.10): verdicts by Propositions 3.2
// and 3.3 against the exact hull, the mean optimum on a hand-solved grasp, the frictionless
// fall-back, the degenerate case where moment signs about o alone would mislead, certificates
// and bad input.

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
using test::brute_force_distance;
using test::contact;
using test::ellipse_grasp;
using test::trinkle;

constexpr Planar_lp_rule rules[] = {Planar_lp_rule::proposition_3_2, Planar_lp_rule::proposition_3_3};

TEST(planar_lp, antipodal_grasp_is_fc_with_the_hand_solved_mean_optimum) {
  // At either contact the cheapest way to produce -z_k through c_k is half of s = sqrt(1+m^2)
  // on each edge of the other contact (weight 1): optimum s at both contacts.
  for (double m : {0.2, 0.5, 1.0})
    for (Planar_lp_rule rule : rules) {
      const Verdict verdict = check_lp(antipodal(m), {.rule = rule});
      EXPECT_EQ(verdict.closure, Closure::force_closure) << m;
      EXPECT_EQ(verdict.method, Method::lp);
      EXPECT_FALSE(verdict.exact);
      ASSERT_TRUE(verdict.quality.lp_mean.has_value());
      EXPECT_NEAR(*verdict.quality.lp_mean, std::sqrt(1 + m * m), 1e-9);
    }
}

TEST(planar_lp, fc_certificate_positively_spans_wrench_space) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi);
  int fc = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> angles;
    for (int i = 0; i < 3 + trial % 3; ++i) angles.push_back(angle(random));
    const Grasp_2 grasp = ellipse_grasp(angles, 0.364);
    for (Planar_lp_rule rule : rules) {
      const Verdict verdict = check_lp(grasp, {.rule = rule});
      if (!verdict.force_closure()) continue;
      ++fc;
      EXPECT_GT(brute_force_distance(std::get<Planar_wrench_certificate>(verdict.certificate).spanning), 0.0) << trial;
    }
  }
  EXPECT_GT(fc, 50);
}

TEST(planar_lp, agrees_with_the_exact_hull_on_random_ellipse_grasps) {
  std::mt19937_64 random(12);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi), friction(0.05, 1.0);
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<double> angles;
    for (int i = 0; i < 2 + trial % 6; ++i) angles.push_back(angle(random));
    const bool frictionless = trial % 4 == 0;
    const Grasp_2 grasp = ellipse_grasp(angles, frictionless ? 0.0 : friction(random));
    const Closure expected = check_hull(grasp).closure;
    for (Planar_lp_rule rule : rules) {
      const Verdict verdict = check_lp(grasp, {.rule = rule});
      EXPECT_EQ(verdict.closure, expected) << trial;
      EXPECT_EQ(verdict.quality.lp_mean.has_value(), verdict.force_closure() && !frictionless);
    }
  }
}

TEST(planar_lp, frictionless_grasps_are_decided_by_the_exact_hull_with_a_note) {
  const double lower = std::atan(7.0 / 4.0), upper = std::numbers::pi / 2;
  for (int i = 1; i < 10; ++i) {
    const double a = lower + (upper - lower) * i / 10.0;
    for (Planar_lp_rule rule : rules) {
      const Verdict verdict = check_lp(trinkle({-std::cos(a), -std::sin(a)}), {.rule = rule});
      EXPECT_EQ(verdict.closure, Closure::force_closure);
      EXPECT_TRUE(verdict.exact);
      EXPECT_NE(verdict.note.find("frictionless"), std::string::npos);
      EXPECT_FALSE(verdict.quality.lp_mean.has_value());  // no contact with friction: nothing to average
    }
  }
  for (const Vector2& end : {Vector2(-4, -7), Vector2(0, -1)})
    for (Planar_lp_rule rule : rules) EXPECT_EQ(check_lp(trinkle(end), {.rule = rule}).closure, Closure::marginal);
  EXPECT_EQ(check_lp(trinkle({-1, 0})).closure, Closure::not_in_equilibrium);
}

TEST(planar_lp, moment_signs_about_o_alone_would_call_a_marginal_grasp_fc) {
  // Contact 0 at (0,0) with mu = 1 and contact 1 at (0,1) pushing down, frictionless, about
  // o = (0, 0.5): edges have moments of both signs about o and the LP at (0,0) is feasible,
  // yet every wrench is a force through (0,0): marginal.
  const Grasp_2 grasp =
      make_grasp({contact(0, 0, 0, 1, 1.0), contact(0, 1, 0, -1, 0.0)}, nullptr, Vector2(0, 0.5), 1.0);
  for (Planar_lp_rule rule : rules) EXPECT_EQ(check_lp(grasp, {.rule = rule}).closure, Closure::marginal);
  EXPECT_EQ(check_hull(grasp).closure, Closure::marginal);
}

TEST(planar_lp, mixed_friction_uses_the_frictional_contacts) {
  // Two frictional antipodal contacts plus a frictionless one: FC either way.
  Grasp_2 grasp = antipodal(0.5);
  grasp.contacts.insert(grasp.contacts.begin(), contact(0, 1, 0, -1, 0.0));
  for (Planar_lp_rule rule : rules) {
    const Verdict verdict = check_lp(grasp, {.rule = rule});
    EXPECT_EQ(verdict.closure, Closure::force_closure);
    EXPECT_TRUE(verdict.note.empty());
  }
  // One frictional contact only: 3.3 cannot apply and falls back to the hull.
  const Grasp_2 one = make_grasp({contact(-1, 0, 1, 0, 0.5), contact(1, 0, -1, 0, 0.0)}, nullptr, Vector2::Zero(), 1.0);
  const Verdict fallback = check_lp(one, {.rule = Planar_lp_rule::proposition_3_3});
  EXPECT_EQ(fallback.closure, check_hull(one).closure);
  EXPECT_FALSE(fallback.note.empty());
  EXPECT_EQ(check_lp(one).closure, check_hull(one).closure);
}

TEST(planar_lp, options_exact_and_quality_change_no_verdict) {
  std::mt19937_64 random(13);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> angles;
    for (int i = 0; i < 4; ++i) angles.push_back(angle(random));
    const Grasp_2 grasp = ellipse_grasp(angles, 0.364);
    const Verdict plain = check_lp(grasp);
    const Verdict exact = check_lp(grasp, {.exact = true});
    const Verdict quick = check_lp(grasp, {.compute_quality = false});
    EXPECT_EQ(exact.closure, plain.closure);
    EXPECT_EQ(quick.closure, plain.closure);
    EXPECT_FALSE(quick.quality.lp_mean.has_value());
    if (plain.force_closure()) {  // the optimum moves by the simplex tolerance only
      EXPECT_NEAR(*exact.quality.lp_mean, *plain.quality.lp_mean, 1e-7 * *plain.quality.lp_mean);
    }
  }
}

TEST(planar_lp, non_fc_certificate_is_an_unresisted_wrench) {
  const Grasp_2 grasp = ellipse_grasp({0.1, 0.2, 0.3}, 0.2);  // three contacts bunched on one side
  const Verdict verdict = check_lp(grasp);
  ASSERT_EQ(verdict.closure, Closure::not_in_equilibrium);
  const Planar_wrench_certificate& certificate = std::get<Planar_wrench_certificate>(verdict.certificate);
  ASSERT_TRUE(certificate.unresisted_wrench.has_value());
  const Vector3 n = -*certificate.unresisted_wrench;
  for (const Contact_2& c : grasp.contacts)
    for (double sense : {1.0, -1.0}) {
      const Vector2 v = (c.normal + sense * c.mu * perp(c.normal)).normalized();
      EXPECT_LT(n.dot(Eigen::Vector3d(v.x(), v.y(), cross(c.point - grasp.origin, v))), 0.0);
    }
}

TEST(planar_lp, bad_input_throws_error) {
  Grasp_2 grasp = antipodal(0.5);
  grasp.contacts[0].normal = Vector2::Zero();
  EXPECT_THROW(check_lp(grasp), Error);
  Grasp_2 empty;
  EXPECT_THROW(check_lp(empty), Error);
  Grasp_2 scale = antipodal(0.5);
  scale.r_max = -1.0;
  EXPECT_THROW(check_lp(scale), Error);
  // GLPK would abort the process on these tolerances: they are refused with an Error.
  for (double tolerance : {0.0, -1e-9, 1.0, std::nan("")})
    EXPECT_THROW(check_lp(antipodal(0.5), {.tolerance = tolerance}), Error) << tolerance;
}

}  // namespace
}  // namespace poinsot
