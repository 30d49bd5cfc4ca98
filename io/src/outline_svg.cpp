#include <poinsot/geometry/error.h>
#include <poinsot/io/outline.h>

#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

namespace poinsot {
namespace {

constexpr int bezier_segments = 64;
constexpr double two_pi = 2.0 * std::numbers::pi;

struct Shape {
  const tinyxml2::XMLElement* element = nullptr;
  std::string name;
  int line = 0;
};

std::string where(const Shape& shape) { return "<" + shape.name + "> at line " + std::to_string(shape.line); }

bool skipped_container(std::string_view name) {
  return name == "defs" || name == "clipPath" || name == "mask" || name == "symbol" || name == "marker" ||
         name == "pattern" || name == "metadata" || name == "title" || name == "desc" || name == "style";
}

bool is_shape(std::string_view name) {
  return name == "path" || name == "polygon" || name == "polyline" || name == "rect" || name == "circle" ||
         name == "ellipse" || name == "line";
}

void collect(const tinyxml2::XMLElement* element, std::vector<Shape>& shapes, const std::string& source) {
  for (const tinyxml2::XMLElement* child = element->FirstChildElement(); child; child = child->NextSiblingElement()) {
    std::string name = child->Name();
    if (const auto colon = name.find(':'); colon != std::string::npos) name = name.substr(colon + 1);
    if (skipped_container(name)) continue;
    if (child->Attribute("transform"))
      throw Error(source + ": <" + name + "> at line " + std::to_string(child->GetLineNum()) +
                  ": the transform attribute is not supported (apply it to the coordinates first)");
    if (is_shape(name)) shapes.push_back({child, name, child->GetLineNum()});
    else collect(child, shapes, source);
  }
}

/// Reads numbers (and single-digit arc flags) from an SVG attribute.
class Number_reader {
 public:
  explicit Number_reader(std::string_view text) : m_text(text) {}

  void skip_separators() {
    while (m_at < m_text.size() && (std::isspace(static_cast<unsigned char>(m_text[m_at])) || m_text[m_at] == ','))
      ++m_at;
  }
  bool at_end() {
    skip_separators();
    return m_at >= m_text.size();
  }
  bool next_is_number() {
    skip_separators();
    if (m_at >= m_text.size()) return false;
    const char c = m_text[m_at];
    return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
  }
  std::optional<char> command() {
    skip_separators();
    if (m_at < m_text.size() && std::isalpha(static_cast<unsigned char>(m_text[m_at])) && m_text[m_at] != 'e' &&
        m_text[m_at] != 'E')
      return m_text[m_at++];
    return std::nullopt;
  }
  /// reads one number; throws a description of the problem.
  double number(const std::string& context) {
    skip_separators();
    const std::size_t start = m_at;
    if (m_at < m_text.size() && (m_text[m_at] == '-' || m_text[m_at] == '+')) ++m_at;
    bool digits = false, dot = false;
    while (m_at < m_text.size()) {
      const char c = m_text[m_at];
      if (std::isdigit(static_cast<unsigned char>(c))) digits = true, ++m_at;
      else if (c == '.' && !dot) dot = true, ++m_at;
      else break;
    }
    if (digits && m_at < m_text.size() && (m_text[m_at] == 'e' || m_text[m_at] == 'E')) {
      std::size_t exponent = m_at + 1;
      if (exponent < m_text.size() && (m_text[exponent] == '-' || m_text[exponent] == '+')) ++exponent;
      if (exponent < m_text.size() && std::isdigit(static_cast<unsigned char>(m_text[exponent]))) {
        m_at = exponent;
        while (m_at < m_text.size() && std::isdigit(static_cast<unsigned char>(m_text[m_at]))) ++m_at;
      }
    }
    if (!digits) throw Error(context + ": expected a number at character " + std::to_string(start));
    const std::string token(m_text.substr(start, m_at - start));
    const double value = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(value)) throw Error(context + ": number '" + token + "' is not finite");
    return value;
  }
  /// reads an arc flag: a single 0 or 1 (flags may be written without separators).
  bool flag(const std::string& context) {
    skip_separators();
    if (m_at < m_text.size() && (m_text[m_at] == '0' || m_text[m_at] == '1')) return m_text[m_at++] == '1';
    throw Error(context + ": expected an arc flag 0 or 1 at character " + std::to_string(m_at));
  }
  std::size_t position() const { return m_at; }

 private:
  std::string_view m_text;
  std::size_t m_at = 0;
};

double attribute(const Shape& shape, const char* name, const std::string& source, std::optional<double> fallback = {}) {
  const char* text = shape.element->Attribute(name);
  if (!text) {
    if (fallback) return *fallback;
    throw Error(source + ": " + where(shape) + ": missing attribute " + name);
  }
  Number_reader reader(text);
  const double value = reader.number(source + ": " + where(shape) + ": attribute " + name);
  if (!reader.at_end()) throw Error(source + ": " + where(shape) + ": attribute " + name + " is not a plain number");
  return value;
}

/// Builds the pieces of one subpath.
class Path_builder {
 public:
  Path_builder(std::string context, Outline& outline) : m_context(std::move(context)), m_outline(outline) {}

  void line_to(const Vector2& p) {
    if (p != m_current) m_outline.pieces.push_back(Curve_piece::segment(m_current, p));
    m_current = p;
  }
  void cubic(const Vector2& c1, const Vector2& c2, const Vector2& p) {
    const Vector2 p0 = m_current;
    for (int k = 1; k <= bezier_segments; ++k) {
      const double t = static_cast<double>(k) / bezier_segments, u = 1.0 - t;
      line_to(u * u * u * p0 + 3.0 * u * u * t * c1 + 3.0 * u * t * t * c2 + t * t * t * p);
    }
    m_outline.flattened = true;
  }
  void quadratic(const Vector2& c, const Vector2& p) {
    const Vector2 p0 = m_current;
    for (int k = 1; k <= bezier_segments; ++k) {
      const double t = static_cast<double>(k) / bezier_segments, u = 1.0 - t;
      line_to(u * u * p0 + 2.0 * u * t * c + t * t * p);
    }
    m_outline.flattened = true;
  }
  /// the SVG elliptical arc from the current point (endpoint parameterisation, SVG 1.1
  /// appendix F.6.5): circular arcs stay exact, elliptical ones are flattened.
  void arc(double rx, double ry, double rotation_degrees, bool large, bool sweep, const Vector2& p) {
    const Vector2 p0 = m_current;
    if (p0 == p) return;
    rx = std::abs(rx), ry = std::abs(ry);
    if (rx == 0.0 || ry == 0.0) return line_to(p);
    const double phi = rotation_degrees * std::numbers::pi / 180.0;
    const double cp = std::cos(phi), sp = std::sin(phi);
    const Vector2 half = 0.5 * (p0 - p);
    const Vector2 q(cp * half.x() + sp * half.y(), -sp * half.x() + cp * half.y());
    const double lambda = q.x() * q.x() / (rx * rx) + q.y() * q.y() / (ry * ry);
    if (lambda > 1.0) rx *= std::sqrt(lambda), ry *= std::sqrt(lambda);
    const double numerator = rx * rx * ry * ry - rx * rx * q.y() * q.y() - ry * ry * q.x() * q.x();
    const double denominator = rx * rx * q.y() * q.y() + ry * ry * q.x() * q.x();
    double factor = std::sqrt(std::max(0.0, numerator / denominator));
    if (large == sweep) factor = -factor;
    const Vector2 cq(factor * rx * q.y() / ry, -factor * ry * q.x() / rx);
    const Vector2 mid = 0.5 * (p0 + p);
    const Vector2 centre(cp * cq.x() - sp * cq.y() + mid.x(), sp * cq.x() + cp * cq.y() + mid.y());
    auto angle = [](const Vector2& u, const Vector2& v) { return std::atan2(cross(u, v), u.dot(v)); };
    const Vector2 u((q.x() - cq.x()) / rx, (q.y() - cq.y()) / ry);
    const Vector2 v((-q.x() - cq.x()) / rx, (-q.y() - cq.y()) / ry);
    const double start = angle(Vector2::UnitX(), u);
    double delta = angle(u, v);
    if (!sweep && delta > 0.0) delta -= two_pi;
    if (sweep && delta < 0.0) delta += two_pi;
    if (rx == ry) {
      // A circular arc: exact. Its polar start angle in the unrotated frame is start + phi.
      m_outline.pieces.push_back(Curve_piece::arc(centre, rx, start + phi, delta));
      m_current = p;
      return;
    }
    const int chords = std::max(2, static_cast<int>(std::ceil(std::abs(delta) / (2.0 * std::numbers::pi / 180.0))));
    for (int k = 1; k <= chords; ++k) {
      const double t = start + delta * k / chords;
      const Vector2 local(rx * std::cos(t), ry * std::sin(t));
      line_to(k == chords ? p : Vector2(centre + Vector2(cp * local.x() - sp * local.y(), sp * local.x() + cp * local.y())));
    }
    m_outline.flattened = true;
  }
  const Vector2& current() const { return m_current; }
  void move_to(const Vector2& p) { m_current = p; }

 private:
  std::string m_context;
  Outline& m_outline;
  Vector2 m_current = Vector2::Zero();
};

void parse_path(const Shape& shape, const std::string& source, Outline& outline) {
  const std::string context = source + ": " + where(shape);
  const char* data = shape.element->Attribute("d");
  if (!data) throw Error(context + ": missing attribute d");
  Number_reader reader(data);
  Path_builder path(context, outline);
  Vector2 start = Vector2::Zero(), last_control = Vector2::Zero();
  char previous = 0, command = 0;
  bool started = false, closed = false;
  auto point = [&](bool relative) {
    const double x = reader.number(context), y = reader.number(context);
    return relative ? Vector2(path.current() + Vector2(x, y)) : Vector2(x, y);
  };
  while (!reader.at_end()) {
    if (const auto c = reader.command()) {
      command = *c;
    } else if (command == 0) {
      throw Error(context + ": path data must start with a command, at character " + std::to_string(reader.position()));
    } else if (command == 'M') {
      command = 'L';  // implicit line-to after a move-to's first pair
    } else if (command == 'm') {
      command = 'l';
    } else if (command == 'Z' || command == 'z') {
      throw Error(context + ": unexpected number after Z at character " + std::to_string(reader.position()));
    }
    const bool relative = std::islower(static_cast<unsigned char>(command)) != 0;
    const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
    if (closed && upper != 'Z')
      throw Error(context + ": more than one subpath (holes and separate parts are not supported): a command follows Z");
    if (!started && upper != 'M') throw Error(context + ": path data must start with M");
    switch (upper) {
      case 'M':
        if (started) throw Error(context + ": more than one subpath (holes and separate parts are not supported)");
        path.move_to(point(relative && started));
        start = path.current();
        started = true;
        break;
      case 'L': path.line_to(point(relative)); break;
      case 'H': {
        const double x = reader.number(context);
        path.line_to(Vector2(relative ? path.current().x() + x : x, path.current().y()));
        break;
      }
      case 'V': {
        const double y = reader.number(context);
        path.line_to(Vector2(path.current().x(), relative ? path.current().y() + y : y));
        break;
      }
      case 'C': {
        const Vector2 c1 = point(relative), c2 = point(relative), p = point(relative);
        path.cubic(c1, c2, p);
        last_control = c2;
        break;
      }
      case 'S': {
        const char prev = static_cast<char>(std::toupper(static_cast<unsigned char>(previous)));
        const Vector2 c1 = (prev == 'C' || prev == 'S') ? Vector2(2.0 * path.current() - last_control) : path.current();
        const Vector2 c2 = point(relative), p = point(relative);
        path.cubic(c1, c2, p);
        last_control = c2;
        break;
      }
      case 'Q': {
        const Vector2 c = point(relative), p = point(relative);
        path.quadratic(c, p);
        last_control = c;
        break;
      }
      case 'T': {
        const char prev = static_cast<char>(std::toupper(static_cast<unsigned char>(previous)));
        const Vector2 c = (prev == 'Q' || prev == 'T') ? Vector2(2.0 * path.current() - last_control) : path.current();
        const Vector2 p = point(relative);
        path.quadratic(c, p);
        last_control = c;
        break;
      }
      case 'A': {
        const double rx = reader.number(context), ry = reader.number(context), rotation = reader.number(context);
        const bool large = reader.flag(context), sweep = reader.flag(context);
        path.arc(rx, ry, rotation, large, sweep, point(relative));
        break;
      }
      case 'Z':
        path.line_to(start);
        closed = true;
        break;
      default:
        throw Error(context + ": unsupported path command '" + std::string(1, command) + "'");
    }
    previous = command;
  }
  if (!started) throw Error(context + ": empty path");
  if (!closed) {
    if ((path.current() - start).norm() > 1e-9 * std::max(1.0, start.norm()))
      throw Error(context + ": open outline: the path does not end with Z and its last point differs from its first");
    if (!outline.pieces.empty()) outline.pieces.back().end = start;
  }
}

std::vector<Vector2> parse_points(const Shape& shape, const std::string& source) {
  const std::string context = source + ": " + where(shape);
  const char* text = shape.element->Attribute("points");
  if (!text) throw Error(context + ": missing attribute points");
  Number_reader reader(text);
  std::vector<Vector2> points;
  while (!reader.at_end()) {
    const double x = reader.number(context);
    if (reader.at_end()) throw Error(context + ": odd number of coordinates in points");
    points.emplace_back(x, reader.number(context));
  }
  return points;
}

void add_polygon(std::vector<Vector2> points, Outline& outline, const std::string& context) {
  if (points.size() >= 2 && points.front() == points.back()) points.pop_back();
  std::vector<Vector2> distinct;
  for (const Vector2& p : points)
    if (distinct.empty() || distinct.back() != p) distinct.push_back(p);
  if (distinct.size() < 3) throw Error(context + ": needs at least 3 distinct points, has " + std::to_string(distinct.size()));
  for (std::size_t i = 0; i < distinct.size(); ++i)
    outline.pieces.push_back(Curve_piece::segment(distinct[i], distinct[(i + 1) % distinct.size()]));
}

}  // namespace

Outline parse_outline_svg(std::string_view text, const std::string& source) {
  tinyxml2::XMLDocument document;
  if (document.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw Error(source + ": malformed XML at line " + std::to_string(document.ErrorLineNum()) + ": " +
                document.ErrorStr());
  const tinyxml2::XMLElement* root = document.RootElement();
  if (!root || std::string_view(root->Name()).find("svg") == std::string_view::npos)
    throw Error(source + ": not an SVG document (the root element is not <svg>)");
  if (root->Attribute("transform")) throw Error(source + ": <svg>: the transform attribute is not supported");
  std::vector<Shape> shapes;
  collect(root, shapes, source);
  if (shapes.empty()) throw Error(source + ": no shape: expected one <path>, <polygon>, <polyline>, <rect>, <circle> or <ellipse>");
  if (shapes.size() > 1)
    throw Error(source + ": " + std::to_string(shapes.size()) + " shapes (" + where(shapes[0]) + ", " + where(shapes[1]) +
                (shapes.size() > 2 ? ", ..." : "") + "); expected a single closed outline");
  const Shape& shape = shapes.front();
  const std::string context = source + ": " + where(shape);
  Outline outline;
  outline.source = source;
  if (shape.name == "path") {
    parse_path(shape, source, outline);
  } else if (shape.name == "polygon") {
    add_polygon(parse_points(shape, source), outline, context);
  } else if (shape.name == "polyline") {
    std::vector<Vector2> points = parse_points(shape, source);
    if (points.size() < 2 || points.front() != points.back())
      throw Error(context + ": open outline: a polyline must end at its first point (or use <polygon>)");
    add_polygon(std::move(points), outline, context);
  } else if (shape.name == "rect") {
    const double x = attribute(shape, "x", source, 0.0), y = attribute(shape, "y", source, 0.0);
    const double w = attribute(shape, "width", source), h = attribute(shape, "height", source);
    if (!(w > 0.0 && h > 0.0)) throw Error(context + ": width and height must be positive");
    if (shape.element->Attribute("rx") || shape.element->Attribute("ry"))
      throw Error(context + ": rounded rectangles (rx, ry) are not supported; use a <path>");
    add_polygon({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}, outline, context);
  } else if (shape.name == "circle") {
    const double r = attribute(shape, "r", source);
    if (!(r > 0.0)) throw Error(context + ": radius must be positive");
    const Vector2 centre(attribute(shape, "cx", source, 0.0), attribute(shape, "cy", source, 0.0));
    outline.pieces.push_back(Curve_piece::arc(centre, r, 0.0, two_pi));
  } else if (shape.name == "ellipse") {
    const double rx = attribute(shape, "rx", source), ry = attribute(shape, "ry", source);
    if (!(rx > 0.0 && ry > 0.0)) throw Error(context + ": radii must be positive");
    const Vector2 centre(attribute(shape, "cx", source, 0.0), attribute(shape, "cy", source, 0.0));
    std::vector<Vector2> points;
    for (int k = 0; k < 360; ++k)
      points.push_back(centre + Vector2(rx * std::cos(two_pi * k / 360), ry * std::sin(two_pi * k / 360)));
    add_polygon(std::move(points), outline, context);
    outline.flattened = true;
  } else {
    throw Error(context + ": a <line> is not a closed outline");
  }
  if (outline.pieces.empty()) throw Error(context + ": the outline has no extent");
  return outline;
}

}  // namespace poinsot
