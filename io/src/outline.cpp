#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon_boundary.h>
#include <poinsot/io/outline.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace poinsot {

bool Outline::polygonal() const {
  return !flattened && std::all_of(pieces.begin(), pieces.end(),
                                   [](const Curve_piece& p) { return p.kind == Curve_piece::Kind::segment; });
}

std::vector<Vector2> Outline::vertices() const {
  std::vector<Vector2> points;
  points.reserve(pieces.size());
  for (const Curve_piece& piece : pieces) points.push_back(piece.first_point());
  return points;
}

namespace {

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot open the file");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw Error(path + ": cannot read the file");
  return text.str();
}

std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace

Outline parse_outline_json(std::string_view text, const std::string& source) {
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    throw Error(source + ": malformed JSON at byte " + std::to_string(error.byte) + ": " + error.what());
  }
  if (!document.is_object()) throw Error(source + ": expected a JSON object with a \"polygon\"");
  const nlohmann::json* polygon = nullptr;
  std::string where = "polygon";
  if (document.contains("polygon")) {
    polygon = &document["polygon"];
  } else if (document.contains("object") && document["object"].is_object() && document["object"].contains("polygon")) {
    polygon = &document["object"]["polygon"];
    where = "object.polygon";
  } else {
    throw Error(source + ": no \"polygon\" (nor \"object\": {\"polygon\": ...}) field");
  }
  if (!polygon->is_array()) throw Error(source + ": " + where + " must be an array of [x, y] points");
  std::vector<Vector2> vertices;
  for (std::size_t i = 0; i < polygon->size(); ++i) {
    const nlohmann::json& point = (*polygon)[i];
    if (!point.is_array() || point.size() != 2 || !point[0].is_number() || !point[1].is_number())
      throw Error(source + ": " + where + "[" + std::to_string(i) + "] must be [x, y] with two numbers");
    vertices.emplace_back(point[0].get<double>(), point[1].get<double>());
  }
  const bool closed = vertices.size() >= 2 && vertices.front() == vertices.back();
  if (closed) vertices.pop_back();
  if (vertices.size() < 3)
    throw Error(source + ": " + where + " needs at least 3 vertices, has " + std::to_string(vertices.size()) +
                (closed ? " (its last point repeats the first: it closes the outline and is not counted)" : ""));
  Outline outline;
  outline.source = source;
  for (std::size_t i = 0; i < vertices.size(); ++i)
    outline.pieces.push_back(Curve_piece::segment(vertices[i], vertices[(i + 1) % vertices.size()]));
  return outline;
}

Outline read_outline(const std::string& path) {
  const std::string extension = lower_extension(path);
  if (extension == ".json") return parse_outline_json(read_text(path), path);
  if (extension == ".svg") return parse_outline_svg(read_text(path), path);
  if (extension == ".dxf") return read_outline_dxf(path);
  throw Error(path + ": unknown outline format '" + extension + "' (expected .json, .dxf or .svg)");
}

std::unique_ptr<Planar_boundary> make_boundary(const Outline& outline, const Boundary_options& options) {
  std::unique_ptr<Planar_boundary> boundary;
  try {
    if (outline.polygonal()) boundary = std::make_unique<Polygon_boundary>(Polygon_2(outline.vertices()), options);
    else boundary = std::make_unique<Curve_boundary>(outline.pieces, options);
  } catch (const Error& error) {
    throw Error(outline.source + ": " + error.what());
  }
  // Coordinates near the double range (a 3e300-wide rectangle, found by fuzz_outline_svg)
  // overflow in the shoelace sums or the distances: refused here rather than passed on as a
  // NaN centroid or an infinite r_max.
  if (!(std::isfinite(boundary->perimeter()) && boundary->perimeter() > 0.0) || !boundary->centroid().allFinite() ||
      !(std::isfinite(boundary->r_max()) && boundary->r_max() > 0.0))
    throw Error(outline.source + ": the outline is too large for double precision (its perimeter, centroid or r_max "
                                 "is not finite)");
  return boundary;
}

std::unique_ptr<Planar_boundary> read_boundary(const std::string& path, const Boundary_options& options) {
  return make_boundary(read_outline(path), options);
}

}  // namespace poinsot
