#pragma once
/// \file ray_scene_backend.h
/// Private: the interface the Ray_scene backends (Embree, CGAL AABB_tree) implement, and the
/// double-precision helpers they share.

#include <poinsot/geometry/ray_scene.h>

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace poinsot::detail {

/// One acceleration structure over the scene's meshes (owned by the Ray_scene; stable
/// addresses once built).
class Ray_backend_engine {
 public:
  virtual ~Ray_backend_engine() = default;
  /// builds the structure over `meshes` (geometry id = index).
  virtual void build(const std::vector<Triangle_mesh>& meshes) = 0;
  virtual std::optional<Ray_hit> first_hit(const Ray& ray) const = 0;
  virtual void first_hits(std::span<const Ray> rays, std::span<std::optional<Ray_hit>> hits) const {
    for (std::size_t i = 0; i < rays.size(); ++i) hits[i] = first_hit(rays[i]);
  }
  virtual bool occluded(const Ray& ray) const = 0;
  virtual std::optional<Closest_point> closest_point(const Vector3& point, double max_distance) const = 0;
  virtual void raw_first_hit_distances(std::span<const Ray> rays, std::span<double> t) const = 0;
};

std::unique_ptr<Ray_backend_engine> make_embree_engine();
std::unique_ptr<Ray_backend_engine> make_aabb_tree_engine();


/// returns the unit normal of triangle `triangle` of `mesh` ((b - a) x (c - a), normalised;
/// zero for a degenerate triangle).
Vector3 unit_triangle_normal(const Triangle_mesh& mesh, std::uint32_t triangle);

}  // namespace poinsot::detail
