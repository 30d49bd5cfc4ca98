// Closing by rays against closing by conservative advancement (the baseline of `bench grasp`):
// the same outcomes and contacts over a sweep of postures, within a stated tolerance; and after
// every closing of either method the exact depth of the hand in the object is bounded.

#include <poinsot/synthesis/hand_closing.h>

#include "support/hand_checks.h"
#include "support/test_hands.h"
#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace poinsot {
namespace {

using testing::box_between;

struct Case {
  Hand hand;
  Triangle_mesh object;
  Box_3 box;
};

/// the number of the box's face planes within `within` of `p`: 2 near an edge, 3 near a corner
int faces_near(const Box_3& box, const Vector3& p, double within) {
  int count = 0;
  for (int k = 0; k < 3; ++k) count += (std::abs(p[k] - box.min[k]) < within) + (std::abs(p[k] - box.max[k]) < within);
  return count;
}

/// whether `normal` points into the box for every face through `p` (the normal cone of an edge or
/// a corner holds every inward contact normal there)
bool inward_at_edge(const Box_3& box, const Vector3& p, const Vector3& normal) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(p[k] - box.min[k]) < 1e-6 && normal[k] < -1e-9) return false;
    if (std::abs(p[k] - box.max[k]) < 1e-6 && normal[k] > 1e-9) return false;
  }
  return true;
}

std::vector<Case> cases() {
  const Triangle_mesh cube = box_between(Vector3(-20, -20, -20), Vector3(20, 20, 20));
  const Triangle_mesh book = box_between(Vector3(-30, -12, -40), Vector3(30, 12, 40));
  return {{testing::parallel_jaw(), cube, bounding_box(cube)},
          {testing::two_finger_gripper(), cube, bounding_box(cube)},
          {testing::two_finger_gripper(), book, bounding_box(book)}};
}

TEST(HandClosingMethods, RaysAndConservativeAdvancementAgree) {
  // The two methods differ where a link grazes the object within the contact tolerance without
  // touching it: advancement stops there (the gap fell below contact_tolerance / 2), rays go on
  // (nothing is hit). Elsewhere they stop every moving point at a gap in [0, contact_tolerance / 2]
  // (rays) or [0.4, 0.5) tolerances (advancement), so: approaches agree within 1 mm on most
  // postures, and there every contact clearly inside the tolerance (gap < 0.15 mm) has a match
  // on the same link within 2 mm (a line contact's centre moves along the line as the gap
  // changes) whose normal is within 8 degrees, unless it lies within 0.5 mm of an edge (where the
  // normal turns through the edge's cone).
  Closing_options rays_options;
  rays_options.max_back_offs = 0;
  Closing_options advancement_options = rays_options;
  advancement_options.method = Closing_method::conservative_advancement;
  int closed = 0, compared = 0, contacts = 0;
  for (const Case& c : cases()) {
    const Grasp_scene scene(c.object, {}, std::nullopt);
    const Posture_executor rays(c.hand, scene, rays_options);
    const Posture_executor advancement(c.hand, scene, advancement_options);
    for (const Transform3& palm : testing::palms_around(Vector3::Zero(), 220.0, 16, 2)) {
      const Hand_posture posture{palm, std::vector<double>(c.hand.dofs.size(), 0.0)};
      const Posture_execution a = rays.execute(posture);
      const Posture_execution b = advancement.execute(posture);
      ASSERT_EQ(a.outcome, b.outcome);
      EXPECT_EQ(b.rays_cast, 0u);
      if (a.outcome != Posture_outcome::closed) continue;
      ++closed;
      if (std::abs(a.approach_distance - b.approach_distance) > 1.0) continue;  // a graze
      ++compared;
      const Closed_hand& x = a.closings.front();
      const Closed_hand& y = b.closings.front();
      for (int pass = 0; pass < 2; ++pass) {
        const Closed_hand& one = pass == 0 ? x : y;
        const Closed_hand& other = pass == 0 ? y : x;
        for (const Hand_contact& contact : one.contacts) {
          if (contact.distance > 0.75 * rays_options.contact_tolerance) continue;
          ++contacts;
          if (faces_near(c.box, contact.point, 1e-6) >= 2) {
            EXPECT_TRUE(inward_at_edge(c.box, contact.point, contact.normal)) << contact.normal.transpose();
          }
          const bool on_edge = faces_near(c.box, contact.point, 0.5) >= 2;  // near an edge the normal turns
          bool matched = false;
          for (const Hand_contact& candidate : other.contacts)
            matched = matched || (candidate.link == contact.link && (candidate.point - contact.point).norm() < 2.0 &&
                                  (on_edge || candidate.normal.dot(contact.normal) > std::cos(8.0 * M_PI / 180.0)));
          EXPECT_TRUE(matched) << c.hand.name << ": link " << contact.link << " at " << contact.point.transpose()
                               << " normal " << contact.normal.transpose();
        }
      }
    }
  }
  EXPECT_GT(closed, 30);
  EXPECT_GE(compared, 3 * closed / 4);
  EXPECT_GT(contacts, 60);
}

TEST(HandClosingMethods, PenetrationAfterEveryClosingIsBounded) {
  // exact depth (box corners, capsule axes) of every posed link in the object, for both methods
  for (Closing_method method : {Closing_method::rays, Closing_method::conservative_advancement}) {
    Closing_options options;
    options.method = method;
    for (const Case& c : cases()) {
      const Grasp_scene scene(c.object, {}, std::nullopt);
      const Posture_executor executor(c.hand, scene, options);
      int closings = 0;
      for (const Transform3& palm : testing::palms_around(Vector3(3, -2, 1), 220.0, 24, 3)) {
        const Posture_execution result = executor.execute(Hand_posture{palm, std::vector<double>(c.hand.dofs.size(), 0.0)});
        for (const Closed_hand& closed : result.closings) {
          ++closings;
          const std::vector<Transform3> links = link_transforms(c.hand, closed.palm, closed.joints);
          EXPECT_LE(testing::hand_depth_in_boxes(c.hand, links, {c.box}), options.penetration_tolerance);
          EXPECT_GE(closed.min_distance, -options.penetration_tolerance);
          EXPECT_NEAR(hand_object_distance(c.hand, scene, links), closed.min_distance, 1e-9);
        }
      }
      EXPECT_GT(closings, 30);
    }
  }
}

}  // namespace
}  // namespace poinsot
