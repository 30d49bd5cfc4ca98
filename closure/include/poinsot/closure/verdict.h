#pragma once
/// \file verdict.h
/// The answer of every force-closure test, planar or spatial (SPEC 1): FC, marginal or not
/// in equilibrium; which method decided and whether exactly; the qualities it measured; and a
/// certificate a designer can act on.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace poinsot {

/// Closure status (SPEC 1). `marginal`: the origin of wrench space lies in the hull of the
/// primitive wrenches but not in its interior (on a facet, or the hull is flat): equilibrium
/// is possible but some external wrench cannot be resisted. `not_in_equilibrium`: the origin
/// is outside the hull.
enum class Closure { force_closure, marginal, not_in_equilibrium };

/// The deciding method.
enum class Method {
  geometric,  ///< planar central-axis test (SPEC 2, Propositions 3.2/3.3), exact
  lp,         ///< planar central-axis LP variant (SPEC 2, eq. 3.10), GLPK
  rayshoot,   ///< ray shooting (Liu 1999, Zheng & Qian 2005), GLPK
  hull,       ///< convex hull of the primitive wrenches (exact CGAL in 2D, Qhull in 3D)
  fc1,        ///< spatial FC_Test_1 (SPEC 3, Proposition 4.3)
  fc2,        ///< spatial FC_Test_2 (SPEC 3, Proposition 4.5)
};

/// returns the method's name as used on the command line and in JSON ("geometric", "lp" ...).
[[nodiscard]] std::string_view method_name(Method method);

/// returns the method called `name` on the command line and in JSON, if there is one.
[[nodiscard]] std::optional<Method> method_from_name(std::string_view name);

/// returns the closure status's name: "force_closure", "marginal" or "not_in_equilibrium".
[[nodiscard]] std::string_view closure_name(Closure closure);

/// Qualities a method measured; a field is empty when the method does not compute it or it is
/// undefined (e.g. `Q_G` of a non-FC grasp).
struct Quality {
  std::optional<double> q_g;          ///< planar `Q_G = w1 S / (4 pi) - w2 |g_c|^2` (eq. 3.7), larger is better
  std::optional<double> lp_mean;      ///< planar LP variant: mean optimum over contacts (eq. 3.10), smaller is better
  std::optional<double> q1;           ///< spatial `Q1 = 1^T x*` at c_1 (Prop. 4.3), smaller is better
  std::optional<double> q2;           ///< spatial `Q2`: mean LP optimum over contacts (Prop. 4.5)
  std::optional<double> m_ball;       ///< spatial torque-hull ball radius (Prop. 4.4 fallback)
  std::optional<double> r_ball_l1;    ///< Ferrari-Canny epsilon, L1 (hull of the union)
  std::optional<double> r_ball_linf;  ///< Ferrari-Canny epsilon, Linf (hull of the Minkowski sum)
  std::optional<double> volume;       ///< volume of the L1 grasp wrench space hull (GraspIt)
};

/// A planar (3) or spatial (6) wrench, or a planar force (2): at most 6 coordinates, stored
/// inline (no heap allocation in hot loops).
using Wrench = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;

/// What proves the verdict, in the grasp's own units (torques about `o`, not scaled by r_max).
struct Certificate {
  /// For FC: vectors that positively span the space they live in — planar forces through `o`
  /// (2-vectors) for the geometric test, wrenches (3- or 6-vectors) otherwise.
  std::vector<Wrench> spanning;
  /// For not FC (or marginal): an external wrench (force, torque about `o`) that the contacts
  /// cannot resist, i.e. whose opposite is not a non-negative combination of the primitive
  /// wrenches. Planar: (fx, fy, tz); spatial: (f, t).
  std::optional<Wrench> unresisted_wrench;
};

/// The verdict of one force-closure test.
struct Verdict {
  Closure closure = Closure::not_in_equilibrium;
  Method method = Method::geometric;
  bool exact = false;       ///< the decision used exact arithmetic only (no tolerance)
  double tolerance = 0.0;   ///< the numerical tolerance that decided, when not exact
  Quality quality;
  Certificate certificate;
  std::string note;         ///< caveats, e.g. "frictionless: the LP alone cannot decide"

  bool force_closure() const { return closure == Closure::force_closure; }
  bool marginal() const { return closure == Closure::marginal; }
};

}  // namespace poinsot
