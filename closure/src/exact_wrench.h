#pragma once
/// \file exact_wrench.h (private)
/// The one place that forms a primitive wrench's torque from its defining doubles in a number
/// type of the caller's choice: intervals (an enclosure), rationals or Gmpzf (exact).

#include <poinsot/geometry/wrench.h>

#include <array>

namespace poinsot::detail {

/// returns the torque `(point - reference) x d + pitch d` of the wrench, with `d` its exact
/// `direction` (SPEC 9), evaluated in `Number`: exact for exact number types.
template <class Number>
std::array<Number, 3> exact_torque(const Primitive_wrench_3& w, const Vector3& reference) {
  const Number e0 = Number(w.point.x()) - Number(reference.x());
  const Number e1 = Number(w.point.y()) - Number(reference.y());
  const Number e2 = Number(w.point.z()) - Number(reference.z());
  const Number d0(w.direction.x()), d1(w.direction.y()), d2(w.direction.z());
  std::array<Number, 3> t{e1 * d2 - e2 * d1, e2 * d0 - e0 * d2, e0 * d1 - e1 * d0};
  if (w.pitch != 0.0) {
    const Number pitch(w.pitch);
    t[0] = t[0] + pitch * d0;
    t[1] = t[1] + pitch * d1;
    t[2] = t[2] + pitch * d2;
  }
  return t;
}

}  // namespace poinsot::detail
