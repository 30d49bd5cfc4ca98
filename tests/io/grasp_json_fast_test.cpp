// The fast JSON Lines reader (simdjson, io/src/grasp_json_fast.cpp) against the reference
// reader (nlohmann::json, `Json_parser::reference`): the same problems, bit for bit, on the
// bundled data and on generated lines in every form the format allows (any field order,
// integer and exponent tokens, escapes, comments, contact models, polygons); the same one-line
// messages on every bad line; and a bad line does not stop the reader.

#include <poinsot/geometry/error.h>
#include <poinsot/io/grasp_json.h>
#include <poinsot/io/json_text.h>

#include "support/grasp_problem_difference.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace poinsot {
namespace {

const std::string data = std::string(POINSOT_DATA_DIR) + "/";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// What a reader gives for each line: the problem, or the error message.
struct Outcome {
  std::vector<Grasp_problem> problems;
  std::vector<std::string> errors;  ///< "" where the line gave a problem
  std::size_t reference_lines = 0;
};

Outcome read_each(const std::string& text, Json_parser parser) {
  Outcome outcome;
  Grasp_problem_reader reader(text, "t.jsonl", parser);
  for (;;) {
    Grasp_problem problem;
    try {
      if (!reader.next(problem)) break;
      outcome.problems.push_back(problem);
      outcome.errors.emplace_back();
    } catch (const Error& error) {
      outcome.problems.emplace_back();
      outcome.errors.emplace_back(error.what());
    }
  }
  outcome.reference_lines = reader.reference_lines();
  return outcome;
}

/// expects the fast and the reference readers to agree on every line of `text`; returns how
/// many valid problems the fast reader handed to the reference reader (bad lines always go
/// there, for the message).
std::size_t expect_same(const std::string& text, const std::string& what) {
  const Outcome fast = read_each(text, Json_parser::fast), reference = read_each(text, Json_parser::reference);
  EXPECT_EQ(fast.errors.size(), reference.errors.size()) << what;
  for (std::size_t i = 0; i < std::min(fast.errors.size(), reference.errors.size()); ++i) {
    EXPECT_EQ(fast.errors[i], reference.errors[i]) << what << ", entry " << i;
    if (fast.errors[i].empty() && reference.errors[i].empty()) {
      EXPECT_EQ(problem_difference(fast.problems[i], reference.problems[i]), "") << what << ", entry " << i;
    }
  }
  const auto bad = static_cast<std::size_t>(
      std::count_if(fast.errors.begin(), fast.errors.end(), [](const std::string& error) { return !error.empty(); }));
  return fast.reference_lines - bad;
}

TEST(GraspJsonFast, BundledFilesReadTheSameWithBothParsers) {
  for (const auto& entry : std::filesystem::directory_iterator(data)) {
    const std::string path = entry.path().string();
    if (!path.ends_with(".json") && !path.ends_with(".jsonl")) continue;
    const std::string text = read_file(path);
    expect_same(text, path);
    if (path.ends_with(".jsonl")) {
      // JSON Lines are read by simdjson, not handed over.
      EXPECT_EQ(read_each(text, Json_parser::fast).reference_lines, 0u) << path;
    }
  }
}

TEST(GraspJsonFast, GeneratedLinesInEveryFormReadTheSameAndBySimdjson) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  std::uniform_int_distribution<int> coin(0, 1), small(-5, 5);
  // a number in one of the token forms: shortest digits, an integer, an exponent, 17 digits
  auto number = [&](double value) {
    switch (random() % 4) {
      case 0: {
        std::string text;
        append_json_number(text, value);
        return text;
      }
      case 1:
        return std::to_string(small(random));
      case 2: {
        char text[40];
        std::snprintf(text, sizeof text, "%.6E", value);
        return std::string(text);
      }
      default: {
        char text[40];
        std::snprintf(text, sizeof text, "%.17g", value);
        return std::string(text);
      }
    }
  };
  std::string text;
  for (int line = 0; line < 2000; ++line) {
    const bool spatial = coin(random);
    const int dimension = spatial ? 3 : 2;
    auto vector = [&](bool nonzero) {
      std::string v = "[";
      for (int i = 0; i < dimension; ++i)
        v += (i ? ", " : "") + number(nonzero && i == 0 ? 1.0 + std::abs(uniform(random)) : uniform(random));
      return v + "]";
    };
    std::vector<std::string> fields = {R"("dimension": )" + std::string(spatial ? "3" : "2")};
    if (coin(random))
      fields.push_back(R"("mu": )" + number(std::abs(uniform(random))));
    else
      fields.push_back(R"("mu": 0.25)");
    if (coin(random)) fields.push_back(R"("name": "grasp \")" + std::to_string(line) + R"(\" \u00e9\n")");
    if (coin(random)) fields.push_back(R"("comment": {"a": [1, 2.5e3, null, true, "x"], "a": {"b": []}})");
    if (coin(random)) fields.push_back(R"("origin": )" + vector(false));
    if (coin(random)) fields.push_back(R"("r_max": )" + number(1.0 + std::abs(uniform(random))));
    if (spatial) {
      if (coin(random)) fields.push_back(R"("cone_edges": )" + std::to_string(3 + random() % 20));
      if (coin(random)) fields.push_back(R"("cone_phase": )" + number(uniform(random)));
      if (coin(random)) fields.push_back(R"("model": "soft", "torsion": 0.01)");
    }
    std::string contacts = "[";
    const int count = 2 + static_cast<int>(random() % 5);
    for (int i = 0; i < count; ++i) {
      std::string contact = R"({"normal": )" + vector(true) + R"(, "point": )" + vector(false);
      if (coin(random)) contact += R"(, "mu": )" + number(std::abs(uniform(random)));
      if (spatial && coin(random)) contact += R"(, "model": "hard")";
      contacts += (i ? ", " : "") + contact + "}";
    }
    fields.push_back(R"("contacts": )" + contacts + "]");
    std::shuffle(fields.begin() + 1, fields.end(), random);
    if (coin(random)) std::swap(fields.front(), fields.back());
    std::string object = "{";
    for (std::size_t i = 0; i < fields.size(); ++i) object += (i ? ", " : "") + fields[i];
    text += object + "}" + (coin(random) ? "\r\n" : "\n");
    if (line % 97 == 0) text += "\n   \n";  // blank lines are skipped
  }
  // A polygon problem (the contacts on its boundary).
  text += R"({"dimension": 2, "mu": 0.3, "object": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]}, )"
          R"("contacts": [{"point": [1, 0], "normal": [0, 1]}, {"point": [3, 2], "normal": [0, -1]}, )"
          R"({"point": [0, 1], "normal": [1, 0]}, {"point": [4, 1.5], "normal": [-1, 0]}]})";  // no final newline
  EXPECT_EQ(expect_same(text, "generated"), 0u);
  // Most lines are valid (an integer token may make a zero normal or a negative mu: bad lines).
  const Outcome fast = read_each(text, Json_parser::fast);
  EXPECT_GT(std::count(fast.errors.begin(), fast.errors.end(), std::string()), 1200);
}

TEST(GraspJsonFast, NumbersOfMoreThanNineteenDigitsReadAsTheReferenceReaderReadsThem) {
  // Found by fuzz_grasp_json (issue 11; fuzz/corpus/grasp_json/found-simdjson-long-number.jsonl):
  // Debian's simdjson read this 73-digit mu as 3.6e-55; such numbers go to the reference
  // reader, which rounds them correctly (0.3639702342662024, as strtod)
  const std::string mu = "0.3639702342662023777777777777777777777777777777777777777777777777777777774";
  const std::string line = R"({"dimension": 2, "mu": )" + mu +
                           R"(, "contacts": [{"point": [0, 1], "normal": [1, 0]}, {"point": [2, 1], "normal": [-1, 0]}]})";
  EXPECT_EQ(expect_same(line + "\n" + line + "\n", "long mu"), 2u);
  const Outcome fast = read_each(line, Json_parser::fast);
  ASSERT_EQ(fast.errors, std::vector<std::string>{""});
  EXPECT_EQ(fast.problems[0].planar().grasp.contacts[0].mu, std::strtod(mu.c_str(), nullptr));
  // 19 digits stay on the fast path, and read the same
  EXPECT_EQ(expect_same(R"({"dimension": 2, "mu": 0.3639702342662023777, "contacts": [{"point": [0, 1], "normal": [1, 0]}, {"point": [2, 1], "normal": [-1, 0]}]})",
                        "19 digits"),
            0u);
}

TEST(GraspJsonFast, SignificantDigitsAreBoundedByLengthAndCountedOnlyForLongTokens) {
  // The fast reader bounds a number's significant digits by its length less a sign, a leading
  // zero and its point, and counts them only when that bound passes 19: every number below
  // reads as the reference reader reads it, on the fast path when it has at most 19
  // significant digits, else on the reference path (one line each).
  const auto line = [](const std::string& mu) {
    return R"({"dimension": 2, "mu": )" + mu +
           R"(, "contacts": [{"point": [0, 1], "normal": [1, 0]}, {"point": [2, 1], "normal": [-1, 0]}]})" + "\n";
  };
  // fast: 17 digits in 20 characters, 15 digits behind 19 leading zeros, exponents, 19 digits
  EXPECT_EQ(expect_same(line("0.17288094687622507") + line("0.000000000000000000172880946876225") +
                            line("1.2345678901234567e+300") + line("0.0000000000000000000000000000") +
                            line("1234567890123456789") + line("1.234567890123456789E-3"),
                        "short numbers"),
            0u);
  // reference: 20 significant digits, in the integer part, across the point, after zeros
  EXPECT_EQ(expect_same(line("12345678901234567890") + line("1234567890.1234567890") +
                            line("0.00012345678901234567890") + line("12345678901234567890e-10"),
                        "long numbers"),
            4u);
  // and in a point coordinate (negative: the sign is not a digit), twice (one line alone is
  // one JSON object, read by the reference reader as a whole)
  const std::string coordinates =
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [-0.17288094687622507, 1], "normal": [1, 0]}, {"point": [2, -1.0000000000000000001], "normal": [-1, 0]}]})"
      "\n";
  EXPECT_EQ(expect_same(coordinates + coordinates, "coordinates"), 2u);
}

TEST(GraspJsonFast, EscapedKeysGoToTheReferenceReaderAndReadTheSame) {
  // The fast reader compares keys as written: a key spelt with escapes is read by the
  // reference reader (one line each here), to the same problem; a bad one to the same message.
  const std::string text =
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"po\u0069nt": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})"
      "\n"
      R"({"dim\u0065nsion": 2, "mu": 0.5, "\u006fbject": {"polyg\u006fn": [[-1, 0], [1, 0], [1, 2], [-1, 2]]}, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})"
      "\n"
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"poin\u0074x": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})"
      "\n";
  EXPECT_EQ(expect_same(text, "escaped keys"), 2u);
  const Outcome fast = read_each(text, Json_parser::fast);
  ASSERT_EQ(fast.errors.size(), 3u);
  EXPECT_EQ(fast.errors[0], "");
  EXPECT_EQ(fast.errors[1], "");
  EXPECT_THAT(fast.errors[2], ::testing::HasSubstr("pointx"));
}

TEST(GraspJsonFast, BadLinesGiveTheReferenceMessagesWordForWord) {
  const std::string good =
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})";
  const std::string two = R"([{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}])";
  const std::string two_3d =
      R"([{"point": [1, 0, 0], "normal": [1, 0, 0]}, {"point": [0, 1, 0], "normal": [0, 1, 0]}])";
  const std::vector<std::string> bad = {
      "[1, 2]",
      "{",
      R"({"dimension": 2, "mu": 0.5, "contacts": )" + two + "} trailing",
      R"({"dimension": 2, "mu": 0.5, "contacts": )" + two + ",}",
      R"({"dimension": 2, "mu": tru, "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": NaN, "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": Infinity, "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 01, "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 1e999, "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 0.5, "comment": [1e999], "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 0.5, "comment": "bad \x escape", "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 0.5, "name": "\ud800", "contacts": )" + two + "}",
      "{\"dimension\": 2, \"mu\": 0.5, \"name\": \"\xff\xfe\", \"contacts\": " + two + "}",
      "{\"dimension\": 2, \"mu\": 0.5, \"name\": \"tab\tinside\", \"contacts\": " + two + "}",
      R"({"dimension": 4, "mu": 0.5, "contacts": )" + two + "}",
      R"({"dimension": "2", "mu": 0.5, "contacts": )" + two + "}",
      R"({"mu": 0.5, "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 0.5})",
      R"({"dimension": 2, "mu": -0.5, "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 0.5, "r_max": 0, "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 0.5, "origin": [0], "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 0.5, "orgin": [0, 0], "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 0.5, "cone_edges": 8, "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 0]}, {"point": [0, 2], "normal": [0, -1]}]})",
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}]})",
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2, 3], "normal": [0, -1]}]})",
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1], "model": "soft"}, {"point": [0, 2], "normal": [0, -1]}]})",
      R"({"dimension": 2, "contacts": )" + two + "}",
      R"({"dimension": 2, "mu": 0.5, "object": {"polygon": [[0, 0], [2, 2], [2, 0], [0, 2]]}, "contacts": )" + two +
          "}",
      R"({"dimension": 2, "mu": 0.5, "object": {"polygon": [[0, 0], [2, 0], [2, 2], [0, 2]], "holes": []}, "contacts": )" +
          two + "}",
      R"({"dimension": 2, "mu": 0.5, "object": {"polygon": [[0, 0], [2, 0], [2, 2], [0, 2]]}, "contacts": [{"point": [1, 0], "normal": [0, 1]}, {"point": [1, 1], "normal": [0, -1]}]})",
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 0], "normal": [0, -1]}]})",
      R"({"dimension": 3, "mu": 0.4, "cone_edges": 2, "contacts": )" + two_3d + "}",
      R"({"dimension": 3, "mu": 0.4, "cone_edges": 4.5, "contacts": )" + two_3d + "}",
      R"({"dimension": 3, "mu": 0.4, "model": "soft", "contacts": )" + two_3d + "}",
      R"({"dimension": 3, "mu": 0.4, "model": "squishy", "torsion": 0.1, "contacts": )" + two_3d + "}",
      R"({"dimension": 3, "mu": 0.4, "torsion": -1, "contacts": )" + two_3d + "}",
      R"({"dimension": 3, "mu": 0.4, "object": {}, "contacts": )" + two_3d + "}",
      R"({"dimension": 3, "mu": 0.4, "contacts": [{"point": [1, 0], "normal": [1, 0, 0]}, {"point": [0, 1, 0], "normal": [0, 1, 0]}]})",
      R"({"dimension": 2, "mu": 0.5, "mu": 0.7, "contacts": )" + two + "}",  // valid: the last duplicate wins
      R"({"dimension": 2, "mu": -0, "contacts": )" + two + "}",              // valid: +0
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [-0.0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})",
      R"({"dimension": 2, "mu": 0.5, "r_max": 100000000000000000000000, "contacts": )" + two + "}",  // valid
      "\xef\xbb\xbf" + good,  // a byte order mark at the start of a line
  };
  std::string text = good + "\n";
  for (const std::string& line : bad) text += line + "\n" + good + "\n";
  const Outcome fast = read_each(text, Json_parser::fast);
  expect_same(text, "bad lines");
  // The good lines in between were read, each at its own line number.
  for (std::size_t i = 0; i < fast.errors.size(); i += 2) {
    EXPECT_EQ(fast.errors[i], "") << i;
    EXPECT_EQ(fast.problems[i].line, i + 1);
  }
  // Each bad line's message names its line.
  for (std::size_t i = 1; i < fast.errors.size(); i += 2)
    if (!fast.errors[i].empty()) {
      EXPECT_THAT(fast.errors[i], ::testing::StartsWith("t.jsonl: line " + std::to_string(i + 1) + ": "));
    }
}

TEST(GraspJsonFast, ANulByteIsFoundWhereverItIsAndWinsOverABadLine) {
  const std::string good =
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})";
  for (const std::string& text : {good + "\n" + good + "\n\n" + std::string(1, '\0') + "\n",
                                  good + "\n{\"dimension\": 2}\n" + good + "x" + std::string(1, '\0') + "\n",
                                  std::string(1, '\0') + good, good + std::string(1, '\0')}) {
    const std::size_t at = text.find('\0');
    for (const Json_parser parser : {Json_parser::fast, Json_parser::reference}) {
      std::string message;
      try {
        parse_grasp_problems(text, "n.jsonl", parser);
      } catch (const Grasp_input_error& error) {
        message = error.what();
      }
      EXPECT_THAT(message, ::testing::StartsWith("n.jsonl: NUL byte at byte " + std::to_string(at + 1) + " (line "))
          << text;
    }
  }
}

TEST(GraspJsonFast, ParseGraspProblemsGivesTheSameWithBothParsers) {
  const std::string text = read_file(data + "liu_3d.jsonl") + read_file(data + "box_form_closure_3d.jsonl");
  const auto fast = parse_grasp_problems(text, "x.jsonl", Json_parser::fast);
  const auto reference = parse_grasp_problems(text, "x.jsonl", Json_parser::reference);
  ASSERT_EQ(fast.size(), reference.size());
  ASSERT_GE(fast.size(), 4u);
  for (std::size_t i = 0; i < fast.size(); ++i) EXPECT_EQ(problem_difference(fast[i], reference[i]), "") << i;
}

TEST(GraspJsonFast, BigFilesAreMappedAndReadTheSame) {
  // Over 1 MB a file is mapped rather than read; its last line has no padding after it.
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("poinsot_grasp_json_fast_" + std::to_string(::getpid()) + ".jsonl");
  std::string text;
  const std::string line =
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})";
  while (text.size() < (3u << 20)) text += line + "\n";
  text.resize(text.size() - 1);  // no newline at the end
  std::ofstream(path, std::ios::binary) << text;
  Grasp_problem_reader reader = Grasp_problem_reader::open(path.string());
  std::size_t count = 0;
  for (Grasp_problem problem; reader.next(problem);) {
    ++count;
    ASSERT_EQ(problem.line, count);
    ASSERT_EQ(problem.planar().grasp.contacts.size(), 2u);
  }
  EXPECT_EQ(count, (text.size() + 1) / (line.size() + 1));
  EXPECT_EQ(reader.reference_lines(), 0u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace poinsot
