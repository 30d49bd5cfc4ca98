// Planar grasp and fixture synthesis (SPEC 4, issue 3): the thesis ellipse, a frictionless
// rectangle fixture, the frictionless disc, constraints, top-k, and annealing against random
// search at an equal evaluation budget.

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/ellipse_boundary.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon_boundary.h>
#include <poinsot/synthesis/planar_synthesis.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace poinsot {
namespace {

Planar_synthesis_options quick_options(int contacts, double mu, std::uint64_t seed = 1) {
  Planar_synthesis_options options;
  options.contacts = contacts;
  options.mu = mu;
  options.seed = seed;
  options.schedule.temperature_steps = 30;
  return options;
}

void expect_all_methods_force_closure(const Planar_layout& layout) {
  EXPECT_TRUE(layout.geometric.force_closure());
  EXPECT_TRUE(layout.lp.force_closure()) << layout.lp.note;
  EXPECT_TRUE(layout.hull.force_closure());
  EXPECT_TRUE(layout.ray_shooting.force_closure());
  // And independently of the stored verdicts, on the grasp itself.
  EXPECT_TRUE(check_geometric(layout.grasp).verdict.force_closure());
  EXPECT_TRUE(check_hull(layout.grasp).force_closure());
}

TEST(PlanarSynthesis, ThesisEllipseReachesForceClosureWithThreeFourAndFiveContacts) {
  const Ellipse_boundary ellipse(2.0, 1.0);
  for (int n : {3, 4, 5}) {
    const Planar_synthesis_result result = synthesise_planar(ellipse, quick_options(n, 0.364));
    ASSERT_TRUE(result.feasible) << n << " contacts: " << result.reason;
    const Planar_layout& best = result.layouts.front();
    ASSERT_EQ(best.s.size(), static_cast<std::size_t>(n));
    expect_all_methods_force_closure(best);
    ASSERT_TRUE(best.geometric.quality.q_g.has_value());
    EXPECT_DOUBLE_EQ(best.objective, *best.geometric.quality.q_g);
    EXPECT_GT(best.objective, 0.0);
    EXPECT_GT(result.first_closure_evaluation, 0);
    EXPECT_LE(result.first_closure_evaluation, result.evaluations);
    // The thesis: with 5 contacts the first force-closure grasp comes within 10 iterations.
    if (n == 5) {
      EXPECT_LE(result.first_closure_evaluation, 10);
    }
    // The contacts are on the ellipse with the SPEC 4 normals.
    for (const Contact_2& c : best.grasp.contacts) {
      EXPECT_NEAR(c.point.x() * c.point.x() / 4.0 + c.point.y() * c.point.y(), 1.0, 1e-12);
      EXPECT_DOUBLE_EQ(c.mu, 0.364);
    }
  }
}

TEST(PlanarSynthesis, MoreContactsNeverScoreWorseOnTheEllipse) {
  // Q_G of the best layout grows with the number of contacts (more forces through o).
  const Ellipse_boundary ellipse(2.0, 1.0);
  const double q3 = synthesise_planar(ellipse, quick_options(3, 0.364)).layouts.front().objective;
  const double q5 = synthesise_planar(ellipse, quick_options(5, 0.364)).layouts.front().objective;
  EXPECT_GT(q5, q3);
}

TEST(PlanarSynthesis, SameSeedGivesTheIdenticalResult) {
  const Ellipse_boundary ellipse(2.0, 1.0);
  Planar_synthesis_options options = quick_options(4, 0.364, 17);
  options.top = 3;
  const auto a = synthesise_planar(ellipse, options);
  const auto b = synthesise_planar(ellipse, options);
  ASSERT_EQ(a.layouts.size(), b.layouts.size());
  for (std::size_t k = 0; k < a.layouts.size(); ++k) {
    EXPECT_EQ(a.layouts[k].s, b.layouts[k].s);
    EXPECT_EQ(a.layouts[k].objective, b.layouts[k].objective);
  }
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.first_closure_evaluation, b.first_closure_evaluation);
  EXPECT_EQ(a.initial_temperature, b.initial_temperature);
  options.seed = 18;
  EXPECT_NE(synthesise_planar(ellipse, options).layouts.front().s, a.layouts.front().s);
}

TEST(PlanarSynthesis, FrictionlessRectangleFixtureIsInFormClosureByEveryMethod) {
  const Polygon_boundary rectangle(Polygon_2({{0, 0}, {4, 0}, {4, 2}, {0, 2}}));
  Planar_synthesis_options options = quick_options(4, 0.0, 5);
  options.top = 3;
  const auto result = synthesise_planar(rectangle, options);
  ASSERT_TRUE(result.feasible) << result.reason;
  for (const Planar_layout& layout : result.layouts) {
    expect_all_methods_force_closure(layout);
    for (const Contact_2& c : layout.grasp.contacts) EXPECT_EQ(c.mu, 0.0);
  }
}

TEST(PlanarSynthesis, FrictionlessDiscHasNoLayoutAndSaysWhy) {
  const Ellipse_boundary disc(1.0, 1.0);
  for (int n : {4, 7}) {
    const auto result = synthesise_planar(disc, quick_options(n, 0.0));
    EXPECT_FALSE(result.feasible);
    EXPECT_TRUE(result.proven_impossible);
    EXPECT_TRUE(result.layouts.empty());
    EXPECT_NE(result.reason.find("circle"), std::string::npos) << result.reason;
    EXPECT_NE(result.reason.find("centre"), std::string::npos) << result.reason;
  }
  // With friction the disc can be held.
  EXPECT_TRUE(synthesise_planar(disc, quick_options(3, 0.364)).feasible);
}

TEST(PlanarSynthesis, TooFewContactsHaveNoLayoutAndSayWhy) {
  const Polygon_boundary rectangle(Polygon_2({{0, 0}, {4, 0}, {4, 2}, {0, 2}}));
  const auto three_locators = synthesise_planar(rectangle, quick_options(3, 0.0));
  EXPECT_FALSE(three_locators.feasible);
  EXPECT_TRUE(three_locators.proven_impossible);
  EXPECT_NE(three_locators.reason.find("at least 4 frictionless"), std::string::npos) << three_locators.reason;
  const auto one_finger = synthesise_planar(rectangle, quick_options(1, 0.5));
  EXPECT_FALSE(one_finger.feasible);
  EXPECT_TRUE(one_finger.proven_impossible);
  // Two frictional contacts can close the rectangle (antipodal within the cones).
  EXPECT_TRUE(synthesise_planar(rectangle, quick_options(2, 0.5)).feasible);
}

TEST(PlanarSynthesis, EveryReturnedLayoutHonoursTheConstraints) {
  const Polygon_boundary part(Polygon_2({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}}), {.corner_margin = 0.2});
  Planar_synthesis_options options = quick_options(3, 0.5, 9);
  options.top = 6;
  options.distinct_distance = 0.03;
  options.constraints.shared_intervals = {{0.0, 0.5}, {0.9, 0.2}};  // the second wraps through 0
  options.constraints.min_arc_spacing = 1.0;
  options.constraints.min_euclidean_spacing = 1.5;
  const auto result = synthesise_planar(part, options);
  ASSERT_TRUE(result.feasible) << result.reason;
  EXPECT_GE(result.layouts.size(), 2u);
  for (std::size_t k = 0; k < result.layouts.size(); ++k) {
    const Planar_layout& layout = result.layouts[k];
    EXPECT_TRUE(layout.geometric.force_closure());
    for (std::size_t i = 0; i < layout.s.size(); ++i) {
      const double s = layout.s[i];
      EXPECT_TRUE((s >= 0.0 && s <= 0.5) || s >= 0.9 || s <= 0.2) << s;
      EXPECT_GE(part.distance_to_corner(s), 0.2);
      for (const Vector2& v : part.polygon().vertices()) EXPECT_GE((layout.grasp.contacts[i].point - v).norm(), 0.2 - 1e-12);
      for (std::size_t j = i + 1; j < layout.s.size(); ++j) {
        EXPECT_GE(Planar_boundary::circular_distance(s, layout.s[j]) * part.perimeter(), 1.0);
        EXPECT_GE((layout.grasp.contacts[i].point - layout.grasp.contacts[j].point).norm(), 1.5);
      }
    }
    if (k > 0) {
      EXPECT_LE(layout.objective, result.layouts[k - 1].objective);
    }
    for (std::size_t j = 0; j < k; ++j)
      EXPECT_GE(layout_distance(layout.s, result.layouts[j].s, true), options.distinct_distance);
  }
}

TEST(PlanarSynthesis, PerContactIntervalsAndFrictionAreHonoured) {
  // A fixture with three frictionless locators on fixed stretches and a frictional clamp.
  const Polygon_boundary rectangle(Polygon_2({{0, 0}, {4, 0}, {4, 2}, {0, 2}}));
  Planar_synthesis_options options = quick_options(4, 0.0, 2);
  options.contact_mu = {0.0, 0.0, 0.0, 0.3};
  options.constraints.contact_intervals = {{{0.02, 0.31}}, {{0.02, 0.31}}, {{0.85, 0.98}}, {}};
  options.top = 3;
  const auto result = synthesise_planar(rectangle, options);
  ASSERT_TRUE(result.feasible) << result.reason;
  for (const Planar_layout& layout : result.layouts) {
    EXPECT_TRUE(layout.geometric.force_closure());
    for (int i = 0; i < 2; ++i) EXPECT_TRUE(layout.s[i] >= 0.02 && layout.s[i] <= 0.31) << layout.s[i];
    EXPECT_TRUE(layout.s[2] >= 0.85 && layout.s[2] <= 0.98) << layout.s[2];
    EXPECT_EQ(layout.grasp.contacts[0].mu, 0.0);
    EXPECT_EQ(layout.grasp.contacts[3].mu, 0.3);
  }
}

TEST(PlanarSynthesis, OtherObjectivesAreReportedAsTheirMeasure) {
  const Ellipse_boundary ellipse(2.0, 1.0);
  Planar_synthesis_options options = quick_options(3, 0.364);
  options.schedule.temperature_steps = 8;
  options.objective = Planar_objective::r_ball;
  const auto rball = synthesise_planar(ellipse, options);
  ASSERT_TRUE(rball.feasible);
  EXPECT_NEAR(rball.layouts.front().objective, *rball.layouts.front().hull.quality.r_ball_l1, 1e-12);
  options.objective = Planar_objective::lp;
  const auto lp = synthesise_planar(ellipse, options);
  ASSERT_TRUE(lp.feasible);
  EXPECT_NEAR(lp.layouts.front().objective, *lp.layouts.front().lp.quality.lp_mean, 1e-9);
  EXPECT_EQ(parse_planar_objective("rball"), Planar_objective::r_ball);
  EXPECT_THROW(parse_planar_objective("epsilon"), Error);
}

TEST(PlanarSynthesis, BadOptionsThrow) {
  const Ellipse_boundary ellipse(2.0, 1.0);
  auto with = [&](auto change) {
    Planar_synthesis_options options = quick_options(3, 0.3);
    change(options);
    return options;
  };
  EXPECT_THROW(synthesise_planar(ellipse, with([](auto& o) { o.contacts = 0; })), Error);
  EXPECT_THROW(synthesise_planar(ellipse, with([](auto& o) { o.mu = -0.1; })), Error);
  EXPECT_THROW(synthesise_planar(ellipse, with([](auto& o) { o.contact_mu = {0.1, 0.2}; })), Error);
  EXPECT_THROW(synthesise_planar(ellipse, with([](auto& o) { o.top = 0; })), Error);
  EXPECT_THROW(synthesise_planar(ellipse, with([](auto& o) { o.constraints.shared_intervals = {{0.2, 1.5}}; })), Error);
  EXPECT_THROW(synthesise_planar(ellipse, with([](auto& o) { o.constraints.min_arc_spacing = -1.0; })), Error);
  // Spacing that no layout can satisfy: three contacts 4 apart on a perimeter of 9.7.
  EXPECT_THROW(synthesise_planar(ellipse, with([](auto& o) { o.constraints.min_arc_spacing = 4.0; })), Error);
}

TEST(LayoutDistance, IsCircularAndIgnoresLabelsOfInterchangeableContacts) {
  EXPECT_NEAR(layout_distance({0.98, 0.5}, {0.02, 0.5}, false), 0.04, 1e-15);
  EXPECT_NEAR(layout_distance({0.1, 0.5, 0.8}, {0.8, 0.1, 0.5}, true), 0.0, 1e-15);
  EXPECT_NEAR(layout_distance({0.1, 0.5, 0.8}, {0.8, 0.1, 0.5}, false), 0.4, 1e-15);
  // Sorted order matched under a cyclic shift: {0.99, 0.3} vs {0.01, 0.31}.
  EXPECT_NEAR(layout_distance({0.99, 0.3}, {0.31, 0.01}, true), 0.02, 1e-15);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

TEST(PlanarSynthesis, AnnealingBeatsRandomSearchAtAnEqualBudgetOnNonConvexPolygons) {
  const std::vector<Polygon_2> parts = {
      Polygon_2({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}}),                      // L
      Polygon_2({{0, 0}, {3, 1}, {6, 0}, {5, 2}, {6, 4}, {3, 3}, {0, 4}, {1, 2}}),      // chevron star
      Polygon_2({{0, 0}, {5, 0}, {5, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {0, 1}}),      // T
  };
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const Polygon_boundary part(parts[p]);
    std::vector<double> annealed, random;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      Planar_synthesis_options options = quick_options(3, 0.3, seed);
      options.schedule.temperature_steps = 12;
      options.schedule.moves_per_step = 40;
      options.schedule.calibration_moves = 40;
      options.schedule.stagnation_steps = 0;
      const auto a = synthesise_planar(part, options);
      const auto r = random_search_planar(part, options, a.evaluations);
      EXPECT_EQ(r.evaluations, a.evaluations);
      annealed.push_back(a.feasible ? a.layouts.front().objective : -4.0);
      random.push_back(r.feasible ? r.layouts.front().objective : -4.0);
    }
    EXPECT_GT(median(annealed), median(random)) << "polygon " << p;
  }
}

}  // namespace
}  // namespace poinsot
