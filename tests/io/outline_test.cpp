// Planar part outlines from JSON, DXF (dxflib) and SVG (tinyxml2): the same part gives the
// same boundary and the same synthesised layouts; bad files name the problem and where.

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon_boundary.h>
#include <poinsot/io/outline.h>

#include "support/error_message.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdio>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <filesystem>
#include <fstream>
#include <numbers>

namespace poinsot {
namespace {

const std::string data = std::string(POINSOT_DATA_DIR) + "/synthesis/";

std::string write_temp(const std::string& name, const std::string& content) {
  const auto path = std::filesystem::temp_directory_path() / ("poinsot_outline_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << content;
  return path.string();
}

using poinsot::testing::error_of;

std::string dxf(const std::string& entities) { return "0\nSECTION\n2\nENTITIES\n" + entities + "0\nENDSEC\n0\nEOF\n"; }

TEST(Outline, JsonDxfAndSvgOfTheSamePartGiveTheSameVertices) {
  const Outline json = read_outline(data + "l_shape.json");
  const Outline dxf_outline = read_outline(data + "l_shape.dxf");
  const Outline svg = read_outline(data + "l_shape.svg");
  const std::vector<Vector2> expected = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};
  for (const Outline* outline : {&json, &dxf_outline, &svg}) {
    EXPECT_TRUE(outline->polygonal()) << outline->source;
    EXPECT_EQ(outline->vertices(), expected) << outline->source;
  }
}

/// runs the command and returns its standard output.
std::string run(const std::string& command) {
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return output;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  ::pclose(pipe);
  return output;
}

TEST(Outline, JsonDxfAndSvgGiveTheSameLayouts) {
  // End to end through `poinsot synth2d`: the layouts (positions, contacts, qualities,
  // verdicts) are identical whichever file format holds the part.
  std::vector<nlohmann::json> layouts;
  for (const char* file : {"l_shape.json", "l_shape.dxf", "l_shape.svg"}) {
    const std::string output = run(std::string(POINSOT_BINARY) + " synth2d " + data + file +
                                   " --contacts 3 --mu 0.4 --top 3 --seed 4 --steps 15 2>/dev/null");
    const nlohmann::json answer = nlohmann::json::parse(output);
    ASSERT_TRUE(answer.at("feasible").get<bool>()) << file;
    layouts.push_back(answer.at("layouts"));
  }
  EXPECT_FALSE(layouts[0].empty());
  EXPECT_EQ(layouts[1], layouts[0]);
  EXPECT_EQ(layouts[2], layouts[0]);
}

TEST(Outline, ProblemFilesObjectPolygonIsAccepted) {
  const Outline outline =
      parse_outline_json(R"({"dimension": 2, "mu": 0.3, "object": {"polygon": [[0,0],[2,0],[2,1],[0,1]]}, "contacts": []})",
                         "problem.json");
  EXPECT_EQ(outline.vertices().size(), 4u);
}

TEST(Outline, TooFewJsonVerticesAreCountedAsTheOutlineHasThem) {
  // A last point repeating the first closes the outline and is not counted: the message says so.
  const std::string closed = write_temp("closed.json", R"({"polygon": [[0, 0], [1, 0], [0, 0]]})");
  const std::string message = error_of([&] { read_outline(closed); });
  EXPECT_NE(message.find("polygon needs at least 3 vertices, has 2 (its last point repeats the first"), std::string::npos)
      << message;
  const std::string open = write_temp("open.json", R"({"polygon": [[0, 0], [1, 0]]})");
  const std::string plain = error_of([&] { read_outline(open); });
  EXPECT_NE(plain.find("polygon needs at least 3 vertices, has 2"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("repeats"), std::string::npos) << plain;
  std::filesystem::remove(closed);
  std::filesystem::remove(open);
}

TEST(Outline, DxfLinesAndArcsChainIntoOneExactCurve) {
  const auto boundary = read_boundary(data + "stadium.dxf");
  EXPECT_NEAR(boundary->perimeter(), 4.0 + 2.0 * std::numbers::pi, 1e-12);
  EXPECT_TRUE(boundary->corners().empty());
  EXPECT_NEAR((boundary->centroid() - Vector2(1, 0)).norm(), 0.0, 1e-11);
  EXPECT_NE(boundary->description().find("2 arcs"), std::string::npos) << boundary->description();
}

TEST(Outline, DxfBulgesBecomeArcsAndACircleIsAWholeOutline) {
  // A closed LWPOLYLINE from (0,0) to (2,0) with bulge 1 (a half circle), back with bulge 1.
  const std::string disc = write_temp(
      "bulge.dxf", dxf("0\nLWPOLYLINE\n5\n1A\n8\n0\n90\n2\n70\n1\n10\n0\n20\n0\n42\n1\n10\n2\n20\n0\n42\n1\n"));
  const auto boundary = read_boundary(disc);
  EXPECT_NEAR(boundary->perimeter(), 2.0 * std::numbers::pi, 1e-12);
  ASSERT_TRUE(boundary->normals_meet_at().has_value());
  EXPECT_NEAR((*boundary->normals_meet_at() - Vector2(1, 0)).norm(), 0.0, 1e-12);
  const std::string circle = write_temp("circle.dxf", dxf("0\nCIRCLE\n5\n2B\n8\n0\n10\n1\n20\n2\n30\n0\n40\n0.5\n"));
  EXPECT_NEAR(read_boundary(circle)->perimeter(), std::numbers::pi, 1e-12);
}

TEST(Outline, BadDxfFilesNameTheEntity) {
  const std::string line = "0\nLINE\n5\n3F\n8\n0\n10\n0\n20\n0\n30\n0\n11\n1\n21\n0\n31\n0\n";
  const std::string line2 = "0\nLINE\n5\n40\n8\n0\n10\n1\n20\n0\n30\n0\n11\n1\n21\n1\n31\n0\n";
  const std::string open = write_temp("open.dxf", dxf(line + line2));
  const std::string message = error_of([&] { read_outline(open); });
  EXPECT_NE(message.find("open outline"), std::string::npos) << message;
  EXPECT_NE(message.find("LINE (handle 40, entity 1)"), std::string::npos) << message;
  const std::string spline = write_temp(
      "spline.dxf", dxf(line + "0\nSPLINE\n5\n41\n8\n0\n70\n8\n71\n3\n72\n0\n73\n0\n74\n0\n"));
  const std::string unsupported = error_of([&] { read_outline(spline); });
  EXPECT_NE(unsupported.find("SPLINE (handle 41, entity 1)"), std::string::npos) << unsupported;
  EXPECT_NE(unsupported.find("unsupported"), std::string::npos) << unsupported;
  const std::string two = write_temp("two.dxf", dxf("0\nCIRCLE\n5\n50\n8\n0\n10\n0\n20\n0\n40\n1\n"
                                                    "0\nCIRCLE\n5\n51\n8\n0\n10\n5\n20\n0\n40\n1\n"));
  const std::string holes = error_of([&] { read_outline(two); });
  EXPECT_NE(holes.find("more than one outline"), std::string::npos) << holes;
  EXPECT_NE(error_of([&] { read_outline(data + "missing.dxf"); }).find("cannot open"), std::string::npos);
}

TEST(Outline, DxfDeclaredCountsAndNumbersAreNotTrusted) {
  // a 130-byte file declaring 1e9 LWPOLYLINE vertices: refused before dxflib allocates them
  const std::string huge = write_temp("huge.dxf", dxf("0\nLWPOLYLINE\n8\n0\n90\n1000000000\n70\n1\n10\n0\n20\n0\n"));
  const std::string declared = error_of([&] { read_outline(huge); });
  EXPECT_NE(declared.find("line 10: LWPOLYLINE declares 1000000000 vertices"), std::string::npos) << declared;
  const std::string square = "0\nLWPOLYLINE\n8\n0\n90\n4\n70\n1\n10\n0\n20\n0\n42\nBULGE\n10\n1\n20\n0\n10\n1\n20\n1\n10\n0\n20\n1\n";
  auto with_bulge = [&](const std::string& bulge) {
    std::string text = square;
    text.replace(text.find("BULGE"), 5, bulge);
    return write_temp("bulge.dxf", dxf(text));
  };
  EXPECT_NO_THROW(read_outline(with_bulge("0")));
  for (const std::string bad : {"nan", "inf", "1e999", "0x10", "1.5.2"}) {
    const std::string message = error_of([&] { read_outline(with_bulge(bad)); });
    EXPECT_NE(message.find("group 42 value '" + bad + "' is not a finite number"), std::string::npos) << message;
  }
  const std::string radius = write_temp("radius.dxf", dxf("0\nCIRCLE\n8\n0\n10\n0\n20\n0\n40\n1e999\n"));
  EXPECT_NE(error_of([&] { read_outline(radius); }).find("group 40 value '1e999'"), std::string::npos);
}

TEST(Outline, DxfCountsAreCheckedWhereverDxflibReadsThem) {
  // Found by fuzz_outline_dxf (issue 11): dxflib reads a group code with strtol, so "," is
  // group 0 and starts the LWPOLYLINE; the count check read it as no group and let dxflib
  // allocate 4e9 doubles. The file as the fuzzer found it:
  const std::string fuzzed = write_temp("fuzzed.dxf", "ION2\nENTITIES\n,\nLWPOLYLINE\n90\n1000000000\n70\n0\n\n70\n0\n20\nEC\n0\n");
  EXPECT_NE(error_of([&] { read_outline(fuzzed); }).find("line 6: LWPOLYLINE declares 1000000000 vertices"),
            std::string::npos);
  // group codes and counts as strtol reads them: a sign, blanks, trailing text
  for (const auto& [code, count] : std::vector<std::pair<std::string, std::string>>{
           {"+90", "1000000000"}, {" 90 ", "+1000000000"}, {"90abc", "1000000000xyz"}, {"090", " 1000000000"}}) {
    const std::string file = write_temp("codes.dxf", dxf("0\nLWPOLYLINE\n8\n0\n" + code + "\n" + count + "\n70\n1\n"));
    EXPECT_NE(error_of([&] { read_outline(file); }).find("LWPOLYLINE declares 1000000000 vertices"), std::string::npos)
        << code << " " << count;
  }
  // the other counts dxflib allocates for up front: SPLINE knots, control and fit points, LEADER vertices
  for (const auto& [entity, group, items] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"SPLINE", "72", "knots"}, {"SPLINE", "73", "control points"}, {"SPLINE", "74", "fit points"},
           {"LEADER", "76", "vertices"}}) {
    const std::string file = write_temp("counts.dxf", dxf("0\n" + entity + "\n8\n0\n" + group + "\n500000000\n"));
    EXPECT_NE(error_of([&] { read_outline(file); }).find(entity + " declares 500000000 " + items), std::string::npos)
        << entity << " " << group;
  }
  // dxflib reads at most 1023 bytes of a line: a longer one is two lines, which shifts the
  // pairs: here the "90" at the end of a 1025-byte comment is a group code, and its count read
  const std::string shifted = write_temp(
      "shifted.dxf", dxf("0\nLWPOLYLINE\n8\n0\n999\n" + std::string(1023, 'c') + "90\n1000000000\n"));
  EXPECT_NE(error_of([&] { read_outline(shifted); }).find("LWPOLYLINE declares 1000000000 vertices"),
            std::string::npos);
  // a count that fits is still read
  EXPECT_NO_THROW(read_outline(write_temp(
      "fits.dxf", dxf("0\nLWPOLYLINE\n8\n0\n+90\n+4\n70\n1\n10\n0\n20\n0\n10\n1\n20\n0\n10\n1\n20\n1\n10\n0\n20\n1\n"))));
}

TEST(Outline, OutlinesTooLargeForDoublePrecisionAreRefused) {
  // Found by fuzz_outline_svg (issue 11): a 3e300-wide rectangle made a NaN centroid and an
  // infinite r_max (the shoelace sums overflow), which synth2d then reported as "no room for
  // the contacts". The fuzzer's input (with its garbage attribute bytes) and a plain one:
  const std::string fuzzed = "<?xmarkerml version=\"1.0\"?>\n<svg><defs><circle r=\"3\"/></defs><rect x=\"1\" y=\"2\" "
                             "width=\"3e300\" height=\"8\" r" + std::string(120, '\xa0') + "x=\"1\"/></svg>\n";
  for (const std::string& text : {fuzzed, std::string(R"(<svg><rect x="1" y="2" width="3e300" height="8"/></svg>)")}) {
    std::string message;
    try {
      const Outline outline = parse_outline_svg(text, "big.svg");
      (void)make_boundary(outline);
    } catch (const Error& error) {
      message = error.what();
    }
    EXPECT_NE(message.find("big.svg: the outline is too large for double precision"), std::string::npos) << message;
  }
  // large but representable: read
  const auto wide = make_boundary(parse_outline_svg(R"(<svg><rect x="1" y="2" width="3e100" height="8"/></svg>)", "w.svg"));
  EXPECT_DOUBLE_EQ(wide->perimeter(), 2.0 * (3e100 + 8.0));
  EXPECT_TRUE(wide->centroid().allFinite());
}

TEST(Outline, SvgPathsCurvesAndShapes) {
  // Two circular arcs (A commands, relative): an exact circle of radius 1 about (1, 0).
  const Outline circle = parse_outline_svg(R"(<svg xmlns="http://www.w3.org/2000/svg"><g><path d="M0,0 a1 1 0 1 0 2 0 a1 1 0 1 0 -2 0z"/></g></svg>)", "c.svg");
  const auto disc = make_boundary(circle);
  EXPECT_NEAR(disc->perimeter(), 2.0 * std::numbers::pi, 1e-12);
  ASSERT_TRUE(disc->normals_meet_at().has_value());
  EXPECT_NEAR((*disc->normals_meet_at() - Vector2(1, 0)).norm(), 0.0, 1e-12);
  // A cubic is flattened: the outline is a smooth curve, not a polygon with 64 corners.
  const Outline blob = parse_outline_svg(
      R"(<svg><path d="M 0 0 C 1 -1 3 -1 4 0 S 3 3 2 3 Q 0 3 0 0 Z"/></svg>)", "b.svg");
  EXPECT_TRUE(blob.flattened);
  EXPECT_FALSE(blob.polygonal());
  EXPECT_LE(make_boundary(blob)->corners().size(), 3u);
  const Outline polygon = parse_outline_svg(R"(<svg><defs><path d="M 9 9 L 10 10"/></defs><polygon points="0,0 4,0 4,1 1,1 1,3 0,3"/></svg>)", "p.svg");
  EXPECT_EQ(polygon.vertices(), read_outline(data + "l_shape.json").vertices());
  const Outline rect = parse_outline_svg(R"(<svg><rect x="1" y="2" width="3" height="4"/></svg>)", "r.svg");
  EXPECT_NEAR(make_boundary(rect)->perimeter(), 14.0, 1e-15);
}

TEST(Outline, BadSvgFilesNameTheElement) {
  auto svg_error = [](const std::string& text) { return error_of([&] { parse_outline_svg(text, "part.svg"); }); };
  const std::string two = svg_error("<svg>\n<path d=\"M0 0 L1 0 L0 1 Z\"/>\n<circle r=\"1\"/>\n</svg>");
  EXPECT_NE(two.find("2 shapes"), std::string::npos) << two;
  EXPECT_NE(two.find("<circle> at line 3"), std::string::npos) << two;
  const std::string open = svg_error("<svg><path d=\"M0 0 L1 0 L0 1\"/></svg>");
  EXPECT_NE(open.find("open outline"), std::string::npos) << open;
  EXPECT_NE(open.find("<path> at line 1"), std::string::npos) << open;
  EXPECT_NE(svg_error("<svg><path d=\"M0 0 L1 0 L0 1 Z M 5 5 L 6 5 L 5 6 Z\"/></svg>").find("more than one subpath"),
            std::string::npos);
  EXPECT_NE(svg_error("<svg><polygon transform=\"scale(2)\" points=\"0,0 1,0 0,1\"/></svg>").find("transform"),
            std::string::npos);
  EXPECT_NE(svg_error("<svg><path d=\"M0 0 L1 x\"/></svg>").find("expected a number"), std::string::npos);
  EXPECT_NE(svg_error("<svg><path d=\"M0 0 L1 0").find("malformed XML"), std::string::npos);
  EXPECT_NE(svg_error("<svg></svg>").find("no shape"), std::string::npos);
}

TEST(Outline, NonSimplePolygonsAndUnknownFormatsAreRejectedWithTheFileName) {
  const Outline bow = parse_outline_json(R"({"polygon": [[0,0],[2,2],[2,0],[0,2]]})", "bow.json");
  const std::string message = error_of([&] { make_boundary(bow); });
  EXPECT_EQ(message.rfind("bow.json: polygon is not simple", 0), 0u) << message;
  EXPECT_NE(error_of([&] { read_outline("part.step"); }).find("unknown outline format"), std::string::npos);
  EXPECT_NE(error_of([&] { parse_outline_json(R"({"polygon": [[0,0],[1]]})", "x.json"); }).find("polygon[1]"),
            std::string::npos);
  EXPECT_NE(error_of([&] { parse_outline_json("{", "x.json"); }).find("malformed JSON"), std::string::npos);
}

}  // namespace
}  // namespace poinsot
