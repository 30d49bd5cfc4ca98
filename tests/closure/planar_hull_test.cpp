// The exact planar hull test (SPEC 1, 3): verdicts on SPEC 5's Trinkle rectangle with its
// exact ends, every flat wrench set (point, line, plane; through the origin or not), measures
// against hand-computed values and against a brute-force facet enumeration, certificates,
// invariances and bad input.

#include "../../closure/src/planar_hull_exact.h"  // the private exact decision, tested directly
#include "planar_baselines_test_grasps.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/wrench.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace poinsot {
namespace {

using test::antipodal;
using test::brute_force_distance;
using test::contact;
using test::ellipse_grasp;
using test::trinkle;

/// The primitive wrenches in grasp units (torque about o, unit edges).
std::vector<Eigen::Vector3d> grasp_unit_wrenches(const Grasp_2& grasp) {
  const Wrenches_2 w = primitive_wrenches(grasp);
  std::vector<Eigen::Vector3d> result;
  for (Eigen::Index i = 0; i < w.cols(); ++i) result.emplace_back(w(0, i), w(1, i), w(2, i) * grasp.r_max);
  return result;
}

/// checks the certificate: FC -> every spanning wrench is a primitive wrench and there are at
/// least 4; otherwise the unresisted wrench u has (-u)^T w <= 0 for every primitive wrench
/// (strictly for a grasp not in equilibrium).
void expect_valid_certificate(const Grasp_2& grasp, const Verdict& verdict) {
  const std::vector<Eigen::Vector3d> wrenches = grasp_unit_wrenches(grasp);
  ASSERT_TRUE(std::holds_alternative<Planar_wrench_certificate>(verdict.certificate));
  const Planar_wrench_certificate& certificate = std::get<Planar_wrench_certificate>(verdict.certificate);
  if (verdict.force_closure()) {
    EXPECT_GE(certificate.spanning.size(), 4u);
    for (const Vector3& s : certificate.spanning) {
      bool found = false;
      for (const Eigen::Vector3d& w : wrenches) found = found || (w - s).norm() < 1e-12 * (1.0 + w.norm());
      EXPECT_TRUE(found) << s.transpose();
    }
    return;
  }
  ASSERT_TRUE(certificate.unresisted_wrench.has_value());
  const Vector3 n = -*certificate.unresisted_wrench;
  EXPECT_NEAR(n.norm(), 1.0, 1e-12);
  double largest = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& w : wrenches) largest = std::max(largest, n.dot(w) / w.norm());
  EXPECT_LE(largest, 1e-12);
  if (verdict.closure == Closure::not_in_equilibrium) { EXPECT_LT(largest, 0.0); }
}

// ---- Trinkle's rectangle (SPEC 5) ---------------------------------------------------------

TEST(planar_hull, trinkle_sweep_is_fc_exactly_inside_the_interval) {
  const double lower = std::atan(7.0 / 4.0), upper = std::numbers::pi / 2;
  for (int i = 1; i < 50; ++i) {
    const double a = lower + (upper - lower) * i / 50.0;
    const Grasp_2 grasp = trinkle({-std::cos(a), -std::sin(a)});
    const Verdict verdict = check_hull(grasp);
    EXPECT_EQ(verdict.closure, Closure::force_closure) << a;
    EXPECT_TRUE(verdict.exact);
    expect_valid_certificate(grasp, verdict);
  }
  for (double a : {lower - 1e-3, lower - 0.3, upper + 1e-3, upper + 0.5, 0.0, -2.0}) {
    const Grasp_2 grasp = trinkle({-std::cos(a), -std::sin(a)});
    const Verdict verdict = check_hull(grasp);
    EXPECT_EQ(verdict.closure, Closure::not_in_equilibrium) << a;
    expect_valid_certificate(grasp, verdict);
  }
}

TEST(planar_hull, trinkle_exact_ends_are_marginal) {
  for (const Vector2& normal : {Vector2(-4, -7), Vector2(0, -1), Vector2(-8, -14), Vector2(0, -0.25)}) {
    const Grasp_2 grasp = trinkle(normal);
    const Verdict verdict = check_hull(grasp);
    EXPECT_EQ(verdict.closure, Closure::marginal) << normal.transpose();
    EXPECT_EQ(verdict.quality.r_ball_l1, 0.0);
    expect_valid_certificate(grasp, verdict);
  }
}

TEST(planar_hull, trinkle_just_inside_and_outside_the_exact_ends) {
  // The smallest representable perturbations of the exact end normals, decided exactly.
  const double below = std::nextafter(-4.0, 0.0), above = std::nextafter(-4.0, -8.0);
  // (-4 + ulp, -7) turns the normal towards a > atan(7/4): inside.
  EXPECT_EQ(check_hull(trinkle({below, -7})).closure, Closure::force_closure);
  EXPECT_EQ(check_hull(trinkle({above, -7})).closure, Closure::not_in_equilibrium);
  EXPECT_EQ(check_hull(trinkle({-std::numeric_limits<double>::denorm_min(), -1})).closure, Closure::force_closure);
  EXPECT_EQ(check_hull(trinkle({std::numeric_limits<double>::denorm_min(), -1})).closure, Closure::not_in_equilibrium);
}

// ---- flat wrench sets ----------------------------------------------------------------------

TEST(planar_hull, two_opposed_frictionless_contacts_are_marginal_whatever_the_origin) {
  for (const Vector2& origin : {Vector2(0, 0), Vector2(0, 0.5), Vector2(3, -7)}) {
    const Grasp_2 grasp = make_grasp({contact(-1, 0, 1, 0), contact(1, 0, -1, 0)}, nullptr, origin, 1.0);
    const Verdict verdict = check_hull(grasp);
    EXPECT_EQ(verdict.closure, Closure::marginal) << origin.transpose();
    EXPECT_FALSE(verdict.note.empty());
    expect_valid_certificate(grasp, verdict);
  }
}

TEST(planar_hull, collinear_and_single_point_wrench_sets) {
  // Same line, same sense: both wrenches are (1, 0, 0): a single point.
  const Grasp_2 same = make_grasp({contact(-1, 0, 1, 0), contact(1, 0, 2, 0)}, nullptr, Vector2::Zero(), 1.0);
  EXPECT_EQ(check_hull(same).closure, Closure::not_in_equilibrium);
  expect_valid_certificate(same, check_hull(same));
  // Two wrenches (1,0,0) and (0,1,0): a segment whose line misses the origin.
  const Grasp_2 segment = make_grasp({contact(0, 0, 1, 0), contact(0, 0, 0, 1)}, nullptr, Vector2::Zero(), 1.0);
  EXPECT_EQ(check_hull(segment).closure, Closure::not_in_equilibrium);
  expect_valid_certificate(segment, check_hull(segment));
  // Same line, one ray from the origin: (1, 0, 0) and (2, 0, 0) after scaling: not in equilibrium.
  const Grasp_2 ray = make_grasp({contact(-3, 0, 1, 0), contact(5, 0, 0.5, 0)}, nullptr, Vector2::Zero(), 1.0);
  EXPECT_EQ(check_hull(ray).closure, Closure::not_in_equilibrium);
  const Grasp_2 single = make_grasp({contact(1, 2, 0, 1)});
  EXPECT_EQ(check_hull(single).closure, Closure::not_in_equilibrium);
  expect_valid_certificate(single, check_hull(single));
}

TEST(planar_hull, concurrent_frictionless_contacts_give_a_plane_through_the_origin) {
  // Lines of action all through (0, 0): wrenches (f, 0) in the plane t = 0.
  const Grasp_2 spanning =
      make_grasp({contact(1, 0, -1, 0), contact(0, 1, 0, -1), contact(-1, -1, 1, 1)}, nullptr, Vector2::Zero(), 1.0);
  const Verdict marginal = check_hull(spanning);
  EXPECT_EQ(marginal.closure, Closure::marginal);
  expect_valid_certificate(spanning, marginal);
  // Same point of concurrency but the forces stay in a half-plane: outside the flat hull.
  const Grasp_2 half =
      make_grasp({contact(1, 0, -1, 0), contact(0, 1, 0, -1), contact(1, 1, -1, -1)}, nullptr, Vector2::Zero(), 1.0);
  const Verdict outside = check_hull(half);
  EXPECT_EQ(outside.closure, Closure::not_in_equilibrium);
  expect_valid_certificate(half, outside);
  // Concurrent at (2, 3) with o elsewhere: the plane t = (2,3) x f still contains the origin.
  const Grasp_2 shifted = make_grasp({contact(3, 3, -1, 0), contact(2, 4, 0, -1), contact(1, 2, 1, 1)}, nullptr,
                                     Vector2(-5, 1), 1.0);
  EXPECT_EQ(check_hull(shifted).closure, Closure::marginal);
}

TEST(planar_hull, three_generic_frictionless_contacts_span_a_plane_missing_the_origin) {
  const Grasp_2 grasp =
      make_grasp({contact(0, 0, 0, 1), contact(1, 0, 0, 1), contact(0, 1, 1, 0)}, nullptr, Vector2::Zero(), 1.0);
  const Verdict verdict = check_hull(grasp);
  EXPECT_EQ(verdict.closure, Closure::not_in_equilibrium);
  expect_valid_certificate(grasp, verdict);
}

TEST(planar_hull, coincident_contacts_count_once) {
  // Doubling every contact of an FC grasp changes nothing.
  Grasp_2 grasp = antipodal(0.5);
  const Verdict single = check_hull(grasp);
  grasp.contacts.push_back(grasp.contacts[0]);
  grasp.contacts.push_back(grasp.contacts[1]);
  const Verdict doubled = check_hull(grasp);
  EXPECT_EQ(doubled.closure, Closure::force_closure);
  EXPECT_NEAR(*doubled.quality.r_ball_l1, *single.quality.r_ball_l1, 1e-15);
  EXPECT_NEAR(*doubled.quality.volume, *single.quality.volume, 1e-15);
}

// ---- measures ------------------------------------------------------------------------------

TEST(planar_hull, antipodal_grasp_measures_match_the_hand_computed_tetrahedron) {
  // Unit wrenches (1, m, -m), (1, -m, m), (-1, -m, -m), (-1, m, m), all over s = sqrt(1 + m^2):
  // a tetrahedron whose facets all lie at m / (s sqrt(m^2 + 2)) from the origin, of volume
  // 8 m^2 / (3 s^3).
  for (double m : {0.1, 0.5, 1.0}) {
    const Grasp_2 grasp = antipodal(m);
    const Verdict verdict = check_hull(grasp);
    ASSERT_EQ(verdict.closure, Closure::force_closure) << m;
    const double s = std::sqrt(1 + m * m);
    EXPECT_NEAR(*verdict.quality.r_ball_l1, m / (s * std::sqrt(m * m + 2)), 1e-14);
    EXPECT_NEAR(*verdict.quality.volume, 8 * m * m / (3 * s * s * s), 1e-14);
    EXPECT_EQ(std::get<Planar_wrench_certificate>(verdict.certificate).spanning.size(), 4u);
    EXPECT_GE(*verdict.quality.r_ball_linf, *verdict.quality.r_ball_l1);
  }
}

TEST(planar_hull, antipodal_grasp_is_fc_for_any_positive_friction_and_marginal_without) {
  const Verdict with_friction = check_hull(antipodal(1e-200));
  EXPECT_EQ(with_friction.closure, Closure::force_closure);  // exact: any mu > 0 closes it
  EXPECT_EQ(check_hull(antipodal(0.0)).closure, Closure::marginal);
}

TEST(planar_hull, measures_match_brute_force_facet_enumeration_on_random_grasps) {
  std::mt19937_64 random(20261213);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi);
  int fc = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int contacts = 3 + trial % 2;
    std::vector<double> angles;
    for (int i = 0; i < contacts; ++i) angles.push_back(angle(random));
    const Grasp_2 grasp = ellipse_grasp(angles, 0.4);
    const Verdict verdict = check_hull(grasp);
    if (!verdict.force_closure()) {
      EXPECT_FALSE(verdict.quality.r_ball_l1.has_value());
      continue;
    }
    ++fc;
    const Wrenches_2 w = primitive_wrenches(grasp);
    std::vector<Eigen::Vector3d> points, sum{Eigen::Vector3d::Zero()};
    for (Eigen::Index i = 0; i < w.cols(); ++i) points.push_back(w.col(i));
    for (int c = 0; c < contacts; ++c) {  // {0, w_c1, w_c2} summed over contacts: 3^n points
      std::vector<Eigen::Vector3d> next;
      for (const Eigen::Vector3d& s : sum)
        for (const Eigen::Vector3d& add : {Eigen::Vector3d::Zero().eval(), points[2 * c], points[2 * c + 1]})
          next.push_back(s + add);
      sum = next;
    }
    EXPECT_NEAR(*verdict.quality.r_ball_l1, brute_force_distance(points), 1e-12);
    EXPECT_NEAR(*verdict.quality.r_ball_linf, brute_force_distance(sum), 1e-12);
    EXPECT_GE(*verdict.quality.r_ball_linf, *verdict.quality.r_ball_l1);
    expect_valid_certificate(grasp, verdict);
  }
  EXPECT_GT(fc, 10);  // the sample exercises FC grasps
}

TEST(planar_hull, linf_cap_skips_the_minkowski_sum_with_a_note) {
  std::vector<double> angles;
  for (int i = 0; i < 6; ++i) angles.push_back(i * std::numbers::pi / 3);
  const Verdict verdict = check_hull(ellipse_grasp(angles, 0.3), {.compute_linf = true, .linf_max_contacts = 4});
  ASSERT_TRUE(verdict.force_closure());
  EXPECT_FALSE(verdict.quality.r_ball_linf.has_value());
  EXPECT_FALSE(verdict.note.empty());
  EXPECT_TRUE(check_hull(ellipse_grasp(angles, 0.3)).quality.r_ball_linf.has_value());
}

// ---- invariances ---------------------------------------------------------------------------

TEST(planar_hull, closure_does_not_depend_on_the_origin_or_a_translation) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi), offset(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> angles;
    for (int i = 0; i < 2 + trial % 5; ++i) angles.push_back(angle(random));
    Grasp_2 grasp = ellipse_grasp(angles, trial % 3 == 0 ? 0.0 : 0.3);
    const Closure reference = check_hull(grasp).closure;
    grasp.origin = Vector2(offset(random), offset(random));
    EXPECT_EQ(check_hull(grasp).closure, reference);
    // A translation by integers (exact in doubles here) moves contacts and origin together.
    for (Contact_2& c : grasp.contacts) c.point += Vector2(1024, -2048);
    grasp.origin += Vector2(1024, -2048);
    EXPECT_EQ(check_hull(grasp).closure, reference);
  }
}

TEST(planar_hull, interval_filter_agrees_with_the_exact_cgal_hull) {
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi), friction(0.0, 1.0);
  int fc = 0, outside = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    std::vector<double> angles;
    for (int i = 0; i < 2 + trial % 7; ++i) angles.push_back(angle(random));
    const Grasp_2 grasp = ellipse_grasp(angles, trial % 5 == 0 ? 0.0 : friction(random));
    const detail::Exact_hull_decision filtered = detail::decide_planar_hull(grasp, true);
    const detail::Exact_hull_decision exact = detail::decide_planar_hull(grasp, false);
    ASSERT_EQ(filtered.closure, exact.closure) << trial;
    fc += exact.closure == Closure::force_closure;
    outside += exact.closure == Closure::not_in_equilibrium;
    if (exact.closure == Closure::not_in_equilibrium)  // both normals strictly separate
      for (const Eigen::Vector3d& w : grasp_unit_wrenches(grasp)) {
        EXPECT_LT(filtered.separating_normal.dot(w), 0.0);
        EXPECT_LT(exact.separating_normal.dot(w), 0.0);
      }
  }
  EXPECT_GT(fc, 300);
  EXPECT_GT(outside, 300);
}

// ---- bad input -----------------------------------------------------------------------------

TEST(planar_hull, bad_input_throws_error_naming_the_problem) {
  Grasp_2 grasp = antipodal(0.5);
  Grasp_2 empty = grasp;
  empty.contacts.clear();
  EXPECT_THROW(check_hull(empty), Error);
  Grasp_2 zero = grasp;
  zero.contacts[1].normal = Vector2::Zero();
  try {
    (void)check_hull(zero);
    ADD_FAILURE() << "no throw";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("contact 1"), std::string::npos) << error.what();
  }
  Grasp_2 negative = grasp;
  negative.contacts[0].mu = -0.1;
  EXPECT_THROW(check_hull(negative), Error);
  Grasp_2 nan = grasp;
  nan.origin.x() = std::nan("");
  EXPECT_THROW(check_hull(nan), Error);
  Grasp_2 scale = grasp;
  scale.r_max = 0.0;
  EXPECT_THROW(check_hull(scale), Error);
  Grasp_2 infinite = grasp;
  infinite.contacts[0].point.y() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(check_hull(infinite), Error);
}

}  // namespace
}  // namespace poinsot
