// Modular fixtures on a lattice (closure/modular_fixture.h; SPEC 11, Brost & Goldberg 1996):
// hand-counted cases, the exact edge of validity, an independent brute force, agreement of
// every planar method, collision freedom, translation and 90-degree rotation invariance.

#include <poinsot/closure/modular_fixture.h>
#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <unistd.h>

namespace poinsot {
namespace {

/// reads the `"polygon": [[x, y], ...]` of a file in data/ (the numbers of that array, paired).
std::vector<Vector2> data_polygon(const std::string& name) {
  std::ifstream file(std::string(POINSOT_DATA_DIR) + "/" + name);
  std::stringstream text;
  text << file.rdbuf();
  const std::string content = text.str();
  const std::size_t start = content.find("\"polygon\"");
  const std::size_t stop = content.find("]]", start);
  if (start == std::string::npos || stop == std::string::npos) throw std::runtime_error("no polygon in " + name);
  const std::string array = content.substr(start, stop - start);
  const std::regex number(R"(-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?)");
  std::vector<double> values;
  for (auto it = std::sregex_iterator(array.begin(), array.end(), number); it != std::sregex_iterator(); ++it)
    values.push_back(std::stod(it->str()));
  std::vector<Vector2> polygon;
  for (std::size_t k = 0; k + 1 < values.size(); k += 2) polygon.emplace_back(values[k], values[k + 1]);
  return polygon;
}

std::vector<Vector2> square(double side) {
  const double h = side / 2;
  return {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
}

Vector2 place(const Lattice_fixture& f, const Vector2& p) {
  const double c = std::cos(f.rotation), s = std::sin(f.rotation);
  return Vector2(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + f.translation;
}

/// A translation-free description of a fixture: holes and clamp relative to the first
/// locator, the push direction, the rotation.
using Signature = std::tuple<int, int, int, int, int, int, int, int, long long>;
Signature signature(const Lattice_fixture& f) {
  const Lattice_point a = f.locators[0];
  return {f.locators[1].i - a.i, f.locators[1].j - a.j, f.locators[2].i - a.i, f.locators[2].j - a.j,
          f.clamp.base.i - a.i,  f.clamp.base.j - a.j,  f.clamp.direction.i,    f.clamp.direction.j,
          std::llround(std::remainder(f.rotation, 2 * M_PI) * 1e6)};
}

// A square of side 0.5 with locators of radius 0.25 on a unit lattice: the grown square has
// side 1 and its grown edges are the middle halves of its sides. Two locators on opposite
// edges are then one pitch apart along an axis (their offset along the edge is below 0.5,
// so no diagonal lattice vector fits), which puts the part's centre at a half-integer
// coordinate; the third locator, on a perpendicular edge, needs an integer coordinate within
// 0.25 of that half-integer: impossible. Every triple of the four edges holds an opposite
// pair, so there is no located pose and no fixture, on any plate.
TEST(Modular_fixture, square_with_half_pitch_grown_side_has_no_fixture_by_hand) {
  Lattice_fixture_options options;
  options.pitch = 1.0;
  options.locator_radius = 0.25;
  options.plate_width = options.plate_height = 6;
  const Lattice_fixture_result result = enumerate_lattice_fixtures(square(0.5), options);
  EXPECT_EQ(result.count, 0u);
  EXPECT_EQ(result.statistics.located_poses, 0u);
  EXPECT_EQ(result.statistics.edge_triples, 4u);
}

// A square of side s = 2 - 2r (grown side exactly 2) with r just below sqrt(1/2): two
// locators on opposite grown edges (segments of length s < 1 in the middle of the sides) are
// two pitches apart along an axis, the part is axis-aligned and centred on a hole P, and the
// third locator sits on the neighbour P + (0, +-1) or (+-1, 0) of the remaining side: for each
// of the 4 edge triples, 4 rotations (the square's symmetry maps the triple onto any three
// sides): 16 located poses. The three locators are sqrt(2) apart: with r just above sqrt(1/2)
// the discs overlap and nothing is located -- a decision one ulp from the edge of validity.
// All four contacts (the clamp can only reach the fourth side's midpoint) push through the
// centre: no fixture is in form closure.
TEST(Modular_fixture, neighbour_square_decides_touching_discs_exactly) {
  const double r0 = std::sqrt(0.5);
  double below = r0, above = r0;
  // the sign of 2 r^2 - 1 of a double r is exact with fma (the true value is never 0)
  auto twice_square_minus_one = [](double r) { return std::fma(2 * r, r, -1.0); };
  while (twice_square_minus_one(below) >= 0) below = std::nextafter(below, 0.0);
  while (twice_square_minus_one(above) <= 0) above = std::nextafter(above, 1.0);
  ASSERT_LE(std::nextafter(below, 1.0), above);  // adjacent (or one apart) doubles
  for (double r : {below, above}) {
    Lattice_fixture_options options;
    options.pitch = 1.0;
    options.locator_radius = r;
    options.plate_width = options.plate_height = 5;
    const double side = 2.0 - 2.0 * r;  // exact (Sterbenz)
    const Lattice_fixture_result result = enumerate_lattice_fixtures(square(side), options);
    EXPECT_EQ(result.statistics.located_poses, r == below ? 16u : 0u) << "r = " << r;
    EXPECT_EQ(result.count, 0u);
  }
}

// A 3.5 x 2.5 rectangle, locators of radius 1/4 on a unit lattice, a 4 x 3 plate: 48 fixtures.
// Grown by r the rectangle is 4 x 3. Only the poses at 0 and 180 degrees exist: the part must
// fit the plate (3.5 |cos| + 2.5 |sin| <= 4, 3.5 |sin| + 2.5 |cos| <= 3, so |theta| < 8.7
// degrees about 0 or 180), and three of four edges always hold an opposite pair, whose holes
// differ by a lattice vector (s, t) on the plate (|s| <= 4, |t| <= 3) with projection 3 (top /
// bottom) or 4 (left / right) on the pair's normal. For the top / bottom pair |s sin| < 0.61
// forces |t| = 3 and then |s| = 3 |tan(theta / 2)| < 0.23, so s = 0 and theta = 0 (mod 180); the
// left / right pair likewise. At theta = 0 the grown box's lines are lattice lines (the pair and
// the perpendicular locator fix y0 and x0 to integers) and the box is the plate [0, 4] x [0, 3]:
// one placement. Contacts strictly inside the edges put the bottom and top holes at x = i_b, i_t in
// {1, 2, 3} (0.25 < i < 3.75) and the left and right ones at y = j_l, j_r in {1, 2}. Form closure
// needs all four sides pushed (else nothing pushes one way), so the clamp takes the fourth side;
// its plunger is on a lattice row (or column) and on the grown line, so at a hole, with
// extension 0. About the centre the wrenches are (0, 1, i_b - 2), (0, -1, 2 - i_t), (1, 0, 1.5 - j_l),
// (-1, 0, j_r - 1.5); the null combination (a, a, b, b) has a (i_b - i_t) + b (j_r - j_l) = 0, so form
// closure iff (i_b - i_t)(j_r - j_l) < 0: 2 ordered (j_l, j_r) times 3 (i_b, i_t) = 6 layouts. Any
// of the 4 discs may be the clamp (24), and the symmetric part sits in each at 0 and 180 degrees
// (its edges relabelled, so a distinct fixture): 48.
TEST(Modular_fixture, rectangle_on_a_small_plate_has_the_hand_counted_48_fixtures) {
  Lattice_fixture_options options;
  options.pitch = 1.0;
  options.locator_radius = 0.25;
  options.plate_width = 4;
  options.plate_height = 3;
  const Lattice_fixture_result result = enumerate_lattice_fixtures({{0, 0}, {3.5, 0}, {3.5, 2.5}, {0, 2.5}}, options);
  EXPECT_EQ(result.count, 48u);
  std::set<long long> rotations;
  for (const Lattice_fixture& f : result.fixtures) {
    rotations.insert(std::llround(f.rotation / M_PI * 2) & 3);  // quarter turns
    EXPECT_EQ(f.placements, 1);
    EXPECT_DOUBLE_EQ(f.clamp.extension, 0.0);
  }
  EXPECT_EQ(rotations, (std::set<long long>{0, 2}));
}

// The right isosceles triangle (0, 0), (3, 0), (0, 3) with point locators (r = 0) on a unit
// lattice and a 3 x 3 plate: 32 fixtures. The triangle fits the 3 x 3 plate only at rotations of
// 0, 90, 180 and 270 degrees (at any other angle its bounding box is 3 (|cos| + |sin|) > 3 wide),
// filling half the plate (one translation); the plate's symmetry makes the four alike, so count
// at 0 degrees and multiply by 4. The contacts are lattice points strictly inside the edges:
// bottom (b, 0), left (0, l), hypotenuse (h, 3 - h), b, l, h in {1, 2}. With inward normals
// (0, 1), (1, 0), (-1, -1) the wrenches are (0, 1, b), (1, 0, -l), (-1, -1, 3 - 2h), and their sum is
// (0, 0, T), T = b - l + 3 - 2h. A fourth (clamp) contact at c on the bottom needs a positive null
// combination: gamma T + delta (c - b) = 0 with gamma > delta > 0, i.e. 0 < T / (b - c) < 1, impossible
// for integers with |b - c| = 1; the left edge likewise. On the hypotenuse at c = 3 - h the
// combination is gamma T + delta (T + 2 (h - c)) = 0: form closure iff T (T + 2 (h - c)) < 0, i.e.
// T = 1 for h = 1 and T = -1 for h = 2, both meaning b = l: 2 x 2 = 4 layouts. The plunger at the
// hole (c, 3 - c) may ride the row (pushing -x) or the column (pushing -y), extension 0: 8 fixtures
// per rotation, 32 in all.
TEST(Modular_fixture, triangle_on_a_small_plate_has_the_hand_counted_32_fixtures) {
  Lattice_fixture_options options;
  options.pitch = 1.0;
  options.locator_radius = 0.0;
  options.plate_width = options.plate_height = 3;
  const Lattice_fixture_result result = enumerate_lattice_fixtures({{0, 0}, {3, 0}, {0, 3}}, options);
  EXPECT_EQ(result.count, 32u);
  std::map<long long, int> per_rotation;
  for (const Lattice_fixture& f : result.fixtures) {
    ++per_rotation[std::llround(f.rotation / M_PI * 2) & 3];  // quarter turns
    EXPECT_EQ(f.placements, 1);
    EXPECT_EQ(f.contacts[3].edge, 1);  // the clamp on the hypotenuse, from vertex 1 to vertex 2
  }
  EXPECT_EQ(per_rotation, (std::map<long long, int>{{0, 8}, {1, 8}, {2, 8}, {3, 8}}));
}

/// checks one reported fixture independently, in floating point with a tolerance: contacts
/// on their edges, discs clear of the part and of each other, form closure by every method.
void expect_valid_fixture(const Lattice_fixture& f, const std::vector<Vector2>& polygon, const Lattice_fixture_options& o) {
  const Polygon_2 part(polygon);
  const double tolerance = 1e-9 * std::max(part.size_scale(), o.pitch);
  std::vector<Vector2> placed;
  for (const Vector2& v : part.vertices()) placed.push_back(place(f, v));
  const Polygon_2 world(placed);
  std::vector<Vector2> discs;
  for (const Lattice_point& p : f.locators) discs.push_back(o.pitch * Vector2(p.i, p.j));
  discs.push_back(f.clamp.center);
  const Vector2 base = o.pitch * Vector2(f.clamp.base.i, f.clamp.base.j);
  for (const Vector2& centre : {discs[0], discs[1], discs[2], discs[3], base}) {
    EXPECT_GE(world.distance_to_boundary(centre), o.locator_radius - tolerance);
    // outside: the winding test on a point at distance >= r (r > 0 in these tests)
    bool inside = false;
    for (std::size_t k = 0; k < placed.size(); ++k) {
      const Vector2 a = placed[k], b = placed[(k + 1) % placed.size()];
      if ((a.y() > centre.y()) != (b.y() > centre.y()) &&
          a.x() + (centre.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()) > centre.x())
        inside = !inside;
    }
    EXPECT_FALSE(inside);
  }
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) EXPECT_GE((discs[a] - discs[b]).norm(), 2 * o.locator_radius - tolerance);
  for (int k = 0; k < 4; ++k) {
    const Lattice_contact& c = f.contacts[k];
    // inside exactly; the rounded parameter of a contact 1e-17 from a vertex may print as 0 or 1
    EXPECT_GE(c.edge_parameter, -1e-12);
    EXPECT_LE(c.edge_parameter, 1.0 + 1e-12);
    EXPECT_NEAR(world.distance_to_boundary(c.point), 0.0, tolerance);
    EXPECT_NEAR((c.point - discs[k]).norm(), o.locator_radius, tolerance);
  }
  EXPECT_LE(f.clamp.extension, (o.clamp_stroke < 0 ? o.pitch : o.clamp_stroke) + tolerance);
  EXPECT_GE(f.placements, 1);
  for (const Vector2& v : placed) {
    EXPECT_GE(v.x(), -tolerance);
    EXPECT_GE(v.y(), -tolerance);
    EXPECT_LE(v.x(), o.plate_width * o.pitch + tolerance);
    EXPECT_LE(v.y(), o.plate_height * o.pitch + tolerance);
  }
  EXPECT_EQ(check_geometric(f.grasp).verdict.closure, Closure::force_closure);
  const Verdict hull = check_hull(f.grasp);
  EXPECT_EQ(hull.closure, Closure::force_closure);
  // the quality is check_hull's r_ball_l1 (computed without a hull: the tetrahedron's facets)
  EXPECT_NEAR(f.quality, hull.quality.r_ball_l1.value_or(-1.0), 1e-12);
  EXPECT_EQ(check_lp(f.grasp).closure, Closure::force_closure);
  EXPECT_EQ(check_ray_shooting(f.grasp).closure, Closure::force_closure);
}

struct Case {
  std::string name;
  std::vector<Vector2> polygon;
  Lattice_fixture_options options;
};

std::vector<Case> cases() {
  std::vector<Case> list;
  Lattice_fixture_options l_shape;
  l_shape.pitch = 1.0;
  l_shape.locator_radius = 0.2;
  l_shape.plate_width = l_shape.plate_height = 6;
  list.push_back({"l_shape", data_polygon("synthesis/l_shape.json"), l_shape});
  Lattice_fixture_options triangle;
  triangle.pitch = 1.0;
  triangle.locator_radius = 0.2;
  triangle.plate_width = triangle.plate_height = 8;
  list.push_back({"triangle", {{0, 0}, {3.3, 0.2}, {1.1, 2.7}}, triangle});
  Lattice_fixture_options rectangle;
  rectangle.pitch = 1.0;
  rectangle.locator_radius = 0.15;
  rectangle.plate_width = rectangle.plate_height = 8;
  list.push_back({"rectangle", {{0, 0}, {2.6, 0}, {2.6, 1.7}, {0, 1.7}}, rectangle});
  return list;
}

/// polygons from data/ (and the irrational triangle) on plates small enough for the brute force
std::vector<Case> brute_force_cases() {
  std::vector<Case> list;
  auto add = [&](const std::string& name, std::vector<Vector2> polygon, double pitch, double radius, int plate) {
    Lattice_fixture_options options;
    options.pitch = pitch;
    options.locator_radius = radius;
    options.plate_width = options.plate_height = plate;
    list.push_back({name, std::move(polygon), options});
  };
  add("l_shape", data_polygon("synthesis/l_shape.json"), 1.0, 0.2, 5);
  add("bracket", data_polygon("three_finger_bracket.json"), 1.0, 0.2, 5);
  add("lattice_part_10", data_polygon("synthesis/lattice_part_10.json"), 1.25, 0.25, 5);
  add("triangle", {{0, 0}, {3.3, 0.2}, {1.1, 2.7}}, 1.0, 0.2, 5);
  return list;
}

TEST(Modular_fixture, every_reported_fixture_is_valid_by_independent_checks_and_every_method) {
  std::vector<Case> all = cases();
  for (const Case& c : brute_force_cases())
    if (c.name == "bracket" || c.name == "lattice_part_10") all.push_back(c);  // the sloped parts from data/
  for (const Case& c : all) {
    SCOPED_TRACE(c.name);
    const Lattice_fixture_result result = enumerate_lattice_fixtures(c.polygon, c.options);
    EXPECT_GT(result.count, 0u);
    EXPECT_EQ(result.fixtures.size(), result.count);
    for (const Lattice_fixture& f : result.fixtures) expect_valid_fixture(f, c.polygon, c.options);
    for (std::size_t k = 1; k < result.fixtures.size(); ++k)
      EXPECT_GE(result.fixtures[k - 1].quality, result.fixtures[k].quality);
  }
}

TEST(Modular_fixture, translation_duplicates_are_reported_once_and_a_larger_plate_keeps_them) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const Lattice_fixture_result result = enumerate_lattice_fixtures(c.polygon, c.options);
    std::set<Signature> seen;
    for (const Lattice_fixture& f : result.fixtures) EXPECT_TRUE(seen.insert(signature(f)).second);
    Lattice_fixture_options larger = c.options;
    larger.plate_width += 3;
    larger.plate_height += 2;
    const Lattice_fixture_result more = enumerate_lattice_fixtures(c.polygon, larger);
    std::map<Signature, long long> placements;
    for (const Lattice_fixture& f : more.fixtures) placements[signature(f)] = f.placements;
    for (const Lattice_fixture& f : result.fixtures) {
      ASSERT_TRUE(placements.count(signature(f)));
      EXPECT_GT(placements[signature(f)], f.placements);
    }
  }
}

/// The fixtures as placed on the plate, whatever the part's input frame: holes, clamp, the
/// part's translation (its origin's place) and the placements.
using World_key = std::tuple<int, int, int, int, int, int, int, int, int, int, long long, long long, long long>;
std::multiset<World_key> world_placements(const Lattice_fixture_result& result) {
  std::multiset<World_key> keys;
  for (const Lattice_fixture& f : result.fixtures)
    keys.insert({f.locators[0].i, f.locators[0].j, f.locators[1].i, f.locators[1].j, f.locators[2].i, f.locators[2].j,
                 f.clamp.base.i, f.clamp.base.j, f.clamp.direction.i, f.clamp.direction.j,
                 std::llround(f.translation.x() * 1e6), std::llround(f.translation.y() * 1e6), f.placements});
  return keys;
}

TEST(Modular_fixture, rotating_the_part_by_90_degrees_gives_the_same_fixtures_on_the_plate) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    std::vector<Vector2> rotated;
    for (const Vector2& v : c.polygon) rotated.emplace_back(-v.y(), v.x());
    const Lattice_fixture_result a = enumerate_lattice_fixtures(c.polygon, c.options);
    const Lattice_fixture_result b = enumerate_lattice_fixtures(rotated, c.options);
    ASSERT_EQ(a.count, b.count);
    // the same part in the same places: holes, clamp, contacts and placements agree; the pose
    // differs by the input's rotation
    EXPECT_EQ(world_placements(a), world_placements(b));
  }
}

// The same part given turned by the Pythagorean angle atan2(3, 4) (cos 4/5, sin 3/5: not doubles)
// has the same fixtures on the plate. A 5 x 5 square, r = 1/2 on the unit lattice: its
// axis-aligned poses put every plunger centre exactly on a hole (extension exactly 0), and with
// a stroke below the pitch such a clamp is valid only there, so the floating-point pose of the
// turned input (off by rounding) must not decide the clamp's base hole or its stroke: a
// fixture exactly at the edge of validity, reached through an inexact floating-point pose.
TEST(Modular_fixture, the_part_turned_by_a_pythagorean_angle_gives_the_same_fixtures_on_the_plate) {
  const std::vector<Vector2> upright{{0, 0}, {5, 0}, {5, 5}, {0, 5}};
  std::vector<Vector2> turned;  // R^T v, integer: (4x + 3y, -3x + 4y) / 5
  for (const Vector2& v : upright) turned.emplace_back((4 * v.x() + 3 * v.y()) / 5, (-3 * v.x() + 4 * v.y()) / 5);
  ASSERT_EQ(turned[2], Vector2(7, 1));
  for (const double stroke : {0.5, 1.0}) {
    SCOPED_TRACE(stroke);
    Lattice_fixture_options options;
    options.pitch = 1.0;
    options.locator_radius = 0.5;
    options.clamp_stroke = stroke;
    options.plate_width = options.plate_height = 6;
    const Lattice_fixture_result a = enumerate_lattice_fixtures(upright, options);
    const Lattice_fixture_result b = enumerate_lattice_fixtures(turned, options);
    std::size_t at_zero = 0;
    for (const Lattice_fixture& f : a.fixtures) at_zero += f.clamp.extension == 0.0;
    EXPECT_GT(at_zero, 0u);
    EXPECT_EQ(a.count, b.count);
    EXPECT_EQ(world_placements(a), world_placements(b));
  }
}

/// An independent brute force (it shares no code with the enumeration): for every triple of
/// edges e1 < e2 < e3, the part's rotation on a grid of 0.5 degrees and the first locator's
/// foot on a grid along grown e1 (steps of at most 1/20 pitch), with that locator at hole
/// (0, 0) (a lattice translation moves any fixture there). At each grid pose every part point
/// is within `reach` (half a step of each grid times the lever arm) of where it is at the
/// nearest fixture pose, so every hole within `reach` of grown e2 and of grown e3 is a
/// candidate; Newton's method on (rotation, foot) puts the two holes on their grown edge lines.
/// Each converged pose is tested with the test's own floating-point checks, keeping only
/// robustly valid fixtures (every condition by a margin of 1e-6): contacts strictly inside
/// their edges, discs clear of the part (distance to every other edge, winding number) and of
/// each other, then every plunger position on every lattice row and column crossing every
/// grown edge (push along the rail with `d . n > 0`, base hole behind it within the stroke,
/// base disc clear), form closure by the hull test with `r_ball_l1` above 1e-6, and a lattice
/// shift that puts every hole and vertex on the plate.
struct Brute_fixture {
  double rotation;
  Vector2 translation;                  ///< with the first locator at hole (0, 0)
  std::array<Lattice_point, 3> holes;   ///< holes[0] = (0, 0)
  int clamp_edge;
  Vector2 clamp_center;
  Lattice_point base, direction;
};

std::vector<Brute_fixture> brute_force(const std::vector<Vector2>& input, const Lattice_fixture_options& o) {
  const Polygon_2 part(input);
  const auto& v = part.vertices();
  const int n = static_cast<int>(v.size());
  const double h = o.pitch, r = o.locator_radius, stroke = o.clamp_stroke < 0 ? h : o.clamp_stroke;
  const double margin = 1e-6 * std::max(part.size_scale(), h);
  auto rot = [](double t, const Vector2& p) {
    return Vector2(std::cos(t) * p.x() - std::sin(t) * p.y(), std::sin(t) * p.x() + std::cos(t) * p.y());
  };
  auto end = [&](int k) { return v[(k + 1) % n]; };
  auto outward = [&](int k) {
    const Vector2 e = end(k) - v[k];
    return Vector2(e.y(), -e.x()).normalized();
  };
  auto grown = [&](int k, double u) -> Vector2 { return v[k] + u * (end(k) - v[k]) + r * outward(k); };
  auto hole = [&](const Lattice_point& p) { return Vector2(h * p.i, h * p.j); };
  auto segment_distance = [](const Vector2& a, const Vector2& b, const Vector2& p) {
    const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    return (a + s * (b - a) - p).norm();
  };
  auto edge_parameter = [&](int k, const Vector2& p) { return (p - v[k]).dot(end(k) - v[k]) / (end(k) - v[k]).squaredNorm(); };
  auto outside = [&](const Vector2& p) {
    bool inside = false;
    for (int k = 0; k < n; ++k) {
      const Vector2 a = v[k], b = end(k);
      if ((a.y() > p.y()) != (b.y() > p.y()) && a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()) > p.x())
        inside = !inside;
    }
    return !inside;
  };
  // a disc at part point p touching edge `touched` (or none: -1) robustly: inside the edge, clear
  // of every other edge by the margin, outside the part
  auto disc_robust = [&](const Vector2& p, int touched) {
    if (touched >= 0) {
      const double u = edge_parameter(touched, p);
      const double slack = margin / (end(touched) - v[touched]).norm();
      if (!(u > slack && u < 1 - slack)) return false;
    }
    for (int k = 0; k < n; ++k)
      if (k != touched && segment_distance(v[k], end(k), p) < r + margin) return false;
    return outside(p);
  };
  double diameter = 0;
  for (const Vector2& a : v)
    for (const Vector2& b : v) diameter = std::max(diameter, (a - b).norm());
  diameter += 2 * r;
  const int rotations = 720;
  const double rotation_step = 2 * M_PI / rotations;
  std::vector<Brute_fixture> found;
  std::set<std::tuple<int, int, int, int, int, int, int, long long>> poses;  // converged once
  for (int e1 = 0; e1 < n; ++e1)
    for (int e2 = e1 + 1; e2 < n; ++e2)
      for (int e3 = e2 + 1; e3 < n; ++e3) {
        const std::array<int, 3> edges = {e1, e2, e3};
        const double length1 = (end(e1) - v[e1]).norm();
        const int positions = static_cast<int>(std::ceil(length1 / (0.05 * h)));
        const double reach = 0.5 * rotation_step * diameter + 0.5 * length1 / positions + margin;
        for (int a = 0; a < rotations; ++a)
          for (int b = 0; b < positions; ++b) {
            const double t0 = a * rotation_step, u0 = (b + 0.5) / positions;
            const Vector2 T0 = -rot(t0, grown(e1, u0));
            std::array<std::vector<Lattice_point>, 2> near;
            for (int k = 1; k < 3; ++k) {
              const Vector2 p = rot(t0, grown(edges[k], 0)) + T0, q = rot(t0, grown(edges[k], 1)) + T0;
              for (int i = static_cast<int>(std::floor((std::min(p.x(), q.x()) - reach) / h));
                   i <= static_cast<int>(std::ceil((std::max(p.x(), q.x()) + reach) / h)); ++i)
                for (int j = static_cast<int>(std::floor((std::min(p.y(), q.y()) - reach) / h));
                     j <= static_cast<int>(std::ceil((std::max(p.y(), q.y()) + reach) / h)); ++j)
                  if (!(i == 0 && j == 0) && segment_distance(p, q, hole({i, j})) <= reach) near[k - 1].push_back({i, j});
            }
            for (const Lattice_point& L2 : near[0])
              for (const Lattice_point& L3 : near[1]) {
                if (L2 == L3) continue;
                const std::array<Lattice_point, 3> holes = {Lattice_point{0, 0}, L2, L3};
                // residual of locator k (1, 2) off its grown line: (R n_k) . L_k + n_k . (g1(u) - v_k) - r
                double t = t0, u = u0;
                bool converged = false;
                for (int iteration = 0; iteration < 20 && !converged; ++iteration) {
                  Vector2 f = Vector2::Zero(), dt = Vector2::Zero(), du = Vector2::Zero();
                  for (int k = 1; k < 3; ++k) {
                    const Vector2 normal = outward(edges[k]), m = rot(t, normal);
                    f[k - 1] = m.dot(hole(holes[k])) + normal.dot(grown(e1, u) - v[edges[k]]) - r;
                    dt[k - 1] = Vector2(-m.y(), m.x()).dot(hole(holes[k]));
                    du[k - 1] = normal.dot(end(e1) - v[e1]);
                  }
                  if (f.norm() < 1e-12 * (diameter + h)) converged = true;
                  const double det = dt.x() * du.y() - dt.y() * du.x();
                  if (converged || std::abs(det) < 1e-12) break;
                  t -= (f.x() * du.y() - f.y() * du.x()) / det;
                  u -= (dt.x() * f.y() - dt.y() * f.x()) / det;
                }
                if (!converged) continue;
                t = std::remainder(t, 2 * M_PI);
                if (!poses.insert({e1, e2, e3, L2.i, L2.j, L3.i, L3.j, std::llround(t * 1e7)}).second) continue;
                const Vector2 T = -rot(t, grown(e1, u));
                auto to_part = [&](const Vector2& w) { return rot(-t, w - T); };
                bool located = true;
                for (int k = 0; k < 3 && located; ++k) located = disc_robust(to_part(hole(holes[k])), edges[k]);
                for (int p = 0; p < 3 && located; ++p)
                  for (int q = p + 1; q < 3 && located; ++q) located = (hole(holes[p]) - hole(holes[q])).norm() > 2 * r + margin;
                if (!located) continue;
                for (int e4 = 0; e4 < n; ++e4) {
                  const Vector2 p0 = rot(t, grown(e4, 0)) + T, p1 = rot(t, grown(e4, 1)) + T;
                  const Vector2 inward = -rot(t, outward(e4));
                  for (int along = 0; along < 2; ++along) {
                    const int across = 1 - along;  // rail along x: a row y = line h
                    if (std::abs(inward[along]) < margin) continue;
                    const int direction = inward[along] > 0 ? 1 : -1;
                    if (std::abs(p1[across] - p0[across]) < margin) continue;
                    for (int line = static_cast<int>(std::floor(std::min(p0[across], p1[across]) / h));
                         line <= static_cast<int>(std::ceil(std::max(p0[across], p1[across]) / h)); ++line) {
                      const double w = (line * h - p0[across]) / (p1[across] - p0[across]);
                      if (!(w >= 0 && w <= 1)) continue;
                      const Vector2 centre = p0 + w * (p1 - p0);
                      // the nearest hole behind the plunger (a plunger within the margin of a hole is at it)
                      const double behind = direction > 0 ? std::floor((centre[along] + margin) / h) : std::ceil((centre[along] - margin) / h);
                      Vector2 base = centre;
                      base[along] = behind * h;
                      const double extension = std::abs(centre[along] - base[along]);
                      if (extension > stroke - margin) continue;
                      if (!disc_robust(to_part(centre), e4)) continue;
                      if (extension > margin && !disc_robust(to_part(base), -1)) continue;
                      const Lattice_point base_hole{static_cast<int>(std::llround(base.x() / h)), static_cast<int>(std::llround(base.y() / h))};
                      bool apart = true;
                      for (const Lattice_point& L : holes)
                        apart = apart && !(L == base_hole) && (hole(L) - centre).norm() > 2 * r + margin &&
                                (hole(L) - base).norm() > 2 * r + margin;
                      if (!apart) continue;
                      Grasp_2 grasp;
                      for (int k = 0; k < 4; ++k) {
                        const int e = k < 3 ? edges[k] : e4;
                        const Vector2 normal = -rot(t, outward(e));
                        const Vector2 disc = k < 3 ? hole(holes[k]) : centre;
                        grasp.contacts.push_back({disc + r * normal, normal, 0.0});
                      }
                      grasp.origin = rot(t, part.centroid()) + T;
                      grasp.r_max = part.max_distance_from(part.centroid());
                      const Verdict verdict = check_hull(grasp);
                      if (verdict.closure != Closure::force_closure || verdict.quality.r_ball_l1.value_or(0) < 1e-6) continue;
                      // a lattice shift (a, b) puts every hole and vertex on the plate, robustly
                      double a_low = -1e9, a_high = 1e9, b_low = -1e9, b_high = 1e9;
                      for (const Lattice_point& L : {holes[0], holes[1], holes[2], base_hole}) {
                        a_low = std::max<double>(a_low, -L.i), a_high = std::min<double>(a_high, o.plate_width - L.i);
                        b_low = std::max<double>(b_low, -L.j), b_high = std::min<double>(b_high, o.plate_height - L.j);
                      }
                      for (const Vector2& vertex : v) {
                        const Vector2 world = rot(t, vertex) + T;
                        a_low = std::max(a_low, std::ceil((margin - world.x()) / h));
                        a_high = std::min(a_high, std::floor((o.plate_width * h - world.x() - margin) / h));
                        b_low = std::max(b_low, std::ceil((margin - world.y()) / h));
                        b_high = std::min(b_high, std::floor((o.plate_height * h - world.y() - margin) / h));
                      }
                      if (a_low > a_high || b_low > b_high) continue;
                      const Lattice_point push = along == 0 ? Lattice_point{direction, 0} : Lattice_point{0, direction};
                      found.push_back({t, T, holes, e4, centre, base_hole, push});
                    }
                  }
                }
              }
          }
      }
  return found;
}

TEST(Modular_fixture, an_independent_brute_force_finds_no_fixture_the_enumeration_misses) {
  for (const Case& c : brute_force_cases()) {
    SCOPED_TRACE(c.name);
    const Lattice_fixture_result result = enumerate_lattice_fixtures(c.polygon, c.options);
    const std::vector<Brute_fixture> brute = brute_force(c.polygon, c.options);
    // every robust fixture is found by the brute force more than once in general; count distinct
    std::set<std::size_t> matched;
    std::size_t missed = 0;
    for (const Brute_fixture& b : brute) {
      std::optional<std::size_t> match;
      for (std::size_t index = 0; index < result.fixtures.size() && !match; ++index) {
        const Lattice_fixture& f = result.fixtures[index];
        // the same fixture up to a lattice translation: holes, clamp, pose
        const Lattice_point shift{f.locators[0].i - b.holes[0].i, f.locators[0].j - b.holes[0].j};
        const Vector2 offset = c.options.pitch * Vector2(shift.i, shift.j);
        bool same = f.contacts[3].edge == b.clamp_edge && f.clamp.direction == b.direction &&
                    f.clamp.base == Lattice_point{b.base.i + shift.i, b.base.j + shift.j} &&
                    (f.clamp.center - offset - b.clamp_center).norm() < 1e-6 &&
                    std::abs(std::remainder(f.rotation - b.rotation, 2 * M_PI)) < 1e-6 &&
                    (f.translation - offset - b.translation).norm() < 1e-6;
        for (int k = 1; k < 3 && same; ++k) same = f.locators[k] == Lattice_point{b.holes[k].i + shift.i, b.holes[k].j + shift.j};
        if (same) match = index;
      }
      if (match) {
        matched.insert(*match);
        continue;
      }
      ++missed;
      ADD_FAILURE() << "missed: rotation " << b.rotation << " translation (" << b.translation.x() << ", " << b.translation.y()
                    << ") holes (" << b.holes[1].i << "," << b.holes[1].j << ") (" << b.holes[2].i << "," << b.holes[2].j
                    << ") clamp edge " << b.clamp_edge << " base (" << b.base.i << "," << b.base.j << ") direction ("
                    << b.direction.i << "," << b.direction.j << ")";
    }
    EXPECT_EQ(missed, 0u);
    // the brute force is a real search: it finds most of the enumerated fixtures (the rest lie
    // within its margin of an edge of validity)
    EXPECT_GT(matched.size(), 0u);
    std::printf("[ brute    ] %s: %zu enumerated, %zu found by the brute force (%zu robust hits)\n", c.name.c_str(),
                result.count, matched.size(), brute.size());
  }
}

// CORE appends a warning to a file "Core_Diagnostics" in the working directory (and exits when
// it cannot write one) when it divides by an expression whose filtered double is 0; lattice_part_10
// at pitch 0.625 has plunger rails within rounding of parallel to an edge (exactly not parallel)
// whose division did that: the enumeration must leave the working directory alone.
TEST(Modular_fixture, the_enumeration_writes_no_file_in_the_working_directory) {
  const std::filesystem::path before = std::filesystem::current_path();
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("poinsot_lattice_cwd_" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  std::filesystem::current_path(scratch);
  Lattice_fixture_options options;
  options.pitch = 0.625;
  options.locator_radius = 0.125;
  options.top = 1;
  const Lattice_fixture_result result = enumerate_lattice_fixtures(data_polygon("synthesis/lattice_part_10.json"), options);
  const bool untouched = std::filesystem::is_empty(scratch);
  std::filesystem::current_path(before);
  std::filesystem::remove_all(scratch);
  EXPECT_EQ(result.count, 252912u);
  EXPECT_TRUE(untouched);
}

TEST(Modular_fixture, bad_input_throws) {
  Lattice_fixture_options options;
  options.pitch = 0.0;
  EXPECT_THROW((void)enumerate_lattice_fixtures(square(1.0), options), Error);
  options.pitch = 1.0;
  options.locator_radius = -0.1;
  EXPECT_THROW((void)enumerate_lattice_fixtures(square(1.0), options), Error);
  options.locator_radius = 0.1;
  options.plate_width = 0;
  EXPECT_THROW((void)enumerate_lattice_fixtures(square(1.0), options), Error);
  options.plate_width = 4;
  EXPECT_THROW((void)enumerate_lattice_fixtures({{0, 0}, {1, 0}}, options), Error);
  EXPECT_THROW((void)enumerate_lattice_fixtures({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, options), Error);  // bow tie
  options.threads = -1;
  EXPECT_THROW((void)enumerate_lattice_fixtures(square(1.0), options), Error);
}

TEST(Modular_fixture, top_keeps_the_best_and_the_count) {
  const Case c = cases()[0];
  Lattice_fixture_options options = c.options;
  const Lattice_fixture_result all = enumerate_lattice_fixtures(c.polygon, options);
  options.top = 3;
  const Lattice_fixture_result best = enumerate_lattice_fixtures(c.polygon, options);
  ASSERT_GE(all.count, 3u);
  EXPECT_EQ(best.count, all.count);
  ASSERT_EQ(best.fixtures.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(best.fixtures[k].quality, all.fixtures[k].quality);
}

// A locator in the L's concave corner touches two edges, so one fixture is reached through two
// triples of edges (the corner locator on either edge): it must be reported once. The physical
// signature (locator holes as a set, clamp, pose, plunger) is unique among the reported
// fixtures, and such two-edge locators do occur (the case is exercised).
TEST(Modular_fixture, a_locator_touching_two_edges_gives_one_fixture_not_two) {
  const std::vector<Vector2> polygon = data_polygon("synthesis/l_shape.json");
  std::size_t two_edge_locators = 0;
  {
    Lattice_fixture_options options;
    options.pitch = 1.0;
    options.locator_radius = 0.2;
    const double radius = options.locator_radius;
    options.plate_width = options.plate_height = 6;
    const Lattice_fixture_result result = enumerate_lattice_fixtures(polygon, options);
    std::set<std::tuple<std::vector<std::pair<int, int>>, int, int, int, int, long long, long long, long long>> seen;
    for (const Lattice_fixture& f : result.fixtures) {
      std::vector<std::pair<int, int>> holes;
      for (const Lattice_point& p : f.locators) holes.emplace_back(p.i, p.j);
      std::sort(holes.begin(), holes.end());
      const std::pair<int, int> anchor = holes[0];
      for (auto& h : holes) h.first -= anchor.first, h.second -= anchor.second;
      const Vector2 shift = options.pitch * Vector2(anchor.first, anchor.second);
      const Vector2 plunger = f.clamp.center - shift;
      EXPECT_TRUE(seen.insert({holes, f.clamp.base.i - anchor.first, f.clamp.base.j - anchor.second, f.clamp.direction.i,
                               f.clamp.direction.j, std::llround(std::remainder(f.rotation, 2 * M_PI) * 1e6),
                               std::llround(plunger.x() * 1e6), std::llround(plunger.y() * 1e6)})
                      .second);
      // locators at distance r from two edges of the placed part
      const double c = std::cos(f.rotation), s = std::sin(f.rotation);
      for (const Lattice_point& p : f.locators) {
        const Vector2 world = options.pitch * Vector2(p.i, p.j) - f.translation;
        const Vector2 local(c * world.x() + s * world.y(), -s * world.x() + c * world.y());
        int touched = 0;
        for (std::size_t k = 0; k < polygon.size(); ++k) {
          const Vector2 a = polygon[k], b = polygon[(k + 1) % polygon.size()];
          const double t = std::clamp((local - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
          if (std::abs((a + t * (b - a) - local).norm() - radius) < 1e-9) ++touched;
        }
        if (touched >= 2) ++two_edge_locators;
      }
    }
  }
  EXPECT_GT(two_edge_locators, 0u);  // 172 of them
}

// The enumeration runs in parallel over the triples of edges; the result is the same, in the
// same order, on one thread and on several.
TEST(Modular_fixture, the_result_is_the_same_on_any_thread_count) {
  for (const Case& c : brute_force_cases()) {
    SCOPED_TRACE(c.name);
    Lattice_fixture_options one = c.options, two = c.options;
    one.threads = 1;
    two.threads = 2;
    const Lattice_fixture_result a = enumerate_lattice_fixtures(c.polygon, one);
    const Lattice_fixture_result b = enumerate_lattice_fixtures(c.polygon, two);
    ASSERT_EQ(a.count, b.count);
    ASSERT_EQ(a.fixtures.size(), b.fixtures.size());
    EXPECT_EQ(a.statistics.poses, b.statistics.poses);
    EXPECT_EQ(a.statistics.clamp_candidates, b.statistics.clamp_candidates);
    for (std::size_t k = 0; k < a.fixtures.size(); ++k) {
      EXPECT_EQ(a.fixtures[k].locators, b.fixtures[k].locators);
      EXPECT_EQ(a.fixtures[k].clamp.base, b.fixtures[k].clamp.base);
      EXPECT_EQ(a.fixtures[k].rotation, b.fixtures[k].rotation);
      EXPECT_EQ(a.fixtures[k].translation, b.fixtures[k].translation);
      EXPECT_EQ(a.fixtures[k].quality, b.fixtures[k].quality);
    }
  }
}

}  // namespace
}  // namespace poinsot
