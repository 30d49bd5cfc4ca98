#pragma once
/// \file test_meshes.h
/// Small closed meshes shared by the mesh, mesh repair, ray scene, mesh io and hand tests.

#include <poinsot/geometry/mesh.h>

#include <cmath>
#include <cstdint>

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

/// the mesh moved by `offset`
inline Triangle_mesh translated(Triangle_mesh mesh, const Vector3& offset) {
  for (Vector3& v : mesh.vertices) v += offset;
  return mesh;
}

/// the axis-aligned box [min, max], outward triangles
inline Triangle_mesh box_between(const Vector3& min, const Vector3& max) {
  const Vector3 size = max - min;
  return translated(box(size.x(), size.y(), size.z()), min);
}

/// a closed prism approximating the cylinder of axis z, `radius`, `z` in [0, height]: `segments`
/// side faces (each two triangles) whose vertices sit at angles `(k + 1/2) 2 pi / segments`, so
/// that a face is centred on each of the +x, +y, -x, -y directions when `segments` is a multiple
/// of 4; outward triangles, fans on the caps around a centre vertex
inline Triangle_mesh cylinder(double radius, double height, int segments) {
  Triangle_mesh mesh;
  for (double z : {0.0, height})
    for (int k = 0; k < segments; ++k) {
      const double angle = (k + 0.5) * 2.0 * M_PI / segments;
      mesh.vertices.emplace_back(radius * std::cos(angle), radius * std::sin(angle), z);
    }
  const auto n = static_cast<std::uint32_t>(segments);
  mesh.vertices.emplace_back(0.0, 0.0, 0.0);
  mesh.vertices.emplace_back(0.0, 0.0, height);
  const std::uint32_t bottom = 2 * n, top = 2 * n + 1;
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t next = (k + 1) % n;
    mesh.triangles.push_back({k, next, n + next});
    mesh.triangles.push_back({k, n + next, n + k});
    mesh.triangles.push_back({bottom, next, k});
    mesh.triangles.push_back({top, n + k, n + next});
  }
  return mesh;
}

}  // namespace poinsot::testing
