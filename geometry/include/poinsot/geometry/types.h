#pragma once
/// \file types.h
/// Vector types shared by every poinsot library. Coordinates are doubles; exact decisions
/// are made on these doubles with exact predicates inside the libraries (SPEC 1).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace poinsot {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
/// Planar wrenches (fx, fy, tz) as columns.
using Wrenches_2 = Eigen::Matrix<double, 3, Eigen::Dynamic>;
/// Spatial wrenches (fx, fy, fz, tx, ty, tz) as columns.
using Wrenches_3 = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// returns the vector rotated by +90 degrees, (-y, x). Exact (a sign change and a swap).
inline Vector2 perp(const Vector2& v) { return {-v.y(), v.x()}; }

/// returns the z-component of the planar cross product a x b.
inline double cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace poinsot
