// Grasp_scene: the object, the obstacles and the table, committed once (hand_closing.h).

#include "grasp_scene_impl.h"

#include <poinsot/geometry/error.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace poinsot {
namespace detail {

void Point_grid::build(const std::vector<Vector3>& points, double cell_size) {
  m_start.clear();
  m_order.clear();
  m_grouped.clear();
  m_groups.clear();
  m_cells.clear();
  if (points.empty()) return;
  Vector3 low = points[0], high = points[0];
  for (const Vector3& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  m_frame.fit(low, high, cell_size);
  const std::size_t cells = m_frame.cell_count();
  std::vector<std::size_t> cell_of(points.size());
  m_start.assign(cells + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vector3& p = points[i];
    cell_of[i] = m_frame.index(m_frame.clamped(p[0], 0), m_frame.clamped(p[1], 1), m_frame.clamped(p[2], 2));
    ++m_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) m_start[c + 1] += m_start[c];
  m_order.resize(points.size());
  std::vector<std::uint32_t> fill(m_start.begin(), m_start.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) m_order[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  m_cells.clear();
  m_cell_index.assign(cells, -1);
  for (int x = 0; x < m_frame.dims[0]; ++x)
    for (int y = 0; y < m_frame.dims[1]; ++y)
      for (int z = 0; z < m_frame.dims[2]; ++z) {
        const std::size_t c = m_frame.index(x, y, z);
        if (m_start[c] == m_start[c + 1]) continue;
        m_cell_index[c] = static_cast<std::int32_t>(m_cells.size());
        const Vector3 centre = m_frame.origin + m_frame.cell * Vector3(x + 0.5, y + 0.5, z + 0.5);
        Cell cell{centre, m_start[c], m_start[c + 1], static_cast<std::uint32_t>(m_groups.size()), 0};
        // the cell's points by octant (a stable order: deterministic), one group per non-empty octant
        auto octant = [&](std::uint32_t i) {
          const Vector3& p = points[i];
          return (p.x() >= centre.x() ? 4 : 0) + (p.y() >= centre.y() ? 2 : 0) + (p.z() >= centre.z() ? 1 : 0);
        };
        std::vector<std::uint32_t> members(m_order.begin() + cell.begin, m_order.begin() + cell.end);
        std::stable_sort(members.begin(), members.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return octant(a) < octant(b); });
        for (std::size_t k = 0; k < members.size();) {
          std::size_t end = k;
          Vector3 low = points[members[k]], high = low;
          while (end < members.size() && octant(members[end]) == octant(members[k])) {
            low = low.cwiseMin(points[members[end]]);
            high = high.cwiseMax(points[members[end]]);
            ++end;
          }
          Group group{0.5 * (low + high), 0.0, static_cast<std::uint32_t>(cell.begin + k),
                      static_cast<std::uint32_t>(cell.begin + end)};
          for (std::size_t q = k; q < end; ++q)
            group.radius = std::max(group.radius, (points[members[q]] - group.centre).norm());
          m_groups.push_back(group);
          k = end;
        }
        m_grouped.insert(m_grouped.end(), members.begin(), members.end());
        cell.group_end = static_cast<std::uint32_t>(m_groups.size());
        m_cells.push_back(cell);
      }
}

void Segment_grid::build(const std::vector<Feature_edge>& edges, double cell_size) {
  m_start.clear();
  m_items.clear();
  if (edges.empty()) return;
  Vector3 low = edges[0].a, high = edges[0].a;
  for (const Feature_edge& e : edges) {
    low = low.cwiseMin(e.a).cwiseMin(e.b);
    high = high.cwiseMax(e.a).cwiseMax(e.b);
  }
  m_frame.fit(low, high, cell_size);
  const std::size_t cells = m_frame.cell_count();
  std::vector<std::vector<std::uint32_t>> lists(cells);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Vector3 a = edges[i].a.cwiseMin(edges[i].b), b = edges[i].a.cwiseMax(edges[i].b);
    for (int x = m_frame.clamped(a[0], 0); x <= m_frame.clamped(b[0], 0); ++x)
      for (int y = m_frame.clamped(a[1], 1); y <= m_frame.clamped(b[1], 1); ++y)
        for (int z = m_frame.clamped(a[2], 2); z <= m_frame.clamped(b[2], 2); ++z)
          lists[m_frame.index(x, y, z)].push_back(static_cast<std::uint32_t>(i));
  }
  m_start.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) {
    m_start[c + 1] = m_start[c] + static_cast<std::uint32_t>(lists[c].size());
    m_items.insert(m_items.end(), lists[c].begin(), lists[c].end());
  }
}

namespace {

void check_mesh(const Triangle_mesh& mesh, const std::string& name) {
  if (mesh.triangles.empty()) throw Error(name + ": mesh has no triangle");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite()) throw Error(name + ": vertex " + std::to_string(i) + " is not finite");
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (std::uint32_t v : mesh.triangles[i])
      if (v >= mesh.vertices.size())
        throw Error(name + ": triangle " + std::to_string(i) + " has vertex index " + std::to_string(v) + " out of range");
}

/// returns how far a crease of `angle` (rad) between edges `length` long can stand out between
/// samples `spacing` apart: `spacing angle / 4` for one crease in a sample cell, and the sag
/// `spacing^2 angle / (8 length)` of the smooth surface a finer tessellation approximates.
double crease_height(double angle, double length, double spacing) {
  return 0.25 * spacing * angle * std::max(1.0, spacing / (2.0 * std::max(length, 1e-12)));
}

/// Sharp vertices and points every `spacing` along sharp edges (those whose `crease_height`
/// exceeds `height`), and the boundary's; returns whether the mesh is closed.
bool add_features(const Triangle_mesh& mesh, std::uint32_t geometry, double height, double spacing,
                  std::vector<Vector3>& points, std::vector<std::uint32_t>& owner, std::vector<Feature_edge>& sharp_edges) {
  std::vector<Vector3> unit(mesh.size(), Vector3::Zero());
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    const Vector3 n = triangle_normal(mesh, t);
    if (n.norm() > 0.0) unit[t] = n.normalized();
  }
  // edges with their faces, in a deterministic order
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edges;
  for (std::size_t t = 0; t < mesh.size(); ++t)
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh.triangles[t][e], b = mesh.triangles[t][(e + 1) % 3];
      if (a == b) continue;
      edges[{std::min(a, b), std::max(a, b)}].push_back(static_cast<std::uint32_t>(t));
    }
  bool closed = true;
  std::vector<bool> sharp_vertex(mesh.vertices.size(), false);
  std::vector<bool> used(mesh.vertices.size(), false);
  std::vector<double> edge_length(mesh.vertices.size(), 0.0);  // longest incident edge
  for (const auto& [edge, faces] : edges) {
    const double length = (mesh.vertices[edge.first] - mesh.vertices[edge.second]).norm();
    edge_length[edge.first] = std::max(edge_length[edge.first], length);
    edge_length[edge.second] = std::max(edge_length[edge.second], length);
  }
  for (const auto& [edge, faces] : edges) {
    used[edge.first] = used[edge.second] = true;
    const double length = (mesh.vertices[edge.first] - mesh.vertices[edge.second]).norm();
    bool sharp = faces.size() != 2;
    if (faces.size() != 2) closed = false;
    for (std::size_t i = 0; i < faces.size() && !sharp; ++i)
      for (std::size_t j = i + 1; j < faces.size() && !sharp; ++j) {
        const double angle = std::acos(std::clamp(unit[faces[i]].dot(unit[faces[j]]), -1.0, 1.0));
        sharp = crease_height(angle, length, spacing) > height;
      }
    if (!sharp) continue;
    sharp_vertex[edge.first] = sharp_vertex[edge.second] = true;
    const Vector3& a = mesh.vertices[edge.first];
    const Vector3& b = mesh.vertices[edge.second];
    sharp_edges.push_back({a, b, geometry});
    const int k = static_cast<int>(std::ceil((b - a).norm() / spacing - 1e-9));
    for (int i = 1; i < k; ++i) {
      points.push_back(a + (static_cast<double>(i) / k) * (b - a));
      owner.push_back(geometry);
    }
  }
  // a vertex is sharp on a sharp edge, or when its incident face normals spread (twice the
  // largest angle to the first one bounds their spread) into a crease higher than `height`
  std::vector<Vector3> first(mesh.vertices.size(), Vector3::Zero());
  std::vector<double> spread(mesh.vertices.size(), 0.0);
  for (std::size_t t = 0; t < mesh.size(); ++t) {
    if (unit[t].isZero()) continue;
    for (std::uint32_t v : mesh.triangles[t]) {
      if (first[v].isZero()) first[v] = unit[t];
      else spread[v] = std::max(spread[v], std::acos(std::clamp(first[v].dot(unit[t]), -1.0, 1.0)));
    }
  }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (crease_height(spread[v], edge_length[v], spacing) > height) sharp_vertex[v] = true;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (used[v] && sharp_vertex[v]) {
      points.push_back(mesh.vertices[v]);
      owner.push_back(geometry);
    }
  return closed;
}

Box_3 merge(const Box_3& a, const Box_3& b) { return {a.min.cwiseMin(b.min), a.max.cwiseMax(b.max)}; }

}  // namespace
}  // namespace detail

bool Grasp_scene::Impl::inside(std::uint32_t geometry, const Vector3& point, std::uint64_t& rays_cast) const {
  if (!closed[geometry]) return false;
  const Box_3& box = boxes[geometry];
  if ((point.array() < box.min.array()).any() || (point.array() > box.max.array()).any()) return false;
  ++rays_cast;
  const Ray ray{point, Vector3(0.5773502691896258, 0.5773815, 0.5773190).normalized()};
  std::size_t crossings = 0;
  for (const Ray_hit& hit : rays.all_hits(ray))
    if (hit.geometry == geometry) ++crossings;
  return crossings % 2 == 1;
}

Grasp_scene::Grasp_scene(const Triangle_mesh& object, std::span<const Triangle_mesh> obstacles,
                         std::optional<double> table_z)
    : m_impl(std::make_unique<Impl>()) {
  detail::check_mesh(object, "object");
  for (std::size_t i = 0; i < obstacles.size(); ++i) detail::check_mesh(obstacles[i], "obstacle " + std::to_string(i));
  if (table_z && !std::isfinite(*table_z)) throw Error("table: z is not finite");
  Impl& s = *m_impl;
  s.object = object;
  s.obstacles.assign(obstacles.begin(), obstacles.end());
  s.table_z = table_z;
  for (std::uint32_t g = 0; g < s.mesh_count(); ++g) {
    const Triangle_mesh& mesh = s.mesh(g);
    s.rays.add_mesh(mesh);
    s.fcl_meshes.push_back(detail::make_fcl_mesh(mesh));
    s.boxes.push_back(bounding_box(mesh));
    s.bounds = g == 0 ? s.boxes[0] : detail::merge(s.bounds, s.boxes[g]);
    s.closed.push_back(
        detail::add_features(mesh, g, feature_height, feature_spacing, s.feature_points, s.feature_geometry, s.feature_edges));
  }
  s.rays.commit();
  s.feature_grid.build(s.feature_points, 4.0 * feature_spacing);
  s.edge_grid.build(s.feature_edges, 4.0 * feature_spacing);
}

Grasp_scene::~Grasp_scene() = default;
Grasp_scene::Grasp_scene(Grasp_scene&&) noexcept = default;
Grasp_scene& Grasp_scene::operator=(Grasp_scene&&) noexcept = default;

const Triangle_mesh& Grasp_scene::object() const { return m_impl->object; }
std::span<const Triangle_mesh> Grasp_scene::obstacles() const { return m_impl->obstacles; }
std::optional<double> Grasp_scene::table_z() const { return m_impl->table_z; }
std::size_t Grasp_scene::feature_point_count() const { return m_impl->feature_points.size(); }

}  // namespace poinsot
