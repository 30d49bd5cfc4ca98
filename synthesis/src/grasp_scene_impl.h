#pragma once
/// \file grasp_scene_impl.h
/// Private: what a `Grasp_scene` holds. One committed Embree `Ray_scene` with the object
/// (geometry 0) and the obstacles (geometry 1, 2, ...), one FCL BVH per mesh, which meshes are
/// closed, and the feature points (sharp vertices and points along sharp edges) with a uniform
/// grid over them for box queries.

#include <poinsot/geometry/ray_scene.h>
#include <poinsot/synthesis/hand_closing.h>

#include "hand_fcl.h"

#include <array>
#include <cstdint>
#include <vector>

namespace poinsot::detail {

/// A uniform grid over points, for the points inside an axis-aligned box.
class Point_grid {
 public:
  void build(const std::vector<Vector3>& points, double cell_size);
  /// calls `visit(i)` for every point index `i` inside `box` (ascending cell order, deterministic).
  template <typename Visit>
  void for_each_in_box(const Box_3& box, const std::vector<Vector3>& points, Visit&& visit) const {
    if (m_start.empty()) return;
    std::array<int, 3> low, high;
    for (int k = 0; k < 3; ++k) {
      low[k] = std::max(0, cell_coordinate(box.min[k], k));
      high[k] = std::min(m_dims[k] - 1, cell_coordinate(box.max[k], k));
      if (low[k] > high[k]) return;
    }
    for (int x = low[0]; x <= high[0]; ++x)
      for (int y = low[1]; y <= high[1]; ++y)
        for (int z = low[2]; z <= high[2]; ++z) {
          const std::size_t cell = (static_cast<std::size_t>(x) * m_dims[1] + y) * m_dims[2] + z;
          for (std::uint32_t i = m_start[cell]; i < m_start[cell + 1]; ++i) {
            const Vector3& p = points[m_order[i]];
            if ((p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all()) visit(m_order[i]);
          }
        }
  }

 private:
  int cell_coordinate(double x, int axis) const {
    const double c = std::floor((x - m_origin[axis]) / m_cell);
    if (c < -1.0) return -1;
    if (c > m_dims[axis]) return m_dims[axis];
    return static_cast<int>(c);
  }
  Vector3 m_origin = Vector3::Zero();
  double m_cell = 1.0;
  std::array<int, 3> m_dims{0, 0, 0};
  std::vector<std::uint32_t> m_start;  // per cell, into m_order (size cells + 1)
  std::vector<std::uint32_t> m_order;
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

  const Triangle_mesh& mesh(std::uint32_t geometry) const { return geometry == 0 ? object : obstacles[geometry - 1]; }
  std::uint32_t mesh_count() const { return static_cast<std::uint32_t>(1 + obstacles.size()); }
  /// returns whether `point` lies inside the closed mesh `geometry` (parity of the crossings of a
  /// ray in a fixed generic direction); false for an open mesh. Counts one ray in `rays_cast`.
  bool inside(std::uint32_t geometry, const Vector3& point, std::uint64_t& rays_cast) const;
};

}  // namespace poinsot
