#pragma once
/// \file problem_context.h
/// What check2d and check3d share around deciding the problems of one input file: errors
/// raised while deciding a problem name the file and the line, like the parser's
/// ("grasps.jsonl: line 3: lp: r_max must be finite and positive"); with `--skip-bad` a bad
/// problem becomes a JSON error line in the output instead of stopping the file; the output is
/// written in one go at the end (nothing at all when the file is rejected).

#include <poinsot/geometry/error.h>
#include <poinsot/io/json_text.h>

#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>

#include <sys/mman.h>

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

/// returns the name of an input in messages: "<stdin>" for "-".
inline std::string source_name(const std::string& file) { return file == "-" ? std::string("<stdin>") : file; }

/// The bad problems of a file read with `--skip-bad`: each is reported in the output, in input
/// order, as {"line": N, "error": "the one-line message"}, and the file goes on.
class Skipped_problems {
 public:
  /// appends the error line of the problem at input line `line` to `output`.
  void add(std::string& output, std::size_t line, const std::string& message) {
    output += "{\"line\":";
    output += std::to_string(line);
    output += ",\"error\":";
    append_json_string(output, message);
    output += "}\n";
    ++m_count;
  }
  [[nodiscard]] std::size_t count() const { return m_count; }

  /// returns the exit status after the output is written: 0 when no problem was bad, else 2
  /// with one line on stderr saying how many were.
  int status(const std::string& source, std::size_t problems) const {
    if (m_count == 0) return 0;
    std::cerr << "poinsot: error: " << source << ": " << m_count << " of " << problems
              << " problems are bad (reported on stdout as \"error\" lines)\n";
    return 2;
  }

 private:
  std::size_t m_count = 0;
};

/// reserves `bytes` in `output` (nothing is touched yet) and asks the kernel for huge pages
/// there: an output of hundreds of megabytes otherwise takes a page fault every 4 KB, which
/// costs more than writing the lines on a virtual machine.
inline void reserve_output(std::string& output, std::size_t bytes) {
  output.reserve(bytes);
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(output.data()) + huge - 1) & ~(huge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(output.data()) + output.capacity()) & ~(huge - 1);
  if (end > begin)
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // a hint: failure is harmless
}

/// writes `output` to standard output in one piece (main checks that the write succeeded).
inline void write_output(const std::string& output) {
  std::cout.flush();
  std::fwrite(output.data(), 1, output.size(), stdout);
}

}  // namespace poinsot::apps
