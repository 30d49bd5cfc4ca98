// The contacts of a closed hand (hand_closing.h, `Hand_contact`): one per shape of a contact link
// within the contact tolerance of the object, on the object's surface with its inward normal.

#include "posture_steps.h"

#include <cmath>

namespace poinsot::detail {
namespace {

/// returns the point of triangle abc closest to p (Ericson, Real-Time Collision Detection 5.1.5)
Vector3 closest_on_triangle(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c) {
  const Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return a;
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

/// the closest point of the object to `p` with its triangle (the scene's nearest surface when it
/// is the object's; else the triangle `hint`)
bool project_on_object(const Prepared_hand& hand, const Vector3& p, int hint, Vector3& point, std::uint32_t& triangle,
                       Query_counters& counters) {
  const Grasp_scene::Impl& scene = hand.scene;
  ++counters.closest_point_queries;
  const std::optional<Closest_point> nearest = scene.rays.closest_point(p);
  if (nearest && nearest->geometry == 0) {
    point = nearest->point;
    triangle = nearest->triangle;
    return true;
  }
  if (hint < 0 || hint >= static_cast<int>(scene.object.size())) return false;
  const auto [a, b, c] = scene.object.corners(static_cast<std::size_t>(hint));
  point = closest_on_triangle(p, a, b, c);
  triangle = static_cast<std::uint32_t>(hint);
  return true;
}

}  // namespace

std::vector<Hand_contact> find_contacts(const Prepared_hand& hand, const std::vector<Transform3>& frames,
                                        Query_counters& counters) {
  const Grasp_scene::Impl& scene = hand.scene;
  const double tolerance = hand.options.contact_tolerance;
  std::vector<Hand_contact> contacts;
  for (std::size_t l = 0; l < hand.hand.links.size(); ++l) {
    const Hand_link& link = hand.hand.links[l];
    if (!link.contact) continue;
    for (int s : hand.links[l].shapes) {
      const Prepared_shape& shape = hand.shapes[s];
      ++counters.closest_point_queries;
      if (!scene.rays.closest_point(frames[l] * shape.centre, shape.radius + tolerance)) continue;
      const Transform3 world = hand.shape_world(s, frames[l]);
      const Separation sep = hand.object_separation(s, world, false, counters);
      if (sep.distance > tolerance) continue;
      Hand_contact contact;
      contact.link = static_cast<int>(l);
      contact.shape = shape.index;
      contact.distance = sep.distance;
      contact.mu = link.mu.value_or(hand.hand.search.mu);
      contact.model = link.model;
      contact.torsion = link.torsion;
      bool placed = false;
      if (link.model == Contact_model::soft && !shape.samples.empty()) {
        // the patch: object points nearest the samples within the tolerance
        Vector3 sum = Vector3::Zero();
        std::size_t count = 0;
        for (const Shape_sample& sample : shape.samples) {
          ++counters.closest_point_queries;
          const std::optional<Closest_point> nearest = scene.rays.closest_point(frames[l] * sample.point, tolerance);
          if (nearest && nearest->geometry == 0) {
            sum += nearest->point;
            ++count;
          }
        }
        if (count > 0) placed = project_on_object(hand, sum / static_cast<double>(count), sep.triangle, contact.point, contact.triangle, counters);
      }
      if (!placed) {
        const Vector3 from = sep.has_points ? sep.on_other : Vector3(frames[l] * shape.centre);
        if (sep.has_points && sep.distance > 0.0 && sep.triangle >= 0) {
          contact.point = sep.on_other;  // FCL's nearest point on the object
          contact.triangle = static_cast<std::uint32_t>(sep.triangle);
          placed = true;
        } else {
          placed = project_on_object(hand, from, sep.triangle, contact.point, contact.triangle, counters);
        }
      }
      if (!placed) continue;
      const Vector3 outward = triangle_normal(scene.object, contact.triangle);
      if (!(outward.norm() > 0.0)) continue;
      contact.normal = -outward.normalized();
      contacts.push_back(contact);
    }
  }
  return contacts;
}

}  // namespace poinsot::detail
