/// Fuzz target: SVG outlines (io/outline.h, tinyxml2): `parse_outline_svg` on the input, then
/// a boundary (outline_check.h).

#include "outline_check.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    poinsot::fuzz::check_outline(
        poinsot::parse_outline_svg(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.svg"));
  } catch (const poinsot::Error&) {
  }
  return 0;
}
