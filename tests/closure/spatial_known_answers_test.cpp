// Spatial force closure on grasps with known answers (SPEC 5) and degenerate layouts.
#include "spatial_test_grasps.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/wrench.h>

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <functional>
#include <string>

namespace poinsot {
namespace {

using testing::liu_grasp;

using testing::every_method;
using testing::Method_case;

/// The exact default with either solver, and the floating-point verdicts.
std::vector<Spatial_options> every_mode() {
  Spatial_options dense, glpk, floating;
  glpk.solver = Spatial_lp_solver::glpk;
  floating.certified = false;
  return {dense, glpk, floating};
}

/// The seven frictionless box contacts (cube [-1, 1]^3) in form closure: one locator per face
/// and a second on the bottom. By hand: a positive combination (1,1,1,1,1,2,1) of the wrenches
/// vanishes and the wrenches have rank 6.
std::vector<Contact_3> box_form_closure() {
  return {{{-1, 0, 0.25}, {1, 0, 0}, 0},      {{1, 0.5, -0.25}, {-1, 0, 0}, 0}, {{0, -1, -0.25}, {0, 1, 0}, 0},
          {{0.5, 1, 0.25}, {0, -1, 0}, 0},    {{-0.75, 0.5, -1}, {0, 0, 1}, 0}, {{-0.5, 0.5, 1}, {0, 0, -1}, 0},
          {{0.25, 0, -1}, {0, 0, 1}, 0}};
}

TEST(SpatialKnownAnswers, LiuFourContactsEveryMethodEveryMode) {
  for (const Spatial_options& options : every_mode()) {
    Spatial_checker checker(options);
    for (const Method_case& method : every_method()) {
      for (double mu : {0.2, 0.3}) {
        const Verdict verdict = method.run(checker, liu_grasp(mu));
        EXPECT_FALSE(verdict.force_closure()) << method.name << " mu " << mu << " certified " << options.certified;
      }
      for (double mu : {0.4, 0.5, 0.6}) {
        const Verdict verdict = method.run(checker, liu_grasp(mu));
        EXPECT_TRUE(verdict.force_closure()) << method.name << " mu " << mu << " certified " << options.certified;
      }
    }
  }
}

TEST(SpatialKnownAnswers, LiuQualitiesImproveWithFriction) {
  Spatial_checker checker;
  double previous_q1 = std::numeric_limits<double>::infinity(), previous_r_ball = 0.0;
  for (double mu : {0.4, 0.5, 0.6}) {
    const Verdict fc1 = checker.fc1(liu_grasp(mu)), hull = checker.hull(liu_grasp(mu));
    ASSERT_TRUE(fc1.quality.q1 && hull.quality.r_ball_l1 && hull.quality.volume);
    EXPECT_LT(*fc1.quality.q1, previous_q1);  // smaller is better
    EXPECT_GT(*hull.quality.r_ball_l1, previous_r_ball);
    previous_q1 = *fc1.quality.q1;
    previous_r_ball = *hull.quality.r_ball_l1;
  }
  // Not FC: no q1, and the hull's ball radius is negative (origin outside).
  const Verdict fc1 = Spatial_checker().fc1(liu_grasp(0.3));
  EXPECT_FALSE(fc1.quality.q1.has_value());
  EXPECT_LT(*Spatial_checker().hull(liu_grasp(0.3)).quality.r_ball_l1, 0.0);
}

// The friction threshold of Liu's grasp with m = 12, found by bisection with each method,
// lies in (0.3, 0.35), and the methods agree on it.
TEST(SpatialKnownAnswers, LiuThresholdByBisection) {
  Spatial_options options;
  options.certificate = false;
  options.compute_linf = false;
  Spatial_checker checker(options);
  std::vector<double> thresholds;
  for (const Method_case& method : every_method()) {
    double low = 0.2, high = 0.6;
    while (high - low > 1e-7) {
      const double mid = 0.5 * (low + high);
      (method.run(checker, liu_grasp(mid)).force_closure() ? high : low) = mid;
    }
    EXPECT_GT(low, 0.3) << method.name;
    EXPECT_LT(high, 0.35) << method.name;
    thresholds.push_back(high);
  }
  for (double threshold : thresholds) EXPECT_NEAR(threshold, thresholds[0], 1e-6);
}

// SPEC 5: the verdict is the same whichever sign convention the normals are read with.
TEST(SpatialKnownAnswers, LiuVerdictIndependentOfNormalSign) {
  Spatial_checker checker;
  for (double mu : {0.2, 0.3, 0.4, 0.5, 0.6}) {
    Grasp_3 flipped = liu_grasp(mu);
    for (Contact_3& contact : flipped.contacts) contact.normal = -contact.normal;
    EXPECT_EQ(checker.fc1(flipped).force_closure(), checker.fc1(liu_grasp(mu)).force_closure()) << mu;
    EXPECT_EQ(checker.ray_shooting(flipped).force_closure(), checker.fc1(liu_grasp(mu)).force_closure()) << mu;
  }
}

TEST(SpatialKnownAnswers, TwoContactsAreNeverForceClosure) {
  Spatial_checker checker;
  // An antipodal pinch with large friction: in equilibrium, but the moment about the line
  // through the contacts cannot be resisted.
  const Grasp_3 pinch = make_grasp(std::vector<Contact_3>{{{-1, 0, 0}, {1, 0, 0}, 1.0}, {{1, 0, 0}, {-1, 0, 0}, 1.0}});
  for (const Method_case& method : every_method()) {
    const Verdict verdict = method.run(checker, pinch);
    EXPECT_EQ(verdict.closure, Closure::marginal) << method.name << ": " << verdict.note;
  }
  // Two contacts that do not even face each other.
  const Grasp_3 skew = make_grasp(std::vector<Contact_3>{{{-1, 0, 0}, {1, 0, 0}, 0.3}, {{1, 0, 0}, {0, 1, 0}, 0.3}});
  for (const Method_case& method : every_method())
    EXPECT_EQ(method.run(checker, skew).closure, Closure::not_in_equilibrium) << method.name;
}

TEST(SpatialKnownAnswers, CollinearContactsAreNeverForceClosure) {
  Spatial_checker checker;
  // Three contacts on the x axis with friction 1: no moment about the axis in either sense.
  const Grasp_3 grasp = make_grasp(std::vector<Contact_3>{
      {{-1, 0, 0}, {1, 0, 0}, 1.0}, {{1, 0, 0}, {-1, 0, 0}, 1.0}, {{0.2, 0, 0}, {0, 1, 0}, 1.0}});
  for (const Method_case& method : every_method()) {
    const Verdict verdict = method.run(checker, grasp);
    EXPECT_FALSE(verdict.force_closure()) << method.name;
    EXPECT_EQ(verdict.closure, Closure::marginal) << method.name;
  }
}

TEST(SpatialKnownAnswers, CoplanarContactsWithFrictionCanBeForceClosure) {
  // Three fingers on the equator of a sphere, 120 degrees apart, all in the plane z = 0.
  std::vector<Contact_3> contacts;
  for (int i = 0; i < 3; ++i) {
    const double angle = 2.0 * M_PI * i / 3.0;
    const Vector3 point(std::cos(angle), std::sin(angle), 0.0);
    contacts.push_back({point, -point, 0.5});
  }
  Spatial_checker checker;
  for (const Method_case& method : every_method())
    EXPECT_TRUE(method.run(checker, make_grasp(contacts)).force_closure()) << method.name;
  // Without friction the same fingers only resist in-plane pushes: not FC.
  for (Contact_3& contact : contacts) contact.mu = 0.0;
  for (const Method_case& method : every_method())
    EXPECT_FALSE(method.run(checker, make_grasp(contacts)).force_closure()) << method.name;
}

TEST(SpatialKnownAnswers, SevenFrictionlessBoxContactsInFormClosure) {
  for (const Spatial_options& options : every_mode()) {
    Spatial_checker checker(options);
    for (const Method_case& method : every_method()) {
      const Verdict verdict = method.run(checker, make_grasp(box_form_closure()));
      EXPECT_TRUE(verdict.force_closure()) << method.name << ": " << verdict.note;
    }
  }
}

TEST(SpatialKnownAnswers, SixFrictionlessBoxContactsAreNotFormClosure) {
  Spatial_checker checker;
  // Dropping any one of the seven leaves six: never form closure in 3D (table 2.2).
  for (std::size_t drop = 0; drop < 7; ++drop) {
    std::vector<Contact_3> contacts = box_form_closure();
    contacts.erase(contacts.begin() + static_cast<long>(drop));
    for (const Method_case& method : every_method())
      EXPECT_FALSE(method.run(checker, make_grasp(contacts)).force_closure()) << method.name << " drop " << drop;
  }
  // The 3-2-1 locating scheme: six locators on three faces, nothing pushes back.
  const std::vector<Contact_3> locators = {
      {{-0.5, -0.5, -1}, {0, 0, 1}, 0}, {{0.5, -0.5, -1}, {0, 0, 1}, 0}, {{0, 0.5, -1}, {0, 0, 1}, 0},
      {{-1, -0.5, 0}, {1, 0, 0}, 0},    {{-1, 0.5, 0}, {1, 0, 0}, 0},    {{0, -1, 0}, {0, 1, 0}, 0}};
  for (const Method_case& method : every_method())
    EXPECT_EQ(method.run(checker, make_grasp(locators)).closure, Closure::not_in_equilibrium) << method.name;
}

TEST(SpatialKnownAnswers, FlatWrenchSetIsMarginalWithoutQhullFailure) {
  // Two opposed frictionless contacts on one line: the hull is a segment through the origin.
  const Grasp_3 grasp = make_grasp(std::vector<Contact_3>{{{-1, 0, 0}, {1, 0, 0}, 0.0}, {{1, 0, 0}, {-1, 0, 0}, 0.0}});
  Spatial_checker checker;
  const Verdict hull = checker.hull(grasp);
  EXPECT_EQ(hull.closure, Closure::marginal);
  EXPECT_EQ(hull.quality.volume, 0.0);
  EXPECT_EQ(hull.quality.r_ball_l1, 0.0);
  EXPECT_NE(hull.note.find("flat"), std::string::npos);
  for (const Method_case& method : every_method())
    EXPECT_EQ(method.run(checker, grasp).closure, Closure::marginal) << method.name;
}

TEST(SpatialKnownAnswers, CertificatesProveTheVerdict) {
  Spatial_checker checker;
  const Cone_options_3 cone;
  for (double mu : {0.2, 0.3, 0.5}) {
    const Grasp_3 grasp = liu_grasp(mu);
    Wrenches_3 wrenches = primitive_wrenches(grasp, cone);
    wrenches.bottomRows(3) *= grasp.r_max;  // grasp units: torque about o
    for (const Method_case& method : every_method()) {
      const Verdict verdict = method.run(checker, grasp);
      const Spatial_wrench_certificate& certificate = std::get<Spatial_wrench_certificate>(verdict.certificate);
      if (verdict.force_closure()) {
        // A spanning set: primitive wrenches of full rank (positively spanning by construction).
        ASSERT_GE(certificate.spanning.size(), 7u) << method.name;
        Eigen::MatrixXd spanning(6, certificate.spanning.size());
        for (std::size_t j = 0; j < certificate.spanning.size(); ++j) {
          spanning.col(static_cast<Eigen::Index>(j)) = certificate.spanning[j];
          EXPECT_LT((wrenches.colwise() - certificate.spanning[j]).colwise().norm().minCoeff(), 1e-12);
        }
        EXPECT_EQ(Eigen::JacobiSVD<Eigen::MatrixXd>(spanning).rank(), 6);
      } else {
        // The unresisted external wrench u: every contact wrench w has u.w >= 0, so the
        // contacts cannot produce -u.
        ASSERT_TRUE(certificate.unresisted_wrench.has_value()) << method.name;
        const Vector6& u = *certificate.unresisted_wrench;
        EXPECT_NEAR(u.norm(), 1.0, 1e-9);
        EXPECT_GE((u.transpose() * wrenches).minCoeff(), -1e-9) << method.name;
      }
    }
  }
}

TEST(SpatialKnownAnswers, FrictionlessFirstContactNeedsMoreThanOneLp) {
  // Contact 0 frictionless: the LP at it is only necessary (its cone is a ray). The seven box
  // contacts are FC whichever contact comes first; dropping one is never FC.
  std::vector<Contact_3> contacts = box_form_closure();
  Spatial_checker checker;
  for (std::size_t first = 0; first < contacts.size(); ++first) {
    std::vector<Contact_3> rotated(contacts.begin() + static_cast<long>(first), contacts.end());
    rotated.insert(rotated.end(), contacts.begin(), contacts.begin() + static_cast<long>(first));
    EXPECT_TRUE(checker.fc1(make_grasp(rotated)).force_closure()) << first;
    rotated.pop_back();
    EXPECT_FALSE(checker.fc1(make_grasp(rotated)).force_closure()) << first;
  }
}

TEST(SpatialKnownAnswers, BadInputThrowsError) {
  Spatial_checker checker;
  EXPECT_THROW(checker.fc1(Grasp_3{}), Error);
  Grasp_3 zero_normal = liu_grasp(0.5);
  zero_normal.contacts[2].normal = Vector3::Zero();
  EXPECT_THROW(checker.fc2(zero_normal), Error);
  Grasp_3 negative_mu = liu_grasp(0.5);
  negative_mu.contacts[1].mu = -0.1;
  EXPECT_THROW(checker.ray_shooting(negative_mu), Error);
  Grasp_3 bad_scale = liu_grasp(0.5);
  bad_scale.r_max = 0.0;
  EXPECT_THROW(checker.hull(bad_scale), Error);
  Spatial_options two_edges;
  two_edges.cone.edges = 2;
  EXPECT_THROW(Spatial_checker(two_edges).fc1(liu_grasp(0.5)), Error);
}

}  // namespace
}  // namespace poinsot
