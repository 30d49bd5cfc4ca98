// `poinsot synth3d` end to end: the JSON fields, every layout's `problem` decided again by
// `poinsot check3d` unchanged with the same verdict, the glTF drawing, a proven-impossible
// fixture (exit 3 with the reason), the same answer on 1 and 2 threads, bad options (exit 2,
// one line).

#include "support/cli_test.h"
#include "support/test_meshes.h"

#include <poinsot/geometry/mesh.h>

#include <filesystem>
#include <fstream>
#include <iomanip>

namespace poinsot {
namespace {

/// writes the mesh as a Wavefront OBJ file (17 significant digits)
std::string write_obj(const std::filesystem::path& path, const Triangle_mesh& mesh) {
  std::ofstream out(path);
  out << std::setprecision(17);
  for (const Vector3& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const Mesh_triangle& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return path.string();
}

class Synth3dCli : public testing::Cli_test {
 protected:
  std::string cube() { return write_obj(m_dir / "cube.obj", testing::unit_cube()); }
  std::string sphere() { return write_obj(m_dir / "sphere.obj", icosphere(3, 1.0)); }
  static constexpr const char* quick = " --steps 30 --stagnation 12";
};

TEST_F(Synth3dCli, CubeFixtureLayoutsPassCheck3dUnchanged) {
  const std::string out = (m_dir / "fixture.glb").string();
  const testing::Cli_run r = run("synth3d '" + cube() + "' --fixture --top 2 --seed 4 --out '" + out + "'" + quick);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json answer = nlohmann::json::parse(r.out);
  EXPECT_TRUE(answer["feasible"].get<bool>());
  EXPECT_EQ(answer["contacts"], 7);
  EXPECT_EQ(answer["mu"], 0.0);
  EXPECT_EQ(answer["objective"], "dopt");
  EXPECT_EQ(answer["locators"], 6);
  EXPECT_EQ(answer["clamps"], 1);
  EXPECT_EQ(answer["mesh"]["normals"], "flat");
  ASSERT_GE(answer["layouts"].size(), 1u);
  for (const nlohmann::json& layout : answer["layouts"]) {
    EXPECT_EQ(layout["closure"], "force_closure");
    EXPECT_TRUE(layout["exact"].get<bool>());
    EXPECT_TRUE(layout["methods_agree"].get<bool>());
    EXPECT_EQ(layout["locating"]["rank"], 6);
    EXPECT_GT(layout["objective"].get<double>(), 0.0);
    ASSERT_EQ(layout["contacts"].size(), 7u);
    int locators = 0;
    for (std::size_t i = 0; i < 7; ++i) {
      const nlohmann::json& contact = layout["contacts"][i];
      locators += contact["role"] == "locator";
      EXPECT_TRUE(contact["triangle"].is_number_integer());
      EXPECT_EQ(contact["barycentric"].size(), 3u);
      // the problem's contact i is this contact
      EXPECT_EQ(contact["point"], layout["problem"]["contacts"][i]["point"]);
      EXPECT_EQ(layout["problem"]["contacts"][i]["mu"], 0.0);
    }
    EXPECT_EQ(locators, 6);
    const std::string problem = file("problem.json", layout["problem"].dump());
    for (const std::string method : {"fc1", "fc2", "rayshoot", "hull"}) {
      const testing::Cli_run check = run("check3d '" + problem + "' --method " + method);
      ASSERT_EQ(check.status, 0) << check.err;
      const nlohmann::json verdict = nlohmann::json::parse(check.out);
      EXPECT_TRUE(verdict["force_closure"].get<bool>()) << method;
      if (method == "fc1") {
        EXPECT_NEAR(verdict["quality"]["q1"].get<double>(), layout["quality"]["q1"].get<double>(), 1e-12);
      }
    }
  }
  EXPECT_GT(std::filesystem::file_size(out), 1000u);
  EXPECT_EQ(testing::read_text(out).substr(0, 4), "glTF");
}

TEST_F(Synth3dCli, GraspLayoutsCarryTheirQualities) {
  const testing::Cli_run r = run("synth3d '" + cube() + "' --contacts 3 --mu 0.6 --objective q2 --top 2" + quick);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json answer = nlohmann::json::parse(r.out);
  for (const nlohmann::json& layout : answer["layouts"]) {
    EXPECT_EQ(layout["objective"], layout["quality"]["q2"]);
    for (const char* key : {"q1", "q2", "r_ball_l1", "volume"}) EXPECT_TRUE(layout["quality"].contains(key)) << key;
    for (const nlohmann::json& contact : layout["contacts"]) EXPECT_EQ(contact["role"], "finger");
    const std::string problem = file("grasp.json", layout["problem"].dump());
    const testing::Cli_run check = run("check3d '" + problem + "' --method fc2");
    ASSERT_EQ(check.status, 0) << check.err;
    EXPECT_NEAR(nlohmann::json::parse(check.out)["quality"]["q2"].get<double>(), layout["quality"]["q2"].get<double>(),
                1e-12);
  }
}

TEST_F(Synth3dCli, SphereFixtureIsImpossibleAndSaysWhy) {
  const testing::Cli_run r = run("synth3d '" + sphere() + "' --fixture --normals interpolated");
  ASSERT_EQ(r.status, 3) << r.err;
  const nlohmann::json answer = nlohmann::json::parse(r.out);
  EXPECT_FALSE(answer["feasible"].get<bool>());
  EXPECT_TRUE(answer["proven_impossible"].get<bool>());
  EXPECT_NE(answer["reason"].get<std::string>().find("rank at most 3"), std::string::npos) << answer["reason"];
  EXPECT_NE(answer["reason"].get<std::string>().find("passes through the point"), std::string::npos);
  EXPECT_TRUE(answer["layouts"].empty());
  EXPECT_NE(r.err.find("no layout"), std::string::npos);
  // fewer than 7 frictionless contacts
  const testing::Cli_run six = run("synth3d '" + cube() + "' --fixture --contacts 6");
  ASSERT_EQ(six.status, 3) << six.err;
  EXPECT_NE(nlohmann::json::parse(six.out)["reason"].get<std::string>().find("at least 7"), std::string::npos);
}

TEST_F(Synth3dCli, SameSeedSameLayoutsOnOneAndTwoThreads) {
  const std::string mesh = sphere();
  const std::string common = " --contacts 4 --mu 0.4 --top 3 --seed 17" + std::string(quick);
  const testing::Cli_run one = run("synth3d '" + mesh + "' --threads 1" + common);
  const testing::Cli_run two = run("synth3d '" + mesh + "' --threads 2" + common);
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  const nlohmann::json a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  EXPECT_EQ(a["layouts"], b["layouts"]);
  EXPECT_EQ(a["search"]["evaluations"], b["search"]["evaluations"]);
  EXPECT_EQ(a["search"]["per_chain"], b["search"]["per_chain"]);
}

TEST_F(Synth3dCli, RegionsAndSpacingOnTheCommandLine) {
  const testing::Cli_run r =
      run("synth3d '" + cube() +
          "' --contacts 4 --region box:0.4,-1,-1,2,2,2 --min-spacing 0.5 --support-distance 0.1 --top 3" + quick);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const nlohmann::json& layout : nlohmann::json::parse(r.out)["layouts"])
    for (const nlohmann::json& contact : layout["contacts"]) {
      EXPECT_GE(contact["point"][0].get<double>(), 0.4);
      EXPECT_GE(contact["point"][2].get<double>(), 0.1);
    }
  // the file's faces 0-3 are the bottom (z = 0) and the top (z = 1)
  const testing::Cli_run faces = run("synth3d '" + cube() + "' --contacts 4 --region faces:0-1,2-3 --top 2" + quick);
  ASSERT_EQ(faces.status, 0) << faces.err;
  for (const nlohmann::json& layout : nlohmann::json::parse(faces.out)["layouts"])
    for (const nlohmann::json& contact : layout["contacts"]) EXPECT_LE(contact["triangle"].get<int>(), 3);
  // outward normals within 10 degrees of +x or -x: the faces x = 0 and x = 1 (file faces 6, 7, 10, 11)
  const testing::Cli_run cones =
      run("synth3d '" + cube() + "' --contacts 4 --region cone:1,0,0,10 --region cone:-1,0,0,10" + quick);
  ASSERT_EQ(cones.status, 0) << cones.err;
  for (const nlohmann::json& contact : nlohmann::json::parse(cones.out)["layouts"][0]["contacts"]) {
    const int face = contact["triangle"].get<int>();
    EXPECT_TRUE(face == 6 || face == 7 || face == 10 || face == 11) << face;
  }
}

TEST_F(Synth3dCli, RegionsByGroupAndMaterialNamedInTheFile) {
  // a unit cube whose groups are bottom, top and sides, materials steel (bottom, x = 1 and
  // y = 0 sides) and rubber (top, y = 1 and x = 0 sides)
  std::ofstream(m_dir / "parts.mtl") << "newmtl steel\nKd 0.5 0.5 0.5\nnewmtl rubber\nKd 0.1 0.1 0.1\n";
  const std::string mesh = (m_dir / "parts.obj").string();
  std::ofstream(mesh) << "mtllib parts.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\n"
                         "v 0 1 1\ng bottom\nusemtl steel\nf 1 4 3 2\ng top\nusemtl rubber\nf 5 6 7 8\ng sides\n"
                         "usemtl steel\nf 1 2 6 5\nf 2 3 7 6\nusemtl rubber\nf 3 4 8 7\nf 4 1 5 8\n";
  // top and bottom only: every contact pushes along z
  const testing::Cli_run caps = run("synth3d '" + mesh + "' --contacts 4 --region group:top,bottom --top 2" + quick);
  ASSERT_EQ(caps.status, 0) << caps.err;
  for (const nlohmann::json& layout : nlohmann::json::parse(caps.out)["layouts"]) {
    for (const nlohmann::json& contact : layout["problem"]["contacts"])
      EXPECT_NEAR(std::abs(contact["normal"][2].get<double>()), 1.0, 1e-12) << contact;
    // each contact names its part: the top is rubber, the bottom steel
    for (const nlohmann::json& contact : layout["contacts"]) {
      const bool top = contact["point"][2].get<double>() > 0.5;
      EXPECT_EQ(contact["group"], top ? "top" : "bottom") << contact;
      EXPECT_EQ(contact["material"], top ? "rubber" : "steel") << contact;
    }
  }
  // the sides group intersected with steel: the faces x = 1 and y = 0 only, whose inward
  // normals (-x, +y) cannot push the cube along +x: no force closure (exit 3), where the
  // sides alone (their union with steel would too) allow one
  const testing::Cli_run steel_sides =
      run("synth3d '" + mesh + "' --contacts 4 --region group:sides --region material:steel" + quick);
  EXPECT_EQ(steel_sides.status, 3) << steel_sides.out << steel_sides.err;
  EXPECT_EQ(run("synth3d '" + mesh + "' --contacts 4 --region group:sides" + quick).status, 0);
  // a name the file lacks and an empty intersection are bad input
  for (const std::string& region : {std::string("group:handle"), std::string("material:wood"),
                                    std::string("group:top --region material:steel"), std::string("group:")}) {
    const testing::Cli_run r = run("synth3d '" + mesh + "' --contacts 4 --region " + region + quick);
    EXPECT_EQ(r.status, 2) << region << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << region;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << region << "\n" << r.err;
  }
  const testing::Cli_run unknown = run("synth3d '" + mesh + "' --contacts 4 --region group:handle" + quick);
  EXPECT_NE(unknown.err.find("no group 'handle' (it has 'bottom', 'top', 'sides'"), std::string::npos) << unknown.err;
}

TEST_F(Synth3dCli, BadOptionsExitTwoWithOneLine) {
  const std::string mesh = cube();
  for (const std::string& arguments : {std::string("synth3d '") + mesh + "' --contacts 0",
                                       std::string("synth3d '") + mesh + "' --contacts 17",
                                       std::string("synth3d '") + mesh + "' --mu -1",
                                       std::string("synth3d '") + mesh + "' --soft 0",
                                       std::string("synth3d '") + mesh + "' --objective dopt",
                                       std::string("synth3d '") + mesh + "' --objective best",
                                       std::string("synth3d '") + mesh + "' --region sphere:1,2",
                                       std::string("synth3d '") + mesh + "' --region cone:0,0,1",
                                       std::string("synth3d '") + mesh + "' --region box:1,1,1,0,0,0",
                                       std::string("synth3d '") + mesh + "' --region faces:99",
                                       std::string("synth3d '") + mesh + "' --min-spacing -1",
                                       std::string("synth3d '") + mesh + "' --seed -1",
                                       std::string("synth3d '") + mesh + "' --threads 300",
                                       std::string("synth3d '") + mesh + "' --fixture --soft 0.1",
                                       std::string("synth3d '") + mesh + "' --fixture --clamps 3",
                                       std::string("synth3d '") + mesh + "' --out ''",
                                       std::string("synth3d '") + mesh + "' --out '" + (m_dir / "x.stl").string() + "'",
                                       std::string("synth3d '") + mesh + "' --min-spacing 5",
                                       std::string("synth3d '") + (m_dir / "none.obj").string() + "'",
                                       std::string("synth3d")}) {
    const testing::Cli_run r = run(arguments);
    EXPECT_EQ(r.status, 2) << arguments << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << arguments;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << arguments << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("poinsot: error: ", 0), 0u) << arguments << "\n" << r.err;
  }
}

}  // namespace
}  // namespace poinsot
