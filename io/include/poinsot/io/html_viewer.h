#pragma once
/// \file html_viewer.h
/// The interactive HTML viewer of 3D results (issue 15; the `--html OUT.html` of `contacts`,
/// `synth3d`, `grasp`, `fixture analyse` and `check3d`): one self-contained page that opens by
/// double-click, with no network access. It holds
/// - three.js r111 with its GLTFLoader and OrbitControls (Debian `libjs-three`, embedded into
///   io at build time, so the binary needs no file at run time) and three.js's licence notice;
/// - the scene as a GLB (the writer of `--out x.glb`, io/mesh_io.h) in a base64 string: the
///   parts always shown (object, obstacles, table) and each result's parts (contact markers,
///   friction cones, the posed hand, fixture arrows);
/// - the results table (label, verdict, qualities) written as HTML, so it reads without
///   scripts; the script makes it sortable (click a heading) and shows one result alone when
///   its row is clicked ("Show all" shows every result again);
/// - a text fallback in place of the 3D view when WebGL is unavailable.
/// Meshes are embedded whole (never decimated); the page states the triangle count.

#include <poinsot/geometry/contact.h>
#include <poinsot/io/mesh_io.h>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace poinsot {

/// A coloured mesh of the page; `opacity` < 1 draws it see-through (friction cones).
struct Viewer_part {
  std::string name;
  Colour colour{0.7, 0.7, 0.72};
  Triangle_mesh mesh;
  double opacity = 1.0;
};

/// One row of the results table and the parts shown with it.
struct Viewer_result {
  std::string label;                          ///< "grasp 1"
  std::string verdict;                        ///< "force closure", "not force closure", ...
  bool good = false;                          ///< the verdict is the wanted one (drawn green)
  std::vector<std::optional<double>> values;  ///< one per `Viewer_page::columns`; nothing: not measured
  std::vector<Viewer_part> parts;
};

/// A legend entry: what a colour means ("locator", blue).
struct Viewer_legend {
  std::string label;
  Colour colour;
};

/// Everything the page shows.
struct Viewer_page {
  std::string title;                 ///< "poinsot grasp: barrett on cube.obj"
  std::vector<Viewer_part> scene;    ///< always shown: the object, obstacles, the table
  std::vector<std::string> columns;  ///< the quality columns ("Q1", "r_ball L1", ...)
  std::vector<Viewer_result> results;
  std::vector<Viewer_legend> legend;
  std::vector<std::string> notes;  ///< lines shown under the title
};

/// returns whether this build embeds three.js (it does when `libjs-three` was installed at
/// configure time).
bool html_viewer_available();

/// throws `Error` unless `path` ends in .html or .htm and can be written (`check_output_path`)
/// and three.js is embedded; commands call it before any work is done.
void check_html_path(const std::string& path);

/// returns the page. Throws `Error` when three.js is not embedded or a value is not finite.
std::string viewer_html(const Viewer_page& page);

/// writes the page to `path` atomically (`check_html_path` first).
void write_viewer_html(const std::string& path, const Viewer_page& page);

/// returns the parts of one result's contacts: opaque spheres at the points (`colour`) and
/// see-through friction cones outside the object (the geometry of `contact_markers`, sized
/// from `reference`'s bounding box unless `options` fix the sizes). Throws `Error` naming
/// `where` for an invalid contact.
std::vector<Viewer_part> contact_viewer_parts(std::span<const Contact_3> contacts, const Triangle_mesh& reference,
                                              const Marker_options& options, const Colour& colour,
                                              const std::string& where);

}  // namespace poinsot
