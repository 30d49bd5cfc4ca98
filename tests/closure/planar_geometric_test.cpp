// The planar central-axis test (SPEC 2): the six pair configurations, Trinkle's rectangle
// (SPEC 5) with its exact end points, and exactly degenerate inputs that a plain
// floating-point implementation gets wrong.

#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/grasp.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace poinsot {
namespace {

Contact_2 contact(double x, double y, double nx, double ny, double mu = 0.0) { return {{x, y}, {nx, ny}, mu}; }

Grasp_2 grasp_about(std::vector<Contact_2> contacts, Vector2 origin) {
  return make_grasp(std::move(contacts), nullptr, origin, 1.0);
}

// ---- the six configurations (SPEC 2 table), each with both moment signs ------------------

struct Pair_case {
  const char* name;
  Cone_edge_2 first, second;
  Pair_configuration expected;
};

Cone_edge_2 mirrored(const Cone_edge_2& edge) {  // reflection x -> -x flips every moment's sign
  return {{-edge.point.x(), edge.point.y()}, {-edge.direction.x(), edge.direction.y()}};
}

class Pair_configuration_test : public ::testing::TestWithParam<Pair_case> {};

TEST_P(Pair_configuration_test, classifies_in_both_orders_and_both_signs) {
  const Pair_case& c = GetParam();
  const Vector2 o = Vector2::Zero();
  EXPECT_EQ(classify_pair(c.first, c.second, o), c.expected) << c.name;
  EXPECT_EQ(classify_pair(c.second, c.first, o), c.expected) << c.name << " swapped";
  EXPECT_EQ(classify_pair(mirrored(c.first), mirrored(c.second), o), c.expected) << c.name << " mirrored";
  // Translating everything (origin included) by an integer offset changes nothing.
  const Vector2 shift(1024.0, -77.0);
  EXPECT_EQ(classify_pair({c.first.point + shift, c.first.direction}, {c.second.point + shift, c.second.direction}, shift),
            c.expected)
      << c.name << " translated";
}

INSTANTIATE_TEST_SUITE_P(
    six_configurations, Pair_configuration_test,
    ::testing::Values(
        Pair_case{"a", {{1, 0}, {-1, 0}}, {{0, 1}, {0, -1}}, Pair_configuration::a_concurrent_at_origin},
        Pair_case{"b", {{0, 1}, {1, 0}}, {{1, 0}, {0, 1}}, Pair_configuration::b_concurrent_origin_between},
        Pair_case{"b_same_sign_gives_none", {{0, 1}, {1, 0}}, {{1, 0}, {0, -1}},
                  Pair_configuration::no_force_through_origin},
        Pair_case{"c", {{0, 1}, {1, 0}}, {{0, -1}, {1, 0}}, Pair_configuration::c_parallel_same_sense},
        Pair_case{"c_origin_outside_gives_none", {{0, 1}, {1, 0}}, {{0, 2}, {1, 0}},
                  Pair_configuration::no_force_through_origin},
        Pair_case{"d", {{0, 1}, {1, 0}}, {{0, 2}, {-1, 0}}, Pair_configuration::d_parallel_opposite_outside},
        Pair_case{"d_origin_inside_gives_none", {{0, 1}, {1, 0}}, {{0, -1}, {-1, 0}},
                  Pair_configuration::no_force_through_origin},
        Pair_case{"e", {{1, 0}, {1, 0}}, {{2, 0}, {2, 0}}, Pair_configuration::e_collinear_same_sense},
        Pair_case{"f", {{1, 0}, {-1, 0}}, {{-1, 0}, {1, 0}}, Pair_configuration::f_collinear_opposite_sense},
        Pair_case{"balanced", {{0, 1}, {1, 0}}, {{3, 1}, {-1, 0}}, Pair_configuration::collinear_opposite_balanced}),
    [](const auto& info) { return std::string(info.param.name); });

// Each configuration's force through o (thesis magnitudes, unit edges) from a 2-contact grasp.
TEST(planar_geometric, forces_through_origin_have_zero_moment_and_thesis_magnitude) {
  struct Expected {
    std::vector<Contact_2> contacts;
    Pair_configuration configuration;
    Vector2 force;
  };
  const double r = std::sqrt(0.5);
  const std::vector<Expected> cases = {
      {{contact(0, 1, 1, 0), contact(1, 0, 0, 1)}, Pair_configuration::b_concurrent_origin_between, {1, 1}},
      {{contact(0, 1, 1, 0), contact(0, -1, 1, 0)}, Pair_configuration::c_parallel_same_sense, {2, 0}},
      {{contact(0, 1, 1, 0), contact(0, 2, -1, 0)}, Pair_configuration::d_parallel_opposite_outside, {1, 0}},
  };
  for (const Expected& e : cases) {
    const Geometric_result result = check_geometric(grasp_about(e.contacts, Vector2::Zero()));
    bool found = false;
    for (const Force_through_origin& f : result.forces) {
      if (f.configuration != e.configuration) continue;
      found = true;
      EXPECT_NEAR(f.force.x(), e.force.x(), 1e-12);
      EXPECT_NEAR(f.force.y(), e.force.y(), 1e-12);
    }
    EXPECT_TRUE(found) << configuration_name(e.configuration);
  }
  // (b): (v_j.u + v_k.u) u with u along o -> B = (1, 1): magnitude 2 r.
  const Geometric_result b = check_geometric(grasp_about({contact(0, 1, 1, 0), contact(1, 0, 0, 1)}, Vector2::Zero()));
  ASSERT_FALSE(b.forces.empty());
  EXPECT_NEAR(b.forces[0].force.norm(), 2 * r, 1e-12);
}

// Q_G's polygon lists the forces at its vertices with their configurations: here two fingers
// on the x axis pushing +x (an e pair: 2 u), two on the lines y = +-1 pushing -x (a c pair:
// 2 u) and two on the y axis (single edges through o).
TEST(planar_geometric, polygon_vertices_carry_their_configurations) {
  const Geometric_result result = check_geometric(grasp_about(
      {contact(-1, 0, 1, 0), contact(-2, 0, 1, 0), contact(1, 1, -1, 0), contact(1, -1, -1, 0), contact(0, 2, 0, -1),
       contact(0, -2, 0, 1)},
      Vector2::Zero()));
  ASSERT_TRUE(result.verdict.force_closure());
  ASSERT_EQ(result.polygon.size(), 4u);
  const auto vertex = [&](Vector2 at) {
    for (const Force_through_origin& f : result.polygon)
      if ((f.force - at).norm() < 1e-12) return f;
    ADD_FAILURE() << "no vertex at " << at.transpose();
    return Force_through_origin{};
  };
  const Force_through_origin e = vertex({2, 0}), c = vertex({-2, 0}), up = vertex({0, 1}), down = vertex({0, -1});
  EXPECT_EQ(e.configuration, Pair_configuration::e_collinear_same_sense);
  EXPECT_EQ(e.first_edge, 0);
  EXPECT_EQ(e.second_edge, 1);
  EXPECT_EQ(c.configuration, Pair_configuration::c_parallel_same_sense);
  EXPECT_EQ(up.configuration, Pair_configuration::edge_through_origin);
  EXPECT_EQ(down.configuration, Pair_configuration::edge_through_origin);
  // Q_G of the rhombus (2, 0), (0, 1), (-2, 0), (0, -1): area 4, centroid o.
  EXPECT_NEAR(*result.verdict.quality.q_g, 4.0 / (4.0 * std::numbers::pi), 1e-15);
}

// ---- Trinkle's rectangle (SPEC 5) -----------------------------------------------------------

std::vector<Contact_2> trinkle(Vector2 normal4) {
  return {contact(-1, -2, 0, 1), contact(0, -2, 0, 1), contact(-1.5, -1.75, 1, 0), {{0, 0}, normal4, 0.0}};
}

Closure trinkle_verdict(Vector2 normal4) {
  return check_geometric(make_grasp(trinkle(normal4))).verdict.closure;
}

// The exact verdict for the doubles of the normal (-cos a, -sin a): FC iff the direction is
// strictly between (-4, -7) and (0, -1), i.e. 7 cos - 4 sin < 0 and cos > 0 exactly. The sign
// of 4 s - 7 c is computed without rounding: 4 s is exact, 7 c = hi + lo exactly (fma), and
// 4 s - hi is exact near the threshold (Sterbenz).
Closure exact_trinkle_answer(double c, double s) {
  const double hi = 7.0 * c, lo = std::fma(7.0, c, -hi);
  const double difference = 4.0 * s - hi;  // exact when 4s and hi are within a factor 2
  const int sign_lower = difference > lo ? 1 : difference < lo ? -1 : 0;
  const int sign_upper = c > 0 ? 1 : c < 0 ? -1 : 0;
  if (sign_lower > 0 && sign_upper > 0) return Closure::force_closure;
  if (sign_lower == 0 || sign_upper == 0) return Closure::marginal;
  return Closure::not_in_equilibrium;  // outside the range, by the hand derivation of SPEC 5
}

TEST(planar_geometric, trinkle_sweep) {
  const double lower = std::atan(7.0 / 4.0), upper = std::numbers::pi / 2;
  for (int i = 1; i < 400; ++i) {
    const double a = std::numbers::pi * i / 400.0;
    if (std::abs(a - lower) < 1e-6 || std::abs(a - upper) < 1e-6) continue;
    const bool expected = lower < a && a < upper;
    EXPECT_EQ(trinkle_verdict({-std::cos(a), -std::sin(a)}) == Closure::force_closure, expected) << "a = " << a;
  }
}

TEST(planar_geometric, trinkle_just_inside_and_outside_both_ends) {
  const double lower = std::atan(7.0 / 4.0), upper = std::numbers::pi / 2;
  for (double epsilon : {1e-6, 1e-9, 1e-12}) {
    EXPECT_EQ(trinkle_verdict({-std::cos(lower + epsilon), -std::sin(lower + epsilon)}), Closure::force_closure);
    EXPECT_EQ(trinkle_verdict({-std::cos(upper - epsilon), -std::sin(upper - epsilon)}), Closure::force_closure);
    EXPECT_NE(trinkle_verdict({-std::cos(lower - epsilon), -std::sin(lower - epsilon)}), Closure::force_closure);
    EXPECT_NE(trinkle_verdict({-std::cos(upper + epsilon), -std::sin(upper + epsilon)}), Closure::force_closure);
  }
}

TEST(planar_geometric, trinkle_exact_ends_are_marginal) {
  for (const Vector2& normal : {Vector2(-4, -7), Vector2(0, -1), Vector2(-8, -14), Vector2(0, -3)}) {
    const Geometric_result result = check_geometric(make_grasp(trinkle(normal)));
    EXPECT_EQ(result.verdict.closure, Closure::marginal) << normal.transpose();
    EXPECT_TRUE(result.verdict.exact);
    ASSERT_TRUE(std::get<Planar_force_certificate>(result.verdict.certificate).unresisted_wrench.has_value());
  }
}

TEST(planar_geometric, trinkle_rounded_ends_get_the_exact_verdict_of_the_doubles) {
  // Through cos/sin of a rounded angle the end is no longer exactly marginal: whatever the
  // doubles are, the verdict must be the exact one for them.
  const double lower = std::atan(7.0 / 4.0);
  std::vector<double> angles = {lower, std::atan2(7.0, 4.0), std::numbers::pi / 2};
  for (int k = -20; k <= 20; ++k) angles.push_back(std::nextafter(lower, 0.0) + k * 1e-16);
  for (double a : angles) {
    const double c = std::cos(a), s = std::sin(a);
    EXPECT_EQ(trinkle_verdict({-c, -s}), exact_trinkle_answer(c, s)) << "a = " << a;
  }
  // Exactly representable directions straddling (-4, -7) by one unit in the last place.
  const double y = -7.0;
  for (double x : {std::nextafter(-4.0, 0.0), -4.0, std::nextafter(-4.0, -5.0)}) {
    // (x, -7) with x > -4 is steeper than (-4, -7): a > atan(7/4), inside the range.
    const Closure expected = x == -4.0 ? Closure::marginal
                             : x > -4.0 ? Closure::force_closure
                                        : Closure::not_in_equilibrium;
    EXPECT_EQ(trinkle_verdict({x, y}), expected) << "x = " << x;
  }
}

// ---- exactly degenerate inputs --------------------------------------------------------------

// A plain double implementation of the same test (signs by `> 0` on rounded values): what
// the exact test is compared against to show the degenerate cases are discriminating.
Closure naive_double_verdict(const Grasp_2& grasp) {
  struct Edge {
    Vector2 r, v;
    double t;
  };
  std::vector<Edge> edges;
  for (const Contact_2& c : grasp.contacts) {
    std::vector<Vector2> vs = {c.normal + c.mu * perp(c.normal)};
    if (c.mu != 0) vs.push_back(c.normal - c.mu * perp(c.normal));
    for (const Vector2& v : vs) edges.push_back({c.point - grasp.origin, v, cross(c.point - grasp.origin, v)});
  }
  bool pos = false, neg = false;
  std::vector<Vector2> forces;
  for (const Edge& e : edges) {
    pos |= e.t > 0;
    neg |= e.t < 0;
    if (e.t == 0) forces.push_back(e.v);
  }
  for (std::size_t j = 0; j < edges.size(); ++j)
    for (std::size_t k = j + 1; k < edges.size(); ++k)
      if (edges[j].t * edges[k].t < 0) forces.push_back(std::abs(edges[k].t) * edges[j].v + std::abs(edges[j].t) * edges[k].v);
  // Positive span by orientation tests in doubles (the same O(n) scheme as the exact test).
  std::vector<Vector2> nonzero;
  for (const Vector2& f : forces)
    if (f.x() != 0 || f.y() != 0) nonzero.push_back(f);
  if (nonzero.empty()) return Closure::not_in_equilibrium;
  int left = -1, right = -1;
  bool opposite = false;
  for (std::size_t i = 1; i < nonzero.size(); ++i) {
    const double side = cross(nonzero[0], nonzero[i]);
    if (side > 0 && (left < 0 || cross(nonzero[left], nonzero[i]) > 0)) left = static_cast<int>(i);
    if (side < 0 && (right < 0 || cross(nonzero[right], nonzero[i]) < 0)) right = static_cast<int>(i);
    if (side == 0 && nonzero[0].dot(nonzero[i]) < 0) opposite = true;
  }
  int span;  // 1 spans, 0 boundary, -1 open half-plane
  if (opposite) span = (left >= 0 && right >= 0) ? 1 : 0;
  else if (left >= 0 && right >= 0) {
    const double gap = cross(nonzero[left], nonzero[right]);
    span = gap > 0 ? 1 : gap == 0 ? 0 : -1;
  } else span = -1;
  if (pos && neg && span == 1) return Closure::force_closure;
  return span >= 0 ? Closure::marginal : Closure::not_in_equilibrium;
}

TEST(planar_geometric_degenerate, concurrent_lines_of_action_with_large_integer_coordinates) {
  // Three frictionless lines of action through B (large integers): the forces can balance at
  // B but no torque about B is resisted: marginal, whatever the reference point o.
  const Vector2 b(1 << 30, (1 << 30) + 3);
  const std::vector<Vector2> directions = {{33554467, 0}, {-33554393, 33554401}, {-33554399, -33554383}};
  std::vector<Contact_2> contacts;
  for (const Vector2& d : directions) contacts.push_back({b - 3 * d, d, 0.0});
  int naive_wrong = 0;
  for (const Vector2& o : {Vector2(0, 0), Vector2(7, -3), Vector2(-123457, 98765), Vector2(1, 1)}) {
    const Grasp_2 grasp = grasp_about(contacts, o);
    const Geometric_result result = check_geometric(grasp);
    EXPECT_EQ(result.verdict.closure, Closure::marginal) << o.transpose();
    naive_wrong += naive_double_verdict(grasp) != Closure::marginal;
  }
  EXPECT_GT(naive_wrong, 0) << "the case should defeat a plain double implementation";
}

TEST(planar_geometric_degenerate, origin_on_a_line_of_action_with_inexact_friction) {
  // z = (2, 2), mu = 0.1 (the double), c = (1, 1), o = (0.1, -0.1): c - o is exactly
  // (1 - mu, 1 + mu), parallel to the cone edge z + mu perp(z) = 2 (1 - mu, 1 + mu): that edge's
  // line passes exactly through o.
  const Contact_2 finger{{1, 1}, {2, 2}, 0.1};
  const Vector2 o(0.1, -0.1);
  const Geometric_result result = check_geometric(grasp_about({finger}, o));
  bool through_origin = false;
  for (const Force_through_origin& f : result.forces)
    through_origin |= f.configuration == Pair_configuration::edge_through_origin && f.first_edge == 0;
  EXPECT_TRUE(through_origin);
  // Moving o by one unit in the last place takes it off the line: no longer through o.
  const Geometric_result off = check_geometric(grasp_about({finger}, {std::nextafter(0.1, 1.0), -0.1}));
  for (const Force_through_origin& f : off.forces) EXPECT_NE(f.configuration, Pair_configuration::edge_through_origin);
}

TEST(planar_geometric_degenerate, parallel_and_collinear_edges) {
  // Two opposed frictionless fingers on one line: equilibrium, never FC (SPEC 1).
  EXPECT_EQ(check_geometric(make_grasp({contact(-1, 0, 1, 0), contact(1, 0, -1, 0)})).verdict.closure, Closure::marginal);
  // The same line not through o (o chosen off it): still marginal (a balanced pair).
  EXPECT_EQ(check_geometric(grasp_about({contact(-1, 0, 1, 0), contact(1, 0, -1, 0)}, {0.25, 3})).verdict.closure,
            Closure::marginal);
  // Parallel but offset opposed fingers: a couple; not even in equilibrium.
  EXPECT_EQ(check_geometric(make_grasp({contact(-1, 0, 1, 0), contact(1, 1, -1, 0)})).verdict.closure,
            Closure::not_in_equilibrium);
  // Two opposed fingers with friction on one line: FC (antipodal inside both cones).
  EXPECT_EQ(check_geometric(make_grasp({contact(-1, 0, 1, 0, 0.2), contact(1, 0, -1, 0, 0.2)})).verdict.closure,
            Closure::force_closure);
  // With friction but the joining line exactly on a cone edge (mu = 1, 45 degrees): marginal.
  EXPECT_EQ(check_geometric(make_grasp({contact(-1, 0, 1, 0, 1.0), contact(1, 2, -1, 0, 1.0)})).verdict.closure,
            Closure::marginal);
  // ... and just inside the cone: FC.
  EXPECT_EQ(check_geometric(make_grasp({contact(-1, 0, 1, 0, 1.0), contact(1, 1.999, -1, 0, 1.0)})).verdict.closure,
            Closure::force_closure);
}

TEST(planar_geometric_degenerate, coincident_contacts) {
  // Four frictionless contacts at one point (any normals): every line passes through it, no
  // torque about it is resisted: marginal if the normals positively span, else not.
  const std::vector<Contact_2> spanning = {contact(3, 4, 1, 0), contact(3, 4, 0, 1), contact(3, 4, -1, -1)};
  EXPECT_EQ(check_geometric(make_grasp(spanning)).verdict.closure, Closure::marginal);
  EXPECT_EQ(check_geometric(grasp_about(spanning, {0, 0})).verdict.closure, Closure::marginal);
  const std::vector<Contact_2> half_plane = {contact(3, 4, 1, 0), contact(3, 4, 0, 1), contact(3, 4, 1, 1)};
  EXPECT_EQ(check_geometric(grasp_about(half_plane, {0, 0})).verdict.closure, Closure::not_in_equilibrium);
}

// ---- invariants and certificates ---------------------------------------------------------------

std::vector<Contact_2> random_ellipse_grasp(std::mt19937_64& rng, int n, double mu) {
  std::uniform_real_distribution<double> angle(0, 2 * std::numbers::pi);
  std::vector<Contact_2> contacts;
  for (int i = 0; i < n; ++i) {
    const double th = angle(rng);
    contacts.push_back({{2 * std::cos(th), std::sin(th)}, {-std::cos(th), -2 * std::sin(th)}, mu});
  }
  return contacts;
}

TEST(planar_geometric, verdict_does_not_depend_on_the_reference_point) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-3, 3);
  for (int trial = 0; trial < 2000; ++trial) {
    const auto contacts = random_ellipse_grasp(rng, 2 + trial % 5, trial % 3 == 0 ? 0.0 : 0.364);
    const Closure at_centroid = check_geometric(make_grasp(contacts)).verdict.closure;
    const Closure elsewhere =
        check_geometric(grasp_about(contacts, {coordinate(rng), coordinate(rng)})).verdict.closure;
    EXPECT_EQ(at_centroid, elsewhere) << "trial " << trial;
  }
}

TEST(planar_geometric, q_g_is_bounded_and_invariant_under_rigid_motions_and_scale) {
  std::mt19937_64 rng(11);
  int fc = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const auto contacts = random_ellipse_grasp(rng, 4, 0.364);
    const Geometric_result base = check_geometric(make_grasp(contacts));
    if (!base.verdict.force_closure()) {
      EXPECT_FALSE(base.verdict.quality.q_g.has_value());
      continue;
    }
    ++fc;
    const double q = *base.verdict.quality.q_g;
    EXPECT_LE(q, 1.0 + 1e-12);
    // Rotate by 0.7 rad, scale by 1000, translate: the same grasp seen differently.
    const double c = std::cos(0.7), s = std::sin(0.7);
    std::vector<Contact_2> moved;
    for (const Contact_2& k : contacts) {
      const Vector2 p(c * k.point.x() - s * k.point.y(), s * k.point.x() + c * k.point.y());
      const Vector2 n(c * k.normal.x() - s * k.normal.y(), s * k.normal.x() + c * k.normal.y());
      moved.push_back({1000 * p + Vector2(5, -9), n, k.mu});
    }
    const Geometric_result other = check_geometric(make_grasp(moved));
    ASSERT_TRUE(other.verdict.force_closure());
    EXPECT_NEAR(*other.verdict.quality.q_g, q, 1e-9);
  }
  EXPECT_GT(fc, 100);
}

TEST(planar_geometric, certificates_are_actionable) {
  // Two opposed frictionless fingers on the x axis, o off their line: the balanced pair gives
  // no force through o, so a push through o (perpendicular to nothing in particular) is
  // unresisted; the certificate must be a pure force at o.
  const Geometric_result pinch =
      check_geometric(grasp_about({contact(-1, 0, 1, 0), contact(1, 0, -1, 0)}, {0, 0.5}));
  EXPECT_EQ(pinch.verdict.closure, Closure::marginal);
  const std::optional<Vector3>& pinch_push = std::get<Planar_force_certificate>(pinch.verdict.certificate).unresisted_wrench;
  ASSERT_TRUE(pinch_push);
  EXPECT_NEAR(pinch_push->head<2>().norm(), 1.0, 1e-12);
  EXPECT_EQ((*pinch_push)[2], 0.0);
  // A frictionless tripod with one missing direction: all its forces through o lean one way;
  // the unresisted push must point away from every one of them.
  const Geometric_result tripod =
      check_geometric(grasp_about({contact(0, -1, 0, 1), contact(-1, 0, 1, 0.2), contact(1, 0, -1, 0.2)}, {0, 0}));
  ASSERT_FALSE(tripod.verdict.force_closure());
  const std::optional<Vector3>& tripod_push = std::get<Planar_force_certificate>(tripod.verdict.certificate).unresisted_wrench;
  ASSERT_TRUE(tripod_push);
  const Vector2 push = tripod_push->head<2>();
  for (const Force_through_origin& f : tripod.forces) EXPECT_GE(push.dot(f.force), -1e-12);
  // Three fingers whose moments about o are all positive: a positive torque is not resisted.
  const Geometric_result spin =
      check_geometric(grasp_about({contact(1, 0, 0, 1), contact(-1, 0, 0, -1), contact(0, 1, -1, 0)}, {0, 0}));
  EXPECT_FALSE(spin.moments_of_both_signs);
  const std::optional<Vector3>& torque = std::get<Planar_force_certificate>(spin.verdict.certificate).unresisted_wrench;
  ASSERT_TRUE(torque);
  EXPECT_EQ(*torque, Vector3(0, 0, 1));
  // FC: the spanning forces have zero moment about o and positively span the plane.
  const Geometric_result fc = check_geometric(make_grasp(trinkle({-1, -3})));
  ASSERT_TRUE(fc.verdict.force_closure());
  EXPECT_GE(std::get<Planar_force_certificate>(fc.verdict.certificate).forces.size(), 3u);
}

TEST(planar_geometric, reusable_checker_matches_one_shot) {
  std::mt19937_64 rng(3);
  Geometric_checker checker;
  for (int trial = 0; trial < 500; ++trial) {
    const Grasp_2 grasp = make_grasp(random_ellipse_grasp(rng, 3 + trial % 4, (trial % 2) * 0.5));
    const Geometric_result& reused = checker.check(grasp);
    const Geometric_result fresh = check_geometric(grasp);
    EXPECT_EQ(reused.verdict.closure, fresh.verdict.closure);
    EXPECT_EQ(reused.forces.size(), fresh.forces.size());
  }
}

}  // namespace
}  // namespace poinsot
