#pragma once
/// \file grasp_json_fast.h
/// Private to io: the fast reader of one JSON Lines grasp problem (simdjson On-Demand, kept in
/// grasp_json_fast.cpp). It accepts exactly the well-formed, valid problems and reads them to
/// the same values as the reference reader (nlohmann::json and `read_problem` in
/// grasp_json.cpp); for anything else (a bad problem, and also a valid one it does not handle:
/// duplicate keys, a negative zero) it says no, and the caller reads the line with the
/// reference reader, which gives the verdict or the one-line error message. So the messages
/// stay the reference reader's, word for word.

#include <poinsot/io/grasp_json.h>

#include <cstddef>
#include <memory>
#include <string_view>

namespace poinsot::fast_json {

/// The simdjson parser and the scratch space of the lines read so far, kept between lines.
class Fast_problem_parser {
 public:
  Fast_problem_parser();
  ~Fast_problem_parser();
  Fast_problem_parser(const Fast_problem_parser&) = delete;
  Fast_problem_parser& operator=(const Fast_problem_parser&) = delete;

  /// reads `line` (one JSON object, input line `line_number`) into `problem`, reusing its
  /// storage; returns false, with `problem` unspecified, when the reference reader must read
  /// the line instead. \pre `readable_after` bytes after the line's end may be read (simdjson
  /// reads up to 64 bytes past the end; fewer makes the line be copied first).
  bool parse(std::string_view line, std::size_t readable_after, std::size_t line_number, Grasp_problem& problem);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace poinsot::fast_json
