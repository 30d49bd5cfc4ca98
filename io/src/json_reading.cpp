#include "json_reading.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <sys/stat.h>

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

/// returns everything left in `file`: in one read of its size when it is a regular file, in
/// growing blocks otherwise (a pipe, a terminal). Check `std::ferror` afterwards.
std::string read_stream(std::FILE* file) {
  std::string text;
  std::size_t block = 65536;
  struct stat status {};
  if (::fstat(::fileno(file), &status) == 0 && S_ISREG(status.st_mode) && status.st_size > 0) {
    const long position = std::ftell(file);
    const auto size = static_cast<std::size_t>(status.st_size) - static_cast<std::size_t>(position > 0 ? position : 0);
    // Room for the check of the end below and for a parser's padding: no copy afterwards.
    text.reserve(size + block + 256);
    text.resize(size);
    text.resize(std::fread(text.data(), 1, size, file));
    if (text.size() < size) return text;
  }
  for (;;) {  // the rest: a file that grew, or a stream of unknown length (in growing blocks)
    const std::size_t used = text.size();
    text.resize(used + block);
    const std::size_t got = std::fread(text.data() + used, 1, block, file);
    text.resize(used + got);
    if (got < block) break;
    block = std::max(block, used);
  }
  return text;
}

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
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw Error(path + ": cannot open for reading");
  std::string text;
  try {
    text = read_stream(file);
  } catch (const std::exception&) {
    std::fclose(file);
    throw Error(path + ": cannot read");
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) throw Error(path + ": cannot read");
  return text;
}

std::string read_standard_input() {
  std::string text;
  try {
    text = read_stream(stdin);
  } catch (const std::exception&) {
    throw Error("<stdin>: cannot read");
  }
  if (std::ferror(stdin)) throw Error("<stdin>: cannot read");
  return text;
}

std::vector<Json_document> json_documents(std::string_view text, const std::string& source, const std::string& what) {
  const std::string prefix = source + ": ";
  auto is_blank = [](std::string_view part) { return part.find_first_not_of(" \t\r\n\f\v") == std::string_view::npos; };
  if (is_blank(text)) throw Error(prefix + what + " (the input is empty)");
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const auto [line, column] = line_and_column(text, nul);
    throw Error(prefix + "NUL byte at byte " + std::to_string(nul + 1) + " (line " + std::to_string(line) + ", column " +
                std::to_string(column) + ")");
  }
  try {
    Json document = Json::parse(text.begin(), text.end());
    const std::size_t first = text.find_first_not_of(" \t\r\n\f\v");
    std::vector<Json_document> documents;
    documents.push_back({line_and_column(text, first).first, prefix, std::move(document)});
    return documents;
  } catch (const Json::exception& whole_error) {
    std::vector<std::pair<std::size_t, std::string_view>> lines;
    std::size_t start = 0, number = 1;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      const std::string_view line = text.substr(start, end - start);
      if (!is_blank(line)) lines.emplace_back(number, line);
      start = end + 1;
      ++number;
    }
    if (lines.empty() || !Json::accept(lines.front().second.begin(), lines.front().second.end()))
      throw Error(prefix + malformed(text, whole_error));
    std::vector<Json_document> documents;
    for (const auto& [line_number, line] : lines) {
      std::string line_prefix = prefix + "line " + std::to_string(line_number) + ": ";
      try {
        documents.push_back({line_number, line_prefix, Json::parse(line.begin(), line.end())});
      } catch (const Json::exception& error) {
        throw Error(line_prefix + malformed(line, error));
      }
    }
    return documents;
  }
}

}  // namespace poinsot::json_reading
