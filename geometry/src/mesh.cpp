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

Triangle_mesh subdivide_uniform(const Triangle_mesh& mesh, int n) {
  if (n < 1) throw Error("subdivision factor must be at least 1");
  Triangle_mesh result;
  result.vertices = mesh.vertices;
  const std::size_t per_triangle = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  result.triangles.reserve(per_triangle * mesh.triangles.size());
  // the n - 1 interior points of each edge, stored from the smaller vertex index to the larger
  std::unordered_map<std::uint64_t, std::uint32_t> edge_first;
  edge_first.reserve(3 * mesh.triangles.size() / 2 + 16);
  auto edge_point = [&](std::uint32_t from, std::uint32_t to, int k) {  // k-th of n-1 points from `from`
    const std::uint32_t low = std::min(from, to), high = std::max(from, to);
    const std::uint64_t key = (static_cast<std::uint64_t>(low) << 32) | high;
    auto [it, inserted] = edge_first.try_emplace(key, static_cast<std::uint32_t>(result.vertices.size()));
    if (inserted)
      for (int m = 1; m < n; ++m)
        result.vertices.push_back(mesh.vertices[low] + (static_cast<double>(m) / n) * (mesh.vertices[high] - mesh.vertices[low]));
    const int along_low = from == low ? k : n - k;  // position counted from `low`
    return it->second + static_cast<std::uint32_t>(along_low - 1);
  };
  std::vector<std::uint32_t> grid(static_cast<std::size_t>(n + 1) * (n + 1));
  for (const Mesh_triangle& t : mesh.triangles) {
    const Vector3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    auto at = [&](int i, int j) -> std::uint32_t& { return grid[static_cast<std::size_t>(i) * (n + 1) + j]; };
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        if (i == 0 && j == 0) at(i, j) = t[0];
        else if (i == n) at(i, j) = t[1];
        else if (j == n) at(i, j) = t[2];
        else if (j == 0) at(i, j) = edge_point(t[0], t[1], i);
        else if (i == 0) at(i, j) = edge_point(t[0], t[2], j);
        else if (i + j == n) at(i, j) = edge_point(t[1], t[2], j);
        else {
          at(i, j) = static_cast<std::uint32_t>(result.vertices.size());
          result.vertices.push_back(a + (static_cast<double>(i) / n) * (b - a) + (static_cast<double>(j) / n) * (c - a));
        }
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        result.triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if (i + j < n - 1) result.triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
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

Triangle_mesh icosphere(int levels, double radius, const Vector3& centre) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  Triangle_mesh mesh;
  mesh.vertices = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                   {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int i = 0; i < levels; ++i) mesh = subdivide_midpoint(mesh);
  for (Vector3& p : mesh.vertices) p = centre + radius * p.normalized();
  return mesh;
}

}  // namespace poinsot
