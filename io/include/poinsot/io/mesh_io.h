#pragma once
/// \file mesh_io.h
/// Triangle meshes in and out: loading every format assimp reads (OBJ, STL ascii and
/// binary, PLY, OFF, glTF/GLB, ...), validation with a report, outward orientation of closed
/// meshes, mass properties (volume, volume centroid as the default origin of SPEC 1, r_max),
/// and writing a mesh with contact markers and friction cones as PLY or glTF/GLB.

#include <poinsot/geometry/contact.h>
#include <poinsot/geometry/mesh.h>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace poinsot {

/// Options of `load_mesh` / `prepare_mesh`.
struct Mesh_load_options {
  double scale = 1.0;                          ///< every coordinate is multiplied by it (unit change), > 0
  bool fix_orientation = true;                 ///< make orientation consistent and closed components outward
  bool check_self_intersections = true;        ///< CGAL PMP self-intersection test (exact predicates)
  std::size_t self_intersection_limit = 300000;  ///< skip that test above this many triangles (it is slow)
};

/// What validation found (and fixed). Counts refer to the mesh after welding vertices with
/// identical coordinates across all of the file's meshes.
struct Mesh_report {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  std::size_t ignored_primitives = 0;       ///< points and lines in the file (not surfaces)
  std::size_t removed_triangles = 0;        ///< triangles with a repeated vertex index (dropped)
  std::size_t degenerate_triangles = 0;     ///< zero-area triangles (collinear corners, exact test); kept, never hit
  std::size_t boundary_edges = 0;           ///< edges used by one triangle (open mesh)
  std::size_t non_manifold_edges = 0;       ///< edges used by more than two triangles
  std::size_t components = 0;               ///< edge-connected components
  std::size_t closed_components = 0;        ///< components without boundary or non-manifold edges
  bool closed = false;                      ///< no boundary and no non-manifold edge
  bool orientable = true;                   ///< every component can be oriented consistently
  bool consistently_oriented = true;        ///< as loaded: every manifold edge is traversed once each way
  std::size_t flipped_triangles = 0;        ///< triangles reversed by orientation fixing
  bool outward = false;                     ///< every closed component bounds its volume outward (after fixing)
  std::optional<bool> self_intersecting;    ///< empty when the test was skipped
  std::vector<std::string> warnings;        ///< one line each, for the user
};

/// A loaded, validated mesh with the quantities the grasp tests need.
struct Loaded_mesh {
  Triangle_mesh mesh;
  Mesh_report report;
  Mesh_properties properties;
  double volume = 0.0;              ///< volume enclosed by the closed components (0 when there is none)
  Vector3 origin = Vector3::Zero();  ///< default origin `o`: volume centroid of the closed components, else the area centroid (with a warning)
  double r_max = 1.0;               ///< largest distance from `origin` to a vertex (SPEC 1), > 0
};

/// loads the triangles of every mesh in `path` (node transforms applied, polygons
/// triangulated, points and lines ignored), welds identical vertices, scales, then runs
/// `prepare_mesh`. Throws `Error` with a one-line message naming the file when it is
/// missing, of an unknown or unreadable format, malformed, has a non-finite coordinate, or
/// has no triangle (e.g. a point cloud), or when its header declares more elements than the
/// file can hold (OFF, PLY: such files make assimp allocate or loop for minutes).
Loaded_mesh load_mesh(const std::string& path, const Mesh_load_options& options = {});

/// validates and orients `mesh` in place (see `Mesh_report`) and computes the mass
/// properties. Orientation: triangles are flipped to agree with their edge neighbours
/// (keeping each component's majority orientation); then closed components are turned
/// outward — with CGAL's `orient_to_bound_a_volume` (exact predicates, nested shells bound
/// their volume) when the whole mesh is a closed polygon mesh, else per closed component
/// with CGAL's `is_outward_oriented` (exact), falling back to the sign of the component's
/// signed volume (floating point) when a component is not a polygon mesh (non-manifold
/// vertex). Vertices no triangle uses are dropped. `where` names the mesh in messages. Throws `Error` when no triangle is left or a
/// coordinate is not finite.
Loaded_mesh prepare_mesh(Triangle_mesh mesh, const Mesh_load_options& options, const std::string& where);

/// Options of the written markers (sizes in model units; 0 = automatic from the mesh size).
struct Marker_options {
  double marker_radius = 0.0;  ///< contact sphere radius; default 1.5 % of the bounding-box diagonal
  double cone_height = 0.0;    ///< friction cone height; default 8 % of the bounding-box diagonal
  int cone_segments = 16;      ///< facets around each cone
};

/// writes the mesh plus, for every grasp, a small sphere at each contact point and its
/// friction cone (apex at the contact, half-angle atan(mu), drawn outside the object: its
/// axis is the outward normal, the opposite of the pushing direction; a thin cylinder when
/// mu = 0), so a person can open it in any viewer. The format follows the extension: `.ply`
/// (ASCII, per-vertex colours: object grey, grasp k in palette colour k), `.glb` (binary
/// glTF 2.0) or `.gltf` (glTF 2.0 with an embedded base64 buffer), one node per grasp.
/// Written atomically. Throws `Error` for another extension or when the file cannot be
/// written.
void write_mesh_with_contacts(const std::string& path, const Triangle_mesh& mesh,
                              std::span<const std::vector<Contact_3>> grasps, const Marker_options& options = {});

}  // namespace poinsot
