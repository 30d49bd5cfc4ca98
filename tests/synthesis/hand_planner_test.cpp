// The robot-hand planner (SPEC 8, issue 10) with the built-in hands: force-closure grasps on the
// thesis's simple objects, every contact on the surface with the inward normal, results that
// check again from their problem alone, the same grasps on any thread count, a table and a
// shelf respected, and budgets that end a run where every posture is invalid.

#include "support/hand_checks.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/geometry/ray_scene.h>
#include <poinsot/io/hand_json.h>
#include <poinsot/synthesis/hand_planner.h>

#include <gtest/gtest.h>

#include <vector>

namespace poinsot {
namespace {

Hand_planner_options options_for(const Triangle_mesh& object, int postures, int threads = 0) {
  Hand_planner_options options;
  options.postures = postures;
  options.threads = threads;
  options.top = 3;
  options.seed = 5;
  const Mesh_properties properties = mesh_properties(object);
  options.frame.centre = properties.volume_centroid;
  options.frame.r_max = max_distance_from(object, options.frame.centre);
  return options;
}

/// returns whether the contact's normal is an inward normal of the surface at its point: the
/// inward normal of the face it lies on, or, on an edge or a vertex (several faces within 1e-6),
/// a direction in the cone of the incident faces' inward normals (none of them faces away)
bool is_inward_normal_at(const Triangle_mesh& object, const Contact_3& contact) {
  std::vector<Vector3> incident;
  for (std::size_t t = 0; t < object.size(); ++t) {
    const auto [a, b, c] = object.corners(t);
    const Vector3 n = triangle_normal(object, t).normalized();
    if (std::abs(n.dot(contact.point - a)) > 1e-6) continue;
    const Vector3 p = contact.point - n.dot(contact.point - a) * n;
    const double area = (b - a).cross(c - a).dot(n);
    const double u = (c - b).cross(p - b).dot(n) / area, v = (a - c).cross(p - c).dot(n) / area, w = 1.0 - u - v;
    if (u < -1e-6 || v < -1e-6 || w < -1e-6) continue;
    incident.push_back(-n);
  }
  if (incident.empty()) return false;
  const Vector3 normal = contact.normal.normalized();
  bool on_a_face = false;
  for (const Vector3& inward : incident) {
    if (normal.dot(inward) < -1e-9) return false;
    on_a_face = on_a_face || normal.dot(inward) > 1.0 - 1e-9;
  }
  return on_a_face || incident.size() >= 2;
}

/// checks every returned grasp: FC, its problem re-checks to FC, contacts on the surface with
/// the object's inward normal, validated distance within tolerance
void expect_valid_grasps(const Hand_planner_result& result, const Triangle_mesh& object, const Hand& hand) {
  ASSERT_FALSE(result.grasps.empty()) << "postures " << result.summary.postures << ", FC closings "
                                      << result.summary.force_closure;
  Ray_scene scene;
  scene.add_mesh(object);
  scene.commit();
  for (const Planned_grasp& grasp : result.grasps) {
    EXPECT_TRUE(grasp.fc1.force_closure());
    EXPECT_TRUE(grasp.fc1.exact);
    Spatial_options options;
    options.cone.edges = grasp.cone_edges;
    EXPECT_TRUE(check_spatial(grasp.grasp, Method::fc1, options).force_closure());
    EXPECT_TRUE(check_spatial(grasp.grasp, Method::hull, options).force_closure());
    EXPECT_GT(grasp.hull.quality.r_ball_l1.value_or(0.0), 0.0);
    EXPECT_GE(grasp.hand.min_distance, -Closing_options{}.penetration_tolerance - 1e-9);
    for (const Contact_3& contact : grasp.grasp.contacts) {
      const std::optional<Closest_point> closest = scene.closest_point(contact.point);
      ASSERT_TRUE(closest);
      EXPECT_LT(closest->distance, 1e-6) << "contact off the surface";
      EXPECT_TRUE(is_inward_normal_at(object, contact)) << "normal is not the inward normal of a face at the point";
    }
    const std::vector<Transform3> links = link_transforms(hand, grasp.hand.palm, grasp.hand.joints);
    EXPECT_EQ(links.size(), hand.links.size());
  }
}

TEST(HandPlanner, ParallelJawGraspsCubeAndCylinderWithSoftPads) {
  const Hand hand = builtin_hand("parallel-jaw");
  for (const Triangle_mesh& object : {box_mesh({25, 25, 25}), cylinder_mesh(20, 40, 32)}) {
    const Grasp_scene scene(object, {}, std::nullopt);
    const Hand_planner_result result = plan_hand_grasps(hand, scene, options_for(object, 40));
    expect_valid_grasps(result, object, hand);
    for (const Planned_grasp& grasp : result.grasps)
      for (const Contact_3& contact : grasp.grasp.contacts) EXPECT_EQ(contact.model, Contact_model::soft);
  }
}

TEST(HandPlanner, BarrettGraspsSphereCylinderAndBox) {
  const Hand hand = builtin_hand("barrett");
  for (const Triangle_mesh& object : {icosphere(3, 45), cylinder_mesh(35, 70, 48), box_mesh({60, 30, 20})}) {
    const Grasp_scene scene(object, {}, std::nullopt);
    const Hand_planner_result result = plan_hand_grasps(hand, scene, options_for(object, 40));
    expect_valid_grasps(result, object, hand);
    EXPECT_GE(result.grasps.front().grasp.contacts.size(), 3u);
  }
}

TEST(HandPlanner, SameSeedSameGraspsOnAnyThreadCount) {
  const Hand hand = builtin_hand("barrett");
  const Triangle_mesh object = box_mesh({40, 40, 40});
  const Grasp_scene scene(object, {}, std::nullopt);
  const Hand_planner_result one = plan_hand_grasps(hand, scene, options_for(object, 16, 1));
  const Hand_planner_result two = plan_hand_grasps(hand, scene, options_for(object, 16, 2));
  ASSERT_EQ(one.grasps.size(), two.grasps.size());
  EXPECT_EQ(one.summary.postures, two.summary.postures);
  EXPECT_EQ(one.summary.force_closure, two.summary.force_closure);
  EXPECT_EQ(one.summary.rays_cast, two.summary.rays_cast);
  for (std::size_t k = 0; k < one.grasps.size(); ++k) {
    EXPECT_EQ(one.grasps[k].hand.palm.matrix(), two.grasps[k].hand.palm.matrix());
    EXPECT_EQ(one.grasps[k].hand.joints, two.grasps[k].hand.joints);
    EXPECT_EQ(one.grasps[k].fc1.quality.q1, two.grasps[k].fc1.quality.q1);
  }
}

TEST(HandPlanner, NoHandGoesBelowTheTableOrThroughAShelf) {
  const Hand hand = builtin_hand("barrett");
  const Triangle_mesh object = box_mesh({30, 30, 60});  // standing on the table, z from -60 to 60
  const double table = -60.0;
  const Triangle_mesh shelf = transformed(box_mesh({200, 200, 5}), Transform3(Eigen::Translation3d(0, 0, 200)));
  const std::vector<Triangle_mesh> obstacles{shelf};
  const Grasp_scene scene(object, obstacles, table);
  const Hand_planner_result result = plan_hand_grasps(hand, scene, options_for(object, 96));
  ASSERT_FALSE(result.grasps.empty());
  const Box_3 shelf_box = bounding_box(shelf);
  for (const Planned_grasp& grasp : result.grasps) {
    const std::vector<Transform3> links = link_transforms(hand, grasp.hand.palm, grasp.hand.joints);
    EXPECT_GE(testing::hand_lowest_z(hand, links), table - Closing_options{}.penetration_tolerance - 1e-6);
    EXPECT_LE(testing::hand_depth_in_boxes(hand, links, {shelf_box}), Closing_options{}.penetration_tolerance + 1e-6);
  }
  EXPECT_GT(result.summary.approach_blocked + result.summary.start_in_collision, 0);
}

TEST(HandPlanner, AnAllInvalidSceneEndsAtTheInvalidBudget) {
  // the object sits inside a closed shell: every start pose or approach hits the shell first
  const Hand hand = builtin_hand("barrett");
  const Triangle_mesh object = box_mesh({20, 20, 20});
  Triangle_mesh shell = box_mesh({600, 600, 600});
  for (Mesh_triangle& t : shell.triangles) std::swap(t[1], t[2]);  // inward: a room around the object
  const std::vector<Triangle_mesh> obstacles{shell};
  const Grasp_scene scene(object, obstacles, std::nullopt);
  Hand_planner_options options = options_for(object, 400);
  options.max_invalid = 40;
  const Hand_planner_result result = plan_hand_grasps(hand, scene, options);
  EXPECT_TRUE(result.grasps.empty());
  EXPECT_LE(result.summary.postures, 40 + options.chains);
  for (const std::string& stop : result.summary.chain_stops) EXPECT_EQ(stop, "invalid");
}

TEST(HandPlanner, BadOptionsThrow) {
  const Hand hand = builtin_hand("parallel-jaw");
  const Triangle_mesh object = box_mesh({20, 20, 20});
  const Grasp_scene scene(object, {}, std::nullopt);
  Hand_planner_options options = options_for(object, 10);
  options.chains = 0;
  EXPECT_THROW((void)plan_hand_grasps(hand, scene, options), Error);
  options = options_for(object, 10);
  options.mu = -1.0;
  EXPECT_THROW((void)plan_hand_grasps(hand, scene, options), Error);
  options = options_for(object, 10);
  options.frame.r_max = 0.0;
  EXPECT_THROW((void)plan_hand_grasps(hand, scene, options), Error);
}

}  // namespace
}  // namespace poinsot
