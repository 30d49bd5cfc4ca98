/// Writing a mesh with contact markers and friction cones (PLY, glTF, GLB), written directly
/// (the formats are simple) and always through write_file_atomically.

#include <poinsot/geometry/error.h>
#include <poinsot/io/atomic_file.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/mesh_io.h>

#include "scene_gltf.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>

namespace poinsot {
namespace {

constexpr Colour object_colour{0.7, 0.7, 0.72};
constexpr std::array<Colour, 6> palette{{{0.85, 0.1, 0.1}, {0.1, 0.45, 0.9}, {0.1, 0.7, 0.2},
                                         {0.9, 0.6, 0.0}, {0.6, 0.2, 0.8}, {0.0, 0.7, 0.7}}};

using Part = Scene_part;

/// a cone with apex `apex`, unit axis `axis`, height and base radius (closed by a base disc)
Triangle_mesh cone(const Vector3& apex, const Vector3& axis, double height, double radius, int segments) {
  const Vector3 helper = std::abs(axis.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  const Vector3 t1 = axis.cross(helper).normalized(), t2 = axis.cross(t1);
  Triangle_mesh result;
  result.vertices.push_back(apex);
  const Vector3 base_centre = apex + height * axis;
  for (int j = 0; j < segments; ++j) {
    const double angle = 2.0 * std::numbers::pi * j / segments;
    result.vertices.push_back(base_centre + radius * (std::cos(angle) * t1 + std::sin(angle) * t2));
  }
  result.vertices.push_back(base_centre);
  const auto centre_index = static_cast<std::uint32_t>(segments + 1);
  for (int j = 0; j < segments; ++j) {
    const auto a = static_cast<std::uint32_t>(1 + j), b = static_cast<std::uint32_t>(1 + (j + 1) % segments);
    result.triangles.push_back({0, b, a});
    result.triangles.push_back({centre_index, a, b});
  }
  return result;
}

std::vector<Part> build_parts(const Triangle_mesh& mesh, std::span<const std::vector<Contact_3>> grasps,
                              const Marker_options& options) {
  std::vector<Part> parts;
  parts.push_back({"object", object_colour, mesh});
  for (std::size_t g = 0; g < grasps.size(); ++g)
    parts.push_back({"grasp " + std::to_string(g), palette_colour(g),
                     contact_markers(grasps[g], mesh, options, "grasp " + std::to_string(g))});
  return parts;
}

std::string ply_text(const std::vector<Part>& parts) {
  std::size_t vertices = 0, faces = 0;
  for (const Part& part : parts) {
    vertices += part.mesh.vertices.size();
    faces += part.mesh.triangles.size();
  }
  std::ostringstream out;
  out.precision(9);
  out << "ply\nformat ascii 1.0\ncomment poinsot mesh with contact markers and friction cones\n"
      << "element vertex " << vertices << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      << "element face " << faces << "\nproperty list uchar uint vertex_indices\nend_header\n";
  for (const Part& part : parts) {
    const int r = static_cast<int>(std::lround(255 * part.colour[0]));
    const int g = static_cast<int>(std::lround(255 * part.colour[1]));
    const int b = static_cast<int>(std::lround(255 * part.colour[2]));
    for (const Vector3& p : part.mesh.vertices) out << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << r << ' ' << g << ' ' << b << '\n';
  }
  std::size_t base = 0;
  for (const Part& part : parts) {
    for (const Mesh_triangle& t : part.mesh.triangles) out << "3 " << base + t[0] << ' ' << base + t[1] << ' ' << base + t[2] << '\n';
    base += part.mesh.vertices.size();
  }
  return out.str();
}

template <class T>
void put(std::string& buffer, const T& value) {
  const auto* bytes = reinterpret_cast<const char*>(&value);
  buffer.append(bytes, bytes + sizeof(T));
}

void pad(std::string& buffer, char fill) {
  while (buffer.size() % 4 != 0) buffer.push_back(fill);
}

std::string base64(const std::string& data) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((data.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < data.size(); i += 3) {
    std::uint32_t chunk = static_cast<unsigned char>(data[i]) << 16;
    if (i + 1 < data.size()) chunk |= static_cast<unsigned char>(data[i + 1]) << 8;
    if (i + 2 < data.size()) chunk |= static_cast<unsigned char>(data[i + 2]);
    out.push_back(alphabet[(chunk >> 18) & 63]);
    out.push_back(alphabet[(chunk >> 12) & 63]);
    out.push_back(i + 1 < data.size() ? alphabet[(chunk >> 6) & 63] : '=');
    out.push_back(i + 2 < data.size() ? alphabet[chunk & 63] : '=');
  }
  return out;
}

/// returns the glTF JSON and its binary buffer
std::pair<nlohmann::json, std::string> gltf_document(const std::vector<Part>& parts) {
  using nlohmann::json;
  std::string bin;
  json accessors = json::array(), views = json::array(), meshes = json::array(), nodes = json::array(),
       materials = json::array(), scene_nodes = json::array();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Part& part = parts[i];
    const std::size_t position_offset = bin.size();
    Eigen::Vector3f low = Eigen::Vector3f::Constant(INFINITY), high = Eigen::Vector3f::Constant(-INFINITY);
    for (const Vector3& p : part.mesh.vertices) {
      const Eigen::Vector3f f = p.cast<float>();
      low = low.cwiseMin(f);
      high = high.cwiseMax(f);
      put(bin, f.x());
      put(bin, f.y());
      put(bin, f.z());
    }
    const std::size_t index_offset = bin.size();
    for (const Mesh_triangle& t : part.mesh.triangles)
      for (std::uint32_t index : t) put(bin, index);
    const std::size_t end = bin.size();
    views.push_back({{"buffer", 0}, {"byteOffset", position_offset}, {"byteLength", index_offset - position_offset}, {"target", 34962}});
    views.push_back({{"buffer", 0}, {"byteOffset", index_offset}, {"byteLength", end - index_offset}, {"target", 34963}});
    accessors.push_back({{"bufferView", 2 * i}, {"componentType", 5126}, {"count", part.mesh.vertices.size()},
                         {"type", "VEC3"}, {"min", {low.x(), low.y(), low.z()}}, {"max", {high.x(), high.y(), high.z()}}});
    accessors.push_back({{"bufferView", 2 * i + 1}, {"componentType", 5125}, {"count", 3 * part.mesh.triangles.size()},
                         {"type", "SCALAR"}});
    materials.push_back({{"name", part.name},
                         {"pbrMetallicRoughness",
                          {{"baseColorFactor", {part.colour[0], part.colour[1], part.colour[2], 1.0}},
                           {"metallicFactor", 0.0},
                           {"roughnessFactor", 0.8}}},
                         {"doubleSided", true}});
    meshes.push_back({{"name", part.name},
                      {"primitives", {{{"attributes", {{"POSITION", 2 * i}}}, {"indices", 2 * i + 1}, {"material", i}, {"mode", 4}}}}});
    nodes.push_back({{"name", part.name}, {"mesh", i}});
    scene_nodes.push_back(i);
  }
  json document = {{"asset", {{"version", "2.0"}, {"generator", "poinsot"}}},
                   {"scene", 0},
                   {"scenes", {{{"nodes", scene_nodes}}}},
                   {"nodes", nodes},
                   {"meshes", meshes},
                   {"materials", materials},
                   {"accessors", accessors},
                   {"bufferViews", views},
                   {"buffers", {{{"byteLength", bin.size()}}}}};
  return {document, bin};
}

std::string glb_bytes(const std::vector<Part>& parts) {
  auto [document, bin] = gltf_document(parts);
  std::string json_chunk = document.dump();
  pad(json_chunk, ' ');
  pad(bin, '\0');
  std::string out;
  const std::uint32_t length = static_cast<std::uint32_t>(12 + 8 + json_chunk.size() + 8 + bin.size());
  put(out, std::uint32_t{0x46546C67});  // "glTF"
  put(out, std::uint32_t{2});
  put(out, length);
  put(out, static_cast<std::uint32_t>(json_chunk.size()));
  put(out, std::uint32_t{0x4E4F534A});  // "JSON"
  out += json_chunk;
  put(out, static_cast<std::uint32_t>(bin.size()));
  put(out, std::uint32_t{0x004E4942});  // "BIN\0"
  out += bin;
  return out;
}

std::string gltf_text(const std::vector<Part>& parts) {
  auto [document, bin] = gltf_document(parts);
  document["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bin);
  return document.dump(1);
}

std::string lowercase_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension;
}

}  // namespace

Triangle_mesh friction_cone_mesh(const Vector3& apex, const Vector3& axis, double height, double radius, int segments) {
  return cone(apex, axis, height, radius, segments);
}

std::string scene_glb_bytes(std::span<const Scene_part> parts) {
  return glb_bytes(std::vector<Part>(parts.begin(), parts.end()));
}

std::string scene_base64(const std::string& data) { return base64(data); }

Colour palette_colour(std::size_t index) { return palette[index % palette.size()]; }

Triangle_mesh contact_markers(std::span<const Contact_3> contacts, const Triangle_mesh& mesh,
                              const Marker_options& options, const std::string& where) {
  const double diagonal = std::max(bounding_box(mesh).diagonal(), 1e-12);
  const double radius = options.marker_radius > 0.0 ? options.marker_radius : 0.015 * diagonal;
  const double height = options.cone_height > 0.0 ? options.cone_height : 0.08 * diagonal;
  const int segments = std::max(options.cone_segments, 3);
  Triangle_mesh markers;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Contact_3& contact = contacts[c];
    validate_contact(contact, where + " contact " + std::to_string(c));
    append_mesh(markers, icosphere(1, radius, contact.point));
    const Vector3 outward = -contact.normal.normalized();
    const double base = contact.mu > 0.0 ? height * contact.mu : 0.15 * radius;
    append_mesh(markers, cone(contact.point, outward, height, base, segments));
  }
  return markers;
}

void write_mesh_with_contacts(const std::string& path, const Triangle_mesh& mesh,
                              std::span<const std::vector<Contact_3>> grasps, const Marker_options& options) {
  check_scene_path(path);
  write_scene(path, build_parts(mesh, grasps, options));
}

void check_scene_path(const std::string& path) {
  const std::string extension = lowercase_extension(path);
  if (extension != ".ply" && extension != ".glb" && extension != ".gltf")
    throw Error(path + ": unknown output format '" + extension + "' (use .ply, .glb or .gltf)");
  check_output_path(path);
}

void write_scene(const std::string& path, std::span<const Scene_part> parts_in) {
  check_scene_path(path);
  const std::string extension = lowercase_extension(path);
  const std::vector<Part> parts(parts_in.begin(), parts_in.end());
  if (extension == ".ply") write_file_atomically(path, ply_text(parts));
  else if (extension == ".glb") write_file_atomically(path, glb_bytes(parts));
  else write_file_atomically(path, gltf_text(parts));
}

}  // namespace poinsot
