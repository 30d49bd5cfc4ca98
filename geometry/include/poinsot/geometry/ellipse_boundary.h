#pragma once
/// \file ellipse_boundary.h
/// An ellipse (or circle) `c = centre + (rx cos th, ry sin th)` with inward normal
/// `-(ry cos th, rx sin th) / |.|` normalised per point (SPEC 4; the thesis's constant
/// normaliser is a typo).

#include <poinsot/geometry/planar_boundary.h>

namespace poinsot {

/// An axis-aligned ellipse, parameterised by arc length: `s` is the perimeter fraction
/// from the point at `th = 0`, counter-clockwise; `th(s)` inverts a tabulated arc length
/// (Simpson's rule on 1024 intervals, then Newton steps), so `s` is uniform along the curve
/// to about 1e-12 relative. A smooth curve: no corners.
class Ellipse_boundary final : public Planar_boundary {
 public:
  /// builds the ellipse. Throws `Error` unless `rx`, `ry` are finite and positive and the
  /// centre is finite.
  Ellipse_boundary(double rx, double ry, const Vector2& centre = Vector2::Zero(),
                   const Boundary_options& options = {});

  double rx() const { return m_rx; }
  double ry() const { return m_ry; }
  /// returns the curve parameter `th` (radians, in [0, 2 pi)) of the point at `s`.
  double angle_at(double s) const;

  /// a circle's normals all pass through its centre.
  std::optional<Vector2> normals_meet_at() const override;
  std::vector<Vector2> outline() const override;
  std::string description() const override;

 protected:
  Boundary_point evaluate(double s) const override;

 private:
  double speed(double angle) const;
  double m_rx, m_ry;
  Vector2 m_centre;
  std::vector<double> m_cumulative;  ///< arc length at th = 2 pi k / intervals
};

}  // namespace poinsot
