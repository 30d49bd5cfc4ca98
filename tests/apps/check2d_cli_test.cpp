// `poinsot check2d` end to end (runs POINSOT_BINARY): one JSON line per problem in input
// order, every method, stdin, SVG files; and every bad input of issue 2 gives exit status 2,
// one line on stderr naming the problem (and the line in JSON Lines), nothing on stdout and
// no output file.

#include "support/cli_test.h"

#include <gmock/gmock.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using Json = nlohmann::json;
namespace fs = std::filesystem;

const std::string data = std::string(POINSOT_DATA_DIR) + "/";

using poinsot::testing::Cli_run;
using poinsot::testing::read_text;

class Check2dCli : public poinsot::testing::Cli_test {
 protected:
  /// the files in the scratch directory other than inputs and stderr.
  std::vector<std::string> outputs() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(m_dir)) {
      const std::string name = entry.path().filename().string();
      if (name.ends_with(".svg") || name.starts_with(".")) names.push_back(name);
    }
    return names;
  }
};

TEST_F(Check2dCli, SingleProblemPrintsOneJsonLine) {
  const Cli_run result = run("check2d '" + data + "trinkle_fc.json'");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;
  const auto lines = result.lines();
  ASSERT_EQ(lines.size(), 1u);
  const Json json = Json::parse(lines[0]);
  EXPECT_EQ(json["force_closure"], true);
  EXPECT_EQ(json["marginal"], false);
  EXPECT_EQ(json["method"], "geometric");
  EXPECT_EQ(json["exact"], true);
  EXPECT_TRUE(json["quality"].contains("q_g"));
  EXPECT_EQ(json["certificate"]["kind"], "forces_through_origin");
}

TEST_F(Check2dCli, TrinkleExactEndIsMarginalWithAPush) {
  const Cli_run result = run("check2d '" + data + "trinkle_end_exact.json'");
  ASSERT_EQ(result.status, 0) << result.err;
  const Json json = Json::parse(result.lines().at(0));
  EXPECT_EQ(json["force_closure"], false);
  EXPECT_EQ(json["marginal"], true);
  EXPECT_EQ(json["certificate"]["kind"], "unresisted_push");
  EXPECT_THAT(json["certificate"]["text"].get<std::string>(), StartsWith("a push along ("));
}

TEST_F(Check2dCli, JsonLinesInInputOrderFromFileAndStdin) {
  const Cli_run from_file = run("check2d '" + data + "grasps.jsonl'");
  ASSERT_EQ(from_file.status, 0) << from_file.err;
  const auto lines = from_file.lines();
  ASSERT_GE(lines.size(), 5u);
  long previous = 0;
  for (const std::string& line : lines) {
    const Json json = Json::parse(line);
    EXPECT_GT(json["line"].get<long>(), previous);
    previous = json["line"].get<long>();
  }
  // Trinkle: a = atan(3) FC, the two exact ends marginal, a = pi/4 not in equilibrium.
  EXPECT_EQ(Json::parse(lines[0])["closure"], "force_closure");
  EXPECT_EQ(Json::parse(lines[1])["closure"], "marginal");
  EXPECT_EQ(Json::parse(lines[2])["closure"], "marginal");
  EXPECT_EQ(Json::parse(lines[3])["closure"], "not_in_equilibrium");
  const Cli_run from_stdin = run("check2d -", data + "grasps.jsonl");
  ASSERT_EQ(from_stdin.status, 0) << from_stdin.err;
  EXPECT_EQ(from_stdin.out, from_file.out);
}

TEST_F(Check2dCli, EveryMethodAndAllAgreeOnTheBundledProblems) {
  for (const std::string method : {"geometric", "lp", "rayshoot", "hull"}) {
    const Cli_run result = run("check2d --method " + method + " '" + data + "grasps.jsonl'");
    ASSERT_EQ(result.status, 0) << method << ": " << result.err;
    for (const std::string& line : result.lines()) EXPECT_EQ(Json::parse(line)["method"], method);
  }
  for (const std::string name : {"grasps.jsonl", "fixture_form_closure.json", "fixture_no_clamp.json",
                                 "fixture_rotation_free.json", "three_finger_bracket.json"}) {
    const Cli_run result = run("check2d --method all '" + data + name + "'");
    ASSERT_EQ(result.status, 0) << result.err;
    for (const std::string& line : result.lines()) {
      const Json json = Json::parse(line);
      EXPECT_EQ(json["method"], "geometric");
      EXPECT_EQ(json["agree"], true) << name << ": " << line;
      for (const char* key : {"geometric", "lp", "lp_3_3", "rayshoot", "hull"}) EXPECT_TRUE(json["methods"].contains(key));
    }
  }
}

TEST_F(Check2dCli, FixturesGetTheExpectedVerdicts) {
  auto closure_of = [&](const std::string& name) {
    const Cli_run result = run("check2d '" + data + name + "'");
    EXPECT_EQ(result.status, 0) << result.err;
    return Json::parse(result.lines().at(0))["closure"].get<std::string>();
  };
  EXPECT_EQ(closure_of("fixture_form_closure.json"), "force_closure");
  EXPECT_EQ(closure_of("fixture_rotation_free.json"), "marginal");
  EXPECT_EQ(closure_of("fixture_no_clamp.json"), "not_in_equilibrium");
  EXPECT_EQ(closure_of("three_finger_bracket.json"), "force_closure");
}

TEST_F(Check2dCli, SvgForOneProblemAndNumberedSvgsForSeveral) {
  const std::string one = (m_dir / "one.svg").string();
  Cli_run result = run("check2d '" + data + "trinkle_fc.json' --svg '" + one + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_THAT(read_text(one), StartsWith("<?xml"));
  EXPECT_THAT(read_text(one), HasSubstr("FORCE CLOSURE"));
  const std::string text = read_text(data + "grasps.jsonl");
  const std::string jsonl = file("few.jsonl", text);
  result = run("check2d '" + jsonl + "' --method hull --svg '" + (m_dir / "pic.svg").string() + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  for (const std::string& line : result.lines()) {
    const fs::path picture = m_dir / ("pic-" + std::to_string(Json::parse(line)["line"].get<long>()) + ".svg");
    EXPECT_TRUE(fs::exists(picture)) << picture;
  }
  EXPECT_FALSE(fs::exists(m_dir / "pic.svg"));
}

TEST_F(Check2dCli, ManyContactsGiveAShortCertificateAndABoundedPicture) {
  // 1 000 frictional contacts on the ellipse of SPEC 5: about a million pairs of cone edges.
  // The certificate lists at most four forces through o; the picture draws only the deciding
  // forces and Q_G's polygon, not one arrow per pair.
  std::string contacts;
  for (int i = 0; i < 1000; ++i) {
    const double t = 2.0 * 3.141592653589793 * (i + 0.5) / 1000.0;
    const double nx = -std::cos(t), ny = -2.0 * std::sin(t), length = std::hypot(nx, ny);
    contacts += (i ? "," : "") + Json{{"point", {2.0 * std::cos(t), std::sin(t)}}, {"normal", {nx / length, ny / length}}}.dump();
  }
  const std::string input = file("many.json", R"({"dimension": 2, "mu": 0.364, "origin": [0, 0], "contacts": [)" + contacts + "]}");
  const std::string picture = (m_dir / "many.svg").string();
  const Cli_run result = run("check2d '" + input + "' --svg '" + picture + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto lines = result.lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_LT(lines[0].size(), 2000u);
  const Json json = Json::parse(lines[0]);
  EXPECT_EQ(json["force_closure"], true);
  EXPECT_GT(json["quality"]["q_g"].get<double>(), 0.8);  // nearly the disc of radius 2
  EXPECT_LE(json["certificate"]["forces"].size(), 4u);
  EXPECT_EQ(json["certificate"]["sources"].size(), json["certificate"]["forces"].size());
  // Arrows: one per contact normal, deciding force and polygon vertex (the polygon of 1 000
  // evenly spread contacts has about 1 000 vertices), against a million with one per pair.
  const std::string svg = read_text(picture);
  std::size_t arrows = 0;
  for (std::size_t at = svg.find("<g><line"); at != std::string::npos; at = svg.find("<g><line", at + 1)) ++arrows;
  EXPECT_GT(arrows, 1000u);
  EXPECT_LT(arrows, 3000u);
}

struct Bad_case {
  std::string name, content, expected;
};

TEST_F(Check2dCli, EveryBadInputExitsTwoWithOneLineAndWritesNothing) {
  const std::string good =
      R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})";
  const std::string square = R"("object": {"polygon": [[0, 0], [2, 0], [2, 2], [0, 2]]})";
  const std::vector<Bad_case> cases = {
      {"malformed", R"({"dimension": 2, "mu": 0.5 "contacts": []})", "malformed JSON at byte"},
      {"missing_contacts", R"({"dimension": 2, "mu": 0.5})", "missing field \"contacts\""},
      {"missing_normal", R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0]}, {"point": [0, 2], "normal": [0, -1]}]})",
       "contacts[0]: missing field \"normal\""},
      {"string_number", R"({"dimension": 2, "mu": "0.5", "contacts": []})", "mu: expected a number, got a string"},
      {"null_coordinate",
       R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, null], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})",
       "contacts[0].point[1]: expected a number, got null"},
      {"nan", R"({"dimension": 2, "mu": NaN, "contacts": []})", "malformed JSON"},
      {"infinite",
       R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 1e400], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})",
       "number out of range"},
      {"zero_normal",
       R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 0]}, {"point": [0, 2], "normal": [0, -1]}]})",
       "contacts[0]: normal is zero"},
      {"negative_mu", R"({"dimension": 2, "mu": -0.5, "contacts": []})", "mu: mu must be >= 0"},
      {"one_contact", R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}]})",
       "at least 2 contacts, got 1"},
      {"non_simple",
       R"({"dimension": 2, "mu": 0.5, "object": {"polygon": [[0, 0], [2, 2], [2, 0], [0, 2]]}, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})",
       "object.polygon: polygon is not simple"},
      {"off_polygon",
       R"({"dimension": 2, "mu": 0.5, )" + square +
           R"(, "contacts": [{"point": [1, 0], "normal": [0, 1]}, {"point": [1, 1.5], "normal": [0, -1]}]})",
       "contacts[1]: point (1, 1.5) is off the polygon boundary"},
      {"unknown_dimension", R"({"dimension": 5, "mu": 0.5, "contacts": []})", "unknown dimension 5"},
      {"spatial",
       R"({"dimension": 3, "mu": 0.5, "contacts": [{"point": [0, 0, 0], "normal": [0, 0, 1]}, {"point": [0, 0, 2], "normal": [0, 0, -1]}]})",
       "use poinsot check3d"},
      {"empty", "\n\n", "no grasp problem"},
      {"jsonl_bad_line_3",
       good + "\n" + good + "\n" +
           R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, 0]}]})" +
           "\n" + good + "\n",
       "line 3: contacts[1]: normal is zero"},
      {"jsonl_malformed_line_2", good + "\n" + R"({"dimension": 2,)" + "\n", "line 2: malformed JSON"},
  };
  for (const Bad_case& c : cases) {
    const std::string input = file(c.name + ".json", c.content);
    const Cli_run result = run("check2d '" + input + "' --svg '" + (m_dir / (c.name + ".svg")).string() + "'");
    EXPECT_EQ(result.status, 2) << c.name << ": " << result.out << result.err;
    EXPECT_TRUE(result.out.empty()) << c.name << ": " << result.out;
    EXPECT_THAT(result.err, StartsWith("poinsot: error: ")) << c.name;
    EXPECT_THAT(result.err, HasSubstr(c.expected)) << c.name;
    EXPECT_THAT(result.err, HasSubstr(input)) << c.name << ": the message names the file";
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << c.name << ": " << result.err;
    EXPECT_TRUE(outputs().empty()) << c.name << ": an output file was written";
  }
}

TEST_F(Check2dCli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("check2d").status, 2);
  EXPECT_EQ(run("check2d '" + data + "trinkle_fc.json' --method simplex").status, 2);
  const Cli_run missing = run("check2d '" + (m_dir / "absent.json").string() + "'");
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("cannot open"));
  const Cli_run no_directory = run("check2d '" + data + "trinkle_fc.json' --svg '" + (m_dir / "nowhere" / "x.svg").string() + "'");
  EXPECT_EQ(no_directory.status, 2);
  EXPECT_TRUE(no_directory.out.empty());
  EXPECT_THAT(no_directory.err, HasSubstr("does not exist"));
}

TEST_F(Check2dCli, HelpDocumentsTheSvgNaming) {
  const Cli_run help = run("check2d --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, HasSubstr("OUT-<line>.svg"));
}

}  // namespace
