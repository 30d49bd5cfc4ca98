#include <poinsot/geometry/error.h>
#include <poinsot/geometry/mesh.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace poinsot {

Box_3 bounding_box(const Triangle_mesh& mesh) {
  Box_3 box;
  if (mesh.vertices.empty()) return box;
  box.min = box.max = mesh.vertices.front();
  for (const Vector3& p : mesh.vertices) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

Vector3 triangle_normal(const Triangle_mesh& mesh, std::size_t i) {
  const auto [a, b, c] = mesh.corners(i);
  return (b - a).cross(c - a);
}

Mesh_properties mesh_properties(const Triangle_mesh& mesh) {
  Mesh_properties properties;
  properties.box = bounding_box(mesh);
  const Vector3 reference = 0.5 * (properties.box.min + properties.box.max);
  double volume6 = 0.0;
  Vector3 volume_moment = Vector3::Zero();
  double area2 = 0.0;
  Vector3 area_moment = Vector3::Zero();
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    auto [a, b, c] = mesh.corners(i);
    a -= reference;
    b -= reference;
    c -= reference;
    const double det = a.dot(b.cross(c));  // six times the signed tetrahedron volume
    volume6 += det;
    volume_moment += det * (a + b + c);     // tetrahedron centroid (a + b + c + 0) / 4
    const double twice_area = (b - a).cross(c - a).norm();
    area2 += twice_area;
    area_moment += twice_area * (a + b + c);
  }
  properties.area = 0.5 * area2;
  properties.signed_volume = volume6 / 6.0;
  properties.volume_centroid = volume6 != 0.0 ? Vector3(reference + volume_moment / (4.0 * volume6)) : reference;
  properties.area_centroid = area2 > 0.0 ? Vector3(reference + area_moment / (3.0 * area2)) : reference;
  return properties;
}

double max_distance_from(const Triangle_mesh& mesh, const Vector3& point) {
  double largest = 0.0;
  for (const Vector3& p : mesh.vertices) largest = std::max(largest, (p - point).squaredNorm());
  return std::sqrt(largest);
}

Triangle_mesh subdivide_midpoint(const Triangle_mesh& mesh) {
  Triangle_mesh result;
  result.vertices = mesh.vertices;
  result.vertices.reserve(mesh.vertices.size() + 3 * mesh.triangles.size() / 2 + 16);
  result.triangles.reserve(4 * mesh.triangles.size());
  std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
  midpoints.reserve(3 * mesh.triangles.size() / 2 + 16);
  auto midpoint = [&](std::uint32_t i, std::uint32_t j) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(i, j)) << 32) | std::max(i, j);
    auto [it, inserted] = midpoints.try_emplace(key, static_cast<std::uint32_t>(result.vertices.size()));
    if (inserted) result.vertices.push_back(0.5 * (mesh.vertices[i] + mesh.vertices[j]));
    return it->second;
  };
  for (const Mesh_triangle& t : mesh.triangles) {
    const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    result.triangles.push_back({t[0], ab, ca});
    result.triangles.push_back({ab, t[1], bc});
    result.triangles.push_back({ca, bc, t[2]});
    result.triangles.push_back({ab, bc, ca});
  }
  return result;
}

Surface_sampler::Surface_sampler(const Triangle_mesh& mesh) : m_mesh(&mesh) {
  m_cumulative_area.reserve(mesh.size());
  double total = 0.0;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    total += 0.5 * triangle_normal(mesh, i).norm();
    m_cumulative_area.push_back(total);
  }
  if (!(total > 0.0) || !std::isfinite(total)) throw Error("mesh has no triangle of positive area to sample");
}

Surface_point Surface_sampler::sample(double r_triangle, double r_u, double r_v) const {
  const double target = r_triangle * m_cumulative_area.back();
  auto it = std::upper_bound(m_cumulative_area.begin(), m_cumulative_area.end(), target);
  if (it == m_cumulative_area.end()) --it;
  // upper_bound never lands on a zero-area triangle: its cumulative value equals its predecessor's
  std::size_t index = static_cast<std::size_t>(it - m_cumulative_area.begin());
  Surface_point point;
  point.triangle = static_cast<std::uint32_t>(index);
  // uniform point in a triangle: fold the unit square onto the triangle
  double u = r_u, v = r_v;
  if (u + v > 1.0) {
    u = 1.0 - u;
    v = 1.0 - v;
  }
  point.u = u;
  point.v = v;
  return point;
}

Vector3 Surface_sampler::position(const Surface_point& point) const {
  const auto [a, b, c] = m_mesh->corners(point.triangle);
  return (1.0 - point.u - point.v) * a + point.u * b + point.v * c;
}

}  // namespace poinsot
