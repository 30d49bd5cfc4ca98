#pragma once
/// \file fixture_common.h (private)
/// What the fixture analyses share (SPEC 11): layout validation, the exact and floating-point
/// locating-matrix rows, twists in exact rationals and their screw form, the torque scale.

#include "exact_matrix.h"

#include <poinsot/closure/fixture.h>

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <vector>

namespace poinsot::fixture_detail {

using detail::Rational;
using detail::Rational_matrix;

template <int D>
using Vector = Eigen::Matrix<double, D, 1>;

/// The smallest LP optimum that counts as a motion (the rows have unit normals and lengths
/// divided by the layout's size, the twists are within [-1, 1]: optima are of order 1).
constexpr double lp_tolerance = 1e-9;

/// the number of twist (and wrench) coordinates: 3 in 2D, 6 in 3D.
template <int D>
constexpr std::size_t twist_size = D == 2 ? 3 : 6;

/// throws `Error` ("fixture: contacts[2]: normal is zero") unless every point and normal is
/// finite, every normal non-zero, the origin finite and at least one contact a locator.
template <int D>
void validate_layout(const Fixture_layout<D>& layout);

/// returns the indices of the contacts with `role`, in layout order.
template <int D>
std::vector<std::size_t> contacts_with_role(const Fixture_layout<D>& layout, Fixture_role role);

/// returns the exact locating-matrix rows of the contacts `indices` (input normals, or the
/// rounded unit normals with `unit_normals`), `(c - o)` and the torque formed exactly.
template <int D>
Rational_matrix exact_rows(const Fixture_layout<D>& layout, const std::vector<std::size_t>& indices, bool unit_normals);

/// returns the floating-point rows of the contacts `indices` (unit normals with
/// `unit_normals`), the rotation columns divided by `rotation_scale`.
template <int D>
Eigen::MatrixXd floating_rows(const Fixture_layout<D>& layout, const std::vector<std::size_t>& indices, bool unit_normals,
                              double rotation_scale = 1.0);

/// returns the largest distance from the origin to a contact (1 when it is zero): the length
/// that makes the rotation columns of the LPs commensurate with the translation ones.
template <int D>
double rotation_scale(const Fixture_layout<D>& layout);

/// returns the motion `y` (rotations scaled by `scale`, every coordinate in [-1, 1]) that
/// maximises `objective . y` while opening or sliding every row (`rows y >= 0`), preferring a
/// pure translation when one reaches a positive optimum; nothing when the optimum is at most
/// `lp_tolerance`. GLPK's floating-point simplex; throws `Solver_failure` when it fails.
template <int D>
std::optional<Part_motion> opening_motion(const Eigen::MatrixXd& rows, const Eigen::VectorXd& objective, double scale,
                                          const Vector<D>& origin);

/// returns the screw form of an exact twist about `origin`, kinds decided exactly.
template <int D>
Part_motion exact_motion(const std::vector<Rational>& twist, const Vector<D>& origin);

}  // namespace poinsot::fixture_detail
