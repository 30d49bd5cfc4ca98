// Planar boundaries with the s in [0, 1) parameterisation (SPEC 4): polygons (thesis sp_j),
// ellipses (per-point normalised normal), and curves of segments and arcs.

#include <poinsot/geometry/curve_boundary.h>
#include <poinsot/geometry/ellipse_boundary.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon_boundary.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace poinsot {
namespace {

constexpr double pi = std::numbers::pi;

Polygon_2 l_shape() { return Polygon_2({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}}); }

TEST(PolygonBoundary, CumulativeFractionsAreThePerimeterFractionsAtVertices) {
  const Polygon_boundary boundary(l_shape());
  ASSERT_DOUBLE_EQ(boundary.perimeter(), 14.0);
  const std::vector<double> expected = {0.0, 4.0 / 14, 5.0 / 14, 8.0 / 14, 10.0 / 14, 11.0 / 14, 1.0};
  ASSERT_EQ(boundary.vertex_fractions().size(), expected.size());
  for (std::size_t j = 0; j < expected.size(); ++j) EXPECT_NEAR(boundary.vertex_fractions()[j], expected[j], 1e-15);
  EXPECT_EQ(boundary.corners().size(), 6u);
}

TEST(PolygonBoundary, PointsLieOnTheEdgeWithItsInwardNormal) {
  const Polygon_boundary boundary(l_shape());
  // s = 2/14 is the middle of edge 0 from (0,0) to (4,0): point (2, 0), normal +y.
  const Boundary_point mid = boundary.at(2.0 / 14);
  EXPECT_NEAR((mid.point - Vector2(2, 0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((mid.normal - Vector2(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(mid.valid);
  // The reflex edge from (4,1) to (1,1): inward normal is -y.
  const Boundary_point reflex = boundary.at(6.5 / 14);
  EXPECT_NEAR((reflex.point - Vector2(2.5, 1)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((reflex.normal - Vector2(0, -1)).norm(), 0.0, 1e-15);
  // Every sample: on the edge j whose interval [sp_j, sp_j+1) holds s, with that edge's unit
  // inward normal.
  const Polygon_2& polygon = boundary.polygon();
  const std::vector<double>& fractions = boundary.vertex_fractions();
  for (int sample = 0; sample < 1000; ++sample) {
    const double s = (sample + 0.5) / 1000.0;
    const Boundary_point p = boundary.at(s);
    const auto j = static_cast<std::size_t>(std::upper_bound(fractions.begin(), fractions.end(), s) - fractions.begin()) - 1;
    const Vector2 a = polygon.vertex(j), b = polygon.vertex(j + 1);
    const double t = (p.point - a).dot(b - a) / (b - a).squaredNorm();
    EXPECT_GE(t, 0.0);
    EXPECT_LE(t, 1.0);
    EXPECT_LT((a + t * (b - a) - p.point).norm(), 1e-13) << s;
    EXPECT_NEAR((p.normal - polygon.inward_normal(j)).norm(), 0.0, 1e-15) << s;
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-15);
  }
}

TEST(PolygonBoundary, ContactsNearAVertexAreRejectedUnlessAllowed) {
  const Polygon_boundary strict(l_shape(), {.corner_margin = 0.1});
  EXPECT_FALSE(strict.at(0.0).valid);
  EXPECT_FALSE(strict.at(4.0 / 14).valid);              // exactly at vertex (4, 0)
  EXPECT_FALSE(strict.at((4.0 - 0.09) / 14).valid);     // 0.09 before it
  EXPECT_TRUE(strict.at((4.0 - 0.11) / 14).valid);      // 0.11 before it
  EXPECT_FALSE(strict.at(1.0 - 0.05 / 14).valid);       // wraps to the first vertex
  EXPECT_NEAR(strict.distance_to_corner(1.0 / 14), 1.0, 1e-12);
  const Polygon_boundary relaxed(l_shape(), {.corner_margin = 0.1, .allow_corners = true});
  EXPECT_TRUE(relaxed.at(4.0 / 14).valid);
  // At a vertex the half-open interval picks the next edge.
  EXPECT_NEAR((relaxed.at(4.0 / 14).normal - Vector2(-1, 0)).norm(), 0.0, 1e-15);
  EXPECT_THROW(Polygon_boundary(l_shape(), {.corner_margin = -1.0}), Error);
}

TEST(PolygonBoundary, SIsTakenModuloOne) {
  const Polygon_boundary boundary(l_shape());
  EXPECT_NEAR((boundary.at(1.25).point - boundary.at(0.25).point).norm(), 0.0, 1e-14);
  EXPECT_NEAR((boundary.at(-0.75).point - boundary.at(0.25).point).norm(), 0.0, 1e-14);
  EXPECT_THROW(boundary.at(std::nan("")), Error);
  EXPECT_NEAR(Planar_boundary::circular_distance(0.95, 0.05), 0.1, 1e-15);
}

TEST(EllipseBoundary, PointsAndNormalsFollowSpecFour) {
  const Ellipse_boundary ellipse(2.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const double s = k / 200.0;
    const Boundary_point p = ellipse.at(s);
    const double th = ellipse.angle_at(s);
    EXPECT_NEAR(p.point.x(), 2.0 * std::cos(th), 1e-15);
    EXPECT_NEAR(p.point.y(), 1.0 * std::sin(th), 1e-15);
    const Vector2 expected = -Vector2(1.0 * std::cos(th), 2.0 * std::sin(th)).normalized();
    EXPECT_NEAR((p.normal - expected).norm(), 0.0, 1e-15);
    EXPECT_NEAR(p.point.x() * p.point.x() / 4.0 + p.point.y() * p.point.y(), 1.0, 1e-14);
    EXPECT_TRUE(p.valid);
  }
  EXPECT_TRUE(ellipse.corners().empty());
  EXPECT_FALSE(ellipse.normals_meet_at().has_value());
}

TEST(EllipseBoundary, SIsUniformInArcLength) {
  // Perimeter of the 2 x 1 ellipse: 9.688448220547675 (complete elliptic integral).
  const Ellipse_boundary ellipse(2.0, 1.0);
  EXPECT_NEAR(ellipse.perimeter(), 9.688448220547675, 1e-11);
  // A fine chord sum between s-samples matches s * perimeter.
  double length = 0.0;
  const int samples = 20000;
  for (int k = 0; k < samples / 4; ++k) length += (ellipse.at((k + 1.0) / samples).point - ellipse.at(k * 1.0 / samples).point).norm();
  EXPECT_NEAR(length, 0.25 * ellipse.perimeter(), 1e-6);
  EXPECT_NEAR(ellipse.angle_at(0.25), pi / 2, 1e-12);  // symmetry: a quarter of the perimeter
}

TEST(EllipseBoundary, ACircleHasConcurrentNormalsAndBadRadiiThrow) {
  const Ellipse_boundary circle(1.5, 1.5, Vector2(1, 2));
  ASSERT_TRUE(circle.normals_meet_at().has_value());
  EXPECT_EQ(*circle.normals_meet_at(), Vector2(1, 2));
  EXPECT_NEAR(circle.perimeter(), 3.0 * pi, 1e-12);
  EXPECT_THROW(Ellipse_boundary(0.0, 1.0), Error);
  EXPECT_THROW(Ellipse_boundary(1.0, -1.0), Error);
  EXPECT_THROW(Ellipse_boundary(std::nan(""), 1.0), Error);
}

std::vector<Curve_piece> stadium() {
  // Segment along the bottom, half circle on the right, segment on top, half circle left.
  return {Curve_piece::segment({0, -1}, {2, -1}), Curve_piece::arc({2, 0}, 1.0, -pi / 2, pi),
          Curve_piece::segment({2, 1}, {0, 1}), Curve_piece::arc({0, 0}, 1.0, pi / 2, pi)};
}

TEST(CurveBoundary, StadiumHasExactLengthAreaCentroidAndNoCorners) {
  const Curve_boundary curve(stadium());
  EXPECT_NEAR(curve.perimeter(), 4.0 + 2.0 * pi, 1e-14);
  EXPECT_NEAR((curve.centroid() - Vector2(1, 0)).norm(), 0.0, 1e-11);
  EXPECT_NEAR(curve.r_max(), 2.0, 1e-11);
  EXPECT_TRUE(curve.corners().empty());  // tangent-continuous junctions
  EXPECT_FALSE(curve.was_reversed());
  // On the right arc the normal points to its centre (2, 0).
  const double s = (2.0 + pi / 2) / curve.perimeter();
  const Boundary_point p = curve.at(s);
  EXPECT_NEAR((p.point - Vector2(3, 0)).norm(), 0.0, 1e-13);
  EXPECT_NEAR((p.normal - Vector2(-1, 0)).norm(), 0.0, 1e-13);
  EXPECT_FALSE(curve.normals_meet_at().has_value());
}

TEST(CurveBoundary, ClockwiseInputIsReversedKeepingTheStart) {
  std::vector<Curve_piece> backwards;
  const auto forward = stadium();
  for (auto it = forward.rbegin(); it != forward.rend(); ++it) backwards.push_back(it->reversed());
  const Curve_boundary curve(backwards);
  EXPECT_TRUE(curve.was_reversed());
  EXPECT_NEAR((curve.at(0.0).point - Vector2(0, -1)).norm(), 0.0, 1e-14);
  for (int k = 0; k < 50; ++k) {
    const Boundary_point p = curve.at(k / 50.0);
    // Inward: a small step along the normal lands inside the stadium.
    const Vector2 q = p.point + 1e-3 * p.normal;
    const double dx = std::clamp(q.x(), 0.0, 2.0) - q.x();
    EXPECT_LT(std::hypot(dx, q.y()), 1.0);
  }
}

TEST(CurveBoundary, CornersAreTangentDiscontinuitiesAndPolylinesAreSmoothWhenDense) {
  // A half disc: the diameter meets the arc at right angles: two corners.
  const Curve_boundary half({Curve_piece::segment({-1, 0}, {1, 0}), Curve_piece::arc({0, 0}, 1.0, 0.0, pi)},
                            {.corner_margin = 0.05});
  ASSERT_EQ(half.corners().size(), 2u);
  EXPECT_FALSE(half.at(0.0).valid);
  EXPECT_TRUE(half.at(0.1).valid);
  std::vector<Vector2> circle;
  for (int k = 0; k < 360; ++k) circle.emplace_back(std::cos(2 * pi * k / 360), std::sin(2 * pi * k / 360));
  std::vector<Curve_piece> chords;
  for (std::size_t k = 0; k < circle.size(); ++k)
    chords.push_back(Curve_piece::segment(circle[k], circle[(k + 1) % circle.size()]));
  const Curve_boundary dense(std::move(chords));
  EXPECT_TRUE(dense.corners().empty());
  const Curve_boundary full({Curve_piece::arc({1, 1}, 2.0, 0.0, pi), Curve_piece::arc({1, 1}, 2.0, pi, pi)});
  ASSERT_TRUE(full.normals_meet_at().has_value());
  EXPECT_NEAR((*full.normals_meet_at() - Vector2(1, 1)).norm(), 0.0, 1e-15);
}

TEST(CurveBoundary, BadCurvesAreRejectedNamingThePiece) {
  auto message = [](std::vector<Curve_piece> pieces) {
    try {
      Curve_boundary curve(std::move(pieces));
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  auto open = stadium();
  open.pop_back();
  EXPECT_NE(message(open).find("open"), std::string::npos) << message(open);
  auto gap = stadium();
  gap[2] = Curve_piece::segment({2, 1.5}, {0, 1});
  EXPECT_NE(message(gap).find("curve piece 1"), std::string::npos) << message(gap);
  EXPECT_NE(message({Curve_piece::segment({0, 0}, {0, 0})}).find("zero length"), std::string::npos);
  EXPECT_NE(message({Curve_piece::arc({0, 0}, -1.0, 0.0, 1.0)}).find("radius"), std::string::npos);
  // A figure eight crosses itself.
  const std::vector<Curve_piece> eight = {Curve_piece::segment({0, 0}, {2, 2}), Curve_piece::segment({2, 2}, {2, 0}),
                                          Curve_piece::segment({2, 0}, {0, 2}), Curve_piece::segment({0, 2}, {0, 0})};
  EXPECT_NE(message(eight).find("not simple"), std::string::npos) << message(eight);
}

}  // namespace
}  // namespace poinsot
