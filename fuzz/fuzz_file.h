#pragma once
/// \file fuzz_file.h
/// The fuzz targets' one helper: readers that take a path (DXF, meshes) get the input as a
/// file of their own in the temporary folder, one per process and extension, rewritten for
/// every input and removed at exit.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include <unistd.h>

namespace poinsot::fuzz {

/// The files written so far, removed when the process exits.
class Fuzz_files {
 public:
  ~Fuzz_files() {
    std::error_code ignored;
    for (const auto& [extension, path] : m_paths) std::filesystem::remove(path, ignored);
  }

  /// writes `data` to this process's file with `extension` (".dxf") and returns its path.
  const std::string& write(const std::string& extension, const std::uint8_t* data, std::size_t size) {
    std::string& path = m_paths[extension];
    if (path.empty()) {
      const char* folder = std::getenv("TMPDIR");
      path = std::string(folder && *folder ? folder : "/tmp") + "/poinsot-fuzz-" + std::to_string(::getpid()) +
             extension;
    }
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) std::abort();  // the harness cannot work: stop loudly rather than test nothing
    if (size > 0 && std::fwrite(data, 1, size, file) != size) std::abort();
    if (std::fclose(file) != 0) std::abort();
    return path;
  }

 private:
  std::map<std::string, std::string> m_paths;
};

/// returns the process's files.
inline Fuzz_files& fuzz_files() {
  static Fuzz_files files;
  return files;
}

}  // namespace poinsot::fuzz
