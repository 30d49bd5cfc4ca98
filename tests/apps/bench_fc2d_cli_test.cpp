// `poinsot bench fc2d` smoke test (runs POINSOT_BINARY): the JSON report lists every method
// on the same seeded grasps, they all agree, and the same seed gives the same grasps.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace {

using Json = nlohmann::json;

std::string run(const std::string& arguments, int& status) {
  const std::string command = std::string("'") + POINSOT_BINARY + "' " + arguments + " 2>/dev/null";
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int raw = ::pclose(pipe);
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

TEST(BenchFc2dCli, EveryMethodDecidesTheSameGraspsAndAgrees) {
  int status = -1;
  const Json report = Json::parse(run("bench fc2d --grasps 150 --seed 7 --json", status));
  ASSERT_EQ(status, 0);
  EXPECT_EQ(report["grasps"], 150);
  EXPECT_EQ(report["contacts"], 4);
  ASSERT_EQ(report["methods"].size(), 8u);
  EXPECT_EQ(report["methods"][3]["method"], "geometric, verdict only");
  const long fc = report["methods"][0]["fc"];
  EXPECT_GT(fc, 0);
  EXPECT_LT(fc, 150);
  for (const Json& method : report["methods"]) {
    EXPECT_EQ(method["grasps"], 150);
    EXPECT_EQ(method["fc"], fc) << method["method"];
    EXPECT_EQ(method["disagreements_with_geometric"], 0) << method["method"];
    EXPECT_GT(method["mean_microseconds"].get<double>(), 0.0);
  }
  EXPECT_EQ(report["methods"][0]["ratio_to_geometric"], 1.0);
  EXPECT_EQ(report["methods"][1]["method"], "geometric + Q_G");
  EXPECT_EQ(report["methods"][1]["ratio_to_geometric_with_q_g"], 1.0);
  EXPECT_EQ(report["all_agree"], true);
  // Same seed, same grasps: the same FC count.
  const Json again = Json::parse(run("bench fc2d --grasps 150 --seed 7 --json", status));
  EXPECT_EQ(again["methods"][0]["fc"], fc);
}

TEST(BenchFc2dCli, RectangleFixturesAgreeAndNeedMoreThanTheStaticFilter) {
  int status = -1;
  const Json report = Json::parse(run("bench fc2d --object rectangle --grasps 120 --seed 3 --json", status));
  ASSERT_EQ(status, 0);
  EXPECT_EQ(report["object"], "rectangle 4 x 2");
  EXPECT_EQ(report["all_agree"], true);
  const Json& stages = report["geometric_decided_by_percent"];
  const double static_filter = stages["static_filter"], intervals = stages["intervals"], exact = stages["exact"];
  EXPECT_NEAR(static_filter + intervals + exact, 100.0, 1e-9);
  EXPECT_GT(intervals + exact, 10.0);  // opposite faces: exactly parallel cone edges
  const Json ellipse = Json::parse(run("bench fc2d --grasps 120 --seed 3 --json", status));
  EXPECT_EQ(ellipse["geometric_decided_by_percent"]["static_filter"], 100.0);
}

TEST(BenchFc2dCli, TableAndBadArguments) {
  int status = -1;
  const std::string table = run("bench fc2d --grasps 20", status);
  EXPECT_EQ(status, 0);
  for (const char* method : {"geometric", "geometric + Q_G", "lp 3.2", "lp 3.3", "rayshoot", "hull", "x geometric", "x geom+Q_G"})
    EXPECT_NE(table.find(method), std::string::npos) << method;
  run("bench fc2d --grasps 0", status);
  EXPECT_EQ(status, 2);
  run("bench fc2d --object box", status);
  EXPECT_EQ(status, 2);
}

}  // namespace
