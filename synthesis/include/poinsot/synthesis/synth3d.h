#pragma once
/// \file synth3d.h
/// Spatial grasp and fixture synthesis over a mesh surface by simulated annealing (SPEC 10,
/// 11; the planar engine of SPEC 4 and `planar_synthesis.h` carried to meshes): find `n`
/// contacts on the surface (`mesh_surface.h`: triangle and barycentric coordinates) that hold
/// the part in force closure -- form closure for a frictionless fixture -- with the best
/// quality.
///
/// Energy minimised (documented choice; every force-closure energy lies below every other):
///   force closure: `-1 / (1 + Q1)` (objective q1: FC_Test_1's LP optimum with the contacts in
///     the canonical order, `canonical_contact_order`, so that Q1 is a function of the contact
///     set), `-1 / (1 + Q2)` (q2: FC_Test_2's mean over every contact, order-free), `-r_ball`
///     (rball: Ferrari-Canny L1, estimated during the search, see below), or
///     `-det(G^T G)^(1/6) / (2 L / 6)` (dopt: D-optimality of the locating matrix `G` of the
///     `L` locators, SPEC 11, in [-1, 0] since `trace(G^T G) <= 2 L` with torques over
///     `r_max`); all in [-1.5, 0];
///   not force closure: `5 + d`, `d` the distance from the origin of wrench space to the hull
///     of the primitive wrenches (Frank-Wolfe, 40 iterations), which guides the search toward
///     equilibrium.
/// The verdict of every evaluated layout is the exact FC_Test_1 (SPEC 9). `r_ball` during the
/// search is an upper bound of the L1 `r_ball`: the support function's minimum over 256 fixed
/// directions of R^6, refined by 50 projected subgradient steps on the sphere from the six
/// lowest (about 60 us per layout instead of Qhull's 10-20 ms). Every chain keeps max(4 top,
/// 16) layouts for this objective, and the returned ones carry Qhull's value and are ranked by
/// it. A long search exploits the bound's errors (on a sphere the annealed layout was 2 to 7 %
/// below the regular tetrahedron's Qhull `r_ball`), so each returned layout is then improved by
/// a deterministic pattern search on Qhull's value itself: each contact in turn tries steps of
/// length `s` along +-t1, +-t2 of its tangent plane (back to the surface by the closest-point
/// query, constraints kept), first improvement accepted, `s` halved after a sweep without one,
/// from 2 % of the box diagonal down to 0.01 %, at most `polish_evaluations` Qhull calls.
///
/// Moves: one contact per move: with probability 0.1 a fresh area-uniform point of its
/// allowed region, otherwise a tangent step of length `|N(0,1)| max(1e-3, 0.15 sqrt(T/T0))`
/// times the bounding-box diagonal, back to the surface by the closest-point query; a move
/// that violates a constraint is redrawn (50 times, then the state stays). Past a convex edge
/// the step turns around it (`Mesh_surface::step`). Contacts keep `edge_margin` away from
/// sharp edges (default 1 % of the box diagonal), where the normal is ill defined.
///
/// Budget (the semantics of `synth2d`): the thesis schedule (150 temperature steps, `100 n`
/// moves per step, cooling 0.95, `T0` by eq. A.3, stagnation stop after 30 steps without a
/// 0.01 % gain). The search runs `chains` independent annealing chains (default 4, fixed
/// whatever the thread count) on TBB; the moves per step -- and `max_evaluations` -- are
/// shared among them (each chain makes `ceil(moves / chains)` moves per step), so a run
/// evaluates about as many layouts as `synth2d` for the same `n`. Chain `c` draws from
/// `Random(Random::derive_seed(seed, c))` and the chains' archives are merged in chain order,
/// so one seed gives the same layouts on any thread count.
///
/// Top k: every chain keeps its best force-closure layouts, pairwise at least
/// `distinct_distance` apart in the Hausdorff distance between their contact sets (contacts
/// are interchangeable); the merged answer keeps the best `top` that are pairwise distinct.
///
/// Fixture mode (SPEC 11): `mu = 0`; the `L = n - clamps` locators are, in every evaluated and
/// returned layout, the subset of the contacts whose locating matrix has the largest
/// `det(G^T G)`; the others are clamps. Proven impossible before any search (the answer says
/// why): fewer than 7 primitive wrenches (7 frictionless contacts are needed in 3D), two hard
/// contacts, and a surface whose every possible frictionless contact leaves a motion free: the
/// rank of the surface's locating matrix (the span of the rows `[n, (p - o) x n / r_max]`
/// over every point of the allowed triangles, exact in the barycentric coordinates: three
/// rows per triangle with flat normals, six with interpolated ones) is below 6 -- a sphere
/// (every normal through the centre: rank 3), a surface of revolution with normals meeting
/// the axis (rank 4 or 5). The rank is decided in floating point on the Gram matrix of the
/// rows, each scaled to unit length: an eigenvalue below 1e-10 of the largest is zero (a
/// singular value below 1e-5 of the largest), which leaves room for meshes stored in float.

#include <poinsot/closure/spatial.h>
#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/grasp.h>
#include <poinsot/geometry/mesh.h>
#include <poinsot/synthesis/annealing.h>
#include <poinsot/synthesis/contact_generation.h>
#include <poinsot/synthesis/mesh_surface.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace poinsot {

/// What spatial synthesis optimises. The verdict is always the exact FC_Test_1.
enum class Spatial_objective {
  q1,         ///< FC_Test_1 `Q1`, contacts in canonical order, smaller is better
  q2,         ///< FC_Test_2 `Q2` (mean over every contact; order-free), smaller is better
  r_ball,     ///< Ferrari-Canny L1 `r_ball`, larger is better
  d_optimal,  ///< fixtures: `det(G^T G)` of the locators' locating matrix, larger is better (form closure required)
};

/// returns "q1", "q2", "rball" or "dopt"; `parse_spatial_objective` is its inverse (throws `Error`).
[[nodiscard]] std::string_view objective_name(Spatial_objective objective);
[[nodiscard]] Spatial_objective parse_spatial_objective(std::string_view name);

/// The part a contact plays.
enum class Contact_role { finger, locator, clamp };
/// returns "finger", "locator" or "clamp".
[[nodiscard]] std::string_view contact_role_name(Contact_role role);

/// Directions of allowed outward normals: within `half_angle` (radians, in [0, pi]) of
/// `direction` (any non-zero length).
struct Normal_cone {
  Vector3 direction = Vector3::UnitZ();
  double half_angle = 0.0;
};

/// Where contacts may go and how they must be placed. A point is allowed when its outward
/// normal lies in at least one of `normal_cones` (if any are given), it lies in at least one
/// of `boxes` (if any), and its triangle is one of `triangles` (if any): a union within each
/// kind, an intersection across kinds.
struct Surface_constraints {
  std::vector<Normal_cone> normal_cones;
  std::vector<Box_3> boxes;
  std::vector<std::uint32_t> triangles;  ///< triangle indices of the mesh given to the surface
  /// no contact closer than this to a sharp edge (dihedral angle above `sharp_angle`, or an
  /// open or non-manifold edge), where the contact normal is ill defined (SPEC 4 excludes
  /// polygon corners likewise); negative: 1 % of the bounding-box diagonal; 0: allowed
  double edge_margin = -1.0;
  double sharp_angle = 0.5235987755982988;  ///< radians (30 degrees)
  double min_spacing = 0.0;                 ///< least distance between two contacts (model units, >= 0)
  /// reachability: the segment from each contact along its outward normal, of this length, is
  /// free of the part and of `obstacles` (Embree occlusion; 0: not checked)
  double reach = 0.0;
  std::vector<Triangle_mesh> obstacles;  ///< meshes the reach rays must miss (fixture plates, neighbours)
  /// a support (table) to keep clear: every contact at least `min_support_distance` above it
  std::optional<Support_plane> support;
  double min_support_distance = 0.0;
};

/// The synthesis request.
struct Spatial_synthesis_options {
  int contacts = 4;                           ///< number of contacts `n`
  double mu = 0.5;                            ///< friction of every contact (0 in fixture mode)
  Contact_model model = Contact_model::hard;  ///< soft: torsional friction `torsion` (SPEC 9)
  double torsion = 0.0;                       ///< `gamma` of soft contacts, a length > 0
  bool fixture = false;                       ///< frictionless locators and clamps (SPEC 11); forces mu = 0
  int clamps = 1;                             ///< fixture mode: contacts that are clamps (0 to n - 6)
  Spatial_objective objective = Spatial_objective::q1;
  Cone_options_3 cone;  ///< friction pyramid (m = 12)
  Surface_constraints constraints;
  int top = 1;                     ///< distinct layouts returned (>= 1)
  double distinct_distance = 0.0;  ///< least Hausdorff distance between returned layouts; 0: 5 % of the box diagonal
  std::uint64_t seed = 1;
  int chains = 4;               ///< independent annealing chains (>= 1), fixed whatever the threads
  int threads = 0;              ///< worker threads; 0: all cores
  Annealing_schedule schedule;  ///< the thesis's by default (moves and evaluations shared by the chains)
  /// objective rball: Qhull evaluations of the final local search from each returned layout
  /// (see the file comment); 0: none
  int polish_evaluations = 96;
  /// called with (temperature steps done over all chains, steps planned); serialised (never
  /// called by two threads at once)
  std::function<void(long long, long long)> progress;
};

/// One contact of a returned layout.
struct Layout_contact {
  Surface_location location;  ///< triangle (of the surface's mesh), barycentric coordinates, point, inward normal
  Contact_role role = Contact_role::finger;
};

/// The locating analysis of a fixture layout's locators (SPEC 11).
struct Locating_summary {
  double det_gtg = 0.0;    ///< `det(G^T G)`, torques over `r_max`
  int rank = 0;            ///< numerical rank of `G` (6: deterministic location)
  double condition = 0.0;  ///< largest over smallest singular value of `G` (+inf when rank < 6)
};

/// One returned layout, re-checked by every spatial method.
struct Spatial_layout {
  std::vector<Layout_contact> contacts;      ///< in the grasp's (canonical) order
  Grasp_3 grasp;                             ///< the problem: contacts in canonical order, origin, r_max
  double objective = 0.0;                    ///< the objective's value (Q1, Q2, Qhull r_ball_l1 or det(G^T G))
  Verdict fc1, fc2, ray_shooting, hull;      ///< every spatial method (hull: Qhull L1 r_ball and volume)
  std::optional<Locating_summary> locating;  ///< fixture mode
  int chain = 0;                             ///< the chain that found it
  long long evaluation = 0;                  ///< its evaluation within that chain (1-based)
  /// objective rball: Qhull `r_ball` of the annealed layout before the final local search
  /// (equal to `objective` when the search gained nothing or did not run)
  std::optional<double> annealed_objective;
  int polish_evaluations = 0;  ///< Qhull evaluations the final local search spent on it
};

/// What one chain did.
struct Chain_summary {
  long long evaluations = 0;
  long long first_closure_evaluation = -1;  ///< -1: never
  double initial_temperature = 0.0;
  int temperature_steps = 0;
  std::string stop_reason;  ///< "schedule", "stagnation", "evaluations" (random search: "evaluations")
};

/// The answer.
struct Spatial_synthesis_result {
  /// false when no layout is returned; `reason` says why: a proof (`proven_impossible`) or a
  /// failed search.
  bool feasible = false;
  std::string reason;
  bool proven_impossible = false;
  std::vector<Spatial_layout> layouts;  ///< best first, pairwise distinct, all force closure
  long long evaluations = 0;            ///< over all chains
  /// evaluations of the fastest chain up to its first force-closure layout (1-based), -1 never
  long long first_closure_evaluation = -1;
  double first_closure_seconds = -1.0;  ///< wall time to the first closure layout of any chain, -1 never
  double seconds = 0.0;                 ///< wall time of the search and the final checks
  std::vector<Chain_summary> chains;
  double distinct_distance = 0.0;  ///< the distance used
  /// fixture mode: smallest over largest singular value of the surface's locating matrix (0:
  /// rank deficient, small: the part nearly moves freely)
  std::optional<double> surface_conditioning;
  std::vector<std::string> warnings;
};

/// The locating-matrix rank of a surface (SPEC 11): the span of the locating rows of every
/// frictionless contact the surface allows.
struct Surface_locating_rank {
  int rank = 0;
  std::vector<double> singular_values;  ///< of the normalised row Gram matrix's square root, descending
  std::string free_motion;              ///< when rank < 6: the motion no contact resists, in words
};

/// returns the rank of the locating rows `[n, (p - o) x n / r_max]` over every point of
/// `triangles` (empty: all) of `surface` with its normal model (see the file comment).
[[nodiscard]] Surface_locating_rank surface_locating_rank(const Mesh_surface& surface, const Vector3& origin,
                                                          double r_max,
                                                          const std::vector<std::uint32_t>& triangles = {});

/// returns the Hausdorff distance between two contact sets (the layout distance).
[[nodiscard]] double hausdorff_distance(const std::vector<Vector3>& a, const std::vector<Vector3>& b);

/// synthesises contact layouts on `surface` by simulated annealing, torques about `origin`
/// (the part's centre of mass, SPEC 1) scaled by `r_max > 0`. Returns `feasible = false` with
/// the reason when closure is proven impossible or none was found. Throws `Error` for bad
/// options (fewer than 1 or more than 16 contacts, negative or non-finite friction, a soft
/// contact without torsion, clamps out of range, dopt outside fixture mode, bad regions or
/// spacing, an empty schedule) and when the constraints leave no room for a layout.
[[nodiscard]] Spatial_synthesis_result synthesise_spatial(const Mesh_surface& surface, const Vector3& origin,
                                                          double r_max, const Spatial_synthesis_options& options);

/// the baseline: `evaluations` independent random layouts satisfying the constraints (shared
/// by the chains like the annealing budget), with the same energy, top-k rule and result.
[[nodiscard]] Spatial_synthesis_result random_search_spatial(const Mesh_surface& surface, const Vector3& origin,
                                                             double r_max, const Spatial_synthesis_options& options,
                                                             long long evaluations);

}  // namespace poinsot
