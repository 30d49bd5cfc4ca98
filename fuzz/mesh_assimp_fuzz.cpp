/// Fuzz target: meshes through assimp (io/mesh_io.h `load_mesh`). The first byte of the input
/// chooses the file extension (OBJ, PLY, OFF, ASCII STL, glTF, GLB, Collada), the rest is the
/// file; mesh_check.h says what is checked.

#include "mesh_check.h"

#include <array>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static constexpr std::array<const char*, 7> extensions{".obj", ".ply", ".off", ".stl", ".gltf", ".glb", ".dae"};
  if (size == 0) return 0;
  const std::string& path = poinsot::fuzz::fuzz_files().write(extensions[data[0] % extensions.size()], data + 1, size - 1);
  poinsot::fuzz::check_mesh(path);
  return 0;
}
