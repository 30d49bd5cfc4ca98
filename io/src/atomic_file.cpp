#include <poinsot/geometry/error.h>
#include <poinsot/io/atomic_file.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace poinsot {

void write_file_atomically(const std::string& path, std::string_view content) {
  const std::filesystem::path target(path);
  std::filesystem::path temporary = target;
  temporary.replace_filename("." + target.filename().string() + ".tmp" + std::to_string(getpid()));
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::remove(temporary.c_str());
      throw Error(path + ": write failed");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, target, error);
  if (error) {
    std::remove(temporary.c_str());
    throw Error(path + ": cannot write (" + error.message() + ")");
  }
}

}  // namespace poinsot
