#include "prepared_hand.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace poinsot::detail {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

double box_distance(const Box_3& box, const Vector3& p) {
  const Vector3 outside = (box.min - p).cwiseMax(p - box.max).cwiseMax(0.0);
  return outside.norm();
}

}  // namespace

Prepared_hand::Prepared_hand(const Hand& hand_, const Grasp_scene& scene_, const Closing_options& options_,
                             bool with_samples)
    : hand(hand_), scene(scene_.impl()), options(options_) {
  links.resize(hand.links.size());
  for (std::size_t l = 1; l < hand.links.size(); ++l) {
    // joints are in topological order: the parent's chain is complete
    const int joint = hand.links[l].parent_joint;
    links[l].chain = links[hand.joints[joint].parent_link].chain;
    links[l].chain.push_back(joint);
  }
  const double cluster_size = 4.0 * options.sample_spacing;
  for (std::size_t l = 0; l < hand.links.size(); ++l)
    for (std::size_t i = 0; i < hand.links[l].shapes.size(); ++i) {
      Prepared_shape s;
      s.link = static_cast<int>(l);
      s.index = static_cast<int>(i);
      s.shape = &hand.links[l].shapes[i];
      s.fcl = make_fcl_shape(*s.shape);
      Vector3 centre;
      bounding_sphere(s.shape->geometry, centre, s.radius);
      s.centre = s.shape->pose * centre;
      s.inner = inner_radius(s.shape->geometry);
      if (with_samples)
        s.samples = sample_shape(*s.shape, options.sample_spacing, 0.25 * options.contact_tolerance, cluster_size, s.clusters);
      if (const auto* box = std::get_if<Box_shape>(&s.shape->geometry)) {
        const Vector3& h = box->half_extents;
        for (int axis = 0; axis < 3; ++axis)
          for (int corner = 0; corner < 4; ++corner) {
            Vector3 a = h, b = h;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            a[axis] = -h[axis];
            a[u] = b[u] = (corner & 1) ? h[u] : -h[u];
            a[v] = b[v] = (corner & 2) ? h[v] : -h[v];
            s.edges.emplace_back(s.shape->pose * a, s.shape->pose * b);
          }
      }
      if (const auto* box = std::get_if<Box_shape>(&s.shape->geometry);
          box && box->half_extents.minCoeff() > 0.5 * fcl_piece_size) {
        int n[3];
        for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::ceil(2.0 * box->half_extents[k] / fcl_piece_size)));
        if (n[0] * n[1] * n[2] > 1) {
          const Vector3 half(box->half_extents.x() / n[0], box->half_extents.y() / n[1], box->half_extents.z() / n[2]);
          for (int i = 0; i < n[0]; ++i)
            for (int j = 0; j < n[1]; ++j)
              for (int k = 0; k < n[2]; ++k) {
                Fcl_piece piece;
                piece.centre = -box->half_extents + Vector3((2 * i + 1) * half.x(), (2 * j + 1) * half.y(), (2 * k + 1) * half.z());
                piece.pose.translation() = piece.centre;
                piece.radius = half.norm();
                piece.fcl = make_fcl_shape(Hand_shape{Box_shape{half}, Transform3::Identity(), false});
                s.pieces.push_back(std::move(piece));
              }
        }
      }
      if (const auto* mesh = std::get_if<Mesh_shape>(&s.shape->geometry)) {
        s.mesh_rays = std::make_shared<Ray_scene>();
        s.mesh_rays->add_mesh(*mesh->mesh);
        s.mesh_rays->commit();
      }
      sample_count += s.samples.size();
      links[l].shapes.push_back(static_cast<int>(shapes.size()));
      shapes.push_back(std::move(s));
    }
  for (std::size_t a = 0; a < hand.links.size(); ++a)
    for (std::size_t b = a + 1; b < hand.links.size(); ++b) {
      if (adjacent(static_cast<int>(a), static_cast<int>(b))) continue;
      for (int sa : links[a].shapes)
        for (int sb : links[b].shapes) self_pairs.emplace_back(sa, sb);
    }
  closing_dof.assign(hand.dofs.size(), false);
  if (hand.search.closing_dofs.empty()) {
    for (std::size_t d = 0; d < hand.dofs.size(); ++d) closing_dof[d] = hand.dofs[d].close != 0;
  } else {
    for (int d : hand.search.closing_dofs)
      if (d >= 0 && d < static_cast<int>(hand.dofs.size())) closing_dof[d] = hand.dofs[d].close != 0;
  }
}

bool Prepared_hand::adjacent(int a, int b) const {
  for (const Hand_joint& joint : hand.joints)
    if ((joint.parent_link == a && joint.child_link == b) || (joint.parent_link == b && joint.child_link == a)) return true;
  for (const auto& [x, y] : hand.ignore_pairs)
    if ((x == a && y == b) || (x == b && y == a)) return true;
  return false;
}

Separation Prepared_hand::mesh_separation(int s, const Transform3& world, std::uint32_t geometry,
                                          Query_counters& counters) const {
  const Prepared_shape& shape = shapes[s];
  const fcl::BVHModel<fcl::OBBRSSd>& mesh = *scene.fcl_meshes[geometry];
  if (shape.pieces.empty()) {
    ++counters.distance_queries;
    return shape_mesh_separation(shape.fcl, world, mesh);
  }
  // the pieces nearest the mesh's bounding box first; a piece farther than the best separation
  // (or, once overlapping, clear of every surface) cannot change the answer
  struct Candidate {
    double bound;
    std::size_t piece;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(shape.pieces.size());
  for (std::size_t p = 0; p < shape.pieces.size(); ++p)
    candidates.push_back({box_distance(scene.boxes[geometry], world * shape.pieces[p].centre) - shape.pieces[p].radius, p});
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.bound < b.bound || (a.bound == b.bound && a.piece < b.piece);
  });
  Separation best;
  best.distance = infinity;
  for (const Candidate& c : candidates) {
    const Fcl_piece& piece = shape.pieces[c.piece];
    const double reach = std::max(best.distance, 0.0);
    if (c.bound > reach) break;
    if (std::isfinite(reach)) {
      // the distance from the piece's centre to the nearest surface of the scene bounds the piece's
      // distance to this mesh from below
      ++counters.closest_point_queries;
      const std::optional<Closest_point> nearest = scene.rays.closest_point(world * piece.centre, piece.radius + reach);
      if (!nearest || nearest->distance - piece.radius > reach) continue;
    }
    ++counters.distance_queries;
    const Separation sep = shape_mesh_separation(piece.fcl, world * piece.pose, mesh);
    if (sep.distance < best.distance) best = sep;
  }
  return best;
}

Separation Prepared_hand::object_separation(int s, const Transform3& world, bool check_inside,
                                            Query_counters& counters) const {
  const Prepared_shape& shape = shapes[s];
  Separation out = mesh_separation(s, world, 0, counters);
  if (check_inside && out.distance > 0.0 && scene.closed[0]) {
    const Vector3 centre = world * (shape.shape->pose.inverse() * shape.centre);
    if (scene.inside(0, centre, counters.rays)) out.distance = -(out.distance + shape.inner);
  }
  return out;
}

double Prepared_hand::scene_penetration(int s, const Transform3& world, double cutoff, Query_counters& counters) const {
  const Prepared_shape& shape = shapes[s];
  double worst = infinity;
  const Vector3 centre = world * (shape.shape->pose.inverse() * shape.centre);
  for (std::uint32_t g = 1; g < scene.mesh_count(); ++g) {
    if (box_distance(scene.boxes[g], centre) > shape.radius + cutoff) continue;
    Separation sep = mesh_separation(static_cast<int>(s), world, g, counters);
    if (sep.distance > 0.0 && scene.closed[g] && scene.inside(g, centre, counters.rays))
      sep.distance = -(sep.distance + shape.inner);
    worst = std::min(worst, sep.distance);
  }
  if (scene.table_z) worst = std::min(worst, table_gap(*shape.shape, world, *scene.table_z));
  return worst;
}

double Prepared_hand::object_distance(const std::vector<Transform3>& frames, bool check_inside,
                                      Query_counters& counters) const {
  // lower bounds from the bounding spheres (distance from the centre to the nearest surface of
  // the scene, which is at most that to the object), then exact queries in increasing order
  struct Candidate {
    double bound;
    int shape;
  };
  std::vector<Candidate> candidates;
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    const Vector3 centre = frames[shapes[s].link] * shapes[s].centre;
    ++counters.closest_point_queries;
    const std::optional<Closest_point> nearest = scene.rays.closest_point(centre, surface_within(centre));
    const double bound = nearest ? nearest->distance - shapes[s].radius : infinity;
    candidates.push_back({check_inside && bound > 0.0 ? 0.0 : bound, static_cast<int>(s)});
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.bound < b.bound || (a.bound == b.bound && a.shape < b.shape); });
  double best = infinity;
  for (const Candidate& c : candidates) {
    if (c.bound > 0.0 && c.bound >= best) break;
    const Separation sep =
        object_separation(c.shape, shape_world(c.shape, frames[shapes[c.shape].link]), check_inside, counters);
    best = std::min(best, sep.distance);
  }
  return best;
}

std::optional<Separation> Prepared_hand::self_separation(std::size_t pair, const std::vector<Transform3>& frames,
                                                         double cutoff, Query_counters& counters) const {
  const auto [a, b] = self_pairs[pair];
  const Prepared_shape& sa = shapes[a];
  const Prepared_shape& sb = shapes[b];
  const Vector3 ca = frames[sa.link] * sa.centre, cb = frames[sb.link] * sb.centre;
  if ((ca - cb).norm() - sa.radius - sb.radius > cutoff) return std::nullopt;
  ++counters.distance_queries;
  return shape_shape_separation(sa.fcl, shape_world(a, frames[sa.link]), sb.fcl, shape_world(b, frames[sb.link]));
}

double Pose_report::near_object_distance() const {
  double best = infinity;
  for (const std::optional<Separation>& sep : object)
    if (sep) best = std::min(best, sep->distance);
  return best;
}

Pose_report Prepared_hand::report(const std::vector<Transform3>& frames, double near, double tolerance,
                                  Query_counters& counters) const {
  Pose_report out;
  out.object.assign(shapes.size(), std::nullopt);
  out.offending.assign(hand.links.size(), false);
  auto mark = [&](int link) {
    out.offending[link] = true;
    out.any_offending = true;
  };
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    const Prepared_shape& shape = shapes[s];
    const Transform3 world = shape_world(static_cast<int>(s), frames[shape.link]);
    ++counters.closest_point_queries;
    const std::optional<Closest_point> nearest = scene.rays.closest_point(frames[shape.link] * shape.centre, shape.radius + near);
    if (nearest) {
      out.object[s] = object_separation(static_cast<int>(s), world, false, counters);
      if (out.object[s]->distance < -tolerance) mark(shape.link);
    }
    const double others = nearest ? scene_penetration(static_cast<int>(s), world, 0.0, counters)
                                  : (scene.table_z ? table_gap(*shape.shape, world, *scene.table_z) : infinity);
    if (others < -tolerance) mark(shape.link);
  }
  for (std::size_t p = 0; p < self_pairs.size(); ++p) {
    const std::optional<Separation> sep = self_separation(p, frames, 0.0, counters);
    if (sep && sep->distance < -tolerance) {
      mark(shapes[self_pairs[p].first].link);
      mark(shapes[self_pairs[p].second].link);
    }
  }
  return out;
}

bool Prepared_hand::collides(const std::vector<Transform3>& frames, double tolerance, bool with_object,
                             Query_counters& counters, std::vector<bool>* offending) const {
  bool any = false;
  auto mark = [&](int link) {
    any = true;
    if (offending) (*offending)[link] = true;
  };
  if (offending) offending->assign(hand.links.size(), false);
  for (std::size_t p = 0; p < self_pairs.size(); ++p) {
    if (!offending && any) return true;
    const std::optional<Separation> sep = self_separation(p, frames, 0.0, counters);
    if (sep && sep->distance < -tolerance) {
      mark(shapes[self_pairs[p].first].link);
      mark(shapes[self_pairs[p].second].link);
    }
  }
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    if (!offending && any) return true;
    const Transform3 world = shape_world(static_cast<int>(s), frames[shapes[s].link]);
    if (scene_penetration(static_cast<int>(s), world, 0.0, counters) < -tolerance) mark(shapes[s].link);
  }
  if (with_object) {
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      if (!offending && any) return true;
      const Vector3 centre = frames[shapes[s].link] * shapes[s].centre;
      ++counters.closest_point_queries;
      const std::optional<Closest_point> nearest = scene.rays.closest_point(centre, shapes[s].radius + tolerance);
      const bool inside_possible = scene.closed[0];
      if (!nearest && !inside_possible) continue;
      const Transform3 world = shape_world(static_cast<int>(s), frames[shapes[s].link]);
      if (!nearest) {
        // clear of every surface: penetrating only when wholly inside
        if (scene.inside(0, centre, counters.rays)) mark(shapes[s].link);
        continue;
      }
      if (object_separation(static_cast<int>(s), world, true, counters).distance < -tolerance) mark(shapes[s].link);
    }
  }
  return any;
}

}  // namespace poinsot::detail
