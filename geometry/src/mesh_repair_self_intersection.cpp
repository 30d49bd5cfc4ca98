/// The self-intersection test of `prepare_mesh` (`has_self_intersections`), exact and in
/// O(n log n + k) for k pairs of boxes that overlap, also on triangle fans.
///
/// CGAL's `does_self_intersect` pairs every two triangles whose bounding boxes overlap
/// (`box_intersection_d`) and decides each pair exactly. Around the hub of a fan every box
/// contains the hub, so a fan of d triangles costs d^2 pair tests (a flat 20 000-triangle
/// fan: 50 s). Here pairs that share a vertex of high degree (a hub) are found differently,
/// from what decides them:
///  * two triangles `A = (v, a1, a2)` and `B = (v, b1, b2)` that share only the vertex `v`
///    meet beyond `v` exactly when the arcs of directions from `v` to their opposite edges
///    `a1 a2` and `b1 b2` meet (their intersection is convex and contains `v`, so it holds a
///    point near `v` along a direction in both arcs). Each triangle of the hub's star gets
///    the bounding box of its arc on the unit sphere (a conservative box: the chord's box
///    grown by the arc's sagitta and a rounding margin); `box_intersection_d` on these boxes
///    pairs only triangles whose arcs may meet: O(d log d) on a fan, whose arcs are short and
///    follow one another. A fan's triangles are long and thin; no set of axis-aligned boxes
///    around them in space separates them near the hub, but their arcs are separate.
///  * every other pair is found by `box_intersection_d` on the triangles' boxes, except that
///    the triangles grouped under the same hub (each triangle under its vertex of highest
///    degree, when that degree is high) are never paired there: ungrouped against ungrouped,
///    ungrouped against grouped, and grouped against grouped split by each bit of the group
///    number (two triangles of different groups differ in some bit).
/// Each candidate pair is then decided as CGAL's `do_faces_intersect` does, with exact
/// predicates: triangles sharing an edge intersect when they are coplanar and on the same
/// side of it, triangles sharing one vertex when an opposite edge meets the other triangle,
/// others when they intersect at all. Vertices are shared when their coordinates are equal.
/// A zero-area triangle counts as a self-intersection (CGAL's convention).

#include <poinsot/geometry/mesh_repair.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace poinsot {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Segment_3 = Kernel::Segment_3;
using Triangle_3 = Kernel::Triangle_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;

constexpr std::uint32_t none = UINT32_MAX;

/// A vertex at least this many triangles use is a hub (below it, pairing its triangles by
/// their boxes costs at most this many pairs per triangle).
constexpr std::uint32_t hub_degree = 24;

/// thrown by a callback to stop the box enumeration at the first intersection
struct Intersection_found {};

/// The mesh with its vertices identified by position.
struct Soup {
  std::vector<Point_3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // vertices by position class
};

/// returns the triangles with every vertex renumbered by its position (vertices with equal
/// coordinates are one vertex), and the points of the classes.
Soup soup_of(const Triangle_mesh& mesh) {
  std::vector<std::uint32_t> order(mesh.vertices.size());
  std::iota(order.begin(), order.end(), 0u);
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const Vector3 &p = mesh.vertices[a], &q = mesh.vertices[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    return p.z() < q.z();
  };
  std::sort(order.begin(), order.end(), less);
  Soup soup;
  std::vector<std::uint32_t> class_of(mesh.vertices.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || less(order[i - 1], order[i])) {
      const Vector3& p = mesh.vertices[order[i]];
      soup.points.emplace_back(p.x(), p.y(), p.z());
    }
    class_of[order[i]] = static_cast<std::uint32_t>(soup.points.size() - 1);
  }
  soup.triangles.reserve(mesh.triangles.size());
  for (const Mesh_triangle& t : mesh.triangles)
    soup.triangles.push_back({class_of[t[0]], class_of[t[1]], class_of[t[2]]});
  return soup;
}

/// returns whether triangles `i` and `j` of `soup` (distinct, neither degenerate) meet
/// anywhere but in the vertices and edge they share (exact predicates).
bool do_intersect_beyond_shared(const Soup& soup, std::uint32_t i, std::uint32_t j) {
  const auto& a = soup.triangles[i];
  const auto& b = soup.triangles[j];
  int shared = 0, ia = -1, ib = -1;
  std::array<bool, 3> a_shared{false, false, false}, b_shared{false, false, false};
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      if (a[x] == b[y]) {
        ++shared;
        a_shared[x] = b_shared[y] = true;
        ia = x;
        ib = y;
      }
  const std::vector<Point_3>& p = soup.points;
  if (shared == 3) return true;  // the same triangle twice
  if (shared == 2) {
    const int ra = static_cast<int>(std::find(a_shared.begin(), a_shared.end(), false) - a_shared.begin());
    const int sb = static_cast<int>(std::find(b_shared.begin(), b_shared.end(), false) - b_shared.begin());
    const Point_3 &q0 = p[a[(ra + 1) % 3]], &q1 = p[a[(ra + 2) % 3]], &r = p[a[ra]], &s = p[b[sb]];
    return CGAL::coplanar(q0, q1, r, s) && CGAL::coplanar_orientation(q0, q1, r, s) == CGAL::POSITIVE;
  }
  const Triangle_3 ta(p[a[0]], p[a[1]], p[a[2]]), tb(p[b[0]], p[b[1]], p[b[2]]);
  if (shared == 1) {
    const Segment_3 opposite_a(p[a[(ia + 1) % 3]], p[a[(ia + 2) % 3]]);
    const Segment_3 opposite_b(p[b[(ib + 1) % 3]], p[b[(ib + 2) % 3]]);
    return CGAL::do_intersect(opposite_b, ta) || CGAL::do_intersect(opposite_a, tb);
  }
  return CGAL::do_intersect(ta, tb);
}

/// a callback of `box_intersection_d` deciding each pair and stopping at the first
/// intersection
struct Decide_pair {
  const Soup* soup;
  void operator()(const Box& x, const Box& y) const {
    if (x.info() != y.info() && do_intersect_beyond_shared(*soup, x.info(), y.info())) throw Intersection_found{};
  }
};

/// An axis-aligned box in the principal frame, with the triangle it belongs to.
struct Extent {
  Vector3 low, high;
  std::uint32_t triangle;
};

/// The vertices in the frame of their principal axes, `M (p - mean)` with M the transposed
/// eigenvectors of their covariance (floating point): boxes are tighter there around a
/// tilted cylinder's or disc's long, thin triangles. Only boxes use these coordinates; a
/// margin covers their rounding, so a box still contains its triangle's image.
struct Frame {
  std::vector<Vector3> points;
  double margin = 0.0;
};

Frame principal_frame(const Soup& soup) {
  Frame frame;
  const std::size_t n = soup.points.size();
  Vector3 mean = Vector3::Zero();
  double scale = 0.0;
  for (const Point_3& p : soup.points) {
    mean += Vector3(p.x(), p.y(), p.z()) / static_cast<double>(n);
    scale = std::max({scale, std::abs(p.x()), std::abs(p.y()), std::abs(p.z())});
  }
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Point_3& p : soup.points) {
    const Vector3 d = Vector3(p.x(), p.y(), p.z()) - mean;
    covariance += d * d.transpose();
  }
  Eigen::Matrix3d map = Eigen::Matrix3d::Identity();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() == Eigen::Success && solver.eigenvectors().allFinite()) map = solver.eigenvectors().transpose();
  frame.points.reserve(n);
  for (const Point_3& p : soup.points) frame.points.push_back(map * (Vector3(p.x(), p.y(), p.z()) - mean));
  frame.margin = 1e-13 * (scale + mean.cwiseAbs().maxCoeff()) + 1e-300;
  return frame;
}

/// returns the box of triangle `t` in the principal frame.
Extent triangle_extent(const Soup& soup, const Frame& frame, std::uint32_t t) {
  const auto& c = soup.triangles[t];
  const Vector3 &a = frame.points[c[0]], &b = frame.points[c[1]], &d = frame.points[c[2]];
  return {a.cwiseMin(b).cwiseMin(d).array() - frame.margin, a.cwiseMax(b).cwiseMax(d).array() + frame.margin, t};
}

/// returns the box of triangle `t`'s arc of directions seen from its corner `k` (in the
/// principal frame): a box that contains the arc for certain (the chord's box grown by the
/// sagitta, which bounds how far the arc strays from its chord, and by a margin for the
/// rounding of the unit vectors).
Extent arc_extent(const Soup& soup, const Frame& frame, std::uint32_t t, int k) {
  const auto& corners = soup.triangles[t];
  const Vector3& hub = frame.points[corners[k]];
  auto unit = [&](const Vector3& q) {
    const Vector3 d = q - hub;
    return Vector3(d / d.norm());
  };
  const Vector3 u = unit(frame.points[corners[(k + 1) % 3]]);
  const Vector3 w = unit(frame.points[corners[(k + 2) % 3]]);
  const double grow = (u - w).squaredNorm() / 4.0 + 1e-9;  // sagitta 1 - sqrt(1 - c^2 / 4) <= c^2 / 4
  return {u.cwiseMin(w).array() - grow, u.cwiseMax(w).array() + grow, t};
}

/// returns the axes in the order `box_intersection_d` runs fastest on these boxes: the
/// most selective axis (fewest overlapping pairs in a sample) first, the least selective
/// second, the other last (measured: its scans run along the first axis, and a degenerate
/// axis, such as the one across a flat fan, is worst last).
std::array<int, 3> axis_order(const std::vector<Extent>& a, const std::vector<Extent>& b) {
  std::array<std::size_t, 3> overlaps{0, 0, 0};
  if (!a.empty() && !b.empty()) {
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    auto next = [&](std::size_t size) {
      state ^= state << 13;
      state ^= state >> 7;
      state ^= state << 17;
      return static_cast<std::size_t>(state % size);
    };
    for (int sample = 0; sample < 2000; ++sample) {
      const Extent& x = a[next(a.size())];
      const Extent& y = b[next(b.size())];
      for (int k = 0; k < 3; ++k) overlaps[k] += x.low[k] <= y.high[k] && y.low[k] <= x.high[k];
    }
  }
  std::array<int, 3> by_selectivity{0, 1, 2};
  std::stable_sort(by_selectivity.begin(), by_selectivity.end(),
                   [&](int x, int y) { return overlaps[x] < overlaps[y]; });
  return {by_selectivity[0], by_selectivity[2], by_selectivity[1]};
}

std::vector<Box> boxes_of(const std::vector<Extent>& extents, const std::array<int, 3>& order) {
  std::vector<Box> boxes;
  boxes.reserve(extents.size());
  for (const Extent& e : extents) {
    double low[3], high[3];
    for (int k = 0; k < 3; ++k) {
      low[k] = e.low[order[k]];
      high[k] = e.high[order[k]];
    }
    boxes.emplace_back(low, high, e.triangle);
  }
  return boxes;
}

/// decides every pair of triangles of `extents` whose boxes overlap.
void decide_within(const std::vector<Extent>& extents, const Decide_pair& decide) {
  if (extents.size() < 2) return;
  std::vector<Box> boxes = boxes_of(extents, axis_order(extents, extents));
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), decide);
}

/// decides every pair of a triangle of `a` and one of `b` whose boxes overlap.
void decide_between(const std::vector<Extent>& a, const std::vector<Extent>& b, const Decide_pair& decide) {
  if (a.empty() || b.empty()) return;
  const std::array<int, 3> order = axis_order(a, b);
  std::vector<Box> first = boxes_of(a, order), second = boxes_of(b, order);
  CGAL::box_intersection_d(first.begin(), first.end(), second.begin(), second.end(), decide);
}

}  // namespace

bool has_self_intersections(const Triangle_mesh& mesh) {
  const Soup soup = soup_of(mesh);
  const std::size_t n = soup.triangles.size();
  for (const auto& t : soup.triangles)
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0] ||
        CGAL::collinear(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]]))
      return true;

  std::vector<std::uint32_t> degree(soup.points.size(), 0);
  for (const auto& t : soup.triangles)
    for (std::uint32_t v : t) ++degree[v];
  // each triangle's group: its hub of highest degree (then of smallest number), if any
  std::vector<std::uint32_t> group_of_hub(soup.points.size(), none);
  std::vector<std::uint32_t> hubs;
  std::vector<std::uint32_t> group(n, none);
  for (std::uint32_t i = 0; i < n; ++i) {
    std::uint32_t best = none;
    for (std::uint32_t v : soup.triangles[i])
      if (degree[v] >= hub_degree &&
          (best == none || degree[v] > degree[best] || (degree[v] == degree[best] && v < best)))
        best = v;
    if (best == none) continue;
    if (group_of_hub[best] == none) {
      group_of_hub[best] = static_cast<std::uint32_t>(hubs.size());
      hubs.push_back(best);
    }
    group[i] = group_of_hub[best];
  }
  const Decide_pair decide{&soup};
  const Frame frame = principal_frame(soup);
  try {
    // pairs sharing a hub, by the arcs seen from it (every triangle of its star, grouped
    // under it or not)
    std::vector<std::vector<Extent>> stars(hubs.size());
    for (std::uint32_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t g = group_of_hub[soup.triangles[i][k]];
        if (g != none) stars[g].push_back(arc_extent(soup, frame, i, k));
      }
    for (std::vector<Extent>& star : stars) {
      decide_within(star, decide);
      star = {};
    }
    // every other pair, by the triangles' boxes
    std::vector<Extent> ungrouped, grouped;
    for (std::uint32_t i = 0; i < n; ++i)
      (group[i] == none ? ungrouped : grouped).push_back(triangle_extent(soup, frame, i));
    decide_within(ungrouped, decide);
    decide_between(ungrouped, grouped, decide);
    int bits = 0;
    while ((std::size_t{1} << bits) < hubs.size()) ++bits;
    for (int bit = 0; bit < bits; ++bit) {
      std::vector<Extent> zero, one;
      for (const Extent& e : grouped) ((group[e.triangle] >> bit) & 1 ? one : zero).push_back(e);
      decide_between(zero, one, decide);
    }
  } catch (const Intersection_found&) {
    return true;
  }
  return false;
}

}  // namespace poinsot
