#include <poinsot/geometry/number_text.h>

#include <cstdio>

namespace poinsot {

std::string short_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

}  // namespace poinsot
