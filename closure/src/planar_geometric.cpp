/// The planar central-axis test (SPEC 2). The exact part is one algorithm templated on the
/// number type: it runs first on plain doubles with a semi-static error bound per tested
/// quantity, then, if any sign is uncertain, on CGAL intervals (upward rounding), and last on
/// exact multiprecision numbers (CGAL::Mpzf). Its output is combinatorial (signs, which pairs
/// give a force through o, whether those forces positively span the plane, and which forces
/// are the extreme ones); the floating-point part afterwards computes the forces' magnitudes,
/// Q_G and the certificate from it.

#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/friction_cone.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mpzf.h>
#include <CGAL/Interval_nt.h>

#include <boost/container/small_vector.hpp>
#include <boost/container/vector.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <ranges>
#include <span>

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

/// The kinds of quantity whose sign the analysis tests. The static filter holds an a-priori
/// rounding-error bound for each of the first three (see `static_bounds`); `uncovered` marks a
/// test no bound was derived for, which the static filter never certifies.
enum class Quantity {
  moment,             ///< t = r x v, r = c - o a lever, v a cone edge: degree (1, 1)
  force_product,      ///< cross or dot product of two forces |t_k| v_j + |t_j| v_k: degree (2, 4)
  direction_product,  ///< cross or dot product of two cone edges: degree (0, 2)
  uncovered,
};

/// The static filter's error bounds, indexed by Quantity.
using Static_bounds = std::array<double, 3>;

/// returns the static bounds for the grasp: with R = max |c - o| and V = max |z| (1 + mu)
/// (coordinates) and u = 2^-53: moment 11 u R V, force product 720 u R^2 V^4, direction
/// product 13 u V^2 (each with a 1% margin over its derivation; a force's coordinates are
/// within 40 u R V^2 of the exact ones, which the force-product bound builds on).
/// Returns nothing when magnitudes are so large or small that overflow or underflow could
/// void them (then intervals take over).
std::optional<Static_bounds> static_bounds(const std::vector<Contact_2>& contacts, const Vector2& origin) {
  double lever = 0.0, direction = 0.0;
  for (const Contact_2& contact : contacts) {
    const Vector2 r = contact.point - origin;
    lever = std::max({lever, std::abs(r.x()), std::abs(r.y())});
    const double zx = std::abs(contact.normal.x()), zy = std::abs(contact.normal.y());
    direction = std::max({direction, zx + contact.mu * zy, zy + contact.mu * zx});
  }
  constexpr double u = 0x1p-53;
  const double rv = lever * direction;
  if (!(rv > 1e-60 && rv < 1e60 && direction > 1e-30 && direction < 1e30)) return std::nullopt;
  Static_bounds bounds;
  bounds[static_cast<int>(Quantity::moment)] = 11.0 * 1.01 * u * rv;
  bounds[static_cast<int>(Quantity::force_product)] = 720.0 * 1.01 * u * rv * rv * direction * direction;
  bounds[static_cast<int>(Quantity::direction_product)] = 13.0 * 1.01 * u * direction * direction;
  const double largest = bounds[static_cast<int>(Quantity::force_product)];
  if (!std::isfinite(largest) || largest < 1e-280 || bounds[static_cast<int>(Quantity::direction_product)] < 1e-280)
    return std::nullopt;
  return bounds;
}

/// The sign test of the analysis in number type NT. Exact numbers: CGAL's sign. A
/// floating-point stage marks a sign it cannot certify as `uncertain` and returns an arbitrary
/// one: the analysis runs to its end on any sign pattern (its loops are bounded by the edge
/// counts), and `run_filtered` then discards the result and moves to the next stage. (No
/// exceptions: fixtures with parallel faces reach the last stage often, and a throw costs
/// more than the whole static analysis.)
template <class NT>
struct Sign_test {
  CGAL::Sign operator()(const NT& value, Quantity) const { return CGAL::sign(value); }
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
};

/// The static filter: the analysis runs in plain doubles and each sign test compares the
/// value with the bound of its kind of quantity. A value within its bound — in particular
/// every exact zero — is uncertain, and the analysis moves on to intervals, then exact
/// numbers. The bounds cover the rounding of the analysis's expressions as written, from
/// input doubles: an edge-through-origin direction or a lever difference never reaches a
/// certified test, because both follow an exactly zero sign, which this filter never
/// certifies.
template <>
struct Sign_test<double> {
  Static_bounds bounds;
  mutable bool uncertain = false;
  CGAL::Sign operator()(double value, Quantity quantity) const {
    if (quantity == Quantity::uncovered) {
      uncertain = true;
      return CGAL::ZERO;
    }
    uncertain |= !(std::abs(value) > bounds[static_cast<int>(quantity)]);  // NaN too
    return value > 0.0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
  }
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

/// A cone edge in number type NT: lever r = c - o, direction v, moment t = r x v about o.
template <class NT>
struct Exact_edge {
  NT rx, ry, vx, vy, t, abs_t;
  CGAL::Sign moment_sign;
  int index = -1;  // among the grasp's cone edges
};

/// returns the edge with lever (rx, ry) and direction (vx, vy), its moment and the moment's sign.
template <class NT>
Exact_edge<NT> make_edge(NT rx, NT ry, NT vx, NT vy, const Sign_test<NT>& sign) {
  NT t = rx * vy - ry * vx;
  const CGAL::Sign moment_sign = sign(t, Quantity::moment);
  NT abs_t = moment_sign == CGAL::NEGATIVE ? NT(-t) : t;
  return {std::move(rx), std::move(ry), std::move(vx), std::move(vy), std::move(t), std::move(abs_t), moment_sign, -1};
}

/// returns the edge through `point` along `direction`, about `origin`, in NT.
template <class NT>
Exact_edge<NT> make_edge(const Vector2& point, const Vector2& direction, const Vector2& origin,
                         const Sign_test<NT>& sign) {
  return make_edge<NT>(NT(point.x()) - NT(origin.x()), NT(point.y()) - NT(origin.y()), NT(direction.x()),
                       NT(direction.y()), sign);
}

/// returns the cone edge of `contact` on side `side` (0: z + mu perp(z), 1: z - mu perp(z))
/// as an exact expression in NT, about `origin`.
template <class NT>
Exact_edge<NT> make_cone_edge(const Contact_2& contact, int side, const Vector2& origin, const Sign_test<NT>& sign) {
  const Vector2 z = contact.normal;
  if (contact.mu == 0.0) return make_edge<NT>(contact.point, z, origin, sign);
  const NT zx(z.x()), zy(z.y()), mu(contact.mu);
  const NT mu_zx = mu * zx, mu_zy = mu * zy;
  return make_edge<NT>(NT(contact.point.x()) - NT(origin.x()), NT(contact.point.y()) - NT(origin.y()),
                       side == 0 ? NT(zx - mu_zy) : NT(zx + mu_zy), side == 0 ? NT(zy + mu_zx) : NT(zy - mu_zx), sign);
}

/// classifies a pair of edges whose moments about o have strictly opposite signs (SPEC 2
/// table: b, c, d or a balanced pair), exactly in NT.
template <class NT>
inline Pair_configuration classify_opposite(const Exact_edge<NT>& j, const Exact_edge<NT>& k,
                                            const Sign_test<NT>& sign) {
  const bool parallel = sign(j.vx * k.vy - j.vy * k.vx, Quantity::direction_product) == CGAL::ZERO;
  if (!parallel) return Pair_configuration::b_concurrent_origin_between;
  if (sign(j.vx * k.vx + j.vy * k.vy, Quantity::direction_product) == CGAL::POSITIVE)
    return Pair_configuration::c_parallel_same_sense;
  // Opposite senses: outside the strip, or on one line (they cancel). (A difference of
  // levers: no static bound; only reached after an exactly zero product.)
  const bool collinear = sign((k.rx - j.rx) * j.vy - (k.ry - j.ry) * j.vx, Quantity::uncovered) == CGAL::ZERO;
  return collinear ? Pair_configuration::collinear_opposite_balanced : Pair_configuration::d_parallel_opposite_outside;
}

/// classifies a pair of edges whose lines of action both pass through o (SPEC 2 table: a, e
/// or f), exactly in NT.
template <class NT>
inline Pair_configuration classify_through_origin(const Exact_edge<NT>& j, const Exact_edge<NT>& k,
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
  if (sj != CGAL::ZERO && sk == -sj) return classify_opposite(j, k, sign);
  return Pair_configuration::no_force_through_origin;
}

/// How a set of planar directions sits around the origin.
enum class Span { positive, boundary, open_half_plane };

/// The combinatorial outcome of the exact analysis.
struct Exact_outcome {
  bool has_positive_moment = false, has_negative_moment = false;
  bool balanced_pair = false;   // a pair cancels exactly: equilibrium by itself
  Span span = Span::open_half_plane;
  // Indices (into the forces) that witness the span outcome, for the certificate.
  int reference = -1, most_counterclockwise = -1, most_clockwise = -1, opposite = -1;
  std::vector<Eigen::Vector2d> directions;  // force directions (NT rounded to double)
};

template <class NT>
struct Exact_direction {
  NT x, y;
};

/// decides how the directions sit around the origin (exact in NT): positively spanning the
/// plane, in a closed but no open half-plane (the origin on the boundary of their hull), or
/// inside an open half-plane. O(n): orientation tests against the first direction.
template <class NT>
void decide_span(std::span<const Exact_direction<NT>> directions, const Sign_test<NT>& sign, Exact_outcome& outcome) {
  outcome.span = Span::open_half_plane;
  outcome.reference = outcome.most_counterclockwise = outcome.most_clockwise = outcome.opposite = -1;
  if (directions.empty()) return;
  const Exact_direction<NT>& f0 = directions.front();
  auto orientation = [&](const Exact_direction<NT>& u, const Exact_direction<NT>& v) {
    return sign(u.x * v.y - u.y * v.x, Quantity::force_product);
  };
  outcome.reference = 0;
  int left = -1, right = -1, opposite = -1;
  const int count = static_cast<int>(directions.size());
  for (int i = 1; i < count; ++i) {
    const Exact_direction<NT>& f = directions[i];
    const CGAL::Sign side = orientation(f0, f);
    if (side == CGAL::POSITIVE) {
      if (left < 0 || orientation(directions[left], f) == CGAL::POSITIVE) left = i;
    } else if (side == CGAL::NEGATIVE) {
      if (right < 0 || orientation(directions[right], f) == CGAL::NEGATIVE) right = i;
    } else if (opposite < 0 && sign(f0.x * f.x + f0.y * f.y, Quantity::force_product) == CGAL::NEGATIVE) {
      opposite = i;
    }
  }
  outcome.most_counterclockwise = left;
  outcome.most_clockwise = right;
  outcome.opposite = opposite;
  if (opposite >= 0) {
    outcome.span = (left >= 0 && right >= 0) ? Span::positive : Span::boundary;
  } else if (left >= 0 && right >= 0) {
    const CGAL::Sign gap = orientation(directions[left], directions[right]);
    outcome.span = gap == CGAL::POSITIVE ? Span::positive : gap == CGAL::ZERO ? Span::boundary : Span::open_half_plane;
  }
}

/// A force through o found by the exact analysis: which edges and which configuration.
struct Force_record {
  int first, second;
  Pair_configuration configuration;
};

/// The forces through o, in the order of `Exact_outcome::directions` (a boost vector: it can
/// grow without zero-filling).
using Force_records = boost::container::vector<Force_record>;

/// The exact part of the test in number type NT (SPEC 2 Steps I and II).
template <class NT>
void analyse(const std::vector<Contact_2>& contacts, const Vector2& origin, const Sign_test<NT>& sign,
             Force_records& forces, Exact_outcome& outcome) {
  using boost::container::default_init;
  // Cone edges by the sign of their moment about o (Step I): positive ones fill `edges` from
  // the front, negative ones from the back (so in reverse order). Small inline buffers:
  // grasps of up to 8 frictional contacts allocate nothing.
  std::size_t edge_count = 0;
  for (const Contact_2& contact : contacts) edge_count += contact.mu == 0.0 ? 1 : 2;
  boost::container::small_vector<Exact_edge<NT>, 16> edges(edge_count, default_init);
  boost::container::small_vector<Exact_edge<NT>, 4> through_origin;
  Exact_edge<NT>* positive_end = edges.data();
  Exact_edge<NT>* negative_begin = edges.data() + edge_count;
  int index = 0;
  for (const Contact_2& contact : contacts)
    for (int side = 0; side < (contact.mu == 0.0 ? 1 : 2); ++side) {
      Exact_edge<NT> edge = make_cone_edge<NT>(contact, side, origin, sign);
      edge.index = index++;
      if (edge.moment_sign == CGAL::POSITIVE)
        *positive_end++ = std::move(edge);
      else if (edge.moment_sign == CGAL::NEGATIVE)
        *--negative_begin = std::move(edge);
      else
        through_origin.push_back(std::move(edge));
    }
  const std::span<const Exact_edge<NT>> positive(edges.data(), positive_end);
  const std::span<const Exact_edge<NT>> negative(negative_begin, edges.data() + edge_count);
  outcome.has_positive_moment = !positive.empty();
  outcome.has_negative_moment = !negative.empty();
  outcome.balanced_pair = false;

  boost::container::small_vector<Exact_direction<NT>, 64> directions;
  forces.clear();
  // Step II. An edge through o is itself a force through o; two of them on one line in the
  // same sense (case e) add the thesis's summed force v_j + v_k, which Q_G's polygon uses
  // (cases a and f need nothing more).
  for (std::size_t a = 0; a < through_origin.size(); ++a) {
    const Exact_edge<NT>& ej = through_origin[a];
    forces.push_back({ej.index, -1, Pair_configuration::edge_through_origin});
    directions.push_back({ej.vx, ej.vy});
    for (std::size_t b = a + 1; b < through_origin.size(); ++b)
      if (classify_through_origin(ej, through_origin[b], sign) == Pair_configuration::e_collinear_same_sense) {
        forces.push_back({ej.index, through_origin[b].index, Pair_configuration::e_collinear_same_sense});
        directions.push_back({ej.vx, ej.vy});
      }
  }
  // Pairs with strictly opposite moments (cases b, c, d, or a balanced pair).
  const std::size_t first_pair = forces.size();
  forces.resize(first_pair + positive.size() * negative.size(), default_init);
  directions.resize(forces.size(), default_init);
  Force_record* record = forces.data() + first_pair;
  Exact_direction<NT>* direction = directions.data() + first_pair;
  for (const Exact_edge<NT>& ej : positive) {
    for (const Exact_edge<NT>& ek : std::views::reverse(negative)) {  // by increasing index
      const Pair_configuration configuration = classify_opposite(ej, ek, sign);
      if (configuration == Pair_configuration::collinear_opposite_balanced) {
        outcome.balanced_pair = true;
        continue;
      }
      // |t_k| v_j + |t_j| v_k has zero moment about o (SPEC 2, the unifying rule). For
      // parallel edges (c, d) it is a positive multiple of v_j or of v_k (the one it points
      // along), which is stored instead: an exact input expression, so that forces along one
      // edge direction are exactly parallel to each other without an exact stage (fixtures'
      // opposite faces give many).
      *record++ = {std::min(ej.index, ek.index), std::max(ej.index, ek.index), configuration};
      if (configuration == Pair_configuration::b_concurrent_origin_between) {
        *direction++ = {ek.abs_t * ej.vx + ej.abs_t * ek.vx, ek.abs_t * ej.vy + ej.abs_t * ek.vy};
      } else {
        const NT along_j = ek.abs_t * (ej.vx * ej.vx + ej.vy * ej.vy) + ej.abs_t * (ek.vx * ej.vx + ek.vy * ej.vy);
        const bool towards_j = sign(along_j, Quantity::uncovered) == CGAL::POSITIVE;  // (never 0: not balanced)
        *direction++ = towards_j ? Exact_direction<NT>{ej.vx, ej.vy} : Exact_direction<NT>{ek.vx, ek.vy};
      }
    }
  }
  forces.resize(static_cast<std::size_t>(record - forces.data()));
  directions.resize(forces.size());
  decide_span<NT>({directions.data(), directions.size()}, sign, outcome);
  outcome.directions.resize(directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i)
    outcome.directions[i] = {CGAL::to_double(directions[i].x), CGAL::to_double(directions[i].y)};
}

/// runs the analysis with filtered arithmetic from stage `first` (run_filtered); returns the
/// stage that decided. Exact.
Geometric_arithmetic analyse_exactly(const std::vector<Contact_2>& contacts, const Vector2& origin,
                                     Geometric_arithmetic first, Force_records& forces, Exact_outcome& outcome) {
  Geometric_arithmetic decided_by = first;
  run_filtered(
      [&]<class NT>(const Sign_test<NT>& sign) {
        analyse<NT>(contacts, origin, sign, forces, outcome);
        return 0;
      },
      first, static_bounds(contacts, origin), &decided_by);
  return decided_by;
}

/// The floating-point unit cone edges, in the order of the exact analysis.
void unit_edges_of(const std::vector<Contact_2>& contacts, std::vector<Vector2>& edges) {
  edges.resize(2 * contacts.size());
  std::size_t count = 0;
  for (const Contact_2& contact : contacts) {
    const Cone_edges_2 cone = unit_cone_edges(contact);
    for (int j = 0; j < cone.count; ++j) edges[count++] = cone.edges[j];
  }
  edges.resize(count);
}

/// returns the force through o with the thesis's magnitude (unit edges, SPEC 2 table), from
/// the force's exact direction rounded to doubles. Floating point.
Vector2 thesis_force(const Force_record& record, const Vector2& direction, const std::vector<Vector2>& unit) {
  switch (record.configuration) {
    case Pair_configuration::edge_through_origin: return unit[record.first];
    case Pair_configuration::c_parallel_same_sense:
    case Pair_configuration::e_collinear_same_sense: return unit[record.first] + unit[record.second];
    case Pair_configuration::b_concurrent_origin_between: {
      // (u_j . d + u_k . d) d with d = direction / |direction|, without the square root. A
      // direction whose square could overflow or underflow is first brought to unit size.
      const double square = direction.squaredNorm();
      const Vector2 sum = unit[record.first] + unit[record.second];
      if (square > 1e-280 && square < 1e280) [[likely]]
        return (sum.dot(direction) / square) * direction;
      const Vector2 scaled = direction / direction.cwiseAbs().maxCoeff();
      return (sum.dot(scaled) / scaled.squaredNorm()) * scaled;
    }
    default: return direction.normalized();  // (d): v_j or v_k, a unit force
  }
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

/// returns twice the area of the convex hull of `points` and the sum whose division by three
/// times that gives the hull's area centroid (shoelace); no coordinate of the points exceeds
/// `largest_coordinate` in magnitude. Andrew's monotone chain, with the
/// points split first by the line through the leftmost and rightmost ones so that each chain
/// sorts and scans only its own side. Reorders `points`; `hull` is a work buffer. The hull is
/// exactly that of the doubles (exact orientations: nearly coincident forces, which grasps
/// produce, defeat rounded ones); its area and centroid are floating point. (CGAL's
/// ch_graham_andrew allocates on every call, which the hot loop cannot afford.)
std::pair<double, Vector2> convex_hull_moments(std::vector<Vector2>& points, double largest_coordinate,
                                               std::vector<Vector2>& hull) {
  const std::size_t n = points.size();
  if (n < 3) return {0.0, Vector2::Zero()};
  // (Selections by index and branch-free partitions: a grasp's forces come in random order.)
  std::size_t left_index = 0, right_index = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const Vector2 &p = points[i], &l = points[left_index], &r = points[right_index];
    left_index = (p.x() < l.x() || (p.x() == l.x() && p.y() < l.y())) ? i : left_index;
    right_index = (p.x() > r.x() || (p.x() == r.x() && p.y() > r.y())) ? i : right_index;
  }
  const Vector2 left = points[left_index], right = points[right_index];
  const Orientation_2 orientation(largest_coordinate);
  // The points below the chord left -> right go to hull[0, below), those above it to
  // hull[n, n + above); the points on it (left and right among them) are not hull vertices
  // of either chain.
  if (hull.size() < 3 * n + 3) hull.resize(3 * n + 3);  // (grows only: no refilling)
  Vector2* below = hull.data();
  Vector2* above = hull.data() + n;
  std::size_t below_count = 0, above_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == left_index || i == right_index) continue;
    const Vector2& p = points[i];
    const CGAL::Orientation side = orientation(left, right, p);
    below[below_count] = p;
    above[above_count] = p;
    below_count += side == CGAL::RIGHT_TURN;
    above_count += side == CGAL::LEFT_TURN;
  }
  const auto before = [](const Vector2& a, const Vector2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::sort(below, below + below_count, before);
  std::sort(above, above + above_count, [&](const Vector2& a, const Vector2& b) { return before(b, a); });
  // One scan over left, the lower points by increasing x, right, the upper points by
  // decreasing x, and left again, keeping left turns only (Andrew's monotone chain).
  Vector2* chain = hull.data() + 2 * n;
  std::size_t k = 0;
  const auto push = [&](const Vector2& p) {
    while (k >= 2 && orientation(chain[k - 2], chain[k - 1], p) != CGAL::LEFT_TURN) --k;
    chain[k++] = p;
  };
  push(left);
  std::for_each(below, below + below_count, push);
  push(right);
  std::for_each(above, above + above_count, push);
  push(left);
  double twice_area = 0.0;
  Vector2 weighted = Vector2::Zero();
  for (std::size_t i = 0; i + 1 < k; ++i) {  // chain[k - 1] is chain[0] again
    const double w = cross(chain[i], chain[i + 1]);
    twice_area += w;
    weighted += w * (chain[i] + chain[i + 1]);
  }
  return {twice_area, weighted};
}

/// returns Q_G = w1 S / (4 pi) - w2 |g_c|^2 of the forces' tips (eq. 3.7); sorts `tips`,
/// `hull` is a work buffer. Floating point.
double quality_q_g(std::vector<Vector2>& tips, std::vector<Vector2>& hull, const Geometric_options& options) {
  // The thesis's forces are at most 2 long (unit edges; a few ulps of rounding on top).
  constexpr double largest_force = 2.0 + 0x1p-30;
  const auto [twice_area, weighted] = convex_hull_moments(tips, largest_force, hull);
  if (twice_area <= 0.0) return 0.0;
  const Vector2 centroid = weighted / (3.0 * twice_area);
  return options.w1 * (0.5 * twice_area) / (4.0 * std::numbers::pi) - options.w2 * centroid.squaredNorm();
}

/// returns a unit direction d with d . f <= 0 for every force (the contacts cannot push o
/// along d), from the span witnesses. Floating point.
Vector2 blocked_direction(const Exact_outcome& outcome) {
  const auto& d = outcome.directions;
  const Vector2 reference = d[outcome.reference].normalized();
  Vector2 middle;  // a direction every force leans towards (f . middle >= 0)
  if (outcome.opposite >= 0) {
    middle = outcome.most_counterclockwise >= 0 ? perp(reference) : -perp(reference);
  } else if (outcome.most_counterclockwise >= 0 && outcome.most_clockwise >= 0) {
    const Vector2 ccw = d[outcome.most_counterclockwise].normalized(), cw = d[outcome.most_clockwise].normalized();
    middle = outcome.span == Span::boundary ? Vector2(-perp(ccw)) : Vector2(ccw + cw);
  } else if (outcome.most_counterclockwise >= 0) {
    middle = reference + d[outcome.most_counterclockwise].normalized();
  } else if (outcome.most_clockwise >= 0) {
    middle = reference + d[outcome.most_clockwise].normalized();
  } else {
    middle = reference;
  }
  return -middle.normalized();
}

}  // namespace

Pair_configuration classify_pair(const Cone_edge_2& first, const Cone_edge_2& second, const Vector2& origin) {
  return run_filtered([&]<class NT>(const Sign_test<NT>& sign) {
    return classify(make_edge<NT>(first.point, first.direction, origin, sign),
                    make_edge<NT>(second.point, second.direction, origin, sign), sign);
  });
}

struct Geometric_checker::Impl {
  Geometric_options options;
  Geometric_result result;
  Force_records records;
  Exact_outcome outcome;
  std::vector<Vector2> unit_edges, tips, hull;  // work buffers
};

Geometric_checker::Geometric_checker(Geometric_options options) : m_impl(std::make_unique<Impl>()) {
  m_impl->options = options;
}
Geometric_checker::~Geometric_checker() = default;
Geometric_checker::Geometric_checker(Geometric_checker&&) noexcept = default;
Geometric_checker& Geometric_checker::operator=(Geometric_checker&&) noexcept = default;

const Geometric_result& Geometric_checker::check(const Grasp_2& grasp) {
  Impl& impl = *m_impl;
  Geometric_result& result = impl.result;
  result.decided_by = analyse_exactly(grasp.contacts, grasp.origin, impl.options.first_stage, impl.records, impl.outcome);
  const Exact_outcome& outcome = impl.outcome;
  result.moments_of_both_signs = outcome.has_positive_moment && outcome.has_negative_moment;

  Verdict& verdict = result.verdict;
  verdict.certificate.spanning.clear();  // keeps its capacity: no allocation in the hot loop
  verdict.certificate.unresisted_wrench.reset();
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

  // The forces through o with the thesis's magnitudes: reported, and the tips of Q_G's polygon.
  result.forces.clear();
  const bool quality_wanted = verdict.force_closure() && impl.options.compute_quality;
  if (impl.options.keep_forces || quality_wanted) {
    unit_edges_of(grasp.contacts, impl.unit_edges);
    impl.tips.resize(impl.records.size());
    for (std::size_t i = 0; i < impl.records.size(); ++i)
      impl.tips[i] = thesis_force(impl.records[i], outcome.directions[i], impl.unit_edges);
    if (impl.options.keep_forces)
      for (std::size_t i = 0; i < impl.records.size(); ++i) {
        const Force_record& record = impl.records[i];
        result.forces.push_back({impl.tips[i], record.first, record.second, record.configuration});
      }
    if (quality_wanted) verdict.quality.q_g = quality_q_g(impl.tips, impl.hull, impl.options);  // reorders tips
  }

  if (!impl.options.compute_certificate && !verdict.force_closure()) return result;
  if (verdict.force_closure()) {
    if (impl.options.keep_forces)
      for (const Force_through_origin& force : result.forces) verdict.certificate.spanning.emplace_back(force.force);
  } else {
    // An external wrench (force, torque about o) the contacts cannot balance.
    Eigen::Vector3d unresisted;
    if (!result.moments_of_both_signs) {
      // Contact moments about o have one sign (or none): a pure torque of the other sign
      // cannot be produced, so an external torque of this sign is not resisted.
      const bool only_negative = outcome.has_negative_moment && !outcome.has_positive_moment;
      unresisted = Eigen::Vector3d(0, 0, only_negative ? -1.0 : 1.0);
    } else {
      // The forces through o miss a direction d: the contacts cannot push o along d, so an
      // external push along -d through o is not resisted.
      const Vector2 blocked = outcome.directions.empty() ? Vector2::UnitX() : blocked_direction(outcome);
      unresisted = Eigen::Vector3d(-blocked.x(), -blocked.y(), 0.0);
    }
    verdict.certificate.unresisted_wrench = unresisted;
  }
  return result;
}

Geometric_result check_geometric(const Grasp_2& grasp, const Geometric_options& options) {
  Geometric_checker checker(options);
  return checker.check(grasp);
}

}  // namespace poinsot
