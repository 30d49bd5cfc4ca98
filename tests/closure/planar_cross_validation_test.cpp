// Cross-validation of the planar deciders (issue 2) on three seeded families of grasps:
// - 100 000 random grasps on the ellipse rx = 2, ry = 1 of SPEC 5 or on random star-shaped
//   (often non-convex) polygons, 2 to 8 contacts, frictionless, one random mu, or mixed per
//   contact: the exact geometric test, the exact hull and ray shooting agree on every closure
//   status (FC, marginal, not in equilibrium), and the LP by Proposition 3.2 and by
//   Proposition 3.3 agree with them on FC yes/no, on every grasp;
// - 20 000 degenerate integer grasps (concurrent and parallel lines of action, coincident
//   contacts, exactly marginal grasps): the geometric test and the hull agree on every status,
//   marginal included, and the LP (Proposition 3.2) on FC yes/no;
// - SPEC 5's ellipse statistics at alpha = 20 deg: the fraction of FC grasps with 3, 4 and 5
//   contacts at random angles is within 0.03 of 22 %, 46 % and 66 %, and the geometric test,
//   the hull and the LP agree on each grasp.

#include "planar_baselines_test_grasps.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <sstream>

namespace poinsot {
namespace {

/// A portable uniform generator: the same doubles from the same seed with any standard library.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : m_engine(seed) {}
  double operator()() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }  // [0, 1)
  double operator()(double low, double high) { return low + (high - low) * (*this)(); }
  int integer(int low, int high) { return low + static_cast<int>(m_engine() % static_cast<std::uint64_t>(high - low + 1)); }

 private:
  std::mt19937_64 m_engine;
};

/// A random star-shaped polygon about the origin: 3 to 10 vertices at sorted random angles
/// and random radii (non-convex for most draws).
Polygon_2 random_polygon(Uniform& uniform) {
  const int count = uniform.integer(3, 10);
  std::vector<double> angles(count);
  for (double& a : angles) a = uniform(0.0, 2 * std::numbers::pi);
  std::sort(angles.begin(), angles.end());
  std::vector<Vector2> vertices;
  for (double a : angles) {
    const double radius = uniform(0.3, 1.5);
    vertices.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return Polygon_2(std::move(vertices));
}

/// Friction of contact i under one of three modes: all frictionless, one shared random mu in
/// (0, 1], or per contact (zero with probability 0.3, else random in (0, 1]).
double friction(Uniform& uniform, int mode, double shared) {
  if (mode == 0) return 0.0;
  if (mode == 1) return shared;
  return uniform() < 0.3 ? 0.0 : 1.0 - uniform();
}

Grasp_2 random_grasp(Uniform& uniform) {
  const int contacts = uniform.integer(2, 8);
  const int mode = uniform.integer(0, 2);
  const double shared = 1.0 - uniform();
  std::vector<Contact_2> list;
  if (uniform() < 0.5) {
    for (int i = 0; i < contacts; ++i)
      list.push_back(test::ellipse_contact(uniform(0.0, 2 * std::numbers::pi), friction(uniform, mode, shared)));
    return make_grasp(std::move(list), nullptr, Vector2::Zero(), 2.0);
  }
  for (;;) {
    try {
      const Polygon_2 polygon = random_polygon(uniform);
      for (int i = 0; i < contacts; ++i) {
        const std::size_t edge = static_cast<std::size_t>(uniform.integer(0, static_cast<int>(polygon.size()) - 1));
        const double t = uniform(0.05, 0.95);
        const Vector2 point = polygon.vertex(edge) + t * (polygon.vertex(edge + 1) - polygon.vertex(edge));
        list.push_back({point, polygon.inward_normal(edge), friction(uniform, mode, shared)});
      }
      return make_grasp(std::move(list), &polygon);
    } catch (const Error&) {
      list.clear();  // a (rare) degenerate polygon draw: draw again
    }
  }
}

std::string describe(const Grasp_2& grasp) {
  std::ostringstream out;
  out << std::hexfloat << "origin " << grasp.origin.x() << ' ' << grasp.origin.y() << " r_max " << grasp.r_max;
  for (const Contact_2& c : grasp.contacts)
    out << " | point " << c.point.x() << ' ' << c.point.y() << " normal " << c.normal.x() << ' ' << c.normal.y()
        << " mu " << c.mu;
  return out.str();
}

TEST(planar_cross_validation, geometric_hull_lp_and_ray_shooting_agree_on_100000_random_grasps) {
  Uniform uniform(20261213);
  Geometric_checker geometric({.compute_quality = false, .keep_polygon = false});
  const Planar_lp_options lp_3_2{.rule = Planar_lp_rule::proposition_3_2, .compute_quality = false};
  const Planar_lp_options lp_3_3{.rule = Planar_lp_rule::proposition_3_3, .compute_quality = false};
  // Ray shooting's boundary band |value - 1| <= 1e-9 is what lets it call exact ends
  // marginal; random grasps never come that close.
  const Hull_options hull_options{.compute_measures = false};
  int failures = 0, fc = 0, marginal = 0, checked = 0;
  constexpr int grasps = 100000;
  for (int trial = 0; trial < grasps && failures < 10; ++trial) {
    const Grasp_2 grasp = random_grasp(uniform);
    const Closure exact = geometric.check(grasp).verdict.closure;
    const Closure hull = check_hull(grasp, hull_options).closure;
    const bool lp = check_lp(grasp, lp_3_2).force_closure();
    fc += exact == Closure::force_closure;
    marginal += exact == Closure::marginal;
    bool agree = hull == exact && lp == (exact == Closure::force_closure);
    ++checked;
    agree = agree && check_lp(grasp, lp_3_3).force_closure() == (exact == Closure::force_closure) &&
            check_ray_shooting(grasp).closure == exact;
    if (!agree) {
      ++failures;
      ADD_FAILURE() << "trial " << trial << ": geometric " << closure_name(exact) << ", hull " << closure_name(hull)
                    << ", lp " << lp << ", rayshoot " << closure_name(check_ray_shooting(grasp).closure) << ", lp 3.3 "
                    << check_lp(grasp, lp_3_3).force_closure() << "\n  " << describe(grasp);
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(checked, grasps);  // every grasp was compared (the loop stops after 10 failures)
  // The sample is not degenerate: both outcomes are common (marginal ones are exceptional).
  EXPECT_GT(fc, grasps / 5);
  EXPECT_LT(fc, grasps * 4 / 5);
  RecordProperty("force_closure", fc);
  RecordProperty("marginal", marginal);
}

TEST(planar_cross_validation, exact_deciders_agree_on_degenerate_integer_grasps) {
  // Small integer points and normals, mu in {0, 1/4, 1/2, 1}, origin on a half-integer grid:
  // concurrent and parallel lines of action, coincident contacts, o on a line of action and
  // exactly marginal grasps are frequent here. The two exact tests must agree on all of them
  // (marginal included) and the LP on FC yes/no.
  Uniform uniform(404);
  Geometric_checker geometric({.compute_quality = false, .keep_polygon = false});
  int failures = 0, marginal = 0, fc = 0;
  constexpr double frictions[] = {0.0, 0.25, 0.5, 1.0};
  for (int trial = 0; trial < 20000 && failures < 10; ++trial) {
    std::vector<Contact_2> contacts;
    const int count = uniform.integer(2, 6);
    const bool shared = uniform() < 0.5;
    const double mu = frictions[uniform.integer(0, 3)];
    while (static_cast<int>(contacts.size()) < count) {
      const Vector2 normal(uniform.integer(-2, 2), uniform.integer(-2, 2));
      if (normal == Vector2::Zero()) continue;
      contacts.push_back({{static_cast<double>(uniform.integer(-3, 3)), static_cast<double>(uniform.integer(-3, 3))},
                          normal, shared ? mu : frictions[uniform.integer(0, 3)]});
    }
    const Vector2 origin(0.5 * uniform.integer(-2, 2), 0.5 * uniform.integer(-2, 2));
    const Grasp_2 grasp = make_grasp(std::move(contacts), nullptr, origin, 4.0);
    const Closure exact = geometric.check(grasp).verdict.closure;
    const Closure hull = check_hull(grasp, {.compute_measures = false}).closure;
    const bool lp = check_lp(grasp, {.compute_quality = false}).force_closure();
    marginal += hull == Closure::marginal;
    fc += hull == Closure::force_closure;
    if (hull != exact || lp != (hull == Closure::force_closure)) {
      ++failures;
      ADD_FAILURE() << "trial " << trial << ": geometric " << closure_name(exact) << ", hull " << closure_name(hull)
                    << ", lp " << lp << "\n  " << describe(grasp);
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(marginal, 500);  // the family really is degenerate
  EXPECT_GT(fc, 500);
}

TEST(planar_cross_validation, ellipse_statistics_at_20_degrees_match_spec_5) {
  // SPEC 5: about 22 % / 46 % / 66 % of 3- / 4- / 5-contact grasps at uniformly random angles
  // are FC with alpha = 20 deg; the three deciders agree on each of them.
  const double mu = std::tan(20.0 * std::numbers::pi / 180.0);
  Geometric_checker geometric({.compute_quality = false, .keep_polygon = false});
  const struct {
    int contacts;
    double expected;
  } cases[] = {{3, 0.22}, {4, 0.46}, {5, 0.66}};
  Uniform uniform(2050);
  for (const auto& c : cases) {
    constexpr int grasps = 10000;
    int fc = 0, disagreements = 0;
    for (int trial = 0; trial < grasps; ++trial) {
      std::vector<double> angles(c.contacts);
      for (double& a : angles) a = uniform(0.0, 2 * std::numbers::pi);
      const Grasp_2 grasp = test::ellipse_grasp(angles, mu);
      const bool exact = geometric.check(grasp).verdict.force_closure();
      fc += exact;
      disagreements += check_hull(grasp, {.compute_measures = false}).force_closure() != exact ||
                         check_lp(grasp, {.compute_quality = false}).force_closure() != exact;
    }
    EXPECT_EQ(disagreements, 0) << c.contacts << " contacts";
    EXPECT_NEAR(static_cast<double>(fc) / grasps, c.expected, 0.03) << c.contacts << " contacts";
    RecordProperty("force_closure_fraction_" + std::to_string(c.contacts), std::to_string(static_cast<double>(fc) / grasps));
  }
}

}  // namespace
}  // namespace poinsot
