// The geometric test's filter chain and its Q_G hull, audited: every stage of the chain
// (static error bounds, intervals, exact numbers) must give what exact numbers alone give,
// on generic, nearly degenerate and exactly degenerate grasps; and Q_G must be the area and
// centroid of the exact convex hull of the tips of all forces through o (CGAL, exact
// constructions; planar_geometric_reference.h).

#include "planar_geometric_reference.h"

#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/grasp.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace poinsot {
namespace {

Geometric_options starting_at(Geometric_arithmetic stage) {
  Geometric_options options;
  options.first_stage = stage;
  return options;
}

/// random grasps of every kind the filters must handle: generic ellipse grasps, grasps on
/// integer grids (exact zeros: parallel, collinear and concurrent lines, o on lines of action),
/// the same nudged by one unit in the last place (nearly zero), and extreme scales (where the
/// static bounds give up and intervals take over).
std::vector<Grasp_2> audit_grasps(std::uint64_t seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::uniform_int_distribution<int> small_integer(-3, 3), kind_of(0, 3), contact_count(2, 6);
  std::vector<Grasp_2> grasps;
  for (int g = 0; g < count; ++g) {
    const int kind = kind_of(rng), n = contact_count(rng);
    const double mu = g % 3 == 0 ? 0.0 : g % 3 == 1 ? 0.364 : 1.0;
    std::vector<Contact_2> contacts;
    Vector2 origin = Vector2::Zero();
    if (kind == 0 || kind == 3) {  // the ellipse of SPEC 5, at scale 1 or extreme
      const double scale = kind == 0 ? 1.0 : (g % 2 == 0 ? 1e-170 : 1e150);
      for (int i = 0; i < n; ++i) {
        const double t = angle(rng);
        contacts.push_back({scale * Vector2(2 * std::cos(t), std::sin(t)),
                            -Vector2(std::cos(t), 2 * std::sin(t)).normalized(), mu});
      }
    } else {  // integer grid, nudged by an ulp in kind 2
      auto coordinate = [&] {
        const double x = small_integer(rng);
        return kind == 2 && rng() % 2 == 0 ? std::nextafter(x, rng() % 2 == 0 ? 10.0 : -10.0) : x;
      };
      for (int i = 0; i < n; ++i) {
        Vector2 normal(small_integer(rng), small_integer(rng));
        if (normal.isZero()) normal = Vector2(1, 0);
        contacts.push_back({Vector2(coordinate(), coordinate()), normal, mu});
      }
      origin = Vector2(coordinate(), coordinate());
    }
    grasps.push_back(make_grasp(std::move(contacts), nullptr, origin, 1.0));
  }
  return grasps;
}

TEST(planar_geometric_filters, every_stage_agrees_with_exact) {
  Geometric_checker filtered(starting_at(Geometric_arithmetic::static_filter));
  Geometric_checker intervals(starting_at(Geometric_arithmetic::intervals));
  Geometric_checker exact(starting_at(Geometric_arithmetic::exact));
  int decided_by[3] = {0, 0, 0};
  const std::vector<Grasp_2> grasps = audit_grasps(5, 20000);
  for (std::size_t g = 0; g < grasps.size(); ++g) {
    const Geometric_result reference = exact.check(grasps[g]);
    EXPECT_EQ(reference.decided_by, Geometric_arithmetic::exact);
    for (Geometric_checker* checker : {&filtered, &intervals}) {
      const Geometric_result& result = checker->check(grasps[g]);
      ++decided_by[static_cast<int>(result.decided_by)];
      ASSERT_EQ(result.verdict.closure, reference.verdict.closure) << "grasp " << g;
      ASSERT_EQ(result.moments_of_both_signs, reference.moments_of_both_signs) << "grasp " << g;
      // The deciding forces and the polygon are the same forces, from the same edges.
      for (const auto list : {&Geometric_result::forces, &Geometric_result::polygon}) {
        ASSERT_EQ((result.*list).size(), (reference.*list).size()) << "grasp " << g;
        for (std::size_t i = 0; i < (result.*list).size(); ++i) {
          const Force_through_origin &f = (result.*list)[i], &r = (reference.*list)[i];
          ASSERT_TRUE(f.force.allFinite()) << "grasp " << g;
          EXPECT_EQ(f.first_edge, r.first_edge);
          EXPECT_EQ(f.second_edge, r.second_edge);
          EXPECT_EQ(f.configuration, r.configuration);
          EXPECT_EQ(f.force, r.force) << "grasp " << g;  // (the same doubles: tips never depend on the stage)
        }
      }
      ASSERT_EQ(result.verdict.quality.q_g.has_value(), reference.verdict.quality.q_g.has_value());
      if (reference.verdict.quality.q_g) {
        EXPECT_NEAR(*result.verdict.quality.q_g, *reference.verdict.quality.q_g, 1e-12) << "grasp " << g;
      }
      ASSERT_EQ(std::get<Planar_force_certificate>(result.verdict.certificate).unresisted_wrench.has_value(),
                std::get<Planar_force_certificate>(reference.verdict.certificate).unresisted_wrench.has_value());
    }
  }
  // Every stage was exercised, and the static filter decided most grasps.
  EXPECT_GT(decided_by[0], 5000);
  EXPECT_GT(decided_by[1], 500);
  EXPECT_GT(decided_by[2], 500);
}

TEST(planar_geometric_filters, generic_grasps_are_decided_by_the_static_filter) {
  Geometric_checker checker;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  int static_decisions = 0;
  const int count = 20000;
  for (int g = 0; g < count; ++g) {
    std::vector<Contact_2> contacts;
    for (int i = 0; i < 4; ++i) {
      const double t = angle(rng);
      contacts.push_back({{2 * std::cos(t), std::sin(t)}, -Vector2(std::cos(t), 2 * std::sin(t)).normalized(), 0.364});
    }
    static_decisions += checker.check(make_grasp(contacts)).decided_by == Geometric_arithmetic::static_filter;
  }
  EXPECT_GE(static_decisions, count - count / 1000);  // at least 99.9 %
}

TEST(planar_geometric_filters, exact_zeros_go_past_the_static_filter) {
  // Two opposed frictionless fingers on one line: the parallel pair's zero cross product is
  // never certified by the static filter; intervals certify it (a point interval is exact).
  const Geometric_result pinch =
      check_geometric(make_grasp({{{-1, 0}, {1, 0}, 0.0}, {{1, 0}, {-1, 0}, 0.0}}, nullptr, Vector2(0, 0.5), 1.0));
  EXPECT_EQ(pinch.decided_by, Geometric_arithmetic::intervals);
  EXPECT_EQ(pinch.verdict.closure, Closure::marginal);
  // A cone edge z + mu perp(z) with the double mu = 0.1 whose line passes exactly through o:
  // the zero moment comes out of rounded products, so only exact arithmetic decides it.
  const Geometric_result through =
      check_geometric(make_grasp({{{1, 1}, {2, 2}, 0.1}}, nullptr, Vector2(0.1, -0.1), 1.0));
  EXPECT_EQ(through.decided_by, Geometric_arithmetic::exact);
}

TEST(planar_geometric_filters, q_g_is_that_of_the_exact_hull_of_every_force) {
  Geometric_checker checker;
  int fc = 0;
  for (const Grasp_2& grasp : audit_grasps(13, 20000)) {
    const Geometric_result& result = checker.check(grasp);
    if (!result.verdict.force_closure()) continue;
    ++fc;
    // The tips are at most 2 long: Q_G's terms are O(1), and rounding is far below 1e-12.
    EXPECT_Q_G_NEAR(*result.verdict.quality.q_g, test::reference_q_g(test::reference_forces(grasp)));
  }
  EXPECT_GT(fc, 2000);
}

}  // namespace
}  // namespace poinsot
