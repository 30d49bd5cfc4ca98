#pragma once
/// \file verdict.h
/// The answer of every force-closure test, planar or spatial (SPEC 1): FC, marginal or not
/// in equilibrium; which method decided and whether exactly; the qualities it measured; and a
/// certificate a designer can act on.

#include <poinsot/geometry/types.h>

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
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

/// calls `visit(name, value)` for each measured field of `quality` (present and finite), in
/// the order and under the names the JSON output and the Python module use: `q_g`,
/// `lp_mean`, `q1`, `q2`, `m_ball`, `r_ball_l1`, `r_ball_linf`, `volume`.
template <class Visit>
void for_each_measured(const Quality& quality, Visit&& visit) {
  const std::pair<const char*, const std::optional<double>*> fields[] = {
      {"q_g", &quality.q_g},       {"lp_mean", &quality.lp_mean},         {"q1", &quality.q1},
      {"q2", &quality.q2},         {"m_ball", &quality.m_ball},           {"r_ball_l1", &quality.r_ball_l1},
      {"r_ball_linf", &quality.r_ball_linf}, {"volume", &quality.volume}};
  for (const auto& [name, value] : fields)
    if (*value && std::isfinite(**value)) visit(name, **value);
}

/// The geometric test's certificate (SPEC 1, 2; Propositions 3.2/3.3): forces through `o`.
/// Grasp units: forces with the thesis's magnitudes, torques about `o`, not scaled by r_max.
struct Planar_force_certificate {
  /// For FC: at most four forces `(fx, fy)` through `o` that positively span the plane,
  /// chosen exactly among all of them (`Geometric_result::forces`, same order).
  std::vector<Vector2> forces;
  /// For not FC (or marginal): a unit external wrench `(fx, fy, tz)`, torque about `o`, that
  /// the contacts cannot resist: a pure torque when the contact moments about `o` have one sign,
  /// otherwise a push through `o` along a direction the forces through `o` miss.
  std::optional<Vector3> unresisted_wrench;

  /// empties both fields; the vector keeps its capacity.
  void clear() {
    forces.clear();
    unresisted_wrench.reset();
  }
};

/// The certificate of a method that works in wrench space, in grasp units: `Wrench` is
/// `(f, t)` with the torque about `o`, not scaled by r_max.
template <class Wrench>
struct Wrench_certificate {
  /// For FC: wrenches that positively span the wrench space.
  std::vector<Wrench> spanning;
  /// For not FC (or marginal): an external wrench that the contacts cannot resist, i.e. whose
  /// opposite is not a non-negative combination of the primitive wrenches.
  std::optional<Wrench> unresisted_wrench;

  /// empties both fields; the vector keeps its capacity.
  void clear() {
    spanning.clear();
    unresisted_wrench.reset();
  }
};

/// The certificate of the planar wrench-space methods (SPEC 1, 2: the LP variant, ray
/// shooting, the exact hull): `(fx, fy, tz)`; FC: primitive wrenches, or forces through a
/// contact taken about `o`, that positively span R^3.
using Planar_wrench_certificate = Wrench_certificate<Vector3>;

/// The certificate of the spatial methods (SPEC 1, 3, 9: FC_Test_1/2, ray shooting, the Qhull
/// hull): `(f, t)`; FC: primitive wrenches that positively span R^6.
using Spatial_wrench_certificate = Wrench_certificate<Vector6>;

/// What proves the verdict. The alternative depends on the dimension and the method only,
/// never on the verdict: `Planar_force_certificate` for the geometric test,
/// `Planar_wrench_certificate` for the other planar methods, `Spatial_wrench_certificate` for
/// every spatial method; `std::monostate` when the caller turned the certificate off
/// (`Geometric_options::compute_certificate`, `Spatial_options::certificate`). Within an
/// alternative either field may be empty when the method found no certificate.
using Certificate =
    std::variant<std::monostate, Planar_force_certificate, Planar_wrench_certificate, Spatial_wrench_certificate>;

/// returns `certificate` made an empty `Alternative`; when it already holds one, its buffers
/// keep their capacity (a checker reusing its verdict allocates nothing in a hot loop).
template <class Alternative>
Alternative& emptied_certificate(Certificate& certificate) {
  Alternative* held = std::get_if<Alternative>(&certificate);
  if (!held) return certificate.emplace<Alternative>();
  held->clear();
  return *held;
}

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
