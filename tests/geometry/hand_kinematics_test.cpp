// Forward kinematics of the built-in hands (geometry/hand.h, loaded by io/hand_json.h) against
// poses computed by hand from the sources: GraspIt's BH8-280 checkpoints (hands-research.md
// 2.2), the Franka Hand's pad faces (5.3), and the four-finger hand's opposed thumb and tilted
// approach (2.8, thesis l. 1821-1826); DOF-to-joint couplings; `validate_hand` on broken hands.

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/hand.h>
#include <poinsot/io/hand_json.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace poinsot {
namespace {

using ::testing::HasSubstr;

constexpr double degree = std::numbers::pi / 180.0;

/// A hand posed at DOF values `dofs` (the palm at the identity).
struct Posed {
  const Hand& hand;
  std::vector<double> q;
  std::vector<Transform3> links;

  Posed(const Hand& h, const std::vector<double>& dofs)
      : hand(h), q(joint_values_from_dofs(h, dofs)), links(link_transforms(h, Transform3::Identity(), q)) {}

  const Transform3& link(const std::string& name) const { return links.at(hand.link_index(name)); }
  Joint_axis axis(const std::string& joint) const { return joint_axis(hand, links, hand.joint_index(joint)); }
  double joint_value(const std::string& joint) const { return q.at(hand.joint_index(joint)); }
  /// the world pose of shape `index` of link `name`.
  Transform3 shape(const std::string& name, std::size_t index) const {
    return link(name) * hand.links.at(hand.link_index(name)).shapes.at(index).pose;
  }
};

void expect_near(const Vector3& actual, const Vector3& expected, double tolerance) {
  EXPECT_LT((actual - expected).norm(), tolerance)
      << "actual (" << actual.transpose() << "), expected (" << expected.transpose() << ")";
}

// ---------------------------------------------------------------- Barrett BH8-280 (5.2)

/// DOF values [spread, f1, f2, f3] in degrees.
std::vector<double> barrett_dofs(double spread, double f1, double f2, double f3) {
  return {spread * degree, f1 * degree, f2 * degree, f3 * degree};
}

TEST(BarrettKinematics, ProximalAxesAtSpreadZeroFaceTheFixedFinger) {
  const Hand hand = builtin_hand("barrett");
  const Posed posed(hand, barrett_dofs(0, 0, 0, 0));
  // hands-research 2.2: F1/F2 proximal axes at (+-25, 50, -3.32), F3's at (0.8, -50, -3.05).
  expect_near(posed.axis("F1_prox").point, {25, 50, -3.32}, 1e-12);
  expect_near(posed.axis("F2_prox").point, {-25, 50, -3.32}, 1e-12);
  expect_near(posed.axis("F3_prox").point, {0.8, -50, -3.05}, 1e-12);
  // F1 and F2 close about +x, F3 about -x: the opposed preshape.
  expect_near(posed.axis("F1_prox").direction, {1, 0, 0}, 1e-12);
  expect_near(posed.axis("F2_prox").direction, {1, 0, 0}, 1e-12);
  expect_near(posed.axis("F3_prox").direction, {-1, 0, 0}, 1e-12);
  // The spread axes are vertical through the chain bases (+-25, 0).
  expect_near(posed.axis("F1_spread").point, {25, 0, -3.32}, 1e-12);
  EXPECT_NEAR(std::abs(posed.axis("F1_spread").direction.z()), 1.0, 1e-12);
}

TEST(BarrettKinematics, SpreadNinetyMovesTheSpreadingFingersToTheSides) {
  const Hand hand = builtin_hand("barrett");
  const Posed posed(hand, barrett_dofs(90, 0, 0, 0));
  expect_near(posed.axis("F1_prox").point, {75, 0, -3.32}, 1e-12);
  expect_near(posed.axis("F2_prox").point, {-75, 0, -3.32}, 1e-12);
  expect_near(posed.axis("F3_prox").point, {0.8, -50, -3.05}, 1e-12);  // F3 does not spread
  // Both proximal axes now point along y, in opposite senses (the fingers swing symmetrically).
  EXPECT_NEAR(std::abs(posed.axis("F1_prox").direction.y()), 1.0, 1e-12);
  EXPECT_NEAR(posed.axis("F1_prox").direction.dot(posed.axis("F2_prox").direction), -1.0, 1e-12);
}

TEST(BarrettKinematics, SpreadOneEightyPutsFingerOneBesideTheFixedFinger) {
  // At spread 180 F1's proximal link runs parallel to F3's, their axes 25 mm apart in x (24.2
  // + 0.8 for the DH d = -0.8 of F1's proximal joint, minus F3's 0.8): the radius-12.5 capsules
  // touch.
  const Hand hand = builtin_hand("barrett");
  const Posed posed(hand, barrett_dofs(180, 0, 0, 0));
  const Transform3& f1 = posed.link("F1_proximal");
  const Transform3& f3 = posed.link("F3_proximal");
  expect_near(f1.linear().col(0), f3.linear().col(0), 1e-12);
  expect_near(f1.translation() - f3.translation(), {25.0, 0.0, -0.27}, 1e-9);
}

TEST(BarrettKinematics, DistalLinksPointFortyDegreesUpAtZeroDof) {
  // The distal link's angle is -2.46 + 42.46 = 40 degrees from the palm plane towards +z
  // (the approach side), for every finger.
  const Hand hand = builtin_hand("barrett");
  const Posed posed(hand, barrett_dofs(0, 0, 0, 0));
  for (const std::string name : {"F1_distal", "F2_distal", "F3_distal"}) {
    const Vector3 x = posed.link(name).linear().col(0);
    EXPECT_NEAR(x.z(), std::sin(40 * degree), 1e-12) << name;
    EXPECT_NEAR(std::hypot(x.x(), x.y()), std::cos(40 * degree), 1e-12) << name;
  }
  // F1 and F2 point outwards along +y, F3 along -y.
  EXPECT_GT(posed.link("F1_distal").linear()(1, 0), 0.7);
  EXPECT_LT(posed.link("F3_distal").linear()(1, 0), -0.7);
}

TEST(BarrettKinematics, ClosedFingerPutsTheDistalAxisOverThePalm) {
  // f1 = 140 degrees: the proximal angle is 137.54; the distal joint axis passes through the
  // proximal link's end, (25 - 0.8, 50 + 70 cos 137.54, -3.32 + 70 sin 137.54) = (24.2, -1.64,
  // 43.94): z about 44 mm, almost over the palm centre (hands-research 2.2).
  const Hand hand = builtin_hand("barrett");
  const Posed posed(hand, barrett_dofs(0, 140, 140, 0));
  const double angle = 137.54 * degree;
  const Vector3 expected(24.2, 50 + 70 * std::cos(angle), -3.32 + 70 * std::sin(angle));
  expect_near(posed.axis("F1_dist").point, expected, 1e-9);
  EXPECT_NEAR(expected.z(), 44.0, 0.1);
  EXPECT_NEAR(expected.y(), -1.6, 0.1);
  // F2 closes in the same way, but both proximal axes point along +x, so the DH d = -0.8
  // shifts F2 to x = -25 - 0.8 (not a mirror image of F1).
  expect_near(posed.axis("F2_dist").point, {-25.8, expected.y(), expected.z()}, 1e-9);
}

TEST(BarrettKinematics, DistalJointsFollowAThirdOfTheirFinger) {
  const Hand hand = builtin_hand("barrett");
  for (const double f : {0.0, 30.0, 90.0, 140.0}) {
    const Posed posed(hand, barrett_dofs(45, f, f / 2, 0));
    EXPECT_NEAR(posed.joint_value("F1_prox"), f * degree, 1e-15);
    EXPECT_NEAR(posed.joint_value("F1_dist"), f * degree / 3.0, 1e-15);
    EXPECT_NEAR(posed.joint_value("F2_dist"), f * degree / 6.0, 1e-15);
    EXPECT_NEAR(posed.joint_value("F3_dist"), 0.0, 1e-15);
    EXPECT_NEAR(posed.joint_value("F1_spread"), 45 * degree, 1e-15);
    EXPECT_NEAR(posed.joint_value("F2_spread"), 45 * degree, 1e-15);
    // Relative to the knuckle the distal link turns about the parallel joint axes by
    // (f - 2.46) + (f / 3 + 42.46) = 4 f / 3 + 40 degrees.
    const Vector3 distal_x = posed.link("F1_knuckle").linear().transpose() * posed.link("F1_distal").linear().col(0);
    EXPECT_NEAR(distal_x.z(), 0.0, 1e-12);
    EXPECT_NEAR(
        std::remainder(std::atan2(distal_x.y(), distal_x.x()) - (4 * f / 3 + 40) * degree, 2 * std::numbers::pi), 0.0,
        1e-12);
  }
}

// ---------------------------------------------------------------- Franka Hand (5.3)

TEST(FrankaKinematics, PadInnerFacesAreAtPlusMinusQMinusTwoHundredthsOfAMillimetre) {
  const Hand hand = builtin_hand("parallel-jaw");
  for (const double q : {0.0, 5.0, 20.0, 40.0}) {
    const Posed posed(hand, {q});
    for (const auto& [name, sign] : {std::pair<std::string, double>{"leftfinger", 1.0}, {"rightfinger", -1.0}}) {
      const Hand_link& link = hand.links.at(hand.link_index(name));
      ASSERT_TRUE(link.shapes.at(0).pad) << name;
      const auto& box = std::get<Box_shape>(link.shapes.at(0).geometry);
      const Transform3 pad = posed.shape(name, 0);
      EXPECT_TRUE(pad.linear().isApprox(Eigen::Matrix3d::Identity()));
      const double inner = pad.translation().y() - sign * box.half_extents.y();
      EXPECT_NEAR(inner, sign * (q - 0.02), 1e-12) << name << " at q = " << q;
      // The pads span z = 94.4 .. 112.9 mm in the hand frame, around the TCP at 103.4.
      EXPECT_NEAR(pad.translation().z() - box.half_extents.z(), 94.4, 1e-12);
      EXPECT_NEAR(pad.translation().z() + box.half_extents.z(), 112.9, 1e-12);
    }
  }
  ASSERT_TRUE(hand.tcp.has_value());
  expect_near(*hand.tcp, {0, 0, 103.4}, 1e-12);
}

TEST(FrankaKinematics, OneDofDrivesTwoMirroredPrismaticJoints) {
  const Hand hand = builtin_hand("parallel-jaw");
  ASSERT_EQ(hand.dofs.size(), 1u);
  EXPECT_EQ(dof_joint_type(hand, 0), Joint_type::prismatic);
  const Posed posed(hand, {12.5});
  EXPECT_EQ(posed.joint_value("finger_joint1"), 12.5);
  EXPECT_EQ(posed.joint_value("finger_joint2"), 12.5);
  expect_near(posed.axis("finger_joint1").direction, {0, 1, 0}, 1e-15);
  expect_near(posed.axis("finger_joint2").direction, {0, -1, 0}, 1e-15);
  expect_near(posed.link("leftfinger").translation(), {0, 12.5, 58.4}, 1e-12);
  expect_near(posed.link("rightfinger").translation(), {0, -12.5, 58.4}, 1e-12);
  // Closing moves the DOF towards 0; the open hand is at 40 mm.
  EXPECT_EQ(hand.dofs[0].close, -1);
  EXPECT_EQ(hand.search.open_posture, std::vector<double>{40.0});
}

TEST(FrankaKinematics, DiagonalFingerBoxesAreRolledThirtyDegrees) {
  const Hand hand = builtin_hand("parallel-jaw");
  const Posed posed(hand, {40.0});
  const Transform3 left = posed.shape("leftfinger", 3), right = posed.shape("rightfinger", 3);
  EXPECT_TRUE(left.linear().isApprox(Eigen::AngleAxisd(30 * degree, Vector3::UnitX()).toRotationMatrix()));
  EXPECT_TRUE(right.linear().isApprox(Eigen::AngleAxisd(-30 * degree, Vector3::UnitX()).toRotationMatrix()));
  expect_near(left.translation(), {0, 40 + 15.9, 58.4 + 28.35}, 1e-12);
}

// ---------------------------------------------------------------- four-finger hand (2.8)

/// all twelve DOFs at zero except those named (degrees).
std::vector<double> four_finger_dofs(const Hand& hand, const std::vector<std::pair<std::string, double>>& values) {
  std::vector<double> dofs(hand.dofs.size(), 0.0);
  for (const auto& [name, value] : values) dofs.at(hand.dof_index(name)) = value * degree;
  return dofs;
}

TEST(FourFingerKinematics, ThumbIsOpposedToTheFingers) {
  // DLR.xml's thumb base T(-44.5493, 26.5, 19.85) Rx(180) Rz(90) (the SAH's l1 = -90): at zero
  // DOF the thumb points out of the palm along -x, the fingers along +y from y = 134.5.
  const Hand hand = builtin_hand("four-finger");
  const Posed posed(hand, four_finger_dofs(hand, {}));
  expect_near(posed.link("thumb_proximal").linear().col(0), {-1, 0, 0}, 1e-12);
  expect_near(posed.link("thumb_proximal").translation(), {-44.5493 - 100.35, 26.5, 19.85}, 1e-9);
  expect_near(posed.link("middle_proximal").linear().col(0), {0, 1, 0}, 1e-12);
  expect_near(posed.link("middle_proximal").translation(), {0, 134.5 + 100.35, 0}, 1e-9);
  // The index and ring fingers are rolled +-6 degrees about x and sit at z = +-39.07.
  EXPECT_NEAR(posed.link("index_proximal").translation().z(), 39.0717 + 100.35 * std::sin(6 * degree), 1e-9);
  EXPECT_NEAR(posed.link("ring_proximal").translation().z(), -39.0717 - 100.35 * std::sin(6 * degree), 1e-9);
  // The thumb's base flexion axis is -z: flexing by 30 degrees turns it towards the fingers
  // (+y), the fingers' base flexion turns them towards the thumb's side of the palm (-x).
  const Posed flexed(hand, four_finger_dofs(hand, {{"thumb_base", 30}, {"middle_base", 30}}));
  expect_near(flexed.link("thumb_proximal").linear().col(0), {-std::cos(30 * degree), std::sin(30 * degree), 0}, 1e-12);
  expect_near(flexed.link("middle_proximal").linear().col(0), {-std::sin(30 * degree), std::cos(30 * degree), 0},
              1e-12);
}

TEST(FourFingerKinematics, ApproachIsThirtyDegreesFromThePalmPlane) {
  // GraspIt's DLR approach is the palm normal (-1, 0, 0); the thesis tilts it to 30 degrees
  // from the palm plane (l. 1826).
  const Hand hand = builtin_hand("four-finger");
  const Vector3 normal(-1, 0, 0);
  EXPECT_NEAR(std::asin(hand.approach_direction.dot(normal)), 30 * degree, 1e-12);
  EXPECT_NEAR(hand.approach_direction.norm(), 1.0, 1e-15);
  EXPECT_EQ(hand.search.posture, "four-finger");
  ASSERT_EQ(hand.search.preshape_dofs.size(), 4u);
  for (const int d : hand.search.preshape_dofs) EXPECT_EQ(hand.dofs[d].close, 0);
}

TEST(FourFingerKinematics, DistalJointFollowsTheCurlAndStartsStraight) {
  const Hand hand = builtin_hand("four-finger");
  for (const double curl : {0.0, 40.0, 100.0}) {
    const Posed posed(hand, four_finger_dofs(hand, {{"index_curl", curl}}));
    EXPECT_NEAR(posed.joint_value("index_middle_flex"), curl * degree, 1e-15);
    EXPECT_NEAR(posed.joint_value("index_distal_flex"), 1.047619048 * curl * degree, 1e-15);
    // The distal capsule runs along its link's z axis; at curl 0 it continues the intermediate link.
    const Vector3 intermediate = posed.link("index_intermediate").linear().col(0);
    const Vector3 distal = posed.link("index_distal").linear().col(2);
    EXPECT_NEAR(intermediate.dot(distal), std::cos(1.047619048 * curl * degree), 1e-12);
  }
  // Each of the 12 DOFs drives the joints of one finger only; 4 chains of 4 joints.
  EXPECT_EQ(hand.joints.size(), 16u);
  EXPECT_EQ(hand.dofs.size(), 12u);
}

// ---------------------------------------------------------------- the contract itself

TEST(HandKinematics, JointTransformIsBeforeMotionAfter) {
  Hand_joint joint;
  joint.type = Joint_type::revolute;
  joint.before = Transform3(Eigen::Translation3d(1, 2, 3));
  joint.axis = Vector3::UnitY();
  joint.after = Transform3(Eigen::Translation3d(4, 0, 0));
  joint.offset = 0.25;
  const Transform3 t = joint_transform(joint, 0.5);
  const Transform3 expected =
      joint.before * Transform3(Eigen::AngleAxisd(0.75, Vector3::UnitY())) * Transform3(Eigen::Translation3d(4, 0, 0));
  EXPECT_TRUE(t.isApprox(expected, 1e-15));
  joint.type = Joint_type::prismatic;
  expect_near(joint_transform(joint, 0.5).translation(), {1 + 4, 2 + 0.75, 3}, 1e-15);
  joint.type = Joint_type::fixed;
  expect_near(joint_transform(joint, 0.5).translation(), {5, 2, 3}, 1e-15);
}

TEST(HandKinematics, PalmPoseComposesWithEveryLink) {
  const Hand hand = builtin_hand("barrett");
  const std::vector<double> q = joint_values_from_dofs(hand, barrett_dofs(30, 20, 40, 60));
  const Transform3 palm = Eigen::Translation3d(10, -20, 30) * Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized());
  const std::vector<Transform3> at_identity = link_transforms(hand, Transform3::Identity(), q);
  const std::vector<Transform3> moved = link_transforms(hand, palm, q);
  for (std::size_t i = 0; i < at_identity.size(); ++i) EXPECT_TRUE(moved[i].isApprox(palm * at_identity[i], 1e-12));
}

TEST(HandKinematics, EveryBuiltinHandValidatesAndStatesItsSources) {
  for (const std::string& name : builtin_hand_names()) {
    const Hand hand = builtin_hand(name);
    EXPECT_NO_THROW(validate_hand(hand)) << name;
    EXPECT_FALSE(hand.sources.empty()) << name;
    EXPECT_FALSE(hand.notes.empty()) << name;
    for (std::size_t d = 0; d < hand.dofs.size(); ++d)
      EXPECT_NE(dof_joint_type(hand, static_cast<int>(d)), Joint_type::fixed);
    // The open posture is inside every joint's limits.
    const std::vector<double> q = joint_values_from_dofs(hand, hand.search.open_posture);
    for (std::size_t j = 0; j < hand.joints.size(); ++j)
      if (hand.joints[j].type != Joint_type::fixed) {
        EXPECT_GE(q[j], hand.joints[j].lower - 1e-12) << name << " " << hand.joints[j].name;
        EXPECT_LE(q[j], hand.joints[j].upper + 1e-12) << name << " " << hand.joints[j].name;
      }
  }
}

TEST(HandKinematics, ValidateHandNamesTheBrokenPart) {
  const Hand good = builtin_hand("barrett");
  auto message = [](const Hand& hand) {
    try {
      validate_hand(hand);
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  Hand hand = good;
  hand.joints[1].axis = Vector3(0, 0, 2);
  EXPECT_THAT(message(hand), HasSubstr("joint 'F1_prox': axis is not a unit vector"));
  hand = good;
  hand.dofs[0].min = 1.0;
  hand.dofs[0].max = 0.0;
  EXPECT_THAT(message(hand), HasSubstr("dof 'spread'"));
  hand = good;
  hand.search.open_posture.pop_back();
  EXPECT_THAT(message(hand), HasSubstr("search.open_posture"));
  hand = good;
  hand.links[1].model = Contact_model::soft;
  EXPECT_THAT(message(hand), HasSubstr("a soft link needs torsion > 0"));
}

// ---------------------------------------------------------------- no self-overlap when open

/// returns whether `p` (in the shape's frame) is inside the shape by more than `margin`.
bool inside(const Shape_geometry& geometry, const Vector3& p, double margin) {
  return std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) {
          return ((s.half_extents - p.cwiseAbs()).array() > margin).all();
        } else if constexpr (std::is_same_v<S, Capsule_shape>) {
          const Vector3 axis(std::clamp(p.x(), -s.half_length, s.half_length), 0, 0);
          return (p - axis).norm() < s.radius - margin;
        } else if constexpr (std::is_same_v<S, Cylinder_shape>) {
          return std::abs(p.x()) < s.half_length - margin && std::hypot(p.y(), p.z()) < s.radius - margin;
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          return p.norm() < s.radius - margin;
        } else {
          return false;
        }
      },
      geometry);
}

/// returns a half-size of a box around the shape (in its frame).
Vector3 extent(const Shape_geometry& geometry) {
  return std::visit(
      [](const auto& s) -> Vector3 {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>)
          return s.half_extents;
        else if constexpr (std::is_same_v<S, Capsule_shape>)
          return Vector3(s.half_length + s.radius, s.radius, s.radius);
        else if constexpr (std::is_same_v<S, Cylinder_shape>)
          return Vector3(s.half_length, s.radius, s.radius);
        else if constexpr (std::is_same_v<S, Sphere_shape>)
          return Vector3::Constant(s.radius);
        else
          return Vector3::Zero();
      },
      geometry);
}

/// returns the names of the first pair of links that overlap by more than `margin` mm, among
/// the pairs that are neither adjacent nor ignored (sampled on a `step` mm grid), or "".
std::string overlapping_links(const Hand& hand, const std::vector<double>& dofs, double step, double margin) {
  const std::vector<Transform3> links =
      link_transforms(hand, Transform3::Identity(), joint_values_from_dofs(hand, dofs));
  auto exempt = [&](int a, int b) {
    const auto adjacent = [&](int child, int parent) {
      return hand.links[child].parent_joint >= 0 && hand.joints[hand.links[child].parent_joint].parent_link == parent;
    };
    if (adjacent(a, b) || adjacent(b, a)) return true;
    for (const auto& [x, y] : hand.ignore_pairs)
      if ((x == a && y == b) || (x == b && y == a)) return true;
    return false;
  };
  for (int a = 0; a < static_cast<int>(hand.links.size()); ++a)
    for (const Hand_shape& shape : hand.links[a].shapes) {
      const Vector3 half = extent(shape.geometry);
      for (double x = -half.x(); x <= half.x(); x += step)
        for (double y = -half.y(); y <= half.y(); y += step)
          for (double z = -half.z(); z <= half.z(); z += step) {
            const Vector3 local(x, y, z);
            if (!inside(shape.geometry, local, 0.0)) continue;
            const Vector3 world = links[a] * shape.pose * local;
            for (int b = a + 1; b < static_cast<int>(hand.links.size()); ++b) {
              if (exempt(a, b)) continue;
              for (const Hand_shape& other : hand.links[b].shapes)
                if (inside(other.geometry, (links[b] * other.pose).inverse() * world, margin))
                  return hand.links[a].name + " and " + hand.links[b].name;
            }
          }
    }
  return "";
}

TEST(HandKinematics, OpenBuiltinHandsDoNotOverlapThemselves) {
  // The planner rejects a self-colliding hand (SPEC 8): a built-in hand that overlapped
  // itself when open could never grasp. Links joined by a joint and `ignore_pairs` are exempt.
  for (const std::string& name : builtin_hand_names()) {
    const Hand hand = builtin_hand(name);
    EXPECT_EQ(overlapping_links(hand, hand.search.open_posture, 1.5, 0.1), "") << name;
  }
  // The Barrett at spread 90 and 180 (F1 beside F3, the capsules touching) is free too.
  const Hand barrett = builtin_hand("barrett");
  EXPECT_EQ(overlapping_links(barrett, barrett_dofs(90, 0, 0, 0), 1.5, 0.1), "");
  EXPECT_EQ(overlapping_links(barrett, barrett_dofs(180, 0, 0, 0), 1.5, 0.1), "");
  // The check finds overlaps: at spread 30 the simplified palm plate reaches into F2's
  // proximal capsule (which `ignore_pairs` exempts: the real palm is cut around the finger
  // bases), and fingers closed onto each other overlap.
  Hand bare = barrett;
  bare.ignore_pairs.clear();
  EXPECT_EQ(overlapping_links(bare, barrett_dofs(30, 0, 0, 0), 1.5, 0.1), "palm and F2_proximal");
  EXPECT_EQ(overlapping_links(barrett, barrett_dofs(30, 0, 0, 0), 1.5, 0.1), "");
  EXPECT_NE(overlapping_links(barrett, barrett_dofs(0, 140, 140, 140), 1.5, 0.1), "");
}

}  // namespace
}  // namespace poinsot
