// `poinsot grasp` end to end: the JSON fields the README fixes, every grasp's `problem`
// decided again by `poinsot check3d` unchanged with the same verdict, the glTF scene written,
// exit 3 with counts when nothing is found, and bad options exit 2 with one line.

#include "support/cli_test.h"

#include <gmock/gmock.h>

#include <filesystem>
#include <string>

namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;

/// a 50 mm cube centred at the origin, as OBJ text
const char* cube_obj =
    "v -25 -25 -25\nv 25 -25 -25\nv 25 25 -25\nv -25 25 -25\nv -25 -25 25\nv 25 -25 25\nv 25 25 25\nv -25 25 25\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

class GraspCli : public poinsot::testing::Cli_test {};

TEST_F(GraspCli, GraspsCarryACheckableProblemAndTheFixedFields) {
  const std::string cube = file("cube.obj", cube_obj);
  const std::string scene = (m_dir / "grasps.glb").string();
  const poinsot::testing::Cli_run result =
      run("grasp '" + cube + "' --hand parallel-jaw --postures 24 --top 2 --seed 3 --out '" + scene + "'");
  ASSERT_EQ(result.status, 0) << result.err;
  const Json document = Json::parse(result.out);
  EXPECT_EQ(document["units"]["length"], "mm");
  for (const char* key : {"postures", "invalid", "closings", "scored", "force_closure", "fc_share", "rays_cast", "seconds"})
    EXPECT_TRUE(document["summary"].contains(key)) << key;
  ASSERT_FALSE(document["grasps"].empty());
  for (const Json& grasp : document["grasps"]) {
    for (const char* key : {"problem", "closure", "quality", "palm", "dofs", "links"}) EXPECT_TRUE(grasp.contains(key)) << key;
    EXPECT_EQ(grasp["palm"]["quaternion"].size(), 4u);
    EXPECT_TRUE(grasp["quality"].contains("q1"));
    EXPECT_TRUE(grasp["quality"].contains("r_ball_l1"));
    for (const Json& link : grasp["links"]) {
      EXPECT_TRUE(link.contains("name"));
      EXPECT_TRUE(link["shape"].contains("type"));
      ASSERT_EQ(link["transform"].size(), 4u);
      EXPECT_EQ(link["transform"][3], Json::array({0.0, 0.0, 0.0, 1.0}));
    }
    // the problem is what check3d reads, unchanged, and it decides the same
    const std::string problem = file("problem.json", grasp["problem"].dump());
    const poinsot::testing::Cli_run check = run("check3d '" + problem + "'");
    ASSERT_EQ(check.status, 0) << check.err;
    const Json verdict = Json::parse(check.out);
    EXPECT_EQ(verdict["closure"], grasp["closure"]);
    EXPECT_DOUBLE_EQ(verdict["quality"]["q1"].get<double>(), grasp["quality"]["q1"].get<double>());
  }
  EXPECT_GT(std::filesystem::file_size(scene), 1000u);
}

TEST_F(GraspCli, NothingFoundIsExitThreeWithCounts) {
  // a 400 mm cube is wider than the parallel jaw's 80 mm stroke: no closing touches with both pads
  std::string big = cube_obj;
  for (std::size_t at = 0; (at = big.find("25", at)) != std::string::npos; at += 3) big.replace(at, 2, "200");
  const poinsot::testing::Cli_run result = run("grasp '" + file("big.obj", big) + "' --hand parallel-jaw --postures 8");
  EXPECT_EQ(result.status, 3) << result.err;
  const Json document = Json::parse(result.out);
  EXPECT_TRUE(document["grasps"].empty());
  EXPECT_EQ(document["summary"]["postures"], 8);
  EXPECT_THAT(result.err, HasSubstr("no force-closure grasp found"));
}

TEST_F(GraspCli, BadOptionsAndFilesExitTwoWithOneLine) {
  const std::string cube = file("cube.obj", cube_obj);
  const std::pair<std::string, std::string> cases[] = {
      {"--hand nosuch", "nosuch"},
      {"--hand barrett --units inch", "--units: 'inch' is not mm, cm or m"},
      {"--hand barrett --table up", "--table: 'up' is not a number or 'lowest'"},
      {"--hand barrett --objective q9", "--objective"},
      {"--hand barrett --top 0", "--top"},
      {"--hand barrett --out picture.txt", "unknown output format"},
      {"--hand barrett --obstacle '" + (m_dir / "missing.obj").string() + "'", "missing.obj"},
  };
  for (const auto& [arguments, message] : cases) {
    const poinsot::testing::Cli_run result = run("grasp '" + cube + "' " + arguments);
    EXPECT_EQ(result.status, 2) << arguments;
    EXPECT_EQ(result.out, "") << arguments;
    EXPECT_THAT(result.err, HasSubstr(message)) << arguments;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  }
}

}  // namespace
