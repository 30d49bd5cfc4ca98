// `poinsot hands` end to end (runs POINSOT_BINARY): the built-in hands listed as JSON lines
// with their DOFs, links, closing DOFs and sources; `--hand` with a built-in name or a user's
// file; and a bad hand file gives exit status 2, one line on stderr naming the file and the
// field, and nothing on stdout.

#include "support/cli_test.h"

#include <gmock/gmock.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using Json = nlohmann::json;
using poinsot::testing::Cli_run;

class HandsCli : public poinsot::testing::Cli_test {
 protected:
  static std::vector<std::string> names(const Json& array) {
    std::vector<std::string> result;
    for (const Json& entry : array)
      result.push_back(entry.is_string() ? entry.get<std::string>() : entry["name"].get<std::string>());
    return result;
  }
};

constexpr double degree = std::numbers::pi / 180.0;

TEST_F(HandsCli, ListsTheBuiltinHands) {
  const Cli_run result = run("hands");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(result.err.empty()) << result.err;
  const std::vector<Json> hands = result.json_lines();
  ASSERT_EQ(hands.size(), 3u);
  EXPECT_EQ(hands[0]["hand"], "barrett");
  EXPECT_EQ(hands[1]["hand"], "four-finger");
  EXPECT_EQ(hands[2]["hand"], "parallel-jaw");
  for (const Json& hand : hands) {
    EXPECT_EQ(hand["file"], "data/hands/" + hand["hand"].get<std::string>() + ".json");
    EXPECT_FALSE(hand["sources"].empty()) << hand["hand"];
    EXPECT_FALSE(hand["notes"].empty()) << hand["hand"];
    EXPECT_EQ(hand["units"]["length"], "mm");
    EXPECT_EQ(hand["units"]["angle"], "rad");
  }
  // Barrett: 4 DOFs (the spread does not close), 8 joints, 9 links, breakaway fingers.
  const Json& barrett = hands[0];
  EXPECT_EQ(barrett["name"], "BarrettHand BH8-280");
  EXPECT_EQ(names(barrett["dofs"]), (std::vector<std::string>{"spread", "f1", "f2", "f3"}));
  EXPECT_NEAR(barrett["dofs"][1]["max"].get<double>(), 140 * degree, 1e-12);
  EXPECT_NEAR(barrett["dofs"][0]["max"].get<double>(), 180 * degree, 1e-12);
  EXPECT_EQ(barrett["dofs"][0]["close"], 0);
  EXPECT_EQ(barrett["dofs"][1]["coupling"], "breakaway");
  EXPECT_EQ(names(barrett["closing_dofs"]), (std::vector<std::string>{"f1", "f2", "f3"}));
  EXPECT_EQ(names(barrett["preshape_dofs"]), (std::vector<std::string>{"spread"}));
  EXPECT_EQ(barrett["posture"], "barrett");
  EXPECT_EQ(barrett["joints"].size(), 8u);
  EXPECT_EQ(barrett["links"].size(), 9u);
  EXPECT_NEAR(barrett["joints"][2]["ratio"].get<double>(), 1.0 / 3.0, 1e-15);
  // The Franka Hand: one prismatic DOF in mm, soft pads.
  const Json& franka = hands[2];
  EXPECT_EQ(franka["dofs"][0]["unit"], "mm");
  EXPECT_EQ(franka["dofs"][0]["max"], 40.0);
  EXPECT_EQ(franka["dofs"][0]["open"], 40.0);
  EXPECT_EQ(franka["links"][1]["model"], "soft");
  EXPECT_TRUE(franka["links"][1]["pad"].get<bool>());
  EXPECT_GT(franka["links"][1]["torsion"].get<double>(), 0.0);
  EXPECT_EQ(franka["tcp"], Json::array({0.0, 0.0, 103.4}));
  // The four-finger hand: 12 DOFs, 4 spreads as the preshape.
  EXPECT_EQ(hands[1]["dofs"].size(), 12u);
  EXPECT_EQ(hands[1]["preshape_dofs"].size(), 4u);
}

TEST_F(HandsCli, DescribesOneBuiltinOrAUserFile) {
  const Cli_run builtin = run("hands --hand parallel-jaw");
  ASSERT_EQ(builtin.status, 0) << builtin.err;
  ASSERT_EQ(builtin.json_lines().size(), 1u);
  EXPECT_EQ(builtin.json_lines()[0]["name"], "Franka Hand");

  const std::string path = file("gripper.json", R"({
    "format": "poinsot-hand/1", "name": "my gripper", "units": {"length": "m", "angle": "rad"},
    "palm": {"name": "body", "shapes": [{"type": "box", "size": [0.05, 0.1, 0.04]}]},
    "dofs": [{"name": "width", "min": 0, "max": 0.03, "close": -1}],
    "chains": [
      {"name": "a", "joints": [{"name": "ja", "type": "prismatic", "origin": {"xyz": [0, 0, 0.03]}, "axis": [0, 1, 0], "dof": "width"}],
       "links": [{"name": "finger_a", "after": "ja", "shapes": [{"type": "sphere", "radius": 0.005}]}]},
      {"name": "b", "joints": [{"name": "jb", "type": "prismatic", "origin": {"xyz": [0, 0, 0.03]}, "axis": [0, -1, 0], "dof": "width"}],
       "links": [{"name": "finger_b", "after": "jb", "shapes": [{"type": "sphere", "radius": 0.005}]}]}
    ]})");
  const Cli_run user = run("hands --hand '" + path + "'");
  ASSERT_EQ(user.status, 0) << user.err;
  const std::vector<Json> lines = user.json_lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]["hand"], path);
  EXPECT_EQ(lines[0]["file"], path);
  EXPECT_EQ(lines[0]["name"], "my gripper");
  EXPECT_NEAR(lines[0]["dofs"][0]["max"].get<double>(), 30.0, 1e-12);  // metres to millimetres
  EXPECT_EQ(names(lines[0]["closing_dofs"]), std::vector<std::string>{"width"});
  EXPECT_EQ(names(lines[0]["links"]), (std::vector<std::string>{"body", "finger_a", "finger_b"}));
}

TEST_F(HandsCli, BadHandFilesExitTwoWithOneLineNamingTheField) {
  const std::string path = file("bad.json", R"({
    "format": "poinsot-hand/1", "name": "bad", "units": {"length": "mm", "angle": "deg"},
    "palm": {"name": "palm"},
    "dofs": [{"name": "q", "min": 0, "max": 90, "close": 1}],
    "chains": [{"name": "c", "joints": [{"name": "j", "type": "revolute", "axis": [0, 0, 1], "dof": "qq"}],
                "links": [{"name": "l", "after": "j"}]}]})");
  expect_bad_input(run("hands --hand '" + path + "'"),
                   path + ": chains[0].joints[0].dof: no DOF called 'qq' (the DOFs are q)");
  expect_bad_input(run("hands --hand '" + file("units.json", R"({"format": "poinsot-hand/1", "name": "u",
    "units": {"length": "furlong", "angle": "deg"}, "palm": {"name": "p"}, "dofs": []})") +
                       "'"),
                   "units.length: unknown length unit \"furlong\"");
  expect_bad_input(run("hands --hand '" + file("broken.json", "{\"format\": ") + "'"),
                   "broken.json: malformed JSON at byte");
  expect_bad_input(run("hands --hand no-such-hand"),
                   "'no-such-hand' is neither a built-in hand (barrett, four-finger, parallel-jaw) nor a hand file");
}

}  // namespace
