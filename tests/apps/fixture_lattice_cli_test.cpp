// `poinsot fixture lattice` end to end (runs POINSOT_BINARY): the L-shape's fixtures, every
// `problem` accepted unchanged by check2d as force closure, --top, the SVG, and bad input:
// exit status 2, one line, nothing printed or written.

#include "support/cli_test.h"

#include <gmock/gmock.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using Json = nlohmann::json;
using poinsot::testing::Cli_run;

const std::string data = std::string(POINSOT_DATA_DIR) + "/";

class FixtureLatticeCli : public poinsot::testing::Cli_test {
 protected:
  void expect_bad_input(const Cli_run& run, const std::string& message) {
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_THAT(run.err, StartsWith("poinsot: error: "));
    EXPECT_THAT(run.err, HasSubstr(message));
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  }
};

TEST_F(FixtureLatticeCli, LShapeFixturesAreFormClosureForCheck2d) {
  const std::string svg = file("best.svg", "");
  std::filesystem::remove(svg);
  const Cli_run result =
      run("fixture lattice '" + data + "synthesis/l_shape.json' --pitch 1 --radius 0.2 --plate 6,6 --svg '" + svg + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  const Json report = result.json_lines().at(0);
  ASSERT_GT(report["count"].get<int>(), 0);
  EXPECT_EQ(report["fixtures"].size(), report["count"].get<std::size_t>());
  const Json& best = report["fixtures"][0];
  EXPECT_EQ(best["locators"].size(), 3u);
  EXPECT_EQ(best["contacts"].size(), 4u);
  EXPECT_EQ(best["contacts"][3]["role"], "clamp");
  EXPECT_GE(best["placements"].get<long long>(), 1);
  // the fields are a contract (the fixtures are written as text, not through a JSON document)
  auto keys = [](const Json& object) {
    std::vector<std::string> names;
    for (auto it = object.begin(); it != object.end(); ++it) names.push_back(it.key());
    return names;
  };
  using Names = std::vector<std::string>;
  EXPECT_EQ(keys(best), (Names{"clamp", "contacts", "locators", "placements", "pose", "problem", "quality"}));
  EXPECT_EQ(keys(best["clamp"]), (Names{"base", "center", "direction", "extension"}));
  EXPECT_EQ(keys(best["contacts"][0]), (Names{"edge", "edge_parameter", "normal", "point", "role"}));
  EXPECT_EQ(keys(best["pose"]), (Names{"rotation", "translation"}));
  EXPECT_EQ(keys(best["problem"]), (Names{"contacts", "dimension", "mu", "object", "origin", "r_max"}));
  EXPECT_EQ(best["problem"]["contacts"].size(), 4u);
  EXPECT_EQ(keys(report), (Names{"clamp_stroke", "count", "fixtures", "pitch", "plate", "polygon", "quality_measure",
                                 "radius", "reported", "shape", "statistics"}));
  EXPECT_EQ(std::count(result.out.begin(), result.out.end(), '\n'), 1);  // one JSON document, one line
  for (std::size_t k = 0; k < std::min<std::size_t>(5, report["fixtures"].size()); ++k) {
    const std::string path = file("problem.json", report["fixtures"][k]["problem"].dump());
    const Cli_run check = run("check2d '" + path + "'");
    ASSERT_EQ(check.status, 0) << check.err;
    EXPECT_EQ(check.json_lines().at(0)["force_closure"], true);
  }
  EXPECT_THAT(poinsot::testing::read_text(svg), HasSubstr("<svg"));

  const Cli_run top = run("fixture lattice '" + data + "synthesis/l_shape.json' --pitch 1 --radius 0.2 --plate 6,6 --top 2");
  ASSERT_EQ(top.status, 0) << top.err;
  const Json top_report = top.json_lines().at(0);
  EXPECT_EQ(top_report["count"], report["count"]);
  ASSERT_EQ(top_report["fixtures"].size(), 2u);
  EXPECT_EQ(top_report["fixtures"][0]["quality"], best["quality"]);
}

TEST_F(FixtureLatticeCli, BadInputExitsTwoWithOneLine) {
  const std::string shape = data + "synthesis/l_shape.json";
  expect_bad_input(run("fixture lattice '" + shape + "' --pitch 0 --radius 0.1"), "--pitch");
  expect_bad_input(run("fixture lattice '" + shape + "' --pitch 1 --radius -1"), "--radius");
  expect_bad_input(run("fixture lattice '" + shape + "' --pitch 1 --radius 0.1 --plate 3"), "--plate");
  expect_bad_input(run("fixture lattice '" + shape + "' --pitch 1 --radius 0.1 --plate 3.5,4"), "--plate");
  expect_bad_input(run("fixture lattice '" + data + "synthesis/stadium.dxf' --pitch 1 --radius 0.1"), "polygon");
  expect_bad_input(run("fixture lattice '" + file("bad.json", "{\"polygon\": [[0,0],[1,1],[1,0],[0,1]]}") +
                       "' --pitch 1 --radius 0.1"),
                   "bad.json");
  const std::string svg = (std::filesystem::path(file("x", "")).parent_path() / "missing" / "out.svg").string();
  expect_bad_input(run("fixture lattice '" + shape + "' --pitch 1 --radius 0.1 --svg '" + svg + "'"), "out.svg");
}

}  // namespace

namespace {

// `poinsot bench lattice` on a 6 x 6 plate (seconds; the README's table is the 20 x 20 run): one
// row per bundled polygon and pitch, and its count for the L-shape at pitch 1 is the one
// `fixture lattice` reports for the same options (the bench's r = 0.2 pitch, stroke = pitch).
TEST_F(FixtureLatticeCli, BenchRunsEveryPolygonAndAgreesWithTheCommand) {
  const Cli_run bench = run("bench lattice --data '" + data + "' --plate 6");
  ASSERT_EQ(bench.status, 0) << bench.err;
  EXPECT_EQ(std::count(bench.out.begin(), bench.out.end(), '\n'), 12) << bench.out;  // title, header, 10 rows
  const Cli_run command = run("fixture lattice '" + data + "synthesis/l_shape.json' --pitch 1 --radius 0.2 --plate 6,6 --top 1");
  ASSERT_EQ(command.status, 0) << command.err;
  const int count = command.json_lines().at(0)["count"].get<int>();
  std::istringstream rows(bench.out);
  std::string line;
  bool seen = false;
  while (std::getline(rows, line)) {
    std::istringstream fields(line);
    std::string name, plate;
    double edges = 0, pitch = 0;
    int fixtures = -1;
    if (!(fields >> name >> edges >> pitch >> plate >> fixtures)) continue;
    EXPECT_EQ(plate, "6x6p") << line;
    if (name == "synthesis/l_shape.json" && pitch == 1.0) {
      EXPECT_EQ(fixtures, count);
      seen = true;
    }
  }
  EXPECT_TRUE(seen) << bench.out;
}

}  // namespace
