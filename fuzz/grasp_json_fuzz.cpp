/// Fuzz target: grasp problems, one JSON object or JSON Lines, 2D and 3D (io/grasp_json.h).
/// Every input is read to its end by both parsers (simdjson with the nlohmann fallback, and
/// nlohmann alone); a crash, a sanitizer report, an exception other than `poinsot::Error`,
/// or any disagreement between the two (a problem against an error, different messages,
/// different values) stops the run.

#include <poinsot/geometry/error.h>
#include <poinsot/io/grasp_json.h>

#include "../tests/support/grasp_problem_difference.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using namespace poinsot;

/// What a reader gives for each entry: the problem, or the error message.
struct Outcome {
  std::vector<Grasp_problem> problems;
  std::vector<std::string> errors;  ///< "" where the entry gave a problem
};

Outcome read_each(const std::string& text, Json_parser parser) {
  Outcome outcome;
  try {
    Grasp_problem_reader reader(text, "fuzz.jsonl", parser);
    for (;;) {
      Grasp_problem problem;
      try {
        if (!reader.next(problem)) break;
        outcome.problems.push_back(problem);
        outcome.errors.emplace_back();
      } catch (const Grasp_input_error& error) {
        outcome.problems.emplace_back();
        outcome.errors.emplace_back(error.what());
        break;  // the whole input is refused: no later entry may be read
      } catch (const Error& error) {
        outcome.problems.emplace_back();
        outcome.errors.emplace_back(error.what());
      }
    }
  } catch (const Error& error) {
    outcome.problems.emplace_back();
    outcome.errors.emplace_back(error.what());
  }
  return outcome;
}

[[noreturn]] void disagree(const char* what, std::size_t entry, const std::string& fast, const std::string& reference) {
  std::fprintf(stderr, "fast and reference readers disagree (%s) at entry %zu:\n  fast:      %s\n  reference: %s\n",
               what, entry, fast.c_str(), reference.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const Outcome fast = read_each(text, Json_parser::fast);
  const Outcome reference = read_each(text, Json_parser::reference);
  if (fast.errors.size() != reference.errors.size())
    disagree("entry count", 0, std::to_string(fast.errors.size()), std::to_string(reference.errors.size()));
  for (std::size_t i = 0; i < fast.errors.size(); ++i) {
    if (fast.errors[i] != reference.errors[i]) disagree("message", i, fast.errors[i], reference.errors[i]);
    if (fast.errors[i].empty()) {
      const std::string difference = problem_difference(fast.problems[i], reference.problems[i]);
      if (!difference.empty()) disagree("value", i, difference, "");
    }
  }
  return 0;
}
