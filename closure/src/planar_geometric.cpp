/// The planar central-axis test (SPEC 2).
///
/// Exact part. A pair of cone edges p, n with moments t_p > 0 > t_n about o gives the force
/// through o F = |t_n| v_p + |t_p| v_n (SPEC 2, the unifying rule), which is |t_p| |t_n| times
/// the sum of the two edges' *poles* v_p / |t_p| and v_n / |t_n| (a pole depends only on the
/// edge's line of action). So the forces through o of all pairs are, up to positive factors,
/// the Minkowski sum of the positive edges' poles and the negative edges' poles, and the cone
/// they generate — all the verdict needs — is the cone of the Minkowski sum of the two poles'
/// convex hulls, whose vertices are at most |hull 1| + |hull 2| pair forces. The analysis
/// first tries a quick certificate (six candidate pairs, the sum's vertices farthest along six
/// directions by rounded poles); failing it, it builds both hulls (Andrew's monotone chain on
/// poles in homogeneous coordinates (v, |t|)), merges them into the sum's vertices, adds the
/// edges through o, and decides how these forces sit around o from the extreme ones in
/// angular order: O(n log n), not O(n^2). (Small grasps list their few pairs.) It is templated
/// on the number type and runs first on doubles with a static error bound per kind of
/// quantity, then, if any sign is uncertain, on CGAL intervals, and last on CGAL::Mpzf.
///
/// Floating-point part. The deciding forces get the thesis's magnitudes; Q_G's polygon is the
/// exact convex hull of the tips of all forces through o: each positive edge's nearest
/// negative edges by angle (the seeds) give a first hull, kept in angular order with bounds of
/// its extent by direction; then walks visit the further pairs of each positive edge out to
/// where no tip of a further pair can reach beyond it, skipping by the bounds, without a
/// division, the pairs whose tips are certainly inside, and the tips the hull does not
/// certainly contain give the final hull (`add_polygon_tips`, `Tip_hull`).
/// Small grasps (at most 128 such pairs, none through o or possibly parallel) instead list
/// every pair's tip and take their hull by a monotone chain (`list_polygon_tips`,
/// `listed_polygon`): the same hull of the same doubles, so the same Q_G to the last bit.

#include "planar_grasp_validation.h"

#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/friction_cone.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <tuple>

namespace poinsot {

std::string_view configuration_name(Pair_configuration configuration) {
  switch (configuration) {
    case Pair_configuration::a_concurrent_at_origin: return "a";
    case Pair_configuration::b_concurrent_origin_between: return "b";
    case Pair_configuration::c_parallel_same_sense: return "c";
    case Pair_configuration::d_parallel_opposite_outside: return "d";
    case Pair_configuration::e_collinear_same_sense: return "e";
    case Pair_configuration::f_collinear_opposite_sense: return "f";
    case Pair_configuration::collinear_opposite_balanced: return "balanced";
    case Pair_configuration::no_force_through_origin: return "none";
    case Pair_configuration::edge_through_origin: return "edge";
  }
  return "none";
}

namespace {

/// The kinds of quantity whose sign the analysis tests, by degree (in levers, in edge
/// coordinates); the static filter holds an a-priori rounding-error bound for each.
enum class Quantity {
  moment,              ///< t = r x v, r = c - o a lever, v a cone edge: (1, 1)
  direction_product,   ///< cross or dot product of two cone edges: (0, 2)
  force_coordinate,    ///< a coordinate of |t_k| v_j +- |t_j| v_k (force, pole comparison, pole-hull edge): (1, 2)
  force_edge_product,  ///< cross or dot product of such a force and a cone edge: (1, 3)
  pole_orientation,    ///< orientation of three poles, |t_a| (v_b x v_c) - |t_b| (v_a x v_c) + |t_c| (v_a x v_b): (1, 3)
  force_product,       ///< cross or dot product of two such forces: (2, 4)
};
constexpr int quantity_kinds = 6;

/// The static filter's error bounds, indexed by Quantity.
using Static_bounds = std::array<double, quantity_kinds>;

// Derivation of the static bounds: standard first-order forward error analysis, u = 2^-53,
// each operation rounding once (|fl(a op b) - (a op b)| <= u |fl(a op b)|, O(u^2) dropped).
// R bounds every coordinate of the levers r = fl(c - o) and V every coordinate of the exact
// cone edges (|z_x| + mu |z_y| and |z_y| + mu |z_x| bound both coordinates of both edges). z
// is the normal as `cone_edges` scales it (friction_cone.h, `planar_cone_scale`): the input
// itself for the grasps of practice, else 2^k times it, with its largest coordinate in
// [1/4, 1/2), exact but for a coordinate below 2^-1022, which rounds by at most 2^-1075 <
// 2^-1070 V, far inside the margin below (grasps with mu > 2^40 skip the static filter). A
// quantity computed with error e and magnitude m is written (e | m).
//   lever      r = fl(c - o): one rounding:                              (u R | R)
//   edge       v_x = fl(z_x - fl(mu z_y)): mu z_y rounds by u V, the difference by u V
//              (mu = 0: v = z exactly):                                   (2 u V | V)
//   moment     fl(fl(r_x v_y) - fl(r_y v_x)): a product inherits R 2uV + uR V = 3 u R V and
//              rounds by u R V; two products 8 u R V, the difference (<= 2 R V) 2 u R V:
//                                                                         (10 u R V | 2 R V)
//   direction product  fl(fl(v_x w_y) -+ fl(v_y w_x)): a product inherits 2 * V 2uV = 4 u V^2
//              and rounds by u V^2; two 10 u V^2, the sum (<= 2 V^2) 2 u V^2:  (12 u V^2 | 2 V^2)
//   force coordinate  fl(fl(|t_k| v_jx) +- fl(|t_j| v_kx)): a product inherits 2RV 2uV +
//              10uRV V = 14 u R V^2 and rounds by 2 u R V^2; two 32 u R V^2, the sum
//              (<= 4 R V^2) 4 u R V^2:                                    (36 u R V^2 | 4 R V^2)
//   force product  two forces: a product inherits 2 * 4RV^2 36uRV^2 = 288 u R^2 V^4 and rounds
//              by 16 u R^2 V^4; two 608, the sum (<= 32 R^2 V^4) 32:       640 u R^2 V^4
//   force-edge product  a force and an edge: a product inherits 4RV^2 2uV + 36uRV^2 V =
//              44 u R V^3 and rounds by 4 u R V^3; two 96, the sum (<= 8 R V^3) 8:  104 u R V^3
//   pole orientation  three terms |t| (v x w): each inherits 2RV 12uV^2 + 10uRV 2V^2 =
//              44 u R V^3 and rounds by 4 u R V^3; three 144, the first sum (<= 8 R V^3) 8,
//              the second (<= 12 R V^3) 12:                                164 u R V^3
// The constants below round each coefficient up (11, 13, 37, 720, 105, 165), which covers the
// dropped O(u^2) terms, and a 1% margin covers the rounding of R and V themselves.

/// returns the static bounds for the grasp (derived above). Returns nothing when magnitudes
/// are so large or small that overflow or underflow could void them (then intervals take
/// over).
std::optional<Static_bounds> static_bounds(const std::vector<Contact_2>& contacts, const Vector2& origin) {
  double lever = 0.0, direction = 0.0;
  for (const Contact_2& contact : contacts) {
    const Vector2 r = contact.point - origin;
    lever = std::max({lever, std::abs(r.x()), std::abs(r.y())});
    double zx = std::abs(contact.normal.x()), zy = std::abs(contact.normal.y());
    if (const Planar_cone_scale scale = planar_cone_scale(contact); scale.normal_exponent != 0 || scale.mu_exponent != 0)
        [[unlikely]] {
      if (scale.mu_exponent != 0) return std::nullopt;  // (mu > 2^40: intervals and exact numbers)
      zx = std::ldexp(zx, scale.normal_exponent);  // the edges' scaled normal (friction_cone.h)
      zy = std::ldexp(zy, scale.normal_exponent);
    }
    direction = std::max({direction, zx + contact.mu * zy, zy + contact.mu * zx});
  }
  const double rv = lever * direction;
  if (!(rv > 1e-60 && rv < 1e60 && direction > 1e-30 && direction < 1e30)) return std::nullopt;
  const double margin = 1.01 * 0x1p-53, v2 = direction * direction;
  Static_bounds bounds;
  bounds[static_cast<int>(Quantity::moment)] = 11.0 * margin * rv;
  bounds[static_cast<int>(Quantity::direction_product)] = 13.0 * margin * v2;
  bounds[static_cast<int>(Quantity::force_coordinate)] = 37.0 * margin * rv * direction;
  bounds[static_cast<int>(Quantity::force_edge_product)] = 105.0 * margin * rv * v2;
  bounds[static_cast<int>(Quantity::pole_orientation)] = 165.0 * margin * rv * v2;
  bounds[static_cast<int>(Quantity::force_product)] = 720.0 * margin * rv * rv * v2;
  return bounds;
}

/// The sign test of the analysis in number type NT. Exact numbers: CGAL's sign. A
/// floating-point stage marks a sign it cannot certify as `uncertain` and returns an arbitrary
/// one: the analysis runs to its end on any sign pattern (its loops are bounded by the edge
/// counts), and `run_filtered` then discards the result and moves to the next stage. (No
/// exceptions: fixtures with parallel faces reach the later stages often, and a throw costs
/// more than the whole static analysis.) `nonzero` tells whether a value is certainly not
/// zero without marking anything.
template <class NT>
struct Sign_test {
  CGAL::Sign operator()(const NT& value, Quantity) const { return CGAL::sign(value); }
  bool nonzero(const NT& value, Quantity) const { return !CGAL::is_zero(value); }
};

/// Intervals (upward rounding): certain when the interval excludes 0 or is exactly [0, 0].
template <>
struct Sign_test<CGAL::Interval_nt<false>> {
  mutable bool uncertain = false;
  CGAL::Sign operator()(const CGAL::Interval_nt<false>& value, Quantity) const {
    if (value.inf() > 0.0) return CGAL::POSITIVE;
    if (value.sup() < 0.0) return CGAL::NEGATIVE;
    uncertain |= !(value.inf() == 0.0 && value.sup() == 0.0);  // NaN too
    return CGAL::ZERO;
  }
  bool nonzero(const CGAL::Interval_nt<false>& value, Quantity) const { return value.inf() > 0.0 || value.sup() < 0.0; }
};

/// The static filter: the analysis runs in plain doubles and each sign test compares the
/// value with the bound of its kind of quantity. A value within its bound — in particular
/// every exact zero — is uncertain, and the analysis moves on to intervals, then exact
/// numbers. The bounds cover the rounding of the analysis's expressions as written, from
/// input doubles.
template <>
struct Sign_test<double> {
  Static_bounds bounds;
  mutable bool uncertain = false;
  CGAL::Sign operator()(double value, Quantity quantity) const {
    uncertain |= !nonzero(value, quantity);  // NaN too
    return value > 0.0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
  }
  bool nonzero(double value, Quantity quantity) const { return std::abs(value) > bounds[static_cast<int>(quantity)]; }
};

/// runs `analysis(Sign_test<NT>)` with the cheapest number type whose signs are all certain,
/// starting at stage `first`: the static filter (only when `bounds` are given: it covers the
/// analysis's own expressions only), then intervals (upward rounding), then exact numbers
/// (CGAL::Mpzf: exact +, - and *, all the analysis needs, without a rational's gcds). Sets
/// `decided_by` to the stage that succeeded. The result is exact in every case.
template <class Analysis>
auto run_filtered(const Analysis& analysis, Geometric_arithmetic first = Geometric_arithmetic::intervals,
                  const std::optional<Static_bounds>& bounds = std::nullopt, Geometric_arithmetic* decided_by = nullptr) {
  const auto decided = [&](Geometric_arithmetic stage) {
    if (decided_by) *decided_by = stage;
  };
  if (first == Geometric_arithmetic::static_filter && bounds) {
    const Sign_test<double> sign{*bounds};
    auto result = analysis(sign);
    if (!sign.uncertain) {
      decided(Geometric_arithmetic::static_filter);
      return result;
    }
  }
  if (first != Geometric_arithmetic::exact) {
    CGAL::Protect_FPU_rounding<true> upward;
    const Sign_test<CGAL::Interval_nt<false>> sign;
    auto result = analysis(sign);
    if (!sign.uncertain) {
      decided(Geometric_arithmetic::intervals);
      return result;
    }
  }
  decided(Geometric_arithmetic::exact);
  return analysis(Sign_test<CGAL::Mpzf>{});
}

/// A cone edge in number type NT: direction v, |t| with t = r x v its moment about o
/// (r = c - o), and the moment's sign.
template <class NT>
struct Exact_edge {
  NT vx, vy, abs_t;
  CGAL::Sign moment_sign;
  int index = -1;  // among the grasp's cone edges
};

/// returns the edge with lever (rx, ry) and direction (vx, vy), with its moment's sign.
template <class NT>
Exact_edge<NT> make_edge(const NT& rx, const NT& ry, NT vx, NT vy, const Sign_test<NT>& sign) {
  NT t = rx * vy - ry * vx;
  const CGAL::Sign moment_sign = sign(t, Quantity::moment);
  NT abs_t = moment_sign == CGAL::NEGATIVE ? NT(-t) : t;
  return {std::move(vx), std::move(vy), std::move(abs_t), moment_sign, -1};
}

/// returns the edges of `contact`'s friction cone (`cone_edges<NT>`: 0: z + mu perp(z), 1:
/// z - mu perp(z)) as exact expressions in NT, about `origin`, in `edges[0 ... count - 1]`.
template <class NT>
int make_cone_edges(const Contact_2& contact, const Vector2& origin, const Sign_test<NT>& sign,
                    std::array<Exact_edge<NT>, 2>& edges) {
  const NT rx = NT(contact.point.x()) - NT(origin.x()), ry = NT(contact.point.y()) - NT(origin.y());
  Planar_cone_edges<NT> cone = cone_edges<NT>(contact);
  for (int side = 0; side < cone.count; ++side)
    edges[side] = make_edge<NT>(rx, ry, std::move(cone.edges[side][0]), std::move(cone.edges[side][1]), sign);
  return cone.count;
}

/// returns the cone edge of `contact` on side `side` (see `make_cone_edges`).
template <class NT>
Exact_edge<NT> make_cone_edge(const Contact_2& contact, int side, const Vector2& origin, const Sign_test<NT>& sign) {
  std::array<Exact_edge<NT>, 2> edges;
  make_cone_edges<NT>(contact, origin, sign, edges);
  return std::move(edges[side]);
}

/// A force through o found by the exact analysis: which edges and which configuration.
struct Force_record {
  int first = -1, second = -1;  // edge indices, first < second (second -1 for a single edge)
  Pair_configuration configuration = Pair_configuration::no_force_through_origin;
  int along = -1;  // (d): the edge whose direction the force has
  bool present() const { return first >= 0; }
};

/// returns the record of a pair of edges whose moments about o have strictly opposite signs
/// (SPEC 2 table: b, c, d or a balanced pair), exactly in NT. Their force is
/// F = |t_k| v_j + |t_j| v_k; parallel edges in opposite senses balance when F = 0 (one line)
/// and otherwise give a force along the edge F points along (d).
template <class NT>
Force_record opposite_pair_record(const Exact_edge<NT>& j, const Exact_edge<NT>& k, const Sign_test<NT>& sign) {
  Force_record record{std::min(j.index, k.index), std::max(j.index, k.index),
                      Pair_configuration::b_concurrent_origin_between};
  if (sign(j.vx * k.vy - j.vy * k.vx, Quantity::direction_product) != CGAL::ZERO) return record;
  if (sign(j.vx * k.vx + j.vy * k.vy, Quantity::direction_product) == CGAL::POSITIVE) {
    record.configuration = Pair_configuration::c_parallel_same_sense;
    return record;
  }
  const NT fx = k.abs_t * j.vx + j.abs_t * k.vx, fy = k.abs_t * j.vy + j.abs_t * k.vy;
  if (sign(fx, Quantity::force_coordinate) == CGAL::ZERO && sign(fy, Quantity::force_coordinate) == CGAL::ZERO) {
    record.configuration = Pair_configuration::collinear_opposite_balanced;
    return record;
  }
  record.configuration = Pair_configuration::d_parallel_opposite_outside;
  const bool along_j = sign(fx * j.vx + fy * j.vy, Quantity::force_edge_product) == CGAL::POSITIVE;
  record.along = along_j ? j.index : k.index;
  return record;
}

/// classifies a pair of edges whose lines of action both pass through o (SPEC 2 table: a, e
/// or f), exactly in NT.
template <class NT>
Pair_configuration classify_through_origin(const Exact_edge<NT>& j, const Exact_edge<NT>& k,
                                           const Sign_test<NT>& sign) {
  if (sign(j.vx * k.vy - j.vy * k.vx, Quantity::direction_product) != CGAL::ZERO)
    return Pair_configuration::a_concurrent_at_origin;
  return sign(j.vx * k.vx + j.vy * k.vy, Quantity::direction_product) == CGAL::POSITIVE
             ? Pair_configuration::e_collinear_same_sense
             : Pair_configuration::f_collinear_opposite_sense;
}

/// classifies any pair of edges (SPEC 2 table), exactly in NT.
template <class NT>
Pair_configuration classify(const Exact_edge<NT>& j, const Exact_edge<NT>& k, const Sign_test<NT>& sign) {
  const CGAL::Sign sj = j.moment_sign, sk = k.moment_sign;
  if (sj == CGAL::ZERO && sk == CGAL::ZERO) return classify_through_origin(j, k, sign);
  if (sj != CGAL::ZERO && sk == -sj) return opposite_pair_record(j, k, sign).configuration;
  return Pair_configuration::no_force_through_origin;
}

// ---- Cone edges in floating point ---------------------------------------------------------------

/// A cone edge in floating point: its direction and |moment| evaluated as the static stage
/// evaluates them (so that a pair's force |t_n| v_p + |t_p| v_n is the exact analysis's,
/// rounded), its rounded pole v / |t| (finite, if the analysis needs it: what orders the poles before exact
/// comparisons, the same in every stage), and, once the analysis has run, the exact sign of
/// its moment and its unit direction (what the thesis's magnitudes use).
struct Floating_edge {
  Vector2 direction = Vector2::Zero(), pole = Vector2::Zero(), unit = Vector2::Zero();
  double abs_moment = 0.0;
  CGAL::Sign moment_sign = CGAL::ZERO;
  int contact = 0, side = 0;
};

/// The grasp's cone edges in floating point, with what their exact fallbacks need.
struct Floating_grasp {
  const Grasp_2* grasp = nullptr;
  std::optional<Static_bounds> bounds;  // of the static filter (none at extreme scales)
  std::vector<Floating_edge> edges;
};

/// A rounded moment or force coordinate at most this times its error bound (below) is taken
/// from exact numbers instead, rounded: then the rounded value has fewer than 20 correct bits.
constexpr double accurate_bits = 0x1p20;

/// computes the grasp's cone edges in floating point (without signs and unit directions, and
/// without poles unless `with_poles`), in the analysis's numbering. An inaccurate moment (`accurate_bits`: a line of action through o
/// or near it) is taken from exact numbers, rounded. If one is then below the doubles' range
/// (a line within about 1e-308 of o), every moment is scaled by one power of 2 first: only
/// their ratios matter, to the forces' directions and to the poles' order.
void floating_edges(const Grasp_2& grasp, const std::optional<Static_bounds>& bounds, bool with_poles,
                    Floating_grasp& floating) {
  floating.grasp = &grasp;
  floating.bounds = bounds;
  std::vector<Floating_edge>& edges = floating.edges;
  edges.clear();
  const auto exact_moment = [&](const Floating_edge& edge) {
    return make_cone_edge<CGAL::Mpzf>(grasp.contacts[edge.contact], edge.side, grasp.origin, Sign_test<CGAL::Mpzf>{}).abs_t;
  };
  const double inaccurate = bounds ? accurate_bits * (*bounds)[static_cast<int>(Quantity::moment)]
                                   : std::numeric_limits<double>::infinity();
  bool below_range = false;
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
    const Contact_2& contact = grasp.contacts[i];
    const Vector2 r = contact.point - grasp.origin;
    const Cone_edges_2 cone = cone_edges(contact);  // (the static stage's doubles)
    for (int side = 0; side < cone.count; ++side) {
      Floating_edge edge;
      edge.direction = cone.edges[side];
      edge.contact = static_cast<int>(i);
      edge.side = side;
      edge.abs_moment = std::abs(r.x() * edge.direction.y() - r.y() * edge.direction.x());
      if (!(edge.abs_moment > inaccurate)) [[unlikely]] {
        const CGAL::Mpzf exact = exact_moment(edge);
        edge.abs_moment = CGAL::to_double(exact);
        below_range |= edge.abs_moment == 0.0 && !CGAL::is_zero(exact);
      }
      edges.push_back(edge);
    }
  }
  if (below_range) [[unlikely]] {
    double largest = 0.0;
    for (const Floating_edge& edge : edges) largest = std::max(largest, edge.abs_moment);
    const int shift = 900 - (largest > 0.0 ? std::ilogb(largest) : -1074);  // the largest to about 2^900
    for (Floating_edge& edge : edges)  // (2^shift in two exact factors: shift can exceed 1023)
      edge.abs_moment = CGAL::to_double(exact_moment(edge) * CGAL::Mpzf(std::ldexp(1.0, shift / 2)) *
                                        CGAL::Mpzf(std::ldexp(1.0, shift - shift / 2)));
  }
  for (Floating_edge& edge : edges) {
    if (!with_poles) break;
    edge.pole = edge.direction / edge.abs_moment;
    if (!edge.pole.allFinite()) edge.pole = Vector2::Zero();  // a line through o
  }
}

/// sets the edges' exact moment signs, and the unit directions of every edge (`all_units`)
/// or only of those `records` use.
template <class Records>
void complete_floating_edges(const std::vector<CGAL::Sign>& moment_signs, const Records& records, bool all_units,
                             Floating_grasp& floating) {
  const Grasp_2& grasp = *floating.grasp;
  std::vector<Floating_edge>& edges = floating.edges;
  for (std::size_t i = 0; i < edges.size(); ++i) edges[i].moment_sign = moment_signs[i];
  const auto set_unit = [&](int i) {  // (both edges of the contact at once)
    if (i < 0 || edges[i].unit != Vector2::Zero()) return;
    const Cone_edges_2 unit = unit_cone_edges(grasp.contacts[edges[i].contact]);
    const int first = i - edges[i].side;
    for (int side = 0; side < unit.count; ++side) edges[first + side].unit = unit.edges[side];
  };
  if (!all_units) {
    for (const auto& record : records) {
      set_unit(record.first);
      set_unit(record.second);
      set_unit(record.along);
    }
    return;
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (edges[i].unit != Vector2::Zero()) continue;  // (set by `analyse_few`: the same doubles)
    const Cone_edges_2 unit = unit_cone_edges(grasp.contacts[edges[i].contact]);  // (both edges of a contact at once)
    for (int side = 0; side < unit.count; ++side) edges[i + side].unit = unit.edges[side];
    i += unit.count - 1;
  }
}

// ---- Poles and their convex hulls ------------------------------------------------------------

/// Edges by pointer (the analysis's edges stay in place; Mpzf edges are not cheap to move).
/// Small inline buffers: grasps of up to 8 frictional contacts allocate nothing.
template <class NT>
using Edge_list = boost::container::small_vector<const Exact_edge<NT>*, 16>;

/// returns whether edge a's pole v_a / |t_a| comes before edge b's: by x, then y, then edge
/// index (a total order). Exact in NT.
template <class NT>
bool pole_before(const Exact_edge<NT>& a, const Exact_edge<NT>& b, const Sign_test<NT>& sign) {
  const CGAL::Sign x = sign(a.vx * b.abs_t - b.vx * a.abs_t, Quantity::force_coordinate);
  if (x != CGAL::ZERO) return x == CGAL::NEGATIVE;
  const CGAL::Sign y = sign(a.vy * b.abs_t - b.vy * a.abs_t, Quantity::force_coordinate);
  if (y != CGAL::ZERO) return y == CGAL::NEGATIVE;
  return a.index < b.index;
}

/// sorts edges by `pole_before`: by their rounded poles first (the same doubles in every
/// stage), then by a guarded insertion sort with the exact comparison, which moves only the
/// edges the rounding misplaced and stays within bounds whatever signs an uncertain stage
/// returns. Exact in NT.
template <class NT>
void sort_by_pole(Edge_list<NT>& edges, const std::vector<Floating_edge>& rounded, const Sign_test<NT>& sign) {
  const auto key = [&](const Exact_edge<NT>* edge) { return rounded[edge->index].pole; };
  std::sort(edges.begin(), edges.end(), [&](const Exact_edge<NT>* a, const Exact_edge<NT>* b) {
    const Vector2 p = key(a), q = key(b);
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  for (std::size_t i = 1; i < edges.size(); ++i)
    for (std::size_t j = i; j > 0 && pole_before(*edges[j], *edges[j - 1], sign); --j) std::swap(edges[j], edges[j - 1]);
}

/// returns the orientation of the poles of a, b, c: the sign of (p_b - p_a) x (p_c - p_a)
/// times the positive |t_a| |t_b| |t_c|. Exact in NT.
template <class NT>
CGAL::Sign pole_orientation(const Exact_edge<NT>& a, const Exact_edge<NT>& b, const Exact_edge<NT>& c,
                            const Sign_test<NT>& sign) {
  const NT bc = b.vx * c.vy - b.vy * c.vx, ac = a.vx * c.vy - a.vy * c.vx, ab = a.vx * b.vy - a.vy * b.vx;
  return sign(a.abs_t * bc - b.abs_t * ac + c.abs_t * ab, Quantity::pole_orientation);
}

/// computes the vertices of the convex hull of the poles of `sorted` (sorted by
/// `sort_by_pole`), counterclockwise from the first pole, without points inside edges
/// (Andrew's monotone chain). Exact in NT.
template <class NT>
void pole_hull(const Edge_list<NT>& sorted, const Sign_test<NT>& sign, Edge_list<NT>& hull) {
  hull.clear();
  if (sorted.size() <= 2) {
    hull.assign(sorted.begin(), sorted.end());
    return;
  }
  const auto push = [&](const Exact_edge<NT>* pole, std::size_t keep) {
    while (hull.size() > keep && pole_orientation(*hull[hull.size() - 2], *hull.back(), *pole, sign) != CGAL::POSITIVE)
      hull.pop_back();
    hull.push_back(pole);
  };
  for (const Exact_edge<NT>* pole : sorted) push(pole, 1);  // lower chain
  const std::size_t lower = hull.size();
  for (std::size_t i = sorted.size() - 1; i-- > 0;) push(sorted[i], lower);  // upper chain
  hull.pop_back();  // the first pole again
}

/// A force through o in NT: a pair's F = |t_n| v_p + |t_p| v_n, or an edge through o
/// (`second` null); `along_edge`: the direction is an edge's (an edge through o, or a parallel
/// pair's), of another degree than F (see Quantity).
template <class NT>
struct Exact_force {
  NT x, y;
  const Exact_edge<NT>* first;
  const Exact_edge<NT>* second;
  bool along_edge;
};

/// returns the force through o of edges p and n with opposite moments (SPEC 2, the unifying
/// rule), F = |t_n| v_p + |t_p| v_n. For parallel edges F is a positive multiple of the
/// direction of one of them (or zero: a balanced pair), which is returned instead: an exact
/// input expression, so that forces along one edge direction are exactly parallel to each other
/// without an exact stage (fixtures' faces give many). Exact in NT.
template <class NT>
Exact_force<NT> pair_force(const Exact_edge<NT>& p, const Exact_edge<NT>& n, const Sign_test<NT>& sign) {
  Exact_force<NT> force{n.abs_t * p.vx + p.abs_t * n.vx, n.abs_t * p.vy + p.abs_t * n.vy, &p, &n, false};
  const NT cross = p.vx * n.vy - p.vy * n.vx;
  if (sign.nonzero(cross, Quantity::direction_product) || sign(cross, Quantity::direction_product) != CGAL::ZERO)
    return force;
  if (!sign.nonzero(force.x, Quantity::force_coordinate) && !sign.nonzero(force.y, Quantity::force_coordinate) &&
      sign(force.x, Quantity::force_coordinate) == CGAL::ZERO && sign(force.y, Quantity::force_coordinate) == CGAL::ZERO)
    return force;  // balanced
  const bool along_p = sign(force.x * p.vx + force.y * p.vy, Quantity::force_edge_product) == CGAL::POSITIVE;
  return {along_p ? p.vx : n.vx, along_p ? p.vy : n.vy, &p, &n, true};
}

template <class NT>
using Force_list = boost::container::small_vector<Exact_force<NT>, 32>;

/// appends the vertices of the Minkowski sum of two pole hulls (each counterclockwise from
/// its smallest pole by `pole_before`), as the forces of the pairs of poles they sum: the
/// hulls' edges are merged by direction (their cross products; parallel edges advance both).
/// The sum's vertices are among the appended points, and every appended point is a pair's
/// force, so they generate the cone of all pairs' forces. Exact in NT.
template <class NT>
void append_minkowski_vertices(const Edge_list<NT>& a, const Edge_list<NT>& b, const Sign_test<NT>& sign,
                               Force_list<NT>& forces) {
  // Edge i of a hull, from pole i to pole i + 1, times the positive |t_i| |t_i+1|.
  using Hull_edge = std::array<NT, 2>;
  const auto edges_of = [](const Edge_list<NT>& hull) {
    boost::container::small_vector<Hull_edge, 16> edges;
    if (hull.size() >= 2)
      for (std::size_t i = 0; i < hull.size(); ++i) {
        const Exact_edge<NT>&from = *hull[i], &to = *hull[(i + 1) % hull.size()];
        edges.push_back({from.abs_t * to.vx - to.abs_t * from.vx, from.abs_t * to.vy - to.abs_t * from.vy});
      }
    return edges;
  };
  const auto edges_a = edges_of(a), edges_b = edges_of(b);
  std::size_t i = 0, j = 0;
  forces.push_back(pair_force(*a[0], *b[0], sign));
  while (i < edges_a.size() || j < edges_b.size()) {
    bool advance_a = j == edges_b.size(), advance_b = i == edges_a.size();
    if (!advance_a && !advance_b) {
      const Hull_edge &ea = edges_a[i], &eb = edges_b[j];
      const CGAL::Sign turn = sign(ea[0] * eb[1] - ea[1] * eb[0], Quantity::force_product);
      advance_a = turn != CGAL::NEGATIVE;
      advance_b = turn != CGAL::POSITIVE;
    }
    i += advance_a;
    j += advance_b;
    if (i < edges_a.size() || j < edges_b.size()) forces.push_back(pair_force(*a[i % a.size()], *b[j % b.size()], sign));
  }
}

// ---- The verdict ---------------------------------------------------------------------------------

/// How a set of planar directions sits around the origin.
enum class Span { positive, boundary, open_half_plane };

/// The combinatorial outcome of the exact analysis.
struct Exact_outcome {
  bool has_positive_moment = false, has_negative_moment = false;
  bool balanced_pair = false;  // a pair cancels exactly: equilibrium by itself
  Span span = Span::open_half_plane;
  // The span's witnesses: a reference force, the most counterclockwise and the most clockwise
  // forces on either side of it, and one exactly opposite to it (absent ones not present).
  std::array<Force_record, 4> deciding;
  std::vector<CGAL::Sign> moment_signs;  // per cone edge, in the grasp's numbering
};
enum Witness { reference, most_counterclockwise, most_clockwise, opposite };

/// returns the kind of the cross or dot product of two forces through o.
template <class NT>
Quantity product_kind(const Exact_force<NT>& f, const Exact_force<NT>& g) {
  if (f.along_edge && g.along_edge) return Quantity::direction_product;
  return f.along_edge || g.along_edge ? Quantity::force_edge_product : Quantity::force_product;
}

/// decides how the (non-zero) forces sit around the origin, exactly in NT: positively
/// spanning the plane, in a closed but no open half-plane (the origin on the boundary of their
/// hull), or inside an open half-plane; returns the indices of the witnesses (-1 if absent).
/// O(n): orientation tests against the first force.
template <class NT>
std::array<int, 4> decide_span(std::span<const Exact_force<NT>> forces, const Sign_test<NT>& sign, Span& span) {
  span = Span::open_half_plane;
  std::array<int, 4> witness{-1, -1, -1, -1};
  if (forces.empty()) return witness;
  const Exact_force<NT>& f0 = forces.front();
  auto orientation = [&](const Exact_force<NT>& u, const Exact_force<NT>& v) {
    return sign(u.x * v.y - u.y * v.x, product_kind(u, v));
  };
  int left = -1, right = -1, opposite_index = -1;
  for (int i = 1; i < static_cast<int>(forces.size()); ++i) {
    const Exact_force<NT>& f = forces[i];
    const CGAL::Sign side = orientation(f0, f);
    if (side == CGAL::POSITIVE) {
      if (left < 0 || orientation(forces[left], f) == CGAL::POSITIVE) left = i;
    } else if (side == CGAL::NEGATIVE) {
      if (right < 0 || orientation(forces[right], f) == CGAL::NEGATIVE) right = i;
    } else if (opposite_index < 0 && sign(f0.x * f.x + f0.y * f.y, product_kind(f0, f)) == CGAL::NEGATIVE) {
      opposite_index = i;
    }
  }
  if (opposite_index >= 0) {
    span = (left >= 0 && right >= 0) ? Span::positive : Span::boundary;
  } else if (left >= 0 && right >= 0) {
    const CGAL::Sign gap = orientation(forces[left], forces[right]);
    span = gap == CGAL::POSITIVE ? Span::positive : gap == CGAL::ZERO ? Span::boundary : Span::open_half_plane;
  }
  witness[reference] = 0;
  witness[most_counterclockwise] = left;
  witness[most_clockwise] = right;
  witness[opposite] = opposite_index;
  return witness;
}

/// appends to `forces` the forces of candidate pairs for a quick certificate: for each of six
/// directions h, the positive and the negative edge whose rounded poles lie farthest along h,
/// so that their force is (up to rounding) the vertex of the Minkowski sum farthest along h.
/// They positively span the plane when o lies well inside the sum, as in most FC grasps with
/// many contacts. The choice is floating point (the same in every stage); the forces are exact.
template <class NT>
void append_candidate_forces(const Edge_list<NT>& positive, const Edge_list<NT>& negative,
                             const std::vector<Floating_edge>& rounded, const Sign_test<NT>& sign, Force_list<NT>& forces) {
  constexpr int count = 6;
  constexpr double c = 0.5, s = 0.8660254037844386;  // cos and sin of 60 degrees
  static constexpr std::array<std::array<double, 2>, count> along = {{{1, 0}, {c, s}, {-c, s}, {-1, 0}, {-c, -s}, {c, -s}}};
  using Choice = std::array<const Exact_edge<NT>*, count>;
  const auto farthest = [&](const Edge_list<NT>& edges) {
    Choice best;
    best.fill(edges.front());
    std::array<double, count> value;
    value.fill(-std::numeric_limits<double>::infinity());
    for (const Exact_edge<NT>* edge : edges) {
      const Vector2 pole = rounded[edge->index].pole;
      for (int k = 0; k < count; ++k) {
        const double extent = along[k][0] * pole.x() + along[k][1] * pole.y();
        if (extent > value[k]) {
          value[k] = extent;
          best[k] = edge;
        }
      }
    }
    return best;
  };
  const Choice p = farthest(positive), n = farthest(negative);
  for (int k = 0; k < count; ++k) {
    bool repeated = false;
    for (int l = 0; l < k; ++l) repeated |= p[l] == p[k] && n[l] == n[k];
    if (!repeated) forces.push_back(pair_force(*p[k], *n[k], sign));
  }
}

/// removes the zero forces from `forces[first...]` and returns whether there were any: a zero
/// pair force is a balanced pair (two edges on one line in opposite senses). Exact in NT.
template <class NT>
bool remove_zero_forces(Force_list<NT>& forces, std::size_t first, const Sign_test<NT>& sign) {
  const auto is_zero = [&](const Exact_force<NT>& f) {
    if (sign.nonzero(f.x, Quantity::force_coordinate) || sign.nonzero(f.y, Quantity::force_coordinate)) return false;
    return sign(f.x, Quantity::force_coordinate) == CGAL::ZERO && sign(f.y, Quantity::force_coordinate) == CGAL::ZERO;
  };
  const auto zeros = std::remove_if(forces.begin() + static_cast<std::ptrdiff_t>(first), forces.end(), is_zero);
  const bool any = zeros != forces.end();
  forces.erase(zeros, forces.end());
  return any;
}

/// Grasps with at most this many pairs of cone edges with opposite moments have them all
/// listed (cheaper than the Minkowski sum's machinery for small grasps: 6 frictional contacts).
constexpr std::size_t listed_pairs = 36;

/// The exact part of the test in number type NT (SPEC 2 Steps I and II and the verdict);
/// `rounded()` returns the edges in floating point, whose rounded poles only order them.
template <class NT, class Rounded>
void analyse(const std::vector<Contact_2>& contacts, const Vector2& origin, const Rounded& rounded,
             const Sign_test<NT>& sign, Exact_outcome& outcome) {
  // Step I: the cone edges' moments about o.
  std::size_t edge_count = 0;
  for (const Contact_2& contact : contacts) edge_count += contact.mu == 0.0 ? 1 : 2;
  boost::container::small_vector<Exact_edge<NT>, 16> edges;
  edges.reserve(edge_count);
  std::array<Exact_edge<NT>, 2> cone;
  for (const Contact_2& contact : contacts)
    for (int side = 0, count = make_cone_edges<NT>(contact, origin, sign, cone); side < count; ++side) {
      edges.push_back(std::move(cone[side]));
      edges.back().index = static_cast<int>(edges.size()) - 1;
    }
  Edge_list<NT> positive, negative;
  Force_list<NT> forces;  // forces through o generating the cone of all of them
  outcome.moment_signs.resize(edges.size());
  for (const Exact_edge<NT>& edge : edges) {
    outcome.moment_signs[edge.index] = edge.moment_sign;
    if (edge.moment_sign == CGAL::POSITIVE) positive.push_back(&edge);
    if (edge.moment_sign == CGAL::NEGATIVE) negative.push_back(&edge);
    if (edge.moment_sign == CGAL::ZERO) forces.push_back({edge.vx, edge.vy, &edge, nullptr, true});  // through o
  }
  outcome.has_positive_moment = !positive.empty();
  outcome.has_negative_moment = !negative.empty();

  // Step II. Few pairs (small grasps) are all listed. Else without listing the pairs: a quick
  // certificate first (candidate pairs that, with the edges through o, positively span the
  // plane); failing it, the vertices of the Minkowski sum of the pole hulls, which generate
  // the cone of all pairs' forces.
  outcome.balanced_pair = false;
  std::array<int, 4> witness{};
  bool decided = false;
  if (!positive.empty() && !negative.empty() && positive.size() * negative.size() <= listed_pairs) {
    const std::size_t first_pair = forces.size();
    for (const Exact_edge<NT>* p : positive)
      for (const Exact_edge<NT>* n : negative) forces.push_back(pair_force(*p, *n, sign));
    outcome.balanced_pair = remove_zero_forces(forces, first_pair, sign);
  } else if (!positive.empty() && !negative.empty()) {
    const std::size_t first_pair = forces.size();
    append_candidate_forces(positive, negative, rounded(), sign, forces);
    outcome.balanced_pair = remove_zero_forces(forces, first_pair, sign);
    witness = decide_span<NT>({forces.data(), forces.size()}, sign, outcome.span);
    decided = outcome.span == Span::positive;
    if (!decided) {
      forces.erase(forces.begin() + static_cast<std::ptrdiff_t>(first_pair), forces.end());
      sort_by_pole(positive, rounded(), sign);
      sort_by_pole(negative, rounded(), sign);
      Edge_list<NT> positive_hull, negative_hull;
      pole_hull(positive, sign, positive_hull);
      pole_hull(negative, sign, negative_hull);
      append_minkowski_vertices(positive_hull, negative_hull, sign, forces);
      outcome.balanced_pair |= remove_zero_forces(forces, first_pair, sign);
    }
  }
  if (!decided) witness = decide_span<NT>({forces.data(), forces.size()}, sign, outcome.span);

  // The witnesses, with their configurations.
  for (int role = 0; role < 4; ++role) {
    Force_record& record = outcome.deciding[role];
    record = {};
    if (witness[role] < 0) continue;
    const Exact_force<NT>& force = forces[witness[role]];
    record = force.second ? opposite_pair_record(*force.first, *force.second, sign)
                          : Force_record{force.first->index, -1, Pair_configuration::edge_through_origin};
  }
}

/// The static filter's analysis of a small grasp in one pass over plain arrays (the hot loop
/// of the planar synthesis decides 3 to 5 contacts): at most 12 cone edges, none through o,
/// and at most `listed_pairs` pairs with opposite moments, none possibly parallel. It follows
/// `analyse<double>` step by step — the same forces in the same order, the same sign tests
/// against the same bounds, so the same witnesses — without its containers, and fills the
/// floating-point edges (the same doubles as `floating_edges`, with their unit directions when
/// `with_units`: what a certificate or Q_G needs) on the way. Returns false, with
/// `floating` unset, as soon as a sign is uncertain, a moment is too small for its rounded
/// value (`accurate_bits`) or the grasp is outside those limits: the general chain decides
/// then. Exact when it returns true.
bool analyse_few(const Grasp_2& grasp, const Static_bounds& bounds, bool with_units, Exact_outcome& outcome,
                 Floating_grasp& floating) {
  constexpr int few_edges = 12, few_pairs = static_cast<int>(listed_pairs);
  const auto bound = [&](Quantity quantity) { return bounds[static_cast<int>(quantity)]; };
  const double inaccurate = accurate_bits * bound(Quantity::moment);
  const double parallel_bound = bound(Quantity::direction_product), force_bound = bound(Quantity::force_coordinate);
  const double product_bound = bound(Quantity::force_product);
  int edge_count = 0;
  for (const Contact_2& contact : grasp.contacts) edge_count += contact.mu == 0.0 ? 1 : 2;
  if (edge_count > few_edges) return false;
  floating.grasp = nullptr;
  floating.bounds = bounds;
  std::vector<Floating_edge>& edges = floating.edges;
  edges.resize(static_cast<std::size_t>(edge_count));
  outcome.moment_signs.resize(static_cast<std::size_t>(edge_count));
  std::array<int, few_edges> positive, negative;
  int positives = 0, negatives = 0, index = 0;
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {  // Step I
    const Contact_2& contact = grasp.contacts[i];
    const Vector2 r = contact.point - grasp.origin;
    const Planar_cone_scale scale = planar_cone_scale(contact);
    const Cone_edges_2 cone = cone_edges(contact, scale);
    Cone_edges_2 unit{{Vector2::Zero(), Vector2::Zero()}, cone.count};  // (zero: set later if needed)
    if (with_units) unit = unit_cone_edges(contact, scale, cone);
    for (int side = 0; side < cone.count; ++side, ++index) {
      const Vector2& v = cone.edges[side];
      const double t = r.x() * v.y() - r.y() * v.x(), abs_t = std::abs(t);
      if (!(abs_t > inaccurate)) return false;  // (above the moment's bound too)
      const bool is_positive = t > 0.0;
      edges[index] = {v, Vector2::Zero(), unit.edges[side], abs_t, CGAL::ZERO, static_cast<int>(i), side};
      outcome.moment_signs[index] = is_positive ? CGAL::POSITIVE : CGAL::NEGATIVE;
      positive[positives] = negative[negatives] = index;  // (branch-free)
      positives += is_positive;
      negatives += !is_positive;
    }
  }
  outcome.has_positive_moment = positives > 0;
  outcome.has_negative_moment = negatives > 0;
  outcome.balanced_pair = false;
  outcome.span = Span::open_half_plane;
  outcome.deciding.fill({});
  if (positives * negatives > few_pairs) return false;
  // Step II: every pair's force |t_n| v_p + |t_p| v_n, certainly not parallel (b) and not zero.
  struct Pair_force {
    Vector2 force;
    int first, second;
  };
  std::array<Pair_force, few_pairs> forces;
  int count = 0;
  for (int a = 0; a < positives; ++a) {
    const Floating_edge& p = edges[positive[a]];
    const double px = p.direction.x(), py = p.direction.y(), pt = p.abs_moment;
    for (int b = 0; b < negatives; ++b) {
      const Floating_edge& n = edges[negative[b]];
      const double nx = n.direction.x(), ny = n.direction.y(), nt = n.abs_moment;
      const double fx = nt * px + pt * nx, fy = nt * py + pt * ny;
      if (!(std::abs(px * ny - py * nx) > parallel_bound) || !(std::abs(fx) > force_bound || std::abs(fy) > force_bound))
        return false;
      forces[count++] = {Vector2(fx, fy), positive[a], negative[b]};
    }
  }
  // How they sit around o (`decide_span`: certain signs are never zero, so no force is found
  // opposite to the first and the gap between the extreme ones is not zero).
  bool certain = true;
  const auto orientation = [&](const Vector2& u, const Vector2& v) {
    const double value = cross(u, v);
    certain &= std::abs(value) > product_bound;
    return value > 0.0;
  };
  int left = -1, right = -1;
  for (int i = 1; i < count; ++i) {
    if (orientation(forces[0].force, forces[i].force)) {
      if (left < 0 || orientation(forces[left].force, forces[i].force)) left = i;
    } else if (right < 0 || !orientation(forces[right].force, forces[i].force)) {
      right = i;
    }
  }
  if (left >= 0 && right >= 0)
    outcome.span = orientation(forces[left].force, forces[right].force) ? Span::positive : Span::open_half_plane;
  if (!certain) return false;
  const auto record = [&](int i) {
    return Force_record{std::min(forces[i].first, forces[i].second), std::max(forces[i].first, forces[i].second),
                        Pair_configuration::b_concurrent_origin_between};
  };
  if (count > 0) outcome.deciding[reference] = record(0);
  if (left >= 0) outcome.deciding[most_counterclockwise] = record(left);
  if (right >= 0) outcome.deciding[most_clockwise] = record(right);
  floating.grasp = &grasp;
  return true;
}

/// runs the analysis with filtered arithmetic from stage `first` (run_filtered); returns the
/// stage that decided. `with_units`: the floating-point edges will be wanted with their unit
/// directions. Exact.
Geometric_arithmetic analyse_exactly(const Grasp_2& grasp, Floating_grasp& floating, Geometric_arithmetic first,
                                     const std::optional<Static_bounds>& bounds, bool with_units, Exact_outcome& outcome) {
  if (first == Geometric_arithmetic::static_filter && bounds && analyse_few(grasp, *bounds, with_units, outcome, floating))
    return Geometric_arithmetic::static_filter;
  Geometric_arithmetic decided_by = first;
  const auto rounded = [&]() -> const std::vector<Floating_edge>& {
    if (floating.grasp != &grasp) {
      // (The same doubles in every stage: intervals round upwards, these to nearest.)
      const CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
      floating_edges(grasp, bounds, true, floating);
    }
    return floating.edges;
  };
  run_filtered(
      [&]<class NT>(const Sign_test<NT>& sign) {
        analyse<NT>(grasp.contacts, grasp.origin, rounded, sign, outcome);
        return 0;
      },
      first, bounds, &decided_by);
  return decided_by;
}

// ---- Floating point: the forces' magnitudes, Q_G's polygon, the certificate ------------------

/// returns the exact direction of the force |t_k| v_j + |t_j| v_k of edges j and k, rounded
/// (after exact scaling by powers of 2 if it is below or above the doubles' range). Zero for a
/// balanced pair.
[[gnu::noinline]] Vector2 exact_pair_direction(const Floating_grasp& floating, int j, int k) {
  using NT = CGAL::Mpzf;
  const Sign_test<NT> sign;
  const Grasp_2& grasp = *floating.grasp;
  const Floating_edge &a = floating.edges[j], &b = floating.edges[k];
  const Exact_edge<NT> ej = make_cone_edge<NT>(grasp.contacts[a.contact], a.side, grasp.origin, sign);
  const Exact_edge<NT> ek = make_cone_edge<NT>(grasp.contacts[b.contact], b.side, grasp.origin, sign);
  NT x = ek.abs_t * ej.vx + ej.abs_t * ek.vx, y = ek.abs_t * ej.vy + ej.abs_t * ek.vy;
  for (int scaled = 0;; ++scaled) {
    const Vector2 direction(CGAL::to_double(x), CGAL::to_double(y));
    const double largest = direction.cwiseAbs().maxCoeff();  // (+inf when it overflows)
    if ((largest > 0x1p-900 && largest < 0x1p900) || scaled == 3 || (CGAL::is_zero(x) && CGAL::is_zero(y)))
      return direction;
    const NT factor(largest < 1.0 ? 0x1p1000 : 0x1p-1000);
    x = x * factor;
    y = y * factor;
  }
}

/// returns the direction of the force |t_k| v_j + |t_j| v_k of edges j and k, rounded; exact,
/// rounded, if the rounded one is inaccurate (`accurate_bits`). Floating point.
inline Vector2 pair_direction(const Floating_grasp& floating, int j, int k) {
  const Floating_edge &a = floating.edges[j], &b = floating.edges[k];
  const Vector2 direction = b.abs_moment * a.direction + a.abs_moment * b.direction;
  const double inaccurate = floating.bounds ? accurate_bits * (*floating.bounds)[static_cast<int>(Quantity::force_coordinate)]
                                            : std::numeric_limits<double>::infinity();
  if (std::abs(direction.x()) > inaccurate || std::abs(direction.y()) > inaccurate) [[likely]]
    return direction;
  return exact_pair_direction(floating, j, k);
}

/// returns the direction of a recorded force: the edge's for a single edge, else the pair's
/// (`pair_direction`). Floating point.
Vector2 force_direction(const Floating_grasp& floating, const Force_record& record) {
  if (record.second < 0) return floating.edges[record.first].direction;
  return pair_direction(floating, record.first, record.second);
}

/// returns the tip of the force through o of edges j and k as in case (b): (u_j . d + u_k . d) d
/// with d the unit direction of their force (`pair_direction`), without the square root.
/// Floating point.
inline Vector2 concurrent_tip(const Floating_grasp& floating, int j, int k) {
  Vector2 direction = pair_direction(floating, j, k);
  double square = direction.squaredNorm();
  if (!(square > 1e-280 && square < 1e280)) [[unlikely]] {  // brought to unit size first
    direction /= direction.cwiseAbs().maxCoeff();
    square = direction.squaredNorm();
  }
  return ((floating.edges[j].unit + floating.edges[k].unit).dot(direction) / square) * direction;
}

/// returns the force through o with the thesis's magnitude (unit edges, SPEC 2 table).
/// Floating point.
Vector2 thesis_force(const Floating_grasp& floating, const Force_record& record) {
  const std::vector<Floating_edge>& edges = floating.edges;
  switch (record.configuration) {
    case Pair_configuration::edge_through_origin: return edges[record.first].unit;
    case Pair_configuration::c_parallel_same_sense:
    case Pair_configuration::e_collinear_same_sense: return edges[record.first].unit + edges[record.second].unit;
    case Pair_configuration::d_parallel_opposite_outside: return edges[record.along].unit;
    default: return concurrent_tip(floating, record.first, record.second);
  }
}

/// returns whether two edges are the same expression (the same normal, mu and side): then
/// they are exactly parallel in the same sense, with no arithmetic.
bool same_expression(const Floating_grasp& floating, const Floating_edge& a, const Floating_edge& b) {
  const Contact_2 &p = floating.grasp->contacts[a.contact], &q = floating.grasp->contacts[b.contact];
  return a.side == b.side && p.mu == q.mu && p.normal == q.normal;
}

/// returns the record of the pair of edges j, k with strictly opposite moments (SPEC 2
/// table), exact: the static bound settles edges that are certainly not parallel (b), equal
/// expressions are parallel in one sense (c), and the filter chain decides the rest.
Force_record opposite_pair(const Floating_grasp& floating, int j, int k) {
  const Floating_edge &a = floating.edges[j], &b = floating.edges[k];
  const std::optional<Static_bounds>& bounds = floating.bounds;
  if (bounds && std::abs(cross(a.direction, b.direction)) > (*bounds)[static_cast<int>(Quantity::direction_product)])
    return {std::min(j, k), std::max(j, k), Pair_configuration::b_concurrent_origin_between};
  if (same_expression(floating, a, b)) return {std::min(j, k), std::max(j, k), Pair_configuration::c_parallel_same_sense};
  const Grasp_2& grasp = *floating.grasp;
  return run_filtered([&]<class NT>(const Sign_test<NT>& sign) {
    Exact_edge<NT> ej = make_cone_edge<NT>(grasp.contacts[a.contact], a.side, grasp.origin, sign);
    Exact_edge<NT> ek = make_cone_edge<NT>(grasp.contacts[b.contact], b.side, grasp.origin, sign);
    ej.index = j;
    ek.index = k;
    return opposite_pair_record(ej, ek, sign);
  });
}

/// returns the configuration of two edges through o (a, e or f), exact as `opposite_pair`.
Pair_configuration through_origin_pair(const Floating_grasp& floating, int j, int k) {
  const Floating_edge &a = floating.edges[j], &b = floating.edges[k];
  const std::optional<Static_bounds>& bounds = floating.bounds;
  if (bounds && std::abs(cross(a.direction, b.direction)) > (*bounds)[static_cast<int>(Quantity::direction_product)])
    return Pair_configuration::a_concurrent_at_origin;
  if (same_expression(floating, a, b)) return Pair_configuration::e_collinear_same_sense;
  const Grasp_2& grasp = *floating.grasp;
  return run_filtered([&]<class NT>(const Sign_test<NT>& sign) {
    return classify_through_origin(make_cone_edge<NT>(grasp.contacts[a.contact], a.side, grasp.origin, sign),
                                   make_cone_edge<NT>(grasp.contacts[b.contact], b.side, grasp.origin, sign), sign);
  });
}

/// returns the orientation of (a, b, c) by CGAL's filtered predicate. Exact.
[[gnu::noinline]] CGAL::Orientation exact_orientation(const Vector2& a, const Vector2& b, const Vector2& c) {
  if (a == b || b == c || c == a) return CGAL::COLLINEAR;  // repeated forces: common in fixtures
  using Point = CGAL::Epick::Point_2;
  return CGAL::Epick().orientation_2_object()(Point(a.x(), a.y()), Point(b.x(), b.y()), Point(c.x(), c.y()));
}

/// The orientation predicate of a point set with coordinates at most M in magnitude, by a
/// static filter: the rounded (b - a) x (c - a) is within 33 u M^2 of the exact value (three
/// roundings per product of two differences of at most 2M, one for their difference; u =
/// 2^-53), so a larger value has the exact sign, and a smaller one goes to CGAL. Exact.
class Orientation_2 {
 public:
  explicit Orientation_2(double largest_coordinate) {
    const double m = largest_coordinate;
    m_bound = m > 0x1p-400 ? 34.0 * 0x1p-53 * m * m : std::numeric_limits<double>::infinity();
  }
  CGAL::Orientation operator()(const Vector2& a, const Vector2& b, const Vector2& c) const {
    const double determinant = cross(b - a, c - a);
    if (!(std::abs(determinant) > m_bound)) [[unlikely]] return exact_orientation(a, b, c);
    return determinant > 0.0 ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN;
  }

 private:
  double m_bound;  // above the largest rounding error of the determinant (underflow included)
};

/// The tip of a force through o (thesis magnitude) and where the force comes from.
struct Tip {
  Vector2 point;
  Force_record source;
};

/// returns a function of a non-zero vector's angle in [0, 2 pi), increasing, with values in
/// [0, 4] (4 only by rounding, just below the positive x axis). Rounded: within 8 u (u =
/// 2^-53) of the exact function 1 - x / (|x| + |y|) (y >= 0) or 3 + x / (|x| + |y|), whose
/// order on directions is that of the angle. (Derivation, first order: the sum |x| + |y| of
/// exact terms rounds once (relative u), the quotient once (u), so the quotient, at most 1,
/// is within 2 u; 1 - q or 3 + q, at most 4, rounds by at most half an ulp of 4, 4 u: 6 u in
/// all; the margin covers O(u^2). Subnormal inputs: the sum and the quotient still round at
/// most once each, the quotient relatively.)
double pseudo_angle(const Vector2& v) {
  const double x = v.x() / (std::abs(v.x()) + std::abs(v.y()));
  return v.y() >= 0.0 ? 1.0 - x : 3.0 + x;
}

/// returns whether p's direction comes before q's in angle about o (from the positive x axis
/// counterclockwise), the nearer first on one ray, for pseudo-angles too close to tell. Exact.
[[gnu::noinline]] bool exactly_angle_before(const Vector2& p, const Vector2& q) {
  const CGAL::Orientation turn = exact_orientation(Vector2::Zero(), p, q);
  if (turn != CGAL::COLLINEAR) return turn == CGAL::LEFT_TURN;
  // (Close pseudo-angles: on one ray, not opposite; q = lambda p with lambda > 0.)
  return std::abs(p.x()) < std::abs(q.x()) || (std::abs(p.x()) == std::abs(q.x()) && std::abs(p.y()) < std::abs(q.y()));
}

/// returns the unit direction of pseudo-angle `key` in [0, 4] (the inverse of
/// `pseudo_angle`), rounded.
Vector2 direction_of_pseudo_angle(double key) {
  const double x = key <= 2.0 ? 1.0 - key : key - 3.0;
  return Vector2(x, (key <= 2.0 ? 1.0 : -1.0) * (1.0 - std::abs(x))).normalized();
}

/// The unit directions of the pseudo-angles 4 i / 2^12, i = 0 ... 2^12 - 1 (sector ends).
constexpr std::size_t tabulated_directions = std::size_t{1} << 12;
const std::array<Vector2, tabulated_directions>& direction_table() {
  static const std::array<Vector2, tabulated_directions> table = [] {
    std::array<Vector2, tabulated_directions> directions;
    for (std::size_t i = 0; i < tabulated_directions; ++i)
      directions[i] = direction_of_pseudo_angle(4.0 * static_cast<double>(i) / static_cast<double>(tabulated_directions));
    return directions;
  }();
  return table;
}

/// The convex hull of the tips of forces through o, with exact orientations (nearly
/// coincident forces, which grasps produce, defeat rounded ones): the hull of the doubles.
/// Tips are collected, and `merge` builds the hull of the vertices and the collected tips:
/// by Andrew's monotone chain until o is strictly inside, then by Graham's scan about o, the
/// collected tips sorted by angle first (the vertices are already in angular order; the sort
/// compares rounded pseudo-angles, exactly where they are too close to tell). Once o is
/// inside, the directions about o are cut into sectors of equal pseudo-angle, about one per
/// vertex, each with the hull edges whose directions meet it and a lower bound of the hull's
/// extent over its directions: `contains` certifies a tip by the bound or by the lines of
/// those edges, in constant time (no search), and the walks over pairs skip and stop by the
/// bounds. Both are those of the hull at the last merge, which the hull only outgrows, so
/// they stay valid between merges. (CGAL's hull functions allocate on every call, which the
/// hot loop cannot afford.)
class Tip_hull {
 public:
  void clear() {
    m_hull.clear();
    m_keys.clear();
    m_pending.clear();
    m_pending_keys.clear();
    m_inside = m_sectors_valid = false;
    m_radius_squared = 0.0;
  }
  /// collects a tip for the next merge unless the hull certainly contains it; `outside`:
  /// `contains` is known to be false for it.
  void add(const Tip& tip, bool outside = false) {
    const double key = pseudo_angle(tip.point);
    if (!outside && contains(tip.point, key)) return;
    add_outside(tip, key);
  }
  /// collects a tip of pseudo-angle `key` for the next merge.
  void add_outside(const Tip& tip, double key) {
    m_pending.push_back(tip);
    m_pending_keys.push_back(key);
  }
  /// returns whether collected tips need their pseudo-angles (o is strictly inside: merges
  /// sort by angle).
  bool keyed() const { return m_inside; }
  /// returns the number of tips collected since the last merge.
  std::size_t pending() const { return m_pending.size(); }
  /// returns the number of vertices (at the last merge).
  std::size_t size() const { return m_hull.size(); }
  /// returns the square of a radius r such that the disc |x| < r lies inside the hull (0
  /// until o is strictly inside).
  double radius_squared() const { return m_radius_squared; }
  /// returns the number of sectors, a power of 2 (0 until o is strictly inside).
  int sectors() const { return m_sectors_valid ? static_cast<int>(m_low.size()) : 0; }
  /// returns the sector of a pseudo-angle in [0, 4] (the last for NaN). \pre `sectors() > 0`.
  int sector(double pseudo_angle) const {
    const double scaled = pseudo_angle * m_scale;
    const int last = static_cast<int>(m_low.size()) - 1;
    return scaled < last ? static_cast<int>(scaled) : last;  // (scaled >= 0)
  }
  /// returns a lower bound of the square of the hull's extent from o over the directions of
  /// sector k (modulo the number of sectors). \pre `sectors() > 0`.
  double extent_squared(int k) const { return m_low[static_cast<std::size_t>(k) & (m_low.size() - 1)]; }
  /// returns the smallest bound over `steps + 1` consecutive sectors counterclockwise from
  /// sector k (over all of them for `steps >= sectors() - 1`). \pre `sectors() > 0`.
  double extent_squared_over(int k, int steps) const {
    double bound = extent_squared(k);
    for (int i = 1, last = std::min(steps, sectors() - 1); i <= last; ++i) bound = std::min(bound, extent_squared(k + i));
    return bound;
  }
  /// returns the number of sectors counterclockwise from that of pseudo-angle `from` to that
  /// of `to`, a full turn more when `to` is nearly a turn past `from`. \pre `sectors() > 0`.
  int steps_between(double from, double to) const {
    const int count = sectors();
    int steps = (sector(to) - sector(from)) & (count - 1);
    const double turn = to >= from ? to - from : to - from + 4.0;
    if (turn * m_scale > steps + 2) steps += count;
    return steps;
  }
  /// returns whether the hull certainly contains `point` (it is then no new vertex): inside the
  /// disc or the bound of its sector, or strictly inside the line of every hull edge that
  /// meets its sector, by more than the rounding of the orientation (coordinates at most 2;
  /// the bound of `Orientation_2`). False until o is strictly inside, and for NaN.
  bool contains(const Vector2& point) const { return contains(point, pseudo_angle(point)); }
  /// `contains` for a point of pseudo-angle `key`.
  bool contains(const Vector2& point, double key) const {
    if (!m_sectors_valid) return false;
    const double square = point.squaredNorm();
    if (square < m_radius_squared) return true;
    const std::size_t k = static_cast<std::size_t>(sector(key));
    if (square < m_low[k]) return true;
    constexpr double bound = 34.0 * 0x1p-53 * 4.5;
    const std::size_t n = m_hull.size();
    std::size_t e = m_first[k];
    for (std::uint32_t count = m_count[k]; count > 0; --count) {
      const std::size_t next = e + 1 == n ? 0 : e + 1;
      const Vector2 &a = m_hull[e].point, &b = m_hull[next].point;
      if (!(cross(b - a, point - a) > bound)) return false;
      e = next;
    }
    return true;
  }
  /// builds the hull of the vertices and the collected tips (see the class comment) and, when
  /// o is strictly inside and `with_sectors`, the sectors.
  void merge(bool with_sectors = true) {
    if (m_pending.empty() && (m_sectors_valid || (m_inside && !with_sectors))) return;
    if (m_inside) {
      merge_about_origin();
    } else {
      build_monotone_chain();
      m_inside = origin_strictly_inside();
      if (m_inside) start_at_first_direction();
    }
    m_sectors_valid = with_sectors && m_inside && set_up_sectors();
  }
  /// returns the hull's vertices, counterclockwise from the lexicographically smallest, and
  /// leaves the hull without its angular order (clear it before reuse).
  const std::vector<Tip>& vertices() {
    merge(false);
    const auto lowest = std::min_element(m_hull.begin(), m_hull.end(), [](const Tip& a, const Tip& b) {
      return a.point.x() < b.point.x() || (a.point.x() == b.point.x() && a.point.y() < b.point.y());
    });
    std::rotate(m_hull.begin(), lowest, m_hull.end());
    m_keys.clear();
    m_inside = m_sectors_valid = false;
    m_radius_squared = 0.0;
    return m_hull;
  }

 private:
  /// replaces the vertices by the hull of them and the collected tips, counterclockwise from
  /// the lexicographically smallest: the points are split by the line through the leftmost and
  /// rightmost ones (those on it are no vertices), each side is sorted by x, and one scan goes
  /// round (Andrew's monotone chain); the sorts move indices, not tips.
  void build_monotone_chain() {
    m_pending_keys.clear();
    std::vector<Tip>& points = m_pending;
    points.insert(points.end(), m_hull.begin(), m_hull.end());
    m_hull.clear();
    const std::uint32_t n = static_cast<std::uint32_t>(points.size());
    if (n == 0) return;
    const auto before = [&](std::uint32_t a, std::uint32_t b) {
      const Vector2 &p = points[a].point, &q = points[b].point;
      return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
    };
    std::uint32_t left = 0, right = 0;
    for (std::uint32_t i = 1; i < n; ++i) {
      left = before(i, left) ? i : left;
      right = before(right, i) ? i : right;
    }
    m_below.clear();
    m_above.clear();
    for (std::uint32_t i = 0; i < n; ++i) {
      if (i == left || i == right) continue;
      const CGAL::Orientation side = m_orientation(points[left].point, points[right].point, points[i].point);
      if (side == CGAL::RIGHT_TURN) m_below.push_back(i);
      if (side == CGAL::LEFT_TURN) m_above.push_back(i);
    }
    std::sort(m_below.begin(), m_below.end(), before);
    std::sort(m_above.begin(), m_above.end(), [&](std::uint32_t a, std::uint32_t b) { return before(b, a); });
    const auto push = [&](std::uint32_t i) {
      while (m_hull.size() >= 2 &&
             m_orientation(m_hull[m_hull.size() - 2].point, m_hull.back().point, points[i].point) != CGAL::LEFT_TURN)
        m_hull.pop_back();
      m_hull.push_back(points[i]);
    };
    push(left);
    for (const std::uint32_t i : m_below) push(i);
    if (right != left) push(right);
    for (const std::uint32_t i : m_above) push(i);
    if (right != left) push(left);
    if (m_hull.size() > 1) m_hull.pop_back();  // the first point again
    points.clear();
  }
  /// returns whether o is strictly inside the hull (counterclockwise vertices). Exact.
  bool origin_strictly_inside() const {
    const std::size_t n = m_hull.size();
    if (n < 3) return false;
    for (std::size_t i = 0; i < n; ++i)
      if (m_orientation(Vector2::Zero(), m_hull[i].point, m_hull[i + 1 == n ? 0 : i + 1].point) != CGAL::LEFT_TURN)
        return false;
    return true;
  }
  /// rotates the (counterclockwise) vertices to start at the first direction from the positive
  /// x axis and sets their keys. \pre o strictly inside.
  void start_at_first_direction() {
    m_keys.clear();
    for (const Tip& tip : m_hull) m_keys.push_back(pseudo_angle(tip.point));
    std::size_t first = 0;
    for (std::size_t i = 1; i < m_hull.size(); ++i)
      if (before(m_keys[i], m_hull[i].point, m_keys[first], m_hull[first].point)) first = i;
    std::rotate(m_hull.begin(), m_hull.begin() + static_cast<std::ptrdiff_t>(first), m_hull.end());
    std::rotate(m_keys.begin(), m_keys.begin() + static_cast<std::ptrdiff_t>(first), m_keys.end());
  }
  /// returns whether the direction of p (pseudo-angle a) comes before that of q (pseudo-angle
  /// b) about o, the nearer first on one ray: by the rounded pseudo-angles where they differ by
  /// more than their rounding (2^-48 is above twice 8 u), else exactly. Exact (a strict weak
  /// order: equal points are equivalent). \pre neither point is o.
  static bool before(double a, const Vector2& p, double b, const Vector2& q) {
    constexpr double tell = 0x1p-48;
    if (a < b - tell) return true;
    if (a > b + tell) return false;
    return exactly_angle_before(p, q);
  }
  /// sorts the indices `m_order` of tips of `m_pending` by angle (`before`, keys in
  /// `m_pending_keys`): few by insertion; else by bucket of pseudo-angle (a counting sort,
  /// about one bucket per tip) and then by insertion, which moves only indices within a bucket
  /// or misplaced by rounding; if that turns out long (many tips in one bucket), by std::sort.
  void sort_by_angle() {
    const std::size_t n = m_order.size();
    if (n <= 32 && insertion_sort(n * n)) return;
    const std::size_t buckets = std::min<std::size_t>(std::bit_ceil(n), std::size_t{1} << 16);
    const double scale = static_cast<double>(buckets) / 4.0, last = static_cast<double>(buckets - 1);
    m_bucket_starts.assign(buckets + 1, 0);
    m_buckets.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double scaled = m_pending_keys[i] * scale;  // (the keys are not NaN)
      m_buckets[i] = static_cast<std::uint32_t>(scaled < last ? scaled : last);
      ++m_bucket_starts[m_buckets[i] + 1];
    }
    for (std::size_t b = 0; b < buckets; ++b) m_bucket_starts[b + 1] += m_bucket_starts[b];
    for (std::uint32_t i = 0; i < n; ++i) m_order[m_bucket_starts[m_buckets[i]]++] = i;
    if (insertion_sort(8 * n + 64)) return;
    std::sort(m_order.begin(), m_order.end(), [&](std::uint32_t i, std::uint32_t j) {
      return before(m_pending_keys[i], m_pending[i].point, m_pending_keys[j], m_pending[j].point);
    });
  }
  /// sorts `m_order` by angle by insertion, unless that takes more than `budget` moves (then
  /// returns false, the indices permuted).
  bool insertion_sort(std::size_t budget) {
    std::uint32_t* order = m_order.data();
    const std::size_t n = m_order.size();
    std::size_t moves = 0;
    for (std::size_t i = 1; i < n; ++i) {
      const std::uint32_t moving = order[i];
      const double key = m_pending_keys[moving];
      if (key > m_pending_keys[order[i - 1]] + 0x1p-47) continue;  // (the common case, as `before`)
      const Vector2& point = m_pending[moving].point;
      std::size_t j = i;
      for (; j > 0 && before(key, point, m_pending_keys[order[j - 1]], m_pending[order[j - 1]].point); --j)
        order[j] = order[j - 1];
      order[j] = moving;
      moves += i - j;
      if (moves > budget) return false;
    }
    return true;
  }
  /// replaces the vertices by the hull of them and the collected tips, in angular order from
  /// the first direction after the positive x axis: the collected tips are sorted by angle
  /// and merged with the vertices, and Graham's scan goes round o from the lexicographically
  /// largest point (a vertex), keeping left turns only. \pre o strictly inside the vertices.
  void merge_about_origin() {
    // The collected tips (o itself, or NaN, is no vertex).
    std::size_t kept = 0;
    for (std::size_t i = 0; i < m_pending.size(); ++i) {
      if (!(m_pending_keys[i] == m_pending_keys[i])) continue;
      m_pending[kept] = m_pending[i];
      m_pending_keys[kept++] = m_pending_keys[i];
    }
    m_pending.resize(kept);
    m_pending_keys.resize(kept);
    m_order.resize(kept);
    for (std::size_t i = 0; i < kept; ++i) m_order[i] = static_cast<std::uint32_t>(i);
    sort_by_angle();
    // The sequence: the sorted tips and the vertices, merged in angular order (the vertices
    // numbered after the tips).
    const std::size_t vertices = m_hull.size(), total = kept + vertices;
    m_sequence.resize(total);
    std::size_t lexicographic_largest = 0;
    for (std::size_t s = 0, t = 0, v = 0; s < total; ++s) {
      const bool vertex = t == kept || (v < vertices && !before(m_pending_keys[m_order[t]], m_pending[m_order[t]].point,
                                                                m_keys[v], m_hull[v].point));
      Sequence_point& point = m_sequence[s];
      if (vertex) {
        point = {m_hull[v].point, m_keys[v], static_cast<std::uint32_t>(kept + v)};
        ++v;
      } else {
        point = {m_pending[m_order[t]].point, m_pending_keys[m_order[t]], m_order[t]};
        ++t;
      }
      const Vector2& largest = m_sequence[lexicographic_largest].point;
      if (point.point.x() > largest.x() || (point.point.x() == largest.x() && point.point.y() > largest.y()))
        lexicographic_largest = s;
    }
    // Graham's scan about o (positions in the sequence, cyclically from the largest, a vertex).
    const std::uint32_t start = static_cast<std::uint32_t>(lexicographic_largest);
    m_stack.resize(total + 1);
    std::uint32_t* stack = m_stack.data();
    std::size_t top = 0;  // the stack's size
    stack[top++] = start;
    for (std::size_t step = 1; step <= total; ++step) {
      const std::uint32_t s = static_cast<std::uint32_t>(start + step < total ? start + step : start + step - total);
      const Vector2& point = m_sequence[s].point;
      while (top >= 2 &&
             m_orientation(m_sequence[stack[top - 2]].point, m_sequence[stack[top - 1]].point, point) != CGAL::LEFT_TURN)
        --top;
      if (step < total) stack[top++] = s;  // (the last step only closes the chain at `start`)
    }
    // The vertices in the sequence's order (angular from the positive x axis).
    const std::size_t first = static_cast<std::size_t>(std::min_element(stack, stack + top) - stack);
    m_next_hull.clear();
    m_keys.clear();
    for (std::size_t i = 0; i < top; ++i) {
      const Sequence_point& point = m_sequence[stack[first + i < top ? first + i : first + i - top]];
      m_next_hull.push_back(point.from < kept ? m_pending[point.from] : m_hull[point.from - kept]);
      m_keys.push_back(point.key);
    }
    m_hull.swap(m_next_hull);
    m_pending.clear();
    m_pending_keys.clear();
  }
  /// sets up the sectors: about as many as vertices (a power of 2 from 16 to 2^16), each
  /// with the edges whose pseudo-angle ranges (from the vertices' rounded keys, made
  /// monotonic) meet the sector widened by a margin far above the keys' rounding: a direction
  /// of the sector lies (exactly) between the two vertices of one of them. The sector's bound
  /// is the smallest, over those edges, of the squared distance from o to the edge's line along
  /// the sector's directions nearest to the line's normal (the distance to the line when the
  /// normal may lie in the sector or is more than 60 degrees from both of its ends), less a
  /// relative margin far above the rounding. Returns false if a vertex is too close to o for
  /// rounded keys. \pre o strictly inside, the vertices in angular order from the positive x
  /// axis.
  bool set_up_sectors() {
    const std::size_t n = m_hull.size();
    m_edges.resize(n);
    m_radius_squared = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const Vector2 &a = m_hull[i].point, &b = m_hull[i + 1 == n ? 0 : i + 1].point;
      if (!(std::abs(a.x()) + std::abs(a.y()) > 1e-150)) {
        m_radius_squared = 0.0;
        return false;
      }
      // The edge's line is {x : normal . x = w}, w > 0 its distance from o times |normal|.
      Edge_line& line = m_edges[i];
      line.normal = Vector2(b.y() - a.y(), a.x() - b.x());
      line.w = std::max(cross(a, b), 0.0);
      line.length = line.normal.norm();
      line.key = pseudo_angle(line.normal);
      line.distance_squared = (1.0 - 1e-9) * line.w * line.w / line.normal.squaredNorm();
      m_radius_squared = std::min(m_radius_squared, line.distance_squared);
    }
    const std::size_t sectors = std::clamp<std::size_t>(std::bit_ceil(n), 16, std::size_t{1} << 16);
    m_scale = static_cast<double>(sectors) / 4.0;
    m_first.resize(sectors);
    m_count.resize(sectors);
    m_low.resize(sectors);
    // The circle unrolled over three turns: edge i (0 <= i < 3 n) is the hull's edge i mod n
    // and spans the keys [key[i], key[i + 1]], one turn below the hull's keys for i < n.
    // (The keys made monotonic, within 16 u of the rounded ones.)
    m_unrolled.resize(3 * n + 1);
    for (std::size_t turn = 0, i = 0; turn < 3; ++turn)
      for (std::size_t j = 0; j < n; ++j, ++i) {
        m_unrolled[i] = m_keys[j] + 4.0 * (static_cast<double>(turn) - 1.0);
        if (i > 0) m_unrolled[i] = std::max(m_unrolled[i], m_unrolled[i - 1]);
      }
    m_unrolled[3 * n] = std::max(m_keys[0] + 8.0, m_unrolled[3 * n - 1]);
    constexpr double margin = 1e-12;  // far above the keys' rounding (8 u, 16 u made monotonic)
    const double width = 4.0 / static_cast<double>(sectors);
    const std::size_t own = static_cast<std::size_t>(std::min(m_unrolled[n] * m_scale, static_cast<double>(sectors - 1)));
    std::size_t low = 0, high = 0;  // the first edge reaching the sector, the last starting in it
    std::size_t first = 0;          // low modulo n
    const std::array<Vector2, tabulated_directions>& table = direction_table();
    const std::size_t stride = tabulated_directions / std::min(sectors, tabulated_directions);
    const auto end_direction = [&](std::size_t k) {  // where sector k starts
      return sectors <= tabulated_directions ? table[k * stride] : direction_of_pseudo_angle(static_cast<double>(k) * width);
    };
    Vector2 to = end_direction(own);
    for (std::size_t j = 0; j < sectors; ++j) {
      const std::size_t k = (own + j) & (sectors - 1);
      const double lo = static_cast<double>(own + j) * width - margin, hi = lo + width + 2.0 * margin;
      while (m_unrolled[low + 1] < lo) {
        ++low;
        first = first + 1 == n ? 0 : first + 1;
      }
      high = std::max(high, low);
      while (m_unrolled[high + 1] <= hi) ++high;
      const std::size_t count = std::min(high - low + 1, n);
      m_first[k] = static_cast<std::uint32_t>(first);
      m_count[k] = static_cast<std::uint32_t>(count);
      // The sector's ends (their directions' rounding is far below the relative margin).
      const Vector2 from = to;
      to = end_direction((k + 1) & (sectors - 1));
      const double k_lo = static_cast<double>(k) * width - 1e-9, k_hi = k_lo + width + 2e-9;
      double bound = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0, e = first; c < count; ++c, e = e + 1 == n ? 0 : e + 1) {
        const Edge_line& line = m_edges[e];
        double along = line.length;  // where the normal's direction may be in the sector (keys: 8 u)
        const bool normal_inside = (line.key >= k_lo && line.key <= k_hi) || (k == sectors - 1 && line.key < 1e-9) ||
                                   (k == 0 && line.key > 4.0 - 1e-9);
        if (!normal_inside) {
          const double nearest = std::max(line.normal.dot(from), line.normal.dot(to));
          if (nearest > 0.5 * line.length) along = nearest;
        }
        bound = std::min(bound, (1.0 - 1e-9) * line.w * line.w / (along * along));
      }
      m_low[k] = bound;
    }
    return true;
  }

  /// A point of the sequence a merge scans: its key and where it comes from (a collected tip,
  /// or a vertex numbered after them).
  struct Sequence_point {
    Vector2 point;
    double key;
    std::uint32_t from;
  };
  /// A hull edge's line, for the sectors' bounds.
  struct Edge_line {
    Vector2 normal;  // outward, |b - a| long
    double w = 0.0, length = 0.0, key = 0.0, distance_squared = 0.0;
  };

  // The thesis's forces are at most 2 long (unit edges; a few ulps of rounding on top).
  Orientation_2 m_orientation{2.0 + 0x1p-30};
  std::vector<Tip> m_hull;        // the vertices (in angular order from the positive x axis once o is inside)
  std::vector<double> m_keys;     // their pseudo-angles (made monotonic)
  std::vector<Tip> m_pending;     // tips for the next merge
  std::vector<double> m_pending_keys;  // their pseudo-angles
  bool m_inside = false;          // o is strictly inside the vertices
  bool m_sectors_valid = false;   // the sectors are set up
  double m_radius_squared = 0.0;
  // The sectors (see set_up_sectors): first edge, number of edges, bound of the extent squared.
  std::vector<std::uint32_t> m_first, m_count;
  std::vector<double> m_low;
  double m_scale = 0.0;           // sectors per unit of pseudo-angle
  // Work buffers.
  std::vector<std::uint32_t> m_below, m_above, m_order, m_buckets, m_stack;
  std::vector<std::size_t> m_bucket_starts;
  std::vector<Sequence_point> m_sequence;
  std::vector<Tip> m_next_hull;
  std::vector<double> m_unrolled;
  std::vector<Edge_line> m_edges;
};

/// returns a pseudo-angle difference in (-2, 2] (modulo a turn, 4).
double turn_of(double difference) {
  return difference > 2.0 ? difference - 4.0 : difference <= -2.0 ? difference + 4.0 : difference;
}

/// Work buffers of the polygon's construction.
struct Polygon_work {
  std::vector<int> positive, negative, through_origin;  // edge indices
  std::vector<double> angle;                            // pseudo-angle of each edge's direction
  std::vector<Vector2> negative_unit, negative_direction;  // the negative edges in angular order: unit, direction,
  std::vector<double> negative_moment, negative_key;      // |moment| and pseudo-angle
  std::vector<bool> same_sense_added;                   // by positive edge (see `add_polygon_tips`)
  std::vector<int> order, bundle;                       // edges by expression, each edge's bundle
  std::vector<bool> both_signs;                         // by bundle
  std::vector<int> sector;                              // the negative edges' sectors, in angular order
  std::vector<double> gap;                              // bounds over the sectors between them (see the walks)
  std::vector<Tip> listed, listed_hull;                 // every pair's tip, and their hull (`list_polygon_tips`)
};

/// Grasps with at most this many pairs of cone edges with opposite moments (8 frictional
/// contacts), none through o and none possibly parallel, have Q_G's polygon built from the
/// list of every pair's tip: cheaper than `add_polygon_tips`'s windows for so few. (Listing
/// the pairs beyond, even with the ones whose |u_p + u_n| stays inside a first polygon's disc
/// skipped, measured slower from 16 contacts on.)
constexpr std::size_t listed_polygon_pairs = 128;

/// lists in `work.listed` the tip of every pair of cone edges with opposite moments (as
/// `add_polygon_tips` computes them: `concurrent_tip`) when there are at most
/// `listed_polygon_pairs`, no edge through o and every pair is certainly not parallel (b, by
/// the static bound); returns false, for `add_polygon_tips` to build the polygon, otherwise.
/// The deciding forces are such pairs, their tips the same doubles. Floating point (the
/// configurations are exact).
bool list_polygon_tips(const Floating_grasp& floating, Polygon_work& work) {
  if (!floating.bounds) return false;
  const std::vector<Floating_edge>& edges = floating.edges;
  work.positive.clear();
  work.negative.clear();
  for (int i = 0; i < static_cast<int>(edges.size()); ++i) {
    const CGAL::Sign sign = edges[i].moment_sign;
    if (sign == CGAL::ZERO) return false;
    (sign == CGAL::POSITIVE ? work.positive : work.negative).push_back(i);
  }
  if (work.positive.size() * work.negative.size() > listed_polygon_pairs) return false;
  const double not_parallel = (*floating.bounds)[static_cast<int>(Quantity::direction_product)];
  work.listed.clear();
  for (const int p : work.positive)
    for (const int n : work.negative) {
      if (!(std::abs(cross(edges[p].direction, edges[n].direction)) > not_parallel)) return false;
      work.listed.push_back(
          {concurrent_tip(floating, p, n), {std::min(p, n), std::max(p, n), Pair_configuration::b_concurrent_origin_between}});
    }
  return true;
}

/// returns the convex hull of the listed tips (`work.listed`, reordered), counterclockwise from
/// the lexicographically smallest, without collinear points: the vertices `Tip_hull` gives
/// for the same tips. Andrew's monotone chain with exact orientations, after dropping the tips
/// certainly strictly inside the quadrilateral of the extreme ones in x and y (Akl and
/// Toussaint). Exact for these doubles.
const std::vector<Tip>& listed_polygon(Polygon_work& work) {
  std::vector<Tip>& points = work.listed;
  std::vector<Tip>& hull = work.listed_hull;
  hull.clear();
  const std::size_t n = points.size();
  if (n == 0) return hull;
  // The octagon of the extreme tips along the directions -x, -x-y, -y, x-y, x, x+y, y, -x+y
  // (counterclockwise on the hull), and the tips strictly inside each of its edges' lines by
  // more than the orientation's rounding (the bound of `Orientation_2` for coordinates at
  // most 2 + 2^-30) dropped. (An edge between two equal corners is no constraint.)
  constexpr int directions = 8;
  const auto supports = [](const Vector2& q) {
    const double x = q.x(), y = q.y();
    return std::array<double, directions>{-x, -x - y, -y, x - y, x, x + y, y, y - x};
  };
  std::array<std::size_t, directions> extreme{};
  std::array<double, directions> most = supports(points[0].point);
  for (std::size_t i = 1; i < n; ++i) {
    const std::array<double, directions> value = supports(points[i].point);
    for (int d = 0; d < directions; ++d) {  // (branch-free)
      const bool further = value[d] > most[d];
      most[d] = further ? value[d] : most[d];
      extreme[d] = further ? i : extreme[d];
    }
  }
  std::array<Vector2, directions> corner, side;
  int sides = 0;
  for (int d = 0; d < directions; ++d) {
    const std::size_t from = extreme[d], to = extreme[(d + 1) % directions];
    if (from == to) continue;
    corner[sides] = points[from].point;
    side[sides++] = points[to].point - points[from].point;
  }
  constexpr double bound = 34.0 * 0x1p-53 * (2.0 + 0x1p-30) * (2.0 + 0x1p-30);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2& q = points[i].point;
    bool inside = sides >= 3;
    for (int e = 0; e < sides; ++e) inside &= cross(side[e], q - corner[e]) > bound;
    if (!inside) points[kept++] = points[i];
  }
  points.resize(kept);
  const auto before = [](const Tip& a, const Tip& b) {
    return a.point.x() < b.point.x() || (a.point.x() == b.point.x() && a.point.y() < b.point.y());
  };
  if (kept <= 32) {
    for (std::size_t i = 1; i < kept; ++i) {
      const Tip moving = points[i];
      std::size_t j = i;
      for (; j > 0 && before(moving, points[j - 1]); --j) points[j] = points[j - 1];
      points[j] = moving;
    }
  } else {
    std::sort(points.begin(), points.end(), before);
  }
  const Orientation_2 orientation{2.0 + 0x1p-30};
  hull.resize(2 * kept);
  std::size_t top = 0;
  const auto push = [&](const Tip& tip, std::size_t floor) {
    while (top >= floor && orientation(hull[top - 2].point, hull[top - 1].point, tip.point) != CGAL::LEFT_TURN) --top;
    hull[top++] = tip;
  };
  for (std::size_t i = 0; i < kept; ++i) push(points[i], 2);  // the lower chain
  for (std::size_t i = kept - 1, lower = top + 1; i-- > 0;) push(points[i], lower);  // the upper chain
  hull.resize(top > 1 ? top - 1 : top);  // (the first point again at the end)
  return hull;
}

/// adds to `hull` the tips of every force through o that can be a vertex of Q_G's polygon
/// (SPEC 2 table, thesis magnitudes); `hull` already holds the deciding forces' tips, which
/// have o strictly inside. Edges through o give their unit edge, and two of them on one line in
/// the same sense (e) their sum. A pair with opposite moments gives a tip at most |u_p + u_n|
/// long (exactly 1 for d), in a direction between u_p and u_n: once the hull holds a disc of
/// radius r > 1, only pairs whose |u_p + u_n| reaches beyond the hull's extent over those
/// directions can add a vertex. With both sides sorted by angle, each positive edge's two
/// nearest negative edges on either side (the seeds) give a first hull; then a walk each way
/// visits the further pairs, out to where no further pair can reach beyond it (see the
/// walks). A pair certainly not parallel is (b), and its tip is compared with the bound
/// before it is computed; other pairs are classified, and their tip is tried as (b) first
/// once the disc holds every unit tip (then a c pair's tip is the same up to rounding, and a d
/// pair's unit tip is inside). Few pairs (small grasps) are all visited, without sorting.
/// Configurations are exact; the tips are floating point.
void add_polygon_tips(const Floating_grasp& floating, Polygon_work& work, Tip_hull& hull) {
  const std::vector<Floating_edge>& edges = floating.edges;
  work.positive.clear();
  work.negative.clear();
  work.through_origin.clear();
  for (int i = 0; i < static_cast<int>(edges.size()); ++i) {
    const CGAL::Sign sign = edges[i].moment_sign;
    (sign == CGAL::POSITIVE ? work.positive : sign == CGAL::NEGATIVE ? work.negative : work.through_origin).push_back(i);
  }
  // Few pairs (small grasps) are all visited and give one merge at the end; else the hull
  // drops tips it certainly contains from now on (o is strictly inside that of the deciding
  // forces).
  constexpr std::size_t few_pairs = 128;
  const bool few = work.positive.size() * work.negative.size() <= few_pairs;
  if (!few || work.positive.size() * work.negative.size() > 24) hull.merge(false);  // (tiny sets: one monotone chain)
  const std::vector<int>& through = work.through_origin;
  for (std::size_t a = 0; a < through.size(); ++a) {
    const int j = through[a];
    hull.add({edges[j].unit, {j, -1, Pair_configuration::edge_through_origin}});
    for (std::size_t b = a + 1; b < through.size(); ++b) {
      const int k = through[b];
      const Vector2 sum = edges[j].unit + edges[k].unit;
      if (hull.contains(sum)) continue;
      if (through_origin_pair(floating, j, k) == Pair_configuration::e_collinear_same_sense)
        hull.add({sum, {j, k, Pair_configuration::e_collinear_same_sense}});
    }
  }

  std::vector<int>&positive = work.positive, &negative = work.negative;
  constexpr double slack = 1e-9;  // far above the rounding of |u|^2, of dot products and of tips
  const auto disc_covers_units = [&] { return hull.radius_squared() > 1.0 + slack; };
  // A pair is tried as (b) in floating point first, once the disc holds every unit tip (then a
  // c pair's tip is the same up to rounding, and a d pair's is inside), and classified only if
  // that tip may lie outside the hull.
  // Edges of the same expression (same normal, mu and side: the faces of fixtures) form a
  // bundle with one unit direction u. Any pair of them gives the same c tip, 2 u, added once
  // per positive edge. Once bundles are seen, a pair from two bundles that both hold edges of
  // both moment signs is skipped: its tip lies on the circle of diameter [0, u + u'] between
  // the directions u and u', so inside the triangle of o, 2 u and 2 u' (touching its third side
  // at u + u'), which is in the hull: both c tips are (for u . u' > -1/2, well away from
  // antiparallel).
  work.same_sense_added.assign(edges.size(), false);
  work.bundle.clear();
  const auto build_bundles = [&] {
    work.order.resize(edges.size());
    for (std::size_t i = 0; i < edges.size(); ++i) work.order[i] = static_cast<int>(i);
    const auto key = [&](int i) {
      const Contact_2& c = floating.grasp->contacts[edges[i].contact];
      return std::make_tuple(c.normal.x(), c.normal.y(), c.mu, edges[i].side);
    };
    std::sort(work.order.begin(), work.order.end(), [&](int a, int b) { return key(a) < key(b); });
    work.bundle.assign(edges.size(), 0);
    work.both_signs.clear();
    std::array<bool, 2> signs{};
    for (std::size_t i = 0; i < work.order.size(); ++i) {
      if (i > 0 && key(work.order[i]) != key(work.order[i - 1])) {
        work.both_signs.push_back(signs[0] && signs[1]);
        signs = {};
      }
      const int e = work.order[i];
      work.bundle[e] = static_cast<int>(work.both_signs.size());
      signs[edges[e].moment_sign == CGAL::POSITIVE ? 0 : 1] |= edges[e].moment_sign != CGAL::ZERO;
    }
    work.both_signs.push_back(signs[0] && signs[1]);
  };
  // (A pair certainly not parallel is (b): its tip is `concurrent_tip`, in every stage.)
  const double not_parallel = floating.bounds ? (*floating.bounds)[static_cast<int>(Quantity::direction_product)]
                                              : std::numeric_limits<double>::infinity();
  const double inaccurate_force = floating.bounds
                                      ? accurate_bits * (*floating.bounds)[static_cast<int>(Quantity::force_coordinate)]
                                      : std::numeric_limits<double>::infinity();  // (as `pair_direction`)
  const auto visit = [&](int p, int n) {
    if (work.bundle.empty() && std::abs(cross(edges[p].direction, edges[n].direction)) > not_parallel) {
      const Vector2 point = concurrent_tip(floating, p, n);
      if (!hull.contains(point))
        hull.add({point, {std::min(p, n), std::max(p, n), Pair_configuration::b_concurrent_origin_between}}, true);
      return;
    }
    if (same_expression(floating, edges[p], edges[n])) {
      if (!work.same_sense_added[p])
        hull.add({edges[p].unit + edges[n].unit, {std::min(p, n), std::max(p, n), Pair_configuration::c_parallel_same_sense}});
      work.same_sense_added[p] = true;
      if (work.bundle.empty()) build_bundles();
      return;
    }
    if (!work.bundle.empty() && work.both_signs[work.bundle[p]] && work.both_signs[work.bundle[n]] &&
        edges[p].unit.dot(edges[n].unit) > -0.5)
      return;
    Tip tip{};
    const bool tried = disc_covers_units();
    if (tried) {
      tip.point = concurrent_tip(floating, p, n);
      if (hull.contains(tip.point)) return;
    }
    tip.source = opposite_pair(floating, p, n);
    if (tip.source.configuration == Pair_configuration::collinear_opposite_balanced) return;
    const bool concurrent = tip.source.configuration == Pair_configuration::b_concurrent_origin_between;
    if (!tried || !concurrent) tip.point = thesis_force(floating, tip.source);
    hull.add(tip, tried && concurrent);
  };
  if (few) {
    for (const int p : positive)
      for (const int n : negative) visit(p, n);
    return;
  }

  work.angle.resize(edges.size());
  for (std::size_t i = 0; i < edges.size(); ++i) work.angle[i] = pseudo_angle(edges[i].unit);
  const auto by_angle = [&](int a, int b) { return work.angle[a] < work.angle[b]; };
  std::sort(positive.begin(), positive.end(), by_angle);
  std::sort(negative.begin(), negative.end(), by_angle);
  const std::size_t m = negative.size();
  // The negative edges in angular order, contiguous for the walks.
  work.negative_unit.resize(m);
  work.negative_direction.resize(m);
  work.negative_moment.resize(m);
  work.negative_key.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const Floating_edge& edge = edges[negative[k]];
    work.negative_unit[k] = edge.unit;
    work.negative_direction[k] = edge.direction;
    work.negative_moment[k] = edge.abs_moment;
    work.negative_key[k] = work.angle[negative[k]];
  }
  const auto next = [m](std::size_t k) { return k + 1 == m ? 0 : k + 1; };
  const auto previous = [m](std::size_t k) { return k == 0 ? m - 1 : k - 1; };
  const auto for_each_positive = [&](const auto& walk) {
    std::size_t position = 0;  // the first negative edge at or after the positive edge's angle
    for (const int p : positive) {
      while (position < m && work.negative_key[position] < work.angle[p]) ++position;
      walk(p, position == m ? 0 : position);
    }
  };
  // returns whether the pair of positive edge p and the k-th negative edge is settled without
  // `visit`: certainly not parallel (b, while no bundle is known), its tip is `concurrent_tip`
  // (the same expression: the same doubles), (s . f / |f|^2) f with s = u_p + u_n and f the
  // pair's force; it is inside if shorter than the bound `here` (squared, with the slack;
  // compared without a division), or if the hull contains it, and is collected otherwise.
  const auto settle = [&](int p, std::size_t k, const Vector2& s, double here) __attribute__((always_inline)) {
    const Floating_edge& edge = edges[p];
    const Vector2& direction = work.negative_direction[k];
    if (!work.bundle.empty() || !(std::abs(cross(edge.direction, direction)) > not_parallel)) return false;
    const Vector2 f = work.negative_moment[k] * edge.direction + edge.abs_moment * direction;
    if (!(std::abs(f.x()) > inaccurate_force || std::abs(f.y()) > inaccurate_force)) return false;
    const double square = f.squaredNorm();
    if (!(square > 1e-280 && square < 1e280)) return false;
    const double along = s.dot(f);
    if (along * along < here * square) return true;
    const Vector2 point = (along / square) * f;
    const double key = hull.keyed() ? pseudo_angle(point) : 0.0;
    if (hull.contains(point, key)) return true;
    const int n = negative[k];
    hull.add_outside({point, {std::min(p, n), std::max(p, n), Pair_configuration::b_concurrent_origin_between}}, key);
    return true;
  };
  // The seeds: each positive edge's two nearest negative edges by angle on either side, whose
  // tips make most of the polygon's vertices (the hull's sectors and bounds come from them).
  constexpr std::size_t seeds = 4;
  for_each_positive([&](int p, std::size_t k) {
    const Vector2& u = edges[p].unit;
    const std::array<std::size_t, seeds> nearest{k, previous(k), next(k), previous(previous(k))};  // (distinct: the first m)
    for (std::size_t i = 0; i < std::min(seeds, m); ++i)
      if (!settle(p, nearest[i], u + work.negative_unit[nearest[i]], 0.0)) visit(p, negative[nearest[i]]);
  });
  hull.merge();
  // The walks, both ways from the seeds. A pair's tip lies in a direction d between u_p and
  // u_n, at most |u_p + u_n| long and at most 1 + u_p . d (and 1 + u_n . d). So a pair whose
  // |u_p + u_n| stays below the hull's extent over the sectors from u_p to u_n (one sector of
  // margin on either side: the keys are rounded) has its tip inside, and is skipped; and once
  // moreover 1 + u_p . u_n stays below the disc's radius, no further pair of the walk (farther
  // from u_p, so with a smaller |u_p + u_n| and a smaller 1 + u_p . d beyond u_n) has a tip
  // outside: the walk stops (before half a turn: there both bounds are near 0). Until the disc
  // holds every unit tip (d pairs') there is no window: every pair is visited.
  // The bounds over the gaps between consecutive negative edges: gap[k] over the sectors from
  // negative edge k's to the next one's.
  const auto set_up_gaps = [&] {
    if (hull.sectors() == 0) return;
    work.sector.resize(m);
    work.gap.resize(m);
    for (std::size_t k = 0; k < m; ++k) work.sector[k] = hull.sector(work.negative_key[k]);
    for (std::size_t k = 0; k < m; ++k)
      work.gap[k] = hull.extent_squared_over(work.sector[k],
                                             hull.steps_between(work.negative_key[k], work.negative_key[next(k)]));
  };
  set_up_gaps();
  for_each_positive([&](int p, std::size_t seed) {
    std::size_t visited = std::min(seeds, m);
    if (visited == m) return;
    if (!disc_covers_units() || hull.sectors() == 0) {
      for (std::size_t k = next(next(seed)); visited < m; k = next(k), ++visited) visit(p, negative[k]);
      return;
    }
    const Vector2 u = edges[p].unit;
    const double beyond = (1.0 - slack) * hull.radius_squared(), key = work.angle[p];
    // `nearer`: the bound over the sectors from u_p to the walk's last edge (a sector of margin
    // beyond u_p), `here` with a sector of margin beyond u_n.
    const auto walk = [&](std::size_t k, auto step, int turn, double nearer) {
      for (double last = 0.0; visited < m; ++visited) {
        // (Past half a turn the other walk's: there a tip's directions are the other way round.)
        const double offset = turn * turn_of(work.negative_key[k] - key);
        if (offset < last) return;
        last = offset;
        const Vector2& v = work.negative_unit[k];
        const double here = (1.0 - slack) * std::min(nearer, hull.extent_squared(work.sector[k] + turn));
        const Vector2 s = u + v;
        if (s.squaredNorm() < here) {
          const double reach = 1.0 + u.dot(v);
          if (reach * reach < beyond) return;
        } else if (!settle(p, k, s, here)) {
          visit(p, negative[k]);
        }
        const std::size_t following = step(k);
        nearer = std::min(nearer, work.gap[turn > 0 ? k : following]);
        k = following;
      }
    };
    const int own = hull.sector(key);
    const std::size_t a = seed, b = next(a), c = next(b);  // counterclockwise: the seeds a, b, then c
    walk(c, next, 1,
         std::min({hull.extent_squared_over(own - 1, hull.steps_between(key, work.negative_key[a]) + 1), work.gap[a],
                   work.gap[b]}));
    const std::size_t d = previous(seed), e = previous(d), f = previous(e);  // clockwise: the seeds d, e, then f
    walk(f, previous, -1,
         std::min({hull.extent_squared_over(work.sector[d], hull.steps_between(work.negative_key[d], key) + 1),
                   work.gap[e], work.gap[f]}));
    // (A merge between walks tightens the bounds and keeps the collected tips few.)
    if (hull.pending() > std::max<std::size_t>(4096, 4 * hull.size())) {
      hull.merge();
      set_up_gaps();
    }
  });
}

/// returns Q_G = w1 S / (4 pi) - w2 |g_c|^2 of the polygon with these vertices (eq. 3.7),
/// counterclockwise. Floating point.
double quality_q_g(const std::vector<Tip>& polygon, const Geometric_options& options) {
  double twice_area = 0.0;
  Vector2 weighted = Vector2::Zero();
  for (std::size_t i = 0; i < polygon.size(); ++i) {  // shoelace
    const Vector2 &a = polygon[i].point, &b = polygon[(i + 1) % polygon.size()].point;
    const double w = cross(a, b);
    twice_area += w;
    weighted += w * (a + b);
  }
  if (twice_area <= 0.0) return 0.0;
  const Vector2 centroid = weighted / (3.0 * twice_area);
  return options.w1 * (0.5 * twice_area) / (4.0 * std::numbers::pi) - options.w2 * centroid.squaredNorm();
}

/// returns the unit direction halfway from `from` counterclockwise to `to` (unit vectors less
/// than a half-turn apart), from whichever sum is well conditioned. Floating point.
Vector2 halfway(const Vector2& from, const Vector2& to) {
  return (from.dot(to) >= 0.0 ? Vector2(from + to) : Vector2(perp(from) - perp(to))).normalized();
}

/// returns a unit direction d with d . f <= 0 for every force through o (the contacts cannot
/// push o along d), from the span witnesses of a grasp whose forces do not positively span
/// the plane. Floating point.
Vector2 blocked_direction(const Exact_outcome& outcome, const Floating_grasp& floating) {
  const auto& d = outcome.deciding;
  if (!d[reference].present()) return Vector2::UnitX();  // no force through o at all
  const auto unit = [&](Witness role) { return force_direction(floating, d[role]).normalized(); };
  const Vector2 reference_force = unit(reference);
  Vector2 middle;  // a direction every force leans towards (f . middle >= 0)
  if (d[opposite].present()) {
    middle = d[most_counterclockwise].present() ? perp(reference_force) : Vector2(-perp(reference_force));
  } else if (d[most_counterclockwise].present() && d[most_clockwise].present()) {
    const Vector2 ccw = unit(most_counterclockwise), cw = unit(most_clockwise);
    middle = outcome.span == Span::boundary ? Vector2(-perp(ccw)) : halfway(cw, ccw);
  } else if (d[most_counterclockwise].present()) {
    middle = halfway(reference_force, unit(most_counterclockwise));
  } else if (d[most_clockwise].present()) {
    middle = halfway(unit(most_clockwise), reference_force);
  } else {
    middle = reference_force;
  }
  return -middle.normalized();
}

Force_through_origin reported(const Tip& tip) {
  return {tip.point, tip.source.first, tip.source.second, tip.source.configuration};
}

}  // namespace

Pair_configuration classify_pair(const Cone_edge_2& first, const Cone_edge_2& second, const Vector2& origin) {
  return run_filtered([&]<class NT>(const Sign_test<NT>& sign) {
    const auto edge = [&](const Cone_edge_2& e, int index) {
      Exact_edge<NT> made = make_edge<NT>(NT(e.point.x()) - NT(origin.x()), NT(e.point.y()) - NT(origin.y()),
                                          NT(e.direction.x()), NT(e.direction.y()), sign);
      made.index = index;
      return made;
    };
    return classify(edge(first, 0), edge(second, 1), sign);
  });
}

struct Geometric_checker::Impl {
  Geometric_options options;
  Geometric_result result;
  Exact_outcome outcome;
  Floating_grasp floating;  // work buffers
  Polygon_work polygon_work;
  Tip_hull hull;
};

Geometric_checker::Geometric_checker(Geometric_options options) : m_impl(std::make_unique<Impl>()) {
  m_impl->options = options;
}
Geometric_checker::~Geometric_checker() = default;
Geometric_checker::Geometric_checker(Geometric_checker&&) noexcept = default;
Geometric_checker& Geometric_checker::operator=(Geometric_checker&&) noexcept = default;

const Geometric_result& Geometric_checker::check(const Grasp_2& grasp) {
  detail::validate_planar_grasp(grasp, "geometric");
  Impl& impl = *m_impl;
  const Geometric_options& options = impl.options;
  Geometric_result& result = impl.result;
  const std::optional<Static_bounds> bounds = static_bounds(grasp.contacts, grasp.origin);
  impl.floating.grasp = nullptr;  // (computed when first needed)
  const bool with_units = options.compute_certificate || options.compute_quality || options.keep_polygon;
  result.decided_by = analyse_exactly(grasp, impl.floating, options.first_stage, bounds, with_units, impl.outcome);
  const Exact_outcome& outcome = impl.outcome;
  result.moments_of_both_signs = outcome.has_positive_moment && outcome.has_negative_moment;

  Verdict& verdict = result.verdict;
  // The certificate keeps its capacity between grasps: no allocation in the hot loop.
  if (options.compute_certificate) emptied_certificate<Planar_force_certificate>(verdict.certificate);
  else verdict.certificate = std::monostate{};
  verdict.quality = Quality{};
  verdict.note.clear();
  verdict.tolerance = 0.0;
  verdict.method = Method::geometric;
  verdict.exact = true;
  const bool spans = outcome.span == Span::positive;
  const bool equilibrium = outcome.balanced_pair || outcome.span != Span::open_half_plane;
  verdict.closure = (result.moments_of_both_signs && spans) ? Closure::force_closure
                    : equilibrium                          ? Closure::marginal
                                                           : Closure::not_in_equilibrium;
  result.forces.clear();
  result.polygon.clear();
  const bool fc = verdict.force_closure();
  const bool polygon_wanted = fc && (options.compute_quality || options.keep_polygon);
  if (!options.compute_certificate && !polygon_wanted) return result;
  if (impl.floating.grasp != &grasp) floating_edges(grasp, bounds, false, impl.floating);
  complete_floating_edges(outcome.moment_signs, outcome.deciding, polygon_wanted, impl.floating);

  // The deciding forces with the thesis's magnitudes: the FC certificate, and Q_G's first tips
  // (unless every pair's tip is listed: they are among them).
  const bool listed = polygon_wanted && list_polygon_tips(impl.floating, impl.polygon_work);
  impl.hull.clear();
  for (const Force_record& record : outcome.deciding) {
    if (!record.present()) continue;
    const Tip tip{thesis_force(impl.floating, record), record};
    if (options.compute_certificate) result.forces.push_back(reported(tip));
    if (polygon_wanted && !listed) impl.hull.add(tip);
  }
  if (polygon_wanted) {
    if (!listed) add_polygon_tips(impl.floating, impl.polygon_work, impl.hull);
    const std::vector<Tip>& polygon = listed ? listed_polygon(impl.polygon_work) : impl.hull.vertices();
    if (options.compute_quality) verdict.quality.q_g = quality_q_g(polygon, options);
    if (options.keep_polygon)
      for (const Tip& tip : polygon) result.polygon.push_back(reported(tip));
  }
  if (!options.compute_certificate) return result;

  Planar_force_certificate& certificate = std::get<Planar_force_certificate>(verdict.certificate);
  if (fc) {
    for (const Force_through_origin& force : result.forces) certificate.forces.push_back(force.force);
  } else if (!result.moments_of_both_signs) {
    // Contact moments about o have one sign (or none): a pure torque of the other sign
    // cannot be produced, so an external torque of this sign is not resisted.
    const bool only_negative = outcome.has_negative_moment && !outcome.has_positive_moment;
    certificate.unresisted_wrench = Vector3(0, 0, only_negative ? -1.0 : 1.0);
  } else {
    // The forces through o miss a direction d: the contacts cannot push o along d, so an
    // external push along -d through o is not resisted.
    const Vector2 blocked = blocked_direction(outcome, impl.floating);
    certificate.unresisted_wrench = Vector3(-blocked.x(), -blocked.y(), 0.0);
  }
  return result;
}

Geometric_result check_geometric(const Grasp_2& grasp, const Geometric_options& options) {
  Geometric_checker checker(options);
  return checker.check(grasp);
}

}  // namespace poinsot
