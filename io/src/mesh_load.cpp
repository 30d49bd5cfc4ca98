/// Loading meshes through assimp (the only file that includes it).

#include <poinsot/geometry/error.h>
#include <poinsot/io/mesh_io.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

namespace poinsot {
namespace {

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

struct Coordinate_key {
  std::uint64_t bits[3];
  bool operator==(const Coordinate_key& other) const { return std::memcmp(bits, other.bits, sizeof bits) == 0; }
};

struct Coordinate_hash {
  std::size_t operator()(const Coordinate_key& key) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (std::uint64_t b : key.bits) h = (h ^ b) * 0xBF58476D1CE4E5B9ull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

Coordinate_key key_of(const Vector3& p) {
  Coordinate_key key;
  for (int k = 0; k < 3; ++k) {
    const double value = p[k] == 0.0 ? 0.0 : p[k];  // -0 and +0 are one vertex
    std::memcpy(&key.bits[k], &value, sizeof value);
  }
  return key;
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
  } else if (first == "ply") {
    std::string line;
    while (std::getline(in, line)) {
      line = trimmed(line);
      if (line == "end_header") break;
      std::istringstream words(line);
      std::string keyword, name;
      unsigned long long count = 0;
      words >> keyword >> name >> count;
      if (keyword == "element") too_many(count, ("'" + name + "' elements").c_str());
    }
  }
}

}  // namespace

Loaded_mesh load_mesh(const std::string& path, const Mesh_load_options& options) {
  if (!(std::isfinite(options.scale) && options.scale > 0.0))
    throw Error(path + ": scale must be finite and positive");
  std::error_code code;
  if (!std::filesystem::exists(path, code)) throw Error(path + ": no such file");
  if (std::filesystem::is_directory(path, code)) throw Error(path + ": is a directory, not a mesh file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw Error(path + ": cannot open for reading");
    if (probe.peek() == std::ifstream::traits_type::eof()) throw Error(path + ": empty file");
  }
  check_declared_counts(path, std::filesystem::file_size(path, code));
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_PP_PTV_NORMALIZE, false);
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                        aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  } catch (const std::exception& e) {
    throw Error(path + ": cannot read mesh: " + one_line(e.what()));
  }
  if (!scene) {
    std::string reason = one_line(importer.GetErrorString());
    if (reason.find("contains no faces") != std::string::npos)
      throw Error(path + ": no triangles (points or lines only): not a surface mesh");
    throw Error(path + ": cannot read mesh: " + (reason.empty() ? "unknown format or malformed file" : reason));
  }

  Triangle_mesh mesh;
  std::size_t ignored = 0;
  std::unordered_map<Coordinate_key, std::uint32_t, Coordinate_hash> index_of;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* source = scene->mMeshes[m];
    if (!source) continue;
    std::vector<std::uint32_t> welded(source->mNumVertices);
    for (unsigned i = 0; i < source->mNumVertices; ++i) {
      const aiVector3D& v = source->mVertices[i];
      const Vector3 p = options.scale * Vector3(v.x, v.y, v.z);
      if (!p.allFinite())
        throw Error(path + ": mesh " + std::to_string(m) + " vertex " + std::to_string(i) + " is not finite");
      auto [it, inserted] = index_of.try_emplace(key_of(p), static_cast<std::uint32_t>(mesh.vertices.size()));
      if (inserted) mesh.vertices.push_back(p);
      welded[i] = it->second;
    }
    for (unsigned f = 0; f < source->mNumFaces; ++f) {
      const aiFace& face = source->mFaces[f];
      if (face.mNumIndices != 3) {
        ++ignored;
        continue;
      }
      Mesh_triangle triangle;
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= source->mNumVertices)
          throw Error(path + ": mesh " + std::to_string(m) + " face " + std::to_string(f) + " has an index out of range");
        triangle[k] = welded[face.mIndices[k]];
      }
      mesh.triangles.push_back(triangle);
    }
  }
  if (mesh.triangles.empty()) {
    throw Error(path + ": no triangles (" + std::to_string(mesh.vertices.size()) + " vertices, " +
                std::to_string(ignored) + " points or lines): not a surface mesh");
  }
  Loaded_mesh loaded = prepare_mesh(std::move(mesh), options, path);
  loaded.report.ignored_primitives = ignored;
  if (ignored > 0)
    loaded.report.warnings.push_back(std::to_string(ignored) + " points or lines ignored (not surfaces)");
  return loaded;
}

}  // namespace poinsot
