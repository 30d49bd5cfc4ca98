// The one construction of the planar friction-cone edges (geometry/friction_cone.h,
// `cone_edges<NT>`, SPEC 1): in exact arithmetic the edges are z rotated by +alpha and -alpha
// and scaled by sqrt(1 + mu^2); in doubles they are the same doubles as the vector form every
// floating-point method uses; the unit edges are those directions at unit length.

#include <poinsot/geometry/friction_cone.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace poinsot {
namespace {

/// Random contacts: unit and non-unit normals, dyadic and inexact friction, and mu = 0.
std::vector<Contact_2> contacts() {
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0), friction(0.0, 1.5);
  std::vector<Contact_2> result;
  for (int i = 0; i < 200; ++i) {
    Vector2 normal(coordinate(random), coordinate(random));
    if (i % 3 == 0) normal.normalize();
    const double mu = i % 5 == 0 ? 0.0 : i % 5 == 1 ? 0.5 : i % 5 == 2 ? std::tan(20.0 * std::numbers::pi / 180.0) : friction(random);
    result.push_back({Vector2(coordinate(random), coordinate(random)), normal, mu});
  }
  return result;
}

TEST(planar_cone_edges, exact_edges_are_the_normal_rotated_by_plus_and_minus_alpha) {
  using NT = CGAL::Mpzf;
  for (const Contact_2& contact : contacts()) {
    const Planar_cone_edges<NT> cone = cone_edges<NT>(contact);
    const NT zx(contact.normal.x()), zy(contact.normal.y()), mu(contact.mu), z2 = zx * zx + zy * zy;
    ASSERT_EQ(cone.count, contact.mu == 0.0 ? 1 : 2);
    for (int side = 0; side < cone.count; ++side) {
      const NT &vx = cone.edges[side][0], &vy = cone.edges[side][1];
      // v . z = |z|^2 and z x v = +-mu |z|^2 (+ for the first edge), exactly: v = z + -mu perp(z).
      EXPECT_TRUE(vx * zx + vy * zy == z2);
      EXPECT_TRUE(zx * vy - zy * vx == (side == 0 ? NT(mu * z2) : NT(-(mu * z2))));
    }
  }
}

TEST(planar_cone_edges, doubles_are_the_vector_form_and_enclosed_by_intervals) {
  using Interval = CGAL::Interval_nt<false>;
  CGAL::Protect_FPU_rounding<true> upward;
  for (const Contact_2& contact : contacts()) {
    const Cone_edges_2 vectors = [&] {
      CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
      return cone_edges(contact);
    }();
    const Planar_cone_edges<double> doubles = [&] {
      CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);
      return cone_edges<double>(contact);
    }();
    const Planar_cone_edges<Interval> intervals = cone_edges<Interval>(contact);
    ASSERT_EQ(vectors.count, doubles.count);
    ASSERT_EQ(intervals.count, doubles.count);
    for (int side = 0; side < doubles.count; ++side)
      for (int axis = 0; axis < 2; ++axis) {
        const double value = doubles.edges[side][axis];
        EXPECT_EQ(vectors.edges[side][axis], value);  // (the same doubles, bit for bit)
        EXPECT_TRUE(intervals.edges[side][axis].inf() <= value && value <= intervals.edges[side][axis].sup());
      }
  }
}

TEST(planar_cone_edges, unit_edges_are_the_edges_at_unit_length) {
  for (const Contact_2& contact : contacts()) {
    const Cone_edges_2 edges = cone_edges(contact), unit = unit_cone_edges(contact);
    ASSERT_EQ(unit.count, edges.count);
    for (int side = 0; side < unit.count; ++side) {
      EXPECT_NEAR(unit.edges[side].norm(), 1.0, 4e-16);
      EXPECT_NEAR(cross(unit.edges[side], edges.edges[side].normalized()), 0.0, 4e-16);
      EXPECT_GT(unit.edges[side].dot(edges.edges[side]), 0.0);
    }
    if (unit.count == 1) {
      EXPECT_EQ(unit.edges[1], Vector2::Zero());
    }
  }
}

}  // namespace
}  // namespace poinsot
