#pragma once
/// \file json_reading.h
/// Private to io: reading JSON input with one-line errors that name the source and the JSON
/// path of the bad element ("hand.json: chains[0].joints[1].dh.alpha: expected a number, got
/// a string"). Shared by the grasp problem reader (grasp_json.cpp) and the hand reader
/// (hand_json.cpp), so that every input file reports its problems the same way.

#include <poinsot/geometry/error.h>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <utility>

namespace poinsot::json_reading {

using Json = nlohmann::json;

/// names a JSON type for messages ("a number", "an array", ...).
std::string type_name(const Json& value);

/// Where in the input a value is, for messages: "grasps.jsonl: line 3: contacts[1].normal".
class Location {
 public:
  /// `prefix` is "source: " or "source: line N: "; `path` the JSON path inside the document.
  Location(std::string prefix, std::string path) : m_prefix(std::move(prefix)), m_path(std::move(path)) {}
  [[nodiscard]] Location field(std::string_view name) const {
    return {m_prefix, m_path.empty() ? std::string(name) : m_path + "." + std::string(name)};
  }
  [[nodiscard]] Location index(std::size_t i) const { return {m_prefix, m_path + "[" + std::to_string(i) + "]"}; }
  /// throws `Error("PREFIX" "PATH: " problem)`.
  [[noreturn]] void fail(const std::string& problem) const {
    throw Error(m_prefix + (m_path.empty() ? "" : m_path + ": ") + problem);
  }
  [[nodiscard]] const std::string& prefix() const { return m_prefix; }
  [[nodiscard]] const std::string& path() const { return m_path; }

 private:
  std::string m_prefix;
  std::string m_path;
};

/// returns a finite number; fails on another type or a non-finite value.
double read_number(const Json& value, const Location& where);

/// returns an integer (a number with no fractional part, |n| <= 1e9).
int read_integer(const Json& value, const Location& where);

/// returns a string; fails on another type.
std::string read_string(const Json& value, const Location& where);

/// returns a boolean; fails on another type.
bool read_boolean(const Json& value, const Location& where);

/// returns an array of exactly `dimension` finite numbers as a vector.
template <int dimension>
Eigen::Matrix<double, dimension, 1> read_vector(const Json& value, const Location& where) {
  if (!value.is_array())
    where.fail("expected an array of " + std::to_string(dimension) + " numbers, got " + type_name(value));
  if (value.size() != static_cast<std::size_t>(dimension))
    where.fail("expected " + std::to_string(dimension) + " coordinates, got " + std::to_string(value.size()));
  Eigen::Matrix<double, dimension, 1> vector;
  for (int i = 0; i < dimension; ++i)
    vector[i] = read_number(value[static_cast<std::size_t>(i)], where.index(static_cast<std::size_t>(i)));
  return vector;
}

/// returns the field `name` of `object`; fails with "missing field" when it is absent.
const Json& require(const Json& object, std::string_view name, const Location& where);

/// returns the field `name` of `object`, or nullptr.
const Json* optional_field(const Json& object, std::string_view name);

/// fails on the first field of `object` that is not in `known` (a misspelt field must not be
/// silently ignored).
void reject_unknown_fields(const Json& object, const std::set<std::string_view>& known, const Location& where);

/// fails unless `value` is an object (`what` names the expected content: "a link object").
void require_object(const Json& value, const std::string& what, const Location& where);

/// fails unless `value` is an array.
void require_array(const Json& value, const std::string& what, const Location& where);

/// returns the 1-based line and column of byte offset `byte` (0-based) in `text`.
std::pair<std::size_t, std::size_t> line_and_column(std::string_view text, std::size_t byte);

/// describes a parse error of `text` ("malformed JSON at byte 41 (line 2, column 7): ..."),
/// or a number too large for a double (nlohmann's out_of_range, which has no position).
std::string malformed(std::string_view text, const Json::exception& exception);

/// returns the whole content of the file at `path`; throws `Error` naming the path when it
/// is missing, a directory, or cannot be read (`what` names the expected content in the
/// directory message: "a grasp problem file").
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace poinsot::json_reading
