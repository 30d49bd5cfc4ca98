// Obstacles and the table (SPEC 8; issue 10): with a table under the object no posed link goes
// below it; with a shelf above the object the approach stops or is reported blocked, and never
// passes through it; every closing over a sweep of postures keeps out of both.

#include <poinsot/synthesis/hand_closing.h>

#include "support/hand_checks.h"
#include "support/test_hands.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

namespace poinsot {
namespace {

using testing::box_between;
using testing::palm_looking;

std::vector<Transform3> posed(const Hand& hand, const Closed_hand& closed) {
  return link_transforms(hand, closed.palm, closed.joints);
}

TEST(HandObstacles, JawOnABoxStandingOnATable) {
  // a box 40 x 40 x 60 on the table z = 0: the pads (46.9 mm beyond the palm's face) stay above it
  const Triangle_mesh tall = box_between(Vector3(-20, -20, 0), Vector3(20, 20, 60));
  const Grasp_scene scene(tall, {}, 0.0);
  const Hand jaw = testing::parallel_jaw();
  const Closing_options options;
  const Posture_execution result =
      execute_posture(jaw, scene, Hand_posture{palm_looking(Vector3(0, 0, 200), -Vector3::UnitZ(), Vector3::UnitX()), {0.0}});
  ASSERT_EQ(result.outcome, Posture_outcome::closed);
  EXPECT_GE(result.closings.size(), 2u);
  for (const Closed_hand& closed : result.closings) {
    EXPECT_GE(testing::hand_lowest_z(jaw, posed(jaw, closed)), -options.penetration_tolerance);
    EXPECT_FALSE(hand_collides(jaw, scene, posed(jaw, closed), options.penetration_tolerance));
  }
  // a 40 mm cube: the pads would reach below the table before the palm touches the top
  const Triangle_mesh cube = box_between(Vector3(-20, -20, 0), Vector3(20, 20, 40));
  const Grasp_scene low(cube, {}, 0.0);
  const Posture_execution blocked =
      execute_posture(jaw, low, Hand_posture{palm_looking(Vector3(0, 0, 200), -Vector3::UnitZ(), Vector3::UnitX()), {0.0}});
  EXPECT_EQ(blocked.outcome, Posture_outcome::approach_blocked);
  EXPECT_TRUE(blocked.closings.empty());
}

TEST(HandObstacles, NoLinkGoesBelowTheTableOverASweepOfPostures) {
  // a box on the table (tall for the jaw, whose pads reach 46.9 mm beyond its palm; flat for the
  // gripper), each hand from every direction of the upper hemisphere and a little below the
  // horizon: every closing stays above the table
  const Closing_options options;
  for (int h = 0; h < 2; ++h) {
    const Hand hand = h == 0 ? testing::parallel_jaw() : testing::two_finger_gripper();
    const Triangle_mesh slab = h == 0 ? box_between(Vector3(-20, -20, 0), Vector3(20, 20, 70))
                                      : box_between(Vector3(-25, -15, 0), Vector3(25, 15, 30));
    const Grasp_scene scene(slab, {}, 0.0);
    const Posture_executor executor(hand, scene, options);
    int closed = 0, blocked = 0, closings = 0;
    const Vector3 target(0, 0, h == 0 ? 35.0 : 15.0);
    for (const Transform3& palm : testing::palms_around(target, 230.0, 48, 3, -0.2)) {
      const Posture_execution result = executor.execute(Hand_posture{palm, std::vector<double>(hand.dofs.size(), 0.0)});
      if (result.outcome == Posture_outcome::approach_blocked) ++blocked;
      if (result.outcome != Posture_outcome::closed) continue;
      ++closed;
      for (const Closed_hand& c : result.closings) {
        ++closings;
        const std::vector<Transform3> links = posed(hand, c);
        EXPECT_GE(testing::hand_lowest_z(hand, links), -options.penetration_tolerance) << hand.name;
        EXPECT_GE(c.min_distance, -options.penetration_tolerance);
        EXPECT_LE(testing::hand_depth_in_boxes(hand, links, {bounding_box(slab)}), options.penetration_tolerance) << hand.name;
      }
    }
    EXPECT_GT(closed, 10) << hand.name;
    EXPECT_GT(blocked, 0) << hand.name;  // from below the horizon the table is reached first
    EXPECT_GT(closings, closed) << hand.name;
  }
}

TEST(HandObstacles, AShelfAboveBlocksTheApproachAndIsNeverPassedThrough) {
  // a box 40 x 40 x 70 on the table under a shelf 10 mm thick at z = 120
  const Triangle_mesh cube = box_between(Vector3(-20, -20, 0), Vector3(20, 20, 70));
  const Triangle_mesh shelf = box_between(Vector3(-70, -70, 120), Vector3(70, 70, 130));
  const std::vector<Triangle_mesh> obstacles{shelf};
  const Grasp_scene scene(cube, obstacles, 0.0);
  const Hand jaw = testing::parallel_jaw();
  const Closing_options options;
  // straight down from above the shelf: blocked
  const Posture_execution from_above =
      execute_posture(jaw, scene, Hand_posture{palm_looking(Vector3(0, 0, 300), -Vector3::UnitZ(), Vector3::UnitX()), {0.0}});
  EXPECT_EQ(from_above.outcome, Posture_outcome::approach_blocked);
  // a sweep: the hand starts 230 mm away; whatever closes never crosses the shelf on its way
  for (const Hand& hand : {jaw, testing::two_finger_gripper()}) {
    const Posture_executor executor(hand, scene, options);
    int closed = 0;
    for (const Transform3& palm : testing::palms_around(Vector3(0, 0, 35), 230.0, 64, 2, -0.3)) {
      const Hand_posture posture{palm, std::vector<double>(hand.dofs.size(), 0.0)};
      const Posture_execution result = executor.execute(posture);
      if (result.outcome != Posture_outcome::closed) continue;
      ++closed;
      // the open hand's straight path, every 1 mm (the shelf is 10 mm thick), clear of the shelf
      const Vector3 z = palm.linear() * hand.approach_direction;
      std::vector<double> open = hand.search.open_posture;
      const std::vector<double> q = joint_values_from_dofs(hand, open);
      for (double t = 0.0; t <= result.approach_distance; t += 1.0) {
        Transform3 at = palm;
        at.translation() += t * z;
        const std::vector<Transform3> links = link_transforms(hand, at, q);
        ASSERT_LE(testing::hand_depth_in_boxes(hand, links, {bounding_box(shelf)}), options.penetration_tolerance)
            << hand.name << " passes through the shelf at t = " << t;
      }
      for (const Closed_hand& c : result.closings) {
        const std::vector<Transform3> links = posed(hand, c);
        EXPECT_LE(testing::hand_depth_in_boxes(hand, links, {bounding_box(shelf)}), options.penetration_tolerance) << hand.name;
        EXPECT_GE(testing::hand_lowest_z(hand, links), -options.penetration_tolerance) << hand.name;
        EXPECT_FALSE(hand_collides(hand, scene, links, options.penetration_tolerance)) << hand.name;
      }
    }
    EXPECT_GT(closed, 0) << hand.name;
  }
}

TEST(HandObstacles, TouchingAnObstacleStopsAFinger) {
  // a wall beside finger b of the gripper: b stops at the wall, a closes on the object
  const Triangle_mesh post = box_between(Vector3(-5, -5, 0), Vector3(5, 5, 60));
  const Triangle_mesh wall = box_between(Vector3(-22, -30, 20), Vector3(-16, 30, 100));
  const std::vector<Triangle_mesh> obstacles{wall};
  const Grasp_scene scene(post, obstacles, std::nullopt);
  const Hand gripper = testing::two_finger_gripper();
  Closing_options options;
  options.max_back_offs = 0;
  const Posture_execution result =
      execute_posture(gripper, scene, Hand_posture{testing::translation(0, 0, -40), {0.0, 0.0}}, options);
  ASSERT_EQ(result.outcome, Posture_outcome::closed);
  const Closed_hand& closed = result.closings.front();
  const std::vector<Transform3> links = posed(gripper, closed);
  EXPECT_FALSE(hand_collides(gripper, scene, links, options.penetration_tolerance));
  EXPECT_LE(testing::hand_depth_in_boxes(gripper, links, {bounding_box(wall)}), options.penetration_tolerance);
  // b is stopped by the wall well before a (which reaches the post)
  EXPECT_LT(closed.dofs[1], closed.dofs[0]);
  for (const Hand_contact& contact : closed.contacts) EXPECT_NE(contact.link, 3);  // no contact from the wall
}

}  // namespace
}  // namespace poinsot
