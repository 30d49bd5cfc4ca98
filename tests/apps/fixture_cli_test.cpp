// `poinsot fixture analyse` end to end (runs POINSOT_BINARY): the bundled layouts' reports
// (fixed fields, hand statics, the 3-2-1 datums), the report's `problem` accepted unchanged
// by check2d/check3d with the same form-closure verdict, --load and --datum, pictures, and
// bad layouts: exit status 2, one line naming the file, line and field, nothing written.

#include "support/cli_test.h"

#include <gmock/gmock.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;
namespace fs = std::filesystem;
using poinsot::testing::Cli_run;

const std::string data = std::string(POINSOT_DATA_DIR) + "/fixtures/";

class FixtureCli : public poinsot::testing::Cli_test {
 protected:
  /// returns the check2d/check3d verdict of the report's `problem`.
  Json check_problem(const Json& report) {
    const std::string path = file("problem.json", report["problem"].dump());
    const Cli_run check = run(std::string(report["dimension"] == 2 ? "check2d" : "check3d") + " '" + path + "'");
    EXPECT_EQ(check.status, 0) << check.err;
    return check.json_lines().at(0);
  }
};

TEST_F(FixtureCli, ThreeTwoOneBlockReport) {
  const Cli_run result = run("fixture analyse '" + data + "block-3-2-1.json' --datum 100,60,40");
  ASSERT_EQ(result.status, 0) << result.err;
  const Json report = result.json_lines().at(0);
  EXPECT_EQ(report["rank"], 6);
  EXPECT_TRUE(report["deterministic"].get<bool>());
  EXPECT_TRUE(report["free_motions"].empty());
  EXPECT_TRUE(report["form_closure"].get<bool>());
  EXPECT_EQ(report["layout"], "3-2-1");
  EXPECT_EQ(report["datums"][0]["locators"], Json::array({0, 1, 2}));
  EXPECT_NEAR(report["accuracy"]["worst_translation"].get<double>(), 0.01 * std::sqrt(3.0), 1e-15);
  EXPECT_GT(report["accuracy"]["d_optimality"].get<double>(), 0.0);
  EXPECT_GE(report["accuracy"]["condition_number"].get<double>(), 1.0);
  ASSERT_EQ(report["accuracy"]["datum_points"].size(), 1u);
  EXPECT_TRUE(report["clamp"]["feasible"].get<bool>());
  EXPECT_EQ(report["clamp"]["forces"].size(), 3u);
  EXPECT_EQ(report["clamp"]["reactions"].size(), 3u);  // two milling loads with gravity, and gravity
  for (const Json& per_load : report["clamp"]["reactions"]) {
    EXPECT_EQ(per_load.size(), 6u);
    for (const Json& reaction : per_load) EXPECT_GE(reaction.get<double>(), 0.0);
  }
  EXPECT_TRUE(check_problem(report)["force_closure"].get<bool>());
}

TEST_F(FixtureCli, PlateClampForceIsTheHandStaticsAndThePictureIsWritten) {
  const std::string svg = (m_dir / "plate.svg").string();
  const Cli_run result = run("fixture analyse '" + data + "plate-2d.json' --datum 100,25 --svg '" + svg + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  const Json report = result.json_lines().at(0);
  EXPECT_EQ(report["layout"], "2-1");
  EXPECT_NEAR(report["clamp"]["forces"][0].get<double>(), 500 * std::sqrt(2.0), 1e-6);
  EXPECT_TRUE(report["accuracy"]["exact"].get<bool>());
  EXPECT_EQ(check_problem(report)["force_closure"], report["form_closure"]);
  ASSERT_TRUE(fs::exists(svg));
  std::ifstream in(svg);
  const std::string picture((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(picture, HasSubstr("<svg"));
  EXPECT_THAT(picture, HasSubstr("class=\"reactions\""));
  EXPECT_THAT(picture, HasSubstr("class=\"datum_errors\""));
}

TEST_F(FixtureCli, LoadFileReplacesTheLayoutsLoads) {
  const Cli_run result = run("fixture analyse '" + data + "block-3-2-1.json' --load '" + data + "block-loads.json'");
  ASSERT_EQ(result.status, 0) << result.err;
  const Json report = result.json_lines().at(0);
  EXPECT_EQ(report["clamp"]["loads"].size(), 4u);
  EXPECT_EQ(report["clamp"]["loads"][0], "drilling + gravity");
  EXPECT_EQ(report["clamp"]["loads"][3], "gravity");
}

TEST_F(FixtureCli, UnlocatedLayoutNamesItsFreeMotionAndHasNoAccuracy) {
  const std::string layout = file("free.json", R"({"dimension": 2, "contacts": [
    {"point": [0, 0], "normal": [0, 1]}, {"point": [10, 0], "normal": [0, 1]}, {"point": [5, 5], "normal": [0, -1], "role": "clamp"}]})");
  const Cli_run result = run("fixture analyse '" + layout + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  const Json report = result.json_lines().at(0);
  EXPECT_EQ(report["rank"], 2);
  EXPECT_FALSE(report["deterministic"].get<bool>());
  ASSERT_EQ(report["free_motions"].size(), 1u);
  EXPECT_EQ(report["free_motions"][0]["kind"], "translation");
  EXPECT_THAT(report["free_motions"][0]["description"].get<std::string>(), HasSubstr("slide along (1, 0)"));
  EXPECT_TRUE(report["accuracy"].is_null());
  EXPECT_THAT(report["accuracy_note"].get<std::string>(), HasSubstr("do not fix the part"));
  EXPECT_FALSE(report["form_closure"].get<bool>());
}

TEST_F(FixtureCli, ManyLocatorsAreAnalysedWithoutTheEnumeratedAccuracy) {
  // 24 locators around a square (6 per side): located, but the tolerance box has 2^24 vertices.
  std::string contacts;
  for (int i = 0; i < 6; ++i) {
    const std::string t = std::to_string(1 + i);
    contacts += (i ? "," : "") + std::string("{\"point\": [") + t + ", 0], \"normal\": [0, 1]},{\"point\": [" + t +
                ", 8], \"normal\": [0, -1]},{\"point\": [0, " + t + "], \"normal\": [1, 0]},{\"point\": [8, " + t +
                "], \"normal\": [-1, 0]}";
  }
  const Cli_run result = run("fixture analyse '" + file("many.json", "{\"dimension\": 2, \"contacts\": [" + contacts + "]}") + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  const Json report = result.json_lines().at(0);
  EXPECT_TRUE(report["deterministic"].get<bool>());
  EXPECT_TRUE(report["form_closure"].get<bool>());
  EXPECT_TRUE(report["accuracy"].is_null());
  EXPECT_THAT(report["accuracy_note"].get<std::string>(), HasSubstr("at most 20 locators"));
}

TEST_F(FixtureCli, GravityAloneThatPullsThePartAwayHasNoClampPlan) {
  const std::string layout = file("hanging.json", R"({"dimension": 2, "contacts": [
    {"point": [0, 10], "normal": [0, -1]}, {"point": [10, 10], "normal": [0, -1]}, {"point": [0, 5], "normal": [1, 0]}],
    "gravity": {"mass": 1}})");
  const Cli_run result = run("fixture analyse '" + layout + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  const Json clamp = result.json_lines().at(0)["clamp"];
  EXPECT_FALSE(clamp["feasible"].get<bool>());
  EXPECT_EQ(clamp["unresisted_load"], 0);
  EXPECT_THAT(clamp["escape_motion"]["description"].get<std::string>(), HasSubstr("slide along (0, -1)"));
}

TEST_F(FixtureCli, BadLayoutsExitTwoNamingTheField) {
  const std::string plate = R"("dimension": 2, "contacts": [{"point": [0, 0], "normal": [0, 1]}])";
  expect_bad_input(run("fixture analyse '" + file("a.json", "{" + std::string(plate) + ", \"mu\": 0.3}") + "'"),
                   "mu: fixture contacts are frictionless");
  expect_bad_input(run("fixture analyse '" + file("b.json", R"({"dimension": 2, "contacts": [{"point": [0, 0], "normal": [0, 1], "role": "fixer"}]})") + "'"),
                   "contacts[0].role: expected \"locator\" or \"clamp\"");
  expect_bad_input(run("fixture analyse '" + file("c.json", R"({"dimension": 2, "contacts": [{"point": [0, 0], "normal": [0, 1], "role": "clamp"}]})") + "'"),
                   "no locator");
  expect_bad_input(run("fixture analyse '" + file("d.json", "{" + std::string(plate) + ", \"loads\": [{\"point\": [1, 1]}]}") + "'"),
                   "loads[0]: missing field");
  expect_bad_input(run("fixture analyse '" + file("e.json", "{" + std::string(plate) + ", \"gravity\": {\"mass\": -1}}") + "'"),
                   "gravity.mass: mass must be >= 0");
  expect_bad_input(run("fixture analyse '" + file("f.json", "{" + std::string(plate) + ", \"clamps\": []}") + "'"), "clamps");
  expect_bad_input(run("fixture analyse '" + file("g.jsonl", "{" + std::string(plate) + "}\n{\"dimension\": 4}\n") + "'"),
                   "g.jsonl: line 2: dimension");
  expect_bad_input(run("fixture analyse '" + file("h.json", "{" + std::string(plate) + "}") + "' --datum 1,2,3"), "--datum");
  expect_bad_input(run("fixture analyse '" + file("i.json", "{" + std::string(plate) + "}") + "' --tolerance -1"), "--tolerance");
  expect_bad_input(run("fixture analyse '" + data + "block-3-2-1.json' --svg '" + (m_dir / "x.svg").string() + "'"), "--svg draws 2D");
  EXPECT_FALSE(fs::exists(m_dir / "x.svg"));
  expect_bad_input(run("fixture analyse '" + file("j.json", "") + "'"), "no fixture layout");
  expect_bad_input(run("fixture analyse '" + data + "block-3-2-1.json' --out '" + (m_dir / "x.txt").string() + "'"),
                   "unknown output format '.txt'");
}

TEST_F(FixtureCli, ThreeDimensionalPictureIsAScene) {
  const std::string glb = (m_dir / "block.glb").string();
  const Cli_run result = run("fixture analyse '" + data + "block-3-2-1.json' --out '" + glb + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  ASSERT_TRUE(fs::exists(glb));
  EXPECT_GT(fs::file_size(glb), 1000u);
}

/// synth2d --fixture with roles and the D-optimality objective: its layouts carry a
/// `fixture_layout` that `fixture analyse` reads unchanged, whose (unscaled) D-optimality is
/// the objective times r_max^2, and which beats the Q_G-optimised layout's on the same budget.
TEST_F(FixtureCli, Synth2dDOptimalFixtureIsAnalysedUnchanged) {
  const std::string shape = std::string(POINSOT_DATA_DIR) + "/synthesis/l_shape.json";
  double d_optimality[2] = {0.0, 0.0};
  int k = 0;
  for (const std::string objective : {"dopt", "qg"}) {
    const Cli_run synth = run("synth2d '" + shape + "' --fixture --contacts 4 --clamps 1 --seed 1 --objective " + objective);
    ASSERT_EQ(synth.status, 0) << synth.err;
    const Json result = Json::parse(synth.out);
    const Json& layout = result["layouts"][0];
    EXPECT_EQ(layout["contacts"][3]["role"], "clamp");
    EXPECT_EQ(layout["contacts"][0]["role"], "locator");
    const Cli_run analysed = run("fixture analyse '" + file("layout.json", layout["fixture_layout"].dump()) + "'");
    ASSERT_EQ(analysed.status, 0) << analysed.err;
    const Json report = analysed.json_lines().at(0);
    EXPECT_TRUE(report["form_closure"].get<bool>());
    EXPECT_TRUE(report["deterministic"].get<bool>());
    d_optimality[k] = report["accuracy"]["d_optimality"].get<double>();
    if (objective == "dopt") {
      const double r_max = result["shape"]["r_max"].get<double>();
      EXPECT_NEAR(d_optimality[k], layout["objective"].get<double>() * r_max * r_max, 1e-9 * d_optimality[k]);
    }
    ++k;
  }
  EXPECT_GT(d_optimality[0], d_optimality[1]);
  const Cli_run without_fixture = run("synth2d '" + shape + "' --objective dopt");
  EXPECT_EQ(without_fixture.status, 2);
  EXPECT_THAT(without_fixture.err, HasSubstr("needs --fixture"));
  const Cli_run all_clamps = run("synth2d '" + shape + "' --fixture --contacts 4 --clamps 4");
  EXPECT_EQ(all_clamps.status, 2);
  EXPECT_THAT(all_clamps.err, HasSubstr("leave no locator"));
}

/// synth3d --fixture on a 50 mm cube: its best layout's `fixture_layout` is read unchanged by
/// `fixture analyse`, which finds the part located, in form closure, with one clamp.
TEST_F(FixtureCli, Synth3dFixtureIsAnalysedUnchanged) {
  std::string cube;
  for (const char* v : {"-25 -25 -25", "25 -25 -25", "25 25 -25", "-25 25 -25", "-25 -25 25", "25 -25 25", "25 25 25", "-25 25 25"})
    cube += std::string("v ") + v + "\n";
  for (const char* f : {"1 3 2", "1 4 3", "5 6 7", "5 7 8", "1 2 6", "1 6 5", "2 3 7", "2 7 6", "3 4 8", "3 8 7", "4 1 5", "4 5 8"})
    cube += std::string("f ") + f + "\n";
  const Cli_run synth = run("synth3d '" + file("cube.obj", cube) + "' --fixture --seed 1 --steps 40");
  ASSERT_EQ(synth.status, 0) << synth.err;
  const Json layout = Json::parse(synth.out)["layouts"][0];
  ASSERT_TRUE(layout.contains("fixture_layout"));
  const Cli_run analysed = run("fixture analyse '" + file("layout.json", layout["fixture_layout"].dump()) + "'");
  ASSERT_EQ(analysed.status, 0) << analysed.err;
  const Json report = analysed.json_lines().at(0);
  EXPECT_EQ(report["rank"], 6);
  EXPECT_TRUE(report["deterministic"].get<bool>());
  EXPECT_TRUE(report["form_closure"].get<bool>());
  EXPECT_EQ(report["clamps"], 1);
  EXPECT_EQ(layout["closure"], "force_closure");  // (frictionless: form closure)
}

TEST_F(FixtureCli, BenchFixtureRunsAndItsLpAgreesWithTheExactVerdict) {
  const Cli_run result = run("bench fixture --layouts 40");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_THAT(result.out, HasSubstr("2D: 40 layouts"));
  EXPECT_THAT(result.out, HasSubstr("3D: 40 layouts"));
  // Both headers end with the count of located form-closure layouts without a plan: 0.
  std::size_t at = 0, checks = 0;
  while ((at = result.out.find(" located and in form closure without one", at)) != std::string::npos) {
    EXPECT_EQ(result.out.substr(at - 2, 2), " 0") << result.out;
    ++at;
    ++checks;
  }
  EXPECT_EQ(checks, 2u);
}

}  // namespace
