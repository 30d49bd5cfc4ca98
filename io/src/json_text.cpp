#include <poinsot/io/json_text.h>

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <cstring>

namespace poinsot {

char* write_json_number(char* p, double value) {
  if (!std::isfinite(value)) {
    std::memcpy(p, "null", 4);
    return p + 4;
  }
  if (std::signbit(value)) {
    *p++ = '-';
    value = -value;
  }
  if (value == 0.0) {
    std::memcpy(p, "0.0", 3);
    return p + 3;
  }
  // The shortest round-trip digits in scientific form, "d.ddde-XX" (or "de+XX").
  char scientific[32];
  const char* end = std::to_chars(scientific, scientific + sizeof scientific, value, std::chars_format::scientific).ptr;
  char digits[20];
  int k = 0;  // the number of significant digits
  const char* s = scientific;
  for (; s < end && *s != 'e'; ++s)
    if (*s != '.') digits[k++] = *s;
  int exponent = 0;  // value = d.ddd * 10^exponent
  std::from_chars(s + 1 + (s[1] == '+' ? 1 : 0), end, exponent);
  // nlohmann::json's layout (detail::dtoa_impl::format_buffer, min_exp = -4, max_exp = 15):
  // n is the position of the decimal point relative to the first digit.
  const int n = exponent + 1;
  constexpr int min_exp = -4, max_exp = 15;
  if (k <= n && n <= max_exp) {  // digits[000].0
    std::memcpy(p, digits, static_cast<std::size_t>(k));
    p += k;
    for (int i = k; i < n; ++i) *p++ = '0';
    *p++ = '.';
    *p++ = '0';
  } else if (0 < n && n <= max_exp) {  // dig.its
    std::memcpy(p, digits, static_cast<std::size_t>(n));
    p += n;
    *p++ = '.';
    std::memcpy(p, digits + n, static_cast<std::size_t>(k - n));
    p += k - n;
  } else if (min_exp < n && n <= 0) {  // 0.[000]digits
    *p++ = '0';
    *p++ = '.';
    for (int i = 0; i < -n; ++i) *p++ = '0';
    std::memcpy(p, digits, static_cast<std::size_t>(k));
    p += k;
  } else {  // d.igitse+XX
    *p++ = digits[0];
    if (k > 1) {
      *p++ = '.';
      std::memcpy(p, digits + 1, static_cast<std::size_t>(k - 1));
      p += k - 1;
    }
    *p++ = 'e';
    int e = n - 1;
    *p++ = e < 0 ? '-' : '+';
    if (e < 0) e = -e;
    if (e < 10) {
      *p++ = '0';
      *p++ = static_cast<char>('0' + e);
    } else if (e < 100) {
      *p++ = static_cast<char>('0' + e / 10);
      *p++ = static_cast<char>('0' + e % 10);
    } else {
      *p++ = static_cast<char>('0' + e / 100);
      *p++ = static_cast<char>('0' + e / 10 % 10);
      *p++ = static_cast<char>('0' + e % 10);
    }
  }
  return p;
}

void append_json_number(std::string& out, double value) {
  char buffer[json_number_size];
  out.append(buffer, static_cast<std::size_t>(write_json_number(buffer, value) - buffer));
}

void append_json_string(std::string& out, std::string_view text) {
  // Printable ASCII without quote or backslash is copied as it is; anything else (escapes,
  // UTF-8, invalid bytes) goes through nlohmann::json, whose escaping earlier versions printed.
  bool plain = true;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x80 || c == '"' || c == '\\') {
      plain = false;
      break;
    }
  }
  if (plain) {
    out += '"';
    out.append(text);
    out += '"';
    return;
  }
  out += nlohmann::json(std::string(text)).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace poinsot
