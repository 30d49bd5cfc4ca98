#include <poinsot/synthesis/hand_posture.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <variant>

namespace poinsot {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

Vector3 direction(double azimuth, double polar) {
  return {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar)};
}

/// returns an orthonormal frame (columns x, y, z) with `z` given and `x` the normalised
/// projection of `x_reference` onto the plane normal to `z` (of `y_reference` when
/// `|x_reference . z| > 0.99`).
Eigen::Matrix3d frame_about(const Vector3& z, const Vector3& x_reference, const Vector3& y_reference) {
  const Vector3 reference = std::abs(x_reference.dot(z)) > 0.99 ? y_reference : x_reference;
  const Vector3 x = (reference - reference.dot(z) * z).normalized();
  Eigen::Matrix3d frame;
  frame.col(0) = x;
  frame.col(1) = z.cross(x);
  frame.col(2) = z;
  return frame;
}

/// the radius of a ball about the shape frame's origin holding the shape
double bounding_radius(const Shape_geometry& shape) {
  return std::visit(
      [](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) return s.half_extents.norm();
        else if constexpr (std::is_same_v<S, Capsule_shape>) return s.radius + s.half_length;
        else if constexpr (std::is_same_v<S, Cylinder_shape>) return std::hypot(s.radius, s.half_length);
        else if constexpr (std::is_same_v<S, Sphere_shape>) return s.radius;
        else {
          double radius = 0.0;
          if (s.mesh)
            for (const Vector3& v : s.mesh->vertices) radius = std::max(radius, v.norm());
          return radius;
        }
      },
      shape);
}

/// reflects `value` into [low, high] (a bounded random walk that keeps its step sizes)
double reflect(double value, double low, double high) {
  if (high <= low) return low;
  const double span = high - low;
  double t = std::fmod(value - low, 2.0 * span);
  if (t < 0.0) t += 2.0 * span;
  return low + (t <= span ? t : 2.0 * span - t);
}

double wrap(double angle) {
  double t = std::fmod(angle, two_pi);
  return t < 0.0 ? t + two_pi : t;
}

double step(Random& random, double width) { return (2.0 * random.uniform() - 1.0) * width; }

}  // namespace

double hand_reach(const Hand& hand, const std::vector<double>& dofs) {
  const std::vector<double> q = joint_values_from_dofs(hand, dofs);
  const std::vector<Transform3> links = link_transforms(hand, Transform3::Identity(), q);
  double reach = 0.0;
  for (std::size_t i = 0; i < hand.links.size(); ++i)
    for (const Hand_shape& shape : hand.links[i].shapes) {
      const Vector3 centre = links[i] * shape.pose.translation();
      reach = std::max(reach, (centre - hand.approach_origin).norm() + bounding_radius(shape.geometry));
    }
  return reach;
}

std::vector<double> posture_dofs(const Hand& hand, const Posture_variables& variables) {
  std::vector<double> dofs = hand.search.open_posture;
  for (std::size_t k = 0; k < hand.search.preshape_dofs.size() && k < variables.preshape.size(); ++k)
    dofs[hand.search.preshape_dofs[k]] = variables.preshape[k];
  return dofs;
}

Transform3 posture_palm(const Hand& hand, const Posture_frame& frame, const Posture_variables& v) {
  const double d_h = frame.r_max + hand_reach(hand, posture_dofs(hand, v)) + frame.margin;
  const Vector3 o_h = frame.centre + d_h * direction(v.q1, v.q2);
  const Vector3 o_s = frame.centre + v.r_s * direction(v.th1, v.th2);
  const Vector3 z_h = (o_s - o_h).normalized();
  Eigen::Matrix3d approach = frame_about(z_h, Vector3::UnitX(), Vector3::UnitY());
  approach = Eigen::AngleAxisd(v.q3, z_h).toRotationMatrix() * approach;
  const Eigen::Matrix3d hand_approach =
      frame_about(hand.approach_direction, Vector3::UnitX(), Vector3::UnitY());  // in the palm frame
  Transform3 palm = Transform3::Identity();
  palm.linear() = approach * hand_approach.transpose();
  palm.translation() = o_h - palm.linear() * hand.approach_origin;
  return palm;
}

Posture_variables random_posture(const Hand& hand, const Posture_frame& frame, Random& random) {
  Posture_variables v;
  v.q1 = two_pi * random.uniform();
  v.q2 = std::acos(std::clamp(1.0 - 2.0 * random.uniform(), -1.0, 1.0));
  v.q3 = two_pi * random.uniform();
  v.th1 = two_pi * random.uniform();
  v.th2 = std::acos(std::clamp(1.0 - 2.0 * random.uniform(), -1.0, 1.0));
  v.r_s = frame.r_max * random.uniform();
  for (const int dof : hand.search.preshape_dofs) {
    const Hand_dof& d = hand.dofs[dof];
    v.preshape.push_back(d.min + (d.max - d.min) * random.uniform());
  }
  return v;
}

Posture_variables neighbour_posture(const Hand& hand, const Posture_frame& frame, const Posture_variables& v,
                                    double scale, Random& random) {
  Posture_variables next = v;
  const double pi = std::numbers::pi;
  next.q1 = wrap(v.q1 + step(random, scale * two_pi));
  next.q2 = reflect(v.q2 + step(random, scale * pi), 0.0, pi);
  next.q3 = wrap(v.q3 + step(random, scale * two_pi));
  next.th1 = wrap(v.th1 + step(random, scale * two_pi));
  next.th2 = reflect(v.th2 + step(random, scale * pi), 0.0, pi);
  next.r_s = reflect(v.r_s + step(random, scale * frame.r_max), 0.0, frame.r_max);
  for (std::size_t k = 0; k < hand.search.preshape_dofs.size() && k < next.preshape.size(); ++k) {
    const Hand_dof& d = hand.dofs[hand.search.preshape_dofs[k]];
    next.preshape[k] = reflect(v.preshape[k] + step(random, scale * (d.max - d.min)), d.min, d.max);
  }
  return next;
}

}  // namespace poinsot
