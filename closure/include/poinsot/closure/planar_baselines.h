#pragma once
/// \file planar_baselines.h
/// Planar force-closure tests other than the geometric one (SPEC 2 LP variant; SPEC 3
/// baselines applied to planar wrenches): what a user would otherwise use, and poinsot's
/// cross-check of the geometric test.
///
/// All three take a resolved `Grasp_2` (see `make_grasp`) and throw `Error` naming the method
/// and the contact when the grasp is bad (no contact, a zero or non-finite normal, `mu < 0`,
/// a non-finite origin, `r_max <= 0`); every expected outcome is a `Verdict`.

#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/grasp.h>

#include <memory>

namespace poinsot {

/// Which proposition the planar LP variant decides by (SPEC 2).
enum class Planar_lp_rule {
  /// moments of both signs (exact) and the LP feasible at the first contact with friction.
  /// The moment signs are taken about that contact `c_k` as well as about `o`: with the LP
  /// feasible at `c_k` the wrench cone contains every force through `c_k`, and it is all of
  /// R^3 iff some primitive wrench has a positive and some a negative moment about `c_k`.
  /// (Signs about `o` alone, as eq. 3.6 states, are necessary but not sufficient: contacts
  /// (0,0) with normal (0,1), mu = 1 and (0,1) with normal (0,-1), mu = 0, about
  /// o = (0, 0.5), have both signs, the LP is feasible at (0,0), and the grasp is marginal.)
  proposition_3_2,
  /// the LP feasible at two contacts with friction at distinct points (each feasible LP puts
  /// every force through its point in the wrench cone; two distinct points give all of R^3).
  proposition_3_3,
};

/// Options of `check_lp`.
struct Planar_lp_options {
  Planar_lp_rule rule = Planar_lp_rule::proposition_3_2;
  /// re-solve every LP with GLPK's exact rational simplex (on the rounded coefficients).
  bool exact = false;
  /// GLPK's primal feasibility tolerance (tol_bnd).
  double tolerance = 1e-9;
  /// solve the LP at every contact for `quality.lp_mean`; when false only the LPs the rule
  /// needs are solved and `lp_mean` stays empty.
  bool compute_quality = true;
};

/// decides force closure with the central-axis LP (eq. 3.9-3.10) and measures
/// `quality.lp_mean`.
///
/// At contact `c_k` the LP has one variable `x >= 0` per unit cone edge `v_ij` of every
/// contact, the rows `sum x_ij v_ij = -z_k` (unit `z_k`) and `sum_{i != k} x_ij (d_i x v_ij) = 0`
/// with `d_i = (c_i - c_k) / r_max`, and minimises `f^T x` with weight `n` (the number of
/// contacts) on contact k's own edges and 1 elsewhere. Feasible means that the forces through
/// `c_k` positively span the plane when `mu_k > 0`; with `mu_k = 0` it is only necessary, so
/// the LP is used only at contacts with friction.
///
/// Verdict: by `options.rule` (see `Planar_lp_rule`). When the rule cannot apply — no contact
/// with friction (3.2), fewer than two contacts with friction at distinct points (3.3), e.g.
/// every frictionless fixture — the verdict comes from the exact hull test (`check_hull`'s
/// decision) and `note` says so. A grasp the LP finds not FC gets its closure status
/// (marginal or not in equilibrium) and its unresisted-wrench certificate from the exact hull
/// too, since LP feasibility cannot see the boundary. Not exact: the FC decision depends on
/// GLPK's tolerance (`exact` = false, `tolerance` set in the verdict) unless the hull decided.
///
/// Quality: `lp_mean` is the mean optimum over the contacts with friction at which the LP is
/// feasible (for an FC grasp it is feasible at all of them; frictionless contacts are left
/// out, their LP says nothing alone), empty for a grasp that is not FC. Certificate
/// (`Planar_wrench_certificate`) for FC: wrenches (grasp units) that positively span R^3 — the
/// cone edges at `c_k` and the force `-z_k` through `c_k` (they span every force through
/// `c_k`), plus primitive wrenches of positive and negative moment about `c_k` (3.2), or the
/// forces through two contacts (3.3); when the hull decided, primitive wrenches that
/// positively span R^3. Otherwise the exact hull's unresisted wrench.
[[nodiscard]] Verdict check_lp(const Grasp_2& grasp, const Planar_lp_options& options = {});

/// The reusable form of `check_lp` for loops: keeps its GLPK workspace between grasps (no
/// hidden per-thread state). One per thread; `check_lp` makes one per call.
class Planar_lp_checker {
 public:
  explicit Planar_lp_checker(Planar_lp_options options = {});
  ~Planar_lp_checker();
  Planar_lp_checker(Planar_lp_checker&&) noexcept;
  Planar_lp_checker& operator=(Planar_lp_checker&&) noexcept;
  /// as `check_lp` with this checker's options.
  [[nodiscard]] Verdict check(const Grasp_2& grasp);

 private:
  Planar_lp_options m_options;
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// Options of `check_ray_shooting`.
struct Ray_shooting_options {
  /// GLPK's feasibility tolerance, the band `|value - 1| <= tolerance` counted as marginal,
  /// and the relative singular-value threshold of the rank test.
  double tolerance = 1e-9;
  /// re-solve the LP with GLPK's exact rational simplex (on the rounded wrenches).
  bool exact = false;
};

/// decides force closure by ray shooting (Liu 1999, Zheng & Qian 2005; SPEC 3) on the planar
/// primitive wrenches (unit cone edges, torques divided by r_max): with `p` the mean wrench,
/// FC iff the hull of the wrenches is full-dimensional and `max (-p)^T x` subject to
/// `(w_i - p)^T x <= 1` is below 1. An unbounded LP means not in equilibrium; a value within
/// the tolerance of 1, or a flat hull containing the origin, means marginal; `p = 0` is
/// decided without an LP (the mean is then inside, only the rank matters). Qualitative: no
/// quality. Not exact (`tolerance` in the verdict). Certificate (`Planar_wrench_certificate`):
/// for FC the primitive wrenches (grasp units); otherwise the unresisted wrench `-n` from the
/// LP's optimal direction `n`, which has `n^T w <= 0` for every primitive wrench.
[[nodiscard]] Verdict check_ray_shooting(const Grasp_2& grasp, const Ray_shooting_options& options = {});

/// The reusable form of `check_ray_shooting` for loops (keeps its GLPK workspace). One per
/// thread; `check_ray_shooting` makes one per call.
class Planar_ray_shooting_checker {
 public:
  explicit Planar_ray_shooting_checker(Ray_shooting_options options = {});
  ~Planar_ray_shooting_checker();
  Planar_ray_shooting_checker(Planar_ray_shooting_checker&&) noexcept;
  Planar_ray_shooting_checker& operator=(Planar_ray_shooting_checker&&) noexcept;
  /// as `check_ray_shooting` with this checker's options.
  [[nodiscard]] Verdict check(const Grasp_2& grasp);

 private:
  Ray_shooting_options m_options;
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// Options of `check_hull`.
struct Hull_options {
  /// measure `volume` and `r_ball_l1` (and `r_ball_linf` if enabled); false gives the exact
  /// verdict and certificate only (all primitive wrenches as the FC spanning set).
  bool compute_measures = true;
  /// measure `r_ball_linf` (the hull of the Minkowski sum; see `check_hull`).
  bool compute_linf = true;
  /// skip `r_ball_linf` (with a note) above this many contacts.
  int linf_max_contacts = 16;
};

/// decides force closure with the exact convex hull (CGAL, exact kernel) of the planar
/// primitive wrenches in R^3, built exactly from the input doubles (unnormalised edges
/// `z +- mu perp(z)`, torque `(c - o) x v` about `o`; positive scalings change no verdict).
/// Exact: FC iff the origin is strictly inside the hull; marginal iff it is on the hull's
/// boundary or the hull is flat (a plane, a line) and contains it; not in equilibrium
/// otherwise.
///
/// Measures, in floating point with unit cone edges and torques divided by r_max:
/// `volume` of the hull of the primitive wrenches (0 when flat); `r_ball_l1`, the distance
/// from the origin to the nearest facet of that hull (Ferrari-Canny L1, GraspIt's epsilon);
/// `r_ball_linf`, the same for the hull of the Minkowski sum over contacts of each contact's
/// set `{0, w_i1, w_i2}` (every contact's normal force at most 1: the Linf-bounded wrench
/// set, which contains the L1 one, so `r_ball_linf >= r_ball_l1`; without the 0 the sum of
/// unit-force wrenches misses the origin for many FC grasps, e.g. one finger opposing two).
/// Both radii are 0 for a marginal grasp and empty when the grasp is not in equilibrium.
///
/// Exactness is obtained as CGAL's filtered predicates obtain it: a certified interval
/// filter (pairs of wrenches as candidate supporting planes through the origin) settles the
/// common case, and anything within rounding of a decision (marginal and flat sets above all)
/// goes to `CGAL::convex_hull_3` on the exact kernel with explicit flat cases.
///
/// Certificate (`Planar_wrench_certificate`): for FC the primitive wrenches (grasp units, unit
/// edges) that are vertices of the measured hull (they positively span R^3; every primitive
/// wrench when measures are off); otherwise `-n` for the outward normal `n` of a supporting
/// plane through or separating the origin (all `n^T w <= 0`, grasp units).
[[nodiscard]] Verdict check_hull(const Grasp_2& grasp, const Hull_options& options = {});

}  // namespace poinsot
