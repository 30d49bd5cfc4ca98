// The closing's look-ahead (finger_closing.cpp): each self pair searched ahead by conservative
// advancement along the current motion, and each link's ray search started at the earliest
// broad-phase bound of its shapes. Neither may skip a contact: on random postures of the
// Barrett and the four-finger hand, closing by rays stops the fingers where closing by FCL
// conservative advancement does (an independent method: distance queries only), no closed hand
// passes through itself, and a closing repeated gives the same pose.

#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/hand_json.h>
#include <poinsot/synthesis/hand_closing.h>
#include <poinsot/synthesis/hand_posture.h>
#include <poinsot/synthesis/random.h>

#include "support/test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace poinsot {
namespace {

struct Case {
  std::string hand;
  Triangle_mesh object;
  double r_max;
};

std::vector<Case> cases() {
  return {{"barrett", testing::box_between(Vector3(-40, -40, -40), Vector3(40, 40, 40)), 40.0},
          {"barrett", icosphere(3, 45), 45.0},
          {"four-finger", testing::box_between(Vector3(-40, -40, -40), Vector3(40, 40, 40)), 40.0},
          {"four-finger", icosphere(3, 45), 45.0}};
}

TEST(HandClosingLookahead, RaysStopTheFingersWhereAdvancementDoes) {
  // Both methods stop a moving point at a gap in [0, contact_tolerance / 2] (rays) or [0.4, 0.5)
  // tolerances (advancement) before its first contact, so a finger DOF stopped by a contact differs
  // by at most about contact_tolerance / (its smallest lever arm, ~10 mm) = 0.02 rad, unless a link
  // grazes the object within the tolerance (advancement stops there, rays go on); a skipped contact
  // would let the finger close much farther (to its limit or into a later contact).
  Closing_options rays_options;
  rays_options.max_back_offs = 0;
  Closing_options advancement_options = rays_options;
  advancement_options.method = Closing_method::conservative_advancement;
  int compared = 0, agreeing = 0;
  for (const Case& c : cases()) {
    const Hand hand = builtin_hand(c.hand);
    const Grasp_scene scene(c.object, {}, std::nullopt);
    const Posture_executor rays(hand, scene, rays_options), advancement(hand, scene, advancement_options);
    Posture_frame frame;
    frame.centre = Vector3::Zero();
    frame.r_max = c.r_max;
    Random random(11);
    for (int k = 0; k < 12; ++k) {
      const Posture_variables v = random_posture(hand, frame, random);
      const Hand_posture posture{posture_palm(hand, frame, v), posture_dofs(hand, v)};
      const Posture_execution a = rays.execute(posture), b = advancement.execute(posture);
      ASSERT_EQ(a.outcome, b.outcome) << c.hand << " posture " << k;
      if (a.outcome != Posture_outcome::closed) continue;
      const Closed_hand& x = a.closings.front();
      // no closed hand passes through itself (the self pairs' look-ahead skipped no self contact)
      const std::vector<Transform3> links = link_transforms(hand, x.palm, x.joints);
      EXPECT_FALSE(hand_collides(hand, scene, links, rays_options.penetration_tolerance)) << c.hand << " posture " << k;
      EXPECT_GE(x.min_distance, -rays_options.penetration_tolerance);
      if (std::abs(a.approach_distance - b.approach_distance) > 1.0) continue;  // a graze on the approach
      const Closed_hand& y = b.closings.front();
      for (std::size_t d = 0; d < hand.dofs.size(); ++d) {
        if (hand.dofs[d].close == 0.0) continue;
        ++compared;
        agreeing += std::abs(x.dofs[d] - y.dofs[d]) <= 0.02;
      }
    }
  }
  std::printf("finger DOFs compared %d, agreeing within 0.02 rad %d\n", compared, agreeing);
  EXPECT_GT(compared, 60);
  // (measured: all 216 agree; a look-ahead that skips 0.1 rad past its bound makes 3 disagree)
  EXPECT_GE(agreeing, compared - compared / 100);
}

TEST(HandClosingLookahead, ARepeatedClosingGivesTheSamePose) {
  // the searches' caches and the per-thread ray buffers carry nothing from one posture to the next
  const Hand hand = builtin_hand("four-finger");
  const Triangle_mesh sphere = icosphere(3, 45);
  const Grasp_scene scene(sphere, {}, std::nullopt);
  const Posture_executor executor(hand, scene, Closing_options{});
  Posture_frame frame;
  frame.centre = Vector3::Zero();
  frame.r_max = 45.0;
  Random random(5);
  std::vector<Hand_posture> postures;
  for (int k = 0; k < 4; ++k) {
    const Posture_variables v = random_posture(hand, frame, random);
    postures.push_back({posture_palm(hand, frame, v), posture_dofs(hand, v)});
  }
  std::vector<Posture_execution> first;
  for (const Hand_posture& p : postures) first.push_back(executor.execute(p));
  int closings = 0;
  for (std::size_t k = postures.size(); k-- > 0;) {  // in the reverse order
    const Posture_execution again = executor.execute(postures[k]);
    ASSERT_EQ(again.outcome, first[k].outcome);
    ASSERT_EQ(again.closings.size(), first[k].closings.size());
    for (std::size_t i = 0; i < again.closings.size(); ++i, ++closings) {
      EXPECT_EQ(again.closings[i].joints, first[k].closings[i].joints);
      EXPECT_EQ(again.closings[i].contacts.size(), first[k].closings[i].contacts.size());
    }
  }
  EXPECT_GT(closings, 3);
}

}  // namespace
}  // namespace poinsot
