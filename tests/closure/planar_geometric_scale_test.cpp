// The geometric test without the list of all pairs (issue 9): the verdict from the extreme
// forces through o, Q_G from the pairs that can reach beyond the polygon found so far, and
// bounded certificates. Checked against the full enumeration with exact numbers
// (planar_geometric_reference.h) and against the exact CGAL hull, on generic, nearly
// degenerate and exactly degenerate grasps of 3 to 64 contacts.

#include "planar_baselines_test_grasps.h"
#include "planar_geometric_reference.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/error.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace poinsot {
namespace {

using test::Exact;

/// expects the polygon's vertices to be those of the exact hull of all tips, up to slivers:
/// a hull vertex the polygon leaves out must lie within 1e-12 of it (a tip rounded off the
/// line of two others, as parallel faces give; it changes Q_G by less than rounding).
void expect_polygon_of_every_tip(const std::vector<Force_through_origin>& polygon, const test::Reference& reference) {
  const std::vector<Vector2> expected = test::reference_polygon(reference);
  for (const Force_through_origin& vertex : polygon) {
    const bool found = std::any_of(expected.begin(), expected.end(),
                                   [&](const Vector2& p) { return (p - vertex.force).norm() <= 1e-12; });
    EXPECT_TRUE(found) << vertex.force.transpose();
  }
  ASSERT_GE(polygon.size(), 3u);
  for (const Vector2& p : expected) {
    double outside = -std::numeric_limits<double>::infinity();  // the largest distance beyond an edge's line
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vector2 &a = polygon[i].force, &b = polygon[(i + 1) % polygon.size()].force;
      outside = std::max(outside, -cross(b - a, p - a) / (b - a).norm());
    }
    EXPECT_LE(outside, 1e-12) << p.transpose();
  }
}

TEST(planar_geometric_scale, verdict_and_q_g_match_the_full_enumeration) {
  Geometric_checker checker;
  int fc = 0, marginal = 0, not_in_equilibrium = 0;
  for (const Grasp_2& grasp : test::grasps_of_every_kind(31, 3000, 2, 8)) {
    const test::Reference reference = test::reference_forces(grasp);
    const Geometric_result& result = checker.check(grasp);
    const Closure expected = test::reference_closure(reference);
    ASSERT_EQ(result.verdict.closure, expected);
    EXPECT_EQ(result.moments_of_both_signs, reference.positive_moment && reference.negative_moment);
    fc += expected == Closure::force_closure;
    marginal += expected == Closure::marginal;
    not_in_equilibrium += expected == Closure::not_in_equilibrium;
    ASSERT_EQ(result.verdict.quality.q_g.has_value(), expected == Closure::force_closure);
    if (expected == Closure::force_closure) {
      EXPECT_Q_G_NEAR(*result.verdict.quality.q_g, test::reference_q_g(reference));
      expect_polygon_of_every_tip(result.polygon, reference);
    }
  }
  // Every outcome is well represented.
  EXPECT_GT(fc, 300);
  EXPECT_GT(marginal, 100);
  EXPECT_GT(not_in_equilibrium, 300);
}

TEST(planar_geometric_scale, verdict_matches_the_exact_hull_up_to_64_contacts) {
  Geometric_checker checker({.compute_quality = false, .keep_polygon = false});
  int fc = 0, other = 0;
  for (const Grasp_2& grasp : test::grasps_of_every_kind(37, 360, 3, 64)) {
    const Closure expected = check_hull(grasp).closure;
    ASSERT_EQ(checker.check(grasp).verdict.closure, expected);
    (expected == Closure::force_closure ? fc : other) += 1;
  }
  EXPECT_GT(fc, 60);
  EXPECT_GT(other, 20);
}

/// calls `expect(grasp, result)` for the FC grasps among `grasps` and returns their number.
template <class Expect>
int for_each_force_closure(const std::vector<Grasp_2>& grasps, const Expect& expect) {
  Geometric_checker checker;
  int fc = 0;
  for (const Grasp_2& grasp : grasps) {
    const Geometric_result& result = checker.check(grasp);
    if (!result.verdict.force_closure()) continue;
    ++fc;
    expect(grasp, result);
  }
  return fc;
}

TEST(planar_geometric_scale, q_g_polygon_is_the_hull_of_every_tip_up_to_64_contacts) {
  const int fc = for_each_force_closure(test::grasps_of_every_kind(41, 180, 9, 64),
                                        [](const Grasp_2& grasp, const Geometric_result& result) {
                                          const test::Reference reference = test::reference_forces(grasp);
                                          EXPECT_Q_G_NEAR(*result.verdict.quality.q_g, test::reference_q_g(reference));
                                          expect_polygon_of_every_tip(result.polygon, reference);
                                        });
  EXPECT_GT(fc, 60);
}

/// returns the exact direction of a reported force through o from its source edges.
std::array<Exact, 2> exact_direction(const std::vector<test::Reference_edge>& edges,
                                     const Force_through_origin& force) {
  const test::Reference_edge& a = edges[static_cast<std::size_t>(force.first_edge)];
  if (force.second_edge < 0) return {a.vx, a.vy};
  const test::Reference_edge& b = edges[static_cast<std::size_t>(force.second_edge)];
  const Exact ta = CGAL::abs(a.t), tb = CGAL::abs(b.t);
  return {tb * a.vx + ta * b.vx, tb * a.vy + ta * b.vy};
}

struct Exact_vector {
  Exact x, y;
};

TEST(planar_geometric_scale, certificates_are_at_most_four_forces_that_positively_span) {
  const int fc = for_each_force_closure(
      test::grasps_of_every_kind(43, 1200, 3, 64), [](const Grasp_2& grasp, const Geometric_result& result) {
        ASSERT_LE(result.forces.size(), 4u);
        ASSERT_EQ(std::get<Planar_force_certificate>(result.verdict.certificate).forces.size(), result.forces.size());
        const std::vector<test::Reference_edge> edges = test::reference_edges(grasp);
        std::vector<Exact_vector> directions;
        for (const Force_through_origin& force : result.forces) {
          // A force through o: an edge through o, or a pair with strictly opposite moments.
          const test::Reference_edge& a = edges[static_cast<std::size_t>(force.first_edge)];
          if (force.second_edge < 0) {
            EXPECT_EQ(a.sign, CGAL::ZERO);
          } else {
            EXPECT_EQ(a.sign, -edges[static_cast<std::size_t>(force.second_edge)].sign);
            EXPECT_NE(a.sign, CGAL::ZERO);
          }
          const auto [x, y] = exact_direction(edges, force);
          directions.push_back({x, y});
          // The reported force (thesis magnitude, at most 2) points along the exact direction.
          const Vector2 exact = Vector2(CGAL::to_double(x), CGAL::to_double(y)).normalized();
          EXPECT_LE(force.force.norm(), 2.0 + 1e-12);
          EXPECT_NEAR((force.force.normalized() - exact).norm(), 0.0, 1e-9) << force.force.transpose();
        }
        EXPECT_EQ(test::reference_span(directions), test::Reference_span::positive);
      });
  EXPECT_GT(fc, 300);
}

TEST(planar_geometric_scale, the_unresisted_push_is_unresisted_by_every_force) {
  Geometric_checker checker;
  int checked = 0;
  for (const Grasp_2& grasp : test::grasps_of_every_kind(47, 1500, 2, 8)) {
    const Geometric_result& result = checker.check(grasp);
    if (result.verdict.force_closure() || !result.moments_of_both_signs) continue;
    ASSERT_LE(result.forces.size(), 4u);
    const std::optional<Vector3>& unresisted = std::get<Planar_force_certificate>(result.verdict.certificate).unresisted_wrench;
    ASSERT_TRUE(unresisted.has_value());
    const Vector2 push = unresisted->head<2>();
    ASSERT_NEAR(push.norm(), 1.0, 1e-12);
    // No force through o has a component against the push: the contacts cannot resist it.
    for (const test::Reference_force& f : test::reference_forces(grasp).forces) {
      const Vector2 direction(CGAL::to_double(f.x), CGAL::to_double(f.y));
      EXPECT_LE(-push.dot(direction.normalized()), 1e-9);
    }
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(planar_geometric_scale, reports_stay_bounded_for_many_contacts) {
  // 2 000 frictional contacts: 4 000 cone edges, about 4 million pairs. The deciding forces
  // are at most four, the polygon has at most as many vertices as it has, and Q_G is that of
  // the polygon.
  std::vector<Contact_2> contacts;
  for (int i = 0; i < 2000; ++i)
    contacts.push_back(test::ellipse_contact(2.0 * std::numbers::pi * (i + 0.37) / 2000, 0.364));
  const Geometric_result result = check_geometric(make_grasp(contacts, nullptr, Vector2::Zero(), 2.0));
  ASSERT_TRUE(result.verdict.force_closure());
  EXPECT_LE(result.forces.size(), 4u);
  EXPECT_EQ(std::get<Planar_force_certificate>(result.verdict.certificate).forces.size(), result.forces.size());
  EXPECT_GE(result.polygon.size(), 3u);
  EXPECT_LT(result.polygon.size(), 4000u);
  EXPECT_GT(*result.verdict.quality.q_g, 0.9);  // nearly the disc of radius 2: Q_G -> 1
}

// ---- input validation, as the other planar methods (closure/src/planar_grasp_validation.h) ----

std::string message_for(const Grasp_2& grasp) {
  try {
    check_geometric(grasp);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

TEST(planar_geometric_scale, bad_contacts_are_rejected_with_one_line_naming_the_contact) {
  const Grasp_2 good = make_grasp(std::vector<Contact_2>{{{-1, 0}, {1, 0}, 0.5}, {{1, 0}, {-1, 0}, 0.5}});
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Bad {
    int contact;
    Contact_2 value;
    const char* says;
  };
  const std::vector<Bad> cases = {
      {1, {{nan, 0}, {-1, 0}, 0.5}, "point has a coordinate that is not finite"},
      {0, {{-1, 0}, {inf, 0}, 0.5}, "normal has a coordinate that is not finite"},
      {1, {{1, 0}, {0, 0}, 0.5}, "normal is zero"},
      {0, {{-1, 0}, {1, 0}, -0.1}, "mu is negative"},
      {1, {{1, 0}, {-1, 0}, nan}, "mu is not finite"},
  };
  for (const Bad& bad : cases) {
    Grasp_2 grasp = good;  // built by hand, past make_grasp's own checks
    grasp.contacts[static_cast<std::size_t>(bad.contact)] = bad.value;
    const std::string message = message_for(grasp);
    EXPECT_EQ(message, "geometric: contact " + std::to_string(bad.contact) + ": " + bad.says);
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  Grasp_2 no_origin = good;
  no_origin.origin.x() = nan;
  EXPECT_EQ(message_for(no_origin), "geometric: origin has a coordinate that is not finite");
  Grasp_2 no_contacts = good;
  no_contacts.contacts.clear();
  EXPECT_EQ(message_for(no_contacts), "geometric: grasp has no contacts");
  EXPECT_EQ(message_for(good), "");
}

}  // namespace
}  // namespace poinsot
