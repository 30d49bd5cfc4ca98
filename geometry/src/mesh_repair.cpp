/// Mesh validation and repair. `prepare_mesh` runs the steps below in order. Combinatorial
/// checks (boundary, manifold and orientation consistency of edges, manifold vertices) are
/// done directly on the index arrays with sorted arrays and union-find, in time linear in
/// the mesh up to a sort of each vertex's edges; geometric decisions (degeneracy, outward
/// orientation) use CGAL's exact predicates. The self-intersection test is in
/// mesh_repair_self_intersection.cpp. CGAL's `Surface_mesh` is built only to turn a closed
/// mesh of several components (nested shells) outward with `orient_to_bound_a_volume`.

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/huge_pages.h>
#include <poinsot/geometry/mesh_repair.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/exceptions.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>


#include <algorithm>
#include <chrono>
#include <numeric>
#include <unordered_map>

namespace poinsot {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Point_2 = Kernel::Point_2;
using Surface_mesh = CGAL::Surface_mesh<Point_3>;
using Polygon = std::array<std::size_t, 3>;
using Clock = std::chrono::steady_clock;

constexpr std::uint32_t none = UINT32_MAX;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// returns `p` as a CGAL point (the same doubles).
Point_3 point_of(const Vector3& p) { return {p.x(), p.y(), p.z()}; }

/// returns a vector of `n` copies of `value`, in huge pages when big (`reserve_huge`).
template <class T>
std::vector<T> huge_vector(std::size_t n, T value) {
  std::vector<T> v;
  reserve_huge(v, n);
  v.assign(n, value);
  return v;
}

/// reverses triangle `t` and counts it in `report.flipped_triangles`.
void flip(Mesh_triangle& t, Mesh_report& report) {
  std::swap(t[1], t[2]);
  ++report.flipped_triangles;
}

// ---------------------------------------------------------------------------------------
// Cleaning the index arrays

/// throws `Error` naming the first vertex with a non-finite coordinate.
void check_finite_coordinates(const Triangle_mesh& mesh, const std::string& where) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite()) throw Error(where + ": vertex " + std::to_string(i) + " is not finite");
}

/// drops the triangles with a repeated index (they are not surfaces) and counts them;
/// `source` receives the input index of each triangle kept. Throws `Error` for an index out
/// of range or when no triangle is left.
void remove_repeated_index_triangles(Triangle_mesh& mesh, const std::string& where, Mesh_report& report,
                                     std::vector<std::uint32_t>& source) {
  source.clear();
  reserve_huge(source, mesh.triangles.size());
  std::size_t kept = 0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Mesh_triangle t = mesh.triangles[i];
    for (std::uint32_t index : t)
      if (index >= mesh.vertices.size())
        throw Error(where + ": triangle index " + std::to_string(index) + " out of range");
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++report.removed_triangles;
      continue;
    }
    mesh.triangles[kept++] = t;
    source.push_back(static_cast<std::uint32_t>(i));
  }
  mesh.triangles.resize(kept);
  if (mesh.triangles.empty()) throw Error(where + ": no triangles with three distinct vertices");
}

/// drops the vertices no triangle uses (CGAL's orientation tests would pick an isolated
/// vertex), renumbering the others in order of first use.
void remove_unused_vertices(Triangle_mesh& mesh) {
  std::vector<std::uint32_t> remap = huge_vector(mesh.vertices.size(), none);
  std::uint32_t used = 0;
  for (Mesh_triangle& t : mesh.triangles)
    for (std::uint32_t& index : t) {
      if (remap[index] == none) remap[index] = used++;
      index = remap[index];
    }
  if (used == mesh.vertices.size()) {
    bool identity = true;
    for (std::uint32_t i = 0; i < used && identity; ++i) identity = remap[i] == i;
    if (identity) return;
  }
  std::vector<Vector3> kept;
  reserve_huge(kept, used);
  kept.resize(used);
  for (std::size_t i = 0; i < remap.size(); ++i)
    if (remap[i] != none) kept[remap[i]] = mesh.vertices[i];
  mesh.vertices = std::move(kept);
}

/// returns the number of triangles with collinear corners (exact predicate).
std::size_t count_zero_area_triangles(const Triangle_mesh& mesh) {
  std::size_t count = 0;
  for (const Mesh_triangle& t : mesh.triangles)
    count +=
        CGAL::collinear(point_of(mesh.vertices[t[0]]), point_of(mesh.vertices[t[1]]), point_of(mesh.vertices[t[2]]));
  return count;
}

// ---------------------------------------------------------------------------------------
// Edges and components

struct Union_find {
  std::vector<std::uint32_t> parent;
  explicit Union_find(std::size_t n) {
    reserve_huge(parent, n);
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), 0u);
  }
  std::uint32_t find(std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

/// returns the key of the undirected edge {a, b}: (smaller << 32) | larger.
std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

/// How the triangles meet along their edges. Edge `k` of triangle `t` runs from corner `k`
/// to corner `k + 1`; its slot is `3 t + k`.
struct Edge_adjacency {
  std::vector<std::uint32_t> neighbour;      // per slot: the triangle across a manifold edge, else `none`
  std::vector<std::uint8_t> same_direction;  // per slot: both traverse the edge the same way
  std::vector<std::uint8_t> on_bad_edge;     // per triangle: has a boundary or non-manifold edge
  Union_find connected;                      // triangles sharing any edge
};

/// returns the slots `3 t + k` of every triangle edge, grouped by undirected edge: the groups
/// in increasing edge key, a group's slots in increasing triangle. A counting sort on the
/// smaller vertex, then a sort of each vertex's few edges: linear for bounded degree.
std::vector<std::uint32_t> slots_by_edge(const Triangle_mesh& mesh) {
  const std::size_t n = mesh.triangles.size();
  std::vector<std::uint32_t> start = huge_vector<std::uint32_t>(mesh.vertices.size() + 1, 0);
  for (const Mesh_triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++start[std::min(t[k], t[(k + 1) % 3]) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> slots = huge_vector<std::uint32_t>(3 * n, 0);
  {
    std::vector<std::uint32_t> fill;
    reserve_huge(fill, start.size() - 1);
    fill.assign(start.begin(), start.end() - 1);
    for (std::uint32_t i = 0; i < n; ++i) {
      const Mesh_triangle& t = mesh.triangles[i];
      for (std::uint32_t k = 0; k < 3; ++k) slots[fill[std::min(t[k], t[(k + 1) % 3])]++] = 3 * i + k;
    }
  }
  auto larger = [&](std::uint32_t slot) {
    const Mesh_triangle& t = mesh.triangles[slot / 3];
    return std::max(t[slot % 3], t[(slot % 3 + 1) % 3]);
  };
  // each vertex's few edges by larger vertex, then slot (so an edge's slots are in
  // increasing triangle order): insertion sort for the usual handful, std::sort for hubs
  auto before = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t la = larger(a), lb = larger(b);
    return la != lb ? la < lb : a < b;
  };
  for (std::size_t v = 0; v + 1 < start.size(); ++v) {
    const auto begin = slots.begin() + start[v], end = slots.begin() + start[v + 1];
    if (end - begin > 16) {
      std::sort(begin, end, before);
      continue;
    }
    for (auto i = begin + (begin != end); i < end; ++i)
      for (auto j = i; j != begin && before(*j, *(j - 1)); --j) std::iter_swap(j, j - 1);
  }
  return slots;
}

/// classifies every edge by the number of triangles using it (one: boundary, two: manifold,
/// more: non-manifold), counting them in `report` with `closed` and `consistently_oriented`.
Edge_adjacency analyse_edges(const Triangle_mesh& mesh, Mesh_report& report) {
  const std::size_t n = mesh.triangles.size();
  const std::vector<std::uint32_t> slots = slots_by_edge(mesh);
  Edge_adjacency edges{huge_vector(3 * n, none), huge_vector<std::uint8_t>(3 * n, 0), huge_vector<std::uint8_t>(n, 0),
                       Union_find(n)};
  auto key_of = [&](std::uint32_t slot) {
    const Mesh_triangle& t = mesh.triangles[slot / 3];
    return edge_key(t[slot % 3], t[(slot % 3 + 1) % 3]);
  };
  auto forward = [&](std::uint32_t slot) {  // traversed from the smaller to the larger index
    const Mesh_triangle& t = mesh.triangles[slot / 3];
    return t[slot % 3] < t[(slot % 3 + 1) % 3];
  };
  for (std::size_t begin = 0; begin < slots.size();) {
    const std::uint64_t key = key_of(slots[begin]);
    std::size_t end = begin + 1;
    while (end < slots.size() && key_of(slots[end]) == key) ++end;
    const std::size_t uses = end - begin;
    if (uses == 1) {
      ++report.boundary_edges;
    } else if (uses == 2) {
      const std::uint32_t x = slots[begin], y = slots[begin + 1];
      const bool same = forward(x) == forward(y);
      if (same) report.consistently_oriented = false;
      edges.neighbour[x] = y / 3;
      edges.neighbour[y] = x / 3;
      edges.same_direction[x] = edges.same_direction[y] = same;
    } else {
      ++report.non_manifold_edges;
    }
    if (uses != 2)
      for (std::size_t i = begin; i < end; ++i) edges.on_bad_edge[slots[i] / 3] = 1;
    for (std::size_t i = begin + 1; i < end; ++i) edges.connected.unite(slots[begin] / 3, slots[i] / 3);
    begin = end;
  }
  report.closed = report.boundary_edges == 0 && report.non_manifold_edges == 0;
  return edges;
}

/// The edge-connected components, numbered in order of their first triangle.
struct Components {
  std::vector<std::uint32_t> of;  // component of each triangle
  std::vector<bool> closed;       // no triangle of the component has a boundary or non-manifold edge
};

/// numbers the components and says which are closed, counting both in `report`.
Components find_components(Edge_adjacency& edges, Mesh_report& report) {
  const std::size_t n = edges.on_bad_edge.size();
  Components components;
  components.of = huge_vector<std::uint32_t>(n, 0);
  std::vector<std::uint32_t> index_of_root = huge_vector(n, none);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t root = edges.connected.find(i);
    if (index_of_root[root] == none) {
      index_of_root[root] = static_cast<std::uint32_t>(components.closed.size());
      components.closed.push_back(true);
    }
    components.of[i] = index_of_root[root];
    if (edges.on_bad_edge[i]) components.closed[components.of[i]] = false;
  }
  report.components = components.closed.size();
  report.closed_components =
      static_cast<std::size_t>(std::count(components.closed.begin(), components.closed.end(), true));
  return components;
}

// ---------------------------------------------------------------------------------------
// Orientation

/// makes neighbouring triangles agree: breadth-first over the manifold edges (a triangle's
/// edges in increasing edge key), keeping each patch's majority orientation; the triangles
/// are flipped only when `fix`. A non-orientable surface is reported, and then no component
/// counts as closed.
void orient_consistently(Triangle_mesh& mesh, const Edge_adjacency& edges, bool fix, Components& components,
                         Mesh_report& report) {
  const std::size_t n = mesh.triangles.size();
  std::vector<std::int8_t> flipped = huge_vector<std::int8_t>(n, -1);
  std::vector<std::uint32_t> patch;
  reserve_huge(patch, n);
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (flipped[seed] >= 0) continue;
    patch.clear();
    patch.push_back(seed);
    flipped[seed] = 0;
    std::size_t flips = 0;
    for (std::size_t head = 0; head < patch.size(); ++head) {
      const std::uint32_t t = patch[head];
      const Mesh_triangle& corners = mesh.triangles[t];
      std::array<std::uint32_t, 3> order{0, 1, 2};
      std::array<std::uint64_t, 3> keys;
      for (int k = 0; k < 3; ++k) keys[k] = edge_key(corners[k], corners[(k + 1) % 3]);
      std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
      for (std::uint32_t k : order) {
        const std::uint32_t slot = 3 * t + k;
        const std::uint32_t other = edges.neighbour[slot];
        if (other == none) continue;
        const std::int8_t wanted = static_cast<std::int8_t>(flipped[t] ^ (edges.same_direction[slot] ? 1 : 0));
        if (flipped[other] < 0) {
          flipped[other] = wanted;
          flips += wanted;
          patch.push_back(other);
        } else if (flipped[other] != wanted) {
          report.orientable = false;
        }
      }
    }
    if (2 * flips > patch.size())
      for (std::uint32_t t : patch) flipped[t] = static_cast<std::int8_t>(1 - flipped[t]);
  }
  if (!report.orientable) {
    report.warnings.push_back("non-orientable surface (Moebius-like): orientation left partly inconsistent");
    std::fill(components.closed.begin(), components.closed.end(), false);
  }
  if (fix) {
    for (std::uint32_t i = 0; i < n; ++i)
      if (flipped[i] == 1) flip(mesh.triangles[i], report);
  }
}

/// returns the triangles as CGAL polygon-soup faces.
std::vector<Polygon> polygons_of(const Triangle_mesh& mesh) {
  std::vector<Polygon> polygons;
  polygons.reserve(mesh.triangles.size());
  for (const Mesh_triangle& t : mesh.triangles) polygons.push_back({t[0], t[1], t[2]});
  return polygons;
}

/// returns whether some vertex has triangles that do not form one fan joined by manifold
/// edges (a non-manifold vertex): union-find on the corners, joining the two corners of a
/// vertex across each manifold edge.
bool has_non_manifold_vertex(const Triangle_mesh& mesh, const Edge_adjacency& edges) {
  const std::size_t n = mesh.triangles.size();
  Union_find corners(3 * n);
  for (std::uint32_t t = 0; t < n; ++t)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t other = edges.neighbour[3 * t + k];
      if (other == none || other < t) continue;
      const Mesh_triangle& a = mesh.triangles[t];
      const Mesh_triangle& b = mesh.triangles[other];
      for (std::uint32_t end : {a[k], a[(k + 1) % 3]})
        for (std::uint32_t j = 0; j < 3; ++j)
          if (b[j] == end) corners.unite(3 * t + (end == a[k] ? k : (k + 1) % 3), 3 * other + j);
    }
  std::vector<std::uint32_t> root_of(mesh.vertices.size(), none);
  for (std::uint32_t t = 0; t < n; ++t)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.triangles[t][k];
      const std::uint32_t root = corners.find(3 * t + k);
      if (root_of[v] == none)
        root_of[v] = root;
      else if (root_of[v] != root)
        return true;
    }
  return false;
}

std::vector<Point_3> points_of(const Triangle_mesh& mesh) {
  std::vector<Point_3> points;
  points.reserve(mesh.vertices.size());
  for (const Vector3& p : mesh.vertices) points.push_back({p.x(), p.y(), p.z()});
  return points;
}

/// returns whether the face of `sm` with index `face` runs the same way as `triangle`.
bool same_cycle(const Surface_mesh& sm, Surface_mesh::Face_index face, const Mesh_triangle& triangle,
                const std::vector<Point_3>& points) {
  std::array<Point_3, 3> corners;
  int k = 0;
  for (auto v : CGAL::vertices_around_face(sm.halfedge(face), sm)) {
    if (k == 3) return true;  // not a triangle: cannot happen for a triangle soup
    corners[k++] = sm.point(v);
  }
  for (int start = 0; start < 3; ++start)
    if (corners[start] == points[triangle[0]]) return corners[(start + 1) % 3] == points[triangle[1]];
  return true;
}

/// turns the whole closed, consistently oriented mesh so that it bounds a volume (CGAL's
/// `orient_to_bound_a_volume`, exact predicates: nested shells bound the volume between
/// them). Returns false, changing nothing, when the mesh is not a polygon mesh (a
/// non-manifold vertex) or breaks CGAL's preconditions: zero-area triangles, a surface that
/// intersects itself (two flat shells wound both ways tripped CGAL's coplanarity assertion
/// in `is_outward_oriented`: found by fuzz_mesh_binary_stl, issue 11), or a CGAL assertion
/// (a mesh too big for the self-intersection test).
bool orient_mesh_to_bound_a_volume(Triangle_mesh& mesh, const Edge_adjacency& edges, Mesh_report& report) {
  if (report.degenerate_triangles > 0 || report.self_intersecting.value_or(false)) return false;
  if (has_non_manifold_vertex(mesh, edges)) return false;
  const std::vector<Point_3> points = points_of(mesh);
  Surface_mesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons_of(mesh), sm);
  if (sm.number_of_faces() != mesh.triangles.size()) return false;
  try {
    PMP::orient_to_bound_a_volume(sm);
  } catch (const CGAL::Failure_exception&) {
    return false;
  }
  for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i)
    if (!same_cycle(sm, Surface_mesh::Face_index(i), mesh.triangles[i], points)) flip(mesh.triangles[i], report);
  return true;
}

/// One corner of the fan around a vertex `v`: the triangle runs `previous -> v -> next`.
struct Fan_corner {
  std::uint32_t previous;
  std::uint32_t next;
};

/// returns whether the corners around a vertex of a closed, consistently oriented surface
/// form one cycle (the vertex is manifold): the triangle after `(p, v, q)` around `v` is the
/// one whose previous vertex is `q`.
bool is_single_fan(std::vector<Fan_corner> corners) {
  std::sort(corners.begin(), corners.end(),
            [](const Fan_corner& a, const Fan_corner& b) { return a.previous < b.previous; });
  for (std::size_t i = 1; i < corners.size(); ++i)
    if (corners[i].previous == corners[i - 1].previous) return false;
  std::size_t steps = 0;
  std::uint32_t at = 0;
  do {
    const std::uint32_t wanted = corners[at].next;
    auto it = std::lower_bound(corners.begin(), corners.end(), wanted,
                               [](const Fan_corner& c, std::uint32_t value) { return c.previous < value; });
    if (it == corners.end() || it->previous != wanted) return false;
    at = static_cast<std::uint32_t>(it - corners.begin());
    ++steps;
  } while (at != 0 && steps <= corners.size());
  return at == 0 && steps == corners.size();
}

/// returns whether a closed, consistently oriented surface whose highest vertex `top` is
/// manifold (with the fan `corners`) has outward normals. Exact predicates; the test of
/// CGAL's `is_outward_oriented` (Polygon_mesh_processing/orientation.h), done on the fan of
/// the highest vertex alone: the edge of least slope at `top` and the projections to the xy
/// plane of its two triangles decide.
bool is_fan_of_top_vertex_outward(const Triangle_mesh& mesh, std::uint32_t top,
                                  const std::vector<Fan_corner>& corners) {
  const Kernel kernel;
  const auto compare_slope = kernel.compare_slope_3_object();
  auto point = [&](std::uint32_t v) { return point_of(mesh.vertices[v]); };
  const Point_3 p2 = point(top);
  std::size_t least = 0;  // the halfedge previous -> top of least slope
  for (std::size_t i = 1; i < corners.size(); ++i)
    if (compare_slope(point(corners[i].previous), p2, point(corners[least].previous), p2) == CGAL::SMALLER) least = i;
  const Point_3 p1 = point(corners[least].previous);
  const Point_3 p3 = point(corners[least].next);  // third corner of that halfedge's triangle
  std::optional<Point_3> p4;                      // third corner of the triangle across it
  for (const Fan_corner& corner : corners)
    if (corner.next == corners[least].previous) p4 = point(corner.previous);
  if (!p4) return true;  // cannot happen on a closed manifold fan
  auto xy = [](const Point_3& p) { return Point_2(p.x(), p.y()); };
  const CGAL::Orientation p1p2p3 = CGAL::orientation(xy(p1), xy(p2), xy(p3));
  const CGAL::Orientation p2p1p4 = CGAL::orientation(xy(p2), xy(p1), xy(*p4));
  if (p1p2p3 == CGAL::COLLINEAR) return p2p1p4 == CGAL::LEFT_TURN;
  if (p2p1p4 == CGAL::COLLINEAR) return p1p2p3 == CGAL::LEFT_TURN;
  if (p1p2p3 == p2p1p4) return p1p2p3 == CGAL::LEFT_TURN;
  if (p1p2p3 == CGAL::LEFT_TURN) return CGAL::orientation(p1, p2, p3, *p4) == CGAL::NEGATIVE;
  return CGAL::orientation(p2, p1, *p4, p3) == CGAL::NEGATIVE;
}

/// returns whether the closed component made of the triangles `members` is outward: the
/// exact test of `is_fan_of_top_vertex_outward` at a highest vertex (exact comparison of z)
/// that is manifold, or the sign of the component's signed volume (floating point, with a
/// warning) when every highest vertex is non-manifold.
bool is_component_outward(const Triangle_mesh& mesh, const std::vector<std::uint32_t>& members, std::uint32_t component,
                          Mesh_report& report) {
  double top_z = -INFINITY;
  for (std::uint32_t i : members)
    for (std::uint32_t v : mesh.triangles[i]) top_z = std::max(top_z, mesh.vertices[v].z());
  // the highest vertices in order of first use, each with its fan
  std::vector<std::uint32_t> tops;
  std::unordered_map<std::uint32_t, std::vector<Fan_corner>> fans;
  for (std::uint32_t i : members) {
    const Mesh_triangle& t = mesh.triangles[i];
    for (int k = 0; k < 3; ++k) {
      if (mesh.vertices[t[k]].z() != top_z) continue;
      auto [it, inserted] = fans.try_emplace(t[k]);
      if (inserted) tops.push_back(t[k]);
      it->second.push_back({t[(k + 2) % 3], t[(k + 1) % 3]});
    }
  }
  for (std::uint32_t top : tops)
    if (is_single_fan(fans[top])) return is_fan_of_top_vertex_outward(mesh, top, fans[top]);
  Triangle_mesh part;
  part.vertices = mesh.vertices;
  for (std::uint32_t i : members) part.triangles.push_back(mesh.triangles[i]);
  report.warnings.push_back("component " + std::to_string(component) +
                            " has a non-manifold vertex: outward side decided by its signed volume");
  return mesh_properties(part).signed_volume > 0.0;
}

/// returns the triangles of each component, in increasing order.
std::vector<std::vector<std::uint32_t>> members_of_components(const Components& components) {
  std::vector<std::size_t> sizes(components.closed.size(), 0);
  for (std::uint32_t c : components.of) ++sizes[c];
  std::vector<std::vector<std::uint32_t>> members(components.closed.size());
  for (std::size_t c = 0; c < members.size(); ++c) reserve_huge(members[c], sizes[c]);
  for (std::uint32_t i = 0; i < components.of.size(); ++i) members[components.of[i]].push_back(i);
  return members;
}

/// turns every closed component outward on its own (see `is_component_outward`).
void orient_components_outward(Triangle_mesh& mesh, const Components& components, Mesh_report& report) {
  const std::vector<std::vector<std::uint32_t>> members_of = members_of_components(components);
  for (std::uint32_t c = 0; c < components.closed.size(); ++c) {
    if (!components.closed[c]) continue;
    if (is_component_outward(mesh, members_of[c], c, report)) continue;
    for (std::uint32_t i : members_of[c]) flip(mesh.triangles[i], report);
  }
}

/// turns the closed components outward when `fix` (the whole closed mesh at once when it has
/// several components, so that nested shells bound a volume, else component by component);
/// without `fix`, only reports whether the mesh as given is closed, consistent and of
/// positive volume.
void orient_outward(Triangle_mesh& mesh, const Edge_adjacency& edges, const Components& components, bool fix,
                    Mesh_report& report) {
  if (!fix) {
    report.outward = report.closed && report.consistently_oriented && mesh_properties(mesh).signed_volume > 0.0;
    return;
  }
  if (!report.orientable) return;
  if (report.closed && report.components > 1) report.outward = orient_mesh_to_bound_a_volume(mesh, edges, report);
  if (!report.outward) {
    orient_components_outward(mesh, components, report);
    report.outward = report.closed_components > 0;
  }
}

// ---------------------------------------------------------------------------------------
// Self-intersections

/// runs the self-intersection test when asked and the mesh is within the limit, with a
/// warning when the surface intersects itself or the test is skipped.
void check_self_intersections(const Triangle_mesh& mesh, const Mesh_repair_options& options, Mesh_report& report) {
  if (!options.check_self_intersections) return;
  const std::size_t n = mesh.triangles.size();
  if (n > options.self_intersection_limit) {
    report.warnings.push_back("self-intersection test skipped (" + std::to_string(n) + " triangles > limit " +
                              std::to_string(options.self_intersection_limit) + ")");
    return;
  }
  report.self_intersecting = has_self_intersections(mesh);
  if (*report.self_intersecting) report.warnings.push_back("surface intersects itself");
}

// ---------------------------------------------------------------------------------------
// Report and mass properties

/// adds one warning for each kind of defect counted in `report`.
void warn_about_counted_defects(bool fixed_orientation, Mesh_report& report) {
  if (report.degenerate_triangles > 0)
    report.warnings.push_back(std::to_string(report.degenerate_triangles) + " zero-area triangles");
  if (report.removed_triangles > 0)
    report.warnings.push_back(std::to_string(report.removed_triangles) + " triangles with a repeated vertex removed");
  if (report.non_manifold_edges > 0)
    report.warnings.push_back(std::to_string(report.non_manifold_edges) + " non-manifold edges");
  if (!report.consistently_oriented)
    report.warnings.push_back(fixed_orientation ? "inconsistent orientation fixed (" +
                                                      std::to_string(report.flipped_triangles) + " triangles flipped)"
                                                : "inconsistent orientation");
}

/// sets the mass properties, the volume and the origin `o` of `loaded` (whose `mesh` and
/// `report` are final) and `r_max`: the volume centroid of the closed mesh, else of its
/// closed components (open parts such as sheets and fins carry no volume), else the area
/// centroid, with a warning.
void set_volume_and_origin(const Components& components, Loaded_mesh& loaded) {
  const Triangle_mesh& mesh = loaded.mesh;
  Mesh_report& report = loaded.report;
  loaded.properties = mesh_properties(mesh);
  if (report.closed && report.orientable && loaded.properties.signed_volume > 0.0) {
    loaded.volume = loaded.properties.signed_volume;
    loaded.origin = loaded.properties.volume_centroid;
  } else if (report.orientable && report.closed_components > 0) {
    // the closed components on the same vertices (lent, not copied)
    Triangle_mesh solid;
    solid.vertices = std::move(loaded.mesh.vertices);
    reserve_huge(solid.triangles, mesh.triangles.size());
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i)
      if (components.closed[components.of[i]]) solid.triangles.push_back(mesh.triangles[i]);
    const Mesh_properties solid_properties = mesh_properties(solid);
    loaded.mesh.vertices = std::move(solid.vertices);
    if (solid_properties.signed_volume > 0.0) {
      loaded.volume = solid_properties.signed_volume;
      loaded.origin = solid_properties.volume_centroid;
      report.warnings.push_back("open mesh (" + std::to_string(report.boundary_edges) + " boundary edges, " +
                                std::to_string(report.components - report.closed_components) +
                                " open components): volume and origin from its " +
                                std::to_string(report.closed_components) + " closed components");
    } else {
      loaded.origin = loaded.properties.area_centroid;
      report.warnings.push_back("mesh does not bound a volume: origin is the area centroid");
    }
  } else {
    loaded.origin = loaded.properties.area_centroid;
    report.warnings.push_back(report.boundary_edges > 0 ? "open mesh (" + std::to_string(report.boundary_edges) +
                                                              " boundary edges): origin is the area centroid"
                                                        : "mesh does not bound a volume: origin is the area centroid");
  }
  loaded.r_max = max_distance_from(mesh, loaded.origin);
  if (!(loaded.r_max > 0.0)) loaded.r_max = 1.0;
}

/// warns when the parts (edge-connected components) of an open mesh are wound against each
/// other. Seen from a part's own centre `m` (the mean of its triangles' corners), the signed
/// cone volumes `det(a - m, b - m, c - m)` of a part that curls one way (a cup, a tent, a
/// closed shell) share one sign: positive when its normals face away from `m`. A part
/// counts when its signed sum is at least half its absolute sum (floating point; a flat
/// part does not count). Closed parts have been turned outward; an open part keeps its
/// file's winding, which is its inward side, so parts of opposite signs give contact
/// normals of opposite senses.
void warn_about_parts_wound_against_each_other(const Loaded_mesh& loaded, const Components& components,
                                               Mesh_report& report) {
  if (report.closed || components.closed.size() < 2) return;
  const Triangle_mesh& mesh = loaded.mesh;
  const std::size_t count = components.closed.size();
  std::vector<Vector3> centre(count, Vector3::Zero());
  std::vector<std::size_t> corners(count, 0);
  const Vector3 reference = 0.5 * (loaded.properties.box.min + loaded.properties.box.max);
  for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto [a, b, c] = mesh.corners(i);
    centre[components.of[i]] += (a - reference) + (b - reference) + (c - reference);
    corners[components.of[i]] += 3;
  }
  for (std::size_t c = 0; c < count; ++c) centre[c] = reference + centre[c] / static_cast<double>(corners[c]);
  std::vector<double> signed_sum(count, 0.0), absolute_sum(count, 0.0);
  for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
    const std::uint32_t part = components.of[i];
    const auto [a, b, c] = mesh.corners(i);
    const double det = (a - centre[part]).dot((b - centre[part]).cross(c - centre[part]));
    signed_sum[part] += det;
    absolute_sum[part] += std::abs(det);
  }
  std::size_t outward = 0, inward = 0, open_counted = 0;
  for (std::size_t c = 0; c < count; ++c) {
    if (!(absolute_sum[c] > 0.0) || !(std::abs(signed_sum[c]) >= 0.5 * absolute_sum[c])) continue;
    (signed_sum[c] > 0.0 ? outward : inward)++;
    open_counted += !components.closed[c];
  }
  if (open_counted > 0 && outward > 0 && inward > 0)
    report.warnings.push_back("open mesh wound inconsistently between parts: " + std::to_string(outward) +
                              " parts face outward and " + std::to_string(inward) +
                              " inward, each seen from its own centre (closed parts are turned outward; an open "
                              "part keeps its file's winding, which gives its inward side)");
}

}  // namespace

Loaded_mesh prepare_mesh(Triangle_mesh mesh, const Mesh_repair_options& options, const std::string& where) {
  Loaded_mesh loaded;
  Mesh_report& report = loaded.report;
  Mesh_stage_seconds& seconds = loaded.seconds;
  auto start = Clock::now();
  check_finite_coordinates(mesh, where);
  remove_repeated_index_triangles(mesh, where, report, loaded.source_triangle);
  remove_unused_vertices(mesh);
  report.degenerate_triangles = count_zero_area_triangles(mesh);
  seconds.clean = seconds_since(start);

  start = Clock::now();
  Edge_adjacency edges = analyse_edges(mesh, report);
  Components components = find_components(edges, report);
  seconds.edges = seconds_since(start);

  // the self-intersection test first: orienting a closed mesh as a whole needs its answer
  start = Clock::now();
  check_self_intersections(mesh, options, report);
  seconds.self_intersection = seconds_since(start);

  start = Clock::now();
  orient_consistently(mesh, edges, options.fix_orientation, components, report);
  orient_outward(mesh, edges, components, options.fix_orientation, report);
  seconds.orientation = seconds_since(start);
  warn_about_counted_defects(options.fix_orientation, report);

  start = Clock::now();
  report.vertices = mesh.vertices.size();
  report.triangles = mesh.triangles.size();
  loaded.mesh = std::move(mesh);
  set_volume_and_origin(components, loaded);
  warn_about_parts_wound_against_each_other(loaded, components, report);
  seconds.properties = seconds_since(start);
  return loaded;
}

}  // namespace poinsot
