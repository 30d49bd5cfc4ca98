#include <poinsot/geometry/error.h>
#include <poinsot/geometry/hand.h>

#include <cmath>
#include <type_traits>
#include <set>
#include <string>

namespace poinsot {
namespace {

template <typename Items>
int index_of(const Items& items, std::string_view name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

bool finite(const Transform3& transform) { return transform.matrix().allFinite(); }

bool is_rotation(const Transform3& transform) {
  const Eigen::Matrix3d r = transform.linear();
  return (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9 && r.determinant() > 0.0;
}

bool positive(double value) { return std::isfinite(value) && value > 0.0; }

/// returns why the shape is invalid, or an empty string.
std::string shape_problem(const Hand_shape& shape) {
  if (!finite(shape.pose) || !is_rotation(shape.pose)) return "pose is not a finite rigid transform";
  return std::visit(
      [](const auto& s) -> std::string {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) {
          if (!(s.half_extents.allFinite() && (s.half_extents.array() > 0.0).all())) return "box half extents must be positive";
        } else if constexpr (std::is_same_v<S, Capsule_shape>) {
          if (!positive(s.radius) || !std::isfinite(s.half_length) || s.half_length < 0.0)
            return "capsule needs radius > 0 and half_length >= 0";
        } else if constexpr (std::is_same_v<S, Cylinder_shape>) {
          if (!positive(s.radius) || !positive(s.half_length)) return "cylinder needs radius > 0 and half_length > 0";
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          if (!positive(s.radius)) return "sphere radius must be positive";
        } else {
          if (!s.mesh || s.mesh->triangles.empty()) return "mesh '" + s.file + "' has no triangle";
        }
        return {};
      },
      shape.geometry);
}

}  // namespace

int Hand::link_index(std::string_view name) const { return index_of(links, name); }
int Hand::joint_index(std::string_view name) const { return index_of(joints, name); }
int Hand::dof_index(std::string_view name) const { return index_of(dofs, name); }

std::vector<double> joint_values_from_dofs(const Hand& hand, std::span<const double> dofs) {
  std::vector<double> q(hand.joints.size(), 0.0);
  for (std::size_t j = 0; j < hand.joints.size(); ++j) {
    const Hand_joint& joint = hand.joints[j];
    if (joint.type != Joint_type::fixed && joint.dof >= 0) q[j] = joint.ratio * dofs[joint.dof];
  }
  return q;
}

Joint_type dof_joint_type(const Hand& hand, int dof) {
  for (const Hand_joint& joint : hand.joints)
    if (joint.dof == dof && joint.type != Joint_type::fixed) return joint.type;
  return Joint_type::fixed;
}

Transform3 joint_transform(const Hand_joint& joint, double q) {
  Transform3 motion = Transform3::Identity();
  const double value = q + joint.offset;
  switch (joint.type) {
    case Joint_type::revolute: motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix(); break;
    case Joint_type::prismatic: motion.translation() = value * joint.axis; break;
    case Joint_type::fixed: break;
  }
  return joint.before * motion * joint.after;
}

std::vector<Transform3> link_transforms(const Hand& hand, const Transform3& palm, std::span<const double> q) {
  std::vector<Transform3> frames(hand.links.size(), palm);
  for (std::size_t j = 0; j < hand.joints.size(); ++j) {
    const Hand_joint& joint = hand.joints[j];
    frames[joint.child_link] = frames[joint.parent_link] * joint_transform(joint, q[j]);
  }
  return frames;
}

Joint_axis joint_axis(const Hand& hand, std::span<const Transform3> links, int joint_index) {
  const Hand_joint& joint = hand.joints[joint_index];
  const Transform3 frame = links[joint.parent_link] * joint.before;
  return {frame.translation(), (frame.linear() * joint.axis).normalized()};
}

void validate_hand(const Hand& hand) {
  const std::string where = "hand '" + hand.name + "': ";
  if (hand.links.empty()) throw Error(where + "no palm link");
  if (hand.links[0].parent_joint != -1) throw Error(where + "link '" + hand.links[0].name + "' (the palm) has a parent joint");
  std::set<std::string> names;
  for (const Hand_link& link : hand.links)
    if (!names.insert(link.name).second) throw Error(where + "two links are called '" + link.name + "'");
  std::vector<bool> placed(hand.links.size(), false);
  placed[0] = true;
  for (std::size_t j = 0; j < hand.joints.size(); ++j) {
    const Hand_joint& joint = hand.joints[j];
    const std::string at = where + "joint '" + joint.name + "': ";
    const int links = static_cast<int>(hand.links.size());
    if (joint.parent_link < 0 || joint.parent_link >= links || joint.child_link <= 0 || joint.child_link >= links)
      throw Error(at + "link index out of range");
    if (!placed[joint.parent_link]) throw Error(at + "its parent link is not placed by an earlier joint");
    if (placed[joint.child_link]) throw Error(at + "its child link already has a parent");
    if (hand.links[joint.child_link].parent_joint != static_cast<int>(j)) throw Error(at + "its child link names another parent joint");
    placed[joint.child_link] = true;
    if (!finite(joint.before) || !finite(joint.after) || !is_rotation(joint.before) || !is_rotation(joint.after))
      throw Error(at + "origin is not a finite rigid transform");
    if (!joint.axis.allFinite() || std::abs(joint.axis.norm() - 1.0) > 1e-9) throw Error(at + "axis is not a unit vector");
    if (!std::isfinite(joint.ratio) || !std::isfinite(joint.offset)) throw Error(at + "ratio and offset must be finite");
    if (joint.type != Joint_type::fixed) {
      if (joint.dof < 0 || joint.dof >= static_cast<int>(hand.dofs.size())) throw Error(at + "no driving DOF");
      if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) || joint.lower > joint.upper)
        throw Error(at + "limits must be finite with lower <= upper");
    }
  }
  for (std::size_t i = 1; i < hand.links.size(); ++i)
    if (!placed[i]) throw Error(where + "link '" + hand.links[i].name + "' is not attached to any joint");
  for (const Hand_link& link : hand.links) {
    const std::string at = where + "link '" + link.name + "': ";
    if (link.mu && !(std::isfinite(*link.mu) && *link.mu >= 0.0)) throw Error(at + "mu must be finite and >= 0");
    if (link.model == Contact_model::soft && !positive(link.torsion)) throw Error(at + "a soft link needs torsion > 0");
    for (std::size_t s = 0; s < link.shapes.size(); ++s)
      if (const std::string problem = shape_problem(link.shapes[s]); !problem.empty())
        throw Error(at + "shape " + std::to_string(s) + ": " + problem);
  }
  for (const Hand_dof& dof : hand.dofs) {
    const std::string at = where + "dof '" + dof.name + "': ";
    if (!std::isfinite(dof.min) || !std::isfinite(dof.max) || dof.min > dof.max) throw Error(at + "needs finite min <= max");
    if (dof.close < -1 || dof.close > 1) throw Error(at + "close must be -1, 0 or 1");
  }
  for (const auto& [a, b] : hand.ignore_pairs)
    if (a < 0 || b < 0 || a >= static_cast<int>(hand.links.size()) || b >= static_cast<int>(hand.links.size()))
      throw Error(where + "ignore_pairs: link index out of range");
  if (!hand.approach_origin.allFinite() || !hand.approach_direction.allFinite() ||
      std::abs(hand.approach_direction.norm() - 1.0) > 1e-9)
    throw Error(where + "approach: origin must be finite and direction a unit vector");
  if (hand.search.open_posture.size() != hand.dofs.size())
    throw Error(where + "search.open_posture: one value per DOF needed");
  if (!positive(hand.search.d_back)) throw Error(where + "search.d_back must be positive");
  if (!(std::isfinite(hand.search.mu) && hand.search.mu >= 0.0)) throw Error(where + "search.mu must be finite and >= 0");
  if (hand.search.cone_edges < 3) throw Error(where + "search.cone_edges must be at least 3");
}

}  // namespace poinsot
