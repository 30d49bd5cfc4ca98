// Executing one posture (SPEC 8, figure 5.7; issue 10): the parallel jaw on a cube and on a
// cylinder, the approach's known distance, the back-off loop, contacts on the surface with
// inward normals, penetration bounded after every closing, determinism across runs and threads.

#include <poinsot/geometry/ray_scene.h>
#include <poinsot/synthesis/hand_closing.h>

#include "support/hand_checks.h"
#include "support/test_hands.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

namespace poinsot {
namespace {

using testing::box_between;
using testing::palm_looking;

/// the jaw above (x, y), approaching straight down, fingers opening along world y
Hand_posture jaw_from_above(double height, double x = 0.0, double y = 0.0) {
  return Hand_posture{palm_looking(Vector3(x, y, height), -Vector3::UnitZ(), Vector3::UnitX()), {0.0}};
}

/// the distance from `point` to the mesh surface, in double (CGAL AABB tree)
double surface_distance(const Triangle_mesh& mesh, const Vector3& point) {
  Ray_scene reference(Ray_backend::aabb_tree);
  reference.add_mesh(mesh);
  reference.commit();
  return reference.closest_point(point)->distance;
}

std::vector<Transform3> posed(const Hand& hand, const Closed_hand& closed) {
  return link_transforms(hand, closed.palm, closed.joints);
}

void expect_same(const Posture_execution& a, const Posture_execution& b) {
  ASSERT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.approach_distance, b.approach_distance);
  EXPECT_EQ(a.rays_cast, b.rays_cast);
  EXPECT_EQ(a.distance_queries, b.distance_queries);
  EXPECT_EQ(a.closest_point_queries, b.closest_point_queries);
  ASSERT_EQ(a.closings.size(), b.closings.size());
  for (std::size_t i = 0; i < a.closings.size(); ++i) {
    const Closed_hand& x = a.closings[i];
    const Closed_hand& y = b.closings[i];
    EXPECT_TRUE(x.palm.matrix() == y.palm.matrix());
    EXPECT_EQ(x.dofs, y.dofs);
    EXPECT_EQ(x.joints, y.joints);
    EXPECT_EQ(x.min_distance, y.min_distance);
    ASSERT_EQ(x.contacts.size(), y.contacts.size());
    for (std::size_t c = 0; c < x.contacts.size(); ++c) {
      EXPECT_TRUE(x.contacts[c].point == y.contacts[c].point);
      EXPECT_TRUE(x.contacts[c].normal == y.contacts[c].normal);
      EXPECT_EQ(x.contacts[c].link, y.contacts[c].link);
      EXPECT_EQ(x.contacts[c].shape, y.contacts[c].shape);
      EXPECT_EQ(x.contacts[c].triangle, y.contacts[c].triangle);
    }
  }
}

/// every contact: on the object's surface, unit inward normal, within the contact tolerance, the link's model
void expect_valid_contacts(const Hand& hand, const Triangle_mesh& object, const Closed_hand& closed,
                           const Closing_options& options) {
  for (const Hand_contact& contact : closed.contacts) {
    EXPECT_LT(surface_distance(object, contact.point), 1e-7);
    EXPECT_NEAR(contact.normal.norm(), 1.0, 1e-12);
    EXPECT_LE(contact.distance, options.contact_tolerance);
    EXPECT_GE(contact.distance, -options.penetration_tolerance);
    EXPECT_TRUE(hand.links[contact.link].contact);
    EXPECT_EQ(contact.model, hand.links[contact.link].model);
    // inward: never along the outward normal of the face the point lies on (at an edge the normal
    // may be the other face's, perpendicular to it)
    const Vector3 outward = triangle_normal(object, contact.triangle).normalized();
    EXPECT_LE(contact.normal.dot(outward), 1e-9);
  }
}

TEST(HandClosing, ParallelJawOnACubeClosesOnOppositeFaces) {
  const Triangle_mesh cube = box_between(Vector3(-20, -20, -20), Vector3(20, 20, 20));
  const Grasp_scene scene(cube, {}, std::nullopt);
  const Hand jaw = testing::parallel_jaw();
  Closing_options options;
  options.d_back = 7.0;
  const double height = 20.0 + 112.9 + 20.0;
  const Posture_execution result = execute_posture(jaw, scene, jaw_from_above(height), options);
  ASSERT_EQ(result.outcome, Posture_outcome::closed);
  // the palm's face (hand z 66) stops contact_tolerance / 2 above the cube's top
  EXPECT_NEAR(result.approach_distance, height - 66.0 - 20.0 - 0.5 * options.contact_tolerance, 1e-6);
  ASSERT_FALSE(result.closings.empty());
  const Closed_hand& first = result.closings.front();
  // the pads stop contact_tolerance / 2 from the faces y = -+20 (inner faces at half_width - 0.02)
  EXPECT_NEAR(first.dofs[0], 20.0 + 0.02 + 0.5 * options.contact_tolerance, 1e-6);
  EXPECT_NEAR(first.joints[0], first.joints[1], 1e-12);
  expect_valid_contacts(jaw, cube, first, options);
  int finger_contacts = 0;
  for (const Hand_contact& contact : first.contacts) {
    if (contact.link == 0) {
      EXPECT_NEAR((contact.normal - Vector3(0, 0, -1)).norm(), 0.0, 1e-12);  // the palm on the top face
      EXPECT_NEAR(contact.point.z(), 20.0, 1e-12);
      continue;
    }
    ++finger_contacts;
    EXPECT_EQ(contact.shape, 0);  // the pad
    EXPECT_EQ(contact.model, Contact_model::soft);
    EXPECT_EQ(contact.torsion, 4.0);
    EXPECT_EQ(contact.mu, 1.0);
    // the left finger (hand +y, world -y) presses on y = -20 towards +y
    const double side = contact.link == 1 ? -1.0 : 1.0;
    EXPECT_NEAR(contact.point.y(), 20.0 * side, 1e-12);
    EXPECT_NEAR((contact.normal - Vector3(0, -side, 0)).norm(), 0.0, 1e-12);
    // the patch centre: the pad spans x in [-8.75, 8.75] and, below the top face, 28.4 to 46.9 mm
    // under the palm's face, of which the cube covers down to 40.1
    EXPECT_NEAR(contact.point.x(), 0.0, 1e-6);
    EXPECT_NEAR(contact.point.z(), 20.0 - 0.5 * (28.4 + 40.0) + 0.1, 1.5);
  }
  EXPECT_EQ(finger_contacts, 2);
  // back-offs of 7 mm until the fingertips (the end plates reach hand z 125.9, 59.8 mm below the
  // top face at the first closing) pass above the top face: closings 0 to 8
  ASSERT_EQ(result.closings.size(), 9u);
  for (std::size_t i = 0; i < result.closings.size(); ++i) {
    const Closed_hand& closed = result.closings[i];
    EXPECT_EQ(closed.back_off, static_cast<int>(i));
    EXPECT_NEAR(closed.palm.translation().z(), first.palm.translation().z() + 7.0 * i, 1e-9);
    EXPECT_GE(closed.min_distance, -options.penetration_tolerance);
    EXPECT_LE(closed.min_distance, options.contact_tolerance);
    EXPECT_LE(testing::hand_depth_in_boxes(jaw, posed(jaw, closed), {bounding_box(cube)}), options.penetration_tolerance);
    expect_valid_contacts(jaw, cube, closed, options);
    EXPECT_GE(closed.contacts.size(), 2u);
  }
}

TEST(HandClosing, ParallelJawOnACylinderClosesOnOppositeFacets) {
  // 32 facets, one centred on +y and one on -y at the apothem 20 cos(pi / 32)
  const Triangle_mesh cylinder = testing::translated(testing::cylinder(20.0, 60.0, 32), Vector3(0, 0, -30));
  const double apothem = 20.0 * std::cos(M_PI / 32.0);
  const Grasp_scene scene(cylinder, {}, std::nullopt);
  const Hand jaw = testing::parallel_jaw();
  const Closing_options options;
  const Posture_execution result = execute_posture(jaw, scene, jaw_from_above(30.0 + 113.0 + 15.0), options);
  ASSERT_EQ(result.outcome, Posture_outcome::closed);
  const Closed_hand& first = result.closings.front();
  EXPECT_NEAR(first.dofs[0], apothem + 0.02 + 0.5 * options.contact_tolerance, 1e-6);
  expect_valid_contacts(jaw, cylinder, first, options);
  int finger_contacts = 0;
  for (const Hand_contact& contact : first.contacts) {
    if (contact.link == 0) continue;
    ++finger_contacts;
    const double side = contact.link == 1 ? -1.0 : 1.0;
    EXPECT_NEAR(contact.point.y(), apothem * side, 1e-9);
    EXPECT_NEAR(contact.point.x(), 0.0, 1e-6);
    EXPECT_NEAR((contact.normal - Vector3(0, -side, 0)).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(finger_contacts, 2);
  for (const Closed_hand& closed : result.closings) {
    EXPECT_GE(closed.min_distance, -options.penetration_tolerance);
    EXPECT_GE(hand_object_distance(jaw, scene, posed(jaw, closed)), -options.penetration_tolerance);
    expect_valid_contacts(jaw, cylinder, closed, options);
  }
}

TEST(HandClosing, OffCentreParallelJawCentresOnTheObject) {
  // the object 8 mm off the jaw's axis: the nearer finger touches first, the palm follows it and
  // the other finger closes too (`centre_parallel_jaw`); without centring only one finger touches
  const Triangle_mesh cube = box_between(Vector3(-20, -20, -20), Vector3(20, 20, 20));
  const Grasp_scene scene(cube, {}, std::nullopt);
  const Hand jaw = testing::parallel_jaw();
  Closing_options options;
  options.max_back_offs = 0;
  const Posture_execution centred = execute_posture(jaw, scene, jaw_from_above(160.0, 0.0, 8.0), options);
  ASSERT_EQ(centred.outcome, Posture_outcome::closed);
  const Closed_hand& closed = centred.closings.front();
  EXPECT_NEAR(closed.palm.translation().y(), 0.0, 1e-6);  // moved onto the object's axis
  EXPECT_NEAR(closed.joints[0], 20.02 + 0.5 * options.contact_tolerance, 1e-6);
  EXPECT_EQ(closed.joints[0], closed.joints[1]);
  int fingers = 0;
  for (const Hand_contact& contact : closed.contacts) fingers += contact.link != 0;
  EXPECT_EQ(fingers, 2);
  options.centre_parallel_jaw = false;
  const Posture_execution rigid = execute_posture(jaw, scene, jaw_from_above(160.0, 0.0, 8.0), options);
  ASSERT_EQ(rigid.outcome, Posture_outcome::closed);
  fingers = 0;
  for (const Hand_contact& contact : rigid.closings.front().contacts) fingers += contact.link != 0;
  EXPECT_EQ(fingers, 1);
  EXPECT_NEAR(rigid.closings.front().palm.translation().y(), 8.0, 1e-12);
}

TEST(HandClosing, EmptyJawClosesUntilTheFingersMeet) {
  // a thin plate far from the jaw's fingers' path: the fingers meet each other (self-contact)
  // and stop there, not at their limit, without overlapping
  const Triangle_mesh plate = box_between(Vector3(-50, 60, -5), Vector3(50, 120, 5));
  const Grasp_scene scene(plate, {}, std::nullopt);
  const Hand jaw = testing::parallel_jaw();
  Closing_options options;
  options.max_back_offs = 0;
  const Posture_execution result =
      execute_posture(jaw, scene, Hand_posture{palm_looking(Vector3(0, 0, 200), -Vector3::UnitZ(), Vector3::UnitX()), {0.0}},
                      options);
  ASSERT_EQ(result.outcome, Posture_outcome::closed);  // the palm's body reaches the plate
  const Closed_hand& closed = result.closings.front();
  // the end plates' inner faces are at y = +-half_width: they stop contact_tolerance / 4 to / 2 apart
  EXPECT_GT(closed.dofs[0], 0.0);
  EXPECT_LE(closed.dofs[0], 0.5 * options.contact_tolerance);
  EXPECT_FALSE(hand_collides(jaw, scene, posed(jaw, closed), 0.0));
}

TEST(HandClosing, ClosingIsDeterministicAcrossRunsAndThreads) {
  const Triangle_mesh cube = box_between(Vector3(-20, -20, -20), Vector3(20, 20, 20));
  const Grasp_scene scene(cube, {}, std::nullopt);
  for (const Hand& hand : {testing::parallel_jaw(), testing::two_finger_gripper()}) {
    const Posture_executor executor(hand, scene);
    const Hand_posture posture{palm_looking(Vector3(7, 3, 160), Vector3(0.1, -0.05, -1), Vector3::UnitX()),
                               std::vector<double>(hand.dofs.size(), 0.0)};
    const Posture_execution reference = executor.execute(posture);
    ASSERT_EQ(reference.outcome, Posture_outcome::closed);
    expect_same(reference, executor.execute(posture));
    expect_same(reference, execute_posture(hand, scene, posture));
    Posture_execution on_thread[2];
    std::thread first([&] { on_thread[0] = executor.execute(posture); });
    std::thread second([&] { on_thread[1] = executor.execute(posture); });
    first.join();
    second.join();
    expect_same(reference, on_thread[0]);
    expect_same(reference, on_thread[1]);
  }
}

TEST(HandClosing, MissedApproachAndStartInCollision) {
  const Triangle_mesh cube = box_between(Vector3(-20, -20, -20), Vector3(20, 20, 20));
  const Grasp_scene scene(cube, {}, std::nullopt);
  const Hand jaw = testing::parallel_jaw();
  // looking away from the cube
  const Posture_execution away = execute_posture(
      jaw, scene, Hand_posture{palm_looking(Vector3(0, 0, 160), Vector3::UnitZ(), Vector3::UnitX()), {0.0}});
  EXPECT_EQ(away.outcome, Posture_outcome::approach_missed);
  EXPECT_TRUE(away.closings.empty());
  // passing beside it
  const Posture_execution beside = execute_posture(jaw, scene, jaw_from_above(160.0, 90.0, 0.0));
  EXPECT_EQ(beside.outcome, Posture_outcome::approach_missed);
  // the palm's body already inside the cube
  const Posture_execution inside = execute_posture(jaw, scene, jaw_from_above(70.0));
  EXPECT_EQ(inside.outcome, Posture_outcome::start_in_collision);
  EXPECT_TRUE(inside.closings.empty());
}

}  // namespace
}  // namespace poinsot
