#include <poinsot/geometry/wrench_axis.h>
#include <poinsot/geometry/number_text.h>

#include <Eigen/Geometry>

#include <cmath>

namespace poinsot {
namespace {

/// returns the number as the sentences print it, rounding-level values (below 5e-13) as 0.
std::string sentence_number(double value) { return short_number(std::abs(value) < 5e-13 ? 0.0 : value); }

template <class Vector>
std::string tuple(const Vector& v) {
  std::string text = "(";
  for (int i = 0; i < v.size(); ++i) {
    if (i > 0) text += ", ";
    text += sentence_number(v[i]);
  }
  return text + ")";
}

}  // namespace

Planar_push planar_push(const Vector3& wrench, const Vector2& origin) {
  Planar_push push;
  const Vector2 force = wrench.head<2>();
  push.torque = wrench[2];
  push.force = force.norm();
  if (!(push.force > 1e-12 * std::abs(push.torque) / (1.0 + origin.norm()))) {
    push.pure_torque = true;
    push.force = 0.0;
    push.point = origin;
    return push;
  }
  push.direction = force / push.force;
  // f x (t e_z) = t (fy, -fx).
  push.point = origin + push.torque * Vector2(force.y(), -force.x()) / (push.force * push.force);
  return push;
}

std::string describe_unresisted(const Planar_push& push) {
  if (push.pure_torque)
    return std::string("a pure ") + (push.torque >= 0.0 ? "counter-clockwise" : "clockwise") +
           " torque is not resisted";
  return "a push along " + tuple(push.direction) + " at " + tuple(push.point) + " is not resisted";
}

Spatial_screw spatial_screw(const Vector6& wrench, const Vector3& origin) {
  Spatial_screw screw;
  const Vector3 force = wrench.head<3>();
  screw.torque = wrench.tail<3>();
  const double length = force.norm();
  if (!(length > 1e-12 * screw.torque.norm() / (1.0 + origin.norm()))) {
    screw.pure_torque = true;
    screw.point = origin;
    const double torque = screw.torque.norm();
    if (torque > 0.0) screw.direction = screw.torque / torque;
    return screw;
  }
  screw.direction = force / length;
  screw.point = origin + force.cross(screw.torque) / (length * length);
  screw.pitch = force.dot(screw.torque) / (length * length);
  return screw;
}

std::string describe_unresisted(const Spatial_screw& screw) {
  if (screw.pure_torque) return "a pure torque about " + tuple(screw.direction) + " is not resisted";
  return "a wrench along " + tuple(screw.direction) + " through " + tuple(screw.point) + " with pitch " +
         sentence_number(screw.pitch) + " is not resisted";
}

}  // namespace poinsot
