#pragma once
/// \file planar_synthesis.h
/// Planar grasp and fixture synthesis by simulated annealing (SPEC 4; thesis section 3.5):
/// find `n` contact positions `s_1..s_n` on a part's boundary that hold it in force closure
/// (form closure for frictionless locators) with the best quality.
///
/// Energy minimised (documented choice). A layout violating a constraint is never
/// generated (moves are resampled). A force-closure layout has energy `-Q_G` (objective
/// `q_g`, in [-1, 4) since Q_G is in (-4, 1]), `-1 / (1 + lp_mean)` (objective `lp`, in
/// (-1, 0)) or `-r_ball_l1` (objective `r_ball`, in [-1.5, 0)). A layout that is not in force
/// closure has energy `5 + d`, with `d` the Euclidean distance from the origin of wrench
/// space to the convex hull of the primitive wrenches (unit cone edges, torques over
/// `r_max`; Frank-Wolfe, at most 40 iterations, floating point): above every force-closure energy, and decreasing
/// as the layout approaches equilibrium, so that the search is guided towards closure.
///
/// Moves: one contact per move, a Gaussian step in `s` of standard deviation
/// `max(1e-3, 0.15 sqrt(T / T0))` or, with probability 0.1, a fresh uniform position in its
/// allowed intervals. Top k: every force-closure layout evaluated is a candidate; the answer
/// keeps the best `top` that are pairwise at least `distinct_distance` apart (a better layout
/// replaces the kept ones closer than that to it).
///
/// Exactness: the verdict of every evaluated layout is the exact central-axis test
/// (`Geometric_checker`) on the floating-point contact points and normals; the qualities and
/// the guiding distance are floating point.

#include <poinsot/closure/planar_geometric.h>
#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/grasp.h>
#include <poinsot/geometry/planar_boundary.h>
#include <poinsot/synthesis/annealing.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace poinsot {

/// What the synthesis maximises. The verdict is always the exact geometric test.
enum class Planar_objective {
  q_g,     ///< Q_G of the central-axis test (eq. 3.7), larger is better
  lp,      ///< the LP variant's mean optimum (eq. 3.10), smaller is better
  r_ball,  ///< the Ferrari-Canny L1 epsilon of the exact hull, larger is better
  /// fixtures (SPEC 11): D-optimality `det(G^T G)` of the locators' locating matrix (unit
  /// normals, lever arms divided by `r_max`, so it is scale-free), larger is better; form
  /// closure of every contact stays the constraint
  d_optimality,
};

/// returns "qg", "lp", "rball" or "dopt"; `parse_planar_objective` is its inverse (throws `Error`).
std::string_view objective_name(Planar_objective objective);
Planar_objective parse_planar_objective(std::string_view name);

/// An interval of the boundary parameter: `s` from `begin` to `end`, counter-clockwise, both
/// in [0, 1]; `begin > end` wraps through `s = 0`; `begin == end` is empty.
struct Boundary_interval {
  double begin = 0.0;
  double end = 1.0;
  /// returns whether `s in [0, 1)` lies in the closed interval.
  bool contains(double s) const;
  /// returns its length in `s`.
  double length() const;
};

/// Constraints every generated layout satisfies. Corners (polygon vertices) are excluded by
/// the boundary's own corner margin unless it allows them (`Boundary_options`).
struct Planar_constraints {
  /// where every contact may go (empty: the whole boundary).
  std::vector<Boundary_interval> shared_intervals;
  /// per contact `i`: where contact `i` may go; when given and non-empty for `i` it
  /// replaces `shared_intervals` for that contact. Size 0 or the number of contacts.
  std::vector<std::vector<Boundary_interval>> contact_intervals;
  double min_arc_spacing = 0.0;        ///< least arc length between any two contacts (>= 0)
  double min_euclidean_spacing = 0.0;  ///< least straight distance between any two contacts (>= 0)
};

/// The synthesis request.
struct Planar_synthesis_options {
  int contacts = 4;   ///< number of contacts `n` (>= 1)
  double mu = 0.364;  ///< friction of every contact unless `contact_mu` is given (0: locator)
  /// per-contact friction (a clamp may have friction, a locator none). Size 0 or `contacts`.
  std::vector<double> contact_mu;
  Planar_objective objective = Planar_objective::q_g;
  /// fixtures: which contacts are clamps (size 0: every contact is a locator, or `contacts`);
  /// the D-optimality objective counts the locators only.
  std::vector<bool> clamp;
  Geometric_options geometric;  ///< weights `w1`, `w2` of Q_G
  Planar_constraints constraints;
  int top = 1;  ///< number of distinct layouts to return (>= 1)
  /// two layouts are distinct when their layout distance (see `layout_distance`) is at
  /// least this, in `s` (fraction of the perimeter).
  double distinct_distance = 0.02;
  std::uint64_t seed = 1;
  Annealing_schedule schedule;  ///< the thesis's by default
  /// after each temperature step: (steps done, steps planned).
  std::function<void(int, int)> progress;
};

/// One returned layout, checked by every planar method.
struct Planar_layout {
  std::vector<double> s;  ///< contact parameters in [0, 1), contact order
  Grasp_2 grasp;          ///< the contacts, origin (centroid) and r_max
  double objective = 0.0; ///< the selected objective's value (Q_G, lp_mean or r_ball_l1)
  Verdict geometric;      ///< exact central-axis verdict, Q_G
  Verdict lp;             ///< LP variant, lp_mean
  Verdict hull;           ///< exact hull, r_ball_l1, r_ball_linf, volume
  Verdict ray_shooting;   ///< Liu / Zheng-Qian, qualitative
};

/// The answer.
struct Planar_synthesis_result {
  /// false when no force-closure layout is returned; `reason` then says why (a proof when
  /// closure is impossible, e.g. a frictionless circle, or that the search found none).
  bool feasible = false;
  std::string reason;
  bool proven_impossible = false;  ///< the reason is a proof, not a failed search
  std::vector<Planar_layout> layouts;  ///< best first, pairwise distinct, all force closure
  long long evaluations = 0;           ///< quality evaluations of the search
  long long first_closure_evaluation = -1;  ///< evaluation that first found closure (1-based), -1 never
  double initial_temperature = 0.0;
  int temperature_steps = 0;
  std::string stop_reason;
  std::vector<double> best_objective_per_step;  ///< best objective after each step (empty before closure)
};

/// returns the layout distance between two layouts of `n` contacts: the largest circular
/// distance in `s` between matched contacts. Contacts are matched in order when they are
/// not interchangeable (different friction or intervals), otherwise (`interchangeable`) the
/// sorted positions are matched under the best cyclic shift.
double layout_distance(const std::vector<double>& a, const std::vector<double>& b, bool interchangeable);

/// synthesises contact layouts on `boundary` by simulated annealing. Returns a result with
/// `feasible = false` and a plain reason when closure is impossible (fewer than 4 primitive
/// wrenches: e.g. fewer than 4 frictionless contacts; frictionless contacts on a circle) or
/// when the search found no closure layout. Throws `Error` for bad options (n < 1, negative
/// friction, bad intervals or spacing, a wrong-sized per-contact list) and when the
/// constraints leave no room for a layout.
Planar_synthesis_result synthesise_planar(const Planar_boundary& boundary, const Planar_synthesis_options& options);

/// the baseline: the best of `evaluations` uniformly random layouts satisfying the
/// constraints, with the same energy, result and top-k rule as `synthesise_planar`.
Planar_synthesis_result random_search_planar(const Planar_boundary& boundary, const Planar_synthesis_options& options,
                                             long long evaluations);

}  // namespace poinsot
