#pragma once
/// \file modular_fixture.h
/// Modular fixtures on a lattice (SPEC 11, last item; Brost & Goldberg, IEEE Trans. Robotics
/// and Automation 12(1), 1996): every placement of a polygonal part on a plate with holes on
/// a square lattice of pitch `h` in which three round locators in holes touch three edges,
/// a clamp touches a fourth, nothing overlaps the part and the four frictionless contacts
/// are in form closure.
///
/// Model (all lengths in the polygon's units):
/// * Part: a simple polygon; edge `k` runs from vertex `k` to `k + 1` of the polygon made
///   counter-clockwise (`Polygon_2`), rigidly placed: `world = R(theta) p + t`.
/// * Locators: discs of radius `r` centred on lattice points `h (i, j)`. A locator touches
///   edge `e` when its centre lies on `e` grown outwards by `r` and the foot of the
///   perpendicular lies strictly inside the edge (contacts at vertices are excluded).
///   The three locators touch three distinct edges (two locators on one edge, as in 3-2-1
///   layouts, are out of scope: issue 16 and Brost-Goldberg's algorithm take three locators on
///   three edges; a pair on one edge fixes the edge's line through two holes, a different
///   enumeration with its own completeness argument).
/// * Clamp: a plunger disc of radius `r` on a rail along a lattice row or column. It is
///   mounted in a hole `B` and its centre sits at `B + s d`, `d` one of the four axis
///   directions, `0 <= s <= stroke`; it pushes along `d`, so `d . n > 0` for the part's
///   inward normal `n` at the contact. It touches an edge
///   as a locator does; it may be one of the locators' edges (a triangle has only three),
///   its disc apart from theirs. The clamp body is modelled as a second disc of radius `r` at the hole
///   `B` (the rod between the two discs is not checked); `B` is the nearest hole behind the
///   plunger (`s < h`), so a stroke of at least `h` reaches every point of every row.
/// * Nothing overlaps: no locator disc, plunger disc or clamp-base disc meets the part's
///   interior (touching the boundary elsewhere is allowed); the discs do not overlap each other.
/// * Plate: holes `(i, j)` with `0 <= i <= W`, `0 <= j <= H`; a fixture is on the plate
///   when every hole it uses is and the part lies in the rectangle `[0, W h] x [0, H h]`.
/// * Form closure: the four contact wrenches (frictionless, SPEC 1) positively span R^3.
///
/// Enumeration (Brost-Goldberg): the locators' edges are taken as `e1 < e2 < e3` (edge
/// indices) and, by the translation quotient, the locator on `e1` at hole (0, 0); the hole
/// of the second ranges over the lattice points whose distance from (0, 0) is within the
/// distances between points of grown `e1` and grown `e2`, the third likewise against both.
/// For each triple the part poses with the three centres on the three grown edge lines are
/// the roots of `A cos(theta) + B sin(theta) = C` (at most two), the translation then
/// follows linearly. For each pose and clamp edge, every row and column crossing the grown
/// edge gives the plunger's position. Each fixture is reported once (translations of a
/// fixture on the lattice are one fixture, with `placements` counting those on the plate).
/// Duplicates are detected exactly: the same fixture can be reached through two triples of
/// edges (a locator or the plunger touching two edges, as in a concave corner); two recorded
/// fixtures are one when their holes (as a set, relative to the lowest), clamp base, rail and
/// push direction are equal and their exact pose (cos, sin, translation relative to the lowest
/// hole) and plunger position are equal: certified different as soon as one pair of interval
/// enclosures is disjoint, else compared exactly (both rebuilt with CORE / GMP). The first
/// one in the enumeration's order (triples of edges lexicographically) is kept.
///
/// Parallelism: the triples of edges run in parallel (TBB, `threads`), each in its own
/// enumerator; the merge takes them in lexicographic order, so the fixtures, their order and
/// the counters are the same on any number of threads.
///
/// Pruning (Brost-Goldberg): the second and third holes range only over lattice points
/// whose distances from the first (and from each other) lie within the distance range of the
/// grown edges' points (the part's diameter bounds them all), and within the plate's extent
/// (`|i| <= W`, `|j| <= H` between any two holes); a pose whose rotated part is wider or taller
/// than the plate is dropped before any exact work.
///
/// Exactness: the poses are solved in floating point, each with a proven bound on its
/// distance from the exact root (forward error analysis of the solve, Higham's model: u per
/// operation, every quotient bounded with its denominator's error; infinite for a pose too
/// ill-conditioned to bound, which then skips the pre-filter). The floating-point pre-filter
/// rejects a candidate only when a condition fails by more than that bound plus 1e-7 of the
/// largest coordinate in play (part or plate) for its own rounding, so it never rejects a valid fixture, however
/// ill-conditioned (nearly parallel edges, near-double roots, a plunger over a hole with an
/// inexact pose: the base hole is taken from the estimate only when no hole lies within its
/// error, and the push direction only when the error cannot change its sign; else both are
/// decided exactly). Every surviving candidate is then decided with certified
/// interval arithmetic (CGAL `Interval_nt<false>` with the rounding mode set upwards once per
/// stage, one pose's locators or one clamp candidate, instead of per operation: the pose, the contacts, the discs, the stroke,
/// the plate and the form-closure minors as enclosures of their exact values; a sign is taken
/// only when the interval excludes 0). Where an interval contains 0 (a decision close to or
/// exactly at the edge of validity), that check (the locators of the pose, or one clamp
/// candidate) is redone exactly: the pose is rebuilt rationally (GMP) when the edges' lengths
/// and the discriminant are rational, else with CORE expressions (`cos`, `sin` and the
/// translation are exact algebraic numbers: square roots of the edge lengths and of the pose
/// equation's discriminant), and every decision — the pose's existence (the discriminant's
/// sign, a double root counted once), the contacts strictly inside their edges, the
/// non-overlap of every disc (squared distances), the stroke, the plate and form closure (the
/// signs of the four 3x3 minors of the contact wrenches) — is an exact sign. So every decision
/// is exact, and a fixture exactly at the edge of validity (a locator exactly at an edge's end,
/// a disc exactly touching another edge, a marginal form closure) is classified exactly. The
/// reported doubles (pose, contacts, quality) are roundings of the exact values (to within an
/// interval's width, ~1e-15 relative).
///
/// Completeness: every fixture of the model above is found, except along continua: when the
/// three locator lines admit a one-parameter family of poses (`A = B = C = 0`, counted in
/// `degenerate_families`), which never gives form closure with distinct-edge contacts in
/// general position but is skipped, not searched.

#include <poinsot/geometry/grasp.h>
#include <poinsot/geometry/types.h>

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace poinsot {

/// A lattice hole: the point `h (i, j)`.
struct Lattice_point {
  int i = 0;
  int j = 0;
  friend bool operator==(const Lattice_point&, const Lattice_point&) = default;
};

/// Options of `enumerate_lattice_fixtures` (lengths in the polygon's units).
struct Lattice_fixture_options {
  double pitch = 1.0;           ///< lattice pitch `h` > 0
  double locator_radius = 0.0;  ///< `r` >= 0, of the locators and the plunger
  int plate_width = 20;         ///< `W`: holes 0..W along x
  int plate_height = 20;        ///< `H`: holes 0..H along y
  double clamp_stroke = -1.0;   ///< plunger stroke `s_max` >= 0; negative means `pitch`
  std::size_t top = 0;          ///< keep the best `top` fixtures (0: all)
  int threads = 0;              ///< worker threads over the triples of edges (0: all cores); the result is the same for any count
  /// called with (triples of edges done, all of them) as the enumeration goes, one call at a
  /// time (from any worker thread); empty: no report
  std::function<void(std::size_t, std::size_t)> progress;
};

/// One contact of a lattice fixture, in plate coordinates (the reported placement).
struct Lattice_contact {
  int edge = 0;                        ///< edge index: from vertex `edge` to `edge + 1`
  Vector2 point = Vector2::Zero();     ///< the contact on the part's boundary
  Vector2 normal = Vector2::UnitY();   ///< unit inward normal of the part (the push)
  double edge_parameter = 0.0;         ///< position along the edge, in (0, 1)
};

/// The clamp of a lattice fixture: base hole, push direction and extension.
struct Lattice_clamp {
  Lattice_point base;                  ///< the hole the clamp is mounted in
  Lattice_point direction{1, 0};       ///< the push direction `d`: (+-1, 0) or (0, +-1)
  double extension = 0.0;              ///< `s`, the plunger centre's distance from `base`
  Vector2 center = Vector2::Zero();    ///< the plunger's centre
};

/// One fixture, in its first placement on the plate (lowest `j`, then lowest `i` shift).
struct Lattice_fixture {
  std::array<Lattice_point, 3> locators;   ///< holes of the locators on edges e1 < e2 < e3
  Lattice_clamp clamp;
  double rotation = 0.0;                   ///< part pose: world = R(rotation) p + translation
  Vector2 translation = Vector2::Zero();
  std::array<Lattice_contact, 4> contacts; ///< the three locators' then the clamp's
  long long placements = 0;                ///< lattice translations of this fixture that fit on the plate
  /// quality: Ferrari-Canny `r_ball_l1` of the four unit frictionless wrenches about the
  /// part's centroid, torques over `r_max` (`check_hull`'s measure, computed directly as the
  /// smallest distance from the origin to a facet of the wrenches' tetrahedron; larger is
  /// better). Floating point.
  double quality = 0.0;
  Grasp_2 grasp;                           ///< the four contacts (mu 0) with the part's centroid and r_max
};

/// Counters of one enumeration.
struct Lattice_fixture_statistics {
  std::size_t edge_triples = 0;         ///< triples e1 < e2 < e3 of edges examined
  std::size_t locator_triples = 0;      ///< hole triples within the distance ranges
  std::size_t poses = 0;                ///< poses solved (floating point)
  std::size_t interval_poses = 0;       ///< poses that passed the pre-filter and were decided in certified intervals
  std::size_t exact_poses = 0;          ///< poses whose exact pose was built (an interval could not decide the pose or one of its checks)
  std::size_t located_poses = 0;        ///< poses whose three locators are exactly valid
  std::size_t clamp_candidates = 0;     ///< plunger positions decided exactly
  std::size_t degenerate_families = 0;  ///< one-parameter pose families skipped (see the file comment)
  std::size_t off_plate = 0;            ///< form-closure fixtures with no placement on the plate
};

/// The fixtures, best first by `quality` (ties: by locator holes), and the counters.
struct Lattice_fixture_result {
  std::vector<Lattice_fixture> fixtures;  ///< all, or the best `top`
  std::size_t count = 0;                  ///< how many fixtures exist (before `top`)
  Lattice_fixture_statistics statistics;
};

/// enumerates every modular fixture of the simple polygon `polygon` (vertices in either
/// orientation, at least 3, no repeated consecutive vertex) on the lattice; see the file
/// comment for the model, the exactness and the completeness. Deterministic: the same
/// result on any number of threads. Throws `Error` with a one-line message for a bad polygon
/// (not simple, fewer than 3 vertices, not finite) or bad options (pitch not finite and > 0,
/// radius negative, plate below 1 x 1, threads negative).
[[nodiscard]] Lattice_fixture_result enumerate_lattice_fixtures(const std::vector<Vector2>& polygon,
                                                                const Lattice_fixture_options& options);

}  // namespace poinsot
