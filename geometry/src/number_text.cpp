#include <poinsot/geometry/number_text.h>

#include <charconv>

namespace poinsot {

std::string short_number(double value) {
  // std::to_chars with a precision is printf's "%.4g" in the C locale, digit for digit,
  // without printf's format parsing and locale (a verdict line has several such numbers).
  char buffer[32];
  const char* end = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 4).ptr;
  return std::string(buffer, static_cast<std::size_t>(end - buffer));
}

}  // namespace poinsot
