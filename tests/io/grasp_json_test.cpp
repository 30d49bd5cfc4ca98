// Grasp problems from JSON and JSON Lines (io/grasp_json.h): fields resolved as SPEC 1 says,
// both dimensions, and every kind of bad input rejected with one line naming the source, the
// line (JSON Lines) and the element.

#include <poinsot/geometry/error.h>
#include <poinsot/io/grasp_json.h>

#include "support/error_message.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace poinsot {
namespace {

using ::testing::HasSubstr;

const std::string data = std::string(POINSOT_DATA_DIR) + "/";

using poinsot::testing::error_of;

std::string parse_error(const std::string& text, const std::string& source = "test.json") {
  return error_of([&] { parse_grasp_problems(text, source); });
}

/// a valid planar problem with `fields` spliced in after "dimension".
std::string planar(const std::string& contacts, const std::string& fields = R"("mu": 0.5)") {
  return R"({"dimension": 2, )" + fields + R"(, "contacts": )" + contacts + "}";
}

const std::string two_contacts = R"([{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}])";

TEST(GraspJson, PlanarProblemWithPolygonResolvesOriginAndRmaxFromTheObject) {
  const auto problems = read_grasp_problems(data + "trinkle_fc.json");
  ASSERT_EQ(problems.size(), 1u);
  const Grasp_problem& problem = problems.front();
  EXPECT_EQ(problem.dimension(), 2);
  EXPECT_EQ(problem.line, 1u);
  EXPECT_THAT(problem.name, HasSubstr("Trinkle"));
  ASSERT_TRUE(problem.planar().polygon.has_value());
  EXPECT_EQ(problem.planar().polygon->size(), 4u);
  ASSERT_EQ(problem.planar().grasp.contacts.size(), 4u);
  // o defaults to the rectangle's area centroid, r_max to its farthest vertex.
  EXPECT_DOUBLE_EQ(problem.planar().grasp.origin.x(), -0.75);
  EXPECT_DOUBLE_EQ(problem.planar().grasp.origin.y(), -1.0);
  EXPECT_DOUBLE_EQ(problem.planar().grasp.r_max, std::hypot(0.75, 1.0));
  // Normals are kept exactly as given (not normalised): the exact test needs the doubles.
  EXPECT_EQ(problem.planar().grasp.contacts[3].normal, Vector2(-1, -3));
  for (const Contact_2& contact : problem.planar().grasp.contacts) EXPECT_EQ(contact.mu, 0.0);
}

TEST(GraspJson, ExplicitOriginRmaxAndPerContactMuOverride) {
  const auto problems = parse_grasp_problems(
      R"({"dimension": 2, "mu": 0.25, "origin": [1, 2], "r_max": 3.5, "contacts": [)"
      R"({"point": [0, 0], "normal": [0, 2]}, {"point": [0, 4], "normal": [0, -1], "mu": 0.75}]})",
      "inline");
  ASSERT_EQ(problems.size(), 1u);
  const Grasp_2& grasp = problems[0].planar().grasp;
  EXPECT_EQ(grasp.origin, Vector2(1, 2));
  EXPECT_EQ(grasp.r_max, 3.5);
  EXPECT_EQ(grasp.contacts[0].mu, 0.25);
  EXPECT_EQ(grasp.contacts[1].mu, 0.75);
  EXPECT_FALSE(problems[0].planar().polygon.has_value());
}

TEST(GraspJson, BareContactSetDefaultsToTheContactCentroid) {
  const auto problems = parse_grasp_problems(planar(R"([{"point": [0, 0], "normal": [1, 0]}, {"point": [4, 2], "normal": [-1, 0]}])"), "inline");
  EXPECT_EQ(problems[0].planar().grasp.origin, Vector2(2, 1));
  EXPECT_DOUBLE_EQ(problems[0].planar().grasp.r_max, std::hypot(2.0, 1.0));
}

TEST(GraspJson, MuOnlyPerContactIsEnough) {
  const auto problems = parse_grasp_problems(
      R"({"dimension": 2, "contacts": [{"point": [0, 0], "normal": [0, 1], "mu": 0.1}, {"point": [0, 1], "normal": [0, -1], "mu": 0.2}]})",
      "inline");
  EXPECT_EQ(problems[0].planar().grasp.contacts[1].mu, 0.2);
}

TEST(GraspJson, JsonLinesGivesOneProblemPerLineWithLineNumbersAndSkipsBlankLines) {
  const auto problems = read_grasp_problems(data + "grasps.jsonl");
  ASSERT_GE(problems.size(), 5u);
  EXPECT_EQ(problems[0].line, 1u);
  EXPECT_EQ(problems[1].line, 2u);
  // grasps.jsonl has a blank line 5: the problem after it is on line 6.
  EXPECT_EQ(problems[4].line, 6u);
  for (std::size_t i = 1; i < problems.size(); ++i) EXPECT_GT(problems[i].line, problems[i - 1].line);
}

TEST(GraspJson, SingleObjectMaySpanLinesAndStartAfterBlankLines) {
  const auto problems = parse_grasp_problems("\n\n  " + planar(two_contacts) + "\n", "inline");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].line, 3u);
}

TEST(GraspJson, SpatialProblemWithConeOptions) {
  const auto problems = parse_grasp_problems(
      R"({"dimension": 3, "mu": 0.4, "cone_edges": 8, "cone_phase": 0.5, "contacts": [)"
      R"({"point": [2, 0, 0], "normal": [1, 0, 0]}, {"point": [0, 1.5, 0], "normal": [0, 1, 0]},)"
      R"({"point": [0, 0, 2], "normal": [0, 0, 1]}, {"point": [1.2, -2, 0], "normal": [0, -1, 0]}]})",
      "liu.json");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].dimension(), 3);
  EXPECT_EQ(problems[0].spatial().cone.edges, 8);
  EXPECT_EQ(problems[0].spatial().cone.phase, 0.5);
  ASSERT_EQ(problems[0].spatial().grasp.contacts.size(), 4u);
  EXPECT_EQ(problems[0].spatial().grasp.contacts[3].point, Vector3(1.2, -2, 0));
  EXPECT_NEAR(problems[0].spatial().grasp.origin.x(), 0.8, 1e-15);
  const auto without = parse_grasp_problems(
      R"({"dimension": 3, "mu": 0.4, "contacts": [{"point": [1, 0, 0], "normal": [1, 0, 0]}, {"point": [0, 1, 0], "normal": [0, 1, 0]}]})",
      "inline");
  EXPECT_EQ(without[0].spatial().cone.edges, Cone_options_3{}.edges);  // the default m
}

TEST(GraspJson, MalformedJsonNamesTheSourceAndByte) {
  const std::string message = parse_error(R"({"dimension": 2, "mu": 0.5,, "contacts": []})", "grasps.json");
  EXPECT_THAT(message, HasSubstr("grasps.json: malformed JSON at byte 28"));
  EXPECT_THAT(message, HasSubstr("line 1, column 28"));
  EXPECT_EQ(message.find('\n'), std::string::npos);
  // A multi-line object with an error on its third line.
  EXPECT_THAT(parse_error("{\n\"dimension\": 2,\n\"mu\": tru\n}"), HasSubstr("(line 3, column"));
}

TEST(GraspJson, MalformedJsonLineNamesItsLine) {
  const std::string text = planar(two_contacts) + "\n\n" + planar(two_contacts) + "\n{\"dimension\": 2,\n";
  EXPECT_THAT(parse_error(text, "g.jsonl"), HasSubstr("g.jsonl: line 4: malformed JSON"));
}

TEST(GraspJson, BadFieldInJsonLinesNamesLineAndElement) {
  const std::string bad = planar(R"([{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, 0]}])");
  EXPECT_EQ(parse_error(planar(two_contacts) + "\n" + planar(two_contacts) + "\n" + bad + "\n", "g.jsonl"),
            "g.jsonl: line 3: contacts[1]: normal is zero");
}

TEST(GraspJson, EveryBadInputIsRejectedWithItsReason) {
  struct Case {
    std::string text, expected;
  };
  const std::vector<Case> cases = {
      {"", "no grasp problem"},
      {"[1, 2]", "must be a JSON object"},
      {R"({"mu": 0.5, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})",
       "missing field \"dimension\""},
      {R"({"dimension": 4, "mu": 0.5, "contacts": []})", "dimension: unknown dimension 4"},
      {R"({"dimension": "2", "mu": 0.5, "contacts": []})", "dimension: expected 2 or 3, got a string"},
      {R"({"dimension": 2, "mu": 0.5})", "missing field \"contacts\""},
      {planar("{}"), "contacts: expected an array of contacts, got an object"},
      {planar(R"([{"point": [0, 0], "normal": [0, 1]}])"), "at least 2 contacts, got 1"},
      {planar(R"([{"point": [0, 0], "normal": [0, 1]}, {"normal": [0, -1]}])"), "contacts[1]: missing field \"point\""},
      {planar(R"([{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2]}])"), "contacts[1]: missing field \"normal\""},
      {planar(R"([{"point": [0, 0], "normal": [0, 1]}, {"point": [0, "2"], "normal": [0, -1]}])"),
       "contacts[1].point[1]: expected a number, got a string"},
      {planar(R"([{"point": [0, 0], "normal": [0, 1]}, {"point": [0, null], "normal": [0, -1]}])"),
       "contacts[1].point[1]: expected a number, got null"},
      {planar(R"([{"point": [0, 0], "normal": [0, 1]}, {"point": [0, true], "normal": [0, -1]}])"),
       "contacts[1].point[1]: expected a number, got a boolean"},
      {planar(R"([{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 1e999], "normal": [0, -1]}])"),
       "number out of range"},
      {planar(R"([{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2, 3], "normal": [0, -1]}])"),
       "contacts[1].point: expected 2 coordinates, got 3"},
      {planar(R"([{"point": [0, 0], "normal": [0, 0]}, {"point": [0, 2], "normal": [0, -1]}])"), "contacts[0]: normal is zero"},
      {planar(two_contacts, R"("mu": -0.1)"), "mu: mu must be >= 0"},
      {planar(R"([{"point": [0, 0], "normal": [0, 1], "mu": -1}, {"point": [0, 2], "normal": [0, -1]}])"),
       "contacts[0].mu: mu must be >= 0"},
      {planar(two_contacts, R"("r_max": 0)"), "r_max: r_max must be > 0"},
      {planar(two_contacts, R"("origin": [0])"), "origin: expected 2 coordinates, got 1"},
      {R"({"dimension": 2, "contacts": [{"point": [0, 0], "normal": [0, 1]}, {"point": [0, 2], "normal": [0, -1]}]})",
       "contacts[0]: no friction coefficient"},
      {planar(two_contacts, R"("mu": 0.5, "orgin": [0, 0])"), "unknown field \"orgin\""},
      {planar(R"([{"point": [0, 0], "normal": [0, 1], "friction": 1}, {"point": [0, 2], "normal": [0, -1]}])"),
       "contacts[0]: unknown field \"friction\""},
      {planar(two_contacts, R"("mu": 0.5, "cone_edges": 8)"), "unknown field \"cone_edges\""},
      {planar(two_contacts, R"("mu": 0.5, "object": {"polygon": [[0, 0], [2, 2], [2, 0], [0, 2]]})"),
       "object.polygon: polygon is not simple"},
      {planar(two_contacts, R"("mu": 0.5, "object": {"polygon": [[0, 0], [2, 0]]})"), "object.polygon: polygon needs at least 3"},
      {planar(two_contacts, R"("mu": 0.5, "object": {"polygon": [[0, 0], [2, 0], [2, "x"]]})"),
       "object.polygon[2][1]: expected a number"},
      {planar(two_contacts, R"("mu": 0.5, "object": [[0, 0], [2, 0], [2, 2]])"), "object: expected an object with a \"polygon\""},
      {planar(R"([{"point": [1, 0], "normal": [0, 1]}, {"point": [1, 1], "normal": [0, -1]}])",
              R"("mu": 0.5, "object": {"polygon": [[0, 0], [2, 0], [2, 2], [0, 2]]})"),
       "contacts[1]: point (1, 1) is off the polygon boundary"},
      {R"({"dimension": 3, "mu": 0.4, "contacts": [{"point": [1, 0], "normal": [1, 0, 0]}, {"point": [0, 1, 0], "normal": [0, 1, 0]}]})",
       "contacts[0].point: expected 3 coordinates, got 2"},
      {R"({"dimension": 3, "mu": 0.4, "cone_edges": 2, "contacts": [{"point": [1, 0, 0], "normal": [1, 0, 0]}, {"point": [0, 1, 0], "normal": [0, 1, 0]}]})",
       "cone_edges: a friction pyramid needs at least 3 edges"},
      {R"({"dimension": 3, "mu": 0.4, "cone_edges": 4.5, "contacts": [{"point": [1, 0, 0], "normal": [1, 0, 0]}, {"point": [0, 1, 0], "normal": [0, 1, 0]}]})",
       "cone_edges: expected an integer"},
      {R"({"dimension": 3, "mu": 0.4, "object": {}, "contacts": [{"point": [1, 0, 0], "normal": [1, 0, 0]}, {"point": [0, 1, 0], "normal": [0, 1, 0]}]})",
       "unknown field \"object\""},
  };
  for (const Case& c : cases) {
    const std::string message = parse_error(c.text, "bad.json");
    EXPECT_THAT(message, HasSubstr(c.expected)) << "input: " << c.text;
    EXPECT_THAT(message, HasSubstr("bad.json: ")) << "input: " << c.text;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(GraspJson, MissingFileIsAnError) {
  EXPECT_THAT(error_of([] { read_grasp_problems("/nonexistent/grasp.json"); }),
              HasSubstr("/nonexistent/grasp.json: cannot open"));
  EXPECT_THAT(error_of([] { read_grasp_problems(POINSOT_DATA_DIR); }), HasSubstr("is a directory"));
}

TEST(GraspJson, EveryBundledPlanarProblemReads) {
  for (const char* name : {"trinkle_fc.json", "trinkle_end_exact.json", "three_finger_bracket.json",
                           "fixture_form_closure.json", "fixture_rotation_free.json", "fixture_no_clamp.json"}) {
    const auto problems = read_grasp_problems(data + name);
    ASSERT_EQ(problems.size(), 1u) << name;
    EXPECT_TRUE(problems[0].planar().polygon.has_value()) << name;
    EXPECT_FALSE(problems[0].name.empty()) << name;
  }
}

}  // namespace
}  // namespace poinsot
