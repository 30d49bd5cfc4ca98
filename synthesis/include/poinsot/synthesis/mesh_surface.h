#pragma once
/// \file mesh_surface.h
/// The parameterisation of a triangle-mesh surface that spatial synthesis anneals over (SPEC
/// 10): a point is (triangle, barycentric coordinates); starts are area-uniform samples; a
/// move steps in the tangent plane and returns to the surface by a closest-point query
/// (Embree's point query, through geometry's `Ray_scene`), so it crosses triangle edges
/// freely. The contact normal is the triangle's inward normal (flat, the default) or the
/// inward interpolation of vertex normals (on request).
///
/// Vertex normals (interpolated mode): where a vertex and its edge neighbours lie on one
/// sphere (to 1e-6 of its radius, the precision of files stored in float; a least-squares fit of
/// the 1-ring), the vertex normal is
/// that sphere's radial direction, so a tessellated sphere's interpolated normals all pass
/// through its centre exactly as the smooth sphere's do; elsewhere it is the area-weighted
/// mean of the incident triangles' normals. Floating point throughout.
///
/// The mesh is assumed outward oriented (io's `load_mesh` turns closed parts outward), so
/// that the inward normal is `-(b - a) x (c - a)`, normalised.

#include <poinsot/geometry/mesh.h>
#include <poinsot/geometry/ray_scene.h>
#include <poinsot/synthesis/random.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace poinsot {

/// Which normal a surface point carries.
enum class Surface_normals {
  flat,          ///< the triangle's own (inward) normal
  interpolated,  ///< the barycentric interpolation of vertex normals, normalised (inward)
};

/// returns "flat" or "interpolated".
[[nodiscard]] std::string_view surface_normals_name(Surface_normals normals);

/// An edge of the mesh where the surface bends: its end points and the angle between its two
/// triangles' normals (pi for an open or non-manifold edge).
struct Surface_crease {
  Vector3 from = Vector3::Zero();
  Vector3 to = Vector3::Zero();
  double angle = 0.0;  ///< radians
};

/// A point of the surface with its contact normal.
struct Surface_location {
  Surface_point where;                ///< triangle and barycentric `(u, v)` of corners 1 and 2
  Vector3 point = Vector3::Zero();    ///< `(1 - u - v) a + u b + v c`
  Vector3 normal = Vector3::UnitZ();  ///< unit inward normal (SPEC 1: the pushing direction)
};

/// Area-uniform samples over a subset of a mesh's triangles (all of them by default).
class Area_sampler {
 public:
  /// builds the cumulative area table over `triangles` (empty: every triangle). The mesh must
  /// outlive the sampler. Throws `Error` when the triangles have no positive area.
  explicit Area_sampler(const Triangle_mesh& mesh, std::vector<std::uint32_t> triangles = {});
  /// returns a uniform point: a triangle with probability proportional to its area, then a
  /// uniform point in it (three draws from `random`).
  [[nodiscard]] Surface_point sample(Random& random) const;
  /// returns the total area of the sampled triangles.
  [[nodiscard]] double area() const { return m_cumulative.empty() ? 0.0 : m_cumulative.back(); }

 private:
  const Triangle_mesh* m_mesh;
  std::vector<std::uint32_t> m_triangles;  ///< empty: the identity
  std::vector<double> m_cumulative;
};

/// A mesh surface prepared for annealing: area sampler, closest-point scene, normals.
/// Once built, every const member is safe to call from many threads at once.
class Mesh_surface {
 public:
  /// prepares `mesh` (copied into an Embree scene for the closest-point queries; the mesh
  /// itself must outlive this object). Throws `Error` for a mesh without a triangle of
  /// positive area or with a non-finite vertex.
  explicit Mesh_surface(const Triangle_mesh& mesh, Surface_normals normals = Surface_normals::flat);
  ~Mesh_surface();
  Mesh_surface(Mesh_surface&&) noexcept;
  Mesh_surface& operator=(Mesh_surface&&) noexcept;

  [[nodiscard]] const Triangle_mesh& mesh() const { return *m_mesh; }
  [[nodiscard]] Surface_normals normals() const { return m_normals; }
  /// returns the surface area and the bounding-box diagonal (the move length's scale).
  [[nodiscard]] double area() const { return m_sampler.area(); }
  [[nodiscard]] double diagonal() const { return m_diagonal; }

  /// returns the located point of triangle `triangle` at barycentric `(u, v)` (clamped into
  /// the triangle). \pre `triangle < mesh().size()`.
  [[nodiscard]] Surface_location at(const Surface_point& where) const;
  /// returns an area-uniform random point of the whole surface.
  [[nodiscard]] Surface_location sample(Random& random) const;
  /// returns the surface point closest to `point` among those within `max_distance` (finite:
  /// the query's cost grows with it), or the point `fallback` when there is none.
  [[nodiscard]] Surface_location closest(const Vector3& point, double max_distance,
                                         const Surface_location& fallback) const;
  /// returns the point reached from `from` by a step of `length` (model units) in a uniformly
  /// random direction of its triangle's plane, returned to the surface by the closest-point
  /// query (edges are crossed freely; on a convex part the step wraps around it).
  [[nodiscard]] Surface_location step(const Surface_location& from, double length, Random& random) const;
  /// returns the inward unit normal at a surface point (flat or interpolated).
  [[nodiscard]] Vector3 inward_normal(const Surface_point& where) const;
  /// returns the outward unit vertex normals (interpolated mode; empty for flat normals).
  [[nodiscard]] const std::vector<Vector3>& vertex_normals() const { return m_vertex_normals; }
  /// returns the unit inward normal of triangle `triangle` (zero for a zero-area triangle).
  [[nodiscard]] Vector3 triangle_inward_normal(std::uint32_t triangle) const;
  /// returns the edges bending by more than 1 degree, and every open or non-manifold edge
  /// (found once, when the surface is built: a sort of the 3 n edge uses).
  [[nodiscard]] const std::vector<Surface_crease>& creases() const { return m_creases; }
  /// returns the scene holding the mesh (geometry 0), for ray queries against the part.
  [[nodiscard]] const Ray_scene& scene() const { return *m_scene; }

 private:
  const Triangle_mesh* m_mesh;
  Surface_normals m_normals;
  Area_sampler m_sampler;
  double m_diagonal = 1.0;
  std::vector<Vector3> m_vertex_normals;
  std::vector<Surface_crease> m_creases;
  std::unique_ptr<Ray_scene> m_scene;
};

/// returns outward unit vertex normals as `Mesh_surface` computes them in interpolated mode
/// (the 1-ring sphere where the ring is on one sphere, else the area-weighted mean).
[[nodiscard]] std::vector<Vector3> compute_vertex_normals(const Triangle_mesh& mesh);

/// returns barycentric `(u, v)` of the point of triangle `(a, b, c)` nearest to `p`'s
/// projection on its plane, clamped into the triangle. Floating point.
[[nodiscard]] Surface_point barycentric_in_triangle(const Vector3& p, const Vector3& a, const Vector3& b,
                                                    const Vector3& c, std::uint32_t triangle);

}  // namespace poinsot
