#pragma once
/// \file wrench_axis.h
/// The central axis of a wrench (Poinsot; SPEC 2 eq. 3.2): how a certificate's unresisted
/// wrench is told to a designer — "a push along (1, 0) at (2, 3) is not resisted".

#include <poinsot/geometry/types.h>

#include <string>

namespace poinsot {

/// A planar wrench seen as a push: the force `f` acting along the line through `point` with
/// direction `direction`, or a pure torque when `f = 0`.
struct Planar_push {
  bool pure_torque = false;             ///< f = 0: no line of action
  Vector2 direction = Vector2::Zero();  ///< f / |f| (zero for a pure torque)
  Vector2 point = Vector2::Zero();      ///< `I = o + f x t / |f|^2`: the point of the line nearest to `o`
  double force = 0.0;                   ///< |f|
  double torque = 0.0;                  ///< the moment about `o` (counter-clockwise positive)
};

/// returns the central axis of the planar wrench `(fx, fy, tz)` whose torque is taken about
/// `origin` (grasp units, not scaled by r_max). A force smaller than 1e-12 |t| / (1 + |o|) in
/// length counts as zero (pure torque). Floating point.
Planar_push planar_push(const Vector3& wrench, const Vector2& origin);

/// returns a sentence such as "a push along (0.6, -0.8) at (2, 3) is not resisted" or "a pure
/// counter-clockwise torque is not resisted" (4 significant digits).
std::string describe_unresisted(const Planar_push& push);

/// The central axis (screw) of a spatial wrench `(f, t)` about `o`: the line through `point`
/// along `direction`, with pitch `t . f / |f|^2`; a pure torque when `f = 0`.
struct Spatial_screw {
  bool pure_torque = false;             ///< f = 0: `direction` is the torque's (zero if none)
  Vector3 direction = Vector3::Zero();  ///< f / |f|
  Vector3 point = Vector3::Zero();      ///< `o + f x t / |f|^2`, the axis point nearest to `o`
  double pitch = 0.0;                   ///< length units (torque per force along the axis)
  Vector3 torque = Vector3::Zero();     ///< the torque about `o`
};

/// returns the central axis of the spatial wrench `(f, t)` (torque about `origin`). Floating point.
Spatial_screw spatial_screw(const Vector6& wrench, const Vector3& origin);

/// returns a sentence such as "a wrench along (0, 0, 1) through (1, 2, 0) with pitch 0.5 is
/// not resisted" or "a pure torque about (0, 0, 1) is not resisted".
std::string describe_unresisted(const Spatial_screw& screw);

}  // namespace poinsot
