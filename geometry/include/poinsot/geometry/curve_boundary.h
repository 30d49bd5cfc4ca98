#pragma once
/// \file curve_boundary.h
/// A general closed planar curve made of line segments and circular arcs (what DXF and SVG
/// outlines contain), or a dense polyline sampling a smooth curve, with the `s in [0, 1)`
/// arc-length interface of `Planar_boundary`.

#include <poinsot/geometry/planar_boundary.h>

#include <vector>

namespace poinsot {

/// One piece of a closed curve: a straight segment or a circular arc.
struct Curve_piece {
  enum class Kind { segment, arc };
  Kind kind = Kind::segment;
  Vector2 start = Vector2::Zero();  ///< segment: first end point
  Vector2 end = Vector2::Zero();    ///< segment: second end point
  Vector2 centre = Vector2::Zero(); ///< arc: centre
  double radius = 0.0;              ///< arc: radius (> 0)
  double start_angle = 0.0;         ///< arc: polar angle of its start about the centre, radians
  double sweep = 0.0;               ///< arc: signed swept angle, radians (> 0 counter-clockwise)

  /// returns a segment from `a` to `b`.
  static Curve_piece segment(const Vector2& a, const Vector2& b);
  /// returns an arc about `centre` of `radius`, from polar angle `start_angle` sweeping `sweep`.
  static Curve_piece arc(const Vector2& centre, double radius, double start_angle, double sweep);

  /// returns the point at the start (`t = 0`) and the end (`t = 1`).
  Vector2 first_point() const;
  Vector2 last_point() const;
  /// returns the point at fraction `t in [0, 1]` of the piece's length.
  Vector2 point_at(double t) const;
  /// returns the unit tangent (direction of travel) at fraction `t`.
  Vector2 tangent_at(double t) const;
  /// returns the length.
  double length() const;
  /// returns the same piece travelled the other way.
  Curve_piece reversed() const;
};

/// A closed curve of pieces, stored counter-clockwise (a clockwise input is reversed, the
/// start point kept). Junctions whose tangent turns by more than `corner_angle` are corners.
class Curve_boundary final : public Planar_boundary {
 public:
  /// builds the curve. Throws `Error` naming the piece when a piece is degenerate (zero
  /// length, non-positive radius, non-finite value), when piece `i` does not end where
  /// piece `i+1` starts (within 1e-6 of the curve's size, the precision of CAD files; the last must end at the first's
  /// start: the outline is closed), or when the curve touches or crosses itself (checked
  /// exactly on a fine flattening: arcs at most 2 degrees per chord).
  explicit Curve_boundary(std::vector<Curve_piece> pieces, const Boundary_options& options = {});

  const std::vector<Curve_piece>& pieces() const { return m_pieces; }
  bool was_reversed() const { return m_was_reversed; }

  /// a curve made only of arcs of one circle has all its normals through that centre.
  std::optional<Vector2> normals_meet_at() const override;
  std::vector<Vector2> outline() const override { return m_flattened; }
  std::string description() const override;

 protected:
  Boundary_point evaluate(double s) const override;

 private:
  std::vector<Curve_piece> m_pieces;
  std::vector<double> m_fractions;  ///< cumulative perimeter fraction at each piece start, and 1
  std::vector<Vector2> m_flattened;
  bool m_was_reversed = false;
};

}  // namespace poinsot
