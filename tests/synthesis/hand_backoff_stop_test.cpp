// The back-off loop's second stop rule (hands-research risk 4; Closing_options::
// stop_when_fingers_limited): the closings it keeps are exactly the first ones of the loop
// without the rule, and it stops only after a closing with too few contacts whose fingers
// all but one closed to their limit or past the object.

#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/hand_json.h>
#include <poinsot/synthesis/hand_closing.h>
#include <poinsot/synthesis/hand_posture.h>
#include <poinsot/synthesis/random.h>

#include <gtest/gtest.h>

namespace poinsot {
namespace {

TEST(HandBackOffStop, TheRuleKeepsAPrefixAndStopsOnlyWhenTheFingersAreSpent) {
  const Triangle_mesh sphere = icosphere(3, 45);
  const Hand hand = builtin_hand("barrett");
  const Grasp_scene scene(sphere, {}, std::nullopt);
  Posture_frame frame;
  frame.centre = Vector3::Zero();
  frame.r_max = 45.0;
  Closing_options with, without;
  with.stop_when_fingers_limited = true;
  without.stop_when_fingers_limited = false;
  const Posture_executor stopping(hand, scene, with), full(hand, scene, without);
  Random random(3);
  int shortened = 0;
  for (int k = 0; k < 8; ++k) {
    const Posture_variables v = random_posture(hand, frame, random);
    const Hand_posture posture{posture_palm(hand, frame, v), posture_dofs(hand, v)};
    const Posture_execution a = stopping.execute(posture), b = full.execute(posture);
    ASSERT_EQ(a.outcome, b.outcome);
    ASSERT_LE(a.closings.size(), b.closings.size());
    for (std::size_t i = 0; i < a.closings.size(); ++i) {
      EXPECT_EQ(a.closings[i].dofs, b.closings[i].dofs) << "posture " << k << " closing " << i;
      EXPECT_EQ(a.closings[i].contacts.size(), b.closings[i].contacts.size());
    }
    if (a.closings.size() < b.closings.size()) {
      ++shortened;
      // the last kept closing has fewer than 3 contacts, and at most one finger DOF still
      // touches the object below its limit
      const Closed_hand& last = a.closings.back();
      EXPECT_LT(last.contacts.size(), 3u);
      int live = 0;
      for (int d = 1; d <= 3; ++d) {
        bool touches = false;
        for (const Hand_contact& c : last.contacts)
          for (const Hand_joint& joint : hand.joints)
            touches = touches || (joint.dof == d && joint.child_link == c.link);
        if (touches && last.dofs[d] < hand.dofs[d].max - 1e-9) ++live;
      }
      EXPECT_LE(live, 1);
      // every closing after it, without the rule, has fewer than 3 contacts too
      for (std::size_t i = a.closings.size(); i < b.closings.size(); ++i) EXPECT_LT(b.closings[i].contacts.size(), 3u);
    }
  }
  EXPECT_GT(shortened, 0);
}

}  // namespace
}  // namespace poinsot
