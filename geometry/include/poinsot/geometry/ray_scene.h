#pragma once
/// \file ray_scene.h
/// Ray casting against the object and obstacle meshes (SPEC 4: contact generation, finger
/// closing and approach are driven by ray casts). One scene holds several meshes, each with
/// its own geometry id; queries are first hit (single rays and packets), all hits along a
/// ray, occlusion and closest point. Two interchangeable backends: Embree (the default and
/// the fast one) and CGAL's AABB_tree (the peer a CGAL user would pick; kept for the
/// benchmark and for cross-checking hits). The backends are hidden (pimpl): this header
/// includes neither.
///
/// Geometry is traced in float by Embree and in double by CGAL; results are floating point,
/// not exact. Once `commit()` has returned, every const query is safe to call from many
/// threads at once.

#include <poinsot/geometry/mesh.h>
#include <poinsot/geometry/types.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace poinsot {

/// The ray-casting engine behind a `Ray_scene`.
enum class Ray_backend {
  embree,     ///< Intel Embree 3 (float BVH, robust traversal)
  aabb_tree,  ///< CGAL AABB_tree over double triangles (Epick constructions)
};

/// A ray `origin + t direction`, `t_near <= t <= t_far` (t in units of |direction|; the
/// direction need not be unit length, but must be non-zero and finite).
struct Ray {
  Vector3 origin = Vector3::Zero();
  Vector3 direction = Vector3::UnitX();
  double t_near = 0.0;
  double t_far = std::numeric_limits<double>::infinity();
};

/// A ray-surface intersection.
struct Ray_hit {
  double t = 0.0;                    ///< ray parameter of the hit
  Vector3 point = Vector3::Zero();   ///< `origin + t direction`
  Vector3 normal = Vector3::UnitZ(); ///< unit geometric normal of the triangle, oriented by its vertex order (outward on an outward-oriented mesh)
  std::uint32_t geometry = 0;        ///< geometry id returned by `add_mesh`
  std::uint32_t triangle = 0;        ///< triangle index within that mesh
  double u = 0.0, v = 0.0;           ///< barycentric coordinates of corners 1 and 2

  /// returns the contact normal of SPEC 1 at this hit: the inward one, `-normal`.
  Vector3 inward_normal() const { return -normal; }
};

/// The surface point closest to a query point.
/// returns the point of triangle `abc` closest to `p` (Ericson, Real-Time Collision Detection
/// 5.1.5); a degenerate triangle gives `a`. Floating point.
[[nodiscard]] Vector3 closest_point_on_triangle(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c);

struct Closest_point {
  Vector3 point = Vector3::Zero();
  double distance = 0.0;
  std::uint32_t geometry = 0;
  std::uint32_t triangle = 0;
};

/// A scene of triangle meshes to cast rays into. Build it (`add_mesh` ..., then `commit`),
/// then query it from any number of threads.
class Ray_scene {
 public:
  /// creates an empty scene using `backend`. Embree scenes share one process-wide device
  /// (created on first use, with an error callback that turns device errors into a thrown
  /// `std::runtime_error` from the call that caused them) and use the robust scene flag.
  explicit Ray_scene(Ray_backend backend = Ray_backend::embree);
  ~Ray_scene();
  Ray_scene(Ray_scene&&) noexcept;
  Ray_scene& operator=(Ray_scene&&) noexcept;

  /// adds a copy of `mesh` and returns its geometry id (0, 1, ... in the order added).
  /// Throws `Error` when the scene is already committed, the mesh has no triangle, a vertex
  /// is not finite or an index is out of range. Degenerate triangles are kept (never hit).
  std::uint32_t add_mesh(const Triangle_mesh& mesh);

  /// builds the acceleration structure (BVH). Throws `Error` when the scene is empty.
  void commit();

  /// returns whether `commit` has run.
  bool committed() const;
  /// returns the mesh of a geometry id; throws `Error` for an id `add_mesh` did not return.
  const Triangle_mesh& mesh(std::uint32_t geometry) const;

  /// returns the nearest hit with `t_near <= t <= t_far`, or nothing when the ray misses.
  /// \pre committed.
  std::optional<Ray_hit> first_hit(const Ray& ray) const;

  /// casts many rays: `hits[i]` is `first_hit(rays[i])`. Embree traces them as 8-wide
  /// packets (`rtcIntersect8`). \pre committed, `hits.size() == rays.size()`.
  void first_hits(std::span<const Ray> rays, std::span<std::optional<Ray_hit>> hits) const;

  /// returns every crossing of the surface along the ray in increasing `t` (at most
  /// `max_hits`). Hits closer than `offset(ray)` to the previous one are one crossing (a ray
  /// through an edge or a vertex touches several triangles once), so both backends return
  /// the same list. \pre committed.
  std::vector<Ray_hit> all_hits(const Ray& ray, std::size_t max_hits = 256) const;

  /// returns the ray-parameter offset used to continue a ray past a hit: about 1e-6 of the
  /// coordinates' magnitude (scene and ray origin) over |direction|. Continuing from a hit
  /// with no offset re-hits the same triangle about half the time in float.
  double offset(const Ray& ray) const;

  /// returns true when some surface point lies on the ray with `t_near <= t <= t_far`.
  /// \pre committed.
  bool occluded(const Ray& ray) const;

  /// returns the surface point closest to `point` within `max_distance`, or nothing.
  /// Computed in double on the candidate triangles. \pre committed.
  std::optional<Closest_point> closest_point(const Vector3& point,
                                             double max_distance = std::numeric_limits<double>::infinity()) const;

  /// Benchmark baseline: the bare backend call per ray (Embree `rtcIntersect1`, flush-to-zero
  /// set once for the whole loop; CGAL `first_intersection`) with no post-processing; writes
  /// the hit distance `t` (or +infinity) per ray. Used by `poinsot bench rays` to show what
  /// the wrapper costs. \pre committed, `t.size() == rays.size()`.
  void raw_first_hit_distances(std::span<const Ray> rays, std::span<double> t) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace poinsot
