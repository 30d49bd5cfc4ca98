#include "hand_motion.h"

#include <cmath>

namespace poinsot::detail {

Hand_state advance(const Hand_state& state, const Hand_rates& rates, double ds) {
  Hand_state next = state;
  for (std::size_t j = 0; j < next.joints.size(); ++j) next.joints[j] += rates.joints[j] * ds;
  for (std::size_t d = 0; d < next.dofs.size(); ++d) next.dofs[d] += rates.dofs[d] * ds;
  next.palm.translation() += rates.palm * ds;
  return next;
}

std::vector<Transform3> link_frames(const Prepared_hand& hand, const Hand_state& state) {
  return link_transforms(hand.hand, state.palm, state.joints);
}

Transform3 link_frame_at(const Prepared_hand& hand, const Hand_state& state, const Hand_rates& rates, int link,
                         double ds) {
  Transform3 frame = state.palm;
  frame.translation() += rates.palm * ds;
  for (int j : hand.links[link].chain)
    frame = frame * joint_transform(hand.hand.joints[j], state.joints[j] + rates.joints[j] * ds);
  return frame;
}

Link_motion link_motion(const Prepared_hand& hand, const std::vector<Transform3>& frames, const Hand_rates& rates,
                        int link) {
  Link_motion motion;
  const std::vector<int>& chain = hand.links[link].chain;
  motion.linear = rates.palm.norm();
  std::vector<Vector3> origins;
  origins.reserve(chain.size());
  for (int j : chain) {
    const Hand_joint& joint = hand.hand.joints[j];
    origins.push_back(joint_axis(hand.hand, frames, j).point);
    const double rate = std::abs(rates.joints[j]);
    if (joint.type == Joint_type::revolute) motion.angular += rate;
    else if (joint.type == Joint_type::prismatic) motion.linear += rate;
  }
  if (motion.angular == 0.0) {
    // a pure translation: its net velocity (a centred parallel jaw's anchored finger stands still)
    Vector3 velocity = rates.palm;
    for (int j : chain)
      if (hand.hand.joints[j].type == Joint_type::prismatic && rates.joints[j] != 0.0)
        velocity += rates.joints[j] * joint_axis(hand.hand, frames, j).direction;
    motion.linear = velocity.norm() > 1e-12 * (1.0 + motion.linear) ? velocity.norm() : 0.0;
  }
  motion.moving = motion.angular > 0.0 || motion.linear > 0.0;
  // distances along the chain: invariant under the chain's rotations
  motion.reach.assign(chain.size(), 0.0);
  double tail = (frames[link].translation() - (origins.empty() ? frames[link].translation() : origins.back())).norm();
  for (int i = static_cast<int>(chain.size()) - 1; i >= 0; --i) {
    motion.reach[i] = tail;
    if (i > 0) tail += (origins[i] - origins[i - 1]).norm();
  }
  // keep only revolute joints' reaches meaningful; prismatic ones are not used
  motion.rates.assign(chain.size(), 0.0);
  for (std::size_t i = 0; i < chain.size(); ++i) {
    if (hand.hand.joints[chain[i]].type != Joint_type::revolute || rates.joints[chain[i]] == 0.0) motion.reach[i] = -1.0;
    else motion.rates[i] = std::abs(rates.joints[chain[i]]);
  }
  return motion;
}

double speed_bound(const Link_motion& motion, const Vector3& centre, double radius, double window) {
  double speed = motion.linear;
  if (motion.angular > 0.0) {
    // sum over revolute joints of |rate| (reach + |centre| + radius + V window); the rates sum to W
    speed += motion.angular * (centre.norm() + radius + motion.linear * window);
    for (std::size_t i = 0; i < motion.rates.size(); ++i) speed += motion.rates[i] * std::max(motion.reach[i], 0.0);
  }
  return speed;
}

double chord_deviation(const Link_motion& motion, double rho, double h) {
  const double w = motion.angular, v = motion.linear;
  return h * h / 8.0 * (w * w * rho + 2.0 * w * v);
}

Vector3 point_velocity(const Prepared_hand& hand, const std::vector<Transform3>& frames, const Hand_rates& rates,
                       int link, const Vector3& p) {
  Vector3 velocity = rates.palm;
  for (int j : hand.links[link].chain) {
    const double rate = rates.joints[j];
    if (rate == 0.0) continue;
    const Hand_joint& joint = hand.hand.joints[j];
    const Joint_axis axis = joint_axis(hand.hand, frames, j);
    if (joint.type == Joint_type::revolute) velocity += rate * axis.direction.cross(p - axis.point);
    else if (joint.type == Joint_type::prismatic) velocity += rate * axis.direction;
  }
  return velocity;
}

}  // namespace poinsot::detail
