#pragma once
/// \file planar_boundary.h
/// The boundary of a planar part as a closed curve parameterised by `s in [0, 1)`: the
/// common interface of contact synthesis (SPEC 4, thesis section 3.5). `s` is the fraction
/// of the perimeter measured counter-clockwise from the boundary's start point (the first
/// polygon vertex, the ellipse's point on its +x axis, the first curve piece's start), so
/// that `|s_i - s_j| * perimeter` (circularly) is the arc length between two contacts.
///
/// Exactness: boundary points and normals are floating-point constructions; a closure test
/// applied to them afterwards is exact on the doubles it is given.

#include <poinsot/geometry/types.h>

#include <optional>
#include <string>
#include <vector>

namespace poinsot {

/// A point of the boundary: where a finger or locator can touch.
struct Boundary_point {
  Vector2 point = Vector2::Zero();
  Vector2 normal = Vector2::UnitY();  ///< unit inward normal (the direction the contact pushes)
  bool valid = true;  ///< false within the corner margin of a corner, unless corners are allowed
};

/// How corners (polygon vertices, tangent discontinuities of a curve) are treated.
struct Boundary_options {
  /// arc length around a corner where contacts are not valid; empty: 0.5 % of the
  /// perimeter. Must be >= 0.
  std::optional<double> corner_margin;
  /// accept contacts at and near corners (the normal there is the one of the piece whose
  /// half-open interval `[s_k, s_k+1)` contains `s`).
  bool allow_corners = false;
  /// a junction of two curve pieces whose tangent turns by more than this (radians) is a
  /// corner; smaller turns (e.g. a finely flattened curve) are smooth. Every polygon vertex
  /// is a corner whatever its angle.
  double corner_angle = 5.0 * 3.14159265358979323846 / 180.0;
};

/// A closed planar boundary, counter-clockwise, with the `s in [0, 1)` parameterisation.
/// Subclasses provide the point and normal; this class adds the corner rule.
class Planar_boundary {
 public:
  virtual ~Planar_boundary() = default;

  /// returns the point, unit inward normal and validity at `s` (any real: it is taken
  /// modulo 1). Floating point.
  Boundary_point at(double s) const;

  /// returns the perimeter length (the units of the input).
  double perimeter() const { return m_perimeter; }
  /// returns the reference point `o` of the closure tests: the area centroid (SPEC 1).
  const Vector2& centroid() const { return m_centroid; }
  /// returns the largest distance from the centroid to the boundary (`r_max`, SPEC 1).
  double r_max() const { return m_r_max; }
  /// returns the `s` of every corner, increasing (empty for a smooth curve).
  const std::vector<double>& corners() const { return m_corners; }
  /// returns the corner margin in use (arc length), and whether corners are allowed.
  double corner_margin() const { return m_corner_margin; }
  bool corners_allowed() const { return m_allow_corners; }
  /// returns the arc length from `s` to the nearest corner (infinity without corners).
  double distance_to_corner(double s) const;
  /// returns the circular distance `min(|a - b| mod 1, 1 - |a - b| mod 1)` in `s`.
  static double circular_distance(double a, double b);
  /// returns the point where every inward normal line meets, when there is one (a circle:
  /// its centre). Frictionless contacts on such a boundary can never resist a torque about
  /// that point, so no form closure exists.
  virtual std::optional<Vector2> normals_meet_at() const { return std::nullopt; }
  /// returns a closed polyline through the boundary for drawing (last point != first).
  virtual std::vector<Vector2> outline() const = 0;
  /// returns a short description ("polygon with 6 vertices", "ellipse 2 x 1").
  virtual std::string description() const = 0;

 protected:
  /// returns the point and unit inward normal at `s in [0, 1)`.
  virtual Boundary_point evaluate(double s) const = 0;
  /// sets the shared data; called once by each subclass constructor. Throws `Error` for a
  /// negative or non-finite corner margin.
  void initialise(double perimeter, const Vector2& centroid, double r_max, std::vector<double> corners,
                  const Boundary_options& options);

 private:
  double m_perimeter = 0.0;
  Vector2 m_centroid = Vector2::Zero();
  double m_r_max = 1.0;
  std::vector<double> m_corners;
  double m_corner_margin = 0.0;
  bool m_allow_corners = false;
};

}  // namespace poinsot
