#pragma once
/// \file grasp_svg.h
/// The picture of a planar grasp and of its geometric force-closure verdict (SPEC 2): why a
/// grasp is or is not FC, at a glance.
///
/// Drawn, in world coordinates (y up): the object outline (if any); each contact with its
/// index (0-based, as `contacts[i]` in the JSON) and its friction cone (the cone edges drawn
/// as a wedge from the contact into the object, the direction the finger pushes) or, for a
/// frictionless contact, its normal; the lines of action of the cone edges, faint; the
/// reference point `o`; the deciding forces through `o` (Step II, `Geometric_result::forces`)
/// and, for an FC grasp, those at the vertices of Q_G's polygon (`Geometric_result::polygon`,
/// computed with `Geometric_options::keep_polygon`) as arrows from `o`, with the convex polygon
/// of their tips, filled (for FC: Q_G's polygon), and the circle of radius 2 (the largest
/// possible polygon, the normaliser of `Q_G`) dashed. FC is exactly "o strictly inside that
/// polygon". The picture's size is bounded by the grasp's, whatever its number of pairs of
/// cone edges. For a non-FC grasp the certificate's unresisted push is drawn as a
/// red arrow on its line of action (or a red circular arrow for a pure torque). A caption
/// states the verdict, `Q_G` and the certificate sentence.

#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/grasp.h>
#include <poinsot/geometry/polygon.h>

#include <string>

namespace poinsot {

struct Grasp_svg_options {
  double width = 640.0;               ///< picture width in pixels
  std::string title;                  ///< first caption line (e.g. the problem's name); may be empty
  bool show_lines_of_action = true;   ///< draw every cone edge's line of action, faint
  double force_scale = 0.0;           ///< world length of a unit force at `o`; 0 = 1/8 of the picture's extent
};

/// returns the SVG document of the grasp and its geometric result. `object` may be null (a
/// bare contact set). Drawing uses floating point; the verdict shown is `result.verdict`,
/// which is exact. \pre `result` was computed for `grasp`.
std::string grasp_svg(const Grasp_2& grasp, const Polygon_2* object, const Geometric_result& result,
                      const Grasp_svg_options& options = {});

}  // namespace poinsot
