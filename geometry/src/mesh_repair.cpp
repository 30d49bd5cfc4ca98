/// Mesh validation and repair (the one file that includes CGAL Polygon Mesh Processing: its
/// headers compile slowly). `prepare_mesh` runs the steps below in order. Combinatorial
/// checks (boundary, manifold and orientation consistency of edges) are done directly on the
/// index arrays; geometric decisions (degeneracy, outward orientation, self-intersection) use
/// CGAL's exact predicates.

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/mesh_repair.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace poinsot {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Surface_mesh = CGAL::Surface_mesh<Point_3>;
using Polygon = std::array<std::size_t, 3>;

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

/// drops the triangles with a repeated index (they are not surfaces) and counts them. Throws
/// `Error` for an index out of range or when no triangle is left.
void remove_repeated_index_triangles(Triangle_mesh& mesh, const std::string& where, Mesh_report& report) {
  std::erase_if(mesh.triangles, [&](const Mesh_triangle& t) {
    for (std::uint32_t index : t)
      if (index >= mesh.vertices.size())
        throw Error(where + ": triangle index " + std::to_string(index) + " out of range");
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
    report.removed_triangles += repeated;
    return repeated;
  });
  if (mesh.triangles.empty()) throw Error(where + ": no triangles with three distinct vertices");
}

/// drops the vertices no triangle uses (CGAL's orientation tests would pick an isolated
/// vertex), renumbering the others in order of first use.
void remove_unused_vertices(Triangle_mesh& mesh) {
  std::vector<std::uint32_t> remap(mesh.vertices.size(), UINT32_MAX);
  std::vector<Vector3> used;
  used.reserve(mesh.vertices.size());
  for (Mesh_triangle& t : mesh.triangles)
    for (std::uint32_t& index : t) {
      if (remap[index] == UINT32_MAX) {
        remap[index] = static_cast<std::uint32_t>(used.size());
        used.push_back(mesh.vertices[index]);
      }
      index = remap[index];
    }
  mesh.vertices = std::move(used);
}

/// returns the number of triangles with collinear corners (exact predicate).
std::size_t count_zero_area_triangles(const Triangle_mesh& mesh, const std::vector<Point_3>& points) {
  std::size_t count = 0;
  for (const Mesh_triangle& t : mesh.triangles) count += CGAL::collinear(points[t[0]], points[t[1]], points[t[2]]);
  return count;
}

// ---------------------------------------------------------------------------------------
// Edges and components

struct Union_find {
  std::vector<std::uint32_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

struct Half_edge {
  std::uint64_t key;  // (min vertex << 32) | max vertex
  std::uint32_t triangle;
  bool forward;  // traversed from the smaller to the larger index
};

struct Neighbour {
  std::uint32_t triangle;
  bool same_direction;  // both traverse the shared edge the same way: orientations disagree
};

/// How the triangles meet along their edges.
struct Edge_adjacency {
  std::vector<std::vector<Neighbour>> neighbours;  // across the manifold edges (used by two triangles)
  std::vector<bool> on_bad_edge;                   // has a boundary or non-manifold edge
  Union_find connected;                            // triangles sharing any edge
};

/// classifies every edge by the number of triangles using it (one: boundary, two: manifold,
/// more: non-manifold), counting them in `report` with `closed` and `consistently_oriented`.
Edge_adjacency analyse_edges(const Triangle_mesh& mesh, Mesh_report& report) {
  const std::size_t n = mesh.triangles.size();
  std::vector<Half_edge> half_edges;
  half_edges.reserve(3 * n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const Mesh_triangle& t = mesh.triangles[i];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      half_edges.push_back({(static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b), i, a < b});
    }
  }
  std::sort(half_edges.begin(), half_edges.end(), [](const Half_edge& x, const Half_edge& y) {
    return std::tie(x.key, x.triangle) < std::tie(y.key, y.triangle);
  });
  Edge_adjacency edges{std::vector<std::vector<Neighbour>>(n), std::vector<bool>(n, false), Union_find(n)};
  for (std::size_t begin = 0; begin < half_edges.size();) {
    std::size_t end = begin + 1;
    while (end < half_edges.size() && half_edges[end].key == half_edges[begin].key) ++end;
    const std::size_t uses = end - begin;
    if (uses == 1) {
      ++report.boundary_edges;
      edges.on_bad_edge[half_edges[begin].triangle] = true;
    } else if (uses == 2) {
      const Half_edge& x = half_edges[begin];
      const Half_edge& y = half_edges[begin + 1];
      const bool same = x.forward == y.forward;
      if (same) report.consistently_oriented = false;
      edges.neighbours[x.triangle].push_back({y.triangle, same});
      edges.neighbours[y.triangle].push_back({x.triangle, same});
    } else {
      ++report.non_manifold_edges;
    }
    if (uses != 2)
      for (std::size_t i = begin; i < end; ++i) edges.on_bad_edge[half_edges[i].triangle] = true;
    for (std::size_t i = begin + 1; i < end; ++i)
      edges.connected.unite(half_edges[begin].triangle, half_edges[i].triangle);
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
  components.of.resize(n);
  std::vector<std::uint32_t> index_of_root(n, UINT32_MAX);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t root = edges.connected.find(i);
    if (index_of_root[root] == UINT32_MAX) {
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

/// makes neighbouring triangles agree: breadth-first over the manifold edges, keeping each
/// patch's majority orientation; the triangles are flipped only when `fix`. A non-orientable
/// surface is reported, and then no component counts as closed.
void orient_consistently(Triangle_mesh& mesh, const Edge_adjacency& edges, bool fix, Components& components,
                         Mesh_report& report) {
  const std::size_t n = mesh.triangles.size();
  std::vector<std::int8_t> flipped(n, -1);
  std::vector<std::uint32_t> patch;
  for (std::uint32_t seed = 0; seed < n; ++seed) {
    if (flipped[seed] >= 0) continue;
    patch.clear();
    patch.push_back(seed);
    flipped[seed] = 0;
    std::size_t flips = 0;
    for (std::size_t head = 0; head < patch.size(); ++head) {
      const std::uint32_t t = patch[head];
      for (const Neighbour& neighbour : edges.neighbours[t]) {
        const std::int8_t wanted = static_cast<std::int8_t>(flipped[t] ^ (neighbour.same_direction ? 1 : 0));
        if (flipped[neighbour.triangle] < 0) {
          flipped[neighbour.triangle] = wanted;
          flips += wanted;
          patch.push_back(neighbour.triangle);
        } else if (flipped[neighbour.triangle] != wanted) {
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

/// tries to build a polygon mesh from the triangles; empty optional when the soup is not a
/// polygon mesh (non-manifold vertex or edge).
std::optional<Surface_mesh> to_surface_mesh(const std::vector<Point_3>& points, const std::vector<Polygon>& polygons) {
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) return std::nullopt;
  Surface_mesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  if (sm.number_of_faces() != polygons.size()) return std::nullopt;
  return sm;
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

/// turns the whole mesh so that it bounds a volume (CGAL's `orient_to_bound_a_volume`, exact
/// predicates: nested shells bound the volume between them). Returns false, changing nothing,
/// when the mesh is not a polygon mesh.
bool orient_mesh_to_bound_a_volume(Triangle_mesh& mesh, const std::vector<Point_3>& points, Mesh_report& report) {
  std::optional<Surface_mesh> sm = to_surface_mesh(points, polygons_of(mesh));
  if (!sm) return false;
  PMP::orient_to_bound_a_volume(*sm);
  for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i)
    if (!same_cycle(*sm, Surface_mesh::Face_index(i), mesh.triangles[i], points)) flip(mesh.triangles[i], report);
  return true;
}

/// returns whether the closed component made of the triangles `members` is outward: CGAL's
/// `is_outward_oriented` (exact) on the component alone, or the sign of its signed volume
/// (floating point, with a warning) when it has a non-manifold vertex.
bool is_component_outward(const Triangle_mesh& mesh, const std::vector<Point_3>& points,
                          const std::vector<std::uint32_t>& members, std::uint32_t component, Mesh_report& report) {
  // the component alone, with its own vertices (no isolated vertex for CGAL to pick)
  std::vector<Polygon> polygons;
  std::vector<Point_3> part_points;
  std::unordered_map<std::uint32_t, std::size_t> local;
  polygons.reserve(members.size());
  for (std::uint32_t i : members) {
    Polygon polygon;
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = local.try_emplace(mesh.triangles[i][k], part_points.size());
      if (inserted) part_points.push_back(points[mesh.triangles[i][k]]);
      polygon[k] = it->second;
    }
    polygons.push_back(polygon);
  }
  if (std::optional<Surface_mesh> sm = to_surface_mesh(part_points, polygons)) return PMP::is_outward_oriented(*sm);
  Triangle_mesh part;
  part.vertices = mesh.vertices;
  for (std::uint32_t i : members) part.triangles.push_back(mesh.triangles[i]);
  report.warnings.push_back("component " + std::to_string(component) +
                            " has a non-manifold vertex: outward side decided by its signed volume");
  return mesh_properties(part).signed_volume > 0.0;
}

/// turns every closed component outward on its own (see `is_component_outward`).
void orient_components_outward(Triangle_mesh& mesh, const std::vector<Point_3>& points, const Components& components,
                               Mesh_report& report) {
  std::vector<std::vector<std::uint32_t>> members_of(components.closed.size());
  for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i)
    if (components.closed[components.of[i]]) members_of[components.of[i]].push_back(i);
  for (std::uint32_t c = 0; c < components.closed.size(); ++c) {
    if (!components.closed[c]) continue;
    if (is_component_outward(mesh, points, members_of[c], c, report)) continue;
    for (std::uint32_t i : members_of[c]) flip(mesh.triangles[i], report);
  }
}

/// turns the closed components outward when `fix` (the whole closed mesh at once when it has
/// several components, so that nested shells bound a volume, else component by component);
/// without `fix`, only reports whether the mesh as given is closed, consistent and of
/// positive volume.
void orient_outward(Triangle_mesh& mesh, const std::vector<Point_3>& points, const Components& components, bool fix,
                    Mesh_report& report) {
  if (!fix) {
    report.outward = report.closed && report.consistently_oriented && mesh_properties(mesh).signed_volume > 0.0;
    return;
  }
  if (!report.orientable) return;
  if (report.closed && report.components > 1) report.outward = orient_mesh_to_bound_a_volume(mesh, points, report);
  if (!report.outward) {
    orient_components_outward(mesh, points, components, report);
    report.outward = report.closed_components > 0;
  }
}

// ---------------------------------------------------------------------------------------
// Self-intersections

std::array<Point_3, 3> face_corners(const Surface_mesh& sm, Surface_mesh::Face_index face) {
  std::array<Point_3, 3> corners;
  int k = 0;
  for (auto v : CGAL::vertices_around_face(sm.halfedge(face), sm))
    if (k < 3) corners[k++] = sm.point(v);
  return corners;
}

/// returns whether two triangles that share one or two corner positions meet only there
/// (exact predicates): with one shared corner, neither opposite edge meets the other
/// triangle; with two, the triangles are not coplanar on the same side of the shared edge.
bool only_touching(const std::array<Point_3, 3>& a, const std::array<Point_3, 3>& b) {
  std::vector<int> shared_a, shared_b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) {
        shared_a.push_back(i);
        shared_b.push_back(j);
      }
  using Segment_3 = Kernel::Segment_3;
  using Triangle_3 = Kernel::Triangle_3;
  if (shared_a.size() == 1) {
    const int i = shared_a[0], j = shared_b[0];
    const Segment_3 edge_a(a[(i + 1) % 3], a[(i + 2) % 3]), edge_b(b[(j + 1) % 3], b[(j + 2) % 3]);
    return !CGAL::do_intersect(edge_a, Triangle_3(b[0], b[1], b[2])) &&
           !CGAL::do_intersect(edge_b, Triangle_3(a[0], a[1], a[2]));
  }
  if (shared_a.size() == 2) {
    const Point_3& p = a[shared_a[0]];
    const Point_3& q = a[shared_a[1]];
    const Point_3& r = a[3 - shared_a[0] - shared_a[1]];
    const Point_3& s = b[3 - shared_b[0] - shared_b[1]];
    if (!CGAL::coplanar(p, q, r, s)) return true;
    return CGAL::coplanar_orientation(p, q, r, s) == CGAL::NEGATIVE;
  }
  return false;
}

/// returns whether the surface intersects itself (exact predicates); empty when it cannot be
/// made a polygon mesh even after `orient_polygon_soup`.
std::optional<bool> does_self_intersect(const Triangle_mesh& mesh, const std::vector<Point_3>& points) {
  std::vector<Point_3> soup_points = points;
  std::vector<Polygon> soup = polygons_of(mesh);
  if (std::optional<Surface_mesh> sm = to_surface_mesh(soup_points, soup)) return PMP::does_self_intersect(*sm);
  // not a polygon mesh: orient_polygon_soup duplicates the non-manifold vertices, so faces
  // around them touch at a point the mesh does not share; such touching is not an
  // intersection (the same rule CGAL applies to faces sharing a vertex or an edge)
  PMP::orient_polygon_soup(soup_points, soup);
  std::optional<Surface_mesh> sm = to_surface_mesh(soup_points, soup);
  if (!sm) return std::nullopt;
  std::vector<std::pair<Surface_mesh::Face_index, Surface_mesh::Face_index>> pairs;
  PMP::self_intersections(*sm, std::back_inserter(pairs));
  return std::any_of(pairs.begin(), pairs.end(), [&](const auto& pair) {
    return !only_touching(face_corners(*sm, pair.first), face_corners(*sm, pair.second));
  });
}

/// runs the self-intersection test when asked and the mesh is within the limit (it is slow
/// on big meshes), with a warning when the surface intersects itself or the test is skipped.
void check_self_intersections(const Triangle_mesh& mesh, const std::vector<Point_3>& points,
                              const Mesh_repair_options& options, Mesh_report& report) {
  if (!options.check_self_intersections) return;
  const std::size_t n = mesh.triangles.size();
  if (n > options.self_intersection_limit) {
    report.warnings.push_back("self-intersection test skipped (" + std::to_string(n) + " triangles > limit " +
                              std::to_string(options.self_intersection_limit) + ")");
    return;
  }
  report.self_intersecting = does_self_intersect(mesh, points);
  if (report.self_intersecting.value_or(false)) report.warnings.push_back("surface intersects itself");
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
    Triangle_mesh solid;
    solid.vertices = mesh.vertices;
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i)
      if (components.closed[components.of[i]]) solid.triangles.push_back(mesh.triangles[i]);
    const Mesh_properties solid_properties = mesh_properties(solid);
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

std::vector<Point_3> points_of(const Triangle_mesh& mesh) {
  std::vector<Point_3> points;
  points.reserve(mesh.vertices.size());
  for (const Vector3& p : mesh.vertices) points.push_back({p.x(), p.y(), p.z()});
  return points;
}

}  // namespace

Loaded_mesh prepare_mesh(Triangle_mesh mesh, const Mesh_repair_options& options, const std::string& where) {
  Loaded_mesh loaded;
  Mesh_report& report = loaded.report;
  check_finite_coordinates(mesh, where);
  remove_repeated_index_triangles(mesh, where, report);
  remove_unused_vertices(mesh);
  const std::vector<Point_3> points = points_of(mesh);
  report.degenerate_triangles = count_zero_area_triangles(mesh, points);

  Edge_adjacency edges = analyse_edges(mesh, report);
  Components components = find_components(edges, report);
  orient_consistently(mesh, edges, options.fix_orientation, components, report);
  orient_outward(mesh, points, components, options.fix_orientation, report);
  check_self_intersections(mesh, points, options, report);
  warn_about_counted_defects(options.fix_orientation, report);

  report.vertices = mesh.vertices.size();
  report.triangles = mesh.triangles.size();
  loaded.mesh = std::move(mesh);
  set_volume_and_origin(components, loaded);
  return loaded;
}

}  // namespace poinsot
