/// \file modular_fixture.cpp
/// Modular fixtures on a lattice (SPEC 11; Brost & Goldberg 1996). See modular_fixture.h
/// for the model, the enumeration and the exactness: floating-point pose solving and a
/// conservative pre-filter, then every decision made exactly with CORE expressions.

#include <poinsot/closure/modular_fixture.h>

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon.h>

#include <CGAL/CORE_Expr.h>
#include <gmpxx.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>

namespace poinsot {
namespace {

using Exact = CORE::Expr;

struct Exact_point {
  Exact x, y;
};

Exact exact(double value) { return Exact(value); }
int sign_of(const Exact& value) { return CGAL::sign(value); }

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
  Vector2 grown_start, grown_end;  ///< the edge grown outwards by r
  Exact_point exact_start, exact_end, exact_normal;
  Exact exact_length, exact_offset;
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

/// A part pose `world = R p + t`, floating point or exact.
struct Pose {
  double cosine = 1.0, sine = 0.0;
  Vector2 translation = Vector2::Zero();
};
struct Exact_pose {
  Exact cosine, sine;
  Exact_point translation;
};

/// returns the part-frame position of the world point (x, y): R^T (x - t).
Vector2 to_part(const Pose& pose, const Vector2& world) {
  const Vector2 d = world - pose.translation;
  return {pose.cosine * d.x() + pose.sine * d.y(), -pose.sine * d.x() + pose.cosine * d.y()};
}
Exact_point to_part(const Exact_pose& pose, const Exact_point& world) {
  const Exact dx = world.x - pose.translation.x, dy = world.y - pose.translation.y;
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
    m_margin = 1e-7 * std::max(polygon.size_scale(), m_pitch);
    const std::size_t n = polygon.size();
    for (std::size_t k = 0; k < n; ++k) {
      Part_edge edge;
      edge.start = polygon.vertex(k);
      edge.end = polygon.vertex(k + 1);
      const Vector2 along = edge.end - edge.start;
      edge.normal = Vector2(along.y(), -along.x());
      edge.length = edge.normal.norm();
      edge.offset = edge.normal.dot(edge.start) + m_radius * edge.length;
      const Vector2 shift = m_radius * edge.normal / edge.length;
      edge.grown_start = edge.start + shift;
      edge.grown_end = edge.end + shift;
      edge.exact_start = {exact(edge.start.x()), exact(edge.start.y())};
      edge.exact_end = {exact(edge.end.x()), exact(edge.end.y())};
      edge.rational_normal_x = Rational(edge.end.y()) - Rational(edge.start.y());
      edge.rational_normal_y = Rational(edge.start.x()) - Rational(edge.end.x());
      edge.exact_normal = {leaf(edge.rational_normal_x), leaf(edge.rational_normal_y)};
      const Rational length2 = edge.rational_normal_x * edge.rational_normal_x + edge.rational_normal_y * edge.rational_normal_y;
      edge.rational_length = rational_sqrt(length2);
      const Rational along_start = edge.rational_normal_x * Rational(edge.start.x()) + edge.rational_normal_y * Rational(edge.start.y());
      if (edge.rational_length) {
        edge.rational_offset = along_start + Rational(m_radius) * *edge.rational_length;
        edge.exact_length = leaf(*edge.rational_length);
        edge.exact_offset = leaf(*edge.rational_offset);
      } else {
        edge.exact_length = CGAL::sqrt(leaf(length2));
        edge.exact_offset = leaf(along_start) + m_exact_radius * edge.exact_length;
      }
      m_edges.push_back(edge);
    }
  }

  Lattice_fixture_result run() {
    const int n = static_cast<int>(m_edges.size());
    for (int e1 = 0; e1 < n; ++e1)
      for (int e2 = e1 + 1; e2 < n; ++e2)
        for (int e3 = e2 + 1; e3 < n; ++e3) enumerate_triple({e1, e2, e3});
    Lattice_fixture_result result;
    result.count = m_found.size();
    for (auto& [key, fixture] : m_found) result.fixtures.push_back(std::move(fixture));
    std::stable_sort(result.fixtures.begin(), result.fixtures.end(),
                     [](const Lattice_fixture& a, const Lattice_fixture& b) { return a.quality > b.quality; });
    if (m_options.top > 0 && result.fixtures.size() > m_options.top) result.fixtures.resize(m_options.top);
    result.statistics = m_statistics;
    return result;
  }

 private:
  using Triple = std::array<int, 3>;
  using Key = std::tuple<std::array<int, 10>, long long, long long, long long, long long>;

  void enumerate_triple(const Triple& edges) {
    ++m_statistics.edge_triples;
    const Part_edge& a = m_edges[edges[0]];
    const Part_edge& b = m_edges[edges[1]];
    const Part_edge& c = m_edges[edges[2]];
    // lambda_k: the combination of the normals that vanishes (exactly).
    const std::array<Exact, 3> lambda = {
        b.exact_normal.x * c.exact_normal.y - b.exact_normal.y * c.exact_normal.x,
        c.exact_normal.x * a.exact_normal.y - c.exact_normal.y * a.exact_normal.x,
        a.exact_normal.x * b.exact_normal.y - a.exact_normal.y * b.exact_normal.x};
    if (sign_of(lambda[0]) == 0 && sign_of(lambda[1]) == 0 && sign_of(lambda[2]) == 0) return;  // three parallel normals: never form closure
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
    for (int i2 = -reach12; i2 <= reach12; ++i2)
      for (int j2 = -reach12; j2 <= reach12; ++j2) {
        if (i2 == 0 && j2 == 0) continue;
        if (!within(m_pitch * std::hypot(i2, j2), low12, high12)) continue;
        const int i_low = std::max(-reach13, i2 - reach23), i_high = std::min(reach13, i2 + reach23);
        const int j_low = std::max(-reach13, j2 - reach23), j_high = std::min(reach13, j2 + reach23);
        for (int i3 = i_low; i3 <= i_high; ++i3)
          for (int j3 = j_low; j3 <= j_high; ++j3) {
            if ((i3 == 0 && j3 == 0) || (i3 == i2 && j3 == j2)) continue;
            if (!within(m_pitch * std::hypot(i3, j3), low13, high13)) continue;
            if (!within(m_pitch * std::hypot(i3 - i2, j3 - j2), low23, high23)) continue;
            ++m_statistics.locator_triples;
            solve_poses(edges, {Lattice_point{0, 0}, Lattice_point{i2, j2}, Lattice_point{i3, j3}}, lambda, first, second);
          }
      }
  }

  Vector2 hole(const Lattice_point& p) const { return m_pitch * Vector2(p.i, p.j); }
  Exact_point exact_hole(const Lattice_point& p) const { return {m_exact_pitch * p.i, m_exact_pitch * p.j}; }

  void solve_poses(const Triple& edges, const std::array<Lattice_point, 3>& holes, const std::array<Exact, 3>& lambda,
                   int first, int second) {
    double A = 0, B = 0, C = 0;
    for (int k = 0; k < 3; ++k) {
      const Part_edge& e = m_edges[edges[k]];
      const double l = CGAL::to_double(lambda[k]);
      const Vector2 L = hole(holes[k]);
      A += l * e.normal.dot(L);
      B += l * cross(e.normal, L);
      C += l * e.offset;
    }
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
    double D2 = rho2 - C * C;
    if (D2 < -1e-9 * scale * scale) return;  // clearly no pose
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
      ++m_statistics.poses;
      if (!locators_pass_filter(edges, holes, pose)) continue;
      // exact: rationally when the three edges have rational lengths and the discriminant is a
      // square (axis-aligned parts), else with CORE radicals
      Exact_pose exact_pose;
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
        if (sgn(qD2) < 0 || sgn(q_rho2) == 0) continue;
        if (sgn(qD2) == 0 && root_sign == -1) continue;  // a double root, counted once
        const std::optional<Rational> qD = rational_sqrt(qD2);
        if (qD) {
          ++m_statistics.exact_poses;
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
          continue;
        }
      } else if (!radical_pose(edges, holes, lambda, first, second, root_sign, exact_pose)) {
        continue;
      }
      if (!locators_exact(edges, holes, exact_pose)) continue;
      ++m_statistics.located_poses;
      for (int e4 = 0; e4 < static_cast<int>(m_edges.size()); ++e4) clamps(edges, holes, e4, pose, exact_pose);
    }
  }

  /// builds the exact pose with CORE radicals; false when it does not exist (or is the
  /// second copy of a double root).
  bool radical_pose(const Triple& edges, const std::array<Lattice_point, 3>& holes, const std::array<Exact, 3>& lambda,
                    int first, int second, int root_sign, Exact_pose& exact_pose) {
    Exact eA, eB, eC;
    exact_coefficients(edges, holes, lambda, eA, eB, eC);
    const Exact erho2 = eA * eA + eB * eB;
    const Exact eD2 = erho2 - eC * eC;
    const int d_sign = sign_of(eD2);
    if (d_sign < 0 || sign_of(erho2) == 0) return false;
    if (d_sign == 0 && root_sign == -1) return false;  // a double root, counted once
    ++m_statistics.exact_poses;
    const Exact eD = d_sign == 0 ? Exact(0) : exact_sqrt(eD2);
    exact_pose.cosine = (eA * eC - Exact(root_sign) * eB * eD) / erho2;
    exact_pose.sine = (eB * eC + Exact(root_sign) * eA * eD) / erho2;
    const Part_edge& ea = m_edges[edges[first]];
    const Part_edge& eb = m_edges[edges[second]];
    const Exact_point ema = rotate(exact_pose, ea.exact_normal), emb = rotate(exact_pose, eb.exact_normal);
    const Exact_point ha = exact_hole(holes[first]), hb = exact_hole(holes[second]);
    const Exact eba = ema.x * ha.x + ema.y * ha.y - ea.exact_offset;
    const Exact ebb = emb.x * hb.x + emb.y * hb.y - eb.exact_offset;
    const Exact edet = ea.exact_normal.x * eb.exact_normal.y - ea.exact_normal.y * eb.exact_normal.x;
    exact_pose.translation = {(eba * emb.y - ebb * ema.y) / edet, (ema.x * ebb - emb.x * eba) / edet};
    return true;
  }

  void exact_coefficients(const Triple& edges, const std::array<Lattice_point, 3>& holes, const std::array<Exact, 3>& lambda,
                          Exact& A, Exact& B, Exact& C) const {
    A = 0, B = 0, C = 0;
    for (int k = 0; k < 3; ++k) {
      const Part_edge& e = m_edges[edges[k]];
      const Exact_point L = exact_hole(holes[k]);
      A += lambda[k] * (e.exact_normal.x * L.x + e.exact_normal.y * L.y);
      B += lambda[k] * (e.exact_normal.x * L.y - e.exact_normal.y * L.x);
      C += lambda[k] * e.exact_offset;
    }
  }

  static Vector2 rotate(const Pose& pose, const Vector2& v) {
    return {pose.cosine * v.x() - pose.sine * v.y(), pose.sine * v.x() + pose.cosine * v.y()};
  }
  static Exact_point rotate(const Exact_pose& pose, const Exact_point& v) {
    return {pose.cosine * v.x - pose.sine * v.y, pose.sine * v.x + pose.cosine * v.y};
  }
  Vector2 to_world(const Pose& pose, const Vector2& p) const { return rotate(pose, p) + pose.translation; }

  /// the floating-point pre-filter of one disc centre (part frame) touching `edge` (or -1):
  /// false only when a condition fails by more than the margin.
  bool disc_passes_filter(const Vector2& centre, int edge) const {
    if (edge >= 0) {
      const Part_edge& e = m_edges[edge];
      const Vector2 along = e.end - e.start;
      const double parameter = (centre - e.start).dot(along) / along.squaredNorm();
      const double slack = m_margin / along.norm();
      if (parameter < -slack || parameter > 1.0 + slack) return false;
    }
    double nearest = std::numeric_limits<double>::infinity();
    for (const Part_edge& e : m_edges) nearest = std::min(nearest, segment_distance_to_point(e.start, e.end, centre));
    if (nearest < m_radius - m_margin) return false;
    if (nearest > m_margin && inside_polygon(centre)) return false;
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

  bool locators_pass_filter(const Triple& edges, const std::array<Lattice_point, 3>& holes, const Pose& pose) const {
    if (!std::isfinite(pose.cosine) || !std::isfinite(pose.sine) || !pose.translation.allFinite()) return false;
    for (int k = 0; k < 3; ++k)
      if (!disc_passes_filter(to_part(pose, hole(holes[k])), edges[k])) return false;
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        if ((hole(holes[a]) - hole(holes[b])).norm() < 2 * m_radius - m_margin) return false;
    return true;
  }

  /// decides exactly whether the disc of radius r centred at the part-frame point `centre`
  /// stays out of the part's interior and, for `edge >= 0`, touches that edge strictly
  /// inside it (the centre is on the grown edge line by construction).
  bool disc_exact(const Exact_point& centre, int edge) const {
    if (edge >= 0) {
      const Part_edge& e = m_edges[edge];
      const Exact ax = e.exact_end.x - e.exact_start.x, ay = e.exact_end.y - e.exact_start.y;
      const Exact projection = (centre.x - e.exact_start.x) * ax + (centre.y - e.exact_start.y) * ay;
      if (sign_of(projection) <= 0 || sign_of(projection - (ax * ax + ay * ay)) >= 0) return false;
    }
    // The centre is on the touched edge's grown line (distance exactly r, by construction):
    // that edge is skipped rather than an exact zero proved (CORE's costly case).
    const Exact r2 = m_exact_radius * m_exact_radius;
    bool on_boundary = edge >= 0 && m_radius == 0.0;
    for (int k = 0; k < static_cast<int>(m_edges.size()); ++k) {
      if (k == edge) continue;
      const Part_edge& e = m_edges[k];
      const Exact ax = e.exact_end.x - e.exact_start.x, ay = e.exact_end.y - e.exact_start.y;
      const Exact px = centre.x - e.exact_start.x, py = centre.y - e.exact_start.y;
      const Exact projection = px * ax + py * ay;
      const Exact length2 = ax * ax + ay * ay;
      int comparison;  // sign of (squared distance - r^2)
      if (sign_of(projection) <= 0) comparison = sign_of(px * px + py * py - r2);
      else if (sign_of(projection - length2) >= 0) {
        const Exact qx = centre.x - e.exact_end.x, qy = centre.y - e.exact_end.y;
        comparison = sign_of(qx * qx + qy * qy - r2);
      } else {
        const Exact area = ax * py - ay * px;  // |area| / |a| is the distance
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
      const bool start_above = sign_of(e.exact_start.y - centre.y) > 0;
      const bool end_above = sign_of(e.exact_end.y - centre.y) > 0;
      if (start_above == end_above) continue;
      // crossing to the right of the point: orientation of (start, end, centre) against the edge's direction
      const Exact orientation = (e.exact_end.x - e.exact_start.x) * (centre.y - e.exact_start.y) -
                                (e.exact_end.y - e.exact_start.y) * (centre.x - e.exact_start.x);
      const int o = sign_of(orientation);
      if ((end_above && o > 0) || (!end_above && o < 0)) inside = !inside;
    }
    return !inside;
  }

  bool locators_exact(const Triple& edges, const std::array<Lattice_point, 3>& holes, const Exact_pose& pose) const {
    for (int k = 0; k < 3; ++k)
      if (!disc_exact(to_part(pose, exact_hole(holes[k])), edges[k])) return false;
    const Exact four_r2 = 4 * m_exact_radius * m_exact_radius;
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) {
        const Exact dx = m_exact_pitch * (holes[a].i - holes[b].i), dy = m_exact_pitch * (holes[a].j - holes[b].j);
        if (sign_of(dx * dx + dy * dy - four_r2) < 0) return false;
      }
    return true;
  }

  /// returns the smallest integer k with k h >= value (exact), starting from a floating guess.
  long long exact_ceil_over_pitch(const Exact& value) const {
    long long k = static_cast<long long>(std::ceil(CGAL::to_double(value) / m_pitch));
    while (sign_of(m_exact_pitch * Exact(static_cast<double>(k - 1)) - value) >= 0) --k;
    while (sign_of(m_exact_pitch * Exact(static_cast<double>(k)) - value) < 0) ++k;
    return k;
  }
  /// returns the largest integer k with k h <= value (exact).
  long long exact_floor_over_pitch(const Exact& value) const {
    long long k = static_cast<long long>(std::floor(CGAL::to_double(value) / m_pitch));
    while (sign_of(m_exact_pitch * Exact(static_cast<double>(k + 1)) - value) <= 0) ++k;
    while (sign_of(m_exact_pitch * Exact(static_cast<double>(k)) - value) > 0) --k;
    return k;
  }

  void clamps(const Triple& edges, const std::array<Lattice_point, 3>& holes, int e4, const Pose& pose,
              const Exact_pose& exact_pose) {
    const Part_edge& edge = m_edges[e4];
    const Vector2 p0 = to_world(pose, edge.grown_start), p1 = to_world(pose, edge.grown_end);
    const Vector2 m = rotate(pose, edge.normal);  // outward, world
    const double right = m.dot(pose.translation) + edge.offset;  // m . c = right on the grown line
    for (int axis = 0; axis < 2; ++axis) {
      // axis 0: rows y = j h (rail along x, push along -+x); axis 1: columns x = i h
      const int across = axis == 0 ? 1 : 0, along = axis == 0 ? 0 : 1;
      if (m[along] == 0.0) continue;  // the rail is parallel to the edge: it cannot push it
      const double low = std::min(p0[across], p1[across]) - m_margin, high = std::max(p0[across], p1[across]) + m_margin;
      for (long long line = static_cast<long long>(std::ceil(low / m_pitch));
           line <= static_cast<long long>(std::floor(high / m_pitch)); ++line) {
        const double fixed = m_pitch * static_cast<double>(line);
        const double free = (right - m[across] * fixed) / m[along];
        Vector2 centre;
        centre[across] = fixed;
        centre[along] = free;
        const int direction = m[along] < 0 ? 1 : -1;  // push along the inward normal's component
        try_clamp(edges, holes, e4, axis, line, direction, centre, pose, exact_pose);
      }
    }
  }

  void try_clamp(const Triple& edges, const std::array<Lattice_point, 3>& holes, int e4, int axis, long long line,
                 int direction, const Vector2& centre, const Pose& pose, const Exact_pose& exact_pose) {
    const int along = axis == 0 ? 0 : 1;
    // filter
    if (!std::isfinite(centre[along])) return;
    if (!disc_passes_filter(to_part(pose, centre), e4)) return;
    const double base_along = direction > 0 ? std::floor(centre[along] / m_pitch) : std::ceil(centre[along] / m_pitch);
    Vector2 base_point = centre;
    base_point[along] = base_along * m_pitch;
    if (std::abs(centre[along] - base_point[along]) > m_stroke + m_margin) return;
    if (!disc_passes_filter(to_part(pose, base_point), -1)) return;
    for (int k = 0; k < 3; ++k)
      if ((hole(holes[k]) - centre).norm() < 2 * m_radius - m_margin ||
          (hole(holes[k]) - base_point).norm() < 2 * m_radius - m_margin)
        return;
    // exact
    ++m_statistics.clamp_candidates;
    const Exact_point m = rotate(exact_pose, m_edges[e4].exact_normal);
    const Exact right = m.x * exact_pose.translation.x + m.y * exact_pose.translation.y + m_edges[e4].exact_offset;
    const Exact fixed = m_exact_pitch * Exact(static_cast<double>(line));
    const Exact m_along = axis == 0 ? m.x : m.y, m_across = axis == 0 ? m.y : m.x;
    if (sign_of(m_along) == 0) return;
    if (-sign_of(m_along) != direction) return;  // the push needs d . n > 0
    const Exact free = (right - m_across * fixed) / m_along;
    const Exact_point exact_centre = axis == 0 ? Exact_point{free, fixed} : Exact_point{fixed, free};
    if (!disc_exact(to_part(exact_pose, exact_centre), e4)) return;
    const long long base_index = direction > 0 ? exact_floor_over_pitch(free) : exact_ceil_over_pitch(free);
    const Exact extension =
        direction > 0 ? free - m_exact_pitch * Exact(static_cast<double>(base_index)) : m_exact_pitch * Exact(static_cast<double>(base_index)) - free;
    if (sign_of(extension - m_exact_stroke) > 0) return;
    const Lattice_point base = axis == 0 ? Lattice_point{static_cast<int>(base_index), static_cast<int>(line)}
                                         : Lattice_point{static_cast<int>(line), static_cast<int>(base_index)};
    if (!disc_exact(to_part(exact_pose, exact_hole(base)), -1)) return;
    const Exact four_r2 = 4 * m_exact_radius * m_exact_radius;
    for (int k = 0; k < 3; ++k) {
      const Exact_point L = exact_hole(holes[k]);
      const Exact dx = L.x - exact_centre.x, dy = L.y - exact_centre.y;
      if (sign_of(dx * dx + dy * dy - four_r2) < 0) return;
      if (holes[k] == base) return;
      const Exact bx = m_exact_pitch * (holes[k].i - base.i), by = m_exact_pitch * (holes[k].j - base.j);
      if (sign_of(bx * bx + by * by - four_r2) < 0) return;
    }
    // exact form closure of the four frictionless wrenches (force -R N through the disc centre)
    std::array<std::array<Exact, 3>, 4> wrench;
    for (int k = 0; k < 4; ++k) {
      const int e = k < 3 ? edges[k] : e4;
      const Exact_point f0 = rotate(exact_pose, m_edges[e].exact_normal);
      const Exact_point point = k < 3 ? exact_hole(holes[k]) : exact_centre;
      const Exact fx = -f0.x, fy = -f0.y;
      wrench[k] = {fx, fy, point.x * fy - point.y * fx};
    }
    if (!form_closure_exact(wrench)) return;
    record(edges, holes, e4, axis, direction, base, centre, pose, exact_pose, exact_centre, extension);
  }

  static Exact det3(const std::array<Exact, 3>& a, const std::array<Exact, 3>& b, const std::array<Exact, 3>& c) {
    return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  /// four vectors of R^3 positively span it iff the signed minors of the null combination
  /// are all non-zero and of one sign.
  static bool form_closure_exact(const std::array<std::array<Exact, 3>, 4>& w) {
    const int s0 = sign_of(det3(w[1], w[2], w[3]));
    const int s1 = -sign_of(det3(w[0], w[2], w[3]));
    const int s2 = sign_of(det3(w[0], w[1], w[3]));
    const int s3 = -sign_of(det3(w[0], w[1], w[2]));
    return s0 != 0 && s0 == s1 && s1 == s2 && s2 == s3;
  }

  void record(const Triple& edges, const std::array<Lattice_point, 3>& holes, int e4, int axis, int direction,
              const Lattice_point& base, const Vector2& centre, const Pose& pose, const Exact_pose& exact_pose,
              const Exact_point& exact_centre, const Exact& extension) {
    // placements on the plate: shifts (a, b) keeping every hole and vertex on the plate (exact)
    std::array<Lattice_point, 4> used = {holes[0], holes[1], holes[2], base};
    long long a_low = 0, a_high = m_options.plate_width, b_low = 0, b_high = m_options.plate_height;
    long long lowest_i = used[0].i, highest_i = used[0].i, lowest_j = used[0].j, highest_j = used[0].j;
    for (const Lattice_point& p : used) {
      lowest_i = std::min<long long>(lowest_i, p.i), highest_i = std::max<long long>(highest_i, p.i);
      lowest_j = std::min<long long>(lowest_j, p.j), highest_j = std::max<long long>(highest_j, p.j);
    }
    a_low = -lowest_i, a_high = m_options.plate_width - highest_i;
    b_low = -lowest_j, b_high = m_options.plate_height - highest_j;
    const Exact plate_x = m_exact_pitch * m_options.plate_width, plate_y = m_exact_pitch * m_options.plate_height;
    for (const Part_edge& e : m_edges) {
      const Exact_point v = rotate(exact_pose, e.exact_start);
      const Exact x = v.x + exact_pose.translation.x, y = v.y + exact_pose.translation.y;
      a_low = std::max(a_low, exact_ceil_over_pitch(-x));
      a_high = std::min(a_high, exact_floor_over_pitch(plate_x - x));
      b_low = std::max(b_low, exact_ceil_over_pitch(-y));
      b_high = std::min(b_high, exact_floor_over_pitch(plate_y - y));
    }
    if (a_low > a_high || b_low > b_high) {
      ++m_statistics.off_plate;
      return;
    }
    // one key per fixture up to translation: holes relative to the first locator, the clamp, the pose
    Key key;
    std::array<int, 10>& cells = std::get<0>(key);
    std::array<Lattice_point, 3> sorted = holes;
    std::sort(sorted.begin(), sorted.end(), [](const Lattice_point& p, const Lattice_point& q) {
      return std::tie(p.i, p.j) < std::tie(q.i, q.j);
    });
    const Lattice_point anchor = sorted[0];
    for (int k = 0; k < 3; ++k) cells[2 * k] = sorted[k].i - anchor.i, cells[2 * k + 1] = sorted[k].j - anchor.j;
    cells[6] = base.i - anchor.i, cells[7] = base.j - anchor.j;
    cells[8] = axis, cells[9] = direction;
    const Vector2 t = pose.translation - hole(anchor);
    const double quantum = 1e-9 * std::max(m_polygon.size_scale(), m_pitch);
    std::get<1>(key) = std::llround(pose.cosine * 1e9);
    std::get<2>(key) = std::llround(pose.sine * 1e9);
    std::get<3>(key) = std::llround(t.x() / quantum);
    std::get<4>(key) = std::llround(t.y() / quantum);
    if (m_found.count(key)) return;

    const Lattice_point shift{static_cast<int>(a_low), static_cast<int>(b_low)};
    const Vector2 offset = hole(shift);
    Lattice_fixture fixture;
    for (int k = 0; k < 3; ++k) fixture.locators[k] = {holes[k].i + shift.i, holes[k].j + shift.j};
    fixture.clamp.base = {base.i + shift.i, base.j + shift.j};
    fixture.clamp.direction = axis == 0 ? Lattice_point{direction, 0} : Lattice_point{0, direction};
    fixture.clamp.extension = CGAL::to_double(extension);
    fixture.clamp.center = Vector2(CGAL::to_double(exact_centre.x), CGAL::to_double(exact_centre.y)) + offset;
    const double cosine = CGAL::to_double(exact_pose.cosine), sine = CGAL::to_double(exact_pose.sine);
    fixture.rotation = std::atan2(sine, cosine);
    fixture.translation =
        Vector2(CGAL::to_double(exact_pose.translation.x), CGAL::to_double(exact_pose.translation.y)) + offset;
    const Pose rounded{cosine, sine, fixture.translation};
    for (int k = 0; k < 4; ++k) {
      const int e = k < 3 ? edges[k] : e4;
      const Part_edge& edge = m_edges[e];
      const Vector2 disc_centre = k < 3 ? hole(fixture.locators[k]) : fixture.clamp.center;
      const Vector2 outward = rotate(rounded, edge.normal) / edge.length;
      Lattice_contact& contact = fixture.contacts[k];
      contact.edge = e;
      contact.point = disc_centre - m_radius * outward;
      contact.normal = -outward;
      const Vector2 along = edge.end - edge.start;
      contact.edge_parameter = (to_part(rounded, contact.point) - edge.start).dot(along) / along.squaredNorm();
    }
    fixture.placements = (a_high - a_low + 1) * (b_high - b_low + 1);
    std::vector<Contact_2> contacts;
    for (const Lattice_contact& c : fixture.contacts) contacts.push_back({c.point, c.normal, 0.0});
    fixture.grasp.contacts = contacts;
    fixture.grasp.origin = to_world(rounded, m_polygon.centroid());
    fixture.grasp.r_max = m_polygon.max_distance_from(m_polygon.centroid());
    Hull_options hull;
    hull.compute_linf = false;
    const Verdict verdict = check_hull(fixture.grasp, hull);
    fixture.quality = verdict.quality.r_ball_l1.value_or(0.0);
    m_found.emplace(key, std::move(fixture));
  }

  const Polygon_2& m_polygon;
  Lattice_fixture_options m_options;
  double m_pitch = 1.0, m_radius = 0.0, m_stroke = 1.0, m_margin = 0.0;
  Exact m_exact_pitch, m_exact_radius, m_exact_stroke;
  std::vector<Part_edge> m_edges;
  std::map<Key, Lattice_fixture> m_found;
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
  const Polygon_2 part(polygon);
  Lattice_enumerator enumerator(part, options);
  return enumerator.run();
}

}  // namespace poinsot
