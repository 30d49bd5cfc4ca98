/// Fuzz target: DXF outlines (io/outline.h, dxflib): the input is written to a file of its
/// own and read with `read_outline_dxf`, then made into a boundary (outline_check.h).

#include "fuzz_file.h"
#include "outline_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = poinsot::fuzz::fuzz_files().write(".dxf", data, size);
  try {
    poinsot::fuzz::check_outline(poinsot::read_outline_dxf(path));
  } catch (const poinsot::Error&) {
  }
  return 0;
}
