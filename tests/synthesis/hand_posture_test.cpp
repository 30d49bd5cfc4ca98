// The posture parameterisation of SPEC 8 (eq. 5.1-5.4): the approach aims at o_s, the palm
// starts outside the object's bounding ball by the hand's reach, the roll's zero follows the
// documented convention, random postures are area-uniform and neighbours stay in range.

#include <poinsot/synthesis/hand_posture.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace poinsot {
namespace {

constexpr double pi = std::numbers::pi;

/// a palm box with one prismatic finger, approach along palm z from (0, 0, 10)
Hand test_hand(const Vector3& approach = Vector3::UnitZ()) {
  Hand hand;
  hand.name = "test";
  Hand_link palm, finger;
  palm.name = "palm";
  palm.shapes = {{Box_shape{Vector3(20, 20, 5)}, Transform3::Identity(), false}};
  finger.name = "finger";
  finger.parent_joint = 0;
  finger.shapes = {{Box_shape{Vector3(2, 2, 10)}, Transform3::Identity(), true}};
  hand.links = {palm, finger};
  Hand_joint joint;
  joint.name = "slide";
  joint.type = Joint_type::prismatic;
  joint.parent_link = 0;
  joint.child_link = 1;
  joint.before.translate(Vector3(0, 0, 15));
  joint.axis = Vector3::UnitY();
  joint.dof = 0;
  joint.upper = 30;
  hand.joints.push_back(joint);
  hand.dofs.push_back({"width", 0, 30, -1, Dof_coupling::rigid});
  hand.search.open_posture = {30};
  hand.search.preshape_dofs = {0};
  hand.approach_origin = Vector3(0, 0, 10);
  hand.approach_direction = approach.normalized();
  validate_hand(hand);
  return hand;
}

TEST(HandPosture, ApproachAimsAtTheAimPointFromOutsideTheReach) {
  const Hand hand = test_hand();
  const Posture_frame frame{Vector3(1, 2, 3), 50.0, 10.0};
  Random random(7);
  for (int k = 0; k < 200; ++k) {
    const Posture_variables v = random_posture(hand, frame, random);
    const Transform3 palm = posture_palm(hand, frame, v);
    EXPECT_NEAR(std::abs(palm.linear().determinant() - 1.0), 0.0, 1e-12);
    const Vector3 o_h = palm * hand.approach_origin;
    const Vector3 z_h = palm.linear() * hand.approach_direction;
    const Vector3 o_s = frame.centre + v.r_s * Vector3(std::sin(v.th2) * std::cos(v.th1),
                                                       std::sin(v.th2) * std::sin(v.th1), std::cos(v.th2));
    // z_h points from o_h at o_s (eq. 5.3)
    EXPECT_NEAR((o_s - o_h).normalized().dot(z_h), 1.0, 1e-12);
    // d_h = r_max + reach + margin (eq. 5.1 with SPEC 8's choice of d_h)
    const double reach = hand_reach(hand, posture_dofs(hand, v));
    EXPECT_NEAR((o_h - frame.centre).norm(), frame.r_max + reach + frame.margin, 1e-9);
    // so every point of the open hand is outside the object's ball
    EXPECT_GT((o_h - frame.centre).norm() - reach, frame.r_max);
  }
}

TEST(HandPosture, RollZeroProjectsTheObjectXAxis) {
  const Hand hand = test_hand();
  const Posture_frame frame{Vector3::Zero(), 10.0, 5.0};
  Posture_variables v;
  v.q1 = 0.3, v.q2 = 1.1, v.q3 = 0.0, v.preshape = {30};
  const Transform3 palm = posture_palm(hand, frame, v);
  const Vector3 z_h = palm.linear().col(2);
  const Vector3 expected = (Vector3::UnitX() - Vector3::UnitX().dot(z_h) * z_h).normalized();
  EXPECT_NEAR(palm.linear().col(0).dot(expected), 1.0, 1e-12);
  // roll q3 turns x_h about z_h by q3
  v.q3 = 0.5;
  const Transform3 rolled = posture_palm(hand, frame, v);
  EXPECT_NEAR(rolled.linear().col(0).dot(expected), std::cos(0.5), 1e-12);
  EXPECT_NEAR(rolled.linear().col(2).dot(z_h), 1.0, 1e-12);
  // near the singular direction (approach along x) the y axis is the reference, continuously
  v.q3 = 0.0, v.q1 = pi, v.q2 = pi / 2;  // o_h on the -x axis, so the approach is +x
  const Transform3 along_x = posture_palm(hand, frame, v);
  EXPECT_NEAR(along_x.linear().col(2).dot(Vector3::UnitX()), 1.0, 1e-12);
  EXPECT_NEAR(along_x.linear().col(0).dot(Vector3::UnitY()), 1.0, 1e-12);
}

TEST(HandPosture, TiltedApproachIsMappedOntoZh) {
  const Vector3 tilted(0.0, std::sin(pi / 6), std::cos(pi / 6));  // 30 degrees from the palm normal
  const Hand hand = test_hand(tilted);
  const Posture_frame frame{Vector3::Zero(), 10.0, 5.0};
  Random random(3);
  const Posture_variables v = random_posture(hand, frame, random);
  const Transform3 palm = posture_palm(hand, frame, v);
  const Vector3 o_h = palm * hand.approach_origin;
  const Vector3 o_s = v.r_s * Vector3(std::sin(v.th2) * std::cos(v.th1), std::sin(v.th2) * std::sin(v.th1), std::cos(v.th2));
  EXPECT_NEAR((palm.linear() * hand.approach_direction).dot((o_s - o_h).normalized()), 1.0, 1e-12);
}

TEST(HandPosture, RandomPosturesAreAreaUniformAndNeighboursStayInRange) {
  const Hand hand = test_hand();
  const Posture_frame frame{Vector3::Zero(), 10.0, 5.0};
  Random random(11);
  const int n = 20000;
  int upper = 0;
  double mean_cos = 0.0;
  Posture_variables v = random_posture(hand, frame, random);
  for (int k = 0; k < n; ++k) {
    const Posture_variables r = random_posture(hand, frame, random);
    mean_cos += std::cos(r.q2) / n;
    if (std::cos(r.q2) > 0.5) ++upper;  // the cap above 60 degrees holds a quarter of the sphere
    v = neighbour_posture(hand, frame, v, 0.5, random);
    EXPECT_GE(v.q1, 0.0);
    EXPECT_LT(v.q1, 2 * pi);
    EXPECT_GE(v.q2, 0.0);
    EXPECT_LE(v.q2, pi);
    EXPECT_GE(v.r_s, 0.0);
    EXPECT_LE(v.r_s, frame.r_max);
    EXPECT_GE(v.preshape[0], 0.0);
    EXPECT_LE(v.preshape[0], 30.0);
  }
  EXPECT_NEAR(mean_cos, 0.0, 0.02);
  EXPECT_NEAR(upper / static_cast<double>(n), 0.25, 0.015);
}

TEST(HandPosture, SameSeedSamePostures) {
  const Hand hand = test_hand();
  const Posture_frame frame{Vector3::Zero(), 10.0, 5.0};
  Random a(5), b(5);
  for (int k = 0; k < 10; ++k) {
    const Posture_variables x = random_posture(hand, frame, a), y = random_posture(hand, frame, b);
    EXPECT_EQ(x.q1, y.q1);
    EXPECT_EQ(x.r_s, y.r_s);
    EXPECT_EQ(x.preshape, y.preshape);
  }
}

}  // namespace
}  // namespace poinsot
