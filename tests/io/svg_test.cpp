// The SVG canvas (io/svg.h) and the grasp picture (io/grasp_svg.h): world coordinates map
// onto the viewBox with y up, the document is well formed, text is escaped, and the picture
// of a grasp carries what explains its verdict.

#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/error.h>
#include <poinsot/io/grasp_json.h>
#include <poinsot/io/grasp_svg.h>
#include <poinsot/io/svg.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

namespace poinsot {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

Bounding_box_2 box(Vector2 min, Vector2 max) {
  Bounding_box_2 b;
  b.extend(min);
  b.extend(max);
  return b;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SvgCanvas, WorldBoxFillsTheWidthInsideTheMarginWithYUp) {
  const Svg_canvas svg(box({0, 0}, {4, 2}), 500.0, 50.0);
  EXPECT_DOUBLE_EQ(svg.scale(), 100.0);
  EXPECT_DOUBLE_EQ(svg.width(), 500.0);
  EXPECT_DOUBLE_EQ(svg.height(), 300.0);
  // Lower-left world corner -> bottom-left inside the margin; upper-right -> top-right.
  EXPECT_TRUE(svg.to_canvas({0, 0}).isApprox(Vector2(50, 250)));
  EXPECT_TRUE(svg.to_canvas({4, 2}).isApprox(Vector2(450, 50)));
  // y up: a higher world point is higher on the page (smaller canvas y).
  EXPECT_LT(svg.to_canvas({1, 1.5}).y(), svg.to_canvas({1, 0.5}).y());
}

TEST(SvgCanvas, ScaleInvarianceOfTheMapping) {
  const Svg_canvas unit(box({0, 0}, {1, 1}));
  const Svg_canvas large(box({0, 0}, {1000, 1000}));
  EXPECT_TRUE(unit.to_canvas({0.3, 0.7}).isApprox(large.to_canvas({300, 700})));
}

TEST(SvgCanvas, DegenerateBoxesStillGiveAPicture) {
  const Svg_canvas empty{Bounding_box_2{}};
  EXPECT_GT(empty.scale(), 0.0);
  const Svg_canvas point(box({3, 3}, {3, 3}));
  EXPECT_TRUE(std::isfinite(point.scale()));
  const Svg_canvas flat(box({0, 1}, {10, 1}));  // all on one horizontal line
  EXPECT_GT(flat.height(), 2 * 40.0);
  EXPECT_THROW(Svg_canvas(box({0, 0}, {1, 1}), 50.0, 40.0), Error);
}

TEST(SvgCanvas, DocumentIsWellFormedAndEscaped) {
  Svg_canvas svg(box({0, 0}, {1, 1}));
  svg.set_title("a < b & \"c\"");
  svg.begin_group("layer", "tool <tip>");
  const std::vector<Vector2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  Svg_style part = stroked("black").with_fill("#eee");
  part.css_class = "part";
  svg.polygon(square, part);
  svg.polyline(square, stroked("red", 2.0).with_dash("4 2"));
  svg.line({0, 0}, {1, 1});
  svg.circle({0.5, 0.5}, 0.25, filled("blue", 0.5));
  svg.marker({0.5, 0.5}, 3.0);
  svg.arrow({0, 0}, {1, 0}, stroked("green"));
  svg.arrow({0, 0}, {0, 0});  // zero length: nothing
  svg.text({0.5, 0.5}, "x < 1 & y > 2", text_style(12.0, "black", "middle"));
  svg.begin_group();  // left open: str() closes it
  const std::string document = svg.str();
  EXPECT_THAT(document, HasSubstr("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_THAT(document, HasSubstr("<title>a &lt; b &amp; &quot;c&quot;</title>"));
  EXPECT_THAT(document, HasSubstr("x &lt; 1 &amp; y &gt; 2"));
  EXPECT_THAT(document, HasSubstr("class=\"part\""));
  EXPECT_THAT(document, HasSubstr("stroke-dasharray=\"4 2\""));
  EXPECT_THAT(document, Not(HasSubstr("x < 1")));
  EXPECT_EQ(count(document, "<g"), count(document, "</g>"));
  EXPECT_EQ(count(document, "<polygon"), 2u);  // the square and one arrow head
  EXPECT_EQ(document.substr(document.size() - 7), "</svg>\n");
}

TEST(SvgCanvas, EndGroupWithoutOpenGroupThrows) {
  Svg_canvas svg(box({0, 0}, {1, 1}));
  EXPECT_THROW(svg.end_group(), Error);
}

TEST(SvgCanvas, CoordinatesAreCompactAndFinite) {
  Svg_canvas svg(box({0, 0}, {1, 1}), 140.0, 20.0);
  svg.line({0, 0}, {std::numeric_limits<double>::quiet_NaN(), 0.5});
  const std::string document = svg.str();
  EXPECT_THAT(document, HasSubstr("x1=\"20\" y1=\"120\""));
  EXPECT_THAT(document, Not(HasSubstr("nan")));
}

Grasp_problem problem_from(const std::string& file) {
  return read_grasp_problems(std::string(POINSOT_DATA_DIR) + "/" + file).front();
}

TEST(GraspSvg, ForceClosurePictureShowsTheForcesThroughOAndNoPush) {
  const Grasp_problem problem = problem_from("three_finger_bracket.json");
  const Geometric_result result = check_geometric(problem.planar().grasp);
  ASSERT_TRUE(result.verdict.force_closure());
  Grasp_svg_options options;
  options.title = "bracket";
  const std::string document = grasp_svg(problem.planar().grasp, &*problem.planar().polygon, result, options);
  EXPECT_THAT(document, HasSubstr("FORCE CLOSURE"));
  EXPECT_THAT(document, HasSubstr("Q_G = "));
  EXPECT_THAT(document, HasSubstr("class=\"forces-through-o\""));
  EXPECT_THAT(document, HasSubstr("class=\"object\""));
  EXPECT_THAT(document, Not(HasSubstr("class=\"unresisted\"")));
  // One arrow per deciding force and per vertex of Q_G's polygon (not one per pair of cone
  // edges), one per contact normal.
  ASSERT_FALSE(result.polygon.empty());
  const std::size_t arrows = count(document, "<g><line");
  EXPECT_EQ(arrows, result.forces.size() + result.polygon.size() + problem.planar().grasp.contacts.size());
  EXPECT_EQ(count(document, "<g"), count(document, "</g>"));
}

TEST(GraspSvg, NotForceClosurePictureDrawsTheUnresistedPush) {
  const Grasp_problem problem = problem_from("trinkle_end_exact.json");
  const Geometric_result result = check_geometric(problem.planar().grasp);
  ASSERT_TRUE(result.verdict.marginal());
  const std::string document = grasp_svg(problem.planar().grasp, &*problem.planar().polygon, result);
  EXPECT_THAT(document, HasSubstr("NOT force closure (marginal equilibrium)"));
  EXPECT_THAT(document, HasSubstr("class=\"unresisted\""));
  EXPECT_THAT(document, HasSubstr("a push along"));
}

TEST(GraspSvg, PureTorqueAndBareContactSets) {
  const Grasp_problem problem = problem_from("fixture_rotation_free.json");
  const Geometric_result result = check_geometric(problem.planar().grasp);
  ASSERT_FALSE(result.verdict.force_closure());
  const std::string document = grasp_svg(problem.planar().grasp, nullptr, result);
  EXPECT_THAT(document, HasSubstr("torque is not resisted"));
  EXPECT_THAT(document, Not(HasSubstr("class=\"object\"")));
  EXPECT_THAT(document, HasSubstr("<polyline"));  // the circular arrow
}

}  // namespace
}  // namespace poinsot
