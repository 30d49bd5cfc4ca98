#pragma once
/// \file hand.h
/// A robot hand (SPEC 8; `../shared/reference/hands-research.md` section 5): a palm and a
/// tree of joints and links, DOFs driving the joints with GraspIt's semantics, collision
/// shapes per link, the approach direction and the planner's search hints. Lengths are in
/// millimetres and angles in radians once loaded (the file states its own units; the loader
/// converts). Forward kinematics is floating point (rotations are not exact in doubles).

#include <poinsot/geometry/contact.h>
#include <poinsot/geometry/mesh.h>
#include <poinsot/geometry/types.h>

#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <string>
#include <variant>
#include <vector>

namespace poinsot {

/// A rigid transform (rotation and translation), e.g. a link frame in the object frame.
using Transform3 = Eigen::Isometry3d;

/// Collision shapes, each centred at its own frame's origin (`Hand_shape::pose`).
struct Box_shape { Vector3 half_extents = Vector3::Ones(); };
/// A capsule: the points within `radius` of the segment from `-half_length x` to `+half_length x`.
struct Capsule_shape { double radius = 1.0; double half_length = 0.0; };
/// A solid cylinder of axis `x`, from `-half_length x` to `+half_length x`.
struct Cylinder_shape { double radius = 1.0; double half_length = 1.0; };
struct Sphere_shape { double radius = 1.0; };
/// A closed triangle mesh in the shape frame, already scaled to millimetres; `file` as named
/// in the hand file (reported in results so that others can load the same mesh).
struct Mesh_shape {
  std::string file;
  std::shared_ptr<const Triangle_mesh> mesh;
};
using Shape_geometry = std::variant<Box_shape, Capsule_shape, Cylinder_shape, Sphere_shape, Mesh_shape>;

/// One collision shape of a link.
struct Hand_shape {
  Shape_geometry geometry;
  Transform3 pose = Transform3::Identity();  ///< shape frame in the link frame
  bool pad = false;                          ///< a contact pad (`"role": "pad"`): contacts here are the link's preferred ones
};

/// A rigid body of the hand: the palm (index 0, no parent joint) or the child of one joint.
struct Hand_link {
  std::string name;
  int parent_joint = -1;             ///< the joint that moves this link; -1 for the palm
  std::vector<Hand_shape> shapes;    ///< may be empty (a kinematic frame only)
  bool contact = true;               ///< contacts found on this link count for the grasp
  Contact_model model = Contact_model::hard;
  std::optional<double> mu;          ///< friction at this link's contacts (default: the hand's `mu`)
  double torsion = 0.0;              ///< soft contacts: `gamma` of SPEC 9, a length in mm
};

enum class Joint_type { revolute, prismatic, fixed };

/// A joint: the child link's frame in the parent link's frame is
/// `before * motion(value) * after`, where `motion` rotates about (revolute) or translates
/// along (prismatic) the unit `axis`, given in the `before` frame, by `value`. A DH joint
/// (`T = Rz(theta) Tz(d) Tx(a) Rx(alpha)`, GraspIt's convention) has `before` = identity,
/// `axis = z` and `after = Tz(d) Tx(a) Rx(alpha)` when revolute (`theta` = value); when
/// prismatic, `before = Rz(theta)`, `axis = z`, `after = Tx(a) Rx(alpha)` (`d` = value). A URDF
/// joint has `before` = its origin, `after` = identity. A chain's base transform is folded
/// into its first joint's `before`.
struct Hand_joint {
  std::string name;
  Joint_type type = Joint_type::revolute;
  int parent_link = 0;
  int child_link = 0;
  Transform3 before = Transform3::Identity();
  Vector3 axis = Vector3::UnitZ();
  Transform3 after = Transform3::Identity();
  int dof = -1;          ///< the driving DOF (-1 for a fixed joint)
  double ratio = 1.0;    ///< joint value `q = ratio * dof` (GraspIt `joint.cpp`, URDF `mimic`)
  double offset = 0.0;   ///< geometric value is `q + offset` (the DH theta or d); geometry only
  double lower = 0.0;    ///< limits on `q`, without the offset
  double upper = 0.0;
};

/// How a DOF's joints react when one of them is stopped by a contact (GraspIt `dof.cpp`).
enum class Dof_coupling {
  rigid,        ///< every joint of the DOF stops when any stops (RigidDOF)
  breakaway,    ///< each joint stops on its own; a stopped proximal lets the distal go on (BreakAwayDOF)
  independent,  ///< one joint per DOF
};

/// A degree of freedom: a value in `[min, max]` driving one or more joints.
struct Hand_dof {
  std::string name;
  double min = 0.0;
  double max = 0.0;
  int close = 0;  ///< +1 or -1: the direction that closes the hand; 0: not moved by closing (the Barrett spread)
  Dof_coupling coupling = Dof_coupling::rigid;
};

/// The planner's search hints (SPEC 8, hands-research 5.1).
struct Hand_search {
  std::vector<int> preshape_dofs;     ///< DOFs the annealing sets (e.g. the Barrett spread)
  std::vector<int> closing_dofs;      ///< DOFs that close (default: every DOF with `close != 0`)
  std::vector<double> open_posture;   ///< one value per DOF: the open hand
  double d_back = 5.0;                ///< back-off step, mm
  double mu = 1.0;                    ///< default friction of contact links
  int cone_edges = 12;                ///< friction-pyramid edges (thesis: 12; GraspIt: 8)
  /// the posture parameterisation: "barrett" (eq. 5.1-5.4, 7 variables with the spread),
  /// "pose" (the 6 pose variables only), "four-finger" (eq. 5.9)
  std::string posture = "pose";
};

/// A whole hand. `links[0]` is the palm. Joints are in topological order (a joint's parent
/// link is the palm or the child of an earlier joint).
struct Hand {
  std::string name;
  std::vector<std::string> sources;   ///< where the dimensions come from (hand file `sources`)
  std::vector<std::string> notes;     ///< what is measured and what is assumed (hand file `notes`)
  std::vector<Hand_link> links;
  std::vector<Hand_joint> joints;
  std::vector<Hand_dof> dofs;
  std::vector<std::pair<int, int>> ignore_pairs;  ///< link pairs not checked for self-collision (adjacent links are always ignored)
  Vector3 approach_origin = Vector3::Zero();       ///< in the palm frame, mm
  Vector3 approach_direction = Vector3::UnitZ();   ///< `z_h` in the palm frame, unit
  std::optional<Vector3> tcp;                      ///< the tool centre point in the palm frame, mm (informative)
  Hand_search search;

  /// returns the index of the link, joint or DOF called `name`, or -1.
  [[nodiscard]] int link_index(std::string_view name) const;
  [[nodiscard]] int joint_index(std::string_view name) const;
  [[nodiscard]] int dof_index(std::string_view name) const;
};

/// returns every joint's value `q = ratio * dof` for the DOF values `dofs` (one per DOF);
/// fixed joints get 0. \pre `dofs.size() == hand.dofs.size()`.
[[nodiscard]] std::vector<double> joint_values_from_dofs(const Hand& hand, std::span<const double> dofs);

/// returns the type of the joints DOF `dof` drives: `revolute` (its values are angles, rad),
/// `prismatic` (lengths, mm), or `fixed` when it drives no joint. The hand loader rejects a DOF
/// that drives both kinds. \pre `0 <= dof < hand.dofs.size()`.
[[nodiscard]] Joint_type dof_joint_type(const Hand& hand, int dof);

/// Forward kinematics: every link frame in the frame of `palm` (the palm's pose, e.g. in the
/// object frame), for joint values `q` (one per joint, without offsets). Floating point.
/// \pre `q.size() == hand.joints.size()`.
[[nodiscard]] std::vector<Transform3> link_transforms(const Hand& hand, const Transform3& palm,
                                                      std::span<const double> q);

/// returns joint `j`'s local transform `before * motion(q + offset) * after`.
[[nodiscard]] Transform3 joint_transform(const Hand_joint& joint, double q);

/// A joint's motion axis in the frame of the transforms `links` (from `link_transforms`):
/// the unit direction and a point on it (for a revolute joint, the rotation axis; for a
/// prismatic one, the translation direction through the joint origin).
struct Joint_axis {
  Vector3 point = Vector3::Zero();
  Vector3 direction = Vector3::UnitZ();
};
[[nodiscard]] Joint_axis joint_axis(const Hand& hand, std::span<const Transform3> links, int joint);

/// checks the hand's consistency (indices in range, topological order, unit axes, finite
/// transforms, limits ordered, shapes positive) and throws `Error` naming the first problem
/// ("hand 'Barrett': joint 'F1_prox': ...").
void validate_hand(const Hand& hand);

}  // namespace poinsot
