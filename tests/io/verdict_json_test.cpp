// Verdict JSON lines (io/verdict_json.h): the shape of the line, only measured qualities,
// and a certificate push that reproduces the unresisted wrench exactly.

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/error.h>
#include <poinsot/io/grasp_json.h>
#include <poinsot/io/verdict_json.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace poinsot {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;

Grasp_problem problem_from(const std::string& file) {
  return read_grasp_problems(std::string(POINSOT_DATA_DIR) + "/" + file).front();
}

TEST(VerdictJson, ForceClosureLineHasTheForcesThroughO) {
  const Grasp_problem problem = problem_from("trinkle_fc.json");
  const Geometric_result result = check_geometric(problem.planar().grasp);
  Verdict_json_context context;
  context.line = 7;
  context.name = "trinkle";
  context.forces = &result.forces;
  const std::string line = verdict_json(result.verdict, problem.planar().grasp, context);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const Json json = Json::parse(line);
  EXPECT_EQ(json["name"], "trinkle");
  EXPECT_EQ(json["line"], 7);
  EXPECT_EQ(json["force_closure"], true);
  EXPECT_EQ(json["marginal"], false);
  EXPECT_EQ(json["closure"], "force_closure");
  EXPECT_EQ(json["method"], "geometric");
  EXPECT_EQ(json["exact"], true);
  EXPECT_FALSE(json.contains("tolerance"));
  ASSERT_TRUE(json["quality"].contains("q_g"));
  EXPECT_EQ(json["quality"].size(), 1u);  // only what the method measured
  const Json& certificate = json["certificate"];
  EXPECT_EQ(certificate["kind"], "forces_through_origin");
  EXPECT_EQ(certificate["origin"], Json::array({-0.75, -1.0}));
  ASSERT_EQ(certificate["forces"].size(), result.forces.size());
  ASSERT_EQ(certificate["sources"].size(), result.forces.size());
  for (std::size_t i = 0; i < result.forces.size(); ++i) {
    EXPECT_EQ(certificate["forces"][i][0].get<double>(), result.forces[i].force.x());
    EXPECT_EQ(certificate["sources"][i]["edges"][0], result.forces[i].first_edge);
  }
}

TEST(VerdictJson, MarginalLineHasTheUnresistedPush) {
  const Grasp_problem problem = problem_from("trinkle_end_exact.json");
  const Geometric_result result = check_geometric(problem.planar().grasp);
  const Json json = Json::parse(verdict_json(result.verdict, problem.planar().grasp));
  EXPECT_FALSE(json.contains("line"));
  EXPECT_FALSE(json.contains("name"));
  EXPECT_EQ(json["force_closure"], false);
  EXPECT_EQ(json["marginal"], true);
  EXPECT_TRUE(json["quality"].empty());
  const Json& certificate = json["certificate"];
  ASSERT_EQ(certificate["kind"], "unresisted_push");
  // The push read back reproduces the certificate's wrench about o.
  const Vector3 wrench(certificate["wrench"][0], certificate["wrench"][1], certificate["wrench"][2]);
  const Vector2 point(certificate["point"][0], certificate["point"][1]);
  const Vector2 direction(certificate["direction"][0], certificate["direction"][1]);
  EXPECT_NEAR(cross(point - problem.planar().grasp.origin, direction * wrench.head<2>().norm()), wrench[2], 1e-12);
  EXPECT_THAT(certificate["text"].get<std::string>(), HasSubstr("is not resisted"));
}

TEST(VerdictJson, SeveralMethodsListEachAndSayWhetherTheyAgree) {
  const Grasp_problem problem = problem_from("three_finger_bracket.json");
  const Geometric_result geometric = check_geometric(problem.planar().grasp);
  std::vector<Named_verdict> verdicts = {{"geometric", geometric.verdict},
                                         {"lp", check_lp(problem.planar().grasp)},
                                         {"hull", check_hull(problem.planar().grasp)}};
  Json json = Json::parse(verdicts_json(verdicts, problem.planar().grasp));
  EXPECT_EQ(json["method"], "geometric");
  EXPECT_EQ(json["agree"], true);
  ASSERT_EQ(json["methods"].size(), 3u);
  EXPECT_EQ(json["methods"]["lp"]["method"], "lp");
  EXPECT_EQ(json["methods"]["lp"]["exact"], false);
  EXPECT_TRUE(json["methods"]["lp"].contains("tolerance"));
  EXPECT_TRUE(json["methods"]["hull"]["quality"].contains("r_ball_l1"));
  // A contradicting verdict makes them disagree.
  verdicts[2].verdict.closure = Closure::not_in_equilibrium;
  json = Json::parse(verdicts_json(verdicts, problem.planar().grasp));
  EXPECT_EQ(json["agree"], false);
  EXPECT_THROW(verdicts_json(std::span<const Named_verdict>(), problem.planar().grasp), Error);
}

TEST(VerdictJson, SpatialLineAndMissingCertificate) {
  Grasp_3 grasp;
  grasp.origin = Vector3(0, 0, 0);
  Verdict verdict;
  verdict.method = Method::fc1;
  verdict.closure = Closure::not_in_equilibrium;
  verdict.tolerance = 1e-9;
  verdict.quality.q1 = std::numeric_limits<double>::infinity();  // not FC: not finite, left out
  Json json = Json::parse(verdict_json(verdict, grasp));
  EXPECT_EQ(json["method"], "fc1");
  EXPECT_TRUE(json["quality"].empty());
  EXPECT_EQ(json["certificate"]["kind"], "none");
  Spatial_wrench_certificate& certificate = verdict.certificate.emplace<Spatial_wrench_certificate>();
  EXPECT_EQ(Json::parse(verdict_json(verdict, grasp))["certificate"]["kind"], "none");  // an empty certificate
  Vector6 wrench;
  wrench << 0, 0, 1, 0, 0, 0;
  certificate.unresisted_wrench = wrench;
  json = Json::parse(verdict_json(verdict, grasp));
  EXPECT_EQ(json["certificate"]["kind"], "unresisted_wrench");
  EXPECT_EQ(json["certificate"]["pitch"], 0.0);
}

}  // namespace
}  // namespace poinsot
