// The approach along z_h (figure 5.7 `Translate_Forward`): the distance to the first contact by
// ray casts both ways (or, for the baseline, conservative advancement), then the pose validated by
// distance queries and bisected back along the direction if a link penetrates.

#include "posture_steps.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace poinsot::detail {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr int max_ca_steps = 500;

/// The first contacts found along the direction: with the object, and with an obstacle or the table.
struct Approach_hits {
  double object = infinity;
  double blocking = infinity;
  double object_stop = infinity;  ///< where to stop: contact_tolerance / 2 along the normal before the object
};

Hand_state translated(const Hand_state& state, const Vector3& direction, double t) {
  Hand_state moved = state;
  moved.palm.translation() += t * direction;
  return moved;
}

/// returns the smallest `t >= 0` at which the ray `origin + t direction` comes within `radius`
/// of the box along each axis (the entry into the box grown by `radius`), or +infinity when it
/// never does
double ray_box_entry(const Vector3& origin, const Vector3& direction, double radius, const Box_3& box) {
  double t0 = 0.0, t1 = infinity;
  for (int k = 0; k < 3; ++k) {
    const double low = box.min[k] - radius, high = box.max[k] + radius;
    if (std::abs(direction[k]) < 1e-300) {
      if (origin[k] < low || origin[k] > high) return infinity;
      continue;
    }
    double a = (low - origin[k]) / direction[k], b = (high - origin[k]) / direction[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return infinity;
  }
  return t0;
}

Approach_hits approach_by_rays(const Prepared_hand& hand, const Hand_state& start, const Vector3& z,
                               Query_counters& counters) {
  const Grasp_scene::Impl& scene = hand.scene;
  const double tolerance = hand.options.contact_tolerance;
  const std::vector<Transform3> frames = link_frames(hand, start);
  Approach_hits hits;
  // the table: exact, from each shape's lowest point
  if (scene.table_z && z.z() < 0.0)
    for (std::size_t s = 0; s < hand.shapes.size(); ++s) {
      const double gap = table_gap(*hand.shapes[s].shape, hand.shape_world(static_cast<int>(s), frames[hand.shapes[s].link]),
                                   *scene.table_z);
      hits.blocking = std::min(hits.blocking, std::max(gap, 0.0) / -z.z());
    }
  // forward rays from the samples of the clusters whose sweep passes near a mesh, front to back:
  // clusters in the order of the travel at which their sphere can first reach a mesh's box, and
  // rays no longer than the first hit found so far plus the tolerance. A hit farther than that
  // changes none of the minima below (the stop is at most one tolerance before its hit), so the
  // result is that of casting every ray to infinity.
  struct Candidate {
    double entry;
    std::uint32_t shape, cluster;
  };
  // buffers kept per thread (each posture approaches once; the ray arrays are large)
  struct Scratch {
    std::vector<Candidate> candidates;
    std::vector<Ray> rays;
    std::vector<std::optional<Ray_hit>> found;
  };
  static thread_local Scratch scratch;
  std::vector<Candidate>& candidates = scratch.candidates;
  std::vector<Ray>& rays = scratch.rays;
  std::vector<std::optional<Ray_hit>>& found = scratch.found;
  candidates.clear();
  for (std::size_t s = 0; s < hand.shapes.size(); ++s) {
    const Prepared_shape& shape = hand.shapes[s];
    const Transform3& frame = frames[shape.link];
    for (std::size_t c = 0; c < shape.clusters.size(); ++c) {
      const Sample_cluster& cluster = shape.clusters[c];
      const Vector3 centre = frame * cluster.centre;
      double entry = infinity;
      for (std::uint32_t g = 0; g < scene.mesh_count(); ++g)
        entry = std::min(entry, ray_box_entry(centre, z, cluster.radius + tolerance, scene.boxes[g]));
      if (entry < infinity) candidates.push_back({entry, static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(c)});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.entry < b.entry || (a.entry == b.entry && (a.shape < b.shape || (a.shape == b.shape && a.cluster < b.cluster)));
  });
  constexpr std::size_t batch = 256;
  auto bound = [&] { return std::min(hits.object, hits.blocking) + tolerance; };
  auto cast = [&] {
    found.assign(rays.size(), std::nullopt);
    scene.rays.first_hits(rays, found);
    counters.rays += rays.size();
    for (std::size_t r = 0; r < rays.size(); ++r) {
      if (!found[r]) continue;
      const Ray_hit& hit = *found[r];
      if (scene.closed[hit.geometry] && hit.normal.dot(z) >= 0.0) continue;
      const double t = refine_hit(scene.mesh(hit.geometry), hit.triangle, rays[r].origin, z, hit.t);
      if (hit.geometry == 0) {
        hits.object = std::min(hits.object, t);
        hits.object_stop = std::min(hits.object_stop, t - stop_margin(tolerance, hit.normal, z));
      } else {
        hits.blocking = std::min(hits.blocking, t);
      }
    }
    rays.clear();
  };
  rays.clear();
  for (const Candidate& candidate : candidates) {
    const double far = bound();
    if (candidate.entry > far) {
      if (rays.empty()) break;
      cast();  // the pending rays may lower the bound further; later clusters enter later still
      if (candidate.entry > bound()) break;
    }
    const Prepared_shape& shape = hand.shapes[candidate.shape];
    const Sample_cluster& cluster = shape.clusters[candidate.cluster];
    const Transform3& frame = frames[shape.link];
    // float t of Embree: a little beyond the bound
    const double t_far = std::isfinite(far) ? far + 1e-3 * (1.0 + far) : infinity;
    for (std::size_t n = cluster.begin; n < cluster.end; ++n) {
      const Shape_sample& sample = shape.samples[n];
      if (!sample.feature && (frame.linear() * sample.normal).dot(z) < -1e-3) continue;  // faces away from the motion
      rays.push_back(Ray{frame * sample.point, z, 0.0, t_far});
    }
    if (rays.size() >= batch) cast();
  }
  if (!rays.empty()) cast();
  // reverse rays: the scene's feature points along -z against every shape, as far as matters
  double reach = std::min(hits.object, hits.blocking);
  if (!std::isfinite(reach)) {
    // nothing found yet: as far as the scene extends along z
    double far = -infinity;
    for (int corner = 0; corner < 8; ++corner) {
      const Vector3 p((corner & 1) ? scene.bounds.max.x() : scene.bounds.min.x(),
                      (corner & 2) ? scene.bounds.max.y() : scene.bounds.min.y(),
                      (corner & 4) ? scene.bounds.max.z() : scene.bounds.min.z());
      far = std::max(far, z.dot(p));
    }
    double near = infinity;
    for (const Prepared_shape& shape : hand.shapes)
      near = std::min(near, z.dot(frames[shape.link] * shape.centre) - shape.radius);
    reach = std::max(0.0, far - near);
  }
  // boxes: their edges against the scene's sharp edges, exactly
  for (const Prepared_shape& shape : hand.shapes) {
    if (shape.edges.empty()) continue;
    const Transform3& frame = frames[shape.link];
    const Vector3 centre = frame * shape.centre;
    const double length = reach + hand.options.contact_tolerance;
    const Box_3 swept{centre.cwiseMin(centre + length * z) - Vector3::Constant(shape.radius),
                      centre.cwiseMax(centre + length * z) + Vector3::Constant(shape.radius)};
    scene.edge_grid.for_each_in_box(swept, scene.feature_edges, [&](std::uint32_t e) {
      const Feature_edge& edge = scene.feature_edges[e];
      for (const auto& [e0, e1] : shape.edges) {
        const Vector3 b0 = frame * e0, b1 = frame * e1;
        ++counters.rays;
        const std::optional<double> lambda = edge_edge_translation(b0, b1, length * z, edge.a, edge.b);
        if (!lambda) continue;
        const double t = *lambda * length;
        if (edge.geometry == 0) {
          hits.object = std::min(hits.object, t);
          hits.object_stop = std::min(
              hits.object_stop, t - stop_margin(hand.options.contact_tolerance, (b1 - b0).cross(edge.b - edge.a), z));
        } else {
          hits.blocking = std::min(hits.blocking, t);
        }
      }
    });
  }
  for (std::size_t s = 0; s < hand.shapes.size(); ++s) {
    const Prepared_shape& shape = hand.shapes[s];
    const Transform3 world = hand.shape_world(static_cast<int>(s), frames[shape.link]);
    const Transform3 inverse = world.inverse();
    const Vector3 centre = frames[shape.link] * shape.centre;
    const Vector3 z_local = inverse.linear() * z;
    const double length = reach + hand.options.contact_tolerance;
    Box_3 swept{centre.cwiseMin(centre + length * z) - Vector3::Constant(shape.radius),
                centre.cwiseMax(centre + length * z) + Vector3::Constant(shape.radius)};
    scene.feature_grid.for_each_in_box(swept, scene.feature_points, [&](std::uint32_t point) {
      const Vector3& p = scene.feature_points[point];
      // the line p - t z must pass within the bounding sphere, at t in [0, length]
      const Vector3 offset = p - centre;
      const double along = offset.dot(z);
      if (along < -shape.radius || along > length + shape.radius) return;
      if ((offset - along * z).squaredNorm() > shape.radius * shape.radius) return;
      ++counters.rays;
      const Vector3 here = inverse * p;
      const std::optional<double> lambda =
          segment_entry(shape.shape->geometry, shape.mesh_rays.get(), here, here - length * z_local);
      if (!lambda) return;
      const double t = *lambda * length;
      if (scene.feature_geometry[point] == 0) {
        hits.object = std::min(hits.object, t);
        const Vector3 entry = here - t * z_local;
        hits.object_stop = std::min(
            hits.object_stop, t - stop_margin(hand.options.contact_tolerance, surface_normal(shape.shape->geometry, entry), z_local));
      } else {
        hits.blocking = std::min(hits.blocking, t);
      }
    });
  }
  return hits;
}

Approach_hits approach_by_advancement(const Prepared_hand& hand, const Hand_state& start, const Vector3& z,
                                      Query_counters& counters) {
  const Grasp_scene::Impl& scene = hand.scene;
  const double tolerance = hand.options.contact_tolerance;
  // beyond `far` nothing but the table lies ahead
  double far = -infinity;
  for (int corner = 0; corner < 8; ++corner) {
    const Vector3 p((corner & 1) ? scene.bounds.max.x() : scene.bounds.min.x(),
                    (corner & 2) ? scene.bounds.max.y() : scene.bounds.min.y(),
                    (corner & 4) ? scene.bounds.max.z() : scene.bounds.min.z());
    far = std::max(far, z.dot(p));
  }
  Approach_hits hits;
  double t = 0.0;
  for (int step = 0; step < max_ca_steps; ++step) {
    const std::vector<Transform3> frames = link_frames(hand, translated(start, z, t));
    double object = infinity, blocking = infinity, near = infinity;
    Separation nearest;
    for (std::size_t s = 0; s < hand.shapes.size(); ++s) {
      const Prepared_shape& shape = hand.shapes[s];
      const Transform3 world = hand.shape_world(static_cast<int>(s), frames[shape.link]);
      const Separation sep = hand.object_separation(static_cast<int>(s), world, false, counters);
      if (sep.distance < object) {
        object = sep.distance;
        nearest = sep;
      }
      blocking = std::min(blocking, hand.scene_penetration(static_cast<int>(s), world, infinity, counters));
      near = std::min(near, z.dot(frames[shape.link] * shape.centre) - shape.radius);
    }
    const double distance = std::min(object, blocking);
    if (distance < 0.5 * tolerance) {
      const bool approaching = object < blocking
                                   ? (!nearest.has_points || nearest.distance <= 0.0 ||
                                      z.dot(nearest.on_other - nearest.on_shape) >
                                          1e-6 * (nearest.on_other - nearest.on_shape).norm())
                                   : true;
      if (approaching) {
        if (object <= blocking) {
          hits.object = t + 0.5 * tolerance;
          hits.object_stop = t;  // a Euclidean gap in [0.4, 0.5) contact tolerances left
        } else {
          hits.blocking = t + 0.5 * tolerance;
        }
        return hits;
      }
      t += 0.5 * tolerance;
      continue;
    }
    if (near > far && !(scene.table_z && z.z() < 0.0)) return hits;  // past every mesh: missed
    t += distance - 0.4 * tolerance;  // conservative: a translation along z moves no point farther
  }
  return hits;
}

}  // namespace

Approach_result approach(const Prepared_hand& hand, const Hand_state& start, const Vector3& z, Query_counters& counters) {
  const Approach_hits hits = hand.options.method == Closing_method::rays ? approach_by_rays(hand, start, z, counters)
                                                                        : approach_by_advancement(hand, start, z, counters);
  Approach_result result;
  if (hits.blocking <= hits.object && std::isfinite(hits.blocking)) {
    result.outcome = Posture_outcome::approach_blocked;
    return result;
  }
  if (!std::isfinite(hits.object)) {
    result.outcome = Posture_outcome::approach_missed;
    return result;
  }
  result.outcome = Posture_outcome::closed;
  double t = std::max(0.0, hits.object_stop);
  // validation: no overlap with the object beyond the tolerance, no collision with the scene
  auto penetration = [&](double travel) {
    const std::vector<Transform3> frames = link_frames(hand, translated(start, z, travel));
    double worst = hand.object_distance(frames, false, counters);
    for (std::size_t s = 0; s < hand.shapes.size(); ++s)
      worst = std::min(worst, hand.scene_penetration(static_cast<int>(s),
                                                     hand.shape_world(static_cast<int>(s), frames[hand.shapes[s].link]),
                                                     0.0, counters));
    return worst;
  };
  if (penetration(t) < -hand.options.penetration_tolerance) {
    const double floor = std::min(0.0, penetration(0.0));
    const double full = t;
    t = full * bisect_feasible([&](double lambda) { return penetration(lambda * full) >= floor; }, 1e-6);
  }
  result.distance = t;
  return result;
}

}  // namespace poinsot::detail
