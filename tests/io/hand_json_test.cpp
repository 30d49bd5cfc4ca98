// Hand files (io/hand_json.h, `poinsot-hand/1`): units converted, DH and URDF joints that
// describe one mechanism give one forward kinematics, shapes mapped to the contract's centred
// forms, meshes loaded relative to the hand file, defaults, the built-in hands, and every kind
// of bad file rejected with one line naming the file and the field.

#include <poinsot/geometry/error.h>
#include <poinsot/io/hand_json.h>

#include "support/error_message.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

namespace poinsot {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using Json = nlohmann::json;
namespace fs = std::filesystem;

constexpr double degree = std::numbers::pi / 180.0;

using poinsot::testing::error_of;

/// A small valid hand in mm and degrees: a palm box, one revolute DH finger (base rotated by
/// a list of rotations) with a coupled distal joint, and one prismatic URDF finger.
Json small_hand() {
  return Json::parse(R"({
    "format": "poinsot-hand/1",
    "name": "test hand",
    "units": {"length": "mm", "angle": "deg"},
    "sources": ["written for the test"],
    "palm": {"name": "palm", "shapes": [{"type": "box", "center": [0, 0, -5], "size": [40, 30, 10]}]},
    "approach": {"origin": [0, 0, 1], "direction": [0, 0, 2]},
    "dofs": [
      {"name": "bend", "min": 0, "max": 90, "close": 1, "coupling": "breakaway"},
      {"name": "slide", "min": 0, "max": 20, "close": -1}
    ],
    "chains": [
      {"name": "finger", "base": {"xyz": [10, 0, 0], "rotations": [["z", 90], ["x", -90]]},
       "joints": [
         {"name": "knuckle", "type": "revolute", "dh": {"d": 2, "a": 30, "alpha": 0}, "dof": "bend", "offset": 10, "limits": [0, 90]},
         {"name": "tip_joint", "type": "revolute", "dh": {"a": 20, "alpha": 90}, "dof": "bend", "ratio": 0.5}
       ],
       "links": [
         {"name": "proximal", "after": "knuckle", "shapes": [{"type": "capsule", "p0": [-30, 0, 0], "p1": [0, 0, 0], "radius": 5}]},
         {"name": "distal", "after": "tip_joint", "model": "soft", "torsion": 2, "mu": 0.5,
          "shapes": [{"type": "sphere", "center": [-5, 0, 0], "radius": 4, "role": "pad"}]}
       ]},
      {"name": "slider",
       "joints": [{"name": "rail", "type": "prismatic", "origin": {"xyz": [0, 0, 12], "rpy": [0, 0, 90]}, "axis": [1, 0, 0], "dof": "slide", "offset": 3}],
       "links": [{"name": "jaw", "after": "rail", "contact": false,
                  "shapes": [{"type": "cylinder", "center": [0, 0, 4], "axis": [0, 0, 1], "radius": 2, "length": 8}]}]}
    ],
    "ignore_pairs": [["palm", "distal"]],
    "search": {"d_back": 4, "cone_edges": 8}
  })");
}

Hand parse(const Json& hand, const std::string& source = "test.json") { return parse_hand(hand.dump(), source, {}); }

std::string parse_error(const Json& hand) {
  return error_of([&] { (void)parse(hand); });
}

/// expects `hand` to be rejected with one line starting "test.json: " and holding `message`.
void expect_rejected(const Json& hand, const std::string& message) {
  const std::string error = parse_error(hand);
  EXPECT_THAT(error, StartsWith("test.json: ")) << error;
  EXPECT_THAT(error, HasSubstr(message));
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
}

std::vector<Transform3> pose(const Hand& hand, const std::vector<double>& dofs) {
  return link_transforms(hand, Transform3::Identity(), joint_values_from_dofs(hand, dofs));
}

TEST(HandJson, SmallHandResolvesNamesShapesAndDefaults) {
  const Hand hand = parse(small_hand());
  EXPECT_EQ(hand.name, "test hand");
  ASSERT_EQ(hand.links.size(), 4u);
  EXPECT_EQ(hand.links[0].name, "palm");
  ASSERT_EQ(hand.joints.size(), 3u);
  EXPECT_EQ(hand.joints[1].parent_link, hand.link_index("proximal"));
  EXPECT_EQ(hand.joints[1].child_link, hand.link_index("distal"));
  EXPECT_EQ(hand.links[hand.link_index("distal")].parent_joint, 1);
  EXPECT_EQ(hand.joints[2].parent_link, 0);  // a chain without a parent hangs from the palm
  // Angles in radians, lengths in mm.
  EXPECT_NEAR(hand.dofs[0].max, std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(hand.dofs[1].max, 20.0);
  EXPECT_NEAR(hand.joints[0].offset, 10 * degree, 1e-15);
  EXPECT_EQ(hand.joints[2].offset, 3.0);
  // Limits default to ratio * [min, max] of the DOF.
  EXPECT_NEAR(hand.joints[1].upper, 45 * degree, 1e-15);
  EXPECT_EQ(hand.joints[2].lower, 0.0);
  EXPECT_EQ(hand.joints[2].upper, 20.0);
  // Couplings, closing directions, and the search defaults.
  EXPECT_EQ(hand.dofs[0].coupling, Dof_coupling::breakaway);
  EXPECT_EQ(hand.dofs[1].coupling, Dof_coupling::rigid);
  EXPECT_EQ(hand.search.closing_dofs, (std::vector<int>{0, 1}));
  EXPECT_EQ(hand.search.open_posture, (std::vector<double>{0.0, 20.0}));  // opening ends
  EXPECT_EQ(hand.search.d_back, 4.0);
  EXPECT_EQ(hand.search.cone_edges, 8);
  EXPECT_EQ(hand.search.mu, 1.0);
  EXPECT_EQ(hand.search.posture, "pose");
  EXPECT_EQ(hand.approach_direction, Vector3(0, 0, 1));  // normalised
  EXPECT_EQ(hand.approach_origin, Vector3(0, 0, 1));
  EXPECT_EQ(hand.ignore_pairs, (std::vector<std::pair<int, int>>{{0, hand.link_index("distal")}}));
  // Links: contact, model, friction.
  const Hand_link& distal = hand.links[hand.link_index("distal")];
  EXPECT_EQ(distal.model, Contact_model::soft);
  EXPECT_EQ(distal.torsion, 2.0);
  EXPECT_EQ(distal.mu, 0.5);
  EXPECT_TRUE(distal.contact);
  EXPECT_TRUE(distal.shapes[0].pad);
  EXPECT_FALSE(hand.links[hand.link_index("jaw")].contact);
  EXPECT_FALSE(hand.links[0].mu.has_value());
}

TEST(HandJson, ShapesAreCentredWithTheirAxisAlongX) {
  Json json = small_hand();
  json["palm"]["shapes"] = Json::parse(R"([
    {"type": "box", "center": [1, 2, 3], "size": [4, 6, 8], "rpy": [0, 0, 90]},
    {"type": "capsule", "p0": [0, 0, 0], "p1": [0, 0, 10], "radius": 2},
    {"type": "cylinder", "center": [5, 0, 0], "axis": [0, 3, 0], "radius": 1, "length": 8},
    {"type": "sphere", "center": [0, 0, 7], "radius": 3},
    {"type": "capsule", "p0": [1, 1, 1], "p1": [1, 1, 1], "radius": 2}
  ])");
  const Hand hand = parse(json);
  const std::vector<Hand_shape>& shapes = hand.links[0].shapes;
  ASSERT_EQ(shapes.size(), 5u);
  EXPECT_EQ(std::get<Box_shape>(shapes[0].geometry).half_extents, Vector3(2, 3, 4));
  EXPECT_EQ(shapes[0].pose.translation(), Vector3(1, 2, 3));
  EXPECT_TRUE((shapes[0].pose.linear() * Vector3::UnitX()).isApprox(Vector3::UnitY()));
  // A capsule from p0 to p1: centred at the midpoint, half its length along the frame's x.
  const auto& capsule = std::get<Capsule_shape>(shapes[1].geometry);
  EXPECT_EQ(capsule.radius, 2.0);
  EXPECT_EQ(capsule.half_length, 5.0);
  EXPECT_EQ(shapes[1].pose.translation(), Vector3(0, 0, 5));
  EXPECT_TRUE((shapes[1].pose * Vector3(capsule.half_length, 0, 0)).isApprox(Vector3(0, 0, 10)));
  EXPECT_LT((shapes[1].pose * Vector3(-capsule.half_length, 0, 0)).norm(), 1e-12);
  const auto& cylinder = std::get<Cylinder_shape>(shapes[2].geometry);
  EXPECT_EQ(cylinder.half_length, 4.0);
  EXPECT_TRUE((shapes[2].pose.linear() * Vector3::UnitX()).isApprox(Vector3::UnitY()));
  EXPECT_EQ(std::get<Sphere_shape>(shapes[3].geometry).radius, 3.0);
  EXPECT_EQ(shapes[3].pose.translation(), Vector3(0, 0, 7));
  // A capsule with p0 = p1 is a sphere: half length 0.
  EXPECT_EQ(std::get<Capsule_shape>(shapes[4].geometry).half_length, 0.0);
}

/// replaces every length and angle of the small hand by its value in metres and radians.
Json small_hand_in_metres_and_radians() {
  Json json = small_hand();
  const double m = 1e-3, rad = degree;
  json["units"] = {{"length", "m"}, {"angle", "rad"}};
  json["palm"]["shapes"][0] = {{"type", "box"}, {"center", {0, 0, -5 * m}}, {"size", {40 * m, 30 * m, 10 * m}}};
  json["approach"]["origin"] = {0, 0, 1 * m};
  json["dofs"][0]["max"] = 90 * rad;
  json["dofs"][1]["max"] = 20 * m;
  Json& finger = json["chains"][0];
  finger["base"] = {{"xyz", {10 * m, 0, 0}},
                    {"rotations", Json::array({Json::array({"z", 90 * rad}), Json::array({"x", -90 * rad})})}};
  finger["joints"][0]["dh"] = {{"d", 2 * m}, {"a", 30 * m}, {"alpha", 0}};
  finger["joints"][0]["offset"] = 10 * rad;
  finger["joints"][0]["limits"] = {0, 90 * rad};
  finger["joints"][1]["dh"] = {{"a", 20 * m}, {"alpha", 90 * rad}};
  finger["links"][0]["shapes"][0] = {
      {"type", "capsule"}, {"p0", {-30 * m, 0, 0}}, {"p1", {0, 0, 0}}, {"radius", 5 * m}};
  finger["links"][1]["torsion"] = 2 * m;
  finger["links"][1]["shapes"][0] = {
      {"type", "sphere"}, {"center", {-5 * m, 0, 0}}, {"radius", 4 * m}, {"role", "pad"}};
  Json& slider = json["chains"][1];
  slider["joints"][0]["origin"] = {{"xyz", {0, 0, 12 * m}}, {"rpy", {0, 0, 90 * rad}}};
  slider["joints"][0]["offset"] = 3 * m;
  slider["links"][0]["shapes"][0] = {
      {"type", "cylinder"}, {"center", {0, 0, 4 * m}}, {"axis", {0, 0, 1}}, {"radius", 2 * m}, {"length", 8 * m}};
  json["search"]["d_back"] = 4 * m;
  return json;
}

TEST(HandJson, MetresAndRadiansGiveTheSameHandAsMillimetresAndDegrees) {
  const Hand mm = parse(small_hand());
  const Hand metres = parse(small_hand_in_metres_and_radians());
  Json centimetres_json = small_hand();
  centimetres_json["units"]["length"] = "cm";
  const Hand centimetres = parse(centimetres_json);
  ASSERT_EQ(mm.dofs.size(), metres.dofs.size());
  for (std::size_t d = 0; d < mm.dofs.size(); ++d) {
    EXPECT_NEAR(mm.dofs[d].min, metres.dofs[d].min, 1e-12);
    EXPECT_NEAR(mm.dofs[d].max, metres.dofs[d].max, 1e-12);
  }
  for (std::size_t j = 0; j < mm.joints.size(); ++j) {
    EXPECT_NEAR(mm.joints[j].offset, metres.joints[j].offset, 1e-12);
    EXPECT_NEAR(mm.joints[j].lower, metres.joints[j].lower, 1e-12);
    EXPECT_NEAR(mm.joints[j].upper, metres.joints[j].upper, 1e-12);
  }
  EXPECT_NEAR(metres.links[2].torsion, 2.0, 1e-12);
  EXPECT_NEAR(metres.search.d_back, 4.0, 1e-12);
  EXPECT_NEAR(centimetres.search.d_back, 40.0, 1e-12);
  EXPECT_NEAR(centimetres.dofs[1].max, 200.0, 1e-12);           // the prismatic DOF is a length
  EXPECT_NEAR(centimetres.dofs[0].max, mm.dofs[0].max, 1e-15);  // the revolute one an angle
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> dofs = {unit(random) * mm.dofs[0].max, unit(random) * mm.dofs[1].max};
    const std::vector<Transform3> a = pose(mm, dofs), b = pose(metres, dofs);
    const std::vector<Transform3> c = pose(centimetres, {dofs[0], 10 * dofs[1]});
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_TRUE(a[i].linear().isApprox(b[i].linear(), 1e-12));
      EXPECT_LT((a[i].translation() - b[i].translation()).norm(), 1e-10);
      EXPECT_TRUE(a[i].linear().isApprox(c[i].linear(), 1e-12));
      EXPECT_LT((10 * a[i].translation() - c[i].translation()).norm(), 1e-9);
    }
    for (std::size_t l = 0; l < mm.links.size(); ++l)
      for (std::size_t s = 0; s < mm.links[l].shapes.size(); ++s)
        EXPECT_LT(
            ((a[l] * mm.links[l].shapes[s].pose).translation() - (b[l] * metres.links[l].shapes[s].pose).translation())
                .norm(),
            1e-10);
  }
}

/// The same mechanism as DH joints and as URDF joints: `T = Rz(q + theta0) Tz(d) Tx(a)
/// Rx(alpha)` per revolute DH joint is a URDF joint about z whose `Tz(d) Tx(a) Rx(alpha)`
/// becomes the next joint's origin (xyz (a, 0, d), roll alpha); a prismatic DH joint's fixed
/// `Rz(theta)` is the next URDF origin's yaw (after a fixed joint carrying the roll, since URDF's
/// rpy is yaw-pitch-roll); the last DH transform is a fixed URDF joint. Both chains share the
/// DOFs, so their tips must coincide for every posture.
TEST(HandJson, DhAndUrdfFormsOfOneMechanismAgree) {
  const Json json = Json::parse(R"({
    "format": "poinsot-hand/1", "name": "dh versus urdf", "units": {"length": "mm", "angle": "deg"},
    "palm": {"name": "palm"},
    "dofs": [{"name": "a", "min": -90, "max": 90, "close": 1}, {"name": "b", "min": -60, "max": 60, "close": 1},
             {"name": "s", "min": 0, "max": 30, "close": 1}],
    "chains": [
      {"name": "dh", "base": {"xyz": [1, 2, 3], "rpy": [10, 20, 30]},
       "joints": [
         {"name": "dh1", "type": "revolute", "dh": {"d": 4, "a": 25, "alpha": -90}, "dof": "a", "offset": 15},
         {"name": "dh2", "type": "revolute", "dh": {"d": -1.5, "a": 40, "alpha": 35}, "dof": "b", "ratio": 0.5, "offset": -20},
         {"name": "dh3", "type": "prismatic", "dh": {"theta": 25, "a": 7, "alpha": 60}, "dof": "s", "offset": 2}],
       "links": [{"name": "dh_l1", "after": "dh1"}, {"name": "dh_l2", "after": "dh2"}, {"name": "dh_tip", "after": "dh3"}]},
      {"name": "urdf", "base": {"xyz": [1, 2, 3], "rpy": [10, 20, 30]},
       "joints": [
         {"name": "u1", "type": "revolute", "axis": [0, 0, 1], "dof": "a", "offset": 15},
         {"name": "u2", "type": "revolute", "origin": {"xyz": [25, 0, 4], "rpy": [-90, 0, 0]}, "axis": [0, 0, 1], "dof": "b", "ratio": 0.5, "offset": -20},
         {"name": "u2b", "type": "fixed", "origin": {"xyz": [40, 0, -1.5], "rpy": [35, 0, 0]}},
         {"name": "u3", "type": "prismatic", "origin": {"rpy": [0, 0, 25]}, "axis": [0, 0, 1], "dof": "s", "offset": 2},
         {"name": "u4", "type": "fixed", "origin": {"xyz": [7, 0, 0], "rpy": [60, 0, 0]}}],
       "links": [{"name": "u_l1", "after": "u1"}, {"name": "u_l2", "after": "u2"}, {"name": "u_l2b", "after": "u2b"},
                 {"name": "u_l3", "after": "u3"},
                 {"name": "u_tip", "after": "u4"}]}
    ]
  })");
  const Hand hand = parse(json);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> dofs;
    for (const Hand_dof& dof : hand.dofs) dofs.push_back(dof.min + unit(random) * (dof.max - dof.min));
    const std::vector<Transform3> links = pose(hand, dofs);
    const Transform3& dh = links[hand.link_index("dh_tip")];
    const Transform3& urdf = links[hand.link_index("u_tip")];
    EXPECT_TRUE(dh.linear().isApprox(urdf.linear(), 1e-12));
    EXPECT_LT((dh.translation() - urdf.translation()).norm(), 1e-10);
    // The revolute DH joint's axis is its frame's z through its origin, as URDF's.
    const Joint_axis a = joint_axis(hand, links, hand.joint_index("dh2"));
    const Joint_axis b = joint_axis(hand, links, hand.joint_index("u2"));
    EXPECT_LT((a.direction - b.direction).norm(), 1e-12);
    EXPECT_LT((a.point - b.point).norm(), 1e-10);
  }
}

TEST(HandJson, CouplingRatiosDriveTheJointsOfOneDof) {
  const Hand hand = parse(small_hand());
  const std::vector<double> q = joint_values_from_dofs(hand, std::vector<double>{60 * degree, 7.5});
  EXPECT_NEAR(q[0], 60 * degree, 1e-15);
  EXPECT_NEAR(q[1], 30 * degree, 1e-15);  // ratio 0.5
  EXPECT_EQ(q[2], 7.5);
  // The prismatic joint moves along its axis rotated by its origin's yaw (x -> y), offset 3.
  const std::vector<Transform3> links = pose(hand, {0.0, 7.5});
  EXPECT_LT((links[hand.link_index("jaw")].translation() - Vector3(0, 10.5, 12)).norm(), 1e-12);
  // Barrett: the distal joints turn at a third of their finger's DOF (hands-research 2.3).
  const Hand barrett = builtin_hand("barrett");
  const std::vector<double> bq = joint_values_from_dofs(barrett, std::vector<double>{0.3, 1.2, 0.9, 0.6});
  EXPECT_NEAR(bq[barrett.joint_index("F1_dist")], 0.4, 1e-15);
  EXPECT_NEAR(bq[barrett.joint_index("F2_dist")], 0.3, 1e-15);
  EXPECT_NEAR(bq[barrett.joint_index("F3_dist")], 0.2, 1e-15);
  EXPECT_EQ(bq[barrett.joint_index("F1_spread")], 0.3);
  EXPECT_EQ(bq[barrett.joint_index("F2_spread")], 0.3);
  EXPECT_EQ(barrett.dofs[barrett.dof_index("f1")].coupling, Dof_coupling::breakaway);
  EXPECT_EQ(barrett.dofs[barrett.dof_index("spread")].close, 0);
}

TEST(HandJson, ChainsMayHangFromLinksOfOtherChainsInAnyOrder) {
  Json json = small_hand();
  // A thumb on the finger's distal link, listed before the finger.
  Json thumb = Json::parse(R"({"name": "thumb", "parent": "distal", "base": {"xyz": [5, 0, 0]},
    "joints": [{"name": "thumb_joint", "type": "revolute", "axis": [0, 1, 0], "dof": "bend"}],
    "links": [{"name": "thumb_link", "after": "thumb_joint"}]})");
  json["chains"].insert(json["chains"].begin(), thumb);
  const Hand hand = parse(json);
  const Hand_joint& joint = hand.joints[hand.joint_index("thumb_joint")];
  EXPECT_EQ(joint.parent_link, hand.link_index("distal"));
  EXPECT_LT(hand.links[joint.parent_link].parent_joint, hand.joint_index("thumb_joint"));  // topological order
  const std::vector<Transform3> links = pose(hand, {0.2, 0.0});
  EXPECT_LT(
      (links[hand.link_index("thumb_link")].translation() - links[hand.link_index("distal")] * Vector3(5, 0, 0)).norm(),
      1e-12);
}

TEST(HandJson, MeshShapesLoadRelativeToTheHandFileInItsUnits) {
  const fs::path dir = fs::temp_directory_path() / ("poinsot_hand_mesh_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "meshes");
  {
    std::ofstream cube(dir / "meshes" / "cube.obj");
    cube << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
            "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 "
            "8\n";
    std::ofstream open(dir / "meshes" / "triangle.obj");
    open << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  }
  Json json = small_hand();
  json["units"]["length"] = "cm";
  json["palm"]["shapes"] = Json::parse(R"([{"type": "mesh", "file": "meshes/cube.obj", "scale": 2,
                                            "origin": {"xyz": [0, 0, 1], "rpy": [0, 0, 90]}}])");
  std::ofstream(dir / "hand.json") << json.dump(2);
  const Hand hand = load_hand(dir / "hand.json");
  const auto& mesh = std::get<Mesh_shape>(hand.links[0].shapes[0].geometry);
  EXPECT_EQ(mesh.file, "meshes/cube.obj");
  ASSERT_TRUE(mesh.mesh);
  EXPECT_EQ(mesh.mesh->triangles.size(), 12u);
  const Box_3 box = bounding_box(*mesh.mesh);
  EXPECT_EQ(box.max, Vector3(20, 20, 20));  // 1 unit x scale 2 x 10 mm per cm
  EXPECT_EQ(hand.links[0].shapes[0].pose.translation(), Vector3(0, 0, 10));
  // The file name is resolved against the hand file's directory, not the working directory.
  json["palm"]["shapes"][0]["file"] = "meshes/missing.obj";
  std::ofstream(dir / "missing.json") << json.dump(2);
  const std::string missing = error_of([&] { (void)load_hand(dir / "missing.json"); });
  EXPECT_THAT(missing, HasSubstr("missing.json: palm.shapes[0].file: "));
  EXPECT_THAT(missing, HasSubstr((dir / "meshes" / "missing.obj").string() + ": no such file"));
  json["palm"]["shapes"][0]["file"] = "meshes/triangle.obj";
  std::ofstream(dir / "open.json") << json.dump(2);
  EXPECT_THAT(error_of([&] { (void)load_hand(dir / "open.json"); }),
              HasSubstr("open.json: palm.shapes[0].file: mesh 'meshes/triangle.obj' is not closed (3 boundary"));
  fs::remove_all(dir);
}

TEST(HandJson, BuiltinHandsAreEmbeddedCopiesOfTheDataFiles) {
  EXPECT_EQ(builtin_hand_names(), (std::vector<std::string>{"barrett", "four-finger", "parallel-jaw"}));
  for (const std::string& name : builtin_hand_names()) {
    std::ifstream in(std::string(POINSOT_DATA_DIR) + "/hands/" + name + ".json", std::ios::binary);
    std::stringstream file;
    file << in.rdbuf();
    EXPECT_EQ(builtin_hand_text(name), file.str()) << name;
    EXPECT_EQ(hand_by_name_or_file(name).name, builtin_hand(name).name);
  }
  EXPECT_EQ(builtin_hand("parallel-jaw").name, "Franka Hand");
  EXPECT_EQ(builtin_hand("barrett").name, "BarrettHand BH8-280");
  const std::string unknown = error_of([] { (void)builtin_hand("shadow"); });
  EXPECT_THAT(
      unknown,
      HasSubstr("no built-in hand called 'shadow' (the built-in hands are barrett, four-finger, parallel-jaw)"));
  // A path works too; neither a name nor a file is one line listing the names.
  const Hand from_file = hand_by_name_or_file(std::string(POINSOT_DATA_DIR) + "/hands/barrett.json");
  EXPECT_EQ(from_file.joints.size(), 8u);
  EXPECT_THAT(
      error_of([] { (void)hand_by_name_or_file("no-such-hand.json"); }),
      HasSubstr("'no-such-hand.json' is neither a built-in hand (barrett, four-finger, parallel-jaw) nor a hand file"));
  EXPECT_THAT(error_of([] { (void)load_hand("/nonexistent/hand.json"); }),
              HasSubstr("/nonexistent/hand.json: no such file"));
}

// ---------------------------------------------------------------- bad files, one field each

TEST(HandJsonErrors, MalformedJsonAndNonFiniteNumbers) {
  EXPECT_THAT(error_of([] { (void)parse_hand("{\"format\": ", "test.json", {}); }),
              StartsWith("test.json: malformed JSON at byte"));
  // JSON has no NaN: a file that writes one is malformed, with the position named.
  EXPECT_THAT(error_of([] { (void)parse_hand("{\"format\": NaN}", "test.json", {}); }),
              HasSubstr("test.json: malformed JSON at byte 12 (line 1, column 12)"));
  EXPECT_THAT(error_of([] { (void)parse_hand("{\"format\": 1e999}", "test.json", {}); }),
              HasSubstr("test.json: number out of range"));
  expect_rejected(Json::array(), "expected a hand object, got an array");
}

TEST(HandJsonErrors, TopLevelFields) {
  Json json = small_hand();
  json["colour"] = "red";
  expect_rejected(json, "unknown field \"colour\"");
  json = small_hand();
  json.erase("format");
  expect_rejected(json, "missing field \"format\"");
  json = small_hand();
  json["format"] = "poinsot-hand/2";
  expect_rejected(json, "format: unsupported format \"poinsot-hand/2\" (expected poinsot-hand/1)");
  json = small_hand();
  json["name"] = 7;
  expect_rejected(json, "name: expected a string, got a number");
  json = small_hand();
  json["sources"] = {"a", 1};
  expect_rejected(json, "sources[1]: expected a string, got a number");
  json = small_hand();
  json.erase("palm");
  expect_rejected(json, "missing field \"palm\"");
  json = small_hand();
  json.erase("dofs");
  expect_rejected(json, "missing field \"dofs\"");
}

TEST(HandJsonErrors, Units) {
  Json json = small_hand();
  json.erase("units");
  expect_rejected(json, "missing field \"units\"");
  json = small_hand();
  json["units"]["length"] = "inch";
  expect_rejected(json, "units.length: unknown length unit \"inch\" (expected mm, cm or m)");
  json = small_hand();
  json["units"]["angle"] = "grad";
  expect_rejected(json, "units.angle: unknown angle unit \"grad\" (expected deg or rad)");
  json = small_hand();
  json["units"].erase("angle");
  expect_rejected(json, "units: missing field \"angle\"");
  json = small_hand();
  json["units"]["mass"] = "kg";
  expect_rejected(json, "units: unknown field \"mass\"");
}

TEST(HandJsonErrors, Dofs) {
  Json json = small_hand();
  json["dofs"][0]["min"] = "zero";
  expect_rejected(json, "dofs[0].min: expected a number, got a string");
  json = small_hand();
  json["dofs"][0]["max"] = -1;
  expect_rejected(json, "dofs[0].max: max must be >= min");
  json = small_hand();
  json["dofs"][1]["close"] = 2;
  expect_rejected(json, "dofs[1].close: close must be -1, 0 or 1, got 2");
  json = small_hand();
  json["dofs"][1]["close"] = 0.5;
  expect_rejected(json, "dofs[1].close: expected an integer, got 0.5");
  json = small_hand();
  json["dofs"][0]["coupling"] = "loose";
  expect_rejected(json, "dofs[0].coupling: unknown coupling \"loose\" (expected rigid, breakaway or independent)");
  json = small_hand();
  json["dofs"][0]["coupling"] = "independent";  // it drives two joints
  expect_rejected(json, "dofs[0].coupling: an independent DOF drives one joint, 'bend' drives 2");
  json = small_hand();
  json["dofs"][1]["name"] = "bend";
  expect_rejected(json, "dofs[1].name: two DOFs are called 'bend'");
  json = small_hand();
  json["dofs"].push_back({{"name", "idle"}, {"min", 0}, {"max", 1}, {"close", 0}});
  expect_rejected(json, "dofs[2]: DOF 'idle' drives no joint");
  json = small_hand();
  json["chains"][1]["joints"][0]["dof"] = "bend";  // a prismatic joint on an angular DOF
  expect_rejected(json, "dofs[0]: DOF 'bend' drives both revolute and prismatic joints");
  json = small_hand();
  json["dofs"][0]["torque"] = 0.5;
  expect_rejected(json, "dofs[0]: unknown field \"torque\"");
}

TEST(HandJsonErrors, Joints) {
  const std::string joint = "chains[0].joints[0]";
  Json json = small_hand();
  json["chains"][0]["joints"][0]["dof"] = "f4";
  expect_rejected(json, joint + ".dof: no DOF called 'f4' (the DOFs are bend, slide)");
  json = small_hand();
  json["chains"][0]["joints"][0]["type"] = "ball";
  expect_rejected(json, joint + ".type: unknown joint type \"ball\" (expected revolute, prismatic or fixed)");
  json = small_hand();
  json["chains"][0]["joints"][0]["origin"] = {{"xyz", {0, 0, 0}}};
  expect_rejected(json, joint + ": give either \"dh\" or \"origin\" and \"axis\", not both");
  json = small_hand();
  json["chains"][0]["joints"][0]["dh"]["theta"] = 5;
  expect_rejected(json, joint + ".dh.theta: theta is a revolute joint's variable");
  json = small_hand();
  json["chains"][0]["joints"][0]["dh"]["alpha"] = "ninety";
  expect_rejected(json, joint + ".dh.alpha: expected a number, got a string");
  json = small_hand();
  json["chains"][0]["joints"][0]["dh"]["beta"] = 1;
  expect_rejected(json, joint + ".dh: unknown field \"beta\"");
  json = small_hand();
  json["chains"][1]["joints"][0] = {{"name", "rail"}, {"type", "prismatic"}, {"dh", {{"d", 1}}}, {"dof", "slide"}};
  expect_rejected(json, "chains[1].joints[0].dh.d: d is a prismatic joint's variable");
  json = small_hand();
  json["chains"][1]["joints"][0].erase("axis");
  expect_rejected(json, "chains[1].joints[0]: missing field \"axis\"");
  json = small_hand();
  json["chains"][1]["joints"][0]["axis"] = {0, 0, 0};
  expect_rejected(json, "chains[1].joints[0].axis: direction is zero");
  json = small_hand();
  json["chains"][1]["joints"][0]["axis"] = {0, 1};
  expect_rejected(json, "chains[1].joints[0].axis: expected 3 coordinates, got 2");
  json = small_hand();
  json["chains"][0]["joints"][0]["limits"] = {10, 0};
  expect_rejected(json, joint + ".limits: lower must be <= upper");
  json = small_hand();
  json["chains"][0]["joints"][0]["limits"] = {0, 10, 20};
  expect_rejected(json, joint + ".limits: expected [lower, upper]");
  json = small_hand();
  json["chains"][0]["joints"][0]["ratio"] = 0;
  expect_rejected(json, joint + ".ratio: ratio must not be 0");
  json = small_hand();
  json["chains"][0]["joints"][0].erase("dof");
  expect_rejected(json, joint + ": missing field \"dof\"");
  json = small_hand();
  json["chains"][0]["joints"][0] = {{"name", "knuckle"}, {"type", "fixed"}, {"dh", {{"a", 3}}}, {"dof", "bend"}};
  expect_rejected(json, joint + ".dof: a fixed joint has no dof");
  json = small_hand();
  json["chains"][0]["joints"][0] = {
      {"name", "knuckle"}, {"type", "fixed"}, {"origin", Json::object()}, {"axis", {0, 0, 1}}};
  expect_rejected(json, joint + ".axis: a fixed joint has no axis");
  json = small_hand();
  json["chains"][0]["joints"][1]["name"] = "knuckle";
  expect_rejected(json, "chains[0].joints[1].name: two joints of this chain are called 'knuckle'");
  json = small_hand();
  json["chains"][1]["joints"][0]["name"] = "knuckle";
  json["chains"][1]["links"][0]["after"] = "knuckle";
  expect_rejected(json, "chains[1].joints[0].name: joint name 'knuckle' is used twice (also in chains[0])");
  json = small_hand();
  json["chains"][0]["joints"] = Json::array();
  expect_rejected(json, "chains[0].joints: a chain needs at least one joint");
}

TEST(HandJsonErrors, ChainBasesAndOrigins) {
  Json json = small_hand();
  json["chains"][0]["base"]["rpy"] = {0, 0, 0};
  expect_rejected(json, "chains[0].base: give either \"rpy\" or \"rotations\", not both");
  json = small_hand();
  json["chains"][0]["base"]["rotations"] = Json::parse(R"([["w", 90]])");
  expect_rejected(json, "chains[0].base.rotations[0][0]: unknown axis \"w\" (expected x, y or z)");
  json = small_hand();
  json["chains"][0]["base"]["rotations"] = Json::parse(R"([["x"]])");
  expect_rejected(json, "chains[0].base.rotations[0]: expected an [axis, angle] pair");
  json = small_hand();
  json["chains"][1]["joints"][0]["origin"]["rotations"] = Json::parse(R"([["x", 90]])");
  expect_rejected(json, "chains[1].joints[0].origin: unknown field \"rotations\"");
  json = small_hand();
  json["chains"][1]["joints"][0]["origin"]["xyz"] = {0, 0, nullptr};
  expect_rejected(json, "chains[1].joints[0].origin.xyz[2]: expected a number, got null");
}

TEST(HandJsonErrors, LinksAndNames) {
  Json json = small_hand();
  json["chains"][0]["links"][0]["after"] = "elbow";
  expect_rejected(
      json, "chains[0].links[0].after: no joint called 'elbow' in chain 'finger' (its joints are knuckle, tip_joint)");
  json = small_hand();
  json["chains"][0]["links"][0]["after"] = "rail";  // a joint of another chain
  expect_rejected(json, "chains[0].links[0].after: no joint called 'rail' in chain 'finger'");
  json = small_hand();
  json["chains"][0]["links"][1]["after"] = "knuckle";
  expect_rejected(json, "chains[0].links[1].after: joint 'knuckle' already has link 'proximal' after it");
  json = small_hand();
  json["chains"][0]["links"].erase(1);
  expect_rejected(json, "chains[0].links: joint 'tip_joint' has no link after it");
  json = small_hand();
  json["chains"][0]["links"][0].erase("after");
  expect_rejected(json, "chains[0].links[0]: missing field \"after\"");
  json = small_hand();
  json["chains"][1]["links"][0]["name"] = "proximal";
  expect_rejected(json, "chains[1].links: link name 'proximal' is used twice (also in chains[0])");
  json = small_hand();
  json["chains"][1]["links"][0]["name"] = "palm";
  expect_rejected(json, "link name 'palm' is used twice (also in palm.name)");
  json = small_hand();
  json["chains"][1]["name"] = "finger";
  expect_rejected(json, "chains[1].name: two chains are called 'finger'");
  json = small_hand();
  json["chains"][0]["links"][0]["name"] = "";
  expect_rejected(json, "chains[0].links[0].name: a name must not be empty");
  json = small_hand();
  json["palm"]["after"] = "knuckle";
  expect_rejected(json, "palm: unknown field \"after\"");
  json = small_hand();
  json["chains"][0]["links"][1]["contact"] = "yes";
  expect_rejected(json, "chains[0].links[1].contact: expected true or false, got a string");
  json = small_hand();
  json["chains"][0]["links"][1]["model"] = "sticky";
  expect_rejected(json, "chains[0].links[1].model: unknown contact model \"sticky\" (expected hard or soft)");
  json = small_hand();
  json["chains"][0]["links"][1].erase("torsion");
  expect_rejected(json, "chains[0].links[1]: a soft link needs \"torsion\"");
  json = small_hand();
  json["chains"][0]["links"][0]["torsion"] = 1;
  expect_rejected(json, "chains[0].links[0].torsion: torsion is for soft links only");
  json = small_hand();
  json["chains"][0]["links"][1]["torsion"] = -2;
  expect_rejected(json, "chains[0].links[1].torsion: must be > 0, got -2");
  json = small_hand();
  json["chains"][0]["links"][1]["mu"] = -0.1;
  expect_rejected(json, "chains[0].links[1].mu: mu must be >= 0, got -0.1");
}

TEST(HandJsonErrors, ChainParentsAndCycles) {
  Json json = small_hand();
  json["chains"][1]["parent"] = "forearm";
  expect_rejected(json, "chains[1].parent: no link called 'forearm'");
  json = small_hand();
  json["chains"][1]["parent"] = "jaw";
  expect_rejected(json, "chains[1].parent: 'jaw' is a link of this chain itself");
  json = small_hand();
  json["chains"][0]["parent"] = "jaw";
  json["chains"][1]["parent"] = "distal";
  expect_rejected(json, "parent: the chains' parents form a cycle (");
  EXPECT_THAT(parse_error(json), HasSubstr("finger -> slider -> finger"));
  json = small_hand();
  json["chains"][1]["parent"] = "palm";  // naming the palm is the same as no parent
  EXPECT_EQ(parse(json).joints[2].parent_link, 0);
}

TEST(HandJsonErrors, Shapes) {
  const std::string shape = "palm.shapes[0]";
  Json json = small_hand();
  json["palm"]["shapes"][0]["type"] = "cone";
  expect_rejected(json, shape + ".type: unknown shape type \"cone\" (expected box, capsule, sphere, cylinder or mesh)");
  json = small_hand();
  json["palm"]["shapes"][0]["size"] = {1, -2, 3};
  expect_rejected(json, shape + ".size: every side must be > 0");
  json = small_hand();
  json["palm"]["shapes"][0]["radius"] = 3;
  expect_rejected(json, shape + ": unknown field \"radius\"");
  json = small_hand();
  json["palm"]["shapes"][0].erase("size");
  expect_rejected(json, shape + ": missing field \"size\"");
  json = small_hand();
  json["palm"]["shapes"][0]["role"] = "grip";
  expect_rejected(json, shape + ".role: unknown role \"grip\" (expected pad)");
  json = small_hand();
  json["chains"][0]["links"][0]["shapes"][0].erase("radius");
  expect_rejected(json, "chains[0].links[0].shapes[0]: missing field \"radius\"");
  json = small_hand();
  json["chains"][1]["links"][0]["shapes"][0]["length"] = 0;
  expect_rejected(json, "chains[1].links[0].shapes[0].length: must be > 0, got 0");
  json = small_hand();
  json["chains"][1]["links"][0]["shapes"][0]["axis"] = {0, 0, 0};
  expect_rejected(json, "chains[1].links[0].shapes[0].axis: direction is zero");
  json = small_hand();
  json["palm"]["shapes"] = {{{"type", "mesh"}, {"file", ""}}};
  expect_rejected(json, shape + ".file: a mesh file name must not be empty");
  json = small_hand();
  json["palm"]["shapes"] = Json::object();
  expect_rejected(json, "palm.shapes: expected an array of shapes, got an object");
}

TEST(HandJsonErrors, IgnorePairsApproachTcpAndSearch) {
  Json json = small_hand();
  json["ignore_pairs"] = Json::parse(R"([["palm", "wrist"]])");
  expect_rejected(json, "ignore_pairs[0][1]: no link called 'wrist'");
  json = small_hand();
  json["ignore_pairs"] = Json::parse(R"([["palm", "palm"]])");
  expect_rejected(json, "ignore_pairs[0]: a link is paired with itself");
  json = small_hand();
  json["ignore_pairs"] = Json::parse(R"([["palm"]])");
  expect_rejected(json, "ignore_pairs[0]: expected a [link, link] pair of names");
  json = small_hand();
  json["approach"]["direction"] = {0, 0, 0};
  expect_rejected(json, "approach.direction: direction is zero");
  json = small_hand();
  json["approach"]["up"] = {0, 1, 0};
  expect_rejected(json, "approach: unknown field \"up\"");
  json = small_hand();
  json["tcp"] = {{"xyz", {0, 0}}};
  expect_rejected(json, "tcp.xyz: expected 3 coordinates, got 2");
  json = small_hand();
  json["search"]["posture"] = "spiral";
  expect_rejected(json, "search.posture: unknown posture \"spiral\" (expected barrett, pose or four-finger)");
  json = small_hand();
  json["search"]["posture"] = "barrett";
  expect_rejected(json,
                  "search.preshape_dofs: posture \"barrett\" needs 1 preshape DOFs, the spread q4 (eq. 5.4), got 0");
  json = small_hand();
  json["search"]["preshape_dofs"] = {"bend"};
  expect_rejected(json, "search.preshape_dofs: posture \"pose\" needs 0 preshape DOFs");
  json = small_hand();
  json["search"]["preshape_dofs"] = {"bend", "bend"};
  json["search"]["posture"] = "barrett";
  expect_rejected(json, "search.preshape_dofs[1]: DOF 'bend' is listed twice");
  json = small_hand();
  json["search"]["closing_dofs"] = {"grip"};
  expect_rejected(json, "search.closing_dofs[0]: no DOF called 'grip' (the DOFs are bend, slide)");
  json = small_hand();
  json["dofs"][1]["close"] = 0;
  json["search"]["closing_dofs"] = {"bend", "slide"};
  expect_rejected(json, "search.closing_dofs[1]: DOF 'slide' has close 0: it does not close");
  json = small_hand();
  json["search"]["open_posture"] = {{"slide", 25}};
  expect_rejected(json, "search.open_posture.slide: outside the DOF's range [min, max]");
  json = small_hand();
  json["search"]["open_posture"] = {{"twist", 0}};
  expect_rejected(json, "search.open_posture.twist: no DOF called 'twist'");
  json = small_hand();
  json["search"]["cone_edges"] = 2;
  expect_rejected(json, "search.cone_edges: a friction pyramid needs at least 3 edges, got 2");
  json = small_hand();
  json["search"]["d_back"] = 0;
  expect_rejected(json, "search.d_back: must be > 0, got 0");
  json = small_hand();
  json["search"]["mu"] = -1;
  expect_rejected(json, "search.mu: mu must be >= 0, got -1");
  json = small_hand();
  json["search"]["budget"] = 100;
  expect_rejected(json, "search: unknown field \"budget\"");
}

TEST(HandJsonErrors, OpenPostureAndDefaultsAreInTheFileUnits) {
  Json json = small_hand();
  json["search"]["open_posture"] = {{"bend", 45}, {"slide", 10}};
  const Hand hand = parse(json);
  EXPECT_NEAR(hand.search.open_posture[0], 45 * degree, 1e-15);
  EXPECT_EQ(hand.search.open_posture[1], 10.0);
  // A DOF that does not close opens at the value of its range nearest to 0.
  json = small_hand();
  json["dofs"][0] = {{"name", "bend"}, {"min", -30}, {"max", 30}, {"close", 0}};
  json["chains"][0]["joints"][0].erase("limits");
  EXPECT_EQ(parse(json).search.open_posture[0], 0.0);
  EXPECT_EQ(parse(json).search.closing_dofs, std::vector<int>{1});
}

}  // namespace
}  // namespace poinsot
