#include "hand_fcl.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>
#include <vector>

namespace poinsot::detail {
namespace {

constexpr double core_thickness = 1e-9;

/// FCL reports an overlap as -1, and a sphere-triangle overlap as an uninitialised denormal:
/// anything below this is treated as touching or overlapping and settled by a collision query.
constexpr double overlap_threshold = 1e-12;

Transform3 z_to_x() {
  Transform3 t = Transform3::Identity();
  t.linear() = Eigen::AngleAxisd(0.5 * M_PI, Vector3::UnitY()).toRotationMatrix();  // maps z to x
  return t;
}

/// returns the deepest penetration among the contacts of a collision query (0 when the shapes
/// only touch), and one contact point with its mesh triangle, or nothing when they are apart.
struct Overlap {
  bool overlapping = false;
  double depth = 0.0;
  Vector3 point = Vector3::Zero();
  int triangle = -1;
};

Overlap overlap(const fcl::CollisionGeometryd* first, const Transform3& first_world, const fcl::CollisionGeometryd* second,
                const Transform3& second_world, bool first_is_mesh) {
  fcl::CollisionRequestd request(64, true);
  fcl::CollisionResultd result;
  fcl::collide(first, first_world, second, second_world, request, result);
  Overlap out;
  if (!result.isCollision()) return out;
  out.overlapping = true;
  for (std::size_t i = 0; i < result.numContacts(); ++i) {
    const fcl::Contactd& contact = result.getContact(i);
    const double depth = std::isfinite(contact.penetration_depth) ? std::max(contact.penetration_depth, 0.0) : 0.0;
    if (i == 0 || depth > out.depth) {
      out.depth = depth;
      out.point = contact.pos;
      out.triangle = first_is_mesh ? static_cast<int>(contact.b1) : -1;
    }
  }
  return out;
}

fcl::DistanceRequestd distance_request() {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.enable_signed_distance = false;  // signed mode asserts on exact touching in FCL 0.7
  return request;
}

}  // namespace

Fcl_mesh make_fcl_mesh(const Triangle_mesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Mesh_triangle& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  model->addSubModel(vertices, triangles);
  model->endModel();
  return model;
}

Fcl_shape make_fcl_shape(const Hand_shape& shape) {
  Fcl_shape out;
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) {
          out.geometry = std::make_shared<fcl::Boxd>(2.0 * s.half_extents);
        } else if constexpr (std::is_same_v<S, Capsule_shape>) {
          out.geometry = std::make_shared<fcl::Capsuled>(s.radius, 2.0 * s.half_length);
          out.core = s.half_length > 0.0 ? Fcl_geometry(std::make_shared<fcl::Capsuled>(core_thickness, 2.0 * s.half_length))
                                          : Fcl_geometry(std::make_shared<fcl::Sphered>(core_thickness));
          out.core_radius = s.radius;
          out.to_fcl = z_to_x();
        } else if constexpr (std::is_same_v<S, Cylinder_shape>) {
          out.geometry = std::make_shared<fcl::Cylinderd>(s.radius, 2.0 * s.half_length);
          out.to_fcl = z_to_x();
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          out.geometry = std::make_shared<fcl::Sphered>(s.radius);
          out.core = std::make_shared<fcl::Sphered>(core_thickness);
          out.core_radius = s.radius;
        } else {
          out.geometry = make_fcl_mesh(*s.mesh);
          out.is_mesh = true;
        }
      },
      shape.geometry);
  return out;
}

Separation shape_mesh_separation(const Fcl_shape& shape, const Transform3& shape_world,
                                 const fcl::BVHModel<fcl::OBBRSSd>& mesh) {
  const Transform3 pose = shape_world * shape.to_fcl;
  const Transform3 identity = Transform3::Identity();
  const fcl::DistanceRequestd request = distance_request();
  Separation out;
  if (shape.core) {
    // a sphere or capsule: its core at distance `radius`
    fcl::DistanceResultd result;
    fcl::distance(&mesh, identity, shape.core.get(), pose, request, result);
    if (result.min_distance > overlap_threshold) {
      const double core_distance = result.min_distance + core_thickness;
      out.distance = core_distance - shape.core_radius;
      out.has_points = true;
      out.on_other = result.nearest_points[0];
      const Vector3 towards = result.nearest_points[0] - result.nearest_points[1];
      const double length = towards.norm();
      out.on_shape = length > 0.0 ? Vector3(result.nearest_points[1] + (shape.core_radius / length) * towards)
                                  : Vector3(result.nearest_points[1]);
      out.triangle = static_cast<int>(result.b1);
      return out;
    }
    // the core itself touches the mesh: at least `radius` deep
    const Overlap o = overlap(&mesh, identity, shape.geometry.get(), pose, true);
    out.distance = -std::max(shape.core_radius, o.depth);
    out.has_points = o.overlapping;
    out.on_other = out.on_shape = o.point;
    out.triangle = o.triangle;
    return out;
  }
  fcl::DistanceResultd result;
  fcl::distance(&mesh, identity, shape.geometry.get(), pose, request, result);
  if (result.min_distance > overlap_threshold) {
    out.distance = result.min_distance;
    out.has_points = true;
    out.on_other = result.nearest_points[0];
    out.on_shape = result.nearest_points[1];
    out.triangle = static_cast<int>(result.b1);
    return out;
  }
  const Overlap o = overlap(&mesh, identity, shape.geometry.get(), pose, true);
  out.distance = o.overlapping ? -o.depth : 0.0;
  out.has_points = o.overlapping;
  out.on_other = out.on_shape = o.point;
  out.triangle = o.triangle;
  return out;
}

Separation shape_shape_separation(const Fcl_shape& a, const Transform3& a_world, const Fcl_shape& b,
                                  const Transform3& b_world) {
  // FCL swaps a primitive-mesh pair internally but not its nearest points: put a mesh first
  const bool swap = b.is_mesh && !a.is_mesh;
  const Fcl_shape& first = swap ? b : a;
  const Fcl_shape& second = swap ? a : b;
  const Transform3 first_pose = (swap ? b_world : a_world) * first.to_fcl;
  const Transform3 second_pose = (swap ? a_world : b_world) * second.to_fcl;
  fcl::DistanceResultd result;
  fcl::distance(first.geometry.get(), first_pose, second.geometry.get(), second_pose, distance_request(), result);
  Separation out;
  if (result.min_distance > overlap_threshold) {
    out.distance = result.min_distance;
    out.has_points = true;
    out.on_shape = swap ? result.nearest_points[1] : result.nearest_points[0];
    out.on_other = swap ? result.nearest_points[0] : result.nearest_points[1];
    return out;
  }
  const Overlap o = overlap(first.geometry.get(), first_pose, second.geometry.get(), second_pose, false);
  out.distance = o.overlapping ? -o.depth : 0.0;
  out.has_points = o.overlapping;
  out.on_other = out.on_shape = o.point;
  return out;
}

double table_gap(const Hand_shape& shape, const Transform3& shape_world, double table_z) {
  const Eigen::Matrix3d& r = shape_world.linear();
  const Vector3 c = shape_world.translation();
  return std::visit(
      [&](const auto& s) -> double {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) {
          double low = c.z();
          for (int i = 0; i < 3; ++i) low -= std::abs(r(2, i)) * s.half_extents[i];
          return low - table_z;
        } else if constexpr (std::is_same_v<S, Capsule_shape>) {
          return c.z() - std::abs(r(2, 0)) * s.half_length - s.radius - table_z;
        } else if constexpr (std::is_same_v<S, Cylinder_shape>) {
          const double axial = std::abs(r(2, 0));
          return c.z() - axial * s.half_length - s.radius * std::sqrt(std::max(0.0, 1.0 - axial * axial)) - table_z;
        } else if constexpr (std::is_same_v<S, Sphere_shape>) {
          return c.z() - s.radius - table_z;
        } else {
          double low = std::numeric_limits<double>::infinity();
          for (const Vector3& v : s.mesh->vertices) low = std::min(low, (shape_world * v).z());
          return low - table_z;
        }
      },
      shape.geometry);
}

}  // namespace poinsot::detail
