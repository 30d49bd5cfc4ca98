#include "outline_chain.h"

#include <poinsot/geometry/error.h>
#include <poinsot/io/outline.h>

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <string_view>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

namespace poinsot {
namespace {

constexpr double degree = std::numbers::pi / 180.0;

/// Collects the outline entities; the first problem is kept and reported after parsing
/// (exceptions are not thrown through dxflib).
class Outline_collector final : public DL_CreationAdapter {
 public:
  std::vector<detail::Piece_group> groups;
  std::optional<std::string> problem;

  void addBlock(const DL_BlockData&) override { m_in_block = true; }
  void endBlock() override { m_in_block = false; }

  void addLine(const DL_LineData& d) override {
    if (!begin_entity("LINE")) return;
    const Vector2 a(d.x1, d.y1), b(d.x2, d.y2);
    if (a == b) return fail("zero-length LINE");
    groups.push_back({{{Curve_piece::segment(a, b), m_label}}, false});
  }
  void addArc(const DL_ArcData& d) override {
    if (!begin_entity("ARC")) return;
    if (!(d.radius > 0.0)) return fail("ARC with a non-positive radius");
    double sweep = std::fmod(d.angle2 - d.angle1, 360.0);
    if (sweep <= 0.0) sweep += 360.0;
    groups.push_back(
        {{{Curve_piece::arc(Vector2(d.cx, d.cy), d.radius, d.angle1 * degree, sweep * degree), m_label}}, false});
  }
  void addCircle(const DL_CircleData& d) override {
    if (!begin_entity("CIRCLE")) return;
    if (!(d.radius > 0.0)) return fail("CIRCLE with a non-positive radius");
    groups.push_back({{{Curve_piece::arc(Vector2(d.cx, d.cy), d.radius, 0.0, 2.0 * std::numbers::pi), m_label}}, true});
  }
  void addPolyline(const DL_PolylineData& d) override {
    if (!begin_entity("POLYLINE")) return;
    m_polyline_open = true;
    m_polyline_closed = (d.flags & 1) != 0;
    m_polyline_label = m_label;
    m_vertices.clear();
  }
  void addVertex(const DL_VertexData& d) override {
    if (m_in_block || !m_polyline_open || problem) return;
    if (!std::isfinite(d.x) || !std::isfinite(d.y)) return fail_label(m_polyline_label, "polyline vertex with a coordinate that is not finite");
    if (!std::isfinite(d.bulge)) return fail_label(m_polyline_label, "polyline bulge that is not finite");
    m_vertices.push_back({Vector2(d.x, d.y), d.bulge});
  }
  void endSequence() override { finish_polyline(); }
  void endEntity() override {}

  // Entities that are not part of an outline.
  void addPoint(const DL_PointData&) override { unsupported("POINT"); }
  void addXLine(const DL_XLineData&) override { unsupported("XLINE"); }
  void addRay(const DL_RayData&) override { unsupported("RAY"); }
  void addEllipse(const DL_EllipseData&) override { unsupported("ELLIPSE"); }
  void addSpline(const DL_SplineData&) override { unsupported("SPLINE"); }
  void addInsert(const DL_InsertData&) override { unsupported("INSERT"); }
  void addTrace(const DL_TraceData&) override { unsupported("TRACE"); }
  void add3dFace(const DL_3dFaceData&) override { unsupported("3DFACE"); }
  void addSolid(const DL_SolidData&) override { unsupported("SOLID"); }
  void addMText(const DL_MTextData&) override { unsupported("MTEXT"); }
  void addText(const DL_TextData&) override { unsupported("TEXT"); }
  void addArcAlignedText(const DL_ArcAlignedTextData&) override { unsupported("ARCALIGNEDTEXT"); }
  void addAttribute(const DL_AttributeData&) override { unsupported("ATTRIB"); }
  void addDimAlign(const DL_DimensionData&, const DL_DimAlignedData&) override { unsupported("DIMENSION"); }
  void addDimLinear(const DL_DimensionData&, const DL_DimLinearData&) override { unsupported("DIMENSION"); }
  void addDimRadial(const DL_DimensionData&, const DL_DimRadialData&) override { unsupported("DIMENSION"); }
  void addDimDiametric(const DL_DimensionData&, const DL_DimDiametricData&) override { unsupported("DIMENSION"); }
  void addDimAngular(const DL_DimensionData&, const DL_DimAngular2LData&) override { unsupported("DIMENSION"); }
  void addDimAngular3P(const DL_DimensionData&, const DL_DimAngular3PData&) override { unsupported("DIMENSION"); }
  void addDimOrdinate(const DL_DimensionData&, const DL_DimOrdinateData&) override { unsupported("DIMENSION"); }
  void addLeader(const DL_LeaderData&) override { unsupported("LEADER"); }
  void addHatch(const DL_HatchData&) override { unsupported("HATCH"); }
  void addImage(const DL_ImageData&) override { unsupported("IMAGE"); }

  void finish() { finish_polyline(); }

 private:
  struct Vertex {
    Vector2 point;
    double bulge;
  };

  /// starts an entity of `type`; returns false when it is to be skipped (in a block, or a
  /// problem is already recorded).
  bool begin_entity(const std::string& type) {
    if (m_in_block || problem) return false;
    finish_polyline();
    std::ostringstream label;
    label << type << " (";
    const int handle = getAttributes().getHandle();
    if (handle >= 0) label << "handle " << std::hex << std::uppercase << handle << std::dec << ", ";
    label << "entity " << m_entity_index++ << ")";
    m_label = label.str();
    const double* direction = getExtrusion()->getDirection();
    if (direction && (direction[0] != 0.0 || direction[1] != 0.0 || direction[2] <= 0.0)) {
      fail("extrusion direction other than +z is not supported");
      return false;
    }
    return true;
  }
  void fail(const std::string& what) {
    if (!problem) problem = m_label + ": " + what;
  }
  void unsupported(const std::string& type) {
    if (!begin_entity(type)) return;
    fail("unsupported DXF entity (only LINE, ARC, CIRCLE, LWPOLYLINE and POLYLINE make an outline)");
  }

  void finish_polyline() {
    if (!m_polyline_open) return;
    m_polyline_open = false;
    if (problem) return;
    std::vector<Vertex> vertices = m_vertices;
    if (vertices.size() >= 2 && vertices.front().point == vertices.back().point && m_polyline_closed) vertices.pop_back();
    if (vertices.size() < 2) return fail_label(m_polyline_label, "polyline with fewer than 2 vertices");
    detail::Piece_group group;
    group.closed = m_polyline_closed;
    const std::size_t spans = m_polyline_closed ? vertices.size() : vertices.size() - 1;
    for (std::size_t i = 0; i < spans; ++i) {
      const Vertex& a = vertices[i];
      const Vector2 b = vertices[(i + 1) % vertices.size()].point;
      if (a.point == b) continue;  // repeated vertex
      if (a.bulge == 0.0) {
        group.pieces.push_back({Curve_piece::segment(a.point, b), m_polyline_label});
        continue;
      }
      // Bulge b = tan(theta / 4), theta the signed included angle (> 0 counter-clockwise).
      const double theta = 4.0 * std::atan(a.bulge);
      const Vector2 chord = b - a.point;
      const double length = chord.norm();
      const double offset = length / (2.0 * std::tan(0.5 * theta));
      const Vector2 centre = 0.5 * (a.point + b) + offset * perp(chord) / length;
      const Vector2 radial = a.point - centre;
      group.pieces.push_back(
          {Curve_piece::arc(centre, radial.norm(), std::atan2(radial.y(), radial.x()), theta), m_polyline_label});
    }
    groups.push_back(std::move(group));
  }
  void fail_label(const std::string& label, const std::string& what) {
    if (!problem) problem = label + ": " + what;
  }

  bool m_in_block = false;
  int m_entity_index = 0;
  std::string m_label;
  bool m_polyline_open = false, m_polyline_closed = false;
  std::string m_polyline_label;
  std::vector<Vertex> m_vertices;
};

/// Reads the lines of a DXF text as dxflib 3 does (`DL_Dxf::getStrippedLine`), so that the
/// checks below pair group codes and values exactly as dxflib will: `fgets` of at most 1023
/// bytes (a longer line comes in pieces), the text up to a NUL byte, trailing CR, LF (and for
/// a group code, spaces and tabs) removed; a piece that starts with a NUL byte leaves the
/// previous line's text in place.
class Dxflib_lines {
 public:
  explicit Dxflib_lines(std::string_view text) : m_text(text) {}

  /// reads the next line into `out` (see above); false at the end of the text.
  bool next(std::string& out, bool group_code) {
    if (m_position >= m_text.size()) return false;
    constexpr std::size_t fgets_limit = 1023;  // DL_DXF_MAXLINE - 1
    const std::size_t limit = std::min(m_text.size() - m_position, fgets_limit);
    std::size_t length = m_text.substr(m_position, limit).find('\n');
    length = length == std::string_view::npos ? limit : length + 1;
    std::string_view piece = m_text.substr(m_position, length);
    m_position += length;
    ++m_line;
    if (piece.front() == '\0') return true;
    piece = piece.substr(0, piece.find('\0'));
    auto strip = [&](char c) { return c == '\n' || c == '\r' || (group_code && (c == ' ' || c == '\t')); };
    while (!piece.empty() && strip(piece.back())) piece.remove_suffix(1);
    if (group_code) piece.remove_prefix(std::min(piece.find_first_not_of(" \t"), piece.size()));
    out.assign(piece);
    return true;
  }
  /// returns the 1-based number of the line last read (pieces of a long line counted apart).
  [[nodiscard]] std::size_t line() const { return m_line; }
  /// returns the bytes after the line last read.
  [[nodiscard]] std::size_t bytes_left() const { return m_text.size() - std::min(m_position, m_text.size()); }

 private:
  std::string_view m_text;
  std::size_t m_position = 0, m_line = 0;
};

/// returns `text` read as dxflib reads an integer (`strtol`, then cut to `int`: leading
/// blanks, a sign, digits, anything after them ignored, 0 when there is no digit).
int dxflib_int(const std::string& text) {
  char* end = nullptr;
  return static_cast<int>(std::strtol(text.c_str(), &end, 10));
}

/// A count dxflib allocates for as soon as it reads it (`new double[k * count]` in
/// `DL_Dxf::handleLWPolylineData`, `handleSplineData`, `handleLeaderData`), and the fewest
/// bytes each counted item takes in a file ("10\nX\n20\nY\n" for a vertex, "40\nK\n" for
/// a knot).
struct Declared_count {
  std::string_view entity;
  int group;
  std::string_view items;
  std::size_t bytes_per_item;
};
constexpr Declared_count declared_counts[] = {
    {"LWPOLYLINE", 90, "vertices", 8}, {"SPLINE", 72, "knots", 4},    {"SPLINE", 73, "control points", 8},
    {"SPLINE", 74, "fit points", 8},   {"LEADER", 76, "vertices", 8},
};

/// checks, before dxflib sees the file, every count it would allocate for (`Declared_count`)
/// against the bytes left in the file: a 130-byte file declaring 1e9 LWPOLYLINE vertices
/// would make it allocate 32 GB. Also refuses a real-valued group whose value is not a
/// finite number. Lines are paired as dxflib pairs them (`Dxflib_lines`).
void check_declared_counts(const std::string& path, const std::string& text) {
  auto trimmed = [](std::string_view v) {
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.remove_suffix(1);
    return v;
  };
  Dxflib_lines lines(text);
  std::string code, value, entity;
  while (lines.next(code, true) && lines.next(value, false)) {
    const int group = dxflib_int(code);
    // group 0 starts an entity, 9 a header variable; both end the entity before (a superset of
    // dxflib's exact comparison: blanks around the name are ignored here)
    if (group == 0 || group == 9) entity = trimmed(value);
    const bool real = (group >= 10 && group <= 59) || (group >= 110 && group <= 149) || (group >= 210 && group <= 239) ||
                      (group >= 1010 && group <= 1059);
    if (real) {
      std::string_view number = trimmed(value);
      if (!number.empty() && number.front() == '+') number.remove_prefix(1);
      double parsed = 0.0;
      const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), parsed);
      if (error != std::errc{} || end != number.data() + number.size() || !std::isfinite(parsed))
        throw Error(path + ": line " + std::to_string(lines.line()) + ": group " + std::to_string(group) + " value '" +
                    std::string(trimmed(value).substr(0, 40)) + "' is not a finite number");
      continue;
    }
    for (const Declared_count& declared : declared_counts) {
      if (group != declared.group || entity != declared.entity) continue;
      const long long count = dxflib_int(value);
      const auto room = static_cast<long long>(lines.bytes_left() / declared.bytes_per_item + 1);
      if (count > room)
        throw Error(path + ": line " + std::to_string(lines.line()) + ": " + entity + " declares " +
                    std::to_string(count) + " " + std::string(declared.items) +
                    ", more than the rest of the file can hold");
    }
  }
}

}  // namespace

Outline read_outline_dxf(const std::string& path) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open the file");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw Error(path + ": cannot read the file");
  }
  check_declared_counts(path, text);
  Outline_collector collector;
  DL_Dxf dxf;
  if (!dxf.in(path, &collector)) throw Error(path + ": cannot read the file as DXF");
  collector.finish();
  if (collector.problem) throw Error(path + ": " + *collector.problem);
  return detail::chain_outline(std::move(collector.groups), path);
}

}  // namespace poinsot
