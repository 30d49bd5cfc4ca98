#pragma once
/// \file prepared_hand.h
/// Private: a hand prepared for one scene (the body of `Posture_executor`): per link its chain
/// of joints from the palm and its shapes; per shape its FCL geometry, bounding sphere, surface
/// samples and clusters (and an Embree scene of its own for a mesh shape); the shape pairs
/// checked for self-collision; and the distance queries on posed shapes shared by approach,
/// closing, validation and contacts.

#include <poinsot/geometry/ray_scene.h>
#include <poinsot/synthesis/hand_closing.h>

#include "grasp_scene_impl.h"
#include "hand_fcl.h"
#include "hand_shape_samples.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace poinsot::detail {

/// What a posture's execution counts (`Posture_execution`).
struct Query_counters {
  std::uint64_t rays = 0;
  std::uint64_t distance_queries = 0;
  std::uint64_t closest_point_queries = 0;
};

/// The distances of one posed hand that a closed pose needs (validation, contacts, the minimum
/// distance), computed once: FCL queries only for the shapes within `near` of a surface.
struct Pose_report {
  std::vector<std::optional<Separation>> object;  ///< per shape: its separation from the object, when near
  std::vector<bool> offending;                    ///< per link: penetrates something deeper than the tolerance
  bool any_offending = false;
  /// returns the minimum over the near shapes (+infinity when none is near)
  double near_object_distance() const;
};

/// A piece of a thick box as its own FCL box: FCL bounds a box by an OBBRSS whose swept-sphere
/// radius is half the box's smallest extent, which for a box tens of millimetres thick in every
/// direction prunes nothing near a fine mesh (a Franka palm against 20 000 triangles takes
/// milliseconds per query). A box whose smallest half extent exceeds `fcl_piece_size / 2` is cut
/// into pieces at most `fcl_piece_size` wide.
struct Fcl_piece {
  Fcl_shape fcl;
  Transform3 pose = Transform3::Identity();  ///< piece frame in the shape frame
  Vector3 centre = Vector3::Zero();          ///< in the shape frame
  double radius = 0.0;
};
constexpr double fcl_piece_size = 16.0;

struct Prepared_shape {
  int link = 0;
  int index = 0;  ///< in the link's `shapes`
  const Hand_shape* shape = nullptr;
  Fcl_shape fcl;
  Vector3 centre = Vector3::Zero();  ///< bounding-sphere centre, link frame
  double radius = 0.0;               ///< bounding-sphere radius
  double inner = 0.0;                ///< radius of a ball inside the shape about `centre`
  std::vector<Shape_sample> samples;
  std::vector<Sample_cluster> clusters;
  std::shared_ptr<Ray_scene> mesh_rays;  ///< mesh shapes: the mesh in its shape frame
  std::vector<Fcl_piece> pieces;          ///< a big box cut into pieces; empty: `fcl` is the whole shape
  std::vector<std::pair<Vector3, Vector3>> edges;  ///< a box's 12 edges, link frame (exact edge-edge contacts)
};

struct Prepared_link {
  std::vector<int> shapes;  ///< indices into `Prepared_hand::shapes`
  std::vector<int> chain;   ///< joints from the palm to this link, in order
};

class Prepared_hand {
 public:
  /// \pre the hand and the options are valid.
  /// `with_samples = false` skips the surface samples (distance queries only).
  Prepared_hand(const Hand& hand, const Grasp_scene& scene, const Closing_options& options, bool with_samples = true);

  const Hand& hand;
  const Grasp_scene::Impl& scene;
  Closing_options options;
  std::vector<Prepared_shape> shapes;
  std::vector<Prepared_link> links;
  std::vector<std::pair<int, int>> self_pairs;  ///< shape pairs on non-adjacent, non-ignored links
  std::vector<bool> closing_dof;                ///< by DOF: moved by closing
  std::size_t sample_count = 0;

  /// returns the pose of shape `s` (shape frame in the object frame) for the link frames `links`.
  Transform3 shape_world(int s, const Transform3& link_frame) const { return link_frame * shapes[s].shape->pose; }

  /// returns a distance within which some surface of the scene surely lies from `p` (the
  /// distance to a corner of the object's first triangle, rounded up): the search radius of a closest-point
  /// query that must find the nearest surface. An unbounded query starts from a radius found by
  /// a pass over every vertex of the scene (a million-triangle object pays that per query).
  double surface_within(const Vector3& p) const {
    return (p - scene.object.vertices[scene.object.triangles.front()[0]]).norm() * (1.0 + 1e-9) + 1e-9;
  }

  /// returns the signed separation of posed shape `s` from mesh `geometry` (the pieces of a big
  /// box queried nearest first, skipped when their bounding sphere is clear of the scene).
  Separation mesh_separation(int s, const Transform3& shape_world, std::uint32_t geometry, Query_counters& counters) const;

  /// returns the signed separation of posed shape `s` from the object; with `check_inside`, a
  /// shape whose centre lies inside the closed object while its surface is clear counts as wholly
  /// inside: `-(distance + inner radius)`.
  Separation object_separation(int s, const Transform3& shape_world, bool check_inside, Query_counters& counters) const;

  /// returns the most negative signed distance of posed shape `s` to the obstacles and the table
  /// (+infinity when there are none or all are farther than `cutoff`).
  double scene_penetration(int s, const Transform3& shape_world, double cutoff, Query_counters& counters) const;

  /// returns the signed minimum distance from the posed hand to the object (`links`: link frames).
  double object_distance(const std::vector<Transform3>& links, bool check_inside, Query_counters& counters) const;

  /// returns the signed separation of the self pair `pair` (index into `self_pairs`; `on_shape`
  /// on the first shape), or nothing when their bounding spheres are farther apart than `cutoff`.
  std::optional<Separation> self_separation(std::size_t pair, const std::vector<Transform3>& links, double cutoff,
                                            Query_counters& counters) const;

  /// returns whether the posed hand collides (`hand_collides`) with itself, the obstacles or the
  /// table deeper than `tolerance`; when `with_object`, penetrating the object too. Fills
  /// `offending` (by link) when given.
  bool collides(const std::vector<Transform3>& links, double tolerance, bool with_object, Query_counters& counters,
                std::vector<bool>* offending = nullptr) const;

  /// returns the report of the posed hand: separations from the object of the shapes within
  /// `near` (mm) of a surface, and the links penetrating the object, an obstacle, the table or
  /// another link deeper than `tolerance` (no inside test: a closing moves continuously from
  /// outside).
  Pose_report report(const std::vector<Transform3>& links, double near, double tolerance, Query_counters& counters) const;

  /// returns whether links `a` and `b` are linked by a joint or listed in `ignore_pairs`.
  bool adjacent(int a, int b) const;
};

}  // namespace poinsot::detail
