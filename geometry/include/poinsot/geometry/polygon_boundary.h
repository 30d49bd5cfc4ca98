#pragma once
/// \file polygon_boundary.h
/// A polygon's boundary with the thesis's piecewise-linear arc-length parameterisation
/// (SPEC 4, thesis section 3.5 example 2): `sp_j` is the cumulative perimeter fraction at
/// vertex `j`, and `s in [sp_k, sp_k+1)` lies on edge `k` with that edge's inward normal.

#include <poinsot/geometry/planar_boundary.h>
#include <poinsot/geometry/polygon.h>

namespace poinsot {

/// The boundary of a simple polygon (stored counter-clockwise, see `Polygon_2`); every
/// vertex is a corner. `s = 0` is the first vertex of the polygon as stored: the input's
/// first vertex for a counter-clockwise input, its last one for a clockwise input (which
/// `Polygon_2` reverses).
class Polygon_boundary final : public Planar_boundary {
 public:
  /// builds the parameterisation. Throws `Error` for a bad corner margin.
  explicit Polygon_boundary(Polygon_2 polygon, const Boundary_options& options = {});

  const Polygon_2& polygon() const { return m_polygon; }
  /// returns `sp_j`, j = 0..N (sp_0 = 0, sp_N = 1).
  const std::vector<double>& vertex_fractions() const { return m_fractions; }

  std::vector<Vector2> outline() const override { return m_polygon.vertices(); }
  std::string description() const override;

 protected:
  Boundary_point evaluate(double s) const override;

 private:
  /// returns the index of the edge whose interval `[sp_k, sp_k+1)` contains `s` (mod 1).
  std::size_t edge_at(double s) const;

  Polygon_2 m_polygon;
  std::vector<double> m_fractions;
  std::vector<Vector2> m_normals;
};

}  // namespace poinsot
