#include <poinsot/geometry/error.h>
#include <poinsot/geometry/primitive_mesh.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <utility>
#include <vector>

namespace poinsot {
namespace {

/// A surface of revolution about `x`: rings of (x, radius) from one pole to the other, each
/// ring `segments` vertices; a ring of radius 0 is a single pole vertex.
Triangle_mesh revolve_x(const std::vector<std::pair<double, double>>& profile, int segments) {
  if (segments < 3) throw Error("primitive mesh: at least 3 segments needed");
  Triangle_mesh mesh;
  std::vector<std::vector<std::uint32_t>> rings;
  for (const auto& [x, r] : profile) {
    std::vector<std::uint32_t> ring;
    if (r == 0.0) {
      ring.assign(static_cast<std::size_t>(segments), static_cast<std::uint32_t>(mesh.vertices.size()));
      mesh.vertices.push_back({x, 0.0, 0.0});
    } else {
      for (int j = 0; j < segments; ++j) {
        const double angle = 2.0 * std::numbers::pi * j / segments;
        ring.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
        mesh.vertices.push_back({x, r * std::cos(angle), r * std::sin(angle)});
      }
    }
    rings.push_back(std::move(ring));
  }
  // profile goes from -x to +x; outward faces have (b - a) x (c - a) pointing away from the axis
  for (std::size_t k = 0; k + 1 < rings.size(); ++k)
    for (int j = 0; j < segments; ++j) {
      const int next = (j + 1) % segments;
      const std::uint32_t a = rings[k][j], b = rings[k][next], c = rings[k + 1][j], d = rings[k + 1][next];
      if (a != b) mesh.triangles.push_back({a, b, c});
      if (c != d) mesh.triangles.push_back({b, d, c});
    }
  return mesh;
}

}  // namespace

Triangle_mesh box_mesh(const Vector3& h) {
  Triangle_mesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.push_back({(i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()});
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

Triangle_mesh cylinder_mesh(double radius, double half_length, int segments) {
  return revolve_x({{-half_length, 0.0}, {-half_length, radius}, {half_length, radius}, {half_length, 0.0}}, segments);
}

Triangle_mesh capsule_mesh(double radius, double half_length, int segments) {
  const int quarter = std::max(2, segments / 4);
  std::vector<std::pair<double, double>> profile;
  for (int k = 0; k <= quarter; ++k) {  // -x hemisphere, pole to equator
    const double angle = std::numbers::pi / 2 * k / quarter;
    profile.emplace_back(-half_length - radius * std::cos(angle), radius * std::sin(angle));
  }
  for (int k = quarter; k >= 0; --k) {
    const double angle = std::numbers::pi / 2 * k / quarter;
    profile.emplace_back(half_length + radius * std::cos(angle), radius * std::sin(angle));
  }
  profile.front().second = 0.0;
  profile.back().second = 0.0;
  return revolve_x(profile, segments);
}

Triangle_mesh cone_mesh(double radius, double height, int segments) {
  Triangle_mesh mesh = revolve_x({{0.0, 0.0}, {0.0, radius}, {height, 0.0}}, segments);
  // x -> z: (x, y, z) -> (y, z, x), a rotation (keeps orientation)
  for (Vector3& v : mesh.vertices) v = Vector3(v.y(), v.z(), v.x());
  return mesh;
}

Triangle_mesh shape_mesh(const Shape_geometry& shape, int segments) {
  return std::visit(
      [segments](const auto& s) -> Triangle_mesh {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) return box_mesh(s.half_extents);
        else if constexpr (std::is_same_v<S, Capsule_shape>) return capsule_mesh(s.radius, s.half_length, segments);
        else if constexpr (std::is_same_v<S, Cylinder_shape>) return cylinder_mesh(s.radius, s.half_length, segments);
        else if constexpr (std::is_same_v<S, Sphere_shape>) return icosphere(2, s.radius);
        else return s.mesh ? *s.mesh : Triangle_mesh{};
      },
      shape);
}

Triangle_mesh transformed(Triangle_mesh mesh, const Transform3& transform) {
  for (Vector3& v : mesh.vertices) v = transform * v;
  return mesh;
}

void append_mesh(Triangle_mesh& to, const Triangle_mesh& from) {
  const auto base = static_cast<std::uint32_t>(to.vertices.size());
  to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
  for (const Mesh_triangle& t : from.triangles) to.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

}  // namespace poinsot
