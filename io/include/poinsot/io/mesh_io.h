#pragma once
/// \file mesh_io.h
/// Triangle meshes in and out: loading every format assimp reads (OBJ, STL ascii and
/// binary, PLY, OFF, glTF/GLB, ...) into a validated mesh (geometry/mesh_repair.h: report,
/// outward orientation, mass properties), and writing a mesh with contact markers and
/// friction cones as PLY or glTF/GLB.

#include <poinsot/geometry/contact.h>
#include <poinsot/geometry/mesh.h>
#include <poinsot/geometry/mesh_repair.h>

#include <array>
#include <span>
#include <string>
#include <vector>

namespace poinsot {

/// Options of `load_mesh`: the repair options of `prepare_mesh` plus the unit change.
struct Mesh_load_options : Mesh_repair_options {
  double scale = 1.0;  ///< every coordinate is multiplied by it (unit change), > 0
};

/// loads the triangles of every mesh in `path` (node transforms applied, polygons
/// triangulated, points and lines ignored), welds identical vertices, scales, then runs
/// geometry's `prepare_mesh` (validation, repair, mass properties). Throws `Error` with a
/// one-line message naming the file when it is missing, of an unknown or unreadable format,
/// malformed, has a non-finite coordinate, or has no triangle (e.g. a point cloud), or when
/// its header declares more elements than the file can hold (OFF, PLY: such files make
/// assimp allocate or loop for minutes).
Loaded_mesh load_mesh(const std::string& path, const Mesh_load_options& options = {});

/// Which name of a mesh part (`Mesh_part`) a selection matches.
enum class Part_name {
  group,     ///< the part's group: the name of the node that places it, or of its mesh
  material,  ///< the part's material name
};

/// returns, for each triangle of `loaded.mesh`, whether its part (`Loaded_mesh::parts`) has
/// one of `names` as its group or material (exact, case-sensitive comparison). Throws `Error`
/// naming `where` when a name belongs to no part (the message lists the names the file has,
/// up to 20) or when the file names no parts at all (binary STL).
[[nodiscard]] std::vector<bool> triangles_named(const Loaded_mesh& loaded, Part_name kind,
                                                std::span<const std::string> names, const std::string& where);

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

/// An RGB colour, components in [0, 1].
using Colour = std::array<double, 3>;

/// returns colour `index` of the palette the writers use for grasps (red, blue, green, ...).
Colour palette_colour(std::size_t index);

/// returns small spheres at the contact points and their friction cones (see
/// `write_mesh_with_contacts`), sized from `mesh`'s bounding box unless `options` fix the
/// sizes. Throws `Error` naming `where` and the contact for an invalid contact.
Triangle_mesh contact_markers(std::span<const Contact_3> contacts, const Triangle_mesh& mesh,
                              const Marker_options& options, const std::string& where);

/// One part of a written scene: a named, coloured mesh (one glTF node, one PLY colour).
struct Scene_part {
  std::string name;
  Colour colour{0.7, 0.7, 0.72};
  Triangle_mesh mesh;
};

/// throws `Error` unless `path` ends in .ply, .glb or .gltf and can be written
/// (`check_output_path`); commands call it before any work is done.
void check_scene_path(const std::string& path);

/// writes the parts as PLY, GLB or glTF by the extension of `path` (one node per part),
/// atomically. Throws `Error` for another extension or when the file cannot be written.
void write_scene(const std::string& path, std::span<const Scene_part> parts);

}  // namespace poinsot
