/// The planar central-axis test (SPEC 2). The exact part is one algorithm templated on the
/// number type: it runs first on plain doubles with a semi-static error bound per tested
/// quantity, then, if any sign is uncertain, on CGAL intervals (upward rounding), and last on
/// exact rationals. Its output is combinatorial (signs, which pairs give a
/// force through o, whether those forces positively span the plane, and which forces are the
/// extreme ones); the floating-point part afterwards computes the forces' magnitudes, Q_G and
/// the certificate from it.

#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/friction_cone.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/ch_graham_andrew.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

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

/// The cheapest filter: a semi-static one. The analysis runs in plain doubles; each sign test
/// compares the value with an a-priori bound on its rounding error, derived once per grasp
/// from R = max |c - o| and V = max |z| (1 + mu) (coordinates), for the three kinds of
/// quantity the analysis tests (see `static_bounds`). A value within its bound — in
/// particular every exact zero — is reported uncertain (the exception CGAL's intervals
/// throw), and the analysis moves on to intervals, then exact rationals. Each value carries
/// its polynomial degree in (lever, direction) so that only the expressions the bounds were
/// derived for can decide a sign; anything else is uncertain.
struct Static_double {
  /// lever degree * 8 + direction degree; negative for expressions the bounds do not cover.
  static constexpr int uncovered = -(1 << 20);
  double value = 0.0;
  int degree = uncovered;
  Static_double() = default;
  Static_double(double v) : value(v), degree(0) {}  // a scalar (mu, +-1)
  Static_double(double v, int code) : value(v), degree(code) {}
};
constexpr int degree_code(int lever, int direction) { return 8 * lever + direction; }
/// An input position (contact point, origin): `position - position` is a lever c - o, whose
/// rounding the bounds assume. (A difference of two levers would have the lever code with a
/// larger error; the analysis forms none before a sign the filter cannot certify — the
/// collinearity test of `classify` follows an exactly-zero cross product, which is never
/// certain here.)
constexpr int position_code = 1 << 10;

inline int sum_code(int a, int b) {
  if (a != b) return Static_double::uncovered;
  return a == position_code ? degree_code(1, 0) : a;
}

/// Error bounds of the analysis's tested quantities by degree code (u = 2^-53; 1% margin over
/// the derivation): moment t = r x v: 11 u R V; force coordinate |t_k| v_j + |t_j| v_k:
/// 40 u R V^2; product of two forces (orientation, dot): 720 u R^2 V^4; product of two edge
/// directions (cross, dot): 13 u V^2. Every other code has a NaN bound: never certain.
struct Static_bounds {
  std::array<double, degree_code(2, 4) + 1> by_degree;
  Static_bounds() { by_degree.fill(std::numeric_limits<double>::quiet_NaN()); }
};
thread_local Static_bounds current_static_bounds;

inline Static_double operator+(const Static_double& a, const Static_double& b) {
  return {a.value + b.value, sum_code(a.degree, b.degree)};
}
inline Static_double operator-(const Static_double& a, const Static_double& b) {
  return {a.value - b.value, sum_code(a.degree, b.degree)};
}
inline Static_double operator*(const Static_double& a, const Static_double& b) {
  return {a.value * b.value, a.degree + b.degree};  // stays negative if either is uncovered
}

[[noreturn]] [[gnu::noinline]] void throw_uncertain() {
  throw CGAL::Uncertain_conversion_exception("sign not certain with the static filter");
}

inline CGAL::Sign sign_of(const Static_double& x) {
  const auto& bounds = current_static_bounds.by_degree;
  if (x.degree < 0 || x.degree >= static_cast<int>(bounds.size())) throw_uncertain();
  const double bound = bounds[x.degree];
  if (x.value > bound) return CGAL::POSITIVE;  // false for a NaN bound or value: uncertain
  if (-x.value > bound) return CGAL::NEGATIVE;
  throw_uncertain();
}
Static_double abs_of(const Static_double& x) { return {std::abs(x.value), x.degree}; }
double to_double_of(const Static_double& x) { return x.value; }

/// Inputs of the analysis: positions (contact points, the origin) and normal coordinates.
template <class NT>
NT position(double x) {
  return NT(x);
}
template <>
Static_double position<Static_double>(double x) {
  return {x, position_code};
}
template <class NT>
NT normal_coordinate(double x) {
  return NT(x);
}
template <>
Static_double normal_coordinate<Static_double>(double x) {
  return {x, degree_code(0, 1)};
}

/// returns the static bounds for the grasp, or nothing when magnitudes are so large or small
/// that overflow or underflow could void them (then intervals take over).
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
  auto& b = bounds.by_degree;
  b[degree_code(1, 1)] = 11.0 * 1.01 * u * rv;
  b[degree_code(1, 2)] = 40.0 * 1.01 * u * rv * direction;
  b[degree_code(2, 4)] = 720.0 * 1.01 * u * rv * rv * direction * direction;
  b[degree_code(0, 2)] = 13.0 * 1.01 * u * direction * direction;
  if (!std::isfinite(b[degree_code(2, 4)]) || b[degree_code(2, 4)] < 1e-280 || b[degree_code(0, 2)] < 1e-280)
    return std::nullopt;
  return bounds;
}

template <class NT>
CGAL::Sign sign_of(const NT& value) {
  return CGAL::sign(value);  // for intervals: throws Uncertain_conversion_exception if unsure
}
template <class NT>
NT abs_of(const NT& value) {
  return CGAL::abs(value);
}
template <class NT>
double to_double_of(const NT& value) {
  return CGAL::to_double(value);
}

/// runs `analysis.template operator()<NT>()` with the cheapest number type whose signs are all
/// certain: the static filter (only when `bounds` are given: it covers the analysis's own
/// expressions only), then intervals (upward rounding), then exact rationals. Sets
/// `exact_fallback` when rationals were needed. The result is exact in every case.
template <class Analysis>
auto run_filtered(const Analysis& analysis, const std::optional<Static_bounds>& bounds = std::nullopt,
                  bool* exact_fallback = nullptr) {
  if (exact_fallback) *exact_fallback = false;
  if (bounds) {
    current_static_bounds = *bounds;
    try {
      return analysis.template operator()<Static_double>();
    } catch (const CGAL::Uncertain_conversion_exception&) {
    }
  }
  {
    CGAL::Protect_FPU_rounding<true> upward;
    try {
      return analysis.template operator()<CGAL::Interval_nt<false>>();
    } catch (const CGAL::Uncertain_conversion_exception&) {
    }
  }
  if (exact_fallback) *exact_fallback = true;
  return analysis.template operator()<CGAL::Exact_rational>();
}

/// A cone edge in number type NT: lever r = c - o, direction v, moment t = r x v about o.
template <class NT>
struct Exact_edge {
  NT rx, ry, vx, vy, t;
  CGAL::Sign moment_sign;
};

template <class NT>
Exact_edge<NT> make_edge(const Vector2& point, const Vector2& direction, const Vector2& origin) {
  Exact_edge<NT> edge{position<NT>(point.x()) - position<NT>(origin.x()),
                      position<NT>(point.y()) - position<NT>(origin.y()), normal_coordinate<NT>(direction.x()),
                      normal_coordinate<NT>(direction.y()), NT(0), CGAL::ZERO};
  edge.t = edge.rx * edge.vy - edge.ry * edge.vx;
  edge.moment_sign = sign_of(edge.t);
  return edge;
}

/// returns the cone edge of `contact` on side `side` (0: z + mu perp(z), 1: z - mu perp(z))
/// as an exact expression in NT, about `origin`.
template <class NT>
Exact_edge<NT> make_cone_edge(const Contact_2& contact, int side, const Vector2& origin) {
  const NT zx = normal_coordinate<NT>(contact.normal.x()), zy = normal_coordinate<NT>(contact.normal.y());
  const NT mu(contact.mu);
  const NT sense = side == 0 ? NT(1) : NT(-1);
  Exact_edge<NT> edge{position<NT>(contact.point.x()) - position<NT>(origin.x()),
                      position<NT>(contact.point.y()) - position<NT>(origin.y()),
                      contact.mu == 0.0 ? zx : zx - sense * mu * zy, contact.mu == 0.0 ? zy : zy + sense * mu * zx,
                      NT(0), CGAL::ZERO};
  edge.t = edge.rx * edge.vy - edge.ry * edge.vx;
  edge.moment_sign = sign_of(edge.t);
  return edge;
}

/// classifies a pair of edges (SPEC 2 table), exactly in NT.
template <class NT>
inline Pair_configuration classify(const Exact_edge<NT>& j, const Exact_edge<NT>& k) {
  const CGAL::Sign sj = j.moment_sign, sk = k.moment_sign;
  const bool opposite_moments = sj != CGAL::ZERO && sk == -sj;
  const bool both_through_origin = sj == CGAL::ZERO && sk == CGAL::ZERO;
  if (!opposite_moments && !both_through_origin) return Pair_configuration::no_force_through_origin;
  const bool parallel = sign_of(j.vx * k.vy - j.vy * k.vx) == CGAL::ZERO;
  if (!parallel)
    return both_through_origin ? Pair_configuration::a_concurrent_at_origin
                               : Pair_configuration::b_concurrent_origin_between;
  const bool same_sense = sign_of(j.vx * k.vx + j.vy * k.vy) == CGAL::POSITIVE;
  if (both_through_origin)
    return same_sense ? Pair_configuration::e_collinear_same_sense : Pair_configuration::f_collinear_opposite_sense;
  if (same_sense) return Pair_configuration::c_parallel_same_sense;
  // Opposite senses, opposite moments: outside the strip, or on one line (they cancel).
  const bool collinear = sign_of((k.rx - j.rx) * j.vy - (k.ry - j.ry) * j.vx) == CGAL::ZERO;
  return collinear ? Pair_configuration::collinear_opposite_balanced : Pair_configuration::d_parallel_opposite_outside;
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
template <class NT, class Directions>
void decide_span(const Directions& directions, Exact_outcome& outcome) {
  outcome.span = Span::open_half_plane;
  outcome.reference = outcome.most_counterclockwise = outcome.most_clockwise = outcome.opposite = -1;
  if (directions.empty()) return;
  const Exact_direction<NT>& f0 = directions.front();
  auto orientation = [](const Exact_direction<NT>& u, const Exact_direction<NT>& v) {
    return sign_of(u.x * v.y - u.y * v.x);
  };
  outcome.reference = 0;
  int left = -1, right = -1, opposite = -1;
  for (int i = 1; i < static_cast<int>(directions.size()); ++i) {
    const Exact_direction<NT>& f = directions[i];
    const CGAL::Sign side = orientation(f0, f);
    if (side == CGAL::POSITIVE) {
      if (left < 0 || orientation(directions[left], f) == CGAL::POSITIVE) left = i;
    } else if (side == CGAL::NEGATIVE) {
      if (right < 0 || orientation(directions[right], f) == CGAL::NEGATIVE) right = i;
    } else if (opposite < 0 && sign_of(f0.x * f.x + f0.y * f.y) == CGAL::NEGATIVE) {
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

/// The exact part of the test in number type NT (SPEC 2 Steps I and II).
template <class NT>
void analyse(const std::vector<Contact_2>& contacts, const Vector2& origin, std::vector<Force_record>& forces,
             Exact_outcome& outcome) {
  // Small inline buffers: grasps of up to 8 frictional contacts allocate nothing.
  boost::container::small_vector<Exact_edge<NT>, 16> edges;
  boost::container::small_vector<Exact_direction<NT>, 64> directions;
  for (const Contact_2& contact : contacts)
    for (int side = 0; side < (contact.mu == 0.0 ? 1 : 2); ++side) edges.push_back(make_cone_edge<NT>(contact, side, origin));

  forces.clear();
  outcome.has_positive_moment = outcome.has_negative_moment = outcome.balanced_pair = false;
  // Edges by the sign of their moment about o (Step I).
  boost::container::small_vector<int, 16> positive, negative, through_origin;
  for (int j = 0; j < static_cast<int>(edges.size()); ++j) {
    const CGAL::Sign sign = edges[j].moment_sign;
    (sign == CGAL::POSITIVE ? positive : sign == CGAL::NEGATIVE ? negative : through_origin).push_back(j);
  }
  outcome.has_positive_moment = !positive.empty();
  outcome.has_negative_moment = !negative.empty();
  // Step II. An edge through o is itself a force through o; two of them on one line in the
  // same sense (case e) add the thesis's summed force v_j + v_k, which Q_G's polygon uses
  // (cases a and f need nothing more).
  for (std::size_t a = 0; a < through_origin.size(); ++a) {
    const Exact_edge<NT>& ej = edges[through_origin[a]];
    forces.push_back({through_origin[a], -1, Pair_configuration::edge_through_origin});
    directions.push_back({ej.vx, ej.vy});
    for (std::size_t b = a + 1; b < through_origin.size(); ++b)
      if (classify(ej, edges[through_origin[b]]) == Pair_configuration::e_collinear_same_sense) {
        forces.push_back({through_origin[a], through_origin[b], Pair_configuration::e_collinear_same_sense});
        directions.push_back({ej.vx, ej.vy});
      }
  }
  // Pairs with strictly opposite moments (cases b, c, d, or a balanced pair).
  for (const int j : positive) {
    for (const int k : negative) {
      const Exact_edge<NT>& ej = edges[j];
      const Exact_edge<NT>& ek = edges[k];
      const Pair_configuration configuration = classify(ej, ek);
      if (configuration == Pair_configuration::collinear_opposite_balanced) {
        outcome.balanced_pair = true;
        continue;
      }
      // |t_k| v_j + |t_j| v_k has zero moment about o (SPEC 2, the unifying rule).
      const NT weight_j = abs_of(ek.t), weight_k = abs_of(ej.t);
      forces.push_back({std::min(j, k), std::max(j, k), configuration});
      directions.push_back({weight_j * ej.vx + weight_k * ek.vx, weight_j * ej.vy + weight_k * ek.vy});
    }
  }
  decide_span<NT>(directions, outcome);
  outcome.directions.resize(directions.size());
  for (std::size_t i = 0; i < directions.size(); ++i)
    outcome.directions[i] = {to_double_of(directions[i].x), to_double_of(directions[i].y)};
}

/// runs the analysis with filtered arithmetic (run_filtered); returns whether exact
/// rationals were needed. Exact.
bool analyse_exactly(const std::vector<Contact_2>& contacts, const Vector2& origin, std::vector<Force_record>& forces,
                     Exact_outcome& outcome) {
  bool exact_fallback = false;
  run_filtered([&]<class NT>() { analyse<NT>(contacts, origin, forces, outcome); return 0; },
               static_bounds(contacts, origin), &exact_fallback);
  return exact_fallback;
}

/// The floating-point unit cone edges, in the order of the exact analysis.
void unit_edges_of(const std::vector<Contact_2>& contacts, std::vector<Vector2>& edges) {
  edges.clear();
  for (const Contact_2& contact : contacts) {
    const Cone_edges_2 cone = unit_cone_edges(contact);
    for (int j = 0; j < cone.count; ++j) edges.push_back(cone.edges[j]);
  }
}

/// returns the force through o with the thesis's magnitude (unit edges, SPEC 2 table).
Vector2 thesis_force(const Force_record& record, const Vector2& exact_direction, const std::vector<Vector2>& unit) {
  const Vector2 direction = exact_direction.normalized();
  switch (record.configuration) {
    case Pair_configuration::edge_through_origin: return unit[record.first];
    case Pair_configuration::c_parallel_same_sense:
    case Pair_configuration::e_collinear_same_sense: return unit[record.first] + unit[record.second];
    case Pair_configuration::b_concurrent_origin_between:
      return (unit[record.first].dot(direction) + unit[record.second].dot(direction)) * direction;
    default: return direction;  // (d): v_j or v_k, a unit force
  }
}

/// returns Q_G = w1 S / (4 pi) - w2 |g_c|^2 of the forces' tips (eq. 3.7). Floating point.
double quality_q_g(const std::vector<Force_through_origin>& forces, const Geometric_options& options) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  thread_local std::vector<Kernel::Point_2> tips, hull;
  tips.clear();
  hull.clear();
  for (const Force_through_origin& force : forces) tips.emplace_back(force.force.x(), force.force.y());
  CGAL::ch_graham_andrew(tips.begin(), tips.end(), std::back_inserter(hull));
  double twice_area = 0.0;
  Vector2 weighted = Vector2::Zero();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Kernel::Point_2& p = hull[i];
    const Kernel::Point_2& q = hull[(i + 1) % hull.size()];
    const double w = p.x() * q.y() - p.y() * q.x();
    twice_area += w;
    weighted += w * Vector2(p.x() + q.x(), p.y() + q.y());
  }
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
  return run_filtered([&]<class NT>() {
    return classify(make_edge<NT>(first.point, first.direction, origin), make_edge<NT>(second.point, second.direction, origin));
  });
}

struct Geometric_checker::Impl {
  Geometric_options options;
  Geometric_result result;
  std::vector<Force_record> records;
  Exact_outcome outcome;
  std::vector<Vector2> unit_edges;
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
  result.used_exact_fallback = analyse_exactly(grasp.contacts, grasp.origin, impl.records, impl.outcome);
  const Exact_outcome& outcome = impl.outcome;
  result.moments_of_both_signs = outcome.has_positive_moment && outcome.has_negative_moment;

  Verdict& verdict = result.verdict;
  verdict = Verdict{};
  verdict.method = Method::geometric;
  verdict.exact = true;
  const bool spans = outcome.span == Span::positive;
  const bool equilibrium = outcome.balanced_pair || outcome.span != Span::open_half_plane;
  verdict.closure = (result.moments_of_both_signs && spans) ? Closure::force_closure
                    : equilibrium                          ? Closure::marginal
                                                           : Closure::not_in_equilibrium;

  result.forces.clear();
  const bool needs_forces = impl.options.keep_forces || (verdict.force_closure() && impl.options.compute_quality);
  if (needs_forces) {
    unit_edges_of(grasp.contacts, impl.unit_edges);
    for (std::size_t i = 0; i < impl.records.size(); ++i) {
      const Force_record& record = impl.records[i];
      result.forces.push_back({thesis_force(record, outcome.directions[i], impl.unit_edges), record.first,
                               record.second, record.configuration});
    }
  }

  if (!impl.options.compute_certificate && !verdict.force_closure()) return result;
  if (verdict.force_closure()) {
    if (impl.options.compute_quality) verdict.quality.q_g = quality_q_g(result.forces, impl.options);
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
