#pragma once
/// \file planar_baselines.h
/// Planar force-closure tests other than the geometric one (SPEC 2 LP variant; SPEC 3
/// baselines applied to planar wrenches): what a user would otherwise use, and poinsot's
/// cross-check of the geometric test.

#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/grasp.h>

namespace poinsot {

/// Which proposition the planar LP variant decides by (SPEC 2).
enum class Planar_lp_rule {
  proposition_3_2,  ///< Step I (exact moment signs) and the LP feasible at c_1
  proposition_3_3,  ///< the LP feasible at two distinct contacts
};

struct Planar_lp_options {
  Planar_lp_rule rule = Planar_lp_rule::proposition_3_2;
  bool exact = false;       ///< re-solve with GLPK's exact rational simplex
  double tolerance = 1e-9;  ///< primal feasibility tolerance otherwise
};

/// decides force closure with the central-axis LP (eq. 3.9-3.10) and reports the mean optimum
/// over all contacts as `quality.lp_mean`. Frictionless grasps: the LP's feasibility is only
/// necessary, so the verdict then also needs the exact hull test and `note` says so.
Verdict check_lp(const Grasp_2& grasp, const Planar_lp_options& options = {});

/// decides force closure by ray shooting (Liu 1999, Zheng & Qian 2005) on the planar
/// primitive wrenches. Qualitative. GLPK, tolerance `tolerance`.
Verdict check_ray_shooting(const Grasp_2& grasp, double tolerance = 1e-9);

/// decides force closure with the exact convex hull (CGAL) of the planar primitive wrenches
/// in R^3 — exact on the input doubles — and measures `r_ball_l1`, `r_ball_linf` and
/// `volume` in floating point (torques scaled by r_max).
Verdict check_hull(const Grasp_2& grasp);

}  // namespace poinsot
