#include <poinsot/geometry/error.h>
#include <poinsot/io/svg.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace poinsot {
namespace {

/// formats a pixel coordinate with two decimals and no trailing zeros.
std::string number(double value) {
  if (!std::isfinite(value)) value = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  std::string text(buffer);
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  if (text == "-0") text = "0";
  return text;
}

/// appends every piece to `out` (one append per piece: no temporaries).
template <class... Pieces>
void append(std::string& out, const Pieces&... pieces) {
  (out.append(std::string_view(pieces)), ...);
}

/// appends ` name="escaped value"`.
void append_attribute(std::string& out, std::string_view name, std::string_view value) {
  append(out, " ", name, "=\"", xml_escape(value), "\"");
}

/// appends ` name="number"`.
void append_number(std::string& out, std::string_view name, double value) {
  append(out, " ", name, "=\"", number(value), "\"");
}

}  // namespace

void Bounding_box_2::extend(const Vector2& point) {
  if (!point.allFinite()) return;
  min = min.cwiseMin(point);
  max = max.cwiseMax(point);
}

void Bounding_box_2::extend(const Vector2& point, double radius) {
  extend(point - Vector2::Constant(std::abs(radius)));
  extend(point + Vector2::Constant(std::abs(radius)));
}

void Bounding_box_2::extend(std::span<const Vector2> points) {
  for (const Vector2& point : points) extend(point);
}

std::string xml_escape(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': escaped += "&amp;"; break;
      case '<': escaped += "&lt;"; break;
      case '>': escaped += "&gt;"; break;
      case '"': escaped += "&quot;"; break;
      case '\'': escaped += "&apos;"; break;
      default: escaped += c;
    }
  }
  return escaped;
}

Svg_canvas::Svg_canvas(Bounding_box_2 world, double width, double margin)
    : m_width(width), m_margin(margin) {
  if (!(std::isfinite(width) && std::isfinite(margin) && margin >= 0.0 && width > 2.0 * margin))
    throw Error("svg canvas: width must exceed twice the margin");
  if (world.empty()) {
    world.min = Vector2(-0.5, -0.5);
    world.max = Vector2(0.5, 0.5);
  }
  Vector2 extent = world.max - world.min;
  const double largest = std::max(extent.x(), extent.y());
  if (!(largest > 0.0)) {
    const Vector2 center = 0.5 * (world.min + world.max);
    world.min = center - Vector2::Constant(0.5);
    world.max = center + Vector2::Constant(0.5);
  } else {
    // A flat box (all points on a line) gets a small extent so the picture is not a sliver.
    for (int axis = 0; axis < 2; ++axis) {
      if (extent[axis] < 0.05 * largest) {
        const double grow = 0.5 * (0.05 * largest - extent[axis]);
        world.min[axis] -= grow;
        world.max[axis] += grow;
      }
    }
  }
  extent = world.max - world.min;
  m_world_min = world.min;
  m_world_max = world.max;
  m_scale = (m_width - 2.0 * m_margin) / extent.x();
  m_height = std::max(2.0 * m_margin + 1.0, extent.y() * m_scale + 2.0 * m_margin);
}

Vector2 Svg_canvas::to_canvas(const Vector2& world) const {
  return {m_margin + (world.x() - m_world_min.x()) * m_scale, m_margin + (m_world_max.y() - world.y()) * m_scale};
}

void Svg_canvas::begin_group(std::string_view css_class, std::string_view title) {
  m_body += "<g";
  if (!css_class.empty()) append_attribute(m_body, "class", css_class);
  m_body += ">\n";
  if (!title.empty()) append(m_body, "<title>", xml_escape(title), "</title>\n");
  ++m_open_groups;
}

void Svg_canvas::end_group() {
  if (m_open_groups == 0) throw Error("svg canvas: end_group without an open group");
  m_body += "</g>\n";
  --m_open_groups;
}

void Svg_canvas::open_shape(std::string_view element, const Svg_style& style) {
  append(m_body, "<", element);
  if (!style.css_class.empty()) append_attribute(m_body, "class", style.css_class);
  append_attribute(m_body, "stroke", style.stroke);
  append_attribute(m_body, "fill", style.fill);
  append_number(m_body, "stroke-width", style.stroke_width);
  if (style.opacity < 1.0) append_number(m_body, "opacity", std::clamp(style.opacity, 0.0, 1.0));
  if (!style.dash.empty()) append_attribute(m_body, "stroke-dasharray", style.dash);
}

void Svg_canvas::append_points(std::span<const Vector2> points) {
  m_body += " points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vector2 p = to_canvas(points[i]);
    if (i > 0) m_body += ' ';
    append(m_body, number(p.x()), ",", number(p.y()));
  }
  m_body += "\"";
}

void Svg_canvas::polyline(std::span<const Vector2> points, const Svg_style& style) {
  if (points.empty()) return;
  open_shape("polyline", style);
  m_body += " stroke-linejoin=\"round\"";
  append_points(points);
  m_body += "/>\n";
}

void Svg_canvas::polygon(std::span<const Vector2> points, const Svg_style& style) {
  if (points.empty()) return;
  open_shape("polygon", style);
  m_body += " stroke-linejoin=\"round\"";
  append_points(points);
  m_body += "/>\n";
}

void Svg_canvas::line(const Vector2& a, const Vector2& b, const Svg_style& style) {
  const Vector2 p = to_canvas(a), q = to_canvas(b);
  open_shape("line", style);
  append_number(m_body, "x1", p.x());
  append_number(m_body, "y1", p.y());
  append_number(m_body, "x2", q.x());
  append_number(m_body, "y2", q.y());
  m_body += "/>\n";
}

void Svg_canvas::circle(const Vector2& center, double radius, const Svg_style& style) {
  marker(center, std::abs(radius) * m_scale, style);
}

void Svg_canvas::marker(const Vector2& center, double radius_pixels, const Svg_style& style) {
  const Vector2 p = to_canvas(center);
  open_shape("circle", style);
  append_number(m_body, "cx", p.x());
  append_number(m_body, "cy", p.y());
  append_number(m_body, "r", std::abs(radius_pixels));
  m_body += "/>\n";
}

void Svg_canvas::arrow(const Vector2& tail, const Vector2& head, const Svg_style& style, double head_length) {
  const Vector2 p = to_canvas(tail), q = to_canvas(head);
  const Vector2 along = q - p;
  const double length = along.norm();
  if (!(length > 0.0) || !std::isfinite(length)) return;
  const Vector2 unit = along / length;
  const Vector2 side(-unit.y(), unit.x());
  const double head_size = std::min(head_length, 0.6 * length);
  const Vector2 base = q - head_size * unit;
  m_body += "<g";
  if (!style.css_class.empty()) append_attribute(m_body, "class", style.css_class);
  if (style.opacity < 1.0) append_number(m_body, "opacity", std::clamp(style.opacity, 0.0, 1.0));
  m_body += "><line";
  append_attribute(m_body, "stroke", style.stroke);
  append_number(m_body, "stroke-width", style.stroke_width);
  if (!style.dash.empty()) append_attribute(m_body, "stroke-dasharray", style.dash);
  append_number(m_body, "x1", p.x());
  append_number(m_body, "y1", p.y());
  append_number(m_body, "x2", base.x());
  append_number(m_body, "y2", base.y());
  m_body += "/><polygon";
  append_attribute(m_body, "fill", style.stroke);
  m_body += " stroke=\"none\" points=\"";
  const Vector2 left = base + 0.4 * head_size * side, right = base - 0.4 * head_size * side;
  append(m_body, number(q.x()), ",", number(q.y()), " ", number(left.x()), ",", number(left.y()), " ",
         number(right.x()), ",", number(right.y()));
  m_body += "\"/></g>\n";
}

void Svg_canvas::text(const Vector2& position, std::string_view text, const Svg_text_style& style,
                      const Vector2& offset) {
  text_at_pixels(to_canvas(position) + offset, text, style);
}

void Svg_canvas::text_at_pixels(const Vector2& pixels, std::string_view text, const Svg_text_style& style) {
  m_body += "<text";
  if (!style.css_class.empty()) append_attribute(m_body, "class", style.css_class);
  append_number(m_body, "x", pixels.x());
  append_number(m_body, "y", pixels.y());
  append_number(m_body, "font-size", style.font_size);
  append_attribute(m_body, "font-family", style.font_family);
  append_attribute(m_body, "fill", style.fill);
  append_attribute(m_body, "text-anchor", style.anchor);
  append(m_body, ">", xml_escape(text), "</text>\n");
}

void Svg_canvas::set_title(std::string_view title) { m_title = std::string(title); }

std::string Svg_canvas::str() const {
  std::string document = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"";
  append_number(document, "width", m_width);
  append_number(document, "height", m_height);
  append(document, " viewBox=\"0 0 ", number(m_width), " ", number(m_height), "\">\n");
  if (!m_title.empty()) append(document, "<title>", xml_escape(m_title), "</title>\n");
  document += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  document += m_body;
  for (int i = 0; i < m_open_groups; ++i) document += "</g>\n";
  document += "</svg>\n";
  return document;
}

}  // namespace poinsot
