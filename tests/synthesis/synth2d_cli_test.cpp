// `poinsot synth2d` end to end: JSON on stdout, exit statuses, SVG picture, bad shapes.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

const std::string data = std::string(POINSOT_DATA_DIR) + "/synthesis/";

struct Command_run {
  int status = -1;
  std::string out, err;
};

Command_run run(const std::string& arguments) {
  const auto err_path = std::filesystem::temp_directory_path() / ("synth2d_cli_err_" + std::to_string(::getpid()));
  Command_run result;
  FILE* pipe = ::popen((std::string(POINSOT_BINARY) + " " + arguments + " 2>" + err_path.string()).c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) result.out.append(buffer, n);
  const int raw = ::pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream err(err_path);
  std::stringstream text;
  text << err.rdbuf();
  result.err = text.str();
  return result;
}

TEST(Synth2dCli, EllipseGivesClosureLayoutsAsJsonAndAPicture) {
  const auto svg = std::filesystem::temp_directory_path() / ("synth2d_cli_" + std::to_string(::getpid()) + ".svg");
  const Command_run r = run("synth2d --ellipse 2,1 --contacts 4 --mu 0.364 --top 2 --seed 3 --steps 20 --svg " + svg.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json answer = nlohmann::json::parse(r.out);
  EXPECT_TRUE(answer["feasible"].get<bool>());
  ASSERT_GE(answer["layouts"].size(), 1u);
  const auto& best = answer["layouts"][0];
  EXPECT_EQ(best["closure"], "force_closure");
  EXPECT_EQ(best["contacts"].size(), 4u);
  EXPECT_TRUE(best["methods_agree"].get<bool>());
  EXPECT_TRUE(best["qualities"].contains("q_g"));
  EXPECT_TRUE(best["qualities"].contains("r_ball_l1"));
  EXPECT_TRUE(best["qualities"].contains("lp_mean"));
  EXPECT_EQ(answer["search"]["seed"], 3);
  std::ifstream picture(svg);
  std::stringstream text;
  text << picture.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  EXPECT_NE(text.str().find("best-layout"), std::string::npos);
  std::filesystem::remove(svg);
  // The same seed prints the same answer.
  const Command_run again = run("synth2d --ellipse 2,1 --contacts 4 --mu 0.364 --top 2 --seed 3 --steps 20");
  EXPECT_EQ(nlohmann::json::parse(again.out)["layouts"], answer["layouts"]);
}

TEST(Synth2dCli, FrictionlessDiscAnswersInfeasibleWithTheReasonAndStatusThree) {
  const Command_run r = run("synth2d --ellipse 1,1 --fixture");
  EXPECT_EQ(r.status, 3);
  const nlohmann::json answer = nlohmann::json::parse(r.out);
  EXPECT_FALSE(answer["feasible"].get<bool>());
  EXPECT_TRUE(answer["proven_impossible"].get<bool>());
  EXPECT_NE(answer["reason"].get<std::string>().find("circle"), std::string::npos);
  EXPECT_TRUE(answer["layouts"].empty());
  EXPECT_NE(r.err.find("poinsot: no layout: "), std::string::npos) << r.err;
}

TEST(Synth2dCli, FixtureOnThePolygonFile) {
  const Command_run r = run("synth2d " + data + "l_shape.dxf --fixture --steps 20 --seed 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json answer = nlohmann::json::parse(r.out);
  for (const auto& c : answer["layouts"][0]["contacts"]) EXPECT_EQ(c["mu"], 0.0);
  EXPECT_EQ(answer["layouts"][0]["methods"]["hull"]["closure"], "force_closure");
}

TEST(Synth2dCli, BadShapesExitTwoWithOneLine) {
  const auto bad = std::filesystem::temp_directory_path() / ("synth2d_bad_" + std::to_string(::getpid()) + ".json");
  std::ofstream(bad) << R"({"polygon": [[0,0],[2,2],[2,0],[0,2]]})";
  const Command_run r = run("synth2d " + bad.string() + " --contacts 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("poinsot: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not simple"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  std::filesystem::remove(bad);
  EXPECT_EQ(run("synth2d " + data + "nothing.svg --contacts 3").status, 2);
  EXPECT_EQ(run("synth2d --ellipse 2,-1 --contacts 3").status, 2);
  EXPECT_EQ(run("synth2d --contacts 3").status, 2);
  EXPECT_EQ(run("synth2d --ellipse 2,1 --contacts 3 --objective best").status, 2);
}

}  // namespace

namespace {

TEST(BenchSynth2dCli, PrintsOneRowPerCase) {
  const Command_run r = run("bench synth2d --seeds 1");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"ellipse 2x1, full schedule", "ellipse 2x1, default", "L polygon", "chevron star", "T polygon"})
    EXPECT_NE(r.out.find(std::string("| ") + name), std::string::npos) << name << "\n" << r.out;
  EXPECT_EQ(r.out.find("never"), std::string::npos) << r.out;  // every case reaches closure
}

}  // namespace
