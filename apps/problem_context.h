#pragma once
/// \file problem_context.h
/// Errors raised while deciding one problem of an input file name the file and the line, like
/// the parser's ("grasps.jsonl: line 3: lp: r_max must be finite and positive").

#include <poinsot/geometry/error.h>

#include <string>

namespace poinsot::apps {

/// rethrows the exception being handled with "SOURCE: line LINE: " in front of its message,
/// keeping its type (`Solver_failure` stays one). \pre called inside a catch block.
[[noreturn]] inline void rethrow_at(const std::string& source, std::size_t line) {
  const std::string prefix = source + ": line " + std::to_string(line) + ": ";
  try {
    throw;
  } catch (const Solver_failure& failure) {
    throw Solver_failure(prefix + failure.what());
  } catch (const Error& error) {
    throw Error(prefix + error.what());
  }
}

}  // namespace poinsot::apps
