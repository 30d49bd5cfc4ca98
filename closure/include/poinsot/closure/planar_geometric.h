#pragma once
/// \file planar_geometric.h
/// The planar central-axis force-closure test (SPEC 2; thesis ch. 3, Propositions 3.2/3.3).
///
/// Exactness: every decision (moment signs, which forces through `o` decide, whether they
/// positively span the plane, the configuration of a pair of cone edges) is made exactly on
/// the input doubles — the contact points, normals, `mu` and the origin `o` as doubles — by a
/// filter chain: doubles with a-priori error bounds, then CGAL intervals, then exact
/// multiprecision numbers (CGAL::Mpzf: exact sums and products, all the test computes), each
/// used only when the cheaper one cannot certify a sign. The cone edges `z +- mu perp(z)`
/// enter the predicates as exact expressions, so Trinkle's end points are decided as
/// marginal. Only the quality `Q_G` and the forces' magnitudes are floating point.
///
/// Cost: the forces through `o` of all pairs of cone edges (SPEC 2, Step II) are never listed.
/// Up to a positive factor they are the sums of two point sets (one point per cone edge, see
/// planar_geometric.cpp), so the cone they generate is that of the Minkowski sum of two convex
/// polygons: the verdict takes O(n log n) for n contacts. `Q_G` visits only the pairs whose
/// force can reach beyond the polygon found so far.

#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/grasp.h>

#include <memory>
#include <vector>

namespace poinsot {

/// The configuration of a pair of cone edges' lines of action relative to `o` (SPEC 2,
/// thesis figure 3.8), and the two ways a single edge relates to `o`.
enum class Pair_configuration {
  a_concurrent_at_origin,      ///< lines meet at B = o: both edges are forces through o
  b_concurrent_origin_between, ///< lines meet at B != o, o between the vectors: one force along o-B
  c_parallel_same_sense,       ///< parallel, same sense, o strictly between: v_j + v_k
  d_parallel_opposite_outside, ///< parallel, opposite senses, o outside the strip: v_j or v_k
  e_collinear_same_sense,      ///< on one line through o, same sense: v_j + v_k
  f_collinear_opposite_sense,  ///< on one line through o, opposite senses: v_j and v_k
  collinear_opposite_balanced, ///< on one line not through o, opposite senses: they cancel (equilibrium)
  no_force_through_origin,     ///< no non-negative combination of the two has zero moment about o
  edge_through_origin,         ///< (single edge) its line of action passes through o: it is a force through o
};

/// returns the configuration name ("a", "b", ... "f", "balanced", "none", "edge").
std::string_view configuration_name(Pair_configuration configuration);

/// A cone edge: its line of action passes through `point` with direction `direction`.
struct Cone_edge_2 {
  Vector2 point;
  Vector2 direction;
};

/// classifies a pair of cone edges with respect to `origin`. Exact.
Pair_configuration classify_pair(const Cone_edge_2& first, const Cone_edge_2& second, const Vector2& origin);

/// A force through `o` built from one or two cone edges (Step II).
struct Force_through_origin {
  Vector2 force;  ///< with the thesis's magnitude (unit edges: |force| <= 2); floating point
  int first_edge = -1, second_edge = -1;  ///< indices into the grasp's cone edges (second -1 for a single edge)
  Pair_configuration configuration = Pair_configuration::no_force_through_origin;
};

/// The stages of the filter chain that decides the signs, cheapest first: each is tried only
/// when the one before could not certify every sign. Starting the chain later gives the same
/// exact verdict, more slowly: the tests audit the filters that way.
enum class Geometric_arithmetic {
  static_filter,    ///< doubles with a-priori error bounds
  intervals,        ///< CGAL intervals, rounding upwards
  exact,            ///< exact multiprecision numbers (CGAL::Mpzf): the reference
};

struct Geometric_options {
  double w1 = 1.0;  ///< weight of the polygon area in `Q_G` (eq. 3.7)
  double w2 = 1.0;  ///< weight of the squared centroid distance in `Q_G`
  bool compute_quality = true;      ///< compute `Q_G` for FC grasps
  bool keep_polygon = true;         ///< report the vertices of Q_G's polygon of an FC grasp (`Geometric_result::polygon`)
  bool compute_certificate = true;  ///< report the deciding forces (`Geometric_result::forces`) and the certificate (`Planar_force_certificate`; off: `std::monostate`)
  Geometric_arithmetic first_stage = Geometric_arithmetic::static_filter;  ///< where the filter chain starts
  // With all three false the checker decides the verdict only: the hot-loop form for
  // samplers that need no explanation.
};

/// The full result: the verdict and the forces through `o` that explain it (thesis figure 3.8).
/// Both lists are bounded by the grasp's size, never by its number of pairs of cone edges.
struct Geometric_result {
  Verdict verdict;
  /// With `compute_certificate`: the at most four forces through `o` that decide the verdict,
  /// chosen exactly among all of them (SPEC 2): a reference force, the most counterclockwise
  /// and the most clockwise force on either side of it, and one exactly opposite to it, those
  /// that exist. For an FC grasp they positively span the plane and are the certificate
  /// (`Planar_force_certificate::forces`, same order); otherwise every force through `o` lies
  /// between the extreme ones, in a half-plane the unresisted push points out of.
  std::vector<Force_through_origin> forces;
  /// With `keep_polygon`, for an FC grasp: the forces through `o` whose tips are the vertices
  /// of Q_G's polygon (the convex hull of the tips of all of them), counterclockwise from the
  /// lowest-leftmost. The polygon is the exact hull of the floating-point tips.
  std::vector<Force_through_origin> polygon;
  bool moments_of_both_signs = false;  ///< Step I (eq. 3.6), exact
  Geometric_arithmetic decided_by = Geometric_arithmetic::static_filter;  ///< the stage that certified every sign
};

/// A reusable checker (keeps its buffers between grasps): the hot-loop form.
class Geometric_checker {
 public:
  explicit Geometric_checker(Geometric_options options = {});
  ~Geometric_checker();
  Geometric_checker(Geometric_checker&&) noexcept;
  Geometric_checker& operator=(Geometric_checker&&) noexcept;

  /// decides force closure of the grasp (any number of contacts >= 1, with or without
  /// friction) in O(n log n) for n contacts. Exact; see the file comment. `Q_G` and the
  /// polygon are floating point. Throws `Error` with a one-line message naming the contact
  /// when the grasp is invalid (no contact, a coordinate or `mu` not finite, a zero normal, a
  /// negative `mu`, a non-finite origin or `r_max`), as the other planar methods do.
  const Geometric_result& check(const Grasp_2& grasp);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// one-shot form of `Geometric_checker::check`.
Geometric_result check_geometric(const Grasp_2& grasp, const Geometric_options& options = {});

}  // namespace poinsot
