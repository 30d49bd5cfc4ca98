// The contacts of a closed hand (hand_closing.h, `Hand_contact`): one per shape of a contact link
// within the contact tolerance of the object, on the object's surface with its inward normal.

#include "posture_steps.h"

#include <poinsot/geometry/ray_scene.h>

#include <algorithm>
#include <cmath>

namespace poinsot::detail {
namespace {

/// the closest point of the object to `p` with its triangle (the scene's nearest surface when it
/// is the object's; else the triangle `hint`)
bool project_on_object(const Prepared_hand& hand, const Vector3& p, int hint, Vector3& point, std::uint32_t& triangle,
                       Query_counters& counters) {
  const Grasp_scene::Impl& scene = hand.scene;
  ++counters.closest_point_queries;
  const std::optional<Closest_point> nearest = scene.rays.closest_point(p, hand.surface_within(p));
  if (nearest && nearest->geometry == 0) {
    point = nearest->point;
    triangle = nearest->triangle;
    return true;
  }
  if (hint < 0 || hint >= static_cast<int>(scene.object.size())) return false;
  const auto [a, b, c] = scene.object.corners(static_cast<std::size_t>(hint));
  point = closest_point_on_triangle(p, a, b, c);
  triangle = static_cast<std::uint32_t>(hint);
  return true;
}

/// returns whether `p` (on triangle `t`) lies on the triangle's boundary (a barycentric
/// coordinate below 1e-7)
bool on_triangle_boundary(const Triangle_mesh& mesh, std::uint32_t t, const Vector3& p) {
  const auto [a, b, c] = mesh.corners(t);
  const Vector3 n = (b - a).cross(c - a);
  const double area = n.squaredNorm();
  if (!(area > 0.0)) return true;
  const double u = (c - b).cross(p - b).dot(n) / area;
  const double v = (a - c).cross(p - c).dot(n) / area;
  const double w = 1.0 - u - v;
  return std::min({u, v, w}) < 1e-7;
}

}  // namespace

std::vector<Hand_contact> find_contacts(const Prepared_hand& hand, const std::vector<Transform3>& frames,
                                        const Pose_report& report, Query_counters& counters) {
  const Grasp_scene::Impl& scene = hand.scene;
  const double tolerance = hand.options.contact_tolerance;
  std::vector<Hand_contact> contacts;
  for (std::size_t l = 0; l < hand.hand.links.size(); ++l) {
    const Hand_link& link = hand.hand.links[l];
    if (!link.contact) continue;
    const std::size_t first = contacts.size();
    bool pad_touches = false;
    for (int s : hand.links[l].shapes) {
      const Prepared_shape& shape = hand.shapes[s];
      if (!report.object[s] || report.object[s]->distance > tolerance) continue;
      const Transform3 world = hand.shape_world(s, frames[l]);
      const Separation& sep = *report.object[s];
      Hand_contact contact;
      contact.link = static_cast<int>(l);
      contact.shape = shape.index;
      contact.distance = sep.distance;
      contact.mu = link.mu.value_or(hand.hand.search.mu);
      contact.model = link.model;
      contact.torsion = link.torsion;
      // the patch: the object's sharp points within the tolerance of the shape and, for a soft link,
      // the object points nearest its samples within the tolerance (samples facing away from the
      // object cannot be within it, except on edges)
      Vector3 towards = Vector3::Zero();
      if (sep.has_points && (sep.on_other - sep.on_shape).norm() > 1e-9)
        towards = (sep.on_other - sep.on_shape).normalized();
      Vector3 on_object = Vector3::Zero();
      std::size_t count = 0;
      // the object's sharp points within the tolerance of the shape (an edge or a vertex lying on it)
      const Vector3 centre = frames[l] * shape.centre;
      const Vector3 reach = Vector3::Constant(shape.radius + tolerance);
      const Transform3 to_shape = world.inverse();
      scene.feature_grid.for_each_in_box(Box_3{centre - reach, centre + reach}, scene.feature_points, [&](std::uint32_t i) {
        if (scene.feature_geometry[i] != 0) return;
        Vector3 nearest;
        const Vector3& p = scene.feature_points[i];
        if (point_distance(shape.shape->geometry, shape.mesh_rays.get(), to_shape * p, nearest) <= tolerance) {
          on_object += p;
          ++count;
        }
      });
      // a soft link's patch also holds its own samples within the tolerance (a pad flush on a smooth
      // face touches no sharp point); a hard link's point is FCL's nearest unless an edge or a
      // face of sharp points lies on it
      for (const Sample_cluster& cluster : link.model == Contact_model::soft ? shape.clusters
                                                                             : std::vector<Sample_cluster>{}) {
        ++counters.closest_point_queries;
        if (!scene.rays.closest_point(frames[l] * cluster.centre, cluster.radius + tolerance)) continue;
        for (std::size_t n = cluster.begin; n < cluster.end; ++n) {
          const Shape_sample& sample = shape.samples[n];
          if (!sample.feature && !towards.isZero() && (frames[l].linear() * sample.normal).dot(towards) < 0.1) continue;
          const Vector3 p = frames[l] * sample.point;
          ++counters.closest_point_queries;
          const std::optional<Closest_point> nearest = scene.rays.closest_point(p, tolerance);
          if (nearest && nearest->geometry == 0) {
            on_object += nearest->point;
            ++count;
          }
        }
      }
      bool placed = false;
      if (count >= 2) {
        // a patch (a face or an edge lying on the object): its centre, projected
        on_object /= static_cast<double>(count);
        placed = project_on_object(hand, on_object, sep.triangle, contact.point, contact.triangle, counters);
      }
      if (!placed) {
        if (sep.has_points && sep.distance > 0.0 && sep.triangle >= 0) {
          contact.point = sep.on_other;  // FCL's nearest point on the object
          contact.triangle = static_cast<std::uint32_t>(sep.triangle);
          placed = true;
        } else {
          const Vector3 from = sep.has_points ? sep.on_other : Vector3(frames[l] * shape.centre);
          placed = project_on_object(hand, from, sep.triangle, contact.point, contact.triangle, counters);
        }
      }
      if (!placed) continue;
      const Vector3 outward = triangle_normal(scene.object, contact.triangle);
      if (!(outward.norm() > 0.0)) continue;
      contact.normal = -outward.normalized();
      // on an edge or a vertex of the object the face is arbitrary: there the normal comes from
      // the nearest pair of points (FCL), whose direction lies in the object's normal cone at its
      // object point (the face normal when that point is inside a face)
      if (on_triangle_boundary(scene.object, contact.triangle, contact.point) && sep.has_points && sep.distance > 0.0 &&
          sep.triangle >= 0) {
        const auto nearest_triangle = static_cast<std::uint32_t>(sep.triangle);
        const Vector3 along = sep.on_other - sep.on_shape;
        if (!on_triangle_boundary(scene.object, nearest_triangle, sep.on_other)) {
          contact.normal = -triangle_normal(scene.object, nearest_triangle).normalized();
        } else if (along.norm() > 1e-9) {
          const Vector3 direction = along.normalized();
          if (direction.dot(contact.normal) < 1.0 - 1e-6) contact.normal = direction;
        }
      }
      contacts.push_back(contact);
      pad_touches = pad_touches || shape.shape->pad;
    }
    // a touching pad is the link's preferred contact: its other touching shapes are dropped
    if (pad_touches)
      contacts.erase(std::remove_if(contacts.begin() + static_cast<std::ptrdiff_t>(first), contacts.end(),
                                    [&](const Hand_contact& c) { return !hand.hand.links[c.link].shapes[c.shape].pad; }),
                     contacts.end());
  }
  return contacts;
}

}  // namespace poinsot::detail
