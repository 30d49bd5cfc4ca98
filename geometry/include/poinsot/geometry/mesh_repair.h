#pragma once
/// \file mesh_repair.h
/// Validation and repair of an in-memory triangle mesh before the grasp tests use it:
/// finite coordinates, triangles with a repeated vertex, unused vertices, zero-area
/// triangles, boundary and non-manifold edges, components, consistent and outward
/// orientation, self-intersections, and the mass properties that give the default origin
/// `o` and `r_max` (SPEC 1). io's `load_mesh` runs it on every file it reads.

#include <poinsot/geometry/mesh.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace poinsot {

/// Options of `prepare_mesh`.
struct Mesh_repair_options {
  bool fix_orientation = true;           ///< make orientation consistent and closed components outward
  bool check_self_intersections = true;  ///< the exact self-intersection test (`has_self_intersections`)
  /// skip that test above this many triangles (about 3 us of CPU a triangle here: a
  /// 1.3M-triangle sphere takes 4.6 s, more than loading it)
  std::size_t self_intersection_limit = 300000;
};

/// What validation found (and fixed). Counts refer to the mesh given to `prepare_mesh` (io's
/// `load_mesh` first welds the vertices with identical coordinates across all of a file's
/// meshes).
struct Mesh_report {
  std::size_t vertices = 0;               ///< after repair (unused vertices dropped)
  std::size_t triangles = 0;              ///< after repair (repeated-index triangles dropped)
  std::size_t ignored_primitives = 0;     ///< points and lines in the file (not surfaces); set by io's `load_mesh`
  std::size_t removed_triangles = 0;      ///< triangles with a repeated vertex index (dropped)
  std::size_t degenerate_triangles = 0;   ///< zero-area triangles (collinear corners, exact test); kept, never hit
  std::size_t boundary_edges = 0;         ///< edges used by one triangle (open mesh)
  std::size_t non_manifold_edges = 0;     ///< edges used by more than two triangles
  std::size_t components = 0;             ///< edge-connected components
  std::size_t closed_components = 0;      ///< components without boundary or non-manifold edges
  bool closed = false;                    ///< no boundary and no non-manifold edge
  bool orientable = true;                 ///< every component can be oriented consistently
  bool consistently_oriented = true;      ///< as loaded: every manifold edge is traversed once each way
  std::size_t flipped_triangles = 0;      ///< triangles reversed by orientation fixing
  bool outward = false;                   ///< every closed component bounds its volume outward (after fixing)
  std::optional<bool> self_intersecting;  ///< empty when the test was skipped
  std::vector<std::string> warnings;      ///< one line each, for the user
};

/// Wall-clock seconds of each loading stage (`poinsot bench mesh` prints them). `import` and
/// `weld` are set by io's `load_mesh` only.
struct Mesh_stage_seconds {
  double import = 0.0;             ///< reading the file (assimp)
  double weld = 0.0;               ///< node transforms, unit scale and welding of identical vertices
  double clean = 0.0;              ///< finite coordinates, repeated-index triangles, unused vertices, zero-area count
  double edges = 0.0;              ///< edge classification and components
  double orientation = 0.0;        ///< consistent, then outward orientation
  double self_intersection = 0.0;  ///< the self-intersection test (0 when skipped)
  double properties = 0.0;         ///< mass properties, volume, origin and `r_max`
};

/// A named part of a mesh file: the triangles that one node of the file places from one of
/// its meshes with one material. OBJ: `group` is the `g` (or `o`) name, `material` the
/// `usemtl` name; glTF, Collada, FBX, ...: the node's and the mesh's names. Empty strings for
/// what the file does not name.
struct Mesh_part {
  std::string group;     ///< name of the node that places the triangles
  std::string mesh;      ///< name of the file's mesh (assimp names an OBJ group's per-material meshes)
  std::string material;  ///< name of the material
  friend bool operator==(const Mesh_part&, const Mesh_part&) = default;
};

/// A validated mesh with the quantities the grasp tests need (what `prepare_mesh` and io's
/// `load_mesh` return).
struct Loaded_mesh {
  Triangle_mesh mesh;                ///< the repaired mesh (outward when `report.outward`)
  Mesh_report report;                ///< what validation found and fixed
  Mesh_properties properties;        ///< mass properties of the whole repaired mesh
  double volume = 0.0;               ///< volume enclosed by the closed components (0 when there is none)
  Vector3 origin = Vector3::Zero();  ///< default origin `o`: volume centroid of the closed components, else the area
                                     ///< centroid (with a warning)
  double r_max = 1.0;                ///< largest distance from `origin` to a vertex (SPEC 1), > 0
  /// for each triangle of `mesh`, the index of the face it came from: in the triangles given
  /// to `prepare_mesh`, or (io's `load_mesh`) in the file, faces numbered in the file's order
  /// (mesh after mesh as assimp lists them; a polygon's triangles share the polygon's index)
  std::vector<std::uint32_t> source_triangle;
  /// (io's `load_mesh`) the file's named parts, each listed once; empty when the format names
  /// none (binary STL, `prepare_mesh`)
  std::vector<Mesh_part> parts;
  /// for each triangle of `mesh`, its index in `parts` (empty when `parts` is)
  std::vector<std::uint32_t> triangle_part;
  Mesh_stage_seconds seconds;  ///< time spent in each stage
};

/// returns whether the surface intersects itself: two triangles meet anywhere but in the
/// vertices and the edge they share (vertices with equal coordinates are shared), or a
/// triangle has zero area (CGAL's convention). Exact predicates, complete. O(n log n + k) for
/// k pairs of triangles whose boxes overlap, pairs sharing a vertex of high degree excepted:
/// those are paired by the directions of their opposite edges seen from that vertex, so a
/// fan of d triangles costs O(d log d), not the d^2 of CGAL's `does_self_intersect`
/// (mesh_repair_self_intersection.cpp says how).
bool has_self_intersections(const Triangle_mesh& mesh);

/// returns `mesh` validated and repaired (see `Mesh_report`) with its mass properties.
/// Steps, in order: every coordinate must be finite; triangles with a repeated vertex index
/// are dropped; vertices no triangle uses are dropped; zero-area triangles are counted
/// (exact predicate) and kept; edges are classified (boundary, manifold, non-manifold) and
/// edge-connected components found. Orientation (when `options.fix_orientation`): triangles
/// are flipped to agree with their edge neighbours (keeping each component's majority
/// orientation); then closed components are turned outward — with CGAL's
/// `orient_to_bound_a_volume` (exact predicates, nested shells bound their volume) when the
/// whole mesh is a closed polygon mesh of several components, else per closed component
/// with the exact test of CGAL's `is_outward_oriented` at the component's highest vertex,
/// falling back to the sign of the component's signed volume (floating point, with a
/// warning) when that vertex is non-manifold. Then the optional self-intersection test
/// (`has_self_intersections`: exact predicates; touching at a shared vertex or edge is not
/// an intersection). The volume and origin come from the closed components (floating
/// point). Each part of an open mesh keeps the winding of its file (the majority winding of
/// its triangles), which is its inward side; a warning says when parts face the origin in
/// opposite senses. `where` names the mesh in messages. Throws `Error` when a coordinate is
/// not finite, a triangle index is out of range, or no triangle with three distinct vertices
/// is left.
Loaded_mesh prepare_mesh(Triangle_mesh mesh, const Mesh_repair_options& options, const std::string& where);

}  // namespace poinsot
