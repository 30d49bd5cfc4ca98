#pragma once
/// \file outline.h
/// Planar part outlines from the files fixture designers have: a JSON polygon, a DXF
/// drawing, or an SVG shape. The outline is one closed boundary (holes are rejected), read
/// in file order: `s = 0` of the resulting boundary is the outline's first point, so two
/// files listing the same vertices in the same order give the same parameterisation.
///
/// Formats (chosen by the file extension, case-insensitive):
/// * `.json`: `{"polygon": [[x, y], ...]}`, or a problem file's `{"object": {"polygon": ...}}`
///   (other fields of a problem file are ignored here).
/// * `.dxf` (read with dxflib): LINE, ARC, CIRCLE, LWPOLYLINE and POLYLINE entities (bulges
///   become arcs) of the model space, chained end to end into one closed outline (end points
///   within 1e-6 of the drawing's size); z coordinates are ignored. Any other entity, an open
///   chain, a branching chain or a second outline is an `Error` naming the entity (type,
///   handle, 0-based entity index).
/// * `.svg` (parsed with tinyxml2): exactly one shape among `<path>`, `<polygon>`,
///   `<polyline>`, `<rect>`, `<circle>` and `<ellipse>` outside `<defs>`. A path is one closed
///   subpath of M/L/H/V/C/S/Q/T/A/Z commands, absolute and relative; circular arcs stay
///   exact, Bezier curves are flattened into 64 segments, elliptical arcs into chords of at
///   most 2 degrees. Coordinates are read as they are (SVG's y axis points down, so the part
///   as displayed by a browser is the mirror image of the part read); a `transform`
///   attribute is rejected rather than misread.
///
/// Every error is a `poinsot::Error` whose message starts with the file name.

#include <poinsot/geometry/curve_boundary.h>
#include <poinsot/geometry/planar_boundary.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace poinsot {

/// A closed outline: pieces chained end to end, the last ending at the first's start.
struct Outline {
  std::vector<Curve_piece> pieces;
  /// true when some pieces are chords of a flattened curve (their joints are smooth, not
  /// polygon vertices).
  bool flattened = false;
  std::string source;  ///< the file it came from (for messages)

  /// returns whether every piece is a straight segment of the original drawing (a polygon).
  bool polygonal() const;
  /// returns the start point of every piece (the polygon's vertices when polygonal).
  std::vector<Vector2> vertices() const;
};

/// reads an outline from `path` by extension (see the file comment). Throws `Error`.
Outline read_outline(const std::string& path);
/// parses a JSON outline held in `text`; `source` names it in messages. Throws `Error`.
Outline parse_outline_json(std::string_view text, const std::string& source);
/// parses an SVG outline held in `text`. Throws `Error`.
Outline parse_outline_svg(std::string_view text, const std::string& source);
/// reads a DXF outline from the file at `path`. Throws `Error`.
Outline read_outline_dxf(const std::string& path);

/// returns the boundary of an outline: a `Polygon_boundary` (every vertex a corner) when the
/// outline is polygonal, else a `Curve_boundary`. Throws `Error` prefixed by the source when
/// the outline is not a simple closed curve (e.g. "part.dxf: polygon is not simple: edge 1
/// meets edge 3").
std::unique_ptr<Planar_boundary> make_boundary(const Outline& outline, const Boundary_options& options = {});

/// reads the file and returns its boundary (`read_outline` then `make_boundary`).
std::unique_ptr<Planar_boundary> read_boundary(const std::string& path, const Boundary_options& options = {});

}  // namespace poinsot
