#pragma once
/// \file coded_hands.h
/// Hands built in code, for the closing tests and `poinsot bench closing` (no hand file
/// needed): a two-finger revolute gripper whose fingers have a breakaway proximal/distal
/// coupling (a two-finger Barrett, distal at `dof / 3`), and a prismatic parallel jaw with the
/// Franka Hand's dimensions (`../shared/reference/hands-research.md` 5.3: pads, finger boxes
/// and the body's bounding box; franka_ros `franka_hand.xacro`). Lengths in mm, angles in rad.

#include <poinsot/geometry/hand.h>

#include <cmath>

namespace poinsot::coded_hands {

inline Transform3 translation(double x, double y, double z) {
  Transform3 t = Transform3::Identity();
  t.translation() = Vector3(x, y, z);
  return t;
}

inline Transform3 rotation(double angle, const Vector3& axis) {
  Transform3 t = Transform3::Identity();
  t.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return t;
}

inline Hand_shape box_shape(const Vector3& half_extents, const Transform3& pose, bool pad = false) {
  return Hand_shape{Box_shape{half_extents}, pose, pad};
}

/// a capsule along the link's z axis from `z0` to `z1` (our capsules run along their frame's x)
inline Hand_shape capsule_along_z(double radius, double z0, double z1) {
  return Hand_shape{Capsule_shape{radius, 0.5 * (z1 - z0)},
                    translation(0, 0, 0.5 * (z0 + z1)) * rotation(-0.5 * M_PI, Vector3::UnitY())};
}

/// Two fingers in the x-z plane of the palm: finger "a" based at (+30, 0, 0), finger "b" at
/// (-30, 0, 0), both pointing along +z when open and curling towards the approach axis z when
/// closing. Each finger: a proximal capsule (radius 6, 50 long) and a distal capsule (radius 5,
/// 35 long) on revolute joints about -y (a) or +y (b); one breakaway DOF per finger in
/// [0, 2.4] driving the proximal joint at ratio 1 (limits [0, 2.4]) and the distal at 1/3
/// (limits [0, 0.8]). Palm: a box 80 x 30 x 20 whose top face is z = 0. Approach along +z.
/// Hard contacts, `mu` 1.
inline Hand two_finger_gripper() {
  Hand hand;
  hand.name = "two-finger test gripper";
  Hand_link palm;
  palm.name = "palm";
  palm.shapes.push_back(box_shape(Vector3(40, 15, 10), translation(0, 0, -10)));
  hand.links.push_back(palm);
  for (int f = 0; f < 2; ++f) {
    const std::string name = f == 0 ? "a" : "b";
    const double x = f == 0 ? 30.0 : -30.0;
    const Vector3 axis = f == 0 ? Vector3(0, -1, 0) : Vector3(0, 1, 0);
    hand.dofs.push_back(Hand_dof{name, 0.0, 2.4, 1, Dof_coupling::breakaway});
    const int dof = static_cast<int>(hand.dofs.size()) - 1;
    Hand_link proximal;
    proximal.name = name + "_proximal";
    proximal.shapes.push_back(capsule_along_z(6.0, 0.0, 50.0));
    Hand_link distal;
    distal.name = name + "_distal";
    distal.shapes.push_back(capsule_along_z(5.0, 0.0, 35.0));
    const int proximal_index = static_cast<int>(hand.links.size());
    proximal.parent_joint = static_cast<int>(hand.joints.size());
    hand.links.push_back(proximal);
    Hand_joint proximal_joint;
    proximal_joint.name = name + "_proximal_joint";
    proximal_joint.parent_link = 0;
    proximal_joint.child_link = proximal_index;
    proximal_joint.before = translation(x, 0, 0);
    proximal_joint.axis = axis;
    proximal_joint.dof = dof;
    proximal_joint.ratio = 1.0;
    proximal_joint.lower = 0.0;
    proximal_joint.upper = 2.4;
    hand.joints.push_back(proximal_joint);
    const int distal_index = static_cast<int>(hand.links.size());
    distal.parent_joint = static_cast<int>(hand.joints.size());
    hand.links.push_back(distal);
    Hand_joint distal_joint = proximal_joint;
    distal_joint.name = name + "_distal_joint";
    distal_joint.parent_link = proximal_index;
    distal_joint.child_link = distal_index;
    distal_joint.before = translation(0, 0, 50);
    distal_joint.ratio = 1.0 / 3.0;
    distal_joint.upper = 0.8;
    hand.joints.push_back(distal_joint);
  }
  hand.search.closing_dofs = {0, 1};
  hand.search.open_posture = {0.0, 0.0};
  hand.search.d_back = 5.0;
  hand.search.mu = 1.0;
  return hand;
}

/// The Franka Hand as a prismatic parallel jaw (hands-research 5.3): the body's collision
/// bounding box, two fingers on prismatic joints at (0, 0, 58.4) along +y and -y, one rigid DOF
/// `half_width` in [0, 40] closing towards 0, the rubber pads (soft, `torsion` 4 mm) and the
/// other finger boxes. Approach along +z from (0, 0, 58.4). The pads' inner faces are at
/// `y = +-(half_width - 0.02)`, spanning z 94.4 to 112.9 in the hand frame.
inline Hand parallel_jaw() {
  Hand hand;
  hand.name = "parallel jaw (Franka Hand dimensions)";
  Hand_link body;
  body.name = "hand";
  body.shapes.push_back(box_shape(Vector3(31.6, 102.2, 45.95), translation(0, -1.8, 20.05)));
  hand.links.push_back(body);
  hand.dofs.push_back(Hand_dof{"half_width", 0.0, 40.0, -1, Dof_coupling::rigid});
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;
    Hand_link finger;
    finger.name = side == 0 ? "leftfinger" : "rightfinger";
    finger.model = Contact_model::soft;
    finger.torsion = 4.0;
    finger.parent_joint = static_cast<int>(hand.joints.size());
    finger.shapes.push_back(box_shape(Vector3(8.75, 7.6, 9.25), translation(0, s * 7.58, 45.25), true));
    finger.shapes.push_back(box_shape(Vector3(11, 7.5, 10), translation(0, s * 18.5, 11.0)));
    finger.shapes.push_back(box_shape(Vector3(11, 4.4, 1.9), translation(0, s * 6.8, 2.2)));
    finger.shapes.push_back(box_shape(Vector3(8.75, 3.5, 11.75),
                                      translation(0, s * 15.9, 28.35) * rotation(s * M_PI / 6.0, Vector3::UnitX())));
    finger.shapes.push_back(box_shape(Vector3(9, 1.5, 7.5), translation(0, s * 1.5, 60.0)));
    const int index = static_cast<int>(hand.links.size());
    hand.links.push_back(finger);
    Hand_joint joint;
    joint.name = side == 0 ? "finger_joint1" : "finger_joint2";
    joint.type = Joint_type::prismatic;
    joint.parent_link = 0;
    joint.child_link = index;
    joint.before = translation(0, 0, 58.4);
    joint.axis = Vector3(0, s, 0);
    joint.dof = 0;
    joint.ratio = 1.0;
    joint.lower = 0.0;
    joint.upper = 40.0;
    hand.joints.push_back(joint);
  }
  hand.approach_origin = Vector3(0, 0, 58.4);
  hand.search.closing_dofs = {0};
  hand.search.open_posture = {40.0};
  hand.search.d_back = 5.0;
  hand.search.mu = 1.0;
  return hand;
}

/// returns a palm pose at `position` whose approach axis z points along `direction` and whose x
/// axis is as close as possible to `x_hint` (Gram-Schmidt).
inline Transform3 palm_looking(const Vector3& position, const Vector3& direction, const Vector3& x_hint) {
  const Vector3 z = direction.normalized();
  const Vector3 x = (x_hint - x_hint.dot(z) * z).normalized();
  Transform3 t = Transform3::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = z.cross(x);
  t.linear().col(2) = z;
  t.translation() = position;
  return t;
}

}  // namespace poinsot::coded_hands
