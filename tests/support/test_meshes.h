#pragma once
/// \file test_meshes.h
/// Small closed meshes shared by the mesh, mesh repair, ray scene and mesh io tests.

#include <poinsot/geometry/mesh.h>

namespace poinsot::testing {

/// a unit-free axis-aligned box [0,a]x[0,b]x[0,c], outward triangles
inline Triangle_mesh box(double a, double b, double c) {
  Triangle_mesh mesh;
  mesh.vertices = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}, {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
  mesh.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                    {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return mesh;
}

/// the unit cube [0,1]^3, outward triangles
inline Triangle_mesh unit_cube() { return box(1.0, 1.0, 1.0); }

}  // namespace poinsot::testing
