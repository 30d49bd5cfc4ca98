#pragma once
/// \file hand_fcl.h
/// Private: FCL 0.7 (Debian libfcl-dev) behind the hand's distance queries. Posed hand shapes
/// (box, capsule, cylinder, sphere, mesh) as FCL geometries, triangle meshes as OBBRSS BVHs,
/// and signed separations that work around FCL 0.7's weak spots, measured here:
/// * separated pairs: FCL's distance and nearest points are right to about 1e-7 mm;
/// * overlapping pairs: the unsigned distance is -1 (sphere-triangle returns an uninitialised
///   denormal instead), and `enable_signed_distance` for a mesh aborts on an assertion when the
///   shapes touch exactly; so overlap depth comes from a collision query with contacts (libccd
///   EPA: exact for a box or cylinder face pressed into a face, up to +25 % for a capsule), and
///   spheres and capsules are measured as their core point or segment (a capsule of radius
///   1e-9) at distance `radius`, which is exact while the core stays outside.
/// The table is not an FCL half-space: `table_gap` is the exact lowest point of the posed shape.

#include <poinsot/geometry/hand.h>
#include <poinsot/geometry/mesh.h>

#include <fcl/fcl.h>

#include <memory>

namespace poinsot::detail {

using Fcl_geometry = std::shared_ptr<fcl::CollisionGeometryd>;
using Fcl_mesh = std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>>;

/// returns the mesh as an FCL OBBRSS BVH (its own frame).
Fcl_mesh make_fcl_mesh(const Triangle_mesh& mesh);

/// One hand shape as FCL sees it.
struct Fcl_shape {
  Fcl_geometry geometry;
  /// spheres and capsules: the core (a point or segment as a sphere or capsule of radius
  /// 1e-9), measured at distance `core_radius`
  Fcl_geometry core;
  double core_radius = 0.0;
  bool is_mesh = false;
  /// shape frame to FCL's geometry frame: FCL's capsules and cylinders run along z, ours along x
  Transform3 to_fcl = Transform3::Identity();
};

/// builds the FCL geometry of a hand shape. \pre the shape is valid (`validate_hand`).
Fcl_shape make_fcl_shape(const Hand_shape& shape);

/// A signed separation between a posed shape and another body.
struct Separation {
  double distance = 0.0;          ///< > 0: separated; <= 0: minus the penetration depth
  bool has_points = false;        ///< nearest points known (separated, or a contact point of an overlap)
  Vector3 on_other = Vector3::Zero();  ///< on the mesh or the second shape (object frame)
  Vector3 on_shape = Vector3::Zero();  ///< on the (first) shape
  int triangle = -1;              ///< the mesh triangle of `on_other`, when known
};

/// returns the signed separation of a shape posed at `shape_world` (shape frame in the object
/// frame) from a mesh (in the object frame). Does not test whether the shape lies wholly inside
/// the mesh (the caller's inside test does).
Separation shape_mesh_separation(const Fcl_shape& shape, const Transform3& shape_world, const fcl::BVHModel<fcl::OBBRSSd>& mesh);

/// returns the signed separation of two posed shapes.
Separation shape_shape_separation(const Fcl_shape& a, const Transform3& a_world, const Fcl_shape& b,
                                  const Transform3& b_world);

/// returns the signed height of the posed shape's lowest point above the plane `z = table_z`
/// (exact up to rounding: support function of the box, capsule, sphere, cylinder; lowest vertex
/// of a mesh).
double table_gap(const Hand_shape& shape, const Transform3& shape_world, double table_z);

}  // namespace poinsot::detail
