// Regression (issue 10, bench grasp): the bench's generated cylinder got "best Q1 0.000, r_ball
// 0.000". The Barrett closing below (two finger links on one facet of the 48-sided cylinder,
// one on the opposite side) is force closure exactly, by a margin below floating-point
// resolution (the exact hull's m_ball is 3e-17; every floating-point test calls it marginal).
// FC_Test_1 reported `Q1 = 0` for it, the LP objective of a basis it could not solve, and
// `Q1` is minimised, so this grasp ranked best. A `Q1` is a positive LP optimum or absent.

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/hand_json.h>
#include <poinsot/synthesis/hand_planner.h>

#include <gtest/gtest.h>

#include <cmath>

namespace poinsot {
namespace {

Closed_hand cylinder_closing() {
  Closed_hand closed;
  auto add = [&](Vector3 point, Vector3 normal, int link) {
    Hand_contact c;
    c.point = point;
    c.normal = normal;
    c.link = link;
    c.mu = 1.0;
    c.model = Contact_model::hard;
    closed.contacts.push_back(c);
  };
  add({-39, -27.767366910193232, -21.306650015305223}, {0, 0.7518398074789775, 0.65934581510006862}, 3);
  add({5, 24.748737341529157, -24.748737341529168}, {4.2811699174005569e-14, -0.72641067083738098, 0.68726089463433482}, 6);
  add({17, -27.767366910193232, -21.306650015305223}, {0, 0.7518398074789775, 0.65934581510006862}, 8);
  return closed;
}

TEST(HandPlannerQ1Regression, AClosingFcBelowFloatingPointResolutionHasNoQ1OfZero) {
  Posture_frame frame;
  frame.centre = Vector3::Zero();
  frame.r_max = 78.262379212492647;
  const std::optional<Scored_closing> scored = score_closing(cylinder_closing(), frame, 12);
  ASSERT_TRUE(scored.has_value());
  // the exact verdict stands (check3d's fc1, fc2, rayshoot and hull all say force closure)
  EXPECT_TRUE(scored->fc1.force_closure());
  EXPECT_TRUE(scored->fc1.exact);
  // ... but no Q1 of 0: either a positive optimum or none, with a note saying why
  if (scored->fc1.quality.q1) {
    EXPECT_GT(*scored->fc1.quality.q1, 0.0);
  } else {
    EXPECT_NE(scored->fc1.note.find("no Q1"), std::string::npos) << scored->fc1.note;
  }
  // the floating-point hull agrees that there is no measurable ball
  EXPECT_LT(std::abs(scored->hull.quality.r_ball_l1.value_or(0.0)), 1e-12);
}

TEST(HandPlannerQ1Regression, BenchCylinderGraspsHaveAPositiveQ1AndBall) {
  // the bench's cylinder and options (`poinsot bench grasp --objects cylinder --postures 40`)
  const Triangle_mesh cylinder = cylinder_mesh(35, 70, 48);
  const Hand hand = builtin_hand("barrett");
  const Grasp_scene scene(cylinder, {}, std::nullopt);
  Hand_planner_options options;
  options.postures = 40;
  options.seed = 1;
  options.top = 3;
  const Mesh_properties properties = mesh_properties(cylinder);
  options.frame.centre = properties.volume_centroid;
  options.frame.r_max = max_distance_from(cylinder, options.frame.centre);
  const Hand_planner_result result = plan_hand_grasps(hand, scene, options);
  ASSERT_FALSE(result.grasps.empty());
  double previous = 0.0;
  for (const Planned_grasp& grasp : result.grasps) {
    ASSERT_TRUE(grasp.fc1.force_closure());
    ASSERT_TRUE(grasp.fc1.quality.q1.has_value());
    EXPECT_GT(*grasp.fc1.quality.q1, 0.0);
    EXPECT_GE(*grasp.fc1.quality.q1, previous);  // best first
    previous = *grasp.fc1.quality.q1;
  }
  EXPECT_GT(result.grasps[0].hull.quality.r_ball_l1.value_or(0.0), 0.0);
}

}  // namespace
}  // namespace poinsot
