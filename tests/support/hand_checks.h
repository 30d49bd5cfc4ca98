#pragma once
/// \file hand_checks.h
/// Independent checks of posed hands for the closing tests, computed without FCL or Embree:
/// exact depth of box and capsule shapes into axis-aligned boxes, the lowest point of a posed
/// shape, and a sweep of palm poses around an object.

#include <poinsot/geometry/hand.h>
#include <poinsot/geometry/mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <vector>

namespace poinsot::testing {

/// returns the signed distance from `p` to the box (negative inside: minus the depth).
inline double box_signed_distance(const Box_3& box, const Vector3& p) {
  const Vector3 centre = 0.5 * (box.min + box.max), half = 0.5 * (box.max - box.min);
  const Vector3 q = (p - centre).cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// returns how deep the posed shape reaches into `box` (<= 0 when apart: minus the gap, for
/// boxes and capsules). Boxes: their deepest corner (the depth of a convex polytope in a box is
/// attained at a vertex). Capsules and spheres: `radius` minus the distance of their axis
/// segment, sampled every 0.01 mm. Cylinders: their axis segment at `radius` (an upper bound).
inline double depth_in_box(const Hand_shape& shape, const Transform3& world, const Box_3& box) {
  return std::visit(
      [&](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        double deepest = -std::numeric_limits<double>::infinity();
        if constexpr (std::is_same_v<S, Box_shape>) {
          for (int corner = 0; corner < 8; ++corner) {
            const Vector3 sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
            deepest = std::max(deepest, -box_signed_distance(box, world * sign.cwiseProduct(s.half_extents)));
          }
        } else if constexpr (std::is_same_v<S, Capsule_shape> || std::is_same_v<S, Cylinder_shape>) {
          const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * s.half_length / 0.01)));
          for (int i = 0; i <= steps; ++i) {
            const double x = -s.half_length + 2.0 * s.half_length * i / steps;
            deepest = std::max(deepest, s.radius - box_signed_distance(box, world * Vector3(x, 0, 0)));
          }
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          deepest = s.radius - box_signed_distance(box, world.translation());
        }
        return deepest;
      },
      shape.geometry);
}

/// returns the lowest z of the posed shape (boxes: corners; capsules: end points minus radius;
/// spheres; cylinders: rim points every 0.5 degree).
inline double lowest_z(const Hand_shape& shape, const Transform3& world) {
  return std::visit(
      [&](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        double low = std::numeric_limits<double>::infinity();
        if constexpr (std::is_same_v<S, Box_shape>) {
          for (int corner = 0; corner < 8; ++corner) {
            const Vector3 sign((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
            low = std::min(low, (world * sign.cwiseProduct(s.half_extents)).z());
          }
        } else if constexpr (std::is_same_v<S, Capsule_shape>) {
          for (double x : {-s.half_length, s.half_length}) low = std::min(low, (world * Vector3(x, 0, 0)).z() - s.radius);
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          low = world.translation().z() - s.radius;
        } else if constexpr (std::is_same_v<S, Cylinder_shape>) {
          for (double x : {-s.half_length, s.half_length})
            for (int k = 0; k < 720; ++k) {
              const double a = k * M_PI / 360.0;
              low = std::min(low, (world * Vector3(x, s.radius * std::cos(a), s.radius * std::sin(a))).z());
            }
        } else {
          for (const Vector3& v : s.mesh->vertices) low = std::min(low, (world * v).z());
        }
        return low;
      },
      shape.geometry);
}

/// returns the deepest reach of any shape of the posed hand into any of `boxes`.
inline double hand_depth_in_boxes(const Hand& hand, const std::vector<Transform3>& links, const std::vector<Box_3>& boxes) {
  double deepest = -std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < hand.links.size(); ++l)
    for (const Hand_shape& shape : hand.links[l].shapes)
      for (const Box_3& box : boxes) deepest = std::max(deepest, depth_in_box(shape, links[l] * shape.pose, box));
  return deepest;
}

/// returns the lowest z of the posed hand.
inline double hand_lowest_z(const Hand& hand, const std::vector<Transform3>& links) {
  double low = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < hand.links.size(); ++l)
    for (const Hand_shape& shape : hand.links[l].shapes) low = std::min(low, lowest_z(shape, links[l] * shape.pose));
  return low;
}

/// Palm poses on a sphere of `radius` about `target`, each looking at `target` with one of
/// `rolls` rolls: directions from a Fibonacci lattice restricted to `z >= min_z` (unit sphere).
inline std::vector<Transform3> palms_around(const Vector3& target, double radius, int directions, int rolls,
                                            double min_z = -1.0) {
  std::vector<Transform3> palms;
  for (int i = 0; i < directions; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / directions;
    if (z < min_z) continue;
    const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = i * 2.399963229728653;
    const Vector3 out(ring * std::cos(phi), ring * std::sin(phi), z);
    const Vector3 look = -out;
    Vector3 x = std::abs(look.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
    x = (x - x.dot(look) * look).normalized();
    for (int r = 0; r < rolls; ++r) {
      const Eigen::AngleAxisd roll(M_PI * r / rolls, look);
      const Vector3 xr = roll * x;
      Transform3 t = Transform3::Identity();
      t.linear().col(0) = xr;
      t.linear().col(1) = look.cross(xr);
      t.linear().col(2) = look;
      t.translation() = target + radius * out;
      palms.push_back(t);
    }
  }
  return palms;
}

}  // namespace poinsot::testing
