#pragma once
/// \file hand_posture.h
/// The thesis's posture parameterisation (SPEC 8, eq. 5.1-5.4 and 5.8; hands-research 1.3):
/// the palm origin `o_h` on a sphere of radius `d_h` about the object's centre of mass
/// (angles `q1`, `q2`), an aim point `o_s` in the ball of radius `r_max` (angles `th1`,
/// `th2`, radius `r_s`), the approach `z_h = (o_s - o_h) / |o_s - o_h|`, a roll `q3` about it,
/// and the hand's preshape DOFs (the Barrett spread `q4`; the four-finger hand's spreads of
/// eq. 5.9). Floating point.
///
/// Conventions the thesis leaves open (SPEC 8): at `q3 = 0` the palm's `x` axis, seen along
/// the approach, is the normalised projection of the object's `x` axis onto the plane normal
/// to `z_h` (of `y` when `|x . z_h| > 0.99`); `d_h` is `r_max` plus the open hand's reach
/// from its approach origin plus `margin`, so that the start pose cannot touch the object.
/// The hand's own approach direction may be tilted in its palm frame (the four-finger hand's
/// 30 degrees): the palm is rotated so that its approach direction is `z_h`.

#include <poinsot/geometry/hand.h>
#include <poinsot/synthesis/random.h>

#include <vector>

namespace poinsot {

/// One posture `x_sp`: the six pose variables and one value per preshape DOF
/// (`hand.search.preshape_dofs`, in that order).
struct Posture_variables {
  double q1 = 0.0, q2 = 0.0;          ///< palm origin direction: azimuth in [0, 2 pi), polar in [0, pi]
  double q3 = 0.0;                    ///< roll about the approach, [0, 2 pi)
  double th1 = 0.0, th2 = 0.0;        ///< aim point direction: azimuth, polar
  double r_s = 0.0;                   ///< aim point distance from the centre of mass, [0, r_max]
  std::vector<double> preshape;       ///< preshape DOF values, within the DOFs' limits
};

/// The object-dependent constants of the parameterisation.
struct Posture_frame {
  Vector3 centre = Vector3::Zero();  ///< the object's centre of mass (the object frame's origin in the thesis)
  double r_max = 1.0;                ///< the object's largest distance from `centre`
  double margin = 10.0;              ///< mm added to `d_h`
};

/// returns the largest distance from the hand's approach origin to any point of its collision
/// shapes with the DOFs at `dofs` (bounding spheres of the shapes; an upper bound).
[[nodiscard]] double hand_reach(const Hand& hand, const std::vector<double>& dofs);

/// returns the DOF values of the posture: the hand's open posture with the preshape DOFs set.
[[nodiscard]] std::vector<double> posture_dofs(const Hand& hand, const Posture_variables& variables);

/// returns the palm frame (in the object frame) of the posture's start pose (eq. 5.1-5.3).
[[nodiscard]] Transform3 posture_palm(const Hand& hand, const Posture_frame& frame, const Posture_variables& variables);

/// returns a random posture: `o_h` and `o_s` directions area-uniform on the sphere (`cos q2`
/// uniform, hands-research risk 6), `r_s` uniform in the ball's radius, roll and preshape
/// uniform in their ranges.
[[nodiscard]] Posture_variables random_posture(const Hand& hand, const Posture_frame& frame, Random& random);

/// returns a neighbour: every variable moved by a uniform step of at most `scale` times its
/// range (angles wrap, polar angles and `r_s` reflect at their bounds, preshapes reflect at
/// the DOF limits). \pre 0 < scale <= 1.
[[nodiscard]] Posture_variables neighbour_posture(const Hand& hand, const Posture_frame& frame,
                                                  const Posture_variables& variables, double scale, Random& random);

}  // namespace poinsot
