#pragma once
/// \file spatial.h
/// Spatial force-closure tests (SPEC 3; thesis ch. 4): the central-axis LP tests FC_Test_1
/// and FC_Test_2, ray shooting, and the Ferrari-Canny hull (Qhull in R^6).
///
/// Conventions (SPEC 1): pyramid edges `v_ij` with `v_ij . zhat_i = 1` (`Cone_options_3`),
/// one edge `zhat_i` for a frictionless contact; torques about the grasp's origin `o` divided
/// by `r_max`, so every verdict and quality is invariant under scaling the object.
///
/// Contact models (SPEC 9): a soft contact adds two torsional wrenches
/// `(zhat, (c - o) x zhat +- gamma zhat)` to its pyramid (`primitive_wrench_sources`); every
/// method accepts both models per contact. Two soft antipodal contacts within their cones are
/// FC; two hard ones are at best marginal.
///
/// What is exact (SPEC 9). With `certified` (the default) every method's verdict -- FC,
/// marginal or not in equilibrium -- is exact for the primitive wrenches as the project
/// computes them: the cone edges are doubles (square roots, sines and cosines), while the
/// contact points, the origin and a frictionless or torsional wrench's input normal enter as
/// given, and every torque `(c - p) x v + pitch v` is formed exactly from those doubles. Each
/// LP is solved by the floating-point simplex; its final basis is then certified by solving
/// the basis system exactly (intervals, then rationals) and checking its signs exactly
/// (a feasible basis, or a Farkas separator from phase 1); a basis that fails goes to CGAL's
/// exact LP solver. The ranks and signs of torques and the torque hull are exact predicates.
/// Ray shooting and the Qhull hull compute their values in floating point; their verdict is
/// the certified FC_Test_1 decision, and a `note` says when the floating-point decider
/// disagreed. Qualities (`q1`, `q2`, `r_ball`, volume) are floating point. With
/// `certified = false` the verdicts are the floating-point ones with `tolerance` (the
/// thesis's FC_Test_1), for comparison.
///
/// A correction to the thesis's FC_Test_1: ranks and signs of the torques in Proposition 4.4
/// are evaluated on the exact torques, not on the rounded torques of the LP matrix. The
/// torques of one contact about another lie exactly in a plane; rounded, they scatter to both
/// sides of it, and the rank-2 / rank-3 tests then call FC a grasp that is marginal (no moment
/// about the line through two contacts in one sense; about 0.4 % of random 4-contact
/// ellipsoid grasps at mu = 0.4). FC_Test_1 also handles a frictionless first contact (its
/// cone is a ray, so the one LP is only necessary) with three more LPs.

#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/friction_cone.h>
#include <poinsot/geometry/grasp.h>

#include <memory>

namespace poinsot {

/// The LP solver of the default (non-exact) mode.
enum class Spatial_lp_solver {
  dense,  ///< the specialised dense simplex for the 6/7-row LPs (fast path); a solve it cannot finish goes to GLPK
  glpk,   ///< GLPK's simplex for every LP (the reference)
};

struct Spatial_options {
  Cone_options_3 cone;          ///< pyramid edges `m` (default 12, >= 3) and phase
  bool certified = true;        ///< exact verdicts (see the file comment); false: floating point with `tolerance`
  double tolerance = 1e-9;      ///< feasibility tolerance of the floating-point simplex (and the verdict's when not certified)
  Spatial_lp_solver solver = Spatial_lp_solver::dense;  ///< LP solver of the default mode
  /// compute the certificate (`Spatial_wrench_certificate`: spanning wrenches or unresisted
  /// wrench; off: `std::monostate`). It comes from the LPs that decide the verdict, so it costs
  /// little; a planner's inner loop may still turn it off (the closure status, marginal
  /// included, is unaffected).
  bool certificate = true;
  bool compute_linf = true;     ///< hull: also the Linf r_ball (Minkowski sum)
  /// hull: the Linf r_ball is computed only when the Minkowski sum has at most this many
  /// points, `prod_i (edges_i + 1)` (GraspIt's construction: one edge or nothing per contact);
  /// Qhull on these highly degenerate sets is slow (3 contacts with `m = 4`, 125 points, take
  /// about 0.3 s; with `m = 12`, 2 197 points, about 18 s), hence the small default.
  long linf_max_points = 200;
};

/// A reusable spatial checker: keeps the grasp's layout, its LP workspaces and buffers between
/// grasps. Once they have grown, FC_Test_1 on an FC grasp of the same size allocates only its
/// list of spanning columns (and the certificate, when asked for); a grasp that is not FC
/// still allocates for its separators and note. One per thread.
/// Every method validates the grasp and throws `Error` on bad input (no contact, a contact
/// that fails `validate_contact`, `r_max` not finite and positive, fewer than 3 pyramid edges),
/// and `Solver_failure` when GLPK fails on valid input.
/// The closure status is three-valued (SPEC 1): a grasp that is not FC is `marginal` when
/// the origin of wrench space is in the hull of the primitive wrenches, otherwise
/// `not_in_equilibrium` (exact when `certified`).
/// returns the grasp with its contacts in the canonical order (point, then normal,
/// lexicographically by coordinate; exact comparisons of the doubles), for the tests whose
/// quality depends on which contact comes first: FC_Test_1's `Q1` is the LP optimum at
/// contact 0, and the same three contacts of a mesh give `Q1` = 0.95, 1.31 or 41.9 by order
/// (SPEC 3). Wherever poinsot ranks or scores by `Q1` it uses this order, so that `Q1` is a
/// function of the contact set; `check3d` keeps the user's order (the thesis's contact 1).
/// For an order-free measure use FC_Test_2's `q2` (the mean of the LP optima over every
/// contact).
[[nodiscard]] Grasp_3 canonical_contact_order(Grasp_3 grasp);

/// returns the permutation that `canonical_contact_order` applies: entry `i` is the index of
/// the contact that comes `i`-th.
[[nodiscard]] std::vector<std::size_t> canonical_contact_permutation(const std::vector<Contact_3>& contacts);

class Spatial_checker {
 public:
  explicit Spatial_checker(Spatial_options options = {});
  ~Spatial_checker();
  Spatial_checker(Spatial_checker&&) noexcept;
  Spatial_checker& operator=(Spatial_checker&&) noexcept;

  /// FC_Test_1 (Proposition 4.3, figure 4.8): (i) the LP at `c_1`
  /// (`sum x v = -zhat_1`, zero torque about `c_1`, `min 1^T x`; when `c_1` is frictionless
  /// three more LPs, since its own cone is a ray) shows that the forces through `c_1` positively
  /// span R^3; (ii) the torques about `c_1` positively span R^3, decided by Proposition 4.4 on
  /// the LP optimum's support (exact rank 3: FC; rank 2: FC iff the torques have both strict
  /// signs along the plane's normal; otherwise the exact CGAL hull of all torques, `m_ball`).
  /// Quality `q1 = 1^T x*` (smaller is better), only for FC grasps.
  [[nodiscard]] Verdict fc1(const Grasp_3& grasp);
  /// FC_Test_2 (Proposition 4.5, figure 4.9): the forces through every contact positively span
  /// R^3 (the LP at each contact, three more at a frictionless one) and the contacts are not
  /// all on one line (exact). Quality `q2`: mean of the LP optima over the contacts.
  [[nodiscard]] Verdict fc2(const Grasp_3& grasp);
  /// ray shooting (Liu 1999 / Zheng-Qian 2005, SPEC 3) on the primitive wrenches, GLPK;
  /// qualitative. Its own decision is floating point (the LP and a singular-value rank test);
  /// when `certified` the verdict is the exact one (see the file comment).
  [[nodiscard]] Verdict ray_shooting(const Grasp_3& grasp);
  /// Ferrari-Canny with Qhull in R^6: `r_ball_l1` (min `-offset` over the facets of the hull
  /// of the primitive wrenches; in floating point FC iff it exceeds `tolerance`), `volume`, and
  /// `r_ball_linf` (Minkowski sum, see `linf_max_points`). A flat (numerical rank < 6) wrench
  /// set is detected before Qhull runs (it would fail): `volume = 0`, `r_ball_l1 = 0` when
  /// marginal. When `certified`, or when Qhull fails (`note` says so), the verdict is the
  /// exact one.
  [[nodiscard]] Verdict hull(const Grasp_3& grasp);

  /// runs `method` (`fc1`, `fc2`, `rayshoot` or `hull`); throws `Error` for a planar method.
  [[nodiscard]] Verdict check(const Grasp_3& grasp, Method method);

  /// returns how many LPs so far needed CGAL's exact LP solver because the floating-point
  /// basis could not be certified (a measure of the exact stage's share).
  [[nodiscard]] long exact_fallbacks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// one-shot forms of the checker's methods (a checker per call: in a loop, keep a
/// `Spatial_checker` instead). `method` is `fc1`, `fc2`, `rayshoot` or `hull`; throws `Error`
/// for a planar method.
[[nodiscard]] Verdict check_spatial(const Grasp_3& grasp, Method method, const Spatial_options& options = {});

}  // namespace poinsot
