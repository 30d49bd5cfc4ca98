#pragma once
/// \file mesh.h
/// Indexed triangle meshes (the object and obstacle surfaces of SPEC 4), their mass
/// properties (volume, volume centroid: the default origin of SPEC 1, `r_max`), midpoint
/// subdivision, and area-uniform surface sampling.

#include <poinsot/geometry/types.h>

#include <array>
#include <cstdint>
#include <vector>

namespace poinsot {

/// One triangle: three vertex indices, counter-clockwise seen from outside for an outward
/// oriented closed mesh (so that `(b - a) x (c - a)` is the outward normal).
using Mesh_triangle = std::array<std::uint32_t, 3>;

/// An indexed triangle mesh in double coordinates (model units, after any `--scale`).
struct Triangle_mesh {
  std::vector<Vector3> vertices;
  std::vector<Mesh_triangle> triangles;

  /// returns the number of triangles.
  std::size_t size() const { return triangles.size(); }
  /// returns the three corners of triangle `i`. \pre `i < size()` and valid indices.
  std::array<Vector3, 3> corners(std::size_t i) const {
    const Mesh_triangle& t = triangles[i];
    return {vertices[t[0]], vertices[t[1]], vertices[t[2]]};
  }
};

/// An axis-aligned box.
struct Box_3 {
  Vector3 min = Vector3::Zero();
  Vector3 max = Vector3::Zero();
  /// returns the length of the box diagonal.
  double diagonal() const { return (max - min).norm(); }
};

/// returns the bounding box of the mesh's vertices (a zero box at the origin when empty).
/// Exact (min/max of the input doubles).
Box_3 bounding_box(const Triangle_mesh& mesh);

/// returns `(b - a) x (c - a)` of triangle `i`: twice its area times the unit normal, the
/// normal oriented by the vertex order. Floating point.
Vector3 triangle_normal(const Triangle_mesh& mesh, std::size_t i);

/// Mass properties of a mesh seen as a uniform solid (SPEC 1).
struct Mesh_properties {
  double area = 0.0;                        ///< surface area, model units squared
  double signed_volume = 0.0;               ///< divergence-theorem volume; > 0 for an outward closed mesh
  Vector3 volume_centroid = Vector3::Zero();  ///< centre of mass of the solid (valid when `signed_volume != 0`)
  Vector3 area_centroid = Vector3::Zero();    ///< centre of mass of the surface shell
  Box_3 box;                                ///< bounding box of the vertices
};

/// computes area, signed volume, the volume and area centroids and the bounding box.
/// The volume is accumulated from tetrahedra against the box centre (for precision far
/// from the origin). Floating point. The volume centroid is meaningful only for a closed,
/// consistently oriented mesh; on an open mesh use the area centroid (io's loader decides).
Mesh_properties mesh_properties(const Triangle_mesh& mesh);

/// returns the largest distance from `point` to a vertex of the mesh (SPEC 1's `r_max`
/// when `point` is the origin `o`). Floating point.
double max_distance_from(const Triangle_mesh& mesh, const Vector3& point);

/// returns the mesh with every triangle split into four at its edge midpoints (shared
/// midpoints are shared vertices, so a closed manifold mesh stays closed and manifold and the
/// orientation is kept). The surface is unchanged (midpoint, not Loop, subdivision).
Triangle_mesh subdivide_midpoint(const Triangle_mesh& mesh);

/// returns an icosphere: the regular icosahedron subdivided `levels` times at edge midpoints
/// (20 * 4^levels triangles), vertices projected onto the sphere of `radius` around `centre`,
/// outward oriented. Floating point. \pre levels >= 0, radius > 0.
Triangle_mesh icosphere(int levels, double radius, const Vector3& centre = Vector3::Zero());

/// returns the mesh with every edge cut into `n` equal segments and every triangle into
/// `n * n` (a regular grid in barycentric coordinates; shared edges get shared vertices, so a
/// closed manifold mesh stays closed and manifold, and the orientation is kept). `n = 1`
/// copies, `n = 2` equals `subdivide_midpoint`. Used to make large meshes at run time from a
/// shipped model. Throws `Error` for `n < 1`.
Triangle_mesh subdivide_uniform(const Triangle_mesh& mesh, int n);

/// A point on a mesh surface: triangle index and barycentric coordinates of corners 1 and 2
/// (`point = (1 - u - v) a + u b + v c`).
struct Surface_point {
  std::uint32_t triangle = 0;
  double u = 0.0;
  double v = 0.0;
};

/// Area-uniform sampling of a mesh surface (SPEC 4: global samples are area-uniform). Holds
/// the cumulative area table; the mesh must outlive the sampler.
class Surface_sampler {
 public:
  /// builds the table. Throws `Error` when the mesh has no triangle of positive area.
  explicit Surface_sampler(const Triangle_mesh& mesh);

  /// returns the surface point for two independent uniform numbers in [0, 1): `r_triangle`
  /// picks a triangle with probability proportional to its area, `r_u, r_v` a uniform point
  /// in it. Deterministic in its inputs.
  Surface_point sample(double r_triangle, double r_u, double r_v) const;

  /// returns the position of a surface point.
  Vector3 position(const Surface_point& point) const;

 private:
  const Triangle_mesh* m_mesh;
  std::vector<double> m_cumulative_area;
};

}  // namespace poinsot
