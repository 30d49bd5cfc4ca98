#pragma once
/// \file pyramid_edges.h (private)
/// The edges of a spatial friction pyramid (SPEC 1) one at a time, for callers that keep them
/// in buffers of their own: `cone_edges` and `primitive_wrench_sources` (no allocation in a
/// checker's hot loop).

#include <poinsot/geometry/friction_cone.h>

#include <cmath>
#include <numbers>

namespace poinsot::detail {

/// calls `emit(v_j)` for the pyramid edges `v_j = zhat + mu (cos(2 pi j/m + phase) t1 +
/// sin(2 pi j/m + phase) t2)`, j = 0..m-1 in order (`v_j . zhat = 1`), or once with `zhat`
/// when `mu = 0`, for any finite phase (reduced modulo 2 pi). Floating point. \pre the contact is valid (`validate_contact`).
template <class Emit>
void for_each_cone_edge(const Contact_3& contact, const Cone_options_3& options, Emit&& emit) {
  const Vector3 zhat = unit_normal(contact);
  if (contact.mu == 0.0) {
    emit(zhat);
    return;
  }
  const auto [t1, t2] = tangent_frame(zhat);
  // A phase beyond a half-turn is taken modulo 2 pi first, by the exact argument reduction of
  // sin and cos (issue 11): at 1e17 or more the sum below would absorb 2 pi j / m and collapse
  // the pyramid onto one edge. (A phase within a half-turn is used as given.)
  const double phase = std::abs(options.phase) <= std::numbers::pi ? options.phase
                                                                   : std::atan2(std::sin(options.phase), std::cos(options.phase));
  for (int j = 0; j < options.edges; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / options.edges + phase;
    const Vector3 edge = zhat + contact.mu * (std::cos(angle) * t1 + std::sin(angle) * t2);
    emit(edge);
  }
}

}  // namespace poinsot::detail
