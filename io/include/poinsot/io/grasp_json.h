#pragma once
/// \file grasp_json.h
/// Reading grasp problems from JSON (issue 2 and 4 formats; SPEC 1 conventions).
///
/// A problem is one JSON object:
///
///   {"dimension": 2, "mu": 0.364, "origin": [x, y], "r_max": r,
///    "object": {"polygon": [[x, y], ...]},
///    "contacts": [{"point": [x, y], "normal": [nx, ny], "mu": 0.5}, ...]}
///
///   {"dimension": 3, "mu": 0.4, "cone_edges": 12, "cone_phase": 0.0,
///    "model": "soft", "torsion": 0.005,
///    "contacts": [{"point": [x, y, z], "normal": [nx, ny, nz], "model": "hard"}, ...]}
///
/// Required: `dimension` (2 or 3) and `contacts` (at least 2, each with `point` and inward
/// `normal`, any non-zero length). `mu` (>= 0) is required at the top level unless every
/// contact gives its own `mu`, which overrides the top-level value. Optional: `origin` (the
/// reference point `o`; default the polygon's area centroid, else the contact centroid),
/// `r_max` (> 0; default SPEC 1), `name` (a string echoed in the output), `comment` (ignored),
/// 2D only `object.polygon` (a simple polygon, either orientation; every contact must then lie
/// on its boundary), 3D only `cone_edges` (pyramid edges `m`, integer >= 3), `cone_phase`
/// (radians) and the contact model (SPEC 9): `model` ("hard", the default, or "soft") and
/// `torsion` (the soft contact's torsional friction `gamma`, a length > 0 in the problem's
/// units, required for a soft contact), at the top level as the default for every contact
/// and in a contact for that contact. Any other field is rejected, so that a misspelt field is not silently ignored.
///
/// An input is either one such object (it may span many lines) or JSON Lines: one object per
/// line, blank lines skipped. Bad input throws `Error` with a one-line message naming the
/// source, the line (JSON Lines) and the element, with JSON-path names and 0-based indices:
/// "grasps.jsonl: line 3: contacts[1]: normal is zero",
/// "grasp.json: malformed JSON at byte 41 (line 2, column 7): ...".

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/friction_cone.h>
#include <poinsot/geometry/grasp.h>
#include <poinsot/geometry/polygon.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace poinsot {

/// A planar problem (`"dimension": 2`).
struct Planar_problem {
  Grasp_2 grasp;
  std::optional<Polygon_2> polygon;  ///< the object outline, if given
};

/// A spatial problem (`"dimension": 3`).
struct Spatial_problem {
  Grasp_3 grasp;
  /// the friction pyramid: `cone_edges` and `cone_phase` when given, the defaults otherwise
  /// (a command-line `--edges` may still override them)
  Cone_options_3 cone;
};

/// One grasp problem read from JSON, with every field resolved (`make_grasp`).
struct Grasp_problem {
  std::size_t line = 1;     ///< 1-based line of the input where the problem's object starts
  std::string name;         ///< the optional `name` field, empty if absent
  std::variant<Planar_problem, Spatial_problem> content;

  /// returns 2 or 3.
  [[nodiscard]] int dimension() const;
  /// returns the planar problem; throws `Error` naming the line for a spatial one.
  [[nodiscard]] const Planar_problem& planar() const;
  /// returns the spatial problem; throws `Error` naming the line for a planar one.
  [[nodiscard]] const Spatial_problem& spatial() const;
};

/// Which JSON parser reads JSON Lines problems.
enum class Json_parser {
  fast,       ///< simdjson On-Demand, with the reference parser for any line it does not accept
  reference,  ///< nlohmann::json only (the reader of earlier versions; for comparisons)
};

/// Bad input that is the whole input's rather than one problem's: a NUL byte. JSON Lines are
/// checked for it as they are read, so `Grasp_problem_reader::next` throws it where it finds
/// the byte (or instead of a bad problem's error, when the byte comes later): it stops the
/// input even where bad problems are skipped, and no problem of the input may be used then.
class Grasp_input_error : public Error {
 public:
  using Error::Error;
};

/// Reads the problems of one input (one JSON object, or JSON Lines) one at a time, in input
/// order, so that a file of millions of grasps is not held as problems all at once. A JSON
/// Lines file is read at the speed of the core: simdjson reads each line, and only a line it
/// does not accept (a bad problem, or an unusual but valid one) goes through nlohmann::json,
/// which gives the verdict or the error message: the results and the messages are the same
/// with either parser (`Json_parser::reference`).
class Grasp_problem_reader {
 public:
  /// takes the whole input `text`; `source` names it in messages (a file name, "<stdin>").
  /// Throws `Error` for what is wrong with the input as a whole (empty, not JSON and not JSON
  /// Lines, a NUL byte: in JSON Lines `next` finds that one), with the messages of
  /// `parse_grasp_problems`.
  Grasp_problem_reader(std::string text, std::string source, Json_parser parser = Json_parser::fast);
  /// reads the file at `path`, or standard input when `path` is "-" (source "<stdin>").
  /// Throws `Error` when it cannot be read, and as the constructor above.
  [[nodiscard]] static Grasp_problem_reader open(const std::string& path, Json_parser parser = Json_parser::fast);
  ~Grasp_problem_reader();
  Grasp_problem_reader(Grasp_problem_reader&&) noexcept;
  Grasp_problem_reader& operator=(Grasp_problem_reader&&) noexcept;

  /// reads the next problem into `problem` (reusing its storage) and returns true; false at
  /// the end of the input. Throws `Error` for a bad problem, naming the source, the line and
  /// the element; the next call then goes on with the problem after it. Throws
  /// `Grasp_input_error` for a NUL byte in the input (at or after the line being read).
  bool next(Grasp_problem& problem);
  /// returns the 1-based input line of the problem last read or rejected by `next`.
  [[nodiscard]] std::size_t line() const;
  /// returns how many JSON lines so far were read by nlohmann::json rather than simdjson (bad
  /// problems, unusual ones; every line with `Json_parser::reference`; 0 for one object).
  [[nodiscard]] std::size_t reference_lines() const;
  /// returns the length of the input in bytes.
  [[nodiscard]] std::size_t input_size() const;
  /// returns the name of the input in messages.
  [[nodiscard]] const std::string& source() const;

 private:
  struct Impl;
  explicit Grasp_problem_reader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> m_impl;
};

/// parses `text` (one JSON object, or JSON Lines) into its problems in input order. `source`
/// names the input in error messages (a file name, or "<stdin>"). Throws `Error` on the first
/// bad problem (see the file comment) and when there is no problem at all.
std::vector<Grasp_problem> parse_grasp_problems(std::string_view text, const std::string& source,
                                                Json_parser parser = Json_parser::fast);

/// reads and parses the file at `path`, or standard input when `path` is "-". Throws `Error`
/// when the file cannot be read, and as `parse_grasp_problems`.
std::vector<Grasp_problem> read_grasp_problems(const std::string& path);

}  // namespace poinsot
