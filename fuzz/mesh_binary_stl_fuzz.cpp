/// Fuzz target: the direct binary STL reader of `load_mesh` (io/src/mesh_load.cpp). The input
/// is cut to 84 + 50 n bytes and its triangle count set to n, so that the file is always a
/// binary STL the direct reader takes (with the count as given, most inputs would go to
/// assimp, which fuzz_mesh_assimp covers), unless the first header byte is 'k': then the
/// input is kept as it is, declared count and all. mesh_check.h says what is checked.

#include "mesh_check.h"

#include <cstring>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> file(data, data + size);
  if (file.size() >= 84 && file[0] != 'k') {
    const auto count = static_cast<std::uint32_t>((file.size() - 84) / 50);
    file.resize(84 + 50 * static_cast<std::size_t>(count));
    std::memcpy(file.data() + 80, &count, sizeof count);
  }
  poinsot::fuzz::check_mesh(poinsot::fuzz::fuzz_files().write(".stl", file.data(), file.size()));
  return 0;
}
