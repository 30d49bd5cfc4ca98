// `check2d` and `check3d` with `--brief` and `--skip-bad` (issue 11), end to end: the brief
// line has the default line's line, closure and quality, line by line, for every method on
// the bundled data; with --skip-bad each bad problem is an error line in its place, with the
// message the command gives without it, the others are decided, and the exit status is 2
// after every line is written; without it one bad line stops the file with nothing printed.

#include "support/cli_test.h"

#include <gmock/gmock.h>

#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;
using poinsot::testing::Cli_run;

const std::string data = std::string(POINSOT_DATA_DIR) + "/";

class CheckBriefSkipBadCli : public poinsot::testing::Cli_test {};

void expect_brief_matches(const Cli_run& full, const Cli_run& brief, const std::string& what) {
  ASSERT_EQ(full.status, 0) << what << ": " << full.err;
  ASSERT_EQ(brief.status, 0) << what << ": " << brief.err;
  const auto full_lines = full.json_lines(), brief_lines = brief.json_lines();
  ASSERT_EQ(full_lines.size(), brief_lines.size()) << what;
  ASSERT_FALSE(full_lines.empty()) << what;
  for (std::size_t i = 0; i < full_lines.size(); ++i) {
    const Json& f = full_lines[i];
    const Json& b = brief_lines[i];
    EXPECT_EQ(b["line"], f["line"]) << what;
    EXPECT_EQ(b["closure"], f["closure"]) << what;
    EXPECT_EQ(b["quality"], f["quality"]) << what;  // the same numbers, bit for bit
    if (f.contains("agree")) {
      EXPECT_EQ(b["agree"], f["agree"]) << what;
    }
    // nothing else: no name, no certificate, no method block
    std::size_t expected = 3 + (f.contains("agree") ? 1 : 0);
    EXPECT_EQ(b.size(), expected) << what << ": " << b.dump();
    EXPECT_FALSE(b.contains("certificate")) << what;
  }
}

TEST_F(CheckBriefSkipBadCli, BriefLinesHaveTheDefaultLinesClosureAndQuality) {
  for (const std::string method : {"geometric", "lp", "rayshoot", "hull", "all"})
    for (const std::string name : {"grasps.jsonl", "three_finger_bracket.json", "fixture_no_clamp.json"}) {
      const std::string arguments = "check2d --method " + method + " '" + data + name + "'";
      expect_brief_matches(run(arguments), run(arguments + " --brief"), arguments);
    }
  for (const std::string method : {"fc1", "fc2", "rayshoot", "hull", "all"})
    for (const std::string name : {"liu_3d.jsonl", "box_form_closure_3d.jsonl"}) {
      const std::string arguments = "check3d --method " + method + " '" + data + name + "'";
      expect_brief_matches(run(arguments), run(arguments + " --brief"), arguments);
    }
}

TEST_F(CheckBriefSkipBadCli, SkipBadReportsEachBadLineInOrderAndGoesOn) {
  const std::string good =
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}, {"point": [-1, 1], "normal": [1, 0]}, {"point": [1, 1], "normal": [-1, 0]}]})";
  const std::string zero_normal =
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 0]}, {"point": [0, 2], "normal": [0, -1]}]})";
  const std::string spatial =
      R"({"dimension": 3, "mu": 0.5, "contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0]}, {"point": [-1, 0, 0], "normal": [1, 0, 0]}]})";
  // lines: 1 good, 2 malformed, 3 good, 4 blank, 5 zero normal, 6 dimension 3, 7 good
  const std::string input = file("mixed.jsonl", good + "\n" + "{\"dimension\": 2, \"mu\": tru}\n" + good + "\n\n" +
                                                    zero_normal + "\n" + spatial + "\n" + good + "\n");
  const Cli_run stopped = run("check2d '" + input + "'");
  EXPECT_EQ(stopped.status, 2);
  EXPECT_TRUE(stopped.out.empty()) << stopped.out;  // one bad line stops the whole file
  EXPECT_THAT(stopped.err, HasSubstr("mixed.jsonl: line 2: malformed JSON"));
  // Which error stops the file is as if every line were read first: a bad problem anywhere
  // before a problem of the other dimension before one that cannot be decided.
  const Cli_run later = run("check2d '" + file("later.jsonl", good + "\n" + spatial + "\n" + zero_normal + "\n") + "'");
  EXPECT_EQ(later.status, 2);
  EXPECT_TRUE(later.out.empty());
  EXPECT_THAT(later.err, HasSubstr("later.jsonl: line 3: contacts[0]: normal is zero"));

  for (const std::string brief : {"", " --brief"}) {
    const Cli_run result = run("check2d --skip-bad" + brief + " '" + input + "'");
    EXPECT_EQ(result.status, 2) << result.err;
    EXPECT_THAT(result.err, HasSubstr("3 of 6 problems are bad"));
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    const auto lines = result.json_lines();
    ASSERT_EQ(lines.size(), 6u) << result.out;
    const std::vector<long> line_numbers = {1, 2, 3, 5, 6, 7};
    for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(lines[i]["line"], line_numbers[i]) << i;
    for (const std::size_t i : {0u, 2u, 5u}) {
      EXPECT_EQ(lines[i]["closure"], "force_closure") << i;
      EXPECT_FALSE(lines[i].contains("error"));
    }
    // The error lines carry the messages the command gives without --skip-bad.
    EXPECT_EQ(lines[1].size(), 2u);
    EXPECT_THAT(lines[1]["error"].get<std::string>(), HasSubstr("mixed.jsonl: line 2: malformed JSON"));
    EXPECT_EQ(lines[1]["error"].get<std::string>() + "\n", stopped.err.substr(std::string("poinsot: error: ").size()));
    EXPECT_EQ(lines[3]["error"].get<std::string>(), input + ": line 5: contacts[0]: normal is zero");
    EXPECT_EQ(lines[4]["error"].get<std::string>(), input + ": line 6: a dimension 3 problem (use poinsot check3d)");
  }
  // Every line good: exit status 0, nothing on stderr.
  const Cli_run clean = run("check2d --skip-bad '" + data + "grasps.jsonl'");
  EXPECT_EQ(clean.status, 0) << clean.err;
  EXPECT_TRUE(clean.err.empty());
  EXPECT_EQ(clean.out, run("check2d '" + data + "grasps.jsonl'").out);
}

TEST_F(CheckBriefSkipBadCli, SkipBadInCheck3dAndWholeInputErrorsStillStop) {
  const std::string good =
      R"({"dimension": 3, "mu": 0.5, "contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0]}, {"point": [-1, 0, 0], "normal": [1, 0, 0]}]})";
  const std::string planar =
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})";
  const std::string soft_without_torsion =
      R"({"dimension": 3, "mu": 0.5, "model": "soft", "contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0]}, {"point": [-1, 0, 0], "normal": [1, 0, 0]}]})";
  const std::string input =
      file("mixed3.jsonl", good + "\n" + planar + "\n" + soft_without_torsion + "\n" + good + "\n");
  const Cli_run result = run("check3d --skip-bad --brief '" + input + "'");
  EXPECT_EQ(result.status, 2);
  const auto lines = result.json_lines();
  ASSERT_EQ(lines.size(), 4u) << result.out;
  EXPECT_EQ(lines[0]["line"], 1);
  EXPECT_TRUE(lines[0].contains("closure"));
  EXPECT_EQ(lines[1]["error"], input + ": line 2: a dimension 2 problem (use poinsot check2d)");
  EXPECT_THAT(lines[2]["error"].get<std::string>(),
              HasSubstr(": line 3: contacts[0]: a soft contact needs \"torsion\""));
  EXPECT_EQ(lines[3]["line"], 4);
  const Cli_run stopped = run("check3d '" + input + "'");
  EXPECT_EQ(stopped.status, 2);
  EXPECT_TRUE(stopped.out.empty());
  // A NUL byte anywhere stops the input, even after a bad line and with --skip-bad (JSON Lines
  // are checked for it as they are read).
  const std::string nul_text =
      good + "\n" + planar + "\n" + good + "\n" + good.substr(0, 10) + std::string(1, '\0') + "\n";
  const std::string with_nul = file("nul.jsonl", nul_text);
  for (const std::string options : {"", "--skip-bad "}) {
    const Cli_run nul = run("check3d " + options + "'" + with_nul + "'");
    EXPECT_EQ(nul.status, 2);
    EXPECT_TRUE(nul.out.empty()) << nul.out;
    EXPECT_THAT(nul.err, HasSubstr("nul.jsonl: NUL byte at byte " + std::to_string(nul_text.find('\0') + 1) +
                                   " (line 4, column 11)"));
  }
  // The input as a whole: not JSON Lines (a malformed first line), empty.
  for (const std::string& text : {std::string("{\"dimension\": 3,\n") + good + "\n", std::string("\n\n")}) {
    const Cli_run whole = run("check3d --skip-bad '" + file("whole.jsonl", text) + "'");
    EXPECT_EQ(whole.status, 2);
    EXPECT_TRUE(whole.out.empty()) << whole.out;
  }
}

TEST_F(CheckBriefSkipBadCli, ManyLinesAreDecidedInOrderAsTheReferenceReaderWould) {
  // 3000 lines over the fast path (mapped above 1 MB): in order, the same as line by line.
  std::string text;
  const std::string line =
      std::string(R"({"dimension": 2, "mu": 0.3, "comment": ")") + std::string(300, 'x') +
      R"(", "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}, {"point": [-1, 1], "normal": [1, 0]}]})";
  for (int i = 0; i < 3000; ++i) text += line + "\n";
  const Cli_run result = run("check2d --brief '" + file("many.jsonl", text) + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto lines = result.json_lines();
  ASSERT_EQ(lines.size(), 3000u);
  const Json one = run("check2d --brief '" + file("one.jsonl", line + "\n") + "'").json_lines().at(0);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i]["line"], i + 1);
    EXPECT_EQ(lines[i]["closure"], one["closure"]);
    EXPECT_EQ(lines[i]["quality"], one["quality"]);
  }
}

}  // namespace
