// Mesh loading, validation, orientation fixing, mass properties and output (issue 5).

#include <poinsot/geometry/error.h>
#include <poinsot/io/mesh_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace poinsot {
namespace {

const std::string models = "/usr/share/assimp/models";

std::string temporary_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("poinsot_mesh_io_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// a unit-free axis-aligned box [0,a]x[0,b]x[0,c], outward triangles
Triangle_mesh box(double a, double b, double c) {
  Triangle_mesh mesh;
  mesh.vertices = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}, {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
  mesh.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                    {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return mesh;
}


TEST(MeshIo, BoxVolumeCentroidAndRmaxMatchClosedForms) {
  Triangle_mesh mesh = box(2.0, 3.0, 4.0);
  for (Vector3& p : mesh.vertices) p += Vector3(10.0, -5.0, 1.0);
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "box");
  EXPECT_TRUE(loaded.report.closed);
  EXPECT_TRUE(loaded.report.outward);
  EXPECT_EQ(loaded.report.flipped_triangles, 0u);
  EXPECT_EQ(loaded.report.self_intersecting, std::optional<bool>(false));
  EXPECT_NEAR(loaded.volume, 24.0, 1e-12);
  EXPECT_NEAR((loaded.origin - Vector3(11.0, -3.5, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(loaded.r_max, std::sqrt(1.0 + 2.25 + 4.0), 1e-12);
  EXPECT_NEAR(loaded.properties.area, 2 * (6.0 + 8.0 + 12.0), 1e-12);
}

TEST(MeshIo, IcosphereVolumeAndCentroidConvergeToTheBall) {
  const double radius = 2.0;
  const Loaded_mesh loaded = prepare_mesh(icosphere(4, radius), {}, "sphere");
  ASSERT_TRUE(loaded.report.closed);
  ASSERT_TRUE(loaded.report.outward);
  const double ball = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  // an inscribed polyhedron: slightly smaller, within 0.5 % at 5120 triangles
  EXPECT_LT(loaded.volume, ball);
  EXPECT_GT(loaded.volume, 0.995 * ball);
  EXPECT_LT(loaded.origin.norm(), 1e-12);
  EXPECT_NEAR(loaded.r_max, radius, 1e-12);
}

TEST(MeshIo, FlippedFacesOfACubeAreFixed) {
  Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  for (int i : {0, 3, 4, 9}) std::swap(mesh.triangles[i][1], mesh.triangles[i][2]);
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "flipped cube");
  EXPECT_FALSE(loaded.report.consistently_oriented);
  EXPECT_EQ(loaded.report.flipped_triangles, 4u);
  EXPECT_TRUE(loaded.report.outward);
  EXPECT_NEAR(loaded.volume, 1.0, 1e-12);
  // every triangle's normal now points away from the centre
  for (std::size_t i = 0; i < loaded.mesh.size(); ++i) {
    const auto [a, b, c] = loaded.mesh.corners(i);
    EXPECT_GT(triangle_normal(loaded.mesh, i).dot((a + b + c) / 3.0 - loaded.origin), 0.0) << i;
  }
}

TEST(MeshIo, InsideOutCubeIsTurnedOutward) {
  Triangle_mesh mesh = box(1.0, 2.0, 1.0);
  for (Mesh_triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "inside-out cube");
  EXPECT_TRUE(loaded.report.consistently_oriented);
  EXPECT_EQ(loaded.report.flipped_triangles, 12u);
  EXPECT_NEAR(loaded.volume, 2.0, 1e-12);
}

TEST(MeshIo, NestedShellBoundsAHollowVolume) {
  Triangle_mesh outer = box(4.0, 4.0, 4.0);
  Triangle_mesh inner = box(2.0, 2.0, 2.0);
  const auto base = static_cast<std::uint32_t>(outer.vertices.size());
  for (const Vector3& p : inner.vertices) outer.vertices.push_back(p + Vector3(1, 1, 1));
  for (const Mesh_triangle& t : inner.triangles) outer.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  const Loaded_mesh loaded = prepare_mesh(outer, {}, "hollow box");
  EXPECT_EQ(loaded.report.components, 2u);
  EXPECT_TRUE(loaded.report.outward);
  EXPECT_NEAR(loaded.volume, 64.0 - 8.0, 1e-12);  // the inner shell now faces inward
}

TEST(MeshIo, OpenMeshFallsBackToTheAreaCentroid) {
  Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  mesh.triangles.resize(10);  // remove the y = 1 face... and one more: two faces open
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "open box");
  EXPECT_FALSE(loaded.report.closed);
  EXPECT_GT(loaded.report.boundary_edges, 0u);
  EXPECT_EQ(loaded.volume, 0.0);
  EXPECT_NEAR((loaded.origin - loaded.properties.area_centroid).norm(), 0.0, 0.0);
  bool warned = false;
  for (const std::string& w : loaded.report.warnings) warned |= w.find("area centroid") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(MeshIo, SelfIntersectionAndNonManifoldEdgesAreReported) {
  Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  const Triangle_mesh second = box(1.0, 1.0, 1.0);
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vector3& p : second.vertices) mesh.vertices.push_back(p + Vector3(0.5, 0.5, 0.5));
  for (const Mesh_triangle& t : second.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  EXPECT_EQ(prepare_mesh(mesh, {}, "two boxes").report.self_intersecting, std::optional<bool>(true));

  // two cubes touching at one corner (a non-manifold vertex) touch but do not intersect
  Triangle_mesh corner = box(1.0, 1.0, 1.0);
  const auto corner_base = static_cast<std::uint32_t>(corner.vertices.size());
  for (const Vector3& p : second.vertices) corner.vertices.push_back(p + Vector3(1.0, 1.0, 1.0));
  for (const Mesh_triangle& t : second.triangles) {
    Mesh_triangle moved;
    for (int k = 0; k < 3; ++k) moved[k] = t[k] == 0 ? 6 : t[k] + corner_base;  // share the corner (1, 1, 1)
    corner.triangles.push_back(moved);
  }
  EXPECT_EQ(prepare_mesh(corner, {}, "corner cubes").report.self_intersecting, std::optional<bool>(false));
  // a shipped model with non-manifold vertices
  EXPECT_EQ(load_mesh(models + "/STL/sphereWithHole.stl").report.self_intersecting, std::optional<bool>(false));

  Triangle_mesh fin = box(1.0, 1.0, 1.0);
  fin.vertices.push_back({0.5, 0.5, 2.0});
  fin.triangles.push_back({4, 5, 8});  // a fin on the top edge 4-5: three triangles share it
  const Loaded_mesh finned = prepare_mesh(fin, {}, "finned box");
  EXPECT_EQ(finned.report.non_manifold_edges, 1u);
  EXPECT_FALSE(finned.report.closed);
}

TEST(MeshIo, DegenerateTrianglesAreCountedExactly) {
  Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  mesh.vertices.push_back({0.5, 0.0, 0.0});
  mesh.triangles.push_back({0, 8, 1});  // collinear
  mesh.triangles.push_back({0, 0, 1});  // repeated index
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "degenerate");
  EXPECT_EQ(loaded.report.degenerate_triangles, 1u);
  EXPECT_EQ(loaded.report.removed_triangles, 1u);
}

TEST(MeshIo, LoadsEachFormatOfTheTestModels) {
  struct Case {
    std::string file;
    bool closed;      // no boundary edge at all
    bool has_volume;  // some closed component bounds a volume
  };
  // Wuson and the spider are closed bodies with open parts attached (eyes, legs)
  const std::vector<Case> cases = {
      {"OBJ/box.obj", true, true},           {"OBJ/spider.obj", false, true},
      {"STL/Spider_ascii.stl", false, true}, {"STL/Spider_binary.stl", false, true},
      {"STL/sphereWithHole.stl", false, false}, {"STL/Wuson.stl", false, true},
      {"PLY/cube.ply", true, true},          {"PLY/cube_binary.ply", true, true},
      {"OFF/Cube.off", true, true},          {"OFF/Wuson.off", false, true},
      {"glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", true, true},
      {"glTF2/BoxTextured-glTF/BoxTextured.gltf", true, true}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const Loaded_mesh loaded = load_mesh(models + "/" + c.file);
    EXPECT_GT(loaded.mesh.size(), 0u);
    EXPECT_EQ(loaded.report.closed, c.closed);
    EXPECT_EQ(loaded.report.boundary_edges == 0, c.closed);
    EXPECT_GT(loaded.r_max, 0.0);
    EXPECT_EQ(loaded.volume > 0.0, c.has_volume);
    if (c.closed) { EXPECT_TRUE(loaded.report.outward); }
    if (!c.has_volume) { EXPECT_EQ(loaded.origin, loaded.properties.area_centroid); }
  }
  // the same cube in four formats: volume 1 (edge 1) about its centre
  for (const std::string file : {"OBJ/box.obj", "PLY/cube.ply", "PLY/cube_binary.ply", "OFF/Cube.off"}) {
    SCOPED_TRACE(file);
    const Loaded_mesh cube = load_mesh(models + "/" + file);
    const Box_3 box = cube.properties.box;
    const Vector3 extent = box.max - box.min;
    EXPECT_NEAR(cube.volume, extent.prod(), 1e-9);
    EXPECT_NEAR((cube.origin - 0.5 * (box.min + box.max)).norm(), 0.0, 1e-9);
  }
}

TEST(MeshIo, FormatsOfOneModelAgree) {
  // the spider in ascii and binary STL is the same surface
  const Loaded_mesh ascii = load_mesh(models + "/STL/Spider_ascii.stl");
  const Loaded_mesh binary = load_mesh(models + "/STL/Spider_binary.stl");
  EXPECT_EQ(ascii.mesh.size(), binary.mesh.size());
  EXPECT_NEAR(ascii.properties.area, binary.properties.area, 1e-4 * ascii.properties.area);
}

TEST(MeshIo, ScaleChangesUnits) {
  const Loaded_mesh metres = load_mesh(models + "/OFF/Wuson.off");
  Mesh_load_options options;
  options.scale = 1000.0;
  const Loaded_mesh millimetres = load_mesh(models + "/OFF/Wuson.off", options);
  EXPECT_NEAR(millimetres.volume, 1e9 * metres.volume, 1e-9 * millimetres.volume);
  EXPECT_NEAR(millimetres.r_max, 1000.0 * metres.r_max, 1e-9 * millimetres.r_max);
  options.scale = -1.0;
  EXPECT_THROW(load_mesh(models + "/OFF/Wuson.off", options), Error);
}

void expect_one_line_error(const std::string& path, const std::string& fragment) {
  SCOPED_TRACE(path);
  try {
    load_mesh(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find(path), std::string::npos) << message;
    if (!fragment.empty()) {
      EXPECT_NE(message.find(fragment), std::string::npos) << message;
    }
  }
}

TEST(MeshIo, EveryInvalidTestModelIsAOneLineError) {
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(models + "/invalid")) {
    const std::string name = entry.path().filename().string();
    if (name == "malformed2.obj") continue;  // see below: a valid open box
    expect_one_line_error(entry.path().string(), "");
    ++count;
  }
  EXPECT_GE(count, 14u);
  expect_one_line_error(models + "/invalid/OutOfMemory.off", "header declares");
  expect_one_line_error(models + "/invalid/malformed.obj", "");
  expect_one_line_error(models + "/invalid/empty.obj", "empty file");
  expect_one_line_error(models + "/OFF/invalid.off", "");
  // malformed2.obj only references a missing material and has one empty face line: assimp
  // (by design) reads the five remaining quads, an open box
  const Loaded_mesh open_box = load_mesh(models + "/invalid/malformed2.obj");
  EXPECT_EQ(open_box.mesh.size(), 10u);
  EXPECT_EQ(open_box.report.boundary_edges, 4u);
  EXPECT_FALSE(open_box.report.warnings.empty());
}

TEST(MeshIo, MissingUnknownAndTrianglelessFilesAreOneLineErrors) {
  expect_one_line_error(temporary_path("does_not_exist.obj"), "no such file");
  const std::string unknown = temporary_path("mesh.unknownformat");
  write_text(unknown, "this is not a mesh\n");
  expect_one_line_error(unknown, "");
  expect_one_line_error(models + "/OBJ/point_cloud.obj", "no triangles");
  expect_one_line_error(models + "/OBJ/testline.obj", "no triangles");
  expect_one_line_error(models + "/PLY/points.ply", "no triangles");
  const std::string huge = temporary_path("huge.off");
  write_text(huge, "OFF 99999999999 1 0\n0 0 0\n");
  expect_one_line_error(huge, "header declares");
  const std::string huge_ply = temporary_path("huge.ply");
  write_text(huge_ply, "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n0\n");
  expect_one_line_error(huge_ply, "header declares");
  const std::string nan_file = temporary_path("nan.obj");
  write_text(nan_file, "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  try {
    load_mesh(nan_file);
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST(MeshIo, WrittenMarkersReloadAsMeshes) {
  const Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  const std::vector<std::vector<Contact_3>> grasps = {
      {{{0.5, 0.5, 0.0}, {0, 0, 1}, 0.5}, {{0.5, 0.5, 1.0}, {0, 0, -1}, 0.5}},
      {{{0.0, 0.5, 0.5}, {1, 0, 0}, 0.0}}};
  for (const std::string extension : {".ply", ".glb", ".gltf"}) {
    SCOPED_TRACE(extension);
    const std::string path = temporary_path("markers" + extension);
    write_mesh_with_contacts(path, mesh, grasps);
    Mesh_load_options options;
    options.check_self_intersections = false;
    const Loaded_mesh reloaded = load_mesh(path, options);
    // object, 3 spheres of 80 triangles and 3 cones of 2 x 16 triangles
    EXPECT_EQ(reloaded.mesh.size(), 12u + 3u * 80u + 3u * 32u);
    EXPECT_NEAR(bounding_box(reloaded.mesh).min.z(), bounding_box(mesh).min.z() - 0.08 * std::sqrt(3.0), 1e-5);
  }
  const std::string bad = temporary_path("markers.xyz");
  EXPECT_THROW(write_mesh_with_contacts(bad, mesh, grasps), Error);
  EXPECT_FALSE(std::filesystem::exists(bad));
}

}  // namespace
}  // namespace poinsot

// The `poinsot contacts` command line on shipped meshes (exit codes, outputs, bad input).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <sys/wait.h>

namespace poinsot {
namespace {

struct Command_result {
  int status = -1;
  std::string out, err;
};

Command_result run_poinsot(const std::string& arguments) {
  const std::string err_path = temporary_path("stderr.txt");
  const std::string command = std::string(POINSOT_BINARY) + " " + arguments + " 2>" + err_path;
  Command_result result;
  FILE* pipe = popen(command.c_str(), "r");
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  result.err.assign(std::istreambuf_iterator<char>(err), {});
  return result;
}

TEST(ContactsCommand, WritesRankedJsonLinesAndAViewableFile) {
  const std::string out = temporary_path("best.glb");
  std::filesystem::remove(out);
  const Command_result r = run_poinsot("contacts " + models + "/OFF/Wuson.off --count 600 --seed 3 --threads 2 --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::size_t count = 0;
  bool closure_seen_after_non_closure = false, non_closure = false;
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    EXPECT_EQ(j.at("rank").get<std::size_t>(), ++count);
    EXPECT_EQ(j.at("contacts").size(), 3u);
    const bool fc = j.at("closure") == "force_closure";
    closure_seen_after_non_closure |= fc && non_closure;
    non_closure |= !fc;
  }
  EXPECT_GT(count, 50u);
  EXPECT_FALSE(closure_seen_after_non_closure);
  EXPECT_NE(r.err.find("evaluated"), std::string::npos);
  Mesh_load_options options;
  options.check_self_intersections = false;
  EXPECT_GT(load_mesh(out, options).mesh.size(), 3732u);  // the model plus markers
  // the same seed on one thread prints the same candidates
  const Command_result again = run_poinsot("contacts " + models + "/OFF/Wuson.off --count 600 --seed 3 --threads 1");
  EXPECT_EQ(again.out, r.out);
}

TEST(ContactsCommand, BadInputExitsTwoWithOneLineAndNoFile) {
  const std::string out = temporary_path("never.glb");
  std::filesystem::remove(out);
  for (const std::string& input :
       {models + "/invalid/empty.obj", models + "/invalid/OutOfMemory.off", models + "/invalid/malformed.obj",
        models + "/OBJ/point_cloud.obj", temporary_path("missing.stl"), models + "/invalid/readme.txt"}) {
    SCOPED_TRACE(input);
    const Command_result r = run_poinsot("contacts " + input + " --count 10 --out " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("poinsot: error: ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  const Command_result bad_kind = run_poinsot("contacts " + models + "/OFF/Cube.off --kind five-ray");
  EXPECT_EQ(bad_kind.status, 2);
  const Command_result bad_out = run_poinsot("contacts " + models + "/OFF/Cube.off --out " + temporary_path("x.obj"));
  EXPECT_EQ(bad_out.status, 2);
  EXPECT_FALSE(std::filesystem::exists(temporary_path("x.obj")));
}

}  // namespace
}  // namespace poinsot
