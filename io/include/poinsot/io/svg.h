#pragma once
/// \file svg.h
/// A small SVG canvas for pictures of grasps and fixtures. Callers draw in world coordinates
/// (y up, the object's own units); the canvas maps them onto a viewBox of a fixed pixel width
/// with a margin, flipping y so that the picture is not mirrored. Stroke widths, marker radii,
/// arrow heads and font sizes are in pixels, so that they look the same whatever the object's
/// scale. The document is built in memory; `str()` returns it and the caller writes it with
/// `write_file_atomically` (atomic_file.h).
///
/// Typical use:
///   Bounding_box_2 box;  box.extend(polygon.vertices());  box.extend(o, 2.0);
///   Svg_canvas svg(box);
///   svg.begin_group("object");  svg.polygon(polygon.vertices(), stroked("black", 1.5));  svg.end_group();
///   svg.arrow(a, b, stroked("red", 2.0));  svg.marker(p, 3.0, filled("blue"));
///   svg.text(p, "c1", text_style(12.0, "blue", "middle"));
///   write_file_atomically("grasp.svg", svg.str());

#include <poinsot/geometry/types.h>

#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace poinsot {

/// An axis-aligned box in world coordinates; empty until a point is added.
struct Bounding_box_2 {
  Vector2 min = Vector2::Constant(std::numeric_limits<double>::infinity());
  Vector2 max = Vector2::Constant(-std::numeric_limits<double>::infinity());

  /// returns true when no point has been added.
  bool empty() const { return !(min.x() <= max.x()); }
  /// grows the box to contain `point` (non-finite points are ignored).
  void extend(const Vector2& point);
  /// grows the box to contain the disc of `radius` (world units) around `point`.
  void extend(const Vector2& point, double radius);
  /// grows the box to contain every point.
  void extend(std::span<const Vector2> points);
};

/// How a shape is stroked and filled. Colours are any SVG colour ("#1f77b4", "red", "none").
struct Svg_style {
  std::string stroke = "black";
  std::string fill = "none";
  double stroke_width = 1.0;  ///< pixels
  double opacity = 1.0;       ///< applies to stroke and fill
  std::string dash;           ///< SVG stroke-dasharray in pixels, e.g. "4 3"; empty = solid
  std::string css_class;      ///< optional class attribute (for styling or tests)

  /// return a copy with one field changed (chainable; avoids designated initializers, which
  /// -Wextra flags when fields are left out).
  Svg_style with_fill(std::string colour) const { Svg_style s = *this; s.fill = std::move(colour); return s; }
  Svg_style with_opacity(double value) const { Svg_style s = *this; s.opacity = value; return s; }
  Svg_style with_dash(std::string pattern) const { Svg_style s = *this; s.dash = std::move(pattern); return s; }
};

/// returns a style stroking in `colour` with `width` pixels, no fill.
inline Svg_style stroked(std::string colour, double width = 1.0) {
  Svg_style style;
  style.stroke = std::move(colour);
  style.stroke_width = width;
  return style;
}

/// returns a style filling with `colour` (opacity `opacity`), stroked in the same colour.
inline Svg_style filled(std::string colour, double opacity = 1.0, double stroke_width = 1.0) {
  Svg_style style;
  style.stroke = colour;
  style.fill = std::move(colour);
  style.opacity = opacity;
  style.stroke_width = stroke_width;
  return style;
}

/// How text is drawn.
struct Svg_text_style {
  double font_size = 12.0;           ///< pixels
  std::string fill = "black";
  std::string anchor = "start";      ///< SVG text-anchor: "start", "middle" or "end"
  std::string font_family = "sans-serif";
  std::string css_class;
};

/// returns a text style of `font_size` pixels in `fill` anchored at "start", "middle" or "end".
inline Svg_text_style text_style(double font_size, std::string fill = "black", std::string anchor = "start") {
  Svg_text_style style;
  style.font_size = font_size;
  style.fill = std::move(fill);
  style.anchor = std::move(anchor);
  return style;
}

/// An SVG document in construction, with world-to-canvas mapping (see the file comment).
class Svg_canvas {
 public:
  /// creates a canvas showing `world` (y up) fitted into `width` pixels with `margin` pixels on
  /// every side; the height follows from the box's aspect ratio (at least 2 margins + 1 px).
  /// An empty or degenerate box is widened to a unit square around its centre.
  /// \pre width > 2 margin; throws `Error` otherwise.
  explicit Svg_canvas(Bounding_box_2 world, double width = 640.0, double margin = 40.0);

  /// returns the canvas width and height in pixels.
  double width() const { return m_width; }
  double height() const { return m_height; }
  /// returns the pixels per world unit.
  double scale() const { return m_scale; }
  /// returns the canvas position (pixels, y down) of a world point.
  Vector2 to_canvas(const Vector2& world) const;

  /// opens a `<g>` element with an optional class and title (a tooltip in viewers); groups
  /// nest and must be closed with `end_group`.
  void begin_group(std::string_view css_class = {}, std::string_view title = {});
  /// closes the innermost open group; throws `Error` if none is open.
  void end_group();

  /// draws the open polyline through `points` (world).
  void polyline(std::span<const Vector2> points, const Svg_style& style = {});
  /// draws the closed polygon through `points` (world).
  void polygon(std::span<const Vector2> points, const Svg_style& style = {});
  /// draws the segment from `a` to `b` (world).
  void line(const Vector2& a, const Vector2& b, const Svg_style& style = {});
  /// draws a circle of `radius` in world units.
  void circle(const Vector2& center, double radius, const Svg_style& style = {});
  /// draws a dot of `radius` pixels at a world point (a marker whose size ignores the scale).
  void marker(const Vector2& center, double radius_pixels, const Svg_style& style = {});
  /// draws an arrow from `tail` to `head` (world) with a filled triangular head of
  /// `head_length` pixels in the stroke colour. A zero-length arrow draws nothing.
  void arrow(const Vector2& tail, const Vector2& head, const Svg_style& style = {}, double head_length = 10.0);
  /// draws `text` (XML-escaped) with its anchor at a world point, shifted by `offset` pixels
  /// (x right, y down).
  void text(const Vector2& position, std::string_view text, const Svg_text_style& style = {},
            const Vector2& offset = Vector2::Zero());
  /// draws `text` at a canvas position in pixels (for captions independent of the world).
  void text_at_pixels(const Vector2& pixels, std::string_view text, const Svg_text_style& style = {});
  /// adds a `<title>` to the document (shown by viewers as its name).
  void set_title(std::string_view title);

  /// returns the complete document (closing any group left open).
  std::string str() const;

 private:
  void open_shape(std::string_view element, const Svg_style& style);
  void append_points(std::span<const Vector2> points);
  double m_width = 0.0, m_height = 0.0, m_margin = 0.0, m_scale = 1.0;
  Vector2 m_world_min = Vector2::Zero();
  Vector2 m_world_max = Vector2::Zero();
  std::string m_title;
  std::string m_body;
  int m_open_groups = 0;
};

/// returns `text` with the XML special characters escaped (&, <, >, ", ').
std::string xml_escape(std::string_view text);

}  // namespace poinsot
