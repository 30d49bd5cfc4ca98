// Extreme but valid planar inputs (issue 11, "Crashes and wrong answers"): normals of any
// finite non-zero length (1e-300, 5e-324 — the least subnormal —, 1e300, the largest double)
// and friction up to 1e308 give the verdict of the unit normals for every planar method
// (geometric, hull, ray shooting, the LP by both rules), with finite certificates and
// qualities. The regression that opened it, a SIGFPE of `check2d --method hull`, is the first
// case, inline.

#include "planar_baselines_test_grasps.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/friction_cone.h>

#include <CGAL/Mpzf.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>

namespace poinsot {
namespace {

using test::contact;

/// The grasp with every normal multiplied by `factor` (exact for the grasps below: their
/// normals are axis-aligned, or small integers with power-of-two factors).
Grasp_2 scaled_normals(Grasp_2 grasp, double factor) {
  for (Contact_2& c : grasp.contacts) c.normal *= factor;
  return grasp;
}

Grasp_2 with_mu(Grasp_2 grasp, double mu) {
  for (Contact_2& c : grasp.contacts) c.mu = mu;
  return grasp;
}

/// A planar method: its name and its verdict, with what it reports checked to be finite.
struct Method {
  std::string name;
  std::function<Closure(const Grasp_2&)> run;
};

bool finite(const Vector2& v) { return v.allFinite(); }

std::vector<Method> every_method() {
  std::vector<Method> methods;
  methods.push_back({"geometric", [](const Grasp_2& grasp) {
                       const Geometric_result result = check_geometric(grasp);
                       for (const Force_through_origin& f : result.forces) EXPECT_TRUE(finite(f.force)) << "geometric force";
                       for (const Force_through_origin& f : result.polygon) EXPECT_TRUE(finite(f.force)) << "Q_G polygon";
                       if (result.verdict.force_closure()) {
                         EXPECT_TRUE(result.verdict.quality.q_g && std::isfinite(*result.verdict.quality.q_g)) << "Q_G";
                         EXPECT_GT(*result.verdict.quality.q_g, -1.0);
                       }
                       return result.verdict.closure;
                     }});
  methods.push_back({"geometric (from intervals)", [](const Grasp_2& grasp) {
                       return check_geometric(grasp, {.first_stage = Geometric_arithmetic::intervals}).verdict.closure;
                     }});
  methods.push_back({"geometric (exact)", [](const Grasp_2& grasp) {
                       return check_geometric(grasp, {.first_stage = Geometric_arithmetic::exact}).verdict.closure;
                     }});
  methods.push_back({"hull", [](const Grasp_2& grasp) {
                       const Verdict verdict = check_hull(grasp);
                       EXPECT_TRUE(!verdict.quality.r_ball_l1 || std::isfinite(*verdict.quality.r_ball_l1)) << "r_ball_l1";
                       EXPECT_TRUE(!verdict.quality.volume || std::isfinite(*verdict.quality.volume)) << "volume";
                       return verdict.closure;
                     }});
  methods.push_back({"rayshoot", [](const Grasp_2& grasp) { return check_ray_shooting(grasp).closure; }});
  methods.push_back({"lp 3.2", [](const Grasp_2& grasp) {
                       const Verdict verdict = check_lp(grasp);
                       if (verdict.quality.lp_mean) {
                         EXPECT_FALSE(std::isnan(*verdict.quality.lp_mean)) << "lp_mean";
                       }
                       return verdict.closure;
                     }});
  methods.push_back({"lp 3.3", [](const Grasp_2& grasp) {
                       return check_lp(grasp, {.rule = Planar_lp_rule::proposition_3_3}).closure;
                     }});
  return methods;
}

/// Grasps with exactly scalable normals and their known verdicts (exact methods).
struct Known {
  std::string name;
  Grasp_2 grasp;
  std::optional<Closure> closure;  ///< (none: only the scalings' agreement is checked)
};

std::vector<Known> known_grasps() {
  std::vector<Known> grasps;
  // Issue 11's SIGFPE input with unit normals: two fingers facing each other, mu = 0.3.
  grasps.push_back({"issue 11 pair", make_grasp({contact(0, 1, 1, 0, 0.3), contact(2, 1, -1, 0, 0.3)}),
                    Closure::force_closure});
  grasps.push_back({"frictionless pair", test::antipodal(0.0), Closure::marginal});
  grasps.push_back({"one side", make_grasp({contact(-1, 0, 0, 1, 0.5), contact(1, 0, 0, 1, 0.5)}),
                    Closure::not_in_equilibrium});
  // Trinkle's rectangle (SPEC 5), integer normals: FC inside the interval, marginal at its ends.
  grasps.push_back({"Trinkle (-1, -2)", test::trinkle({-1, -2}), Closure::force_closure});
  grasps.push_back({"Trinkle end (-4, -7)", test::trinkle({-4, -7}), Closure::marginal});
  grasps.push_back({"Trinkle end (0, -1)", test::trinkle({0, -1}), Closure::marginal});
  grasps.push_back({"Trinkle (-1, -1)", test::trinkle({-1, -1}), Closure::not_in_equilibrium});
  return grasps;
}

bool axis_aligned(const Grasp_2& grasp) {
  for (const Contact_2& c : grasp.contacts)
    if (c.normal.x() != 0.0 && c.normal.y() != 0.0) return false;
  return true;
}

/// the factors that scale the grasp's normals exactly: any length for axis-aligned unit
/// normals, powers of two (down to the least subnormal for the integer ones) otherwise
std::vector<double> exact_factors(const Grasp_2& grasp) {
  const double least = std::numeric_limits<double>::denorm_min(), largest = std::numeric_limits<double>::max();
  if (axis_aligned(grasp)) return {1e-300, least, 1e300, largest, 1e-30, 1e30};
  return {least, 0x1p-1000, 0x1p-1060, 0x1p1000, 0x1p1020};
}

TEST(planar_extreme_normals, issue_11_sigfpe_of_the_hull_method) {
  // {"dimension":2,"mu":0.3,"contacts":[{"point":[0,1],"normal":[1e-300,0]},
  //  {"point":[2,1],"normal":[-1e-300,0]}]} with check2d --method hull: a SIGFPE.
  const Grasp_2 grasp = make_grasp({contact(0, 1, 1e-300, 0, 0.3), contact(2, 1, -1e-300, 0, 0.3)});
  for (const Method& method : every_method()) EXPECT_EQ(method.run(grasp), Closure::force_closure) << method.name;
  const Verdict hull = check_hull(grasp);
  ASSERT_TRUE(hull.quality.r_ball_l1);
  const Verdict unit = check_hull(make_grasp({contact(0, 1, 1, 0, 0.3), contact(2, 1, -1, 0, 0.3)}));
  EXPECT_NEAR(*hull.quality.r_ball_l1, *unit.quality.r_ball_l1, 1e-12);
  // The certificate's forces and Q_G: finite, and those of the unit normals.
  const Geometric_result tiny = check_geometric(grasp);
  const Geometric_result one = check_geometric(make_grasp({contact(0, 1, 1, 0, 0.3), contact(2, 1, -1, 0, 0.3)}));
  ASSERT_EQ(tiny.forces.size(), one.forces.size());
  for (std::size_t i = 0; i < tiny.forces.size(); ++i) EXPECT_NEAR((tiny.forces[i].force - one.forces[i].force).norm(), 0.0, 1e-12);
  ASSERT_TRUE(tiny.verdict.quality.q_g && one.verdict.quality.q_g);
  EXPECT_NEAR(*tiny.verdict.quality.q_g, *one.verdict.quality.q_g, 1e-12);
}

TEST(planar_extreme_normals, every_method_gives_the_unit_normals_verdict) {
  for (const Known& known : known_grasps()) {
    for (const Method& method : every_method()) {
      const Closure unit = method.run(known.grasp);
      if (known.closure && (method.name.starts_with("geometric") || method.name == "hull")) {
        EXPECT_EQ(unit, *known.closure) << known.name << ", " << method.name;
      }
      for (double factor : exact_factors(known.grasp))
        EXPECT_EQ(method.run(scaled_normals(known.grasp, factor)), unit)
            << known.name << ", " << method.name << ", normals times " << factor << ", unit verdict " << closure_name(unit);
    }
  }
}

TEST(planar_extreme_normals, ellipse_grasps_with_normals_scaled_by_powers_of_two) {
  // Inexact (unit, rounded) normals scaled exactly: the same verdicts, Q_G within rounding.
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  const double mu = std::tan(20.0 * std::numbers::pi / 180.0);
  const std::vector<Method> methods = every_method();
  for (int g = 0; g < 60; ++g) {
    std::vector<double> angles(2 + g % 6);
    for (double& a : angles) a = angle(random);
    const Grasp_2 grasp = test::ellipse_grasp(angles, mu);
    const Geometric_result unit = check_geometric(grasp);
    for (double factor : {0x1p-1000, 0x1p-500, 0x1p500, 0x1p1000}) {
      const Grasp_2 scaled = scaled_normals(grasp, factor);
      const Geometric_result result = check_geometric(scaled);
      ASSERT_EQ(result.verdict.closure, unit.verdict.closure) << "grasp " << g << " factor " << factor;
      if (unit.verdict.quality.q_g) {
        ASSERT_TRUE(result.verdict.quality.q_g) << "grasp " << g << " factor " << factor;
        EXPECT_NEAR(*result.verdict.quality.q_g, *unit.verdict.quality.q_g, 1e-12);
      }
      for (const Method& method : methods)
        EXPECT_EQ(method.run(scaled), method.run(grasp)) << method.name << ", grasp " << g << " factor " << factor;
    }
  }
}

TEST(planar_extreme_normals, friction_up_to_the_largest_double) {
  const double largest = std::numeric_limits<double>::max();
  for (double mu : {0x1p40 + 1.0, 1e13, 1e100, 1e200, 1e300, 1e308, largest}) {
    // Known answers, whatever the friction: the facing pair is FC, the one-sided pair never
    // in equilibrium (every force has a positive y), Trinkle's fingers with friction FC.
    std::vector<Known> grasps;
    grasps.push_back({"facing pair", make_grasp({contact(0, 1, 1, 0, mu), contact(2, 1, -1, 0, mu)}), Closure::force_closure});
    grasps.push_back({"one side", make_grasp({contact(-1, 0, 0, 1, mu), contact(1, 0, 0, 1, mu)}), Closure::not_in_equilibrium});
    // Friction only widens the cones: Trinkle's FC grasp stays FC.
    grasps.push_back({"Trinkle (-1, -2) with friction", with_mu(test::trinkle({-1, -2}), mu), Closure::force_closure});
    grasps.push_back({"Trinkle (-1, -1) with friction", with_mu(test::trinkle({-1, -1}), mu), std::nullopt});
    for (const Known& known : grasps)
      for (const Method& method : every_method()) {
        const Closure unit = method.run(known.grasp);
        if (known.closure && (method.name.starts_with("geometric") || method.name == "hull")) {
          EXPECT_EQ(unit, *known.closure) << known.name << ", mu " << mu << ", " << method.name;
        }
        for (double factor : exact_factors(known.grasp))
          EXPECT_EQ(method.run(scaled_normals(known.grasp, factor)), unit)
              << known.name << ", mu " << mu << ", " << method.name << ", normals times " << factor;
      }
  }
}

TEST(planar_extreme_normals, cone_edges_are_positive_multiples_of_the_unscaled_edges) {
  // Exactly (Mpzf): each edge v of an extreme contact has z x v = +-mu (z . v) and z . v > 0,
  // i.e. it is z +- mu perp(z) times a positive factor; its doubles are finite, and the unit
  // edges have unit length.
  using NT = CGAL::Mpzf;
  const double least = std::numeric_limits<double>::denorm_min(), largest = std::numeric_limits<double>::max();
  std::vector<Contact_2> contacts;
  for (double length : {least, 1e-300, 1e-30, 1.0, 1e30, 1e300, largest})
    for (double mu : {0.0, 0.3, 0x1p40, 1e13, 1e200, largest})
      for (const Vector2& direction : {Vector2(1, 0), Vector2(0, -1), Vector2(0.6, -0.8), Vector2(-3, 1e-200)}) {
        const Vector2 normal = length >= 1.0 ? Vector2(direction / direction.cwiseAbs().maxCoeff() * length)
                                             : Vector2(direction * length);
        if (!normal.allFinite() || normal == Vector2::Zero()) continue;
        contacts.push_back({Vector2(1, 2), normal, mu});
      }
  for (const Contact_2& c : contacts) {
    const Planar_cone_edges<NT> cone = cone_edges<NT>(c);
    const NT zx(c.normal.x()), zy(c.normal.y()), mu(c.mu);
    const Cone_edges_2 doubles = cone_edges(c), unit = unit_cone_edges(c);
    ASSERT_EQ(cone.count, c.mu == 0.0 ? 1 : 2);
    for (int side = 0; side < cone.count; ++side) {
      const NT &vx = cone.edges[side][0], &vy = cone.edges[side][1];
      const NT along = zx * vx + zy * vy, across = zx * vy - zy * vx;
      EXPECT_TRUE(CGAL::sign(along) == CGAL::POSITIVE);
      EXPECT_TRUE(across == (side == 0 ? NT(mu * along) : NT(-(mu * along))));
      EXPECT_TRUE(doubles.edges[side].allFinite());
      EXPECT_NEAR(unit.edges[side].norm(), 1.0, 4e-16) << c.normal.transpose() << " mu " << c.mu;
      if (c.mu <= 1e13) {  // (beyond, the unit edge's component along z is below its rounding)
        EXPECT_GT(unit.edges[side].dot(c.normal / c.normal.cwiseAbs().maxCoeff()), 0.0);
      }
    }
  }
}

}  // namespace
}  // namespace poinsot
