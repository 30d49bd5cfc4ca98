/// Loading meshes through assimp (the only file that includes it).

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/huge_pages.h>
#include <poinsot/io/mesh_io.h>

#include "mesh_text_check.h"

#include <assimp/BaseImporter.h>
#include <assimp/commonMetaData.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>
#include <vector>

namespace poinsot {
namespace {

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

/// throws `Error` when `line` (line `number` of a PLY header, without its line end) holds a
/// control character, or is a `format`, `element NAME COUNT`, `property TYPE NAME` or
/// `property list COUNT_TYPE TYPE NAME` line of the wrong shape or not in ASCII. Other lines
/// (comments, and free text such as some Blender exports write) are let through, as assimp
/// skips them. assimp 5.2 reads past its buffer (SIGSEGV) on some malformed headers: a control
/// character instead of the line end before `end_header` was found by fuzz_mesh_assimp.
void check_ply_header_line(const std::string& path, const std::string& line, std::size_t number) {
  std::istringstream words(line);
  std::vector<std::string> word;
  for (std::string w; words >> w;) word.push_back(w);
  const bool declaration = !word.empty() && (word[0] == "format" || word[0] == "element" || word[0] == "property");
  bool good = true;
  for (const char c : line) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && c != '\t') || byte == 0x7f || (byte >= 0x80 && declaration)) good = false;
  }
  if (good && declaration) {
    if (word[0] == "format") good = word.size() == 3;
    else if (word[0] == "element") good = word.size() == 3 && word[2].find_first_not_of("0123456789") == std::string::npos;
    else good = word.size() == 3 || (word.size() == 5 && word[1] == "list");
  }
  if (!good) {
    std::string shown;
    for (const char c : line.substr(0, 60)) {
      const auto byte = static_cast<unsigned char>(c);
      shown += byte < 0x20 || byte >= 0x7f ? '?' : c;
    }
    throw Error(path + ": PLY header line " + std::to_string(number) + " is malformed: '" + shown + "'");
  }
}

/// Some headers (OFF, PLY) declare element counts that make assimp reserve or loop over
/// billions of elements (assimp-testmodels' invalid/OutOfMemory.off runs for minutes): refuse
/// counts the file cannot possibly hold (a vertex takes at least 6 bytes of text, 12 binary).
void check_declared_counts(const std::string& path, std::uintmax_t file_size) {
  std::ifstream in(path, std::ios::binary);
  std::string first;
  std::getline(in, first);
  auto too_many = [&](unsigned long long declared, const char* what) {
    if (declared > file_size / 3 + 16)
      throw Error(path + ": header declares " + std::to_string(declared) + " " + what + " but the file has only " +
                  std::to_string(file_size) + " bytes");
  };
  auto trimmed = [](std::string line) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    return line;
  };
  first = trimmed(first);
  std::istringstream first_words(first);
  std::string magic;
  first_words >> magic;
  if (magic == "OFF" || magic == "COFF" || magic == "NOFF" || magic == "STOFF" || magic == "CNOFF") {
    std::string line, rest;
    std::getline(first_words, rest);  // "OFF nv nf ne" on one line is allowed
    bool counts_on_first_line = rest.find_first_not_of(" \t") != std::string::npos;
    while (counts_on_first_line || std::getline(in, line)) {
      if (counts_on_first_line) line = rest;
      counts_on_first_line = false;
      line = trimmed(line);
      if (line.empty() || line[0] == '#') continue;
      std::istringstream counts(line);
      unsigned long long vertices = 0, faces = 0;
      counts >> vertices >> faces;
      too_many(vertices, "vertices");
      too_many(faces, "faces");
      break;
    }
  } else if (first.rfind("ply", 0) == 0) {  // assimp takes any file starting so for PLY
    // "ply" then bytes up to the line end made assimp 5.2 read past its buffer (fuzz_mesh_assimp)
    if (first != "ply") throw Error(path + ": PLY header line 1 is not 'ply'");
    std::string line;
    bool ended = false;
    for (std::size_t number = 2; !ended && std::getline(in, line); ++number) {
      line = trimmed(line);
      if (line == "end_header") ended = true;
      else check_ply_header_line(path, line, number);
      std::istringstream words(line);
      std::string keyword, name;
      unsigned long long count = 0;
      words >> keyword >> name >> count;
      if (keyword == "element") too_many(count, ("'" + name + "' elements").c_str());
    }
    if (!ended) throw Error(path + ": PLY header has no end_header line");
  }
}

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

constexpr std::uint32_t none = UINT32_MAX;

/// Welds vertices with identical coordinates (-0 and +0 are one vertex): an open-addressing
/// hash table of vertex indices, numbering the vertices in order of first appearance.
class Vertex_welder {
 public:
  explicit Vertex_welder(std::vector<Vector3>& vertices) : m_vertices(&vertices) { resize(1024); }

  /// returns the index of `p` among the welded vertices, adding it when it is new.
  std::uint32_t insert(Vector3 p) {
    for (int k = 0; k < 3; ++k)
      if (p[k] == 0.0) p[k] = 0.0;
    for (std::size_t slot = hash(p) & m_mask;; slot = (slot + 1) & m_mask) {
      const std::uint32_t index = m_slots[slot];
      if (index == none) {
        if (m_vertices->size() >= none - 1) throw Error("more than 4e9 distinct vertices");
        if (m_vertices->size() == m_vertices->capacity()) grow_vertices(m_vertices->size() / 2 + 1024);
        m_slots[slot] = static_cast<std::uint32_t>(m_vertices->size());
        m_vertices->push_back(p);
        if (2 * m_vertices->size() > m_slots.size()) resize(2 * m_slots.size());
        return static_cast<std::uint32_t>(m_vertices->size() - 1);
      }
      if ((*m_vertices)[index] == p) return index;
    }
  }

  /// makes room for `count` more vertices without growing the table.
  void reserve(std::size_t count) {
    std::size_t size = m_slots.size();
    while (size < 2 * (m_vertices->size() + count)) size *= 2;
    if (size > m_slots.size()) resize(size);
    grow_vertices(count);
  }

 private:
  static std::size_t hash(const Vector3& p) {
    std::uint64_t bits[3];
    std::memcpy(bits, p.data(), sizeof bits);
    std::uint64_t h =
        bits[0] * 0x9E3779B97F4A7C15ull ^ bits[1] * 0xBF58476D1CE4E5B9ull ^ bits[2] * 0x94D049BB133111EBull;
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }

  /// makes room for `count` more vertices (in huge pages, `reserve_huge`); the table is
  /// unchanged.
  void grow_vertices(std::size_t count) {
    if (m_vertices->capacity() >= m_vertices->size() + count) return;
    std::vector<Vector3> larger;
    reserve_huge(larger, m_vertices->size() + count);
    larger.assign(m_vertices->begin(), m_vertices->end());
    *m_vertices = std::move(larger);
  }

  void resize(std::size_t size) {
    m_slots = {};
    reserve_huge(m_slots, size);
    m_slots.assign(size, none);
    m_mask = size - 1;
    for (std::uint32_t i = 0; i < m_vertices->size(); ++i)
      for (std::size_t slot = hash((*m_vertices)[i]) & m_mask;; slot = (slot + 1) & m_mask)
        if (m_slots[slot] == none) {
          m_slots[slot] = i;
          break;
        }
  }

  std::vector<Vector3>* m_vertices;
  std::vector<std::uint32_t> m_slots;
  std::size_t m_mask = 0;
};

/// returns the text of metadata entry `key` of `scene`, or "".
std::string metadata_text(const aiScene* scene, const char* key) {
  aiString value;
  if (scene->mMetaData && scene->mMetaData->Get(key, value)) return value.C_Str();
  return {};
}

/// returns the number metadata entry `key` of `scene` (double, float or integer), if any.
std::optional<double> metadata_number(const aiScene* scene, const char* key) {
  if (!scene->mMetaData) return std::nullopt;
  for (unsigned i = 0; i < scene->mMetaData->mNumProperties; ++i) {
    if (std::strcmp(scene->mMetaData->mKeys[i].C_Str(), key) != 0) continue;
    const aiMetadataEntry& entry = scene->mMetaData->mValues[i];
    if (!entry.mData) return std::nullopt;
    switch (entry.mType) {
      case AI_DOUBLE:
        return *static_cast<const double*>(entry.mData);
      case AI_FLOAT:
        return *static_cast<const float*>(entry.mData);
      case AI_INT32:
        return *static_cast<const std::int32_t*>(entry.mData);
      default:
        return std::nullopt;
    }
  }
  return std::nullopt;
}

/// returns a node transform in double precision.
Eigen::Matrix4d matrix_of(const aiMatrix4x4& m) {
  Eigen::Matrix4d result;
  result << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return result;
}

std::string number_text(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

/// adds the unit conversions the importer made or the file declares to `warnings`:
/// Collada's `<unit meter>` and `<up_axis>`, which assimp applies as the root node's scale
/// and rotation, and FBX's `UnitScaleFactor`, which it only records.
void report_units(const aiScene* scene, std::vector<std::string>& warnings) {
  const std::string format = metadata_text(scene, AI_METADATA_SOURCE_FORMAT);
  if (format.find("Collada") != std::string::npos) {
    const Eigen::Matrix3d root = matrix_of(scene->mRootNode->mTransformation).topLeftCorner<3, 3>();
    const double scale = std::cbrt(std::abs(root.determinant()));
    if (scale > 0.0 && std::abs(scale - 1.0) > 1e-6)
      warnings.push_back("Collada unit: coordinates multiplied by " + number_text(scale) +
                         " to metres (the file's <unit meter>)");
    if (scale > 0.0 && !(root / scale).isIdentity(1e-6))
      warnings.push_back("Collada up axis: the model is rotated so that y is up (the file's <up_axis>)");
  }
  if (const std::optional<double> factor = metadata_number(scene, "UnitScaleFactor"))
    warnings.push_back("FBX unit: 1 file unit = " + number_text(*factor) +
                       " cm (UnitScaleFactor); coordinates are not converted (use --scale)");
}

/// adds a warning when the vertices lie so far from the origin, for their extent, that the
/// single-precision coordinates assimp reads (every format, ASCII ones too: this assimp
/// build has `ai_real` = float) lose more than about 1e-4 of the mesh's size.
void report_float_precision(const Triangle_mesh& mesh, std::vector<std::string>& warnings) {
  const Box_3 box = bounding_box(mesh);
  const double size = (box.max - box.min).maxCoeff();
  const double offset = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
  if (!(size > 0.0) || !(offset > 1e3 * size)) return;
  const double lost = offset / size * std::numeric_limits<float>::epsilon() / 2.0;
  warnings.push_back("coordinates are " + number_text(offset / size) +
                     " times the mesh's size away from the origin and were read in single precision: positions "
                     "are rounded to about " +
                     number_text(lost) + " of the size (move the model near the origin in the file)");
}

/// The faces of one assimp mesh before triangulation, when it has polygons: the index of
/// each triangle in the file follows from how many triangles each polygon became.
struct Polygon_faces {
  std::vector<std::uint32_t> offsets;  // face f's indices are indices[offsets[f] .. offsets[f + 1])
  std::vector<std::uint32_t> indices;
};

/// returns, for each face of `mesh` after assimp's triangulation, the index of the face it
/// came from in `before`: n - 2 triangles per polygon of n corners, in order (assimp's
/// TriangulateProcess), checked corner by corner; when the counts do not add up, each
/// triangle goes to the first face from the current one on that holds its corners.
std::vector<std::uint32_t> faces_before_triangulation(const aiMesh& mesh, const Polygon_faces& before) {
  const std::size_t count = before.offsets.size() - 1;
  auto holds = [&](std::size_t f, const aiFace& triangle) {
    for (unsigned k = 0; k < triangle.mNumIndices; ++k)
      if (std::find(before.indices.begin() + before.offsets[f], before.indices.begin() + before.offsets[f + 1],
                    triangle.mIndices[k]) == before.indices.begin() + before.offsets[f + 1])
        return false;
    return true;
  };
  std::vector<std::uint32_t> source(mesh.mNumFaces, none);
  std::size_t expected = 0;
  for (std::size_t f = 0; f < count; ++f) {
    const std::uint32_t corners = before.offsets[f + 1] - before.offsets[f];
    expected += corners <= 3 ? 1 : corners - 2;
  }
  bool counted = expected == mesh.mNumFaces;
  for (std::size_t f = 0, out = 0; counted && f < count; ++f) {
    const std::uint32_t corners = before.offsets[f + 1] - before.offsets[f];
    for (std::uint32_t j = 0; j < (corners <= 3 ? 1 : corners - 2); ++j, ++out) {
      if (!holds(f, mesh.mFaces[out])) counted = false;
      source[out] = static_cast<std::uint32_t>(f);
    }
  }
  if (counted) return source;
  std::size_t f = 0;
  for (unsigned out = 0; out < mesh.mNumFaces; ++out) {
    std::size_t g = f;
    while (g < count && !holds(g, mesh.mFaces[out])) ++g;
    if (g < count) f = g;
    source[out] = g < count ? static_cast<std::uint32_t>(g) : none;
  }
  return source;
}

/// checks what the loader reads of a scene that assimp has not validated (its validation
/// step is slow on big meshes): meshes, vertex arrays, face index arrays and indices.
void check_scene(const aiScene* scene, const std::string& path) {
  if (!scene->mRootNode) throw Error(path + ": cannot read mesh: the file has no scene graph");
  if (scene->mNumMeshes > 0 && !scene->mMeshes) throw Error(path + ": cannot read mesh: missing mesh list");
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!mesh) continue;
    if (mesh->mNumVertices > 0 && !mesh->mVertices)
      throw Error(path + ": cannot read mesh: mesh " + std::to_string(m) + " has no vertex positions");
    if (mesh->mNumFaces > 0 && !mesh->mFaces)
      throw Error(path + ": cannot read mesh: mesh " + std::to_string(m) + " has no face list");
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices > 0 && !face.mIndices)
        throw Error(path + ": mesh " + std::to_string(m) + " face " + std::to_string(f) + " has no indices");
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        if (face.mIndices[k] >= mesh->mNumVertices)
          throw Error(path + ": mesh " + std::to_string(m) + " face " + std::to_string(f) +
                      " has an index out of range");
    }
  }
}

/// A mesh of the scene graph, placed by its node's transform.
struct Placed_mesh {
  unsigned mesh;
  Eigen::Matrix4d transform;
  const aiNode* node;  ///< the node that places it
};

/// returns the meshes the nodes place, depth first (a node's meshes, then its children),
/// with their world transforms computed in double precision. Throws `Error` for a node that
/// names a mesh the scene does not have or a hierarchy deeper than 10 000.
std::vector<Placed_mesh> placed_meshes(const aiScene* scene, const std::string& path) {
  std::vector<Placed_mesh> placed;
  struct Visit {
    const aiNode* node;
    Eigen::Matrix4d parent;
    std::size_t depth;
  };
  std::vector<Visit> stack{{scene->mRootNode, Eigen::Matrix4d::Identity(), 0}};
  while (!stack.empty()) {
    const Visit visit = stack.back();
    stack.pop_back();
    if (visit.depth > 10000) throw Error(path + ": cannot read mesh: node hierarchy deeper than 10000");
    const Eigen::Matrix4d world = visit.parent * matrix_of(visit.node->mTransformation);
    for (unsigned i = 0; i < visit.node->mNumMeshes; ++i) {
      const unsigned m = visit.node->mMeshes ? visit.node->mMeshes[i] : scene->mNumMeshes;
      if (m >= scene->mNumMeshes)
        throw Error(path + ": cannot read mesh: a node names mesh " + std::to_string(m) + " of " +
                    std::to_string(scene->mNumMeshes));
      placed.push_back({m, world, visit.node});
    }
    if (visit.node->mNumChildren > 0 && !visit.node->mChildren) continue;
    for (unsigned i = visit.node->mNumChildren; i-- > 0;)
      if (visit.node->mChildren[i]) stack.push_back({visit.node->mChildren[i], world, visit.depth + 1});
  }
  return placed;
}

/// returns the names of the part `node` places from `mesh` (control characters replaced by
/// '?', so that messages listing them stay on one line).
Mesh_part part_of(const aiScene* scene, const aiMesh& mesh, const aiNode& node) {
  auto clean = [](const aiString& name) {
    std::string text(name.C_Str());
    for (char& c : text)
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    return text;
  };
  Mesh_part part{clean(node.mName), clean(mesh.mName), {}};
  if (scene->mMaterials && mesh.mMaterialIndex < scene->mNumMaterials && scene->mMaterials[mesh.mMaterialIndex]) {
    aiString material;
    if (scene->mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_NAME, material) == aiReturn_SUCCESS)
      part.material = clean(material);
  }
  return part;
}

/// The parts met so far, each listed once (a map, since a hostile file may have millions).
class Part_table {
 public:
  explicit Part_table(std::vector<Mesh_part>& parts) : parts_(parts) {}
  /// returns the index of `part`, appending it when it is new.
  std::uint32_t index(Mesh_part part) {
    auto key = std::make_tuple(part.group, part.mesh, part.material);
    const auto [entry, added] = index_.try_emplace(std::move(key), static_cast<std::uint32_t>(parts_.size()));
    if (added) parts_.push_back(std::move(part));
    return entry->second;
  }

 private:
  std::vector<Mesh_part>& parts_;
  std::map<std::tuple<std::string, std::string, std::string>, std::uint32_t> index_;
};

/// What a reader gives `load_mesh`: the welded triangles, the file's face of each, and
/// what it ignored or converted.
struct Read_mesh {
  Triangle_mesh mesh;
  std::vector<std::uint32_t> source_face;
  std::vector<Mesh_part> parts;              ///< the file's named parts (none for binary STL)
  std::vector<std::uint32_t> triangle_part;  ///< each triangle's index in `parts`
  std::size_t ignored = 0;  ///< points and lines
  std::vector<std::string> warnings;
  Mesh_stage_seconds seconds;
};

/// reads `path` with assimp: no post-processing at import (assimp's validation, vertex
/// joining and pre-transforming steps take most of the time on big meshes; the checks,
/// node transforms in double precision and welding here do what this loader needs of
/// them), then assimp's triangulation when there are polygons.
void read_with_assimp(const std::string& path, const Mesh_load_options& options, Read_mesh& read) {
  Triangle_mesh& mesh = read.mesh;
  std::vector<std::uint32_t>& source_face = read.source_face;
  std::size_t& ignored = read.ignored;
  Mesh_stage_seconds& seconds = read.seconds;
  auto start = Clock::now();
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, 0);
  } catch (const std::exception& e) {
    throw Error(path + ": cannot read mesh: " + one_line(e.what()));
  }
  if (!scene) {
    std::string reason = one_line(importer.GetErrorString());
    if (reason.find("contains no faces") != std::string::npos)
      throw Error(path + ": no triangles (points or lines only): not a surface mesh");
    throw Error(path + ": cannot read mesh: " + (reason.empty() ? "unknown format or malformed file" : reason));
  }
  check_scene(scene, path);
  // polygons: assimp's triangulation (ear clipping for concave ones), keeping which face each
  // triangle came from
  std::vector<std::optional<Polygon_faces>> polygons(scene->mNumMeshes);
  bool has_polygons = false;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* source = scene->mMeshes[m];
    if (!source) continue;
    bool polygon = false;
    for (unsigned f = 0; f < source->mNumFaces && !polygon; ++f) polygon = source->mFaces[f].mNumIndices > 3;
    if (!polygon) continue;
    Polygon_faces& faces = polygons[m].emplace();
    faces.offsets.reserve(source->mNumFaces + 1);
    faces.offsets.push_back(0);
    for (unsigned f = 0; f < source->mNumFaces; ++f) {
      const aiFace& face = source->mFaces[f];
      faces.indices.insert(faces.indices.end(), face.mIndices, face.mIndices + face.mNumIndices);
      faces.offsets.push_back(static_cast<std::uint32_t>(faces.indices.size()));
    }
    has_polygons = true;
  }
  if (has_polygons) {
    try {
      scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
    } catch (const std::exception& e) {
      throw Error(path + ": cannot read mesh: " + one_line(e.what()));
    }
    if (!scene) throw Error(path + ": cannot read mesh: " + one_line(importer.GetErrorString()));
    check_scene(scene, path);
  }
  // the file's face numbers: mesh after mesh, a polygon's triangles with the polygon's number
  std::vector<std::vector<std::uint32_t>> file_face(scene->mNumMeshes);
  std::vector<std::uint32_t> face_offset(scene->mNumMeshes + 1, 0);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* source = scene->mMeshes[m];
    std::uint64_t faces = 0;
    if (polygons[m]) {
      faces = polygons[m]->offsets.size() - 1;
      file_face[m] = faces_before_triangulation(*source, *polygons[m]);
    } else if (source) {
      faces = source->mNumFaces;
    }
    if (face_offset[m] + faces >= none) throw Error(path + ": more than 4e9 faces");
    face_offset[m + 1] = static_cast<std::uint32_t>(face_offset[m] + faces);
  }
  polygons.clear();
  seconds.import = seconds_since(start);

  start = Clock::now();
  const std::vector<Placed_mesh> placed = placed_meshes(scene, path);
  std::size_t total_faces = 0;
  for (const Placed_mesh& item : placed)
    if (scene->mMeshes[item.mesh]) total_faces += scene->mMeshes[item.mesh]->mNumFaces;
  reserve_huge(mesh.triangles, total_faces);
  reserve_huge(source_face, total_faces);
  reserve_huge(read.triangle_part, total_faces);
  Part_table parts(read.parts);
  Vertex_welder welder(mesh.vertices);
  std::vector<std::uint32_t> welded;
  for (const Placed_mesh& item : placed) {
    const aiMesh* source = scene->mMeshes[item.mesh];
    if (!source) continue;
    const std::uint32_t part = parts.index(part_of(scene, *source, *item.node));
    // a mirroring transform reverses the winding, which turns the triangles back
    const bool identity = item.transform.isIdentity(0.0);
    const Eigen::Matrix4d transform = options.scale * item.transform;
    const bool mirrored = item.transform.topLeftCorner<3, 3>().determinant() < 0.0;
    welder.reserve(source->mNumVertices);
    welded.resize(source->mNumVertices);
    for (unsigned i = 0; i < source->mNumVertices; ++i) {
      const aiVector3D& v = source->mVertices[i];
      const Vector3 local(v.x, v.y, v.z);
      const Vector3 p = identity ? Vector3(options.scale * local)
                                 : Vector3(transform.topLeftCorner<3, 3>() * local + transform.topRightCorner<3, 1>());
      if (!p.allFinite())
        throw Error(path + ": mesh " + std::to_string(item.mesh) + " vertex " + std::to_string(i) + " is not finite");
      welded[i] = welder.insert(p);
    }
    for (unsigned f = 0; f < source->mNumFaces; ++f) {
      const aiFace& face = source->mFaces[f];
      if (face.mNumIndices != 3) {
        ++ignored;
        continue;
      }
      Mesh_triangle triangle{welded[face.mIndices[0]], welded[face.mIndices[1]], welded[face.mIndices[2]]};
      if (mirrored) std::swap(triangle[1], triangle[2]);
      mesh.triangles.push_back(triangle);
      const std::uint32_t local_face = file_face[item.mesh].empty() ? f : file_face[item.mesh][f];
      source_face.push_back(local_face == none ? none : face_offset[item.mesh] + local_face);
      read.triangle_part.push_back(part);
    }
  }
  seconds.weld = seconds_since(start);
  if (mesh.triangles.empty()) {
    throw Error(path + ": no triangles (" + std::to_string(mesh.vertices.size()) + " vertices, " +
                std::to_string(ignored) + " points or lines): not a surface mesh");
  }
  report_units(scene, read.warnings);
}

/// reads a binary STL file (an 80-byte header, a 32-bit triangle count, then 50 bytes a
/// triangle: normal, three corners in float32, a 16-bit attribute) straight into `read`,
/// welding as it goes (the same vertices, in the same order, as through assimp, which
/// allocates every face on its own and is several times slower on big files). Returns false,
/// reading nothing, when the file is not a binary STL with triangles: its size must be
/// 84 + 50 n for the n it declares (assimp's own test), so an ASCII STL goes to assimp.
bool read_binary_stl(const std::string& path, std::uintmax_t size, const Mesh_load_options& options, Read_mesh& read) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file || size < 84) return false;
  unsigned char header[84];
  if (std::fread(header, 1, sizeof header, file.get()) != sizeof header) return false;
  std::uint32_t count = 0;
  std::memcpy(&count, header + 80, sizeof count);
  if (count == 0 || size != 84 + 50 * static_cast<std::uintmax_t>(count)) return false;
  if (3ull * count >= none) throw Error(path + ": more than 4e9 vertices");
  Triangle_mesh& mesh = read.mesh;
  reserve_huge(mesh.triangles, count);
  reserve_huge(read.source_face, count);
  Vertex_welder welder(mesh.vertices);
  welder.reserve(count / 2 + 16);       // a closed mesh has about n / 2 vertices
  constexpr std::size_t chunk = 20000;  // records read at a time (1 MB)
  std::vector<unsigned char> buffer(50 * std::min<std::size_t>(chunk, count));  // a small file, a small buffer
  double reading = 0.0;
  const auto start = Clock::now();
  for (std::uint32_t first = 0; first < count;) {
    const std::uint32_t records = static_cast<std::uint32_t>(std::min<std::size_t>(chunk, count - first));
    const auto read_start = Clock::now();
    if (std::fread(buffer.data(), 50, records, file.get()) != records)
      throw Error(path + ": cannot read mesh: the file ended early");
    reading += seconds_since(read_start);
    for (std::uint32_t r = 0; r < records; ++r) {
      const unsigned char* record = buffer.data() + 50 * r + 12;  // after the normal
      Mesh_triangle triangle;
      for (int k = 0; k < 3; ++k) {
        float corner[3];
        std::memcpy(corner, record + 12 * k, sizeof corner);
        const Vector3 p = options.scale * Vector3(corner[0], corner[1], corner[2]);
        if (!p.allFinite())
          throw Error(path + ": mesh 0 vertex " + std::to_string(3ull * (first + r) + k) + " is not finite");
        triangle[k] = welder.insert(p);
      }
      mesh.triangles.push_back(triangle);
      read.source_face.push_back(first + r);
    }
    first += records;
  }
  read.seconds.import = reading;
  read.seconds.weld = seconds_since(start) - reading;
  return true;
}

/// returns the extension of `path` in lower case (".stl").
std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

/// returns whether `path` ends in ".stl", in any case.
bool has_stl_extension(const std::string& path) { return lower_extension(path) == ".stl"; }

/// returns the file extensions ("off", "ply", "dae" ...) of the importer assimp 5.2 reads
/// `path` with, chosen as its `Importer::ReadFile` does: the one importer claiming the file's
/// extension; among several (".glb" and ".gltf": glTF 1 and 2), the first whose test of the
/// content accepts the file; when none does, or none claims the extension, the first of all
/// importers whose signature test accepts it. Empty when no importer would read it. (A ".glb"
/// file holding an OFF text is read by the OFF importer: found by fuzz_mesh_assimp, a crash in
/// assimp that the OFF check below prevents.)
std::set<std::string> reading_importer_extensions(const std::string& path) {
  Assimp::Importer importer;
  const std::string dotted = lower_extension(path);
  const std::string extension = dotted.empty() ? dotted : dotted.substr(1);  // assimp's lists have no dot
  auto extensions_of = [](Assimp::BaseImporter* candidate) {
    std::set<std::string> extensions;
    candidate->GetExtensionList(extensions);
    return extensions;
  };
  std::vector<Assimp::BaseImporter*> claiming;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i)
    if (extensions_of(importer.GetImporter(i)).count(extension) > 0) claiming.push_back(importer.GetImporter(i));
  Assimp::BaseImporter* chosen = claiming.size() == 1 ? claiming[0] : nullptr;
  for (std::size_t i = 0; !chosen && i < claiming.size(); ++i)
    if (claiming[i]->CanRead(path, importer.GetIOHandler(), true)) chosen = claiming[i];
  for (std::size_t i = 0; !chosen && i < importer.GetImporterCount(); ++i)
    if (importer.GetImporter(i)->CanRead(path, importer.GetIOHandler(), true)) chosen = importer.GetImporter(i);
  return chosen ? extensions_of(chosen) : std::set<std::string>{};
}

/// throws `Error` unless the OFF, ASCII PLY or Collada file `path` is one assimp reads as
/// written (mesh_text_check.h); other files are left alone.
void check_text_mesh_file(const std::string& path, std::uintmax_t size) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw Error(path + ": cannot open for reading");
  std::string text(std::min<std::uintmax_t>(size, 4096), '\0');
  if (std::fread(text.data(), 1, text.size(), file.get()) != text.size()) throw Error(path + ": cannot read the file");
  const std::set<std::string> importer = reading_importer_extensions(path);
  const bool off = importer.count("off") > 0, collada = !off && importer.count("dae") > 0;
  if (!off && !collada && !(importer.count("ply") > 0 && text.find("format ascii") != std::string::npos))
    return;  // not a text format checked here (a binary PLY: only its header is text)
  text.resize(size);
  const std::size_t rest = size - std::min<std::uintmax_t>(size, 4096);
  if (rest > 0 && std::fread(text.data() + 4096, 1, rest, file.get()) != rest) throw Error(path + ": cannot read the file");
  if (off) check_off_text(path, text);
  else if (collada) check_collada_index_lists(path, text);
  else check_ply_ascii_body(path, text);
}

/// throws `Error` when the binary glTF (GLB) file `path` of `size` bytes declares a chunk longer
/// than the file: assimp 5.2 allocates (and clears) a chunk's declared length before reading it,
/// 4 GB for a 373-byte file (found by fuzz_mesh_assimp). assimp reads a file as GLB when its
/// extension is ".glb" (glTF 1 and 2: the JSON's length is the 32-bit word at byte 12 of the
/// 20-byte header; glTF 2 then has a binary chunk, its length in the 8 bytes after the JSON
/// padded to 4). Other files are left alone.
void check_glb_chunks(const std::string& path, std::uintmax_t size) {
  if (lower_extension(path) != ".glb" || size < 20) return;
  std::ifstream in(path, std::ios::binary);
  unsigned char header[20] = {};
  if (!in.read(reinterpret_cast<char*>(header), sizeof header) || std::memcmp(header, "glTF", 4) != 0) return;
  auto word = [](const unsigned char* bytes) {
    return std::uint64_t(bytes[0]) | std::uint64_t(bytes[1]) << 8 | std::uint64_t(bytes[2]) << 16 |
           std::uint64_t(bytes[3]) << 24;
  };
  auto too_long = [&](const char* chunk, std::uint64_t declared, std::uint64_t room) {
    if (declared > room)
      throw Error(path + ": GLB header declares a " + chunk + " chunk of " + std::to_string(declared) +
                  " bytes but the file has only " + std::to_string(size) + " bytes");
  };
  const std::uint64_t json = word(header + 12);
  too_long("JSON", json, size - 20);
  if (word(header + 4) != 2) return;
  // the JSON padded to 4 bytes as the specification says, or skipped by `json % 4` bytes (a
  // misaligned file may be read either way): a chunk length at either place is checked
  for (const std::uint64_t binary_at : {20 + json + (4 - json % 4) % 4, 20 + json + json % 4}) {
    unsigned char binary[8] = {};
    if (binary_at + 8 > size) continue;
    in.clear();
    in.seekg(static_cast<std::streamoff>(binary_at));
    if (in.read(reinterpret_cast<char*>(binary), sizeof binary)) too_long("binary", word(binary), size - binary_at - 8);
  }
}

}  // namespace

Loaded_mesh load_mesh(const std::string& path, const Mesh_load_options& options) {
  if (!(std::isfinite(options.scale) && options.scale > 0.0)) throw Error(path + ": scale must be finite and positive");
  std::error_code code;
  if (!std::filesystem::exists(path, code)) throw Error(path + ": no such file");
  if (std::filesystem::is_directory(path, code)) throw Error(path + ": is a directory, not a mesh file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Error(path + ": cannot open for reading");
    if (probe.peek() == std::ifstream::traits_type::eof()) throw Error(path + ": empty file");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, code);
  const auto checks_start = Clock::now();  // the text checks are part of the import time
  check_declared_counts(path, size);
  check_glb_chunks(path, size);
  check_text_mesh_file(path, size);
  const double checks_seconds = seconds_since(checks_start);
  Read_mesh read;
  if (!(has_stl_extension(path) && read_binary_stl(path, size, options, read))) {
    read = Read_mesh{};
    read_with_assimp(path, options, read);
  }
  Triangle_mesh& mesh = read.mesh;
  if (mesh.triangles.empty()) {
    throw Error(path + ": no triangles (" + std::to_string(mesh.vertices.size()) + " vertices, " +
                std::to_string(read.ignored) + " points or lines): not a surface mesh");
  }
  report_float_precision(mesh, read.warnings);

  Loaded_mesh loaded = prepare_mesh(std::move(mesh), options, path);
  if (!read.parts.empty()) {
    loaded.parts = std::move(read.parts);
    loaded.triangle_part.reserve(loaded.source_triangle.size());
    for (const std::uint32_t index : loaded.source_triangle) loaded.triangle_part.push_back(read.triangle_part[index]);
  }
  for (std::uint32_t& index : loaded.source_triangle) index = read.source_face[index];
  loaded.seconds.import = checks_seconds + read.seconds.import;
  loaded.seconds.weld = read.seconds.weld;
  loaded.report.ignored_primitives = read.ignored;
  if (read.ignored > 0)
    loaded.report.warnings.push_back(std::to_string(read.ignored) + " points or lines ignored (not surfaces)");
  loaded.report.warnings.insert(loaded.report.warnings.end(), read.warnings.begin(), read.warnings.end());
  return loaded;
}

std::vector<bool> triangles_named(const Loaded_mesh& loaded, Part_name kind, std::span<const std::string> names,
                                  const std::string& where) {
  const char* kind_name = kind == Part_name::group ? "group" : "material";
  if (loaded.parts.empty())
    throw Error(where + ": the mesh file names no " + kind_name + "s (binary STL has none)");
  auto matches = [&](const Mesh_part& part, const std::string& name) {
    return kind == Part_name::group ? part.group == name || part.mesh == name : part.material == name;
  };
  std::vector<bool> part_selected(loaded.parts.size(), false);
  for (const std::string& name : names) {
    bool found = false;
    for (std::size_t p = 0; p < loaded.parts.size(); ++p)
      if (matches(loaded.parts[p], name)) part_selected[p] = found = true;
    if (found) continue;
    std::vector<std::string> known;
    for (const Mesh_part& part : loaded.parts) {
      for (const std::string* known_name : kind == Part_name::group
                                               ? std::vector<const std::string*>{&part.group, &part.mesh}
                                               : std::vector<const std::string*>{&part.material})
        if (!known_name->empty() && std::find(known.begin(), known.end(), *known_name) == known.end())
          known.push_back(*known_name);
    }
    std::string list;
    for (std::size_t k = 0; k < known.size() && k < 20; ++k) list += (k ? ", '" : "'") + known[k] + "'";
    if (known.size() > 20) list += ", ...";
    throw Error(where + ": the mesh has no " + kind_name + " '" + name + "'" +
                (known.empty() ? std::string(" (it names none)") : " (it has " + list + ")"));
  }
  std::vector<bool> selected(loaded.mesh.size(), false);
  for (std::size_t t = 0; t < loaded.triangle_part.size() && t < selected.size(); ++t)
    selected[t] = part_selected[loaded.triangle_part[t]];
  return selected;
}

}  // namespace poinsot
