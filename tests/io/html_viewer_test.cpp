// The HTML viewer page (issue 15; io/html_viewer.h): self-contained (no network reference),
// three.js and its licence inside, the embedded GLB decodes to the parts given (by an
// independent decoder here), the table has one row per result, text is escaped, bad paths
// and bad pages are refused before anything is written. The page in a browser is tested by
// tests/viewer/check_viewer_pages.py.

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/html_viewer.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace poinsot {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("poinsot_html_viewer_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string decoded_base64(const std::string& text) {
  std::string out;
  int value = 0, bits = 0;
  for (char c : text) {
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = std::strchr(alphabet, c);
    if (c == '=' || !at) break;
    value = (value << 6) | static_cast<int>(at - alphabet);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((value >> bits) & 255));
    }
  }
  return out;
}

/// the JSON chunk of a GLB
nlohmann::json glb_json(const std::string& glb) {
  EXPECT_GE(glb.size(), 20u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  std::uint32_t length = 0, json_length = 0;
  std::memcpy(&length, glb.data() + 8, 4);
  std::memcpy(&json_length, glb.data() + 12, 4);
  EXPECT_EQ(length, glb.size());
  return nlohmann::json::parse(glb.substr(20, json_length));
}

/// the page data (#poinsot-data) of a page
nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"poinsot-data\">";
  const std::size_t begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

Viewer_page two_grasps() {
  Viewer_page page;
  page.title = "grasps <of> a \"box\" & more";
  page.scene.push_back({"object", {0.7, 0.7, 0.7}, box_mesh({1, 2, 3}), 1.0});
  page.scene.push_back({"empty part", {0.5, 0.5, 0.5}, {}, 1.0});  // no triangle: not embedded
  page.columns = {"Q1", "r_ball L1"};
  const std::vector<Contact_3> contacts{{{1, 0, 0}, {-1, 0, 0}, 0.5}, {{-1, 0, 0}, {1, 0, 0}, 0.5}};
  for (int k = 0; k < 2; ++k) {
    Viewer_result row;
    row.label = "grasp " + std::to_string(k + 1);
    row.verdict = k == 0 ? "force closure" : "not in equilibrium";
    row.good = k == 0;
    row.values = {k == 0 ? std::optional<double>(0.25) : std::nullopt, 1.5 + k};
    row.parts = contact_viewer_parts(contacts, page.scene[0].mesh, Marker_options{}, palette_colour(k), row.label);
    page.results.push_back(row);
  }
  return page;
}

TEST(HtmlViewer, ThisBuildEmbedsThreeJs) {
  // the build machine has libjs-three (scripts/install-deps.sh); without it --html is refused
  ASSERT_TRUE(html_viewer_available()) << "this build has no three.js: install libjs-three (scripts/install-deps.sh) and reconfigure";
}

TEST(HtmlViewer, PageIsSelfContainedWithThreeJsAndItsLicence) {
  const std::string html = viewer_html(two_grasps());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("REVISION=\"111\""), std::string::npos);    // three.min.js r111
  EXPECT_NE(html.find("exports.GLTFLoader"), std::string::npos);  // examples/js/loaders/GLTFLoader.js
  EXPECT_NE(html.find("exports.OrbitControls"), std::string::npos);
  EXPECT_NE(html.find("Permission is hereby granted, free of charge"), std::string::npos);  // the MIT notice
  EXPECT_NE(html.find("three.js authors"), std::string::npos);
  // nothing is fetched: no external script, style sheet, image or frame
  for (const char* reference : {"<script src", "<link", "<img", "<iframe", "@import"})
    EXPECT_EQ(html.find(reference), std::string::npos) << reference;
  EXPECT_EQ(count(html, "<script"), count(html, "</script>"));
  EXPECT_NE(html.find("id=\"fallback\""), std::string::npos);
}

TEST(HtmlViewer, EmbeddedSceneHoldsEveryNonEmptyPartByItsNode) {
  const Viewer_page page = two_grasps();
  const nlohmann::json data = page_data(viewer_html(page));
  const nlohmann::json gltf = glb_json(decoded_base64(data["glb"]));
  // the object plus, per grasp, spheres and cones: 1 + 2 * 2 nodes; the empty part is left out
  ASSERT_EQ(gltf["nodes"].size(), 5u);
  ASSERT_EQ(data["parts"].size(), 5u);
  EXPECT_EQ(gltf["nodes"][0]["name"], "s0");
  ASSERT_EQ(data["results"].size(), 2u);
  EXPECT_EQ(data["results"][1], nlohmann::json({"r1_0", "r1_1"}));
  // the object's triangles and the cones drawn see-through
  EXPECT_EQ(gltf["accessors"][1]["count"], 3 * page.scene[0].mesh.triangles.size());
  EXPECT_LT(data["parts"][2]["opacity"].get<double>(), 1.0);
  EXPECT_EQ(data["parts"][1]["opacity"].get<double>(), 1.0);
}

TEST(HtmlViewer, TableHasOneRowPerResultWithEscapedText) {
  const std::string html = viewer_html(two_grasps());
  EXPECT_EQ(count(html, "<tr data-result="), 2u);
  EXPECT_NE(html.find("data-rows=\"2\""), std::string::npos);
  EXPECT_NE(html.find("<title>grasps &lt;of&gt; a &quot;box&quot; &amp; more</title>"), std::string::npos);
  EXPECT_EQ(html.find("<of>"), std::string::npos);
  EXPECT_NE(html.find("<td data-value=\"0.25\">0.25</td>"), std::string::npos);
  EXPECT_NE(html.find("<td data-value=\"\">&ndash;</td>"), std::string::npos);  // not measured
  EXPECT_NE(html.find("never decimated"), std::string::npos);
}

TEST(HtmlViewer, ScriptDataCannotEndItsElement) {
  Viewer_page page = two_grasps();
  page.scene[0].name = "</script><script>alert(1)</script>";
  const std::string html = viewer_html(page);
  const nlohmann::json data = page_data(html);  // parses: the name did not end the element
  EXPECT_EQ(data["parts"][0]["name"], page.scene[0].name);
}

TEST(HtmlViewer, BadPagesAreRefused) {
  Viewer_page page = two_grasps();
  page.results[0].values.pop_back();
  EXPECT_THROW(viewer_html(page), Error);
  page = two_grasps();
  page.scene[0].mesh.vertices[0].x() = NAN;
  EXPECT_THROW(viewer_html(page), Error);
}

TEST(HtmlViewer, OutputPathIsCheckedAndWrittenWhole) {
  EXPECT_THROW(check_html_path(scratch("page.glb").string()), Error);
  EXPECT_THROW(check_html_path(scratch("page").string()), Error);
  EXPECT_THROW(check_html_path((scratch("missing") / "page.html").string()), Error);
  std::filesystem::create_directories(scratch("directory.html"));
  EXPECT_THROW(check_html_path(scratch("directory.html").string()), Error);
  EXPECT_NO_THROW(check_html_path(scratch("page.HTML").string()));

  const std::string path = scratch("page.html").string();
  write_viewer_html(path, two_grasps());
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), viewer_html(two_grasps()));
  // a page that cannot be built leaves the file as it was
  Viewer_page bad = two_grasps();
  bad.results[0].values.clear();
  EXPECT_THROW(write_viewer_html(path, bad), Error);
  std::ifstream again(path);
  std::stringstream after;
  after << again.rdbuf();
  EXPECT_EQ(after.str(), text.str());
}

TEST(HtmlViewer, ContactPartsAreSpheresAndConesOfEachContact) {
  const std::vector<Contact_3> contacts{{{1, 0, 0}, {-1, 0, 0}, 0.5}, {{-1, 0, 0}, {1, 0, 0}, 0.0}};
  const std::vector<Viewer_part> parts =
      contact_viewer_parts(contacts, box_mesh({1, 1, 1}), Marker_options{}, {1, 0, 0}, "g");
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].opacity, 1.0);
  EXPECT_LT(parts[1].opacity, 1.0);
  // each cone's apex is its contact point and it lies outside the box (along the outward normal)
  for (const Vector3& v : parts[1].mesh.vertices) EXPECT_GE(std::abs(v.x()), 1.0 - 1e-12);
  EXPECT_THROW(contact_viewer_parts(std::vector<Contact_3>{{{0, 0, 0}, {0, 0, 0}, 0.5}}, box_mesh({1, 1, 1}),
                                    Marker_options{}, {1, 0, 0}, "g"),
               Error);
}

}  // namespace
}  // namespace poinsot
