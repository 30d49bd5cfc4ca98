// Mesh loading and output (issue 5): every format of the shipped test models, bad files as
// one-line errors, and written markers that reload. Validation and repair of the loaded
// mesh are tested in tests/geometry/mesh_repair_test.cpp.

#include "support/test_meshes.h"

#include <poinsot/geometry/error.h>
#include <poinsot/io/mesh_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace poinsot {
namespace {

using testing::box;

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

TEST(MeshIo, ShippedModelWithNonManifoldVerticesDoesNotSelfIntersect) {
  // a shipped model with non-manifold vertices
  EXPECT_EQ(load_mesh(models + "/STL/sphereWithHole.stl").report.self_intersecting, std::optional<bool>(false));
}

TEST(MeshIo, LoadsEachFormatOfTheTestModels) {
  struct Case {
    std::string file;
    bool closed;      // no boundary edge at all
    bool has_volume;  // some closed component bounds a volume
  };
  // Wuson and the spider are closed bodies with open parts attached (eyes, legs)
  const std::vector<Case> cases = {{"OBJ/box.obj", true, true},
                                   {"OBJ/spider.obj", false, true},
                                   {"STL/Spider_ascii.stl", false, true},
                                   {"STL/Spider_binary.stl", false, true},
                                   {"STL/sphereWithHole.stl", false, false},
                                   {"STL/Wuson.stl", false, true},
                                   {"PLY/cube.ply", true, true},
                                   {"PLY/cube_binary.ply", true, true},
                                   {"OFF/Cube.off", true, true},
                                   {"OFF/Wuson.off", false, true},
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
    if (c.closed) {
      EXPECT_TRUE(loaded.report.outward);
    }
    if (!c.has_volume) {
      EXPECT_EQ(loaded.origin, loaded.properties.area_centroid);
    }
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

TEST(MeshIo, MalformedPlyHeadersAreRefusedBeforeAssimpReadsThem) {
  // Found by fuzz_mesh_assimp (issue 11): a control character instead of the line end before
  // end_header made assimp 5.2 read past its buffer (SIGSEGV in `poinsot contacts`).
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\x0f" "end_header\n";
  static const char body_bytes[] =
      "\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80?\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80?\0\0\0\0\0\0\0\0\0\0\0\0\0\0\x80?"
      "\x03\0\0\0\0\x02\0\0\0\x01\0\0\0\x03\0\0\0\0\x01\0\0\0\x03\xff\xff\xff\xff\xff\xff\xff\xff\x02\0\0\0"
      "\x03\0\0\0\x03\0\0\0\0\x03\0\0\0\x02\0\0\0";
  const std::string body(body_bytes, sizeof body_bytes - 1);
  const std::string fuzzed = temporary_path("fuzzed.ply");
  write_text(fuzzed, header + body);
  expect_one_line_error(fuzzed, "PLY header line 8 is malformed: 'property list uchar int vertex_indices?end_header'");
  // the same file with its line end: assimp reads it, and the loader finds the bad index
  std::string fixed = header;
  fixed[fixed.find('\x0f')] = '\n';
  const std::string well_formed = temporary_path("well_formed.ply");
  write_text(well_formed, fixed + body);
  expect_one_line_error(well_formed, "index out of range");
  // Found next by fuzz_mesh_assimp: a first line of "ply" and bytes after it (no end_header
  // either) also made assimp read past its buffer. A file of the same shape, in hexadecimal:
  const std::string hex =
      "706c79ffffffffffffffffffffffffffffffffff0a666f726d61742062696e6172795f6c6974746c655f656e646961"
      "6e20312e300a656c656d656e7420766572746578200a340a70726f706572747920666c6f617420780a70726f7065"
      "72747920666c6f617420790a70726f706572747920666c6f6174207a0a656c656d656e74206661636520340a7072"
      "6f706572746c79206973742075636861722069006e74207665727465785f696e64666c6f617420780a656e645f68"
      "65616465720a0000000000000000000000000000803f0302000000010000000300000000";
  std::string bytes;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) bytes += static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16));
  const std::string magic = temporary_path("magic.ply");
  write_text(magic, bytes);
  expect_one_line_error(magic, "PLY header line 1 is not 'ply'");
  // other malformed headers, and none at its end
  for (const auto& [text, fragment] : std::vector<std::pair<std::string, std::string>>{
           {"ply\nformat ascii 1.0\nelement vertex\nend_header\n", "line 3 is malformed"},
           {"ply\nformat ascii 1.0\nelement vertex 3 extra\nend_header\n", "line 3 is malformed"},
           {"ply\nformat ascii 1.0\nproperty list uchar vertex_indices\nend_header\n", "line 3 is malformed"},
           {"ply\nformat ascii 1.0\ncomment made \x01" "by a tool\nend_header\n", "line 3 is malformed: 'comment made ?by a tool'"},
           {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n", "no end_header"}}) {
    const std::string file = temporary_path("header.ply");
    write_text(file, text);
    expect_one_line_error(file, fragment);
  }
  // every PLY file assimp ships passes the header check (any error is assimp's or the mesh's),
  // Wuson.ply with its line of free text among the declarations too
  for (const auto& entry : std::filesystem::directory_iterator(models + "/PLY")) {
    try {
      (void)load_mesh(entry.path().string());
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).find("PLY header"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("PLY line"), std::string::npos) << e.what();
    }
  }
}

std::string bytes_of_hex(const std::string& hex) {
  std::string bytes;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) bytes += static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16));
  return bytes;
}

/// The OFF file found by fuzz_mesh_assimp (issue 11; fuzz/corpus/mesh_assimp/found-off-face-line
/// without its first byte, the fuzz target's format selector): a cube's header and vertices,
/// then face lines starting with non-digit bytes and text from an STL file. assimp 5.2's OFF
/// importer died of SIGSEGV on it (it ran past its face array).
const std::string fuzzed_off = bytes_of_hex(
    "4f46460a38203620300a30203020300a31203020300a31203120300a30203120300a30203020310a31203020310a31"
    "203120310a30203120310ac3df3020332032203120370a342030203120203120300a7665727465782031203020300a65"
    "6e646c6f6f700a656e6466616365740a6661636574206e6f726d616c2030203020300a6f757465b172206c6f6f700a76"
    "65616c2030203020300a6f75746572206c6f6f700a7665727465782030203020300a7665727465782030203020310a76"
    "65727465782030203120300a656e646c6f6f700a656e6466616365740a656e64736f6c6964203520340a3420313b3220"
    "3620350a3420322033203620360a3420132030203420370a");

/// A tetrahedron in Collada (fuzz/corpus/mesh_assimp/found-collada-p-letter without the fuzz
/// target's format byte) whose <p> index list holds a letter: assimp 5.2's Collada importer
/// appended zeros for ever on it (all the memory, then a libFuzzer timeout; issue 11).
const std::string collada_tetrahedron =
    "<?xml version=\"1.0\"?>\n"
    "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
    "<asset><unit name=\"centimeter\" meter=\"0.01\"/><up_axis>Z_UP</up_axis></asset>\n"
    "<library_geometries><geometry id=\"g\"><mesh>\n"
    "<source id=\"p\"><float_array id=\"pa\" count=\"12\">0 0 0 1 0 0 0 1 0 0 0 1</float_array>\n"
    "<technique_common><accessor source=\"#pa\" count=\"4\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
    "<vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices>\n"
    "<triangles count=\"4\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>0 2 1 y 1 3 1 2 3 0 3 2</p></triangles>\n"
    "</mesh></geometry></library_geometries>\n"
    "<library_visual_scenes><visual_scene id=\"s\"><node id=\"n\"><instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes>\n"
    "<scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>\n";

TEST(MeshIo, ColladaIndexListsWithWordsAreRefusedBeforeAssimpReadsThem) {
  const std::string fuzzed = temporary_path("fuzzed.dae");
  write_text(fuzzed, collada_tetrahedron);
  expect_one_line_error(fuzzed, "Collada line 8: <p> holds 'y' where only integers belong");
  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = collada_tetrahedron;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  // the same list with an index where the letter was: the tetrahedron loads
  const std::string good = temporary_path("tetrahedron.dae");
  write_text(good, with("0 2 1 y 1 3", "0 2 1 0 1 3"));
  EXPECT_EQ(load_mesh(good).mesh.size(), 4u);
  // a CDATA section is the element's text too
  const std::string cdata = temporary_path("cdata.dae");
  write_text(cdata, with("<p>0 2 1 y 1 3 1 2 3 0 3 2</p>", "<p><![CDATA[0 2 1 0 x 3 1 2 3 0 3 2]]></p>"));
  expect_one_line_error(cdata, "Collada line 8: <p> holds 'x'");
  // a paragraph of an <extra> technique outside <mesh>, and a comment inside it, are not indices
  const std::string extra = temporary_path("extra.dae");
  write_text(extra, with("0 2 1 y 1 3", "0 2 1 0 1 3")
                        .replace(collada_tetrahedron.find("<library_visual_scenes>"), 0,
                                 "<extra><technique profile=\"notes\"><p>a paragraph</p></technique></extra>\n")
                        .replace(collada_tetrahedron.find("<vertices"), 0, "<!-- <p>not a list</p> -->"));
  EXPECT_EQ(load_mesh(extra).mesh.size(), 4u);
}

TEST(MeshIo, GlbChunksLongerThanTheFileAreRefusedBeforeAssimpReadsThem) {
  // Found by fuzz_mesh_assimp (fuzz/corpus/mesh_assimp/found-glb-chunk-length): a 373-byte GLB
  // whose JSON chunk declares 4 127 195 672 bytes made assimp 5.2 allocate and clear 4 GB.
  const std::string good = temporary_path("box.glb");
  write_mesh_with_contacts(good, box(1.0, 1.0, 1.0), std::vector<std::vector<Contact_3>>{});
  EXPECT_EQ(load_mesh(good).mesh.size(), 12u);
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(bytes.size(), 28u);
  auto with_word = [&](std::size_t at, std::uint32_t value) {
    std::string text = bytes;
    for (int i = 0; i < 4; ++i) text[at + static_cast<std::size_t>(i)] = static_cast<char>(value >> (8 * i) & 0xFF);
    return text;
  };
  const std::string json = temporary_path("json.glb");
  write_text(json, with_word(12, 0xF6000218u));
  expect_one_line_error(json, "GLB header declares a JSON chunk of 4127195672 bytes but the file has only");
  // the binary chunk after the JSON (padded to 4 bytes)
  const std::uint32_t json_length = static_cast<std::uint8_t>(bytes[12]) | static_cast<std::uint8_t>(bytes[13]) << 8 |
                                    static_cast<std::uint8_t>(bytes[14]) << 16 |
                                    static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[15])) << 24;
  const std::string binary = temporary_path("binary.glb");
  write_text(binary, with_word(20 + json_length + (4 - json_length % 4) % 4, 0xFFFFFFF0u));
  expect_one_line_error(binary, "GLB header declares a binary chunk of 4294967280 bytes");
  // the same bytes under another extension are not read as GLB, and not checked as one
  const std::string other = temporary_path("json.obj");
  write_text(other, with_word(12, 0xF6000218u));
  EXPECT_THROW(
      {
        try {
          (void)load_mesh(other);
        } catch (const Error& error) {
          EXPECT_EQ(std::string(error.what()).find("GLB header"), std::string::npos) << error.what();
          throw;
        }
      },
      Error);
}

// assimp chooses an importer by extension, but among the two that claim ".glb" (glTF 1 and 2)
// neither accepts an OFF text, and its signature search then reads the file as OFF: the OFF
// checks must follow the importer assimp will use, not the extension (fuzz_mesh_assimp: a
// ".glb" holding a malformed OFF crashed assimp's OFF importer).
TEST(MeshIo, OffTextUnderAnotherExtensionIsCheckedAsTheOffAssimpReads) {
  const std::string bad_faces = "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n4 0 3 2 1\n4 4 5\x06 7\n";
  for (const std::string name : {"off_text.glb", "off_text.gltf"}) {
    SCOPED_TRACE(name);
    const std::string path = temporary_path(name);
    write_text(path, bad_faces);
    expect_one_line_error(path, "OFF line 12: control character (byte 6)");
  }
  // a good OFF cube under ".glb" is read (by assimp's OFF importer) like the ".off" file
  const std::string cube = temporary_path("cube_off_text.glb");
  write_text(cube, "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                   "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  EXPECT_EQ(load_mesh(cube).mesh.size(), 12u);
}

TEST(MeshIo, MalformedOffBodiesAreRefusedBeforeAssimpReadsThem) {
  const std::string fuzzed = temporary_path("fuzzed.off");
  write_text(fuzzed, fuzzed_off);
  expect_one_line_error(fuzzed, "OFF line 11: face 0 does not start with its number of corners: '??0 3 2 1 7'");
  // the same cube with good faces loads: a closed box of 12 triangles
  const std::string cube_head = "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
  const std::string cube_faces = "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  const std::string cube = temporary_path("cube.off");
  write_text(cube, "# a unit cube\n" + cube_head + cube_faces + "# end\n");
  const Loaded_mesh loaded = load_mesh(cube);
  EXPECT_EQ(loaded.mesh.size(), 12u);
  EXPECT_EQ(loaded.report.boundary_edges, 0u);
  EXPECT_NEAR(loaded.volume, 1.0, 1e-12);
  // every other way an OFF body lies, each with its line (a comment line and the header count)
  const std::string five_faces = cube_faces.substr(0, cube_faces.rfind("4 3"));
  for (const auto& [text, fragment] : std::vector<std::pair<std::string, std::string>>{
           {"# only a comment\n", "OFF file has no header"},
           {"8 6 0\n0 0 0\n", "OFF line 1: no OFF header"},
           {"4OFF\n8 6 0\n", "OFF line 1: header '4OFF' is not read"},
           {"OFF\n8 6\n", "OFF line 2: expected the vertex, face and edge counts"},
           {"OFF\n8 6 0 9\n", "OFF line 2: expected the vertex, face and edge counts"},
           {"OFF\n4294967304 6 0\n", "4294967304"},  // 2^32 + 8: assimp would read 8
           {"OFF\n0 6 0\n", "OFF line 2: the header declares no vertices"},
           {"OFF\n8 0 0\n", "OFF line 2: the header declares no faces"},
           {cube_head + five_faces, "OFF line 15: the file ends after 5 of the 6 faces the header declares (line 2)"},
           {"OFF\n9 6 0\n" + cube_head.substr(10) + cube_faces, "OFF line 16: the file ends after 5 of the 6 faces"},
           {"OFF\n9 6 0\n0 0 0\n", "OFF line 3: the file ends after 1 of the 9 vertices the header declares (line 2)"},
           {cube_head.substr(0, 16) + "\n1 0 0 \n" + cube_head.substr(22) + cube_faces, ""},  // a trailing space is fine
           {cube_head.substr(0, 16) + "1 x 0\n" + cube_head.substr(22) + cube_faces,
            "OFF line 4: vertex 1 does not start with three decimal coordinates: '1 x 0'"},
           {cube_head.substr(0, 16) + "1,5 0 0\n" + cube_head.substr(22) + cube_faces, "vertex 1 does not start"},
           {cube_head.substr(0, 16) + "   \n" + cube_head.substr(16) + cube_faces, "OFF line 4: vertex 1 does not"},
           {cube_head + "# a comment among the faces\n" + cube_faces, "OFF line 11: face 0 does not start"},
           {cube_head + "0\n" + cube_faces, "OFF line 11: face 0 has 0 corners"},
           {cube_head + "10 0 1 2 3 4 5 6 7 0 1\n" + cube_faces, "face 0 has 10 corners (assimp 5.2 reads faces of 1 to 9"},
           {cube_head + "4 0 3 2\n" + cube_faces, "OFF line 11: face 0 declares 4 corners but lists 3 words"},
           {cube_head + "4 0 3 2 8\n" + cube_faces, "face 0 corner 4 is vertex 8 but the header declares 8 vertices"},
           {cube_head + "4 0 +3 2 1\n" + cube_faces, "face 0 corner 2 '+3' is not a vertex index"},
           {cube_head + "4 0 3 2 1 red\n" + cube_faces, "face 0 has 'red' after its 4 corners"},
           {cube_head + "4 0 3 2 1 0.5 0.5 0.5 # grey\n" + cube_faces.substr(10), ""},  // a colour and a comment
           {cube_head + cube_faces + "3 0 1 2\n", "OFF line 17: more lines than the 8 vertices and 6 faces"},
           {cube_head + cube_faces.substr(0, 10) + "4 4 5 \x01" "6 7\n", "OFF line 12: control character (byte 1) at byte 7"},
           {"OFF\r\n8 6 0\r\n" + cube_head.substr(10) + "4 0 3 2 1\r" + cube_faces.substr(10, 19) +
                "\r\n3 9 1 2\n3 0 1 2\n3 0 1 2\n",
            "OFF line 14: face 3 corner 1 is vertex 9"},
           {cube_head + std::string(4096, ' ') + "\n" + cube_faces, "OFF line 11 is 4096 bytes long"}}) {
    const std::string file = temporary_path("body.off");
    write_text(file, text);
    if (fragment.empty()) {
      EXPECT_EQ(load_mesh(file).mesh.size(), 12u) << text;
    } else {
      expect_one_line_error(file, fragment);
    }
  }
  // an OFF file under another name is checked when assimp would read it as OFF: an extension
  // no importer claims and "off" as the first three bytes
  const std::string other_name = temporary_path("fuzzed.mesh_of_unknown_kind");
  write_text(other_name, fuzzed_off);
  expect_one_line_error(other_name, "OFF line 11: face 0 does not start");
  // every OFF file assimp ships passes the check or fails it with a line (invalid.off: its
  // counts line has two counts)
  for (const std::string file : {"OFF/Cube.off", "OFF/Wuson.off"}) EXPECT_GT(load_mesh(models + "/" + file).mesh.size(), 0u);
  expect_one_line_error(models + "/OFF/invalid.off", "OFF line 2: expected the vertex, face and edge counts");
}

TEST(MeshIo, AsciiPlyBodiesThatDoNotMatchTheirHeaderAreRefused) {
  // assimp 5.2 reads a line per element and takes whatever it finds there: these files gave
  // meshes unlike what they say (a 255-corner face from three values, zeros for words)
  const std::string header =
      "ply\nformat ascii 1.0\ncomment a tetrahedron\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const std::string good = temporary_path("tetra.ply");
  write_text(good, header + vertices + "\n" + faces + "\n");  // empty lines are skipped, as assimp does
  const Loaded_mesh tetra = load_mesh(good);
  EXPECT_EQ(tetra.mesh.size(), 4u);
  EXPECT_NEAR(tetra.volume, 1.0 / 6.0, 1e-12);
  for (const auto& [text, fragment] : std::vector<std::pair<std::string, std::string>>{
           {header + vertices + "255 0 2 1\n" + faces.substr(8), "PLY line 15: 'face' 0 property 0 declares 255 values"},
           {header + vertices + "3 x y z\n" + faces.substr(8), "PLY line 15: 'face' 0 value 'x' is not a decimal number"},
           {header + vertices + "3 0 2 1 7\n" + faces.substr(8), "'face' 0 has more values than its 1 properties"},
           {header + "0 0\n" + vertices.substr(6) + faces, "PLY line 11: 'vertex' 0 has 2 values, fewer than its properties"},
           {header + vertices + "x 0 2 1\n" + faces.substr(8), "'face' 0 property 0 does not start with its number"},
           {header + vertices + faces.substr(0, 16), "PLY line 16: the file ends after 2 of the 4 'face' elements"},
           {header + vertices + faces + "3 0 1 2\n", "PLY line 19: more lines than the elements the header declares"},
           {header + vertices + faces.substr(0, 8) + "3 0 1\x01 3\n" + faces.substr(16), "PLY line 16: control character"}}) {
    const std::string file = temporary_path("body.ply");
    write_text(file, text);
    expect_one_line_error(file, fragment);
  }
}

bool warns(const Loaded_mesh& loaded, const std::string& fragment);

TEST(MeshIo, FlatClosedShellsThatIntersectAreOrientedPartByPart) {
  // Found by fuzz_mesh_binary_stl (issue 11; fuzz/corpus/mesh_binary_stl/
  // found-flat-shells-cgal-assertion): a binary STL of 6 records, coordinates about 1e-19,
  // that is two flat closed shells (each two triangles back to back) after the 2 triangles
  // with a repeated vertex go. Orienting the whole closed mesh with CGAL's
  // orient_to_bound_a_volume broke its precondition (no self-intersection) and tripped its
  // coplanarity assertion (an abort where CGAL's assertions are on); such a mesh is now
  // oriented part by part.
  const std::string body = bytes_of_hex(
      "2020202020202020202020202020202020202020202020202020202020202020202020202020202020202020202020202027"
      "202020202020202020202020202020020000000000000000000000000000002000c07f00000000000000000000803f000000"
      "0000000000000000000000803f00000020202020202020202020202020202020200000000000000000000000000000000000"
      "0000000000202020202020202020202020202020202020202020202020202020202020202020202020202020202020202027"
      "202020202020202020202020202020020000000000000000000000000000002000c07f00000000000000000000803f000000"
      "0000000000000000000000803f00000020202020202020202020202020202020200000000000000000000000000000000000");
  const std::string file = temporary_path("flat_shells.stl");
  write_text(file, std::string(80, ' ') + bytes_of_hex("06000000") + body);
  const Loaded_mesh loaded = load_mesh(file);
  EXPECT_EQ(loaded.mesh.size(), 4u);
  EXPECT_TRUE(loaded.report.closed);
  EXPECT_EQ(loaded.report.self_intersecting, std::optional<bool>(true));
  EXPECT_TRUE(warns(loaded, "surface intersects itself"));
  EXPECT_EQ(loaded.volume, 0.0);
}

bool warns(const Loaded_mesh& loaded, const std::string& fragment) {
  for (const std::string& w : loaded.report.warnings)
    if (w.find(fragment) != std::string::npos) return true;
  return false;
}

TEST(MeshIo, SourceTrianglesAreTheFilesFaceNumbers) {
  // six quads, two triangles each
  const Loaded_mesh box = load_mesh(models + "/OBJ/box.obj");
  ASSERT_EQ(box.source_triangle.size(), 12u);
  std::vector<std::uint32_t> per_face(6, 0);
  for (std::uint32_t face : box.source_triangle) {
    ASSERT_LT(face, 6u);
    ++per_face[face];
  }
  EXPECT_EQ(per_face, std::vector<std::uint32_t>(6, 2));
  // one concave 66-gon: 64 triangles, all of face 0
  const Loaded_mesh concave = load_mesh(models + "/OBJ/concave_polygon.obj");
  EXPECT_EQ(concave.source_triangle, std::vector<std::uint32_t>(64, 0));
  // a triangle file with a face dropped (repeated vertex) and a line: later faces keep their
  // numbers
  const std::string path = temporary_path("dropped.obj");
  write_text(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 1 2\nl 1 4\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
  const Loaded_mesh tetrahedron = load_mesh(path);
  ASSERT_EQ(tetrahedron.mesh.size(), 4u);
  EXPECT_EQ(tetrahedron.report.removed_triangles, 1u);
  EXPECT_EQ(tetrahedron.report.ignored_primitives, 1u);
  EXPECT_TRUE(tetrahedron.report.closed);
  EXPECT_EQ(tetrahedron.source_triangle, (std::vector<std::uint32_t>{0, 3, 4, 5}));
}

/// a unit cube in OBJ with groups (bottom, top, sides) and materials (steel, rubber); the
/// sides group has both materials, so assimp splits it into two meshes
const char* grouped_cube_obj =
    "mtllib grouped.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\no body\n"
    "g bottom\nusemtl steel\nf 1 4 3 2\ng top\nusemtl rubber\nf 5 6 7 8\ng sides\nusemtl steel\nf 1 2 6 5\n"
    "f 2 3 7 6\nusemtl rubber\nf 3 4 8 7\nf 4 1 5 8\n";

/// returns the outward unit normal of triangle `t`
Vector3 outward_normal(const Triangle_mesh& mesh, std::size_t t) {
  const auto& [a, b, c] = mesh.triangles[t];
  return (mesh.vertices[b] - mesh.vertices[a]).cross(mesh.vertices[c] - mesh.vertices[a]).normalized();
}

TEST(MeshIo, GroupsAndMaterialsNameTheirTriangles) {
  write_text(temporary_path("grouped.mtl"), "newmtl steel\nKd 0.5 0.5 0.5\nnewmtl rubber\nKd 0.1 0.1 0.1\n");
  const std::string path = temporary_path("grouped.obj");
  write_text(path, grouped_cube_obj);
  const Loaded_mesh cube = load_mesh(path);
  ASSERT_EQ(cube.mesh.size(), 12u);
  ASSERT_EQ(cube.triangle_part.size(), 12u);
  ASSERT_EQ(cube.parts.size(), 4u);
  auto count = [](const std::vector<bool>& mask) { return std::count(mask.begin(), mask.end(), true); };
  const std::vector<std::string> top{"top"}, sides{"sides"}, rubber{"rubber"}, steel_and_top{"steel", "top"};
  const std::vector<bool> top_mask = triangles_named(cube, Part_name::group, top, "test");
  EXPECT_EQ(count(top_mask), 2);
  for (std::size_t t = 0; t < 12; ++t) {
    if (top_mask[t]) {
      EXPECT_GT(outward_normal(cube.mesh, t).z(), 0.999);
    }
  }
  // the sides group covers both of its per-material meshes
  EXPECT_EQ(count(triangles_named(cube, Part_name::group, sides, "test")), 8);
  // rubber: the top and the faces y = 1 and x = 0
  const std::vector<bool> rubber_mask = triangles_named(cube, Part_name::material, rubber, "test");
  EXPECT_EQ(count(rubber_mask), 6);
  for (std::size_t t = 0; t < 12; ++t) {
    const Vector3 n = outward_normal(cube.mesh, t);
    EXPECT_EQ(rubber_mask[t], n.z() > 0.999 || n.y() > 0.999 || n.x() < -0.999) << t;
  }
  // a name the file does not have: one line listing the names it has
  try {
    (void)triangles_named(cube, Part_name::material, steel_and_top, "--region material");
    FAIL() << "no error for an unknown material";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("--region material: the mesh has no material 'top'"), std::string::npos) << message;
    EXPECT_NE(message.find("'steel'"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  // binary STL names no parts
  const std::string stl = temporary_path("unnamed.stl");
  std::string binary(80, ' ');
  const std::uint32_t one = 1;
  binary.append(reinterpret_cast<const char*>(&one), 4);
  const float record[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
  binary.append(reinterpret_cast<const char*>(record), sizeof record);
  binary.append(2, '\0');
  write_text(stl, binary);
  const Loaded_mesh unnamed = load_mesh(stl);
  EXPECT_TRUE(unnamed.parts.empty());
  EXPECT_THROW((void)triangles_named(unnamed, Part_name::group, top, "test"), Error);
}

TEST(MeshIo, UnitConversionsAreReported) {
  // assimp applies Collada's <unit meter="0.01"> and <up_axis> to the root node
  const Loaded_mesh duck = load_mesh(models + "/Collada/duck.dae");
  EXPECT_TRUE(warns(duck, "Collada unit: coordinates multiplied by 0.01")) << duck.report.warnings.size();
  EXPECT_LT((duck.properties.box.max - duck.properties.box.min).maxCoeff(), 5.0);  // metres, not centimetres
  EXPECT_TRUE(warns(load_mesh(models + "/Collada/cube_tristrips.dae"), "Collada up axis"));
  EXPECT_TRUE(warns(load_mesh(models + "/FBX/box.fbx"), "FBX unit: 1 file unit = 100 cm"));
  EXPECT_FALSE(warns(load_mesh(models + "/OFF/Cube.off"), "unit"));
}

TEST(MeshIo, CoordinatesFarFromTheOriginForTheirSizeAreReported) {
  // assimp reads single precision: 1e5 away, a unit tetrahedron keeps about 7e-3 of its size
  auto tetrahedron = [](double offset) {
    std::ostringstream text;
    text.precision(17);
    for (const Vector3& p : {Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1)})
      text << "v " << p.x() + offset << ' ' << p.y() << ' ' << p.z() << '\n';
    text << "f 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
    return text.str();
  };
  const std::string far = temporary_path("far.obj"), near = temporary_path("near.obj");
  write_text(far, tetrahedron(1e5));
  write_text(near, tetrahedron(10.0));
  EXPECT_TRUE(warns(load_mesh(far), "single precision"));
  EXPECT_FALSE(warns(load_mesh(near), "single precision"));
}

TEST(MeshIo, MirroringNodeTransformsKeepTheFilesInwardSide) {
  // one triangle, counter-clockwise about +z in its node, mirrored in x by the node: the
  // loaded triangle still faces +z (the side the file's winding gives, glTF 2.0 3.7.2.1)
  const std::string path = temporary_path("mirrored.gltf");
  // positions (0,0,0) (1,0,0) (0,1,0) as float32, indices 0 1 2 as uint16 (+ padding)
  const std::string buffer = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA=";
  write_text(
      path,
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
      R"("nodes":[{"mesh":0,"scale":[-1,1,1]}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      R"("buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,)" +
          buffer +
          R"("}],)"
          R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],)"
          R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},)"
          R"({"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})");
  Mesh_load_options options;
  options.check_self_intersections = false;
  const Loaded_mesh loaded = load_mesh(path, options);
  ASSERT_EQ(loaded.mesh.size(), 1u);
  EXPECT_LT(bounding_box(loaded.mesh).min.x(), -0.5);  // mirrored
  EXPECT_GT(triangle_normal(loaded.mesh, 0).z(), 0.0);
}

TEST(MeshIo, WrittenMarkersReloadAsMeshes) {
  const Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  const std::vector<std::vector<Contact_3>> grasps = {
      {{{0.5, 0.5, 0.0}, {0, 0, 1}, 0.5}, {{0.5, 0.5, 1.0}, {0, 0, -1}, 0.5}}, {{{0.0, 0.5, 0.5}, {1, 0, 0}, 0.0}}};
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

#include <sys/wait.h>
#include <cstdio>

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
  const Command_result r =
      run_poinsot("contacts " + models + "/OFF/Wuson.off --count 600 --seed 3 --threads 2 --out " + out);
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

TEST(ContactsCommand, TopKeepsOnlyThePrintedCandidatesWithTheSameOutput) {
  // --top keeps a bounded heap of the best: the same lines and counts as the full ranking's
  for (const std::string rank : {"q1", "q2", "r_ball"}) {
    SCOPED_TRACE(rank);
    const std::string common = "contacts " + models + "/OFF/Wuson.off --count 800 --seed 5 --threads 2 --rank " + rank;
    const Command_result all = run_poinsot(common);
    const Command_result top = run_poinsot(common + " --top 6 --hull-count 4");
    const Command_result all_hull = run_poinsot(common + " --hull-count 4");
    ASSERT_EQ(all.status, 0) << all.err;
    ASSERT_EQ(top.status, 0) << top.err;
    std::istringstream lines(all_hull.out);
    std::string first_six;
    for (std::string line; first_six.size() < top.out.size() && std::getline(lines, line);) first_six += line + "\n";
    EXPECT_EQ(top.out, first_six);
    EXPECT_EQ(std::count(top.out.begin(), top.out.end(), '\n'), 6);
    // the summary's counts (all but the times)
    auto counts = [](const std::string& err) {
      const std::size_t at = err.find("trials");
      return err.substr(at, err.find(" s (", at) - at - 6);
    };
    EXPECT_EQ(counts(top.err), counts(all.err));
  }
}

TEST(ContactsCommand, TriangleNumbersAreTheFilesFaces) {
  // a tetrahedron whose file starts with a face that is dropped (repeated vertex): the
  // printed triangle of each contact is the file's face the contact lies on
  const std::string path = temporary_path("tetrahedron.obj");
  write_text(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 1 2\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
  const std::vector<Vector3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::array<int, 3>> faces = {{0, 0, 1}, {0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  const Command_result r = run_poinsot("contacts " + path + " --count 200 --seed 2");
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::size_t contacts = 0;
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json candidate = nlohmann::json::parse(line);
    for (const auto& contact : candidate.at("contacts")) {
      const std::size_t face = contact.at("triangle").get<std::size_t>();
      ASSERT_GE(face, 1u);
      ASSERT_LT(face, faces.size());
      const auto& f = faces[face];
      const Vector3 normal = (v[f[1]] - v[f[0]]).cross(v[f[2]] - v[f[0]]).normalized();
      const Vector3 point(contact.at("point")[0].get<double>(), contact.at("point")[1].get<double>(),
                          contact.at("point")[2].get<double>());
      EXPECT_NEAR(normal.dot(point - v[f[0]]), 0.0, 1e-6) << line;  // Embree's hit, in single precision
      ++contacts;
    }
  }
  EXPECT_GT(contacts, 10u);
}

TEST(BenchMeshCommand, PrintsTheStagesAndComparesWholeProcesses) {
  // smoke test on a shipped model; this build stands in for the baseline
  const Command_result r = run_poinsot("bench mesh " + models + "/OFF/Wuson.off --runs 1 --count 20 --baseline " +
                                       std::string(POINSOT_BINARY));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| Wuson.off | 3732 | no | 54 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| cylinder with 10 000-segment fan caps | 40000 | no |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| Wuson.off | this |"), std::string::npos) << r.out;
}

TEST(MeshCommands, HelpSaysWhichSideOfAnOpenMeshIsInside) {
  // issue 11: the inward side of an open mesh is its file's winding, said in every mesh
  // command's --help
  for (const std::string command : {"contacts", "synth3d", "grasp"}) {
    const Command_result help = run_poinsot(command + " --help");
    EXPECT_EQ(help.status, 0) << command;
    EXPECT_NE(help.out.find("An open mesh, or an open part of one, keeps its file's winding"), std::string::npos)
        << command << ": " << help.out;
    EXPECT_NE(help.out.find("corners turn clockwise"), std::string::npos) << command;
  }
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
  // the OFF file fuzz_mesh_assimp found (a SIGSEGV inside assimp before the OFF check)
  const std::string fuzzed = temporary_path("fuzzed_face_line.off");
  write_text(fuzzed, fuzzed_off);
  const Command_result off = run_poinsot("contacts " + fuzzed + " --count 10 --out " + out);
  EXPECT_EQ(off.status, 2);
  EXPECT_EQ(off.err, "poinsot: error: " + fuzzed +
                         ": OFF line 11: face 0 does not start with its number of corners: '??0 3 2 1 7'\n");
  EXPECT_TRUE(off.out.empty());
  EXPECT_FALSE(std::filesystem::exists(out));
  const Command_result bad_kind = run_poinsot("contacts " + models + "/OFF/Cube.off --kind five-ray");
  EXPECT_EQ(bad_kind.status, 2);
  const Command_result bad_out = run_poinsot("contacts " + models + "/OFF/Cube.off --out " + temporary_path("x.obj"));
  EXPECT_EQ(bad_out.status, 2);
  EXPECT_FALSE(std::filesystem::exists(temporary_path("x.obj")));
}

}  // namespace
}  // namespace poinsot
