// `poinsot check3d` end to end (runs POINSOT_BINARY): one JSON line per problem in input
// order, every method, --edges, --exact, stdin; and bad input gives exit status 2, one line
// on stderr naming the problem, and nothing on stdout.

#include "support/cli_test.h"

#include <gmock/gmock.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using Json = nlohmann::json;
namespace fs = std::filesystem;

const std::string data = std::string(POINSOT_DATA_DIR) + "/";

using poinsot::testing::Cli_run;

using Check3dCli = poinsot::testing::Cli_test;

TEST_F(Check3dCli, LiuGraspsOneLinePerProblemInOrder) {
  const Cli_run result = run("check3d '" + data + "liu_3d.jsonl'");
  ASSERT_EQ(result.status, 0) << result.err;
  const std::vector<Json> lines = result.json_lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["line"], 1);
  EXPECT_FALSE(lines[0]["force_closure"].get<bool>());
  EXPECT_EQ(lines[0]["method"], "fc1");
  EXPECT_EQ(lines[0]["certificate"]["kind"], "unresisted_wrench");
  EXPECT_TRUE(lines[1]["force_closure"].get<bool>());
  EXPECT_GT(lines[1]["quality"]["q1"].get<double>(), 0.0);
  EXPECT_EQ(lines[1]["certificate"]["kind"], "spanning_wrenches");
}

TEST_F(Check3dCli, EveryMethodAgreesOnTheBundledGrasps) {
  for (const std::string name : {"liu_3d.jsonl", "box_form_closure_3d.jsonl"}) {
    const Cli_run result = run("check3d '" + data + name + "' --method all");
    ASSERT_EQ(result.status, 0) << result.err;
    for (const Json& line : result.json_lines()) {
      EXPECT_TRUE(line["agree"].get<bool>()) << line.dump();
      for (const std::string method : {"fc1", "fc2", "rayshoot", "hull"})
        EXPECT_EQ(line["methods"][method]["force_closure"], line["force_closure"]) << method;
      if (line["force_closure"].get<bool>()) {
        EXPECT_GT(line["methods"]["hull"]["quality"]["r_ball_l1"].get<double>(), 0.0);
        EXPECT_GT(line["methods"]["fc2"]["quality"]["q2"].get<double>(), 0.0);
      }
    }
    const std::vector<Json> lines = result.json_lines();
    if (name == "box_form_closure_3d.jsonl") {
      ASSERT_EQ(lines.size(), 2u);
      EXPECT_TRUE(lines[0]["force_closure"].get<bool>());
      EXPECT_EQ(lines[1]["closure"], "not_in_equilibrium");
    }
  }
}

TEST_F(Check3dCli, EdgesFloatAndStdin) {
  // Liu's grasp at mu 0.5 (FC with m = 12): --edges overrides the file's cone_edges (another
  // pyramid, another q2); the default verdict is exact, --float is not; stdin gives the same.
  const std::string problem =
      R"({"dimension": 3, "mu": 0.5, "cone_edges": 12, "contacts": [{"point": [2, 0, 0], "normal": [1, 0, 0]},)"
      R"( {"point": [0, 1.5, 0], "normal": [0, 1, 0]}, {"point": [0, 0, 2], "normal": [0, 0, 1]},)"
      R"( {"point": [1.2, -2, 0], "normal": [0, -1, 0]}]})";
  const std::string path = file("liu.json", problem);
  const Cli_run twelve = run("check3d '" + path + "' --method fc2");
  const Cli_run three = run("check3d '" + path + "' --method fc2 --edges 3");
  ASSERT_EQ(twelve.status, 0) << twelve.err;
  ASSERT_EQ(three.status, 0) << three.err;
  EXPECT_NE(twelve.json_lines()[0]["quality"].dump(), three.json_lines()[0]["quality"].dump());
  const Cli_run rays = run("check3d - --method rayshoot", path);
  ASSERT_EQ(rays.status, 0) << rays.err;
  EXPECT_TRUE(rays.json_lines()[0]["force_closure"].get<bool>());
  EXPECT_TRUE(rays.json_lines()[0]["exact"].get<bool>());
  const Cli_run floating = run("check3d '" + path + "' --float");
  ASSERT_EQ(floating.status, 0) << floating.err;
  EXPECT_FALSE(floating.json_lines()[0]["exact"].get<bool>());
  EXPECT_TRUE(floating.json_lines()[0]["force_closure"].get<bool>());
  EXPECT_EQ(run("check3d '" + path + "' --exact").status, 2);  // the old flag is gone, not ignored
}

TEST_F(Check3dCli, SoftContacts) {
  // Two soft antipodal fingers are FC, two hard ones only marginal (SPEC 9); the model is
  // the problem's default or a contact's own.
  const std::string soft = R"({"dimension": 3, "mu": 0.5, "model": "soft", "torsion": 0.01, "contacts": [)"
                           R"({"point": [1, 0, 0], "normal": [-1, 0, 0]}, {"point": [-1, 0, 0], "normal": [1, 0, 0]}]})";
  const std::string hard = R"({"dimension": 3, "mu": 0.5, "torsion": 0.01, "contacts": [)"
                           R"({"point": [1, 0, 0], "normal": [-1, 0, 0]}, {"point": [-1, 0, 0], "normal": [1, 0, 0], "model": "hard"}]})";
  const Cli_run soft_run = run("check3d '" + file("soft.json", soft) + "' --method all");
  ASSERT_EQ(soft_run.status, 0) << soft_run.err;
  EXPECT_EQ(soft_run.json_lines()[0]["closure"], "force_closure");
  EXPECT_TRUE(soft_run.json_lines()[0]["agree"].get<bool>());
  const Cli_run hard_run = run("check3d '" + file("hard.json", hard) + "'");
  ASSERT_EQ(hard_run.status, 0) << hard_run.err;
  EXPECT_EQ(hard_run.json_lines()[0]["closure"], "marginal");
  const std::string no_torsion = R"({"dimension": 3, "mu": 0.5, "contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0], "model": "soft"},)"
                                 R"( {"point": [-1, 0, 0], "normal": [1, 0, 0]}]})";
  expect_bad_input(run("check3d '" + file("no_torsion.json", no_torsion) + "'"), "contacts[0]: a soft contact needs");
  const std::string bad_model = R"({"dimension": 3, "mu": 0.5, "model": "squishy", "contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0]},)"
                                R"( {"point": [-1, 0, 0], "normal": [1, 0, 0]}]})";
  expect_bad_input(run("check3d '" + file("bad_model.json", bad_model) + "'"), "model");
  const std::string bad_torsion = R"({"dimension": 3, "mu": 0.5, "contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0], "model": "soft", "torsion": -1},)"
                                  R"( {"point": [-1, 0, 0], "normal": [1, 0, 0]}]})";
  expect_bad_input(run("check3d '" + file("bad_torsion.json", bad_torsion) + "'"), "torsion");
}

TEST_F(Check3dCli, BadInputExitTwoOneLineNoOutput) {
  const std::string good = R"({"dimension": 3, "mu": 0.5, "contacts": [{"point": [1, 0, 0], "normal": [-1, 0, 0]},)"
                           R"( {"point": [-1, 0, 0], "normal": [1, 0, 0]}, {"point": [0, 1, 0], "normal": [0, -1, 0]}]})";
  const std::string zero_normal = R"({"dimension": 3, "mu": 0.5, "contacts": [{"point": [1, 0, 0], "normal": [0, 0, 0]},)"
                                  R"( {"point": [-1, 0, 0], "normal": [1, 0, 0]}]})";
  expect_bad_input(run("check3d '" + file("bad.jsonl", good + "\n" + zero_normal + "\n") + "'"), "line 2");
  const std::string planar = R"({"dimension": 2, "mu": 0.5, "contacts": [{"point": [1, 0], "normal": [-1, 0]},)"
                             R"( {"point": [-1, 0], "normal": [1, 0]}]})";
  expect_bad_input(run("check3d '" + file("planar.json", planar) + "'"), "check2d");
  expect_bad_input(run("check3d '" + file("good.json", good) + "' --edges 2"), "--edges");
  expect_bad_input(run("check3d '" + file("broken.json", "{\"dimension\": 3,") + "'"), "broken.json");
  expect_bad_input(run("check3d '" + (m_dir / "missing.json").string() + "'"), "missing.json");
  const Cli_run usage = run("check3d '" + file("good2.json", good) + "' --method simplex");
  EXPECT_EQ(usage.status, 2);
  EXPECT_TRUE(usage.out.empty());
}

// Smoke test of `poinsot bench fc3d` (same grasps, every method, one run): the JSON report
// lists every method, and they all agree with FC_Test_1.
TEST_F(Check3dCli, BenchFc3dSmoke) {
  const Cli_run result = run("bench fc3d --grasps 30 --contacts 4 5 --hull-grasps 5 --json");
  ASSERT_EQ(result.status, 0) << result.err;
  const std::vector<Json> lines = result.json_lines();
  ASSERT_EQ(lines.size(), 1u);
  const Json& report = lines[0];
  EXPECT_TRUE(report["all_agree"].get<bool>());
  ASSERT_EQ(report["tables"].size(), 2u);
  for (const Json& table : report["tables"]) {
    ASSERT_EQ(table["methods"].size(), 10u);
    EXPECT_EQ(table["methods"][1]["ratio_to_float_fc1"].get<double>(), 1.0);
    for (const Json& method : table["methods"]) EXPECT_GT(method["mean_microseconds"].get<double>(), 0.0);
  }
  expect_bad_input(run("bench fc3d --grasps 0"), "--grasps");
}

}  // namespace
