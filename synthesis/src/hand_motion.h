#pragma once
/// \file hand_motion.h
/// Private: the hand's configuration during a closing and its motion between two events. Every
/// moving joint advances linearly in the closing parameter `s` (one unit, rad or mm, of its DOF
/// per unit of `s`, GraspIt's equal default velocities, times the joint's ratio), and the palm
/// may translate (a centred parallel jaw). Link poses along the motion, point velocities, and
/// bounds on how fast the points of a sphere move and how far a chord leaves the true path.

#include <poinsot/geometry/hand.h>

#include "prepared_hand.h"

#include <vector>

namespace poinsot::detail {

/// A configuration: the palm pose, DOF values and joint values.
struct Hand_state {
  Transform3 palm = Transform3::Identity();
  std::vector<double> dofs;
  std::vector<double> joints;
};

/// A motion: derivatives with respect to `s` of every joint, every DOF and the palm's position.
struct Hand_rates {
  std::vector<double> joints;
  std::vector<double> dofs;
  Vector3 palm = Vector3::Zero();
};

/// returns the state after `ds` along the motion.
Hand_state advance(const Hand_state& state, const Hand_rates& rates, double ds);

/// returns every link frame in the object frame for `state`.
std::vector<Transform3> link_frames(const Prepared_hand& hand, const Hand_state& state);

/// returns link `link`'s frame after `ds` along the motion.
Transform3 link_frame_at(const Prepared_hand& hand, const Hand_state& state, const Hand_rates& rates, int link, double ds);

/// Bounds of one link's motion under `rates`.
struct Link_motion {
  bool moving = false;
  double angular = 0.0;    ///< W: sum of |rate| of the revolute joints of the chain (rad per unit s)
  double linear = 0.0;     ///< V: sum of |rate| of the prismatic joints of the chain plus |palm rate| (mm per unit s)
  std::vector<double> reach;  ///< per chain joint: bound on the distance from its axis point to the link frame's origin
  std::vector<double> rates;  ///< per chain joint: |rate| of a revolute joint (0 for the others)
};

/// returns the motion bounds of `link` (`frames`: the current link frames).
Link_motion link_motion(const Prepared_hand& hand, const std::vector<Transform3>& frames, const Hand_rates& rates, int link);

/// returns a bound on the speed (mm per unit s) of every point within `radius` of `centre` (link
/// frame of `link`) during a window of length `window`: sum over revolute joints `j` of
/// |rate_j| (reach_j + |centre| + radius + V window) plus V (a point's distance from joint j's
/// axis is at most its distance from the axis point, the chain's rotations keep reach_j).
double speed_bound(const Link_motion& motion, const Vector3& centre, double radius, double window);

/// returns a bound on how far the straight chord between two nodes `h` apart in `s` leaves the
/// true path of a point at distance at most `rho` from the chain's axes: `h^2 / 8 (W^2 rho + 2 W V)`
/// (for one revolute joint of angle `a = W h`: `rho a^2 / 8 >= rho (1 - cos(a / 2))`).
double chord_deviation(const Link_motion& motion, double rho, double h);

/// returns the velocity (mm per unit s) of the point `p` (object frame) attached to `link`.
Vector3 point_velocity(const Prepared_hand& hand, const std::vector<Transform3>& frames, const Hand_rates& rates,
                       int link, const Vector3& p);

}  // namespace poinsot::detail
