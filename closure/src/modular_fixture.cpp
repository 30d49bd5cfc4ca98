/// \file modular_fixture.cpp
/// Modular fixtures on a lattice (SPEC 11; Brost & Goldberg 1996). See modular_fixture.h
/// for the model, the enumeration and the exactness: floating-point pose solving and a
/// conservative pre-filter, then every decision certified with interval arithmetic, and only
/// the poses where an interval cannot decide a sign redone exactly (GMP, CORE expressions).

#include <poinsot/closure/modular_fixture.h>

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon.h>
#include <poinsot/geometry/wrench.h>

#include <CGAL/CORE_Expr.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>
#include <gmpxx.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

namespace poinsot {
namespace {

using Exact = CORE::Expr;
/// Intervals that assume the rounding mode set upwards: each interval stage (the edges'
/// enclosures, one pose with its locators and clamps) sets it once
/// (`CGAL::Protect_FPU_rounding`, an `Upward_rounding`) instead of switching it per
/// operation, and the exact fallbacks and the output inside a stage switch back to
/// round-to-nearest (`Nearest_rounding`: CORE's filters and the reported doubles assume it).
using Interval = CGAL::Interval_nt<false>;
using Upward_rounding = CGAL::Protect_FPU_rounding<true>;
/// restores round-to-nearest for its scope (and the caller's mode after it).
struct Nearest_rounding {
  CGAL::Protect_FPU_rounding<true> guard{CGAL_FE_TONEAREST};
};

/// A point of the plane in number type `NT` (`Exact` or `Interval`).
template <class NT>
struct Point_of {
  NT x, y;
};
using Exact_point = Point_of<Exact>;

Exact exact(double value) { return Exact(value); }
int sign_of(const Exact& value) { return CGAL::sign(value); }
/// the sign of an interval; throws `CGAL::Uncertain_conversion_exception` when it contains 0
/// (the interval cannot decide: the caller redoes the pose exactly).
int sign_of(const Interval& value) { return CGAL::sign(value).make_certain(); }

/// The exact numbers of one edge in number type `NT`.
template <class NT>
struct Edge_numbers {
  Point_of<NT> start, end, normal;  ///< the vertices and the outward normal end - start rotated by -90 degrees
  NT length, offset;                ///< |normal| and the grown line's offset: normal . x = offset
};

/// returns the square root of `value` >= 0, as the rounded double when that is exact (an
/// axis-aligned edge's length, a perfect-square discriminant): CORE then keeps a rational
/// expression, whose exact zeros are cheap to prove, instead of a radical.
Exact exact_sqrt(const Exact& value) {
  const double root = std::sqrt(CGAL::to_double(value));
  if (std::isfinite(root) && sign_of(Exact(root) * Exact(root) - value) == 0) return Exact(root);
  return CGAL::sqrt(value);
}

using Rational = mpq_class;

/// returns the rational as a CORE leaf (a shallow expression: its zeros are cheap to prove).
Exact leaf(const Rational& value) { return Exact(CORE::BigRat(value.get_mpq_t())); }

/// returns the square root of a rational when it is the rounded double exactly.
std::optional<Rational> rational_sqrt(const Rational& value) {
  if (sgn(value) < 0) return std::nullopt;
  const double root = std::sqrt(value.get_d());
  if (!std::isfinite(root)) return std::nullopt;
  const Rational q(root);
  if (q * q == value) return q;
  return std::nullopt;
}

/// The part's edges with everything the enumeration needs, in floating point and exactly.
struct Part_edge {
  Vector2 start, end;        ///< vertices k, k+1 (counter-clockwise polygon)
  Vector2 normal;            ///< outward, unnormalised: perp(end - start)
  double length = 0.0;       ///< |normal|
  double offset = 0.0;       ///< normal . start + r |normal|: the grown line is normal . x = offset
  double offset_magnitude = 0.0;  ///< |n_x s_x| + |n_y s_y| + r |n|: the offset's terms, for error bounds
  Vector2 grown_start, grown_end;  ///< the edge grown outwards by r
  Edge_numbers<Exact> exact;
  Edge_numbers<Interval> interval;  ///< enclosures of the exact numbers
  Rational rational_normal_x, rational_normal_y;  ///< the normal, exactly
  std::optional<Rational> rational_length, rational_offset;  ///< when |normal| is rational
};

double segment_distance_to_point(const Vector2& a, const Vector2& b, const Vector2& p) {
  const Vector2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

double cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segments_cross(const Vector2& a, const Vector2& b, const Vector2& c, const Vector2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

/// The range of distances between a point of one segment and a point of the other.
std::pair<double, double> distance_range(const Part_edge& first, const Part_edge& second) {
  const Vector2 a = first.grown_start, b = first.grown_end, c = second.grown_start, d = second.grown_end;
  double low = std::min({segment_distance_to_point(c, d, a), segment_distance_to_point(c, d, b),
                         segment_distance_to_point(a, b, c), segment_distance_to_point(a, b, d)});
  if (segments_cross(a, b, c, d)) low = 0.0;
  const double high = std::max({(a - c).norm(), (a - d).norm(), (b - c).norm(), (b - d).norm()});
  return {low, high};
}

/// A part pose `world = R p + t`, floating point or in number type `NT`.
struct Pose {
  double cosine = 1.0, sine = 0.0;
  Vector2 translation = Vector2::Zero();
  /// proven bounds on the distance of this floating-point pose from the exact root it
  /// approximates (`Lattice_enumerator::bound_pose_error`): cos and sin are each within
  /// `rotation_error`, each coordinate of t within `translation_error`; infinite when the
  /// pose is too ill-conditioned to bound (the pre-filters then pass it to the certified stages)
  double rotation_error = 0.0, translation_error = 0.0;
  bool bounded() const { return rotation_error < kInfinity && translation_error < kInfinity; }
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
};

/// the unit roundoff of doubles
constexpr double unit_roundoff = 0x1p-53;

double l1(const Vector2& v) { return std::abs(v.x()) + std::abs(v.y()); }
template <class NT>
struct Pose_of {
  NT cosine, sine;
  Point_of<NT> translation;
};
using Exact_pose = Pose_of<Exact>;

/// returns the part-frame position of the world point (x, y): R^T (x - t).
Vector2 to_part(const Pose& pose, const Vector2& world) {
  const Vector2 d = world - pose.translation;
  return {pose.cosine * d.x() + pose.sine * d.y(), -pose.sine * d.x() + pose.cosine * d.y()};
}
template <class NT>
Point_of<NT> to_part(const Pose_of<NT>& pose, const Point_of<NT>& world) {
  const NT dx = world.x - pose.translation.x, dy = world.y - pose.translation.y;
  return {pose.cosine * dx + pose.sine * dy, -pose.sine * dx + pose.cosine * dy};
}

/// The enumeration state for one polygon.
class Lattice_enumerator {
 public:
  Lattice_enumerator(const Polygon_2& polygon, const Lattice_fixture_options& options)
      : m_polygon(polygon), m_options(options) {
    m_pitch = options.pitch;
    m_radius = options.locator_radius;
    m_stroke = options.clamp_stroke < 0.0 ? options.pitch : options.clamp_stroke;
    m_exact_pitch = exact(m_pitch);
    m_exact_radius = exact(m_radius);
    m_exact_stroke = exact(m_stroke);
    m_interval_pitch = Interval(m_pitch);
    m_interval_radius = Interval(m_radius);
    m_interval_stroke = Interval(m_stroke);
    m_r_max = polygon.max_distance_from(polygon.centroid());
    for (const Vector2& v : polygon.vertices()) m_vertex_reach = std::max(m_vertex_reach, l1(v));
    // the pre-filters' own rounding: a few u of the largest coordinate in play (the part's, in
    // its frame, and the plate's), far below 1e-7 of it
    m_margin = 1e-7 * std::max({polygon.size_scale(), m_pitch, m_vertex_reach,
                                m_pitch * std::max(options.plate_width, options.plate_height)});
    const std::size_t n = polygon.size();
    for (std::size_t k = 0; k < n; ++k) {
      Part_edge edge;
      edge.start = polygon.vertex(k);
      edge.end = polygon.vertex(k + 1);
      const Vector2 along = edge.end - edge.start;
      edge.normal = Vector2(along.y(), -along.x());
      edge.length = edge.normal.norm();
      edge.offset = edge.normal.dot(edge.start) + m_radius * edge.length;
      edge.offset_magnitude =
          std::abs(edge.normal.x() * edge.start.x()) + std::abs(edge.normal.y() * edge.start.y()) + m_radius * edge.length;
      const Vector2 shift = m_radius * edge.normal / edge.length;
      edge.grown_start = edge.start + shift;
      edge.grown_end = edge.end + shift;
      edge.exact.start = {exact(edge.start.x()), exact(edge.start.y())};
      edge.exact.end = {exact(edge.end.x()), exact(edge.end.y())};
      edge.rational_normal_x = Rational(edge.end.y()) - Rational(edge.start.y());
      edge.rational_normal_y = Rational(edge.start.x()) - Rational(edge.end.x());
      edge.exact.normal = {leaf(edge.rational_normal_x), leaf(edge.rational_normal_y)};
      const Rational length2 = edge.rational_normal_x * edge.rational_normal_x + edge.rational_normal_y * edge.rational_normal_y;
      edge.rational_length = rational_sqrt(length2);
      const Rational along_start = edge.rational_normal_x * Rational(edge.start.x()) + edge.rational_normal_y * Rational(edge.start.y());
      if (edge.rational_length) {
        edge.rational_offset = along_start + Rational(m_radius) * *edge.rational_length;
        edge.exact.length = leaf(*edge.rational_length);
        edge.exact.offset = leaf(*edge.rational_offset);
      } else {
        edge.exact.length = CGAL::sqrt(leaf(length2));
        edge.exact.offset = leaf(along_start) + m_exact_radius * edge.exact.length;
      }
      // enclosures: the vertices are doubles, the rest is computed in interval arithmetic
      const Upward_rounding upward;
      Edge_numbers<Interval>& in = edge.interval;
      in.start = {Interval(edge.start.x()), Interval(edge.start.y())};
      in.end = {Interval(edge.end.x()), Interval(edge.end.y())};
      in.normal = {in.end.y - in.start.y, in.start.x - in.end.x};
      in.length = CGAL::sqrt(in.normal.x * in.normal.x + in.normal.y * in.normal.y);
      in.offset = in.normal.x * in.start.x + in.normal.y * in.start.y + Interval(m_radius) * in.length;
      m_edges.push_back(edge);
    }
  }

  using Triple = std::array<int, 3>;
  /// The sorted locator holes and the clamp base relative to the lowest locator hole, the
  /// rail's axis and the push direction: the integer part of a fixture's identity.
  using Cells = std::array<int, 10>;


  /// returns -1, 0 or 1 as `a` is lexicographically before, equal to or after `b` (inline: the
  /// merge compares cells millions of times).
  static int compare_cells(const Cells& a, const Cells& b) {
    for (std::size_t k = 0; k < a.size(); ++k)
      if (a[k] != b[k]) return a[k] < b[k] ? -1 : 1;
    return 0;
  }

  /// What rebuilds one recorded fixture's pose and plunger exactly (`exact_identity`).
  struct Recipe {
    Triple edges{};
    std::array<Lattice_point, 3> holes{};
    int first = 0, second = 1, root_sign = 1, clamp_edge = 0, axis = 0;
    long long line = 0;
    Lattice_point anchor;
  };

  /// One fixture as recorded (before the duplicates are dropped): its identity and the
  /// numbers the reported `Lattice_fixture` is built from (`build_fixture`, only for the
  /// fixtures reported).
  struct Found_fixture {
    Cells cells{};
    /// enclosures of the exact cos, sin, translation minus the anchor hole (x, y) and the
    /// plunger centre's coordinate along the rail minus the anchor's
    std::array<std::pair<double, double>, 5> identity{};
    Recipe recipe;
    Lattice_point shift;     ///< the lattice shift of the first placement on the plate
    Lattice_point base;      ///< the clamp's base hole (before the shift)
    int direction = 1;       ///< the push direction along the rail
    long long placements = 0;
    double cosine = 1.0, sine = 0.0;  ///< the exact pose's, rounded
    Vector2 translation = Vector2::Zero(), clamp_centre = Vector2::Zero();  ///< rounded, before the shift
    double extension = 0.0, quality = 0.0;
  };

  /// The fixtures recorded for one triple of edges, in the order found, and the counters.
  struct Triple_result {
    std::vector<Found_fixture> found;
    Lattice_fixture_statistics statistics;
  };

  /// returns the triples e1 < e2 < e3 of edges, in lexicographic order.
  std::vector<Triple> edge_triples() const {
    std::vector<Triple> triples;
    const int n = static_cast<int>(m_edges.size());
    for (int e1 = 0; e1 < n; ++e1)
      for (int e2 = e1 + 1; e2 < n; ++e2)
        for (int e3 = e2 + 1; e3 < n; ++e3) triples.push_back({e1, e2, e3});
    return triples;
  }

  /// enumerates the fixtures whose locators touch the triple `edges` (see the file comment).
  Triple_result enumerate(const Triple& edges) {
    m_found.clear();
    m_statistics = {};
    enumerate_triple(edges);
    return {std::move(m_found), m_statistics};
  }

  /// merges the triples' fixtures in the given order, dropping every fixture equal to one
  /// kept before (exactly: the same cells and, where the enclosures of the pose and the
  /// plunger overlap, the same exact pose and plunger), and ranks them by quality (ties:
  /// by cells, then pose). The result does not depend on how the triples were scheduled.
  Lattice_fixture_result merge(std::vector<Triple_result>& results) {
    Lattice_fixture_result result;
    std::vector<Found_fixture*> found;  // in the enumeration's order
    for (Triple_result& triple : results) {
      add_statistics(result.statistics, triple.statistics);
      for (Found_fixture& f : triple.found) found.push_back(&f);
    }
    // duplicates have equal cells: within each run of equal cells (in the enumeration's order,
    // by a stable sort), a fixture is dropped when it equals one kept before it
    std::vector<std::size_t> by_cells(found.size());
    for (std::size_t k = 0; k < by_cells.size(); ++k) by_cells[k] = k;
    // (total orders: the parallel sorts give the one sorted sequence)
    tbb::parallel_sort(by_cells.begin(), by_cells.end(), [&](std::size_t a, std::size_t b) {
      const int order = compare_cells(found[a]->cells, found[b]->cells);
      return order != 0 ? order < 0 : a < b;
    });
    std::vector<bool> duplicate(found.size(), false);
    for (std::size_t run = 0; run < by_cells.size();) {
      std::size_t end = run + 1;
      while (end < by_cells.size() && compare_cells(found[by_cells[end]]->cells, found[by_cells[run]]->cells) == 0) ++end;
      for (std::size_t k = run + 1; k < end; ++k)
        for (std::size_t j = run; j < k && !duplicate[by_cells[k]]; ++j)
          if (!duplicate[by_cells[j]] && same_fixture(*found[by_cells[j]], *found[by_cells[k]])) duplicate[by_cells[k]] = true;
      run = end;
    }
    std::vector<Found_fixture*> kept;
    for (std::size_t k = 0; k < found.size(); ++k)
      if (!duplicate[k]) kept.push_back(found[k]);
    auto midpoint = [](const std::pair<double, double>& p) { return 0.5 * (p.first + p.second); };
    std::vector<std::size_t> order(kept.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    // best first; full ties (none expected) keep the enumeration's order
    const auto before = [&](std::size_t a, std::size_t b) {
      const Found_fixture &x = *kept[a], &y = *kept[b];
      if (x.quality != y.quality) return x.quality > y.quality;
      if (const int order = compare_cells(x.cells, y.cells); order != 0) return order < 0;
      for (int k = 0; k < 5; ++k)
        if (midpoint(x.identity[k]) != midpoint(y.identity[k])) return midpoint(x.identity[k]) < midpoint(y.identity[k]);
      return a < b;
    };
    result.count = kept.size();
    const std::size_t reported = m_options.top > 0 ? std::min(m_options.top, kept.size()) : kept.size();
    if (reported < order.size())
      std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(reported), order.end(), before);
    else
      tbb::parallel_sort(order.begin(), order.end(), before);
    result.fixtures.resize(reported);
    tbb::parallel_for(std::size_t(0), reported, [&](std::size_t k) { result.fixtures[k] = build_fixture(*kept[order[k]]); });
    return result;
  }

 private:
  static void add_statistics(Lattice_fixture_statistics& total, const Lattice_fixture_statistics& part) {
    total.edge_triples += part.edge_triples;
    total.locator_triples += part.locator_triples;
    total.poses += part.poses;
    total.interval_poses += part.interval_poses;
    total.exact_poses += part.exact_poses;
    total.located_poses += part.located_poses;
    total.clamp_candidates += part.clamp_candidates;
    total.degenerate_families += part.degenerate_families;
    total.off_plate += part.off_plate;
  }

  /// true when the two recorded fixtures are the same fixture (up to the lattice's
  /// translations), decided exactly: the cells equal and the exact pose and plunger equal
  /// (certified different as soon as one pair of enclosures is disjoint).
  bool same_fixture(const Found_fixture& a, const Found_fixture& b) const {
    if (compare_cells(a.cells, b.cells) != 0) return false;
    for (int k = 0; k < 5; ++k)
      if (a.identity[k].second < b.identity[k].first || b.identity[k].second < a.identity[k].first) return false;
    const std::array<Exact, 5> x = exact_identity(a.recipe), y = exact_identity(b.recipe);
    for (int k = 0; k < 5; ++k)
      if (sign_of(x[k] - y[k]) != 0) return false;
    return true;
  }

  /// the exact values enclosed by `Found_fixture::identity`, rebuilt from the recipe.
  std::array<Exact, 5> exact_identity(const Recipe& recipe) const {
    Exact_pose pose{};
    if (!exact_pose_of(recipe.edges, recipe.holes, exact_lambda(recipe.edges), recipe.first, recipe.second,
                       recipe.root_sign, pose))
      throw Error("lattice fixture: internal error: a recorded pose has no exact counterpart");
    const Edge_numbers<Exact>& edge = m_edges[recipe.clamp_edge].exact;
    const Exact_point m = rotate(pose, edge.normal);
    const Exact right = m.x * pose.translation.x + m.y * pose.translation.y + edge.offset;
    const Exact fixed = m_exact_pitch * Exact(static_cast<double>(recipe.line));
    const Exact m_along = recipe.axis == 0 ? m.x : m.y, m_across = recipe.axis == 0 ? m.y : m.x;
    const Exact free = (right - m_across * fixed) / m_along;
    const Exact_point anchor = exact_hole(recipe.anchor);
    return {pose.cosine, pose.sine, pose.translation.x - anchor.x, pose.translation.y - anchor.y,
            free - (recipe.axis == 0 ? anchor.x : anchor.y)};
  }

  /// lambda_k: the combination of the triple's normals that vanishes (exactly).
  std::array<Exact, 3> exact_lambda(const Triple& edges) const {
    const Edge_numbers<Exact>& a = m_edges[edges[0]].exact;
    const Edge_numbers<Exact>& b = m_edges[edges[1]].exact;
    const Edge_numbers<Exact>& c = m_edges[edges[2]].exact;
    return {b.normal.x * c.normal.y - b.normal.y * c.normal.x, c.normal.x * a.normal.y - c.normal.y * a.normal.x,
            a.normal.x * b.normal.y - a.normal.y * b.normal.x};
  }

  void enumerate_triple(const Triple& edges) {
    ++m_statistics.edge_triples;
    const Part_edge& a = m_edges[edges[0]];
    const Part_edge& b = m_edges[edges[1]];
    const Part_edge& c = m_edges[edges[2]];
    const std::array<Exact, 3> lambda = exact_lambda(edges);
    if (sign_of(lambda[0]) == 0 && sign_of(lambda[1]) == 0 && sign_of(lambda[2]) == 0) return;  // three parallel normals: never form closure
    const Float_lambda float_lambda = floating_lambda(edges);
    // the pair of non-parallel normals that gives the translation
    int first = 0, second = 1;
    if (sign_of(lambda[2]) != 0) first = 0, second = 1;
    else if (sign_of(lambda[1]) != 0) first = 0, second = 2;
    else first = 1, second = 2;
    const auto [low12, high12] = distance_range(a, b);
    const auto [low13, high13] = distance_range(a, c);
    const auto [low23, high23] = distance_range(b, c);
    auto within = [&](double distance, double low, double high) {
      return distance >= low - m_margin && distance <= high + m_margin;
    };
    const int reach12 = static_cast<int>(std::ceil((high12 + m_margin) / m_pitch));
    const int reach13 = static_cast<int>(std::ceil((high13 + m_margin) / m_pitch));
    const int reach23 = static_cast<int>(std::ceil((high23 + m_margin) / m_pitch));
    // the holes of one fixture span at most the plate: |i| <= W, |j| <= H between any two
    const int width = m_options.plate_width, height = m_options.plate_height;
    for (int i2 = std::max(-reach12, -width); i2 <= std::min(reach12, width); ++i2)
      for (int j2 = std::max(-reach12, -height); j2 <= std::min(reach12, height); ++j2) {
        if (i2 == 0 && j2 == 0) continue;
        if (!within(m_pitch * lattice_length(i2, j2), low12, high12)) continue;
        const int i_low = std::max({-reach13, i2 - reach23, std::max(0, i2) - width});
        const int i_high = std::min({reach13, i2 + reach23, std::min(0, i2) + width});
        const int j_low = std::max({-reach13, j2 - reach23, std::max(0, j2) - height});
        const int j_high = std::min({reach13, j2 + reach23, std::min(0, j2) + height});
        for (int i3 = i_low; i3 <= i_high; ++i3)
          for (int j3 = j_low; j3 <= j_high; ++j3) {
            if ((i3 == 0 && j3 == 0) || (i3 == i2 && j3 == j2)) continue;
            if (!within(m_pitch * lattice_length(i3, j3), low13, high13)) continue;
            if (!within(m_pitch * lattice_length(i3 - i2, j3 - j2), low23, high23)) continue;
            ++m_statistics.locator_triples;
            solve_poses(edges, {Lattice_point{0, 0}, Lattice_point{i2, j2}, Lattice_point{i3, j3}}, lambda, float_lambda,
                        first, second);
          }
      }
  }

  Vector2 hole(const Lattice_point& p) const { return m_pitch * Vector2(p.i, p.j); }
  /// |(i, j)|, correctly rounded (i^2 + j^2 is an exact double for plates up to 10^5 holes).
  static double lattice_length(int i, int j) {
    const double x = i, y = j;
    return std::sqrt(x * x + y * y);
  }
  /// the numbers of one kind (`Exact` or `Interval`) of an edge and of the options
  template <class NT>
  static const Edge_numbers<NT>& numbers(const Part_edge& edge) {
    if constexpr (std::is_same_v<NT, Exact>) return edge.exact;
    else return edge.interval;
  }
  template <class NT>
  const NT& pitch_as() const {
    if constexpr (std::is_same_v<NT, Exact>) return m_exact_pitch;
    else return m_interval_pitch;
  }
  template <class NT>
  const NT& radius_as() const {
    if constexpr (std::is_same_v<NT, Exact>) return m_exact_radius;
    else return m_interval_radius;
  }
  template <class NT>
  const NT& stroke_as() const {
    if constexpr (std::is_same_v<NT, Exact>) return m_exact_stroke;
    else return m_interval_stroke;
  }
  template <class NT>
  Point_of<NT> hole_as(const Lattice_point& p) const { return {pitch_as<NT>() * NT(p.i), pitch_as<NT>() * NT(p.j)}; }
  Exact_point exact_hole(const Lattice_point& p) const { return hole_as<Exact>(p); }

  /// lambda_k of `exact_lambda` in floating point, from the floating-point normals, with
  /// `magnitude[k]` = |b_x c_y| + |b_y c_x| (the terms' absolute values, for error bounds).
  struct Float_lambda {
    std::array<double, 3> value{}, magnitude{};
  };
  Float_lambda floating_lambda(const Triple& edges) const {
    Float_lambda l;
    for (int k = 0; k < 3; ++k) {
      const Vector2& b = m_edges[edges[(k + 1) % 3]].normal;
      const Vector2& c = m_edges[edges[(k + 2) % 3]].normal;
      l.value[k] = b.x() * c.y() - b.y() * c.x();
      l.magnitude[k] = std::abs(b.x() * c.y()) + std::abs(b.y() * c.x());
    }
    return l;
  }

  /// The pose equation `A cos + B sin = C` of three locators (floating point), with proven
  /// bounds `error_A`, `error_B`, `error_C` on the distance of A, B, C from their exact values.
  struct Pose_equation {
    double A = 0, B = 0, C = 0, error_A = 0, error_B = 0, error_C = 0;
  };

  /// Standard floating-point error analysis (Higham, *Accuracy and Stability of Numerical
  /// Algorithms*, ch. 2-3), with u = 2^-53: the normals perp(end - start) and the holes
  /// h (i, j) are within u of their exact values per coordinate; a float lambda_k is within
  /// 4u |lambda|_k (its terms' magnitude) of the exact one; `offset` (n . start + r |n|) within
  /// 6u O_k, O_k = |n_x s_x| + |n_y s_y| + r |n|. Then, with P_k, Q_k, O_k the magnitudes of
  /// n.L, n x L and the offset: |A - A*| <= 11u sum |lambda|_k P_k, |B - B*| <= 11u sum
  /// |lambda|_k Q_k, |C - C*| <= 13u sum |lambda|_k O_k (each term's 9u or 11u, plus 2u for the
  /// sum of three), all doubled (`bound_pose_error`'s final factor covers the bounds' own rounding).
  Pose_equation pose_equation(const Triple& edges, const std::array<Lattice_point, 3>& holes, const Float_lambda& l) const {
    Pose_equation q;
    double sum_P = 0, sum_Q = 0, sum_O = 0;
    for (int k = 0; k < 3; ++k) {
      const Part_edge& e = m_edges[edges[k]];
      const Vector2 L = hole(holes[k]);
      q.A += l.value[k] * e.normal.dot(L);
      q.B += l.value[k] * cross(e.normal, L);
      q.C += l.value[k] * e.offset;
      sum_P += l.magnitude[k] * (std::abs(e.normal.x() * L.x()) + std::abs(e.normal.y() * L.y()));
      sum_Q += l.magnitude[k] * (std::abs(e.normal.x() * L.y()) + std::abs(e.normal.y() * L.x()));
      sum_O += l.magnitude[k] * e.offset_magnitude;
    }
    q.error_A = 2 * 11 * unit_roundoff * sum_P;
    q.error_B = 2 * 11 * unit_roundoff * sum_Q;
    q.error_C = 2 * 13 * unit_roundoff * sum_O;
    return q;
  }

  void solve_poses(const Triple& edges, const std::array<Lattice_point, 3>& holes, const std::array<Exact, 3>& lambda,
                   const Float_lambda& float_lambda, int first, int second) {
    const Pose_equation q = pose_equation(edges, holes, float_lambda);
    const double A = q.A, B = q.B, C = q.C;
    const double rho2 = A * A + B * B;
    const double scale = std::abs(C) + std::sqrt(rho2) + 1e-300;
    if (std::sqrt(rho2) < 1e-9 * scale) {
      // possibly A = B = 0: decide exactly
      Exact eA, eB, eC;
      exact_coefficients(edges, holes, lambda, eA, eB, eC);
      if (sign_of(eA) == 0 && sign_of(eB) == 0) {
        if (sign_of(eC) == 0) ++m_statistics.degenerate_families;
        return;
      }
    }
    const double D2 = rho2 - C * C;
    // |D2 - D2*| <= error_D2 (first-order terms and the squares of the errors, plus 3u per
    // operation on the squares), so D2 < -error_D2 proves that no pose exists
    const double error_rho2 = 2 * std::abs(A) * q.error_A + 3 * q.error_A * q.error_A + 2 * std::abs(B) * q.error_B +
                              3 * q.error_B * q.error_B + 3 * unit_roundoff * rho2;
    const double error_D2 = error_rho2 + 2 * std::abs(C) * q.error_C + 3 * q.error_C * q.error_C + 6 * unit_roundoff * (rho2 + C * C);
    if (D2 < -error_D2) return;  // no pose (proven)
    const double D = std::sqrt(std::max(D2, 0.0));
    for (int root_sign : {1, -1}) {
      Pose pose;
      pose.cosine = (A * C - root_sign * B * D) / rho2;
      pose.sine = (B * C + root_sign * A * D) / rho2;
      const Part_edge& ea = m_edges[edges[first]];
      const Part_edge& eb = m_edges[edges[second]];
      const Vector2 ma = rotate(pose, ea.normal), mb = rotate(pose, eb.normal);
      const double ba = ma.dot(hole(holes[first])) - ea.offset, bb = mb.dot(hole(holes[second])) - eb.offset;
      const double det = cross(ea.normal, eb.normal);
      pose.translation = Vector2((ba * mb.y() - bb * ma.y()) / det, (ma.x() * bb - mb.x() * ba) / det);
      bound_pose_error(q, rho2, error_rho2, D, error_D2, root_sign, ea, eb, holes[first], holes[second], pose);
      ++m_statistics.poses;
      if (!fits_plate(pose) || !locators_pass_filter(edges, holes, pose)) continue;
      Lazy_exact_pose exact{this, &edges, &holes, &lambda, first, second, root_sign};
      if (decide_with_intervals(edges, holes, first, second, root_sign, pose, exact)) continue;
      if (const Exact_pose* exact_pose = exact.get()) decide(edges, holes, pose, *exact_pose, &exact);
    }
  }

  /// sets `pose.rotation_error` and `pose.translation_error`: proven bounds on the distance of
  /// the floating-point pose (solved as in `solve_poses` from the equation `q`) from the exact
  /// root with the same `root_sign`, when that root exists. First-order error propagation
  /// through each operation with its rounding (u per operation, as in `pose_equation`), every
  /// quotient bounded with its denominator's error (|x/y - x*/y*| <= (|x - x*| + |x/y| |y - y*|)
  /// / (|y| - |y - y*|)), and |sqrt(a) - sqrt(b)| <= min(sqrt|a - b|, |a - b| / sqrt(a)); the
  /// result doubled to cover the bounds' own rounding. Infinite when a denominator's error
  /// reaches half of it (a near-double root of no rotation, nearly parallel edges): such a pose
  /// is not filtered in floating point at all.
  void bound_pose_error(const Pose_equation& q, double rho2, double error_rho2, double D, double error_D2,
                               int root_sign, const Part_edge& ea, const Part_edge& eb, const Lattice_point& hole_a,
                               const Lattice_point& hole_b, Pose& pose) const {
    constexpr double u = unit_roundoff, infinite = Pose::kInfinity;
    pose.rotation_error = pose.translation_error = infinite;
    if (!std::isfinite(pose.cosine) || !std::isfinite(pose.sine) || !pose.translation.allFinite()) return;
    if (!(error_rho2 < 0.5 * rho2)) return;
    const double A = std::abs(q.A), B = std::abs(q.B), C = std::abs(q.C), a = q.error_A, b = q.error_B, c = q.error_C;
    const double error_D = std::min(std::sqrt(error_D2), D > 0 ? error_D2 / D : infinite) + 2 * u * D;
    const double cos_numerator = std::abs(pose.cosine) * rho2, sin_numerator = std::abs(pose.sine) * rho2;
    const double error_cos_numerator =
        a * C + A * c + a * c + b * D + B * error_D + b * error_D + 3 * u * (A * C + B * D);
    const double error_sin_numerator =
        b * C + B * c + b * c + a * D + A * error_D + a * error_D + 3 * u * (B * C + A * D);
    const double denominator = rho2 - error_rho2;
    const double rotation =
        (std::max(error_cos_numerator + cos_numerator * error_rho2 / rho2, error_sin_numerator + sin_numerator * error_rho2 / rho2)) /
            denominator +
        2 * u;
    // m = R n (per coordinate), b = m . h - offset, t = Cramer's rule on the two rows
    const Vector2 ma = rotate(pose, ea.normal), mb = rotate(pose, eb.normal);
    const double error_ma = (rotation + 4 * u) * l1(ea.normal) * 1.5, error_mb = (rotation + 4 * u) * l1(eb.normal) * 1.5;
    const Vector2 ha = hole(hole_a), hb = hole(hole_b);
    const double ba = std::abs(ma.dot(ha) - ea.offset), bb = std::abs(mb.dot(hb) - eb.offset);
    const double error_ba = error_ma * l1(ha) + l1(ma) * u * l1(ha) + 3 * u * (l1(ma.cwiseProduct(ha)) + std::abs(ea.offset)) +
                            6 * u * ea.offset_magnitude;
    const double error_bb = error_mb * l1(hb) + l1(mb) * u * l1(hb) + 3 * u * (l1(mb.cwiseProduct(hb)) + std::abs(eb.offset)) +
                            6 * u * eb.offset_magnitude;
    const double det = std::abs(cross(ea.normal, eb.normal));
    const double error_det = 4 * u * (std::abs(ea.normal.x() * eb.normal.y()) + std::abs(ea.normal.y() * eb.normal.x()));
    if (!(error_det < 0.5 * det)) return;
    const double max_m = std::max({std::abs(ma.x()), std::abs(ma.y()), std::abs(mb.x()), std::abs(mb.y())});
    const double error_numerator = (error_ba + error_bb) * (max_m + std::max(error_ma, error_mb)) +
                                   (ba + bb) * std::max(error_ma, error_mb) + 3 * u * (ba + bb) * max_m;
    const double numerator = std::max(std::abs(pose.translation.x()), std::abs(pose.translation.y())) * det;
    const double translation = (error_numerator + numerator * error_det / det) / (det - error_det) +
                               2 * u * numerator / det;
    pose.rotation_error = 2 * rotation;
    pose.translation_error = 2 * translation;
  }

  /// The exact pose of one candidate, built on first use: the interval stage needs it only
  /// where an interval cannot decide a sign.
  struct Lazy_exact_pose {
    Lattice_enumerator* owner;
    const Triple* edges;
    const std::array<Lattice_point, 3>* holes;
    const std::array<Exact, 3>* lambda;
    int first, second, root_sign;
    bool built = false, exists = false;
    Exact_pose pose{};
    /// the lattice shifts keeping the part's vertices on the plate (`vertex_shifts`), once decided
    std::optional<std::array<long long, 4>> vertex_shifts{};
    /// returns the exact pose, or null when it does not exist (or is a double root's second copy).
    const Exact_pose* get() {
      if (!built) {
        built = true;
        ++owner->m_statistics.exact_poses;
        exists = owner->exact_pose_of(*edges, *holes, *lambda, first, second, root_sign, pose);
      }
      return exists ? &pose : nullptr;
    }
  };

  /// runs `attempt` (interval numbers); when an interval cannot decide a sign, restores the
  /// counters and runs `fallback` (exact numbers) instead.
  template <class Attempt, class Fallback>
  auto certified_or_exact(Attempt attempt, Fallback fallback) {
    const Lattice_fixture_statistics saved = m_statistics;
    try {
      return attempt();
    } catch (const CGAL::Uncertain_conversion_exception&) {
      m_statistics = saved;
      const Nearest_rounding nearest;
      return fallback();
    }
  }

  /// builds the exact pose: rationally when the three edges have rational lengths and the
  /// discriminant is a square (axis-aligned parts), else with CORE radicals; false when it does
  /// not exist (or is the second copy of a double root).
  bool exact_pose_of(const Triple& edges, const std::array<Lattice_point, 3>& holes, const std::array<Exact, 3>& lambda,
                     int first, int second, int root_sign, Exact_pose& exact_pose) const {
    const Part_edge& ea = m_edges[edges[first]];
    const Part_edge& eb = m_edges[edges[second]];
    // exact: rationally when the three edges have rational lengths and the discriminant is a
    // square (axis-aligned parts), else with CORE radicals
    const Part_edge& e1 = m_edges[edges[0]];
    const Part_edge& e2 = m_edges[edges[1]];
    const Part_edge& e3 = m_edges[edges[2]];
    if (e1.rational_length && e2.rational_length && e3.rational_length) {
      const std::array<const Part_edge*, 3> used = {&e1, &e2, &e3};
      const std::array<Rational, 3> q_lambda = {
          e2.rational_normal_x * e3.rational_normal_y - e2.rational_normal_y * e3.rational_normal_x,
          e3.rational_normal_x * e1.rational_normal_y - e3.rational_normal_y * e1.rational_normal_x,
          e1.rational_normal_x * e2.rational_normal_y - e1.rational_normal_y * e2.rational_normal_x};
      Rational qA = 0, qB = 0, qC = 0;
      for (int k = 0; k < 3; ++k) {
        const Rational Lx = Rational(m_pitch) * holes[k].i, Ly = Rational(m_pitch) * holes[k].j;
        qA += q_lambda[k] * (used[k]->rational_normal_x * Lx + used[k]->rational_normal_y * Ly);
        qB += q_lambda[k] * (used[k]->rational_normal_x * Ly - used[k]->rational_normal_y * Lx);
        qC += q_lambda[k] * *used[k]->rational_offset;
      }
      const Rational q_rho2 = qA * qA + qB * qB, qD2 = q_rho2 - qC * qC;
      if (sgn(qD2) < 0 || sgn(q_rho2) == 0) return false;
      if (sgn(qD2) == 0 && root_sign == -1) return false;  // a double root, counted once
      const std::optional<Rational> qD = rational_sqrt(qD2);
      if (qD) {
        const Rational cosine = (qA * qC - root_sign * qB * *qD) / q_rho2;
        const Rational sine = (qB * qC + root_sign * qA * *qD) / q_rho2;
        auto rotated = [&](const Part_edge& e) {
          return std::pair<Rational, Rational>(cosine * e.rational_normal_x - sine * e.rational_normal_y,
                                               sine * e.rational_normal_x + cosine * e.rational_normal_y);
        };
        const auto [max_, may_] = rotated(ea);
        const auto [mbx_, mby_] = rotated(eb);
        const Rational ba_ = max_ * Rational(m_pitch) * holes[first].i + may_ * Rational(m_pitch) * holes[first].j - *ea.rational_offset;
        const Rational bb_ = mbx_ * Rational(m_pitch) * holes[second].i + mby_ * Rational(m_pitch) * holes[second].j - *eb.rational_offset;
        const Rational det_ = ea.rational_normal_x * eb.rational_normal_y - ea.rational_normal_y * eb.rational_normal_x;
        exact_pose.cosine = leaf(cosine);
        exact_pose.sine = leaf(sine);
        exact_pose.translation = {leaf((ba_ * mby_ - bb_ * may_) / det_), leaf((max_ * bb_ - mbx_ * ba_) / det_)};
      } else if (!radical_pose(edges, holes, lambda, first, second, root_sign, exact_pose)) {
        return false;
      }
    } else if (!radical_pose(edges, holes, lambda, first, second, root_sign, exact_pose)) {
      return false;
    }
    return true;
  }

  /// decides the locators and every clamp of one pose whose numbers are in `NT`.
  /// With intervals, each undecided check (the locators, one clamp candidate) is redone
  /// with the exact pose.
  template <class NT>
  void decide(const Triple& edges, const std::array<Lattice_point, 3>& holes, const Pose& pose, const Pose_of<NT>& exact_pose,
              Lazy_exact_pose* exact) {
    bool located = false;
    if constexpr (std::is_same_v<NT, Interval>)
      located = certified_or_exact([&] { return locators_exact(edges, holes, exact_pose); },
                                   [&] {
                                     const Exact_pose* e = exact->get();
                                     return e != nullptr && locators_exact(edges, holes, *e);
                                   });
    else
      located = locators_exact(edges, holes, exact_pose);
    if (!located) return;
    ++m_statistics.located_poses;
    // the clamps' floating-point pre-filter runs in round-to-nearest, each candidate it passes
    // in intervals under the upward mode (`try_clamp`)
    const Nearest_rounding nearest;
    for (int e4 = 0; e4 < static_cast<int>(m_edges.size()); ++e4) clamps(edges, holes, e4, pose, exact_pose, exact);
  }

  /// decides the pose with interval arithmetic (every sign certified, each undecided check
  /// redone exactly); returns false, with the counters as before, when the pose's existence is
  /// undecided (a discriminant near 0): the caller then decides the pose exactly.
  bool decide_with_intervals(const Triple& edges, const std::array<Lattice_point, 3>& holes, int first, int second,
                             int root_sign, const Pose& pose, Lazy_exact_pose& exact) {
    const Lattice_fixture_statistics saved = m_statistics;
    try {
      const Upward_rounding upward;
      std::array<Interval, 3> interval_lambda;
      for (int k = 0; k < 3; ++k) interval_lambda[k] = lambda_interval(edges, k);
      Interval A(0), B(0), C(0);
      for (int k = 0; k < 3; ++k) {
        const Edge_numbers<Interval>& e = m_edges[edges[k]].interval;
        const Point_of<Interval> L = hole_as<Interval>(holes[k]);
        A += interval_lambda[k] * (e.normal.x * L.x + e.normal.y * L.y);
        B += interval_lambda[k] * (e.normal.x * L.y - e.normal.y * L.x);
        C += interval_lambda[k] * e.offset;
      }
      const Interval rho2 = A * A + B * B, D2 = rho2 - C * C;
      if (sign_of(rho2) <= 0) throw CGAL::Uncertain_conversion_exception("no rotation");
      if (sign_of(D2) > 0) {  // two distinct roots (a double root is left to the exact stage)
        const Interval D = CGAL::sqrt(D2);
        Pose_of<Interval> p;
        p.cosine = (A * C - Interval(root_sign) * B * D) / rho2;
        p.sine = (B * C + Interval(root_sign) * A * D) / rho2;
        const Edge_numbers<Interval>& ea = m_edges[edges[first]].interval;
        const Edge_numbers<Interval>& eb = m_edges[edges[second]].interval;
        const Point_of<Interval> ma = rotate(p, ea.normal), mb = rotate(p, eb.normal);
        const Point_of<Interval> ha = hole_as<Interval>(holes[first]), hb = hole_as<Interval>(holes[second]);
        const Interval ba = ma.x * ha.x + ma.y * ha.y - ea.offset, bb = mb.x * hb.x + mb.y * hb.y - eb.offset;
        const Interval det = ea.normal.x * eb.normal.y - ea.normal.y * eb.normal.x;
        p.translation = {(ba * mb.y - bb * ma.y) / det, (ma.x * bb - mb.x * ba) / det};
        ++m_statistics.interval_poses;
        decide(edges, holes, pose, p, &exact);
      }
      return true;
    } catch (const CGAL::Uncertain_conversion_exception&) {
      m_statistics = saved;
      return false;
    }
  }

  /// lambda_k of `enumerate_triple` as an interval.
  Interval lambda_interval(const Triple& edges, int k) const {
    const Point_of<Interval>& b = m_edges[edges[(k + 1) % 3]].interval.normal;
    const Point_of<Interval>& c = m_edges[edges[(k + 2) % 3]].interval.normal;
    return b.x * c.y - b.y * c.x;
  }

  /// builds the exact pose with CORE radicals; false when it does not exist (or is the
  /// second copy of a double root).
  bool radical_pose(const Triple& edges, const std::array<Lattice_point, 3>& holes, const std::array<Exact, 3>& lambda,
                    int first, int second, int root_sign, Exact_pose& exact_pose) const {
    Exact eA, eB, eC;
    exact_coefficients(edges, holes, lambda, eA, eB, eC);
    const Exact erho2 = eA * eA + eB * eB;
    const Exact eD2 = erho2 - eC * eC;
    const int d_sign = sign_of(eD2);
    if (d_sign < 0 || sign_of(erho2) == 0) return false;
    if (d_sign == 0 && root_sign == -1) return false;  // a double root, counted once
    const Exact eD = d_sign == 0 ? Exact(0) : exact_sqrt(eD2);
    exact_pose.cosine = (eA * eC - Exact(root_sign) * eB * eD) / erho2;
    exact_pose.sine = (eB * eC + Exact(root_sign) * eA * eD) / erho2;
    const Part_edge& ea = m_edges[edges[first]];
    const Part_edge& eb = m_edges[edges[second]];
    const Exact_point ema = rotate(exact_pose, ea.exact.normal), emb = rotate(exact_pose, eb.exact.normal);
    const Exact_point ha = exact_hole(holes[first]), hb = exact_hole(holes[second]);
    const Exact eba = ema.x * ha.x + ema.y * ha.y - ea.exact.offset;
    const Exact ebb = emb.x * hb.x + emb.y * hb.y - eb.exact.offset;
    // a rational leaf: its filtered double is the rational's rounding, never 0 for a non-zero
    // determinant (a product difference of nearly parallel normals could round to 0, and CORE
    // then writes a warning file; see `plunger_position`)
    const Exact edet = leaf(ea.rational_normal_x * eb.rational_normal_y - ea.rational_normal_y * eb.rational_normal_x);
    exact_pose.translation = {(eba * emb.y - ebb * ema.y) / edet, (ema.x * ebb - emb.x * eba) / edet};
    return true;
  }

  void exact_coefficients(const Triple& edges, const std::array<Lattice_point, 3>& holes, const std::array<Exact, 3>& lambda,
                          Exact& A, Exact& B, Exact& C) const {
    A = 0, B = 0, C = 0;
    for (int k = 0; k < 3; ++k) {
      const Part_edge& e = m_edges[edges[k]];
      const Exact_point L = exact_hole(holes[k]);
      A += lambda[k] * (e.exact.normal.x * L.x + e.exact.normal.y * L.y);
      B += lambda[k] * (e.exact.normal.x * L.y - e.exact.normal.y * L.x);
      C += lambda[k] * e.exact.offset;
    }
  }

  static Vector2 rotate(const Pose& pose, const Vector2& v) {
    return {pose.cosine * v.x() - pose.sine * v.y(), pose.sine * v.x() + pose.cosine * v.y()};
  }
  template <class NT>
  static Point_of<NT> rotate(const Pose_of<NT>& pose, const Point_of<NT>& v) {
    return {pose.cosine * v.x - pose.sine * v.y, pose.sine * v.x + pose.cosine * v.y};
  }
  Vector2 to_world(const Pose& pose, const Vector2& p) const { return rotate(pose, p) + pose.translation; }

  /// a proven bound on the distance between `to_part(pose, world)` and the exact pose's image
  /// of the exact point, for a world point within `world_error` of its exact value per
  /// coordinate, plus `m_margin` for the pre-filters' own rounding (their operations on
  /// coordinates of at most the plate's size err by a few u of it); infinite when the pose is
  /// not bounded. R^T d errs by `rotation_error |d|_1` plus |cos| + |sin| <= sqrt 2 times the
  /// error of d = world - t, per coordinate; sqrt 2 per coordinate bounds the distance; doubled.
  double part_slack(const Pose& pose, const Vector2& world, double world_error = 0.0) const {
    if (!pose.bounded() || !(world_error < Pose::kInfinity)) return Pose::kInfinity;
    const Vector2 d = world - pose.translation;
    const double per_coordinate = pose.rotation_error * l1(d) +
                                  1.5 * (1 + pose.rotation_error) * (pose.translation_error + world_error) +
                                  4 * unit_roundoff * (l1(d) + l1(world) + l1(pose.translation));
    return m_margin + 2 * std::sqrt(2.0) * per_coordinate;
  }

  /// a proven bound, per coordinate, on the distance between `to_world(pose, p)` (a point of
  /// the part frame) and its exact image; infinite when the pose is not bounded.
  static double world_error(const Pose& pose, const Vector2& p) {
    if (!pose.bounded()) return Pose::kInfinity;
    return 2 * (pose.rotation_error * l1(p) + pose.translation_error +
                4 * unit_roundoff * (l1(p) + l1(pose.translation)));
  }

  /// the floating-point pre-filter of one disc centre (part frame) touching `edge` (or -1),
  /// known within `slack` of its exact position (`part_slack`): false only when a condition
  /// fails by more than the slack, so never for a disc that is exactly valid.
  bool disc_passes_filter(const Vector2& centre, int edge, double slack) const {
    if (!(slack < Pose::kInfinity)) return true;
    if (edge >= 0) {
      const Part_edge& e = m_edges[edge];
      const Vector2 along = e.end - e.start;
      const double parameter = (centre - e.start).dot(along) / along.squaredNorm();
      const double parameter_slack = slack / along.norm();
      if (parameter < -parameter_slack || parameter > 1.0 + parameter_slack) return false;
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (const Part_edge& e : m_edges) nearest = std::min(nearest, segment_distance_to_point(e.start, e.end, centre));
    if (nearest < m_radius - slack) return false;
    if (nearest > slack && inside_polygon(centre)) return false;
    return true;
  }

  bool inside_polygon(const Vector2& p) const {
    bool inside = false;
    for (const Part_edge& e : m_edges)
      if ((e.start.y() > p.y()) != (e.end.y() > p.y())) {
        const double x = e.start.x() + (p.y() - e.start.y()) * (e.end.x() - e.start.x()) / (e.end.y() - e.start.y());
        if (x > p.x()) inside = !inside;
      }
    return inside;
  }

  /// the floating-point pre-filter of the plate: false only when the rotated part is wider or
  /// taller than the plate by more than its proven error (no lattice translation puts it on).
  bool fits_plate(const Pose& pose) const {
    if (!pose.bounded()) return true;
    double low_x = std::numeric_limits<double>::infinity(), high_x = -low_x, low_y = low_x, high_y = -low_x;
    for (const Part_edge& e : m_edges) {
      const Vector2 v = rotate(pose, e.start);
      low_x = std::min(low_x, v.x()), high_x = std::max(high_x, v.x());
      low_y = std::min(low_y, v.y()), high_y = std::max(high_y, v.y());
    }
    // each rotated coordinate errs by at most (rotation_error + 3u) |v|_1; a width by twice that
    const double slack = m_margin + 4 * (pose.rotation_error + 3 * unit_roundoff) * m_vertex_reach;
    return high_x - low_x <= m_pitch * m_options.plate_width + slack &&
           high_y - low_y <= m_pitch * m_options.plate_height + slack;
  }

  bool locators_pass_filter(const Triple& edges, const std::array<Lattice_point, 3>& holes, const Pose& pose) const {
    for (int k = 0; k < 3; ++k) {
      const Vector2 world = hole(holes[k]);
      if (!disc_passes_filter(to_part(pose, world), edges[k], part_slack(pose, world))) return false;
    }
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        if ((hole(holes[a]) - hole(holes[b])).norm() < 2 * m_radius - m_margin) return false;
    return true;
  }

  /// `disc_exact` of the world point `world` under `pose`.
  template <class NT>
  bool disc_at(const Pose_of<NT>& pose, const Point_of<NT>& world, int edge) const {
    return disc_exact(to_part(pose, world), edge);
  }

  /// decides exactly whether the disc of radius r centred at the part-frame point `centre`
  /// stays out of the part's interior and, for `edge >= 0`, touches that edge strictly
  /// inside it (the centre is on the grown edge line by construction).
  template <class NT>
  bool disc_exact(const Point_of<NT>& centre, int edge) const {
    if (edge >= 0) {
      const Part_edge& e = m_edges[edge];
      const NT ax = numbers<NT>(e).end.x - numbers<NT>(e).start.x, ay = numbers<NT>(e).end.y - numbers<NT>(e).start.y;
      const NT projection = (centre.x - numbers<NT>(e).start.x) * ax + (centre.y - numbers<NT>(e).start.y) * ay;
      if (sign_of(projection) <= 0 || sign_of(projection - (ax * ax + ay * ay)) >= 0) return false;
    }
    // The centre is on the touched edge's grown line (distance exactly r, by construction):
    // that edge is skipped rather than an exact zero proved (CORE's costly case).
    const NT r2 = radius_as<NT>() * radius_as<NT>();
    bool on_boundary = edge >= 0 && m_radius == 0.0;
    for (int k = 0; k < static_cast<int>(m_edges.size()); ++k) {
      if (k == edge) continue;
      const Part_edge& e = m_edges[k];
      const NT ax = numbers<NT>(e).end.x - numbers<NT>(e).start.x, ay = numbers<NT>(e).end.y - numbers<NT>(e).start.y;
      const NT px = centre.x - numbers<NT>(e).start.x, py = centre.y - numbers<NT>(e).start.y;
      const NT projection = px * ax + py * ay;
      const NT length2 = ax * ax + ay * ay;
      int comparison;  // sign of (squared distance - r^2)
      if (sign_of(projection) <= 0) comparison = sign_of(px * px + py * py - r2);
      else if (sign_of(projection - length2) >= 0) {
        const NT qx = centre.x - numbers<NT>(e).end.x, qy = centre.y - numbers<NT>(e).end.y;
        comparison = sign_of(qx * qx + qy * qy - r2);
      } else {
        const NT area = ax * py - ay * px;  // |area| / |a| is the distance
        comparison = sign_of(area * area - r2 * length2);
      }
      if (comparison < 0) return false;
      if (comparison == 0 && m_radius == 0.0) on_boundary = true;
    }
    // A disc touching `edge` strictly inside it, at distance >= r from every other edge, is
    // outside: the segment from its foot to its centre (length r) crosses no other edge.
    if (edge >= 0 && m_radius > 0.0) return true;
    if (on_boundary) return true;
    // exact crossing number (the point is off the boundary)
    bool inside = false;
    for (const Part_edge& e : m_edges) {
      const bool start_above = sign_of(numbers<NT>(e).start.y - centre.y) > 0;
      const bool end_above = sign_of(numbers<NT>(e).end.y - centre.y) > 0;
      if (start_above == end_above) continue;
      // crossing to the right of the point: orientation of (start, end, centre) against the edge's direction
      const NT orientation = (numbers<NT>(e).end.x - numbers<NT>(e).start.x) * (centre.y - numbers<NT>(e).start.y) -
                                (numbers<NT>(e).end.y - numbers<NT>(e).start.y) * (centre.x - numbers<NT>(e).start.x);
      const int o = sign_of(orientation);
      if ((end_above && o > 0) || (!end_above && o < 0)) inside = !inside;
    }
    return !inside;
  }

  template <class NT>
  bool locators_exact(const Triple& edges, const std::array<Lattice_point, 3>& holes, const Pose_of<NT>& pose) const {
    for (int k = 0; k < 3; ++k)
      if (!disc_at(pose, hole_as<NT>(holes[k]), edges[k])) return false;
    const NT four_r2 = NT(4) * radius_as<NT>() * radius_as<NT>();
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) {
        const NT dx = pitch_as<NT>() * (holes[a].i - holes[b].i), dy = pitch_as<NT>() * (holes[a].j - holes[b].j);
        if (sign_of(dx * dx + dy * dy - four_r2) < 0) return false;
      }
    return true;
  }

  /// returns the smallest integer k with k h >= value (exact), starting from a floating guess.
  template <class NT>
  long long exact_ceil_over_pitch(const NT& value) const {
    long long k = static_cast<long long>(std::ceil(CGAL::to_double(value) / m_pitch));
    while (sign_of(pitch_as<NT>() * NT(static_cast<double>(k - 1)) - value) >= 0) --k;
    while (sign_of(pitch_as<NT>() * NT(static_cast<double>(k)) - value) < 0) ++k;
    return k;
  }
  /// returns the largest integer k with k h <= value (exact).
  template <class NT>
  long long exact_floor_over_pitch(const NT& value) const {
    long long k = static_cast<long long>(std::floor(CGAL::to_double(value) / m_pitch));
    while (sign_of(pitch_as<NT>() * NT(static_cast<double>(k + 1)) - value) <= 0) ++k;
    while (sign_of(pitch_as<NT>() * NT(static_cast<double>(k)) - value) > 0) --k;
    return k;
  }

  /// The floating-point estimate of a plunger centre on a rail and a proven bound on the
  /// error of its coordinate along the rail (the other is the rail's lattice line, exact).
  struct Plunger_estimate {
    Vector2 centre;
    double error = 0.0;
  };

  /// tries the plunger on every rail (rows and columns of the lattice) against the grown edge
  /// `e4` of the pose: the rails that can meet the grown edge, from the floating-point pose
  /// widened by its proven error (all rails within the plate's extent of the first hole when
  /// the pose is not bounded), and the push direction from the sign of the edge normal's
  /// component along the rail, taken from the floating-point pose only where its error cannot
  /// change it, else decided in `NT` (exactly zero: the rail is parallel to the edge).
  template <class NT>
  void clamps(const Triple& edges, const std::array<Lattice_point, 3>& holes, int e4, const Pose& pose,
              const Pose_of<NT>& exact_pose, Lazy_exact_pose* exact) {
    constexpr double u = unit_roundoff;
    const Part_edge& edge = m_edges[e4];
    const bool bounded = pose.bounded();
    const Vector2 p0 = to_world(pose, edge.grown_start), p1 = to_world(pose, edge.grown_end);
    const double reach = m_margin + std::max(world_error(pose, edge.grown_start), world_error(pose, edge.grown_end));
    const Vector2 m = rotate(pose, edge.normal);  // outward, world
    // per coordinate, m = R n errs by (rotation_error + 4u) |n|_1 (n's own rounding included)
    const double error_m = bounded ? 2 * (pose.rotation_error + 4 * u) * l1(edge.normal) : Pose::kInfinity;
    const double right = m.dot(pose.translation) + edge.offset;  // m . c = right on the grown line
    const double error_right = error_m * l1(pose.translation) + (l1(m) + error_m) * pose.translation_error +
                               3 * u * (l1(m.cwiseProduct(pose.translation)) + std::abs(edge.offset)) +
                               6 * u * edge.offset_magnitude;
    const Plunger_minors minors = bounded ? plunger_minors(edges, holes, e4, pose) : Plunger_minors{};
    for (int axis = 0; axis < 2; ++axis) {
      // axis 0: rows y = j h (rail along x, push along -+x); axis 1: columns x = i h
      const int across = axis == 0 ? 1 : 0, along = axis == 0 ? 0 : 1;
      // the base hole and the first locator's are both on the plate
      const double extent = axis == 0 ? m_options.plate_height : m_options.plate_width;
      double first_line = -extent, last_line = extent;
      if (reach < Pose::kInfinity) {
        first_line = std::max(first_line, std::ceil((std::min(p0[across], p1[across]) - reach) / m_pitch));
        last_line = std::min(last_line, std::floor((std::max(p0[across], p1[across]) + reach) / m_pitch));
      }
      if (!(first_line <= last_line)) continue;
      const bool estimated = bounded && std::abs(m[along]) > 2 * error_m;
      int direction = 0;  // push along the inward normal's component: -sign(m . axis)
      if (estimated) {
        direction = m[along] < 0 ? 1 : -1;
      } else {
        const int sign = rail_component_sign(exact_pose, e4, along, exact);
        if (sign == 0) continue;  // the rail is parallel to the edge: it cannot push it
        direction = sign < 0 ? 1 : -1;
      }
      for (auto line = static_cast<long long>(first_line); line <= static_cast<long long>(last_line); ++line) {
        std::optional<Plunger_estimate> estimate;
        if (estimated) {
          const double fixed = m_pitch * static_cast<double>(line);
          const double numerator = right - m[across] * fixed;
          const double free = numerator / m[along];
          const double error_numerator = error_right + (error_m + u * std::abs(m[across])) * std::abs(fixed) +
                                         2 * u * (std::abs(right) + std::abs(m[across] * fixed));
          const double error_free =
              2 * ((error_numerator + std::abs(free) * error_m) / (std::abs(m[along]) - error_m) + 2 * u * std::abs(free));
          Vector2 centre;
          centre[across] = fixed;
          centre[along] = free;
          if (std::isfinite(free) && std::isfinite(error_free)) estimate = Plunger_estimate{centre, error_free};
        }
        if (estimate && !form_closure_possible(minors, *estimate)) continue;
        if constexpr (std::is_same_v<NT, Interval>)
          certified_or_exact([&] { try_clamp(edges, holes, e4, axis, line, direction, estimate, pose, exact_pose, exact); },
                             [&] {
                               if (const Exact_pose* e = exact->get())
                                 try_clamp(edges, holes, e4, axis, line, direction, estimate, pose, *e, exact);
                             });
        else
          try_clamp(edges, holes, e4, axis, line, direction, estimate, pose, exact_pose, exact);
      }
    }
  }

  /// the sign of the component along the rail (`along`: 0 x, 1 y) of the rotated outward
  /// normal of edge `e4`, decided exactly (intervals, else the exact pose; 0 when no exact
  /// pose exists).
  template <class NT>
  int rail_component_sign(const Pose_of<NT>& pose, int e4, int along, Lazy_exact_pose* exact) {
    const auto component_sign = [&](const auto& p, const auto& normal) {
      const auto rotated = rotate(p, normal);
      return sign_of(along == 0 ? rotated.x : rotated.y);
    };
    if constexpr (std::is_same_v<NT, Interval>)
      return certified_or_exact(
          [&] {
            const Upward_rounding upward;
            return component_sign(pose, m_edges[e4].interval.normal);
          },
          [&] {
            const Exact_pose* e = exact->get();
            return e != nullptr ? component_sign(*e, m_edges[e4].exact.normal) : 0;
          });
    else
      return component_sign(pose, m_edges[e4].exact.normal);
  }

  /// The signed minors of `form_closure_exact` for the three locators of a pose and a
  /// plunger on edge `e4` at an unknown position, as affine functions `alpha_k + beta_k tau` of
  /// the plunger's torque `tau` (its wrench row is (N_x, N_y, tau), and the determinant is
  /// linear in it), in floating point with proven error bounds: every wrench entry carries a
  /// bound (the normals' rounding, the pose's error), and a determinant then errs by at most
  /// perm(|W| + E) - perm(|W|) (it is multilinear; perm is the permanent of the rows' absolute
  /// values) plus its evaluation's rounding, 8u perm(|W| + E); doubled.
  struct Plunger_minors {
    std::array<double, 4> alpha{}, beta{}, error_alpha{}, error_beta{};
    Vector2 force = Vector2::Zero();  ///< the plunger's force -R N (world)
    double error_force = 0.0;         ///< per coordinate
  };

  Plunger_minors plunger_minors(const Triple& edges, const std::array<Lattice_point, 3>& holes, int e4, const Pose& pose) const {
    constexpr double u = unit_roundoff;
    using Row = std::array<double, 3>;
    std::array<Row, 5> value, magnitude, widened;  // the locators, then the plunger's (N, 0) and (0, 0, 1)
    for (int k = 0; k < 3; ++k) {
      const Vector2& normal = m_edges[edges[k]].normal;
      const Vector2 force = -rotate(pose, normal);
      const Vector2 point = hole(holes[k]);
      const double error_force = (pose.rotation_error + 4 * u) * l1(normal);
      const double torque_terms = std::abs(point.x() * force.y()) + std::abs(point.y() * force.x());
      value[k] = {normal.x(), normal.y(), point.x() * force.y() - point.y() * force.x()};
      const Row error = {u * std::abs(normal.x()), u * std::abs(normal.y()),
                         l1(point) * error_force + (l1(force) + error_force) * u * l1(point) + 3 * u * torque_terms};
      for (int c = 0; c < 3; ++c) magnitude[k][c] = std::abs(value[k][c]), widened[k][c] = magnitude[k][c] + error[c];
    }
    const Vector2& normal = m_edges[e4].normal;
    value[3] = {normal.x(), normal.y(), 0.0};
    magnitude[3] = {std::abs(normal.x()), std::abs(normal.y()), 0.0};
    widened[3] = {(1 + u) * magnitude[3][0], (1 + u) * magnitude[3][1], 0.0};
    value[4] = magnitude[4] = widened[4] = {0.0, 0.0, 1.0};
    const auto permanent = [](const Row& a, const Row& b, const Row& c) {
      return a[0] * (b[1] * c[2] + b[2] * c[1]) + a[1] * (b[0] * c[2] + b[2] * c[0]) + a[2] * (b[0] * c[1] + b[1] * c[0]);
    };
    const auto determinant = [&](int a, int b, int c, double& error) {
      const double wide = permanent(widened[a], widened[b], widened[c]);
      error = 2 * (wide - permanent(magnitude[a], magnitude[b], magnitude[c]) + 8 * u * wide);
      return det3(value[a], value[b], value[c]);
    };
    // minor k leaves out wrench k (the plunger is wrench 3), signs as in `form_closure_exact`
    constexpr std::array<std::array<int, 3>, 4> rows = {{{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};
    Plunger_minors minors;
    for (int k = 0; k < 4; ++k) {
      const auto [a, b, c] = rows[k];
      const double sign = k % 2 == 0 ? 1.0 : -1.0;
      minors.alpha[k] = sign * determinant(a, b, c, minors.error_alpha[k]);
      if (k < 3) minors.beta[k] = sign * determinant(a, b, 4, minors.error_beta[k]);
    }
    minors.force = -rotate(pose, normal);
    minors.error_force = (pose.rotation_error + 4 * u) * l1(normal);
    return minors;
  }

  /// the floating-point pre-filter of form closure (`form_closure_exact`) of the three
  /// locators and the plunger `estimate` (`plunger_minors`): false only when two of the four
  /// signed minors certainly have opposite signs.
  static bool form_closure_possible(const Plunger_minors& minors, const Plunger_estimate& estimate) {
    constexpr double u = unit_roundoff;
    const Vector2& c = estimate.centre;
    const Vector2& f = minors.force;
    const double torque = c.x() * f.y() - c.y() * f.x();
    const double error_point = estimate.error + u * l1(c);
    const double error_torque = 2 * (l1(c) * minors.error_force + (l1(f) + minors.error_force) * error_point +
                                     3 * u * (std::abs(c.x() * f.y()) + std::abs(c.y() * f.x())));
    int known = 0;  // the sign of the minors decided so far (0: none)
    for (int k = 0; k < 4; ++k) {
      const double minor = minors.alpha[k] + minors.beta[k] * torque;
      const double error = minors.error_alpha[k] + minors.error_beta[k] * std::abs(torque) +
                           (std::abs(minors.beta[k]) + minors.error_beta[k]) * error_torque +
                           3 * u * (std::abs(minors.alpha[k]) + std::abs(minors.beta[k] * torque));
      const int sign = minor > error ? 1 : minor < -error ? -1 : 0;
      if (sign == 0) continue;
      if (known != 0 && sign != known) return false;
      known = sign;
    }
    return true;
  }

  /// the floating-point pre-filter of one plunger on its rail (`estimate`, with the proven
  /// error of its position along the rail): false only when the plunger certainly misses the
  /// edge, overlaps the part or a locator, or needs more than the stroke from every base hole it
  /// may have. The base hole is known only when no lattice coordinate lies within the error
  /// of the estimate: a plunger exactly over a hole (extension 0) may be estimated just short
  /// of it, whose floor is the previous hole.
  bool plunger_passes_filter(const Triple& edges, const std::array<Lattice_point, 3>& holes, int e4, int axis,
                             int direction, const Plunger_estimate& estimate, const Pose& pose) const {
    const int along = axis == 0 ? 0 : 1;
    const Vector2& centre = estimate.centre;
    if (!disc_passes_filter(to_part(pose, centre), e4, part_slack(pose, centre, estimate.error))) return false;
    for (int k = 0; k < 3; ++k)
      if ((hole(holes[k]) - centre).norm() < 2 * m_radius - m_margin - 2 * estimate.error) return false;
    const double low = (centre[along] - estimate.error - m_margin) / m_pitch;
    const double high = (centre[along] + estimate.error + m_margin) / m_pitch;
    const double base_low = direction > 0 ? std::floor(low) : std::ceil(low);
    const double base_high = direction > 0 ? std::floor(high) : std::ceil(high);
    if (base_low != base_high) return true;  // a hole within the error: the stages below decide
    Vector2 base_point = centre;
    base_point[along] = base_low * m_pitch;
    const double least_extension = direction > 0 ? centre[along] - estimate.error - base_point[along]
                                                 : base_point[along] - centre[along] - estimate.error;
    if (least_extension > m_stroke + m_margin) return false;
    if (!disc_passes_filter(to_part(pose, base_point), -1, part_slack(pose, base_point))) return false;
    for (int k = 0; k < 3; ++k)
      if ((hole(holes[k]) - base_point).norm() < 2 * m_radius - m_margin) return false;
    return true;
  }

  template <class NT>
  void try_clamp(const Triple& edges, const std::array<Lattice_point, 3>& holes, int e4, int axis, long long line,
                 int direction, const std::optional<Plunger_estimate>& estimate, const Pose& pose,
                 const Pose_of<NT>& exact_pose, Lazy_exact_pose* cache) {
    if (estimate && !plunger_passes_filter(edges, holes, e4, axis, direction, *estimate, pose)) return;
    // exact (intervals: the upward rounding mode, once per candidate)
    std::optional<Upward_rounding> upward;
    if constexpr (std::is_same_v<NT, Interval>) upward.emplace();
    ++m_statistics.clamp_candidates;
    const Point_of<NT> m = rotate(exact_pose, numbers<NT>(m_edges[e4]).normal);
    const NT right = m.x * exact_pose.translation.x + m.y * exact_pose.translation.y + numbers<NT>(m_edges[e4]).offset;
    const NT fixed = pitch_as<NT>() * NT(static_cast<double>(line));
    const NT m_along = axis == 0 ? m.x : m.y, m_across = axis == 0 ? m.y : m.x;
    if (sign_of(m_along) == 0) return;
    if (-sign_of(m_along) != direction) return;  // the push needs d . n > 0
    const NT free = plunger_position(exact_pose, e4, axis, right - m_across * fixed, m_along);
    const Point_of<NT> exact_centre = axis == 0 ? Point_of<NT>{free, fixed} : Point_of<NT>{fixed, free};
    // exact form closure of the four frictionless wrenches, first: it rejects most candidates
    // (force f = -R N through the disc centre, torque p x f). Rows (N, p x f) instead of (f, p x f): the 3x3 minors are the same,
    // as each expands into torques times f_b x f_c = N_b x N_c (rotations keep cross products),
    // and the exact expressions are of lower degree (no products of the rotation's terms).
    std::array<std::array<NT, 3>, 4> wrench;
    for (int k = 0; k < 4; ++k) {
      const int e = k < 3 ? edges[k] : e4;
      const Point_of<NT>& normal = numbers<NT>(m_edges[e]).normal;
      const Point_of<NT> f0 = rotate(exact_pose, normal);
      const Point_of<NT> point = k < 3 ? hole_as<NT>(holes[k]) : exact_centre;
      const NT fx = -f0.x, fy = -f0.y;
      wrench[k] = {normal.x, normal.y, point.x * fy - point.y * fx};
    }
    if (!form_closure_exact(wrench)) return;
    if (!disc_at(exact_pose, exact_centre, e4)) return;
    // the base hole and the first locator's are on the plate, so |free| <= W h + stroke: beyond
    // that (a rail nearly parallel to the edge) no base exists, and the rounding below stays in range
    const double along_extent = (axis == 0 ? m_options.plate_width : m_options.plate_height) * m_pitch + m_stroke;
    if (!(std::abs(CGAL::to_double(free)) <= 2 * along_extent + m_pitch)) return;
    const long long base_index = direction > 0 ? exact_floor_over_pitch(free) : exact_ceil_over_pitch(free);
    const NT extension =
        direction > 0 ? free - pitch_as<NT>() * NT(static_cast<double>(base_index)) : pitch_as<NT>() * NT(static_cast<double>(base_index)) - free;
    if (sign_of(extension - stroke_as<NT>()) > 0) return;
    const Lattice_point base = axis == 0 ? Lattice_point{static_cast<int>(base_index), static_cast<int>(line)}
                                         : Lattice_point{static_cast<int>(line), static_cast<int>(base_index)};
    if (!disc_at(exact_pose, hole_as<NT>(base), -1)) return;
    const NT four_r2 = NT(4) * radius_as<NT>() * radius_as<NT>();
    for (int k = 0; k < 3; ++k) {
      const Point_of<NT> L = hole_as<NT>(holes[k]);
      const NT dx = L.x - exact_centre.x, dy = L.y - exact_centre.y;
      if (sign_of(dx * dx + dy * dy - four_r2) < 0) return;
      if (holes[k] == base) return;
      const NT bx = pitch_as<NT>() * (holes[k].i - base.i), by = pitch_as<NT>() * (holes[k].j - base.j);
      if (sign_of(bx * bx + by * by - four_r2) < 0) return;
    }
    record(edges, holes, e4, axis, line, direction, base, exact_pose, exact_centre, extension, cache);
  }

  /// sets `grasp.contacts` to the fixture's four contacts (frictionless).
  static void fill_grasp_contacts(const std::array<Lattice_contact, 4>& contacts, Grasp_2& grasp) {
    grasp.contacts.resize(4);
    for (int k = 0; k < 4; ++k) grasp.contacts[k] = {contacts[k].point, contacts[k].normal, 0.0};
  }

  /// returns the plunger's coordinate along the rail, `numerator / m_along` (exact).
  /// CORE appends a warning to a file "Core_Diagnostics" in the working directory (and exits
  /// when it cannot open it) when a divisor's filtered double is 0: an exactly non-zero m_along
  /// that small (an edge within rounding of parallel to the rail: decimal data give them) is
  /// rebuilt as an equal expression whose filtered terms round differently, m_x = (c + k) n_x -
  /// (s n_y + k n_x) or m_y = (s + k) n_x + (c n_y - k n_x), until the filter sees it non-zero
  /// (then CORE decides what the filter cannot, exactly, as always).
  template <class NT>
  NT plunger_position(const Pose_of<NT>& pose, int e4, int axis, const NT& numerator, const NT& m_along) const {
    if constexpr (std::is_same_v<NT, Exact>) {
      if (m_along.getRep().ffVal.getValue() == 0.0) {
        const Point_of<Exact>& n = m_edges[e4].exact.normal;
        for (const double k : {1.0, 3.0, 0.7}) {
          const Exact shift(k);
          const Exact divisor = axis == 0 ? (pose.cosine + shift) * n.x - (pose.sine * n.y + shift * n.x)
                                          : (pose.sine + shift) * n.x + (pose.cosine * n.y - shift * n.x);
          if (divisor.getRep().ffVal.getValue() != 0.0) return numerator / divisor;
        }
      }
    }
    return numerator / m_along;
  }

  /// returns `check_hull`'s `r_ball_l1` of four wrenches in form closure (decided exactly
  /// before): their hull is a tetrahedron around the origin, and the measure is the smallest
  /// distance from the origin to its four facet planes. Floating point (agrees with
  /// `check_hull` to rounding, without building a hull).
  static double tetrahedron_r_ball(const Wrenches_2& wrenches) {
    double distance = std::numeric_limits<double>::infinity();
    for (int skipped = 0; skipped < 4; ++skipped) {
      std::array<Eigen::Vector3d, 3> facet;
      for (int k = 0, m = 0; k < 4; ++k)
        if (k != skipped) facet[m++] = wrenches.col(k);
      Eigen::Vector3d normal = (facet[1] - facet[0]).cross(facet[2] - facet[0]);
      if (normal.dot(Eigen::Vector3d(wrenches.col(skipped)) - facet[0]) > 0.0) normal = -normal;  // outward
      const double length = normal.norm();
      distance = std::min(distance, length > 0.0 ? normal.dot(facet[0]) / length : 0.0);
    }
    return std::max(0.0, distance);
  }

  template <class NT>
  static NT det3(const std::array<NT, 3>& a, const std::array<NT, 3>& b, const std::array<NT, 3>& c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  /// four vectors of R^3 positively span it iff the signed minors of the null combination
  /// are all non-zero and of one sign.
  /// (with intervals: false as soon as two decided signs differ, so a zero minor needs no
  /// exact proof when another pair of minors already disagrees)
  static bool form_closure_exact(const std::array<std::array<Interval, 3>, 4>& w) {
    const std::array<CGAL::Uncertain<CGAL::Sign>, 4> signs = {
        CGAL::sign(det3(w[1], w[2], w[3])), -CGAL::sign(det3(w[0], w[2], w[3])), CGAL::sign(det3(w[0], w[1], w[3])),
        -CGAL::sign(det3(w[0], w[1], w[2]))};
    for (const auto& a : signs)
      for (const auto& b : signs)
        if (a.is_certain() && b.is_certain() && (a.make_certain() != b.make_certain() || a.make_certain() == CGAL::ZERO))
          return false;
    for (const auto& a : signs) (void)a.make_certain();  // throws when one is undecided
    return true;
  }
  template <class NT>
  static bool form_closure_exact(const std::array<std::array<NT, 3>, 4>& w) {
    const int s0 = sign_of(det3(w[1], w[2], w[3]));
    const int s1 = -sign_of(det3(w[0], w[2], w[3]));
    const int s2 = sign_of(det3(w[0], w[1], w[3]));
    const int s3 = -sign_of(det3(w[0], w[1], w[2]));
    return s0 != 0 && s0 == s1 && s1 == s2 && s2 == s3;
  }

  /// returns the lattice shifts (a, b), `a_low <= a <= a_high`, `b_low <= b <= b_high`, that
  /// keep every vertex of the part placed by `pose` on the plate, decided exactly.
  template <class NT>
  std::array<long long, 4> vertex_shifts(const Pose_of<NT>& pose) const {
    std::array<long long, 4> shifts = {std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max(),
                                       std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max()};
    const NT plate_x = pitch_as<NT>() * NT(m_options.plate_width), plate_y = pitch_as<NT>() * NT(m_options.plate_height);
    for (const Part_edge& e : m_edges) {
      const Point_of<NT> v = rotate(pose, numbers<NT>(e).start);
      const NT x = v.x + pose.translation.x, y = v.y + pose.translation.y;
      shifts[0] = std::max(shifts[0], exact_ceil_over_pitch(-x));
      shifts[1] = std::min(shifts[1], exact_floor_over_pitch(plate_x - x));
      shifts[2] = std::max(shifts[2], exact_ceil_over_pitch(-y));
      shifts[3] = std::min(shifts[3], exact_floor_over_pitch(plate_y - y));
    }
    return shifts;
  }

  /// `vertex_shifts` of the pose, decided once per pose (in intervals, exactly where they
  /// cannot decide).
  template <class NT>
  const std::array<long long, 4>& pose_vertex_shifts(const Pose_of<NT>& pose, Lazy_exact_pose* cache) {
    if (!cache->vertex_shifts) {
      if constexpr (std::is_same_v<NT, Interval>)
        cache->vertex_shifts = certified_or_exact([&] { return vertex_shifts(pose); },
                                                  [&] {
                                                    const Exact_pose* e = cache->get();
                                                    if (e == nullptr)
                                                      throw Error("lattice fixture: internal error: a certified pose has no exact counterpart");
                                                    return vertex_shifts(*e);
                                                  });
      else
        cache->vertex_shifts = vertex_shifts(pose);
    }
    return *cache->vertex_shifts;
  }

  /// records a fixture decided valid (every decision exact): its placements on the plate, its
  /// identity up to translation (see `Found_fixture`) and the reported numbers, rounded from
  /// the exact ones in round-to-nearest.
  template <class NT>
  void record(const Triple& edges, const std::array<Lattice_point, 3>& holes, int e4, int axis, long long line,
              int direction, const Lattice_point& base, const Pose_of<NT>& exact_pose, const Point_of<NT>& exact_centre,
              const NT& extension, Lazy_exact_pose* cache) {
    // placements on the plate: shifts (a, b) keeping every hole and vertex on the plate (exact)
    const std::array<long long, 4>& vertex = pose_vertex_shifts(exact_pose, cache);
    long long a_low = vertex[0], a_high = vertex[1], b_low = vertex[2], b_high = vertex[3];
    for (const Lattice_point& p : {holes[0], holes[1], holes[2], base}) {
      a_low = std::max<long long>(a_low, -p.i), a_high = std::min<long long>(a_high, m_options.plate_width - p.i);
      b_low = std::max<long long>(b_low, -p.j), b_high = std::min<long long>(b_high, m_options.plate_height - p.j);
    }
    if (a_low > a_high || b_low > b_high) {
      ++m_statistics.off_plate;
      return;
    }
    // identity up to translation: holes and base relative to the lowest locator hole, the
    // rail, and enclosures of the pose and the plunger relative to that hole
    Found_fixture found;
    std::array<Lattice_point, 3> sorted = holes;
    std::sort(sorted.begin(), sorted.end(), [](const Lattice_point& p, const Lattice_point& q) {
      return std::tie(p.i, p.j) < std::tie(q.i, q.j);
    });
    const Lattice_point anchor = sorted[0];
    for (int k = 0; k < 3; ++k) found.cells[2 * k] = sorted[k].i - anchor.i, found.cells[2 * k + 1] = sorted[k].j - anchor.j;
    found.cells[6] = base.i - anchor.i, found.cells[7] = base.j - anchor.j;
    found.cells[8] = axis, found.cells[9] = direction;
    found.recipe = {edges, holes, cache->first, cache->second, cache->root_sign, e4, axis, line, anchor};
    {
      const Point_of<NT> anchor_point = hole_as<NT>(anchor);
      const std::array<NT, 5> identity = {exact_pose.cosine, exact_pose.sine, exact_pose.translation.x - anchor_point.x,
                                          exact_pose.translation.y - anchor_point.y,
                                          axis == 0 ? exact_centre.x - anchor_point.x : exact_centre.y - anchor_point.y};
      for (int k = 0; k < 5; ++k) found.identity[k] = CGAL::to_interval(identity[k]);
    }

    const Nearest_rounding nearest;
    found.shift = {static_cast<int>(a_low), static_cast<int>(b_low)};
    found.base = base;
    found.direction = direction;
    found.placements = (a_high - a_low + 1) * (b_high - b_low + 1);
    found.cosine = CGAL::to_double(exact_pose.cosine);
    found.sine = CGAL::to_double(exact_pose.sine);
    found.translation = Vector2(CGAL::to_double(exact_pose.translation.x), CGAL::to_double(exact_pose.translation.y));
    found.clamp_centre = Vector2(CGAL::to_double(exact_centre.x), CGAL::to_double(exact_centre.y));
    found.extension = CGAL::to_double(extension);
    // the quality from a grasp of this enumerator's (no allocation per fixture)
    m_quality_grasp.origin = to_world(placed_pose(found), m_polygon.centroid());
    m_quality_grasp.r_max = m_r_max;
    fill_grasp_contacts(contacts_of(found), m_quality_grasp);
    found.quality = tetrahedron_r_ball(primitive_wrenches(m_quality_grasp));
    m_found.push_back(std::move(found));
  }

  /// the rounded pose of a recorded fixture's first placement on the plate.
  Pose placed_pose(const Found_fixture& found) const {
    return {found.cosine, found.sine, found.translation + hole(found.shift)};
  }

  /// the four contacts of a recorded fixture's first placement (the three locators', then the
  /// plunger's), from the rounded pose.
  std::array<Lattice_contact, 4> contacts_of(const Found_fixture& found) const {
    const Pose placed = placed_pose(found);
    const Recipe& recipe = found.recipe;
    std::array<Lattice_contact, 4> contacts;
    for (int k = 0; k < 4; ++k) {
      const int e = k < 3 ? recipe.edges[k] : recipe.clamp_edge;
      const Part_edge& edge = m_edges[e];
      const Vector2 disc_centre = k < 3 ? hole({recipe.holes[k].i + found.shift.i, recipe.holes[k].j + found.shift.j})
                                        : found.clamp_centre + hole(found.shift);
      const Vector2 outward = rotate(placed, edge.normal) / edge.length;
      Lattice_contact& contact = contacts[k];
      contact.edge = e;
      contact.point = disc_centre - m_radius * outward;
      contact.normal = -outward;
      const Vector2 along = edge.end - edge.start;
      contact.edge_parameter = (to_part(placed, contact.point) - edge.start).dot(along) / along.squaredNorm();
    }
    return contacts;
  }

  /// the reported fixture of a recorded one.
  Lattice_fixture build_fixture(const Found_fixture& found) const {
    Lattice_fixture fixture;
    const Recipe& recipe = found.recipe;
    const Lattice_point& shift = found.shift;
    for (int k = 0; k < 3; ++k) fixture.locators[k] = {recipe.holes[k].i + shift.i, recipe.holes[k].j + shift.j};
    fixture.clamp.base = {found.base.i + shift.i, found.base.j + shift.j};
    fixture.clamp.direction = recipe.axis == 0 ? Lattice_point{found.direction, 0} : Lattice_point{0, found.direction};
    fixture.clamp.extension = found.extension;
    fixture.clamp.center = found.clamp_centre + hole(shift);
    fixture.rotation = std::atan2(found.sine, found.cosine);
    const Pose placed = placed_pose(found);
    fixture.translation = placed.translation;
    fixture.contacts = contacts_of(found);
    fixture.placements = found.placements;
    fixture.quality = found.quality;
    fill_grasp_contacts(fixture.contacts, fixture.grasp);
    fixture.grasp.origin = to_world(placed, m_polygon.centroid());
    fixture.grasp.r_max = m_r_max;
    return fixture;
  }

  const Polygon_2& m_polygon;
  Lattice_fixture_options m_options;
  double m_pitch = 1.0, m_radius = 0.0, m_stroke = 1.0, m_margin = 0.0;
  double m_vertex_reach = 0.0;  ///< the largest |v|_1 of a vertex (part frame), for error bounds
  Grasp_2 m_quality_grasp;      ///< the grasp `record` computes a quality on (reused)
  Exact m_exact_pitch, m_exact_radius, m_exact_stroke;
  Interval m_interval_pitch, m_interval_radius, m_interval_stroke;
  double m_r_max = 0.0;  ///< the part's largest distance from its centroid
  std::vector<Part_edge> m_edges;
  std::vector<Found_fixture> m_found;  ///< the fixtures of the current triple
  Lattice_fixture_statistics m_statistics;
};

}  // namespace

Lattice_fixture_result enumerate_lattice_fixtures(const std::vector<Vector2>& polygon, const Lattice_fixture_options& options) {
  if (!std::isfinite(options.pitch) || !(options.pitch > 0.0)) throw Error("lattice fixture: pitch must be finite and > 0");
  if (!std::isfinite(options.locator_radius) || options.locator_radius < 0.0)
    throw Error("lattice fixture: locator radius must be finite and >= 0");
  if (!std::isfinite(options.clamp_stroke)) throw Error("lattice fixture: clamp stroke must be finite");
  if (options.plate_width < 1 || options.plate_height < 1 || options.plate_width > 100000 || options.plate_height > 100000)
    throw Error("lattice fixture: the plate must be between 1 x 1 and 100000 x 100000 pitches");
  if (options.threads < 0) throw Error("lattice fixture: threads must be >= 0");
  const Polygon_2 part(polygon);
  Lattice_enumerator main(part, options);
  const std::vector<Lattice_enumerator::Triple> triples = main.edge_triples();
  std::vector<Lattice_enumerator::Triple_result> results(triples.size());
  // Each triple runs in an enumerator of its own (CORE's numbers are not shared between
  // threads); the merge takes the triples in their lexicographic order whatever the schedule.
  std::mutex progress_mutex;
  std::size_t done = 0;
  auto run_triple = [&](std::size_t k) {
    Lattice_enumerator worker(part, options);
    results[k] = worker.enumerate(triples[k]);
    if (!options.progress) return;
    const std::lock_guard<std::mutex> lock(progress_mutex);
    options.progress(++done, triples.size());
  };
  const int workers = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(workers);  // (one thread: the caller runs every task)
  return arena.execute([&] {
    tbb::parallel_for(std::size_t(0), triples.size(), run_triple);
    return main.merge(results);
  });
}

}  // namespace poinsot
