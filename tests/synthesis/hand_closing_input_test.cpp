// Bad input to the hand-closing layer throws poinsot::Error with one line naming the problem;
// expected outcomes are return values; the distance queries on simple poses have known answers.

#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/hand_closing.h>

#include "support/test_hands.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace poinsot {
namespace {

using testing::box_between;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void expect_error(const std::function<void()>& call, const std::string& fragment) {
  try {
    call();
    ADD_FAILURE() << "no Error thrown, expected one naming '" << fragment << "'";
  } catch (const Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(HandClosingInput, BadScenesThrow) {
  const Triangle_mesh cube = box_between(Vector3(-20, -20, -20), Vector3(20, 20, 20));
  expect_error([] { Grasp_scene scene(Triangle_mesh{}, {}, std::nullopt); }, "object: mesh has no triangle");
  Triangle_mesh broken = cube;
  broken.vertices[3].y() = nan;
  expect_error([&] { Grasp_scene scene(broken, {}, std::nullopt); }, "object: vertex 3 is not finite");
  const std::vector<Triangle_mesh> obstacles{cube, Triangle_mesh{}};
  expect_error([&] { Grasp_scene scene(cube, obstacles, std::nullopt); }, "obstacle 1: mesh has no triangle");
  Triangle_mesh out_of_range = cube;
  out_of_range.triangles[2][1] = 99;
  expect_error([&] { Grasp_scene scene(out_of_range, {}, std::nullopt); }, "triangle 2 has vertex index 99");
  expect_error([&] { Grasp_scene scene(cube, {}, nan); }, "table");
}

TEST(HandClosingInput, BadPosturesHandsAndOptionsThrow) {
  const Triangle_mesh cube = box_between(Vector3(-20, -20, -20), Vector3(20, 20, 20));
  const Grasp_scene scene(cube, {}, std::nullopt);
  const Hand jaw = testing::parallel_jaw();
  Hand_posture posture{testing::palm_looking(Vector3(0, 0, 160), -Vector3::UnitZ(), Vector3::UnitX()), {0.0}};
  expect_error([&] { (void)execute_posture(jaw, scene, Hand_posture{posture.palm, {0.0, 1.0}}); }, "2 DOF values for 1 DOFs");
  expect_error([&] { (void)execute_posture(jaw, scene, Hand_posture{posture.palm, {nan}}); }, "DOF 'half_width' is not finite");
  Hand_posture skewed = posture;
  skewed.palm.matrix()(0, 1) = 0.3;
  expect_error([&] { (void)execute_posture(jaw, scene, skewed); }, "palm pose is not a finite rigid transform");
  Hand_posture far = posture;
  far.palm.translation().x() = nan;
  expect_error([&] { (void)execute_posture(jaw, scene, far); }, "palm pose");
  Closing_options options;
  options.contact_tolerance = -1.0;
  expect_error([&] { (void)execute_posture(jaw, scene, posture, options); }, "contact_tolerance");
  options = {};
  options.max_chord_angle = nan;
  expect_error([&] { (void)execute_posture(jaw, scene, posture, options); }, "max_chord_angle");
  options = {};
  options.sample_spacing = 0.0;
  expect_error([&] { Posture_executor executor(jaw, scene, options); }, "sample_spacing");
  options = {};
  options.max_back_offs = -1;
  expect_error([&] { Posture_executor executor(jaw, scene, options); }, "max_back_offs");
  Hand broken = jaw;
  broken.links[1].shapes[0].geometry = Box_shape{Vector3(1, -1, 1)};
  expect_error([&] { (void)execute_posture(broken, scene, posture); }, "box half extents must be positive");
  Hand empty_mesh = jaw;
  empty_mesh.links[1].shapes[0].geometry = Mesh_shape{"pad.stl", std::make_shared<Triangle_mesh>()};
  expect_error([&] { Posture_executor executor(empty_mesh, scene); }, "mesh 'pad.stl' has no triangle");
  const std::vector<Transform3> too_few(1, Transform3::Identity());
  expect_error([&] { (void)hand_collides(jaw, scene, too_few, 0.0); }, "1 link transforms for 3 links");
  std::vector<Transform3> links = link_transforms(jaw, posture.palm, std::vector<double>{40.0, 40.0});
  expect_error([&] { (void)hand_collides(jaw, scene, links, -1.0); }, "tolerance");
  links[2].translation().z() = std::numeric_limits<double>::infinity();
  expect_error([&] { (void)hand_object_distance(jaw, scene, links); }, "link 2 transform");
}

TEST(HandClosingInput, DistanceQueriesHaveKnownAnswers) {
  // the gripper's palm box (top face z = 0 in its frame) under a cube, and a table
  const Triangle_mesh cube = box_between(Vector3(-20, -20, 10), Vector3(20, 20, 50));
  const Grasp_scene scene(cube, {}, -35.0);
  const Hand gripper = testing::two_finger_gripper();
  const std::vector<double> open(gripper.joints.size(), 0.0);
  // fingers at x = +-30 (radius 6) 4 mm beside the cube, the palm's top 10 below it
  std::vector<Transform3> links = link_transforms(gripper, Transform3::Identity(), open);
  EXPECT_NEAR(hand_object_distance(gripper, scene, links), 4.0, 1e-6);
  EXPECT_FALSE(hand_collides(gripper, scene, links, 0.0));
  // 60 lower: only the distal links (radius 5, up to z = 25) stand beside the cube, 10 from its
  // faces; the palm's bottom is 45 below the table
  links = link_transforms(gripper, testing::translation(0, 0, -60), open);
  EXPECT_NEAR(hand_object_distance(gripper, scene, links), 5.0, 1e-6);
  EXPECT_TRUE(hand_collides(gripper, scene, links, 44.0));
  EXPECT_FALSE(hand_collides(gripper, scene, links, 46.0));
  // 0.03 into the cube's bottom face
  links = link_transforms(gripper, testing::translation(0, 0, 10.03), open);
  EXPECT_NEAR(hand_object_distance(gripper, scene, links), -0.03, 1e-6);
  EXPECT_FALSE(hand_collides(gripper, scene, links, 0.0));  // the object is not an obstacle
  // the palm's bottom (z = -20 in its frame) 0.5 below the table
  links = link_transforms(gripper, testing::translation(0, 0, -15.5), open);
  EXPECT_TRUE(hand_collides(gripper, scene, links, 0.4));
  EXPECT_FALSE(hand_collides(gripper, scene, links, 0.6));
  // the distal links folded onto each other: self-collision of non-adjacent links
  std::vector<double> folded = open;
  folded[0] = folded[2] = 1.2;
  folded[1] = folded[3] = 0.8;
  links = link_transforms(gripper, Transform3::Identity(), folded);
  EXPECT_TRUE(hand_collides(gripper, scene, links, 0.0));
  // a hand wholly inside a closed object penetrates it
  const Triangle_mesh big = box_between(Vector3(-200, -200, -200), Vector3(200, 200, 200));
  const Grasp_scene around(big, {}, std::nullopt);
  links = link_transforms(gripper, Transform3::Identity(), open);
  EXPECT_LT(hand_object_distance(gripper, around, links), -6.0);
}

}  // namespace
}  // namespace poinsot
