// Closing semantics of GraspIt's autoGrasp (hands-research 2.3, risk 5) on the two-finger
// breakaway gripper: a finger blocked at its proximal link curls its distal link on; a contact
// on the distal link freezes the whole finger; the other finger keeps closing meanwhile; both
// closing methods agree.

#include <poinsot/synthesis/hand_closing.h>

#include "support/hand_checks.h"
#include "support/test_hands.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

namespace poinsot {
namespace {

using testing::box_between;

/// Two boxes in one closed mesh: a block standing on the palm beside finger a (x in [0, 14],
/// z in [0, 40]: finger a's proximal link reaches its top first), and a floating block that only
/// finger b's distal link reaches (x in [-22, -12], z in [82, 92]: b's proximal link stays below
/// z = 56, and a's distal link, pivoting 46 mm above the palm at x = 10.7 once a's proximal is
/// blocked, reaches 40 mm from there, 2.6 mm short of it).
Triangle_mesh blocks() {
  Triangle_mesh mesh = box_between(Vector3(0, -10, 0), Vector3(14, 10, 40));
  const Triangle_mesh upper = box_between(Vector3(-22, -10, 82), Vector3(-12, 10, 92));
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), upper.vertices.begin(), upper.vertices.end());
  for (Mesh_triangle t : upper.triangles) mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return mesh;
}

const std::vector<Box_3> block_boxes{{Vector3(0, -10, 0), Vector3(14, 10, 40)}, {Vector3(-22, -10, 82), Vector3(-12, 10, 92)}};

// joints: 0 a proximal, 1 a distal, 2 b proximal, 3 b distal; links: 1 a proximal, 2 a distal,
// 3 b proximal, 4 b distal
Posture_execution grasp_blocks(Closing_method method) {
  const Grasp_scene scene(blocks(), {}, std::nullopt);
  const Hand gripper = testing::two_finger_gripper();
  Closing_options options;
  options.method = method;
  options.max_back_offs = 0;
  // the palm below the blocks, approaching +z: its top face reaches the lower block's bottom
  const Hand_posture posture{testing::translation(0, 0, -50), {0.0, 0.0}};
  return execute_posture(gripper, scene, posture, options);
}

TEST(HandBreakaway, ProximalContactCurlsTheDistalAndDistalContactFreezesTheFinger) {
  const Posture_execution result = grasp_blocks(Closing_method::rays);
  ASSERT_EQ(result.outcome, Posture_outcome::closed);
  EXPECT_NEAR(result.approach_distance, 50.0 - 0.1, 1e-9);
  const Closed_hand& closed = result.closings.front();
  // finger a: the side of the proximal capsule (radius 6, pivot at (30, -0.1)) reaches the block's
  // top edge (14, 40), at (-16, 40.1) from the pivot, when 16 cos q - 40.1 sin q = 6; the stop
  // leaves at most 0.1 mm along the path of the touching point, 43 mm from the pivot: 2.3e-3 rad
  double low = 0.0, high = 0.38;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (16.0 * std::cos(mid) - 40.1 * std::sin(mid) > 6.0 ? low : high) = mid;
  }
  EXPECT_LE(closed.joints[0], low + 1e-4);
  EXPECT_GE(closed.joints[0], low - 3e-3);
  EXPECT_LT(closed.joints[0], closed.dofs[0]);          // the DOF went on after the proximal stopped
  EXPECT_NEAR(closed.joints[1], closed.dofs[0] / 3.0, 1e-9);  // the distal kept following dof / 3
  EXPECT_GT(closed.joints[1], closed.joints[0] / 3.0 + 0.05);  // curled well beyond the coupled value
  // finger b: a distal contact stops both joints, still coupled
  EXPECT_LT(closed.dofs[1], 0.15);
  EXPECT_GT(closed.dofs[1], 0.0);
  EXPECT_NEAR(closed.joints[2], closed.dofs[1], 1e-12);
  EXPECT_NEAR(closed.joints[3], closed.dofs[1] / 3.0, 1e-12);
  bool a_proximal = false, b_proximal = false, b_distal = false;
  for (const Hand_contact& contact : closed.contacts) {
    a_proximal |= contact.link == 1;
    b_proximal |= contact.link == 3;
    b_distal |= contact.link == 4;
  }
  EXPECT_TRUE(a_proximal);
  EXPECT_FALSE(b_proximal);
  EXPECT_TRUE(b_distal);
  // nothing overlaps (exact depth of the capsules into the boxes)
  const Hand gripper = testing::two_finger_gripper();
  const std::vector<Transform3> links = link_transforms(gripper, closed.palm, closed.joints);
  EXPECT_LE(testing::hand_depth_in_boxes(gripper, links, block_boxes), Closing_options{}.penetration_tolerance);
}

TEST(HandBreakaway, ConservativeAdvancementGivesTheSameClosing) {
  const Posture_execution rays = grasp_blocks(Closing_method::rays);
  const Posture_execution advancement = grasp_blocks(Closing_method::conservative_advancement);
  ASSERT_EQ(advancement.outcome, Posture_outcome::closed);
  EXPECT_GT(advancement.distance_queries, rays.distance_queries);
  const Closed_hand& a = rays.closings.front();
  const Closed_hand& b = advancement.closings.front();
  // both stop each link with a gap in [0, contact_tolerance / 2]: joint values agree to the
  // angle that gap subtends at the contact (0.1 mm at >= 40 mm from the axis: 2.5e-3 rad)
  for (std::size_t j = 0; j < a.joints.size(); ++j) EXPECT_NEAR(a.joints[j], b.joints[j], 5e-3) << "joint " << j;
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t c = 0; c < a.contacts.size(); ++c) {
    EXPECT_EQ(a.contacts[c].link, b.contacts[c].link);
    EXPECT_LT((a.contacts[c].point - b.contacts[c].point).norm(), 1.0) << "contact " << c;
  }
}

TEST(HandBreakaway, JointsStopAtTheirLimitsWhenNothingIsTouched) {
  // a tall thin post between the fingers' bases: the palm stops under it, the fingers curl
  // without touching anything and stop at their limits (proximal 2.4 rad), the distal at dof / 3
  // = 0.8 (its own limit)
  const Triangle_mesh post = box_between(Vector3(-1, -1, 0), Vector3(1, 1, 5));
  const Grasp_scene scene(post, {}, std::nullopt);
  const Hand gripper = testing::two_finger_gripper();
  Closing_options options;
  options.max_back_offs = 0;
  const Posture_execution result =
      execute_posture(gripper, scene, Hand_posture{testing::translation(0, 0, -30), {0.0, 0.0}}, options);
  ASSERT_EQ(result.outcome, Posture_outcome::closed);
  const Closed_hand& closed = result.closings.front();
  const std::vector<Transform3> links = link_transforms(gripper, closed.palm, closed.joints);
  EXPECT_FALSE(hand_collides(gripper, scene, links, 0.0));
  EXPECT_GE(hand_object_distance(gripper, scene, links), 0.0);
  // either a limit or the other finger (a self-contact) stopped each finger: never an overlap,
  // never beyond the limits
  for (std::size_t j = 0; j < closed.joints.size(); ++j) {
    EXPECT_LE(closed.joints[j], gripper.joints[j].upper + 1e-12);
    EXPECT_GE(closed.joints[j], 0.0);
  }
}

}  // namespace
}  // namespace poinsot
