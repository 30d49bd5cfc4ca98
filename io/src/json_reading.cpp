#include "json_reading.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace poinsot::json_reading {

std::string type_name(const Json& value) {
  if (value.is_boolean()) return "a boolean";
  if (value.is_null()) return "null";
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_array()) return "an array";
  return "an object";
}

double read_number(const Json& value, const Location& where) {
  if (!value.is_number()) where.fail("expected a number, got " + type_name(value));
  const double number = value.get<double>();
  if (!std::isfinite(number)) where.fail("number is not finite");
  return number;
}

int read_integer(const Json& value, const Location& where) {
  const double number = read_number(value, where);
  if (number != std::floor(number) || std::abs(number) > 1e9) where.fail("expected an integer, got " + value.dump());
  return static_cast<int>(number);
}

std::string read_string(const Json& value, const Location& where) {
  if (!value.is_string()) where.fail("expected a string, got " + type_name(value));
  return value.get<std::string>();
}

bool read_boolean(const Json& value, const Location& where) {
  if (!value.is_boolean()) where.fail("expected true or false, got " + type_name(value));
  return value.get<bool>();
}

const Json& require(const Json& object, std::string_view name, const Location& where) {
  const auto it = object.find(name);
  if (it == object.end()) where.fail("missing field \"" + std::string(name) + "\"");
  return *it;
}

const Json* optional_field(const Json& object, std::string_view name) {
  const auto it = object.find(name);
  return it == object.end() ? nullptr : &*it;
}

void reject_unknown_fields(const Json& object, const std::set<std::string_view>& known, const Location& where) {
  for (auto it = object.begin(); it != object.end(); ++it)
    if (!known.count(it.key())) where.fail("unknown field \"" + it.key() + "\"");
}

void require_object(const Json& value, const std::string& what, const Location& where) {
  if (!value.is_object()) where.fail("expected " + what + ", got " + type_name(value));
}

void require_array(const Json& value, const std::string& what, const Location& where) {
  if (!value.is_array()) where.fail("expected " + what + ", got " + type_name(value));
}

std::pair<std::size_t, std::size_t> line_and_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

namespace {

/// returns nlohmann's explanation without its "[json.exception...] parse error at ...:" head.
std::string parse_reason(const Json::parse_error& error) {
  std::string message = error.what();
  const std::size_t column = message.find("column ");
  const std::size_t colon = message.find(": ", column == std::string::npos ? 0 : column);
  if (colon != std::string::npos) message = message.substr(colon + 2);
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  return message;
}

}  // namespace

std::string malformed(std::string_view text, const Json::exception& exception) {
  const auto* parse = dynamic_cast<const Json::parse_error*>(&exception);
  if (!parse) {
    std::string reason = exception.what();
    const std::size_t bracket = reason.find("] ");
    if (bracket != std::string::npos) reason = reason.substr(bracket + 2);
    return "number out of range (" + reason + ")";
  }
  const std::size_t byte = parse->byte;
  const auto [line, column] = line_and_column(text, byte > 0 ? byte - 1 : 0);
  return "malformed JSON at byte " + std::to_string(byte) + " (line " + std::to_string(line) + ", column " +
         std::to_string(column) + "): " + parse_reason(*parse);
}

std::string read_text_file(const std::string& path, const std::string& what) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw Error(path + ": is a directory, not " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open for reading");
  std::string text;
  try {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception&) {
    throw Error(path + ": cannot read");
  }
  if (in.bad()) throw Error(path + ": cannot read");
  return text;
}

}  // namespace poinsot::json_reading
