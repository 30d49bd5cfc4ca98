#pragma once
/// \file primitive_mesh.h
/// Triangle meshes of primitive solids, outward oriented and closed: the hand's collision
/// shapes drawn in pictures, and the test objects of the thesis's table 5.2 (cube, box, book,
/// cylinder, sphere, cone, ...) in `bench grasp`. Floating point (vertices on circles are
/// rounded); curved solids are inscribed polyhedra with `segments` facets around.

#include <poinsot/geometry/hand.h>
#include <poinsot/geometry/mesh.h>

namespace poinsot {

/// returns the box `[-h, h]` (12 triangles).
[[nodiscard]] Triangle_mesh box_mesh(const Vector3& half_extents);

/// returns the solid cylinder of axis `x` from `-half_length` to `+half_length`.
[[nodiscard]] Triangle_mesh cylinder_mesh(double radius, double half_length, int segments = 32);

/// returns the capsule of axis `x`: the segment `[-half_length, half_length] x` swept by a ball.
[[nodiscard]] Triangle_mesh capsule_mesh(double radius, double half_length, int segments = 24);

/// returns the cone of axis `z`, base disc of `radius` at `z = 0`, apex at `z = height`.
[[nodiscard]] Triangle_mesh cone_mesh(double radius, double height, int segments = 32);

/// returns a hand shape's mesh in its own frame (a mesh shape: its mesh).
[[nodiscard]] Triangle_mesh shape_mesh(const Shape_geometry& shape, int segments = 24);

/// returns the mesh with every vertex mapped by `transform`.
[[nodiscard]] Triangle_mesh transformed(Triangle_mesh mesh, const Transform3& transform);

/// appends `from`'s vertices and triangles to `to`.
void append_mesh(Triangle_mesh& to, const Triangle_mesh& from);

}  // namespace poinsot
