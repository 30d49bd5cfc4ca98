#pragma once
/// \file grasp_scene_impl.h
/// Private: what a `Grasp_scene` holds. One committed Embree `Ray_scene` with the object
/// (geometry 0) and the obstacles (geometry 1, 2, ...), one FCL BVH per mesh, which meshes are
/// closed, and the feature points (sharp vertices and points along sharp edges) with a uniform
/// grid over them for box queries.

#include <poinsot/geometry/ray_scene.h>
#include <poinsot/synthesis/hand_closing.h>

#include "hand_fcl.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace poinsot::detail {

/// A sharp edge of a scene mesh (its end points are feature points too).
struct Feature_edge {
  Vector3 a = Vector3::Zero();
  Vector3 b = Vector3::Zero();
  std::uint32_t geometry = 0;
};

/// The frame of a uniform grid over a box: its lowest corner, cubic cells of one size (at
/// most about 64 per side), the cells per axis, and the cells a query box meets. Shared by
/// the point and segment grids.
struct Grid_frame {
  Vector3 origin = Vector3::Zero();
  double cell = 1.0;
  std::array<int, 3> dims{0, 0, 0};

  /// fits the frame to the box [low, high] with cells of at least `cell_size`.
  void fit(const Vector3& low, const Vector3& high, double cell_size) {
    origin = low;
    cell = std::max(cell_size, (high - low).maxCoeff() / 64.0);
    if (!(cell > 0.0)) cell = 1.0;
    for (int k = 0; k < 3; ++k) dims[k] = 1 + static_cast<int>(std::floor((high[k] - low[k]) / cell));
  }
  [[nodiscard]] std::size_t cell_count() const { return static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]; }
  [[nodiscard]] std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(x) * dims[1] + y) * dims[2] + z;
  }
  /// the cell coordinate of `x` along `axis`, -1 below the grid and `dims[axis]` above it.
  [[nodiscard]] int coordinate(double x, int axis) const {
    const double c = std::floor((x - origin[axis]) / cell);
    if (c < -1.0) return -1;
    if (c > dims[axis]) return dims[axis];
    return static_cast<int>(c);
  }
  [[nodiscard]] int clamped(double x, int axis) const { return std::clamp(coordinate(x, axis), 0, dims[axis] - 1); }
  /// sets the cell ranges `low..high` (inclusive) that `box` meets; false when it meets none.
  bool cell_range(const Box_3& box, std::array<int, 3>& low, std::array<int, 3>& high) const {
    for (int k = 0; k < 3; ++k) {
      low[k] = std::max(0, coordinate(box.min[k], k));
      high[k] = std::min(dims[k] - 1, coordinate(box.max[k], k));
      if (low[k] > high[k]) return false;
    }
    return true;
  }
};

/// A uniform grid over points, for the points inside an axis-aligned box, and its non-empty
/// cells (each within `cell_radius()` of its centre) for a broad phase over groups of points:
/// a cell's points split by the octant of the cell they lie in, each octant's points bounded
/// by a ball (a second level of the broad phase).
class Point_grid {
 public:
  void build(const std::vector<Vector3>& points, double cell_size);

  /// The points of one octant of a cell: `grouped()[begin, end)`, all within `radius` of `centre`.
  struct Group {
    Vector3 centre = Vector3::Zero();
    double radius = 0.0;
    std::uint32_t begin = 0, end = 0;
  };
  /// A non-empty cell: its centre, its points `order()[begin, end)` (the same points are
  /// `grouped()[begin, end)`, octant by octant), and its groups `groups()[group_begin, group_end)`.
  struct Cell {
    Vector3 centre = Vector3::Zero();
    std::uint32_t begin = 0, end = 0;
    std::uint32_t group_begin = 0, group_end = 0;
  };
  const std::vector<Cell>& cells() const { return m_cells; }
  const std::vector<std::uint32_t>& order() const { return m_order; }
  /// the point indices cell by cell as in `order()`, within each cell ordered by group
  const std::vector<std::uint32_t>& grouped() const { return m_grouped; }
  const std::vector<Group>& groups() const { return m_groups; }
  /// every point of a cell lies within this distance of its centre
  double cell_radius() const { return 0.8660254037844386 * m_frame.cell; }
  /// calls `visit(c)` for every non-empty cell `c` (index into `cells()`) meeting `box`.
  template <typename Visit>
  void for_each_cell_in_box(const Box_3& box, Visit&& visit) const {
    std::array<int, 3> low, high;
    if (m_start.empty() || !m_frame.cell_range(box, low, high)) return;
    for (int x = low[0]; x <= high[0]; ++x)
      for (int y = low[1]; y <= high[1]; ++y)
        for (int z = low[2]; z <= high[2]; ++z) {
          const std::int32_t c = m_cell_index[m_frame.index(x, y, z)];
          if (c >= 0) visit(static_cast<std::uint32_t>(c));
        }
  }
  /// calls `visit(i)` for every point index `i` inside `box` (ascending cell order, deterministic).
  template <typename Visit>
  void for_each_in_box(const Box_3& box, const std::vector<Vector3>& points, Visit&& visit) const {
    std::array<int, 3> low, high;
    if (m_start.empty() || !m_frame.cell_range(box, low, high)) return;
    for (int x = low[0]; x <= high[0]; ++x)
      for (int y = low[1]; y <= high[1]; ++y)
        for (int z = low[2]; z <= high[2]; ++z) {
          const std::size_t cell = m_frame.index(x, y, z);
          for (std::uint32_t i = m_start[cell]; i < m_start[cell + 1]; ++i) {
            const Vector3& p = points[m_order[i]];
            if ((p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all()) visit(m_order[i]);
          }
        }
  }

 private:
  Grid_frame m_frame;
  std::vector<std::uint32_t> m_start;  // per cell, into m_order (size cells + 1)
  std::vector<std::uint32_t> m_order;
  std::vector<std::uint32_t> m_grouped;
  std::vector<Group> m_groups;
  std::vector<Cell> m_cells;             // the non-empty cells
  std::vector<std::int32_t> m_cell_index;  // per grid cell: its index in m_cells, or -1
};

/// A uniform grid over segments (each listed in every cell its bounding box meets), for the
/// segments whose bounding box meets a query box.
class Segment_grid {
 public:
  void build(const std::vector<Feature_edge>& edges, double cell_size);
  /// calls `visit(i)` once for every edge index `i` whose bounding box meets `box`.
  template <typename Visit>
  void for_each_in_box(const Box_3& box, const std::vector<Feature_edge>& edges, Visit&& visit) const {
    std::array<int, 3> low, high;
    if (m_start.empty() || !m_frame.cell_range(box, low, high)) return;
    for (int x = low[0]; x <= high[0]; ++x)
      for (int y = low[1]; y <= high[1]; ++y)
        for (int z = low[2]; z <= high[2]; ++z) {
          const std::size_t cell = m_frame.index(x, y, z);
          for (std::uint32_t i = m_start[cell]; i < m_start[cell + 1]; ++i) {
            const Feature_edge& e = edges[m_items[i]];
            const Vector3 a = e.a.cwiseMin(e.b), b = e.a.cwiseMax(e.b);
            if ((a.array() > box.max.array()).any() || (b.array() < box.min.array()).any()) continue;
            // visit an edge from the first cell of the query that holds it
            const std::array<int, 3> first{std::max(low[0], m_frame.clamped(a[0], 0)),
                                           std::max(low[1], m_frame.clamped(a[1], 1)),
                                           std::max(low[2], m_frame.clamped(a[2], 2))};
            if (first[0] == x && first[1] == y && first[2] == z) visit(m_items[i]);
          }
        }
  }

 private:
  Grid_frame m_frame;
  std::vector<std::uint32_t> m_start;
  std::vector<std::uint32_t> m_items;
};

}  // namespace poinsot::detail

namespace poinsot {

struct Grasp_scene::Impl {
  Triangle_mesh object;
  std::vector<Triangle_mesh> obstacles;
  std::optional<double> table_z;
  Ray_scene rays;                            ///< geometry 0: the object; 1 + i: obstacle i
  std::vector<detail::Fcl_mesh> fcl_meshes;  ///< by geometry id
  std::vector<bool> closed;                  ///< by geometry id
  std::vector<Box_3> boxes;                  ///< bounding box by geometry id
  Box_3 bounds;                              ///< of every mesh
  std::vector<Vector3> feature_points;
  std::vector<std::uint32_t> feature_geometry;
  detail::Point_grid feature_grid;
  std::vector<detail::Feature_edge> feature_edges;  ///< the sharp edges (for exact edge-edge contacts of translating boxes)
  detail::Segment_grid edge_grid;

  const Triangle_mesh& mesh(std::uint32_t geometry) const { return geometry == 0 ? object : obstacles[geometry - 1]; }
  std::uint32_t mesh_count() const { return static_cast<std::uint32_t>(1 + obstacles.size()); }
  /// returns whether `point` lies inside the closed mesh `geometry` (parity of the crossings of a
  /// ray in a fixed generic direction); false for an open mesh. Counts one ray in `rays_cast`.
  bool inside(std::uint32_t geometry, const Vector3& point, std::uint64_t& rays_cast) const;
};

}  // namespace poinsot
