// Fixture analysis (closure/fixture.h, SPEC 11): known layouts with hand-derived answers (a
// 3-2-1 block, the same block with its secondary locators on one vertical line, a 2D plate
// with three locators and a clamp under a cutting force, gravity on a tilted plate), exact
// degenerate layouts, the clamp LP against its Farkas alternative and against the exact
// form-closure test, and bad input.

#include <poinsot/closure/fixture.h>
#include <poinsot/geometry/error.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace poinsot {
namespace {

using ::testing::HasSubstr;

Fixture_contact<3> contact3(Vector3 point, Vector3 normal, Fixture_role role = Fixture_role::locator) {
  return {point, normal, role};
}

/// The 3-2-1 block 100 x 60 x 40 of data/fixtures/block-3-2-1.json, origin at its centre.
Fixture_layout<3> block() {
  Fixture_layout<3> layout;
  layout.origin = Vector3(50, 30, 20);
  layout.contacts = {contact3({15, 10, 0}, {0, 0, 1}), contact3({85, 10, 0}, {0, 0, 1}), contact3({50, 50, 0}, {0, 0, 1}),
                     contact3({20, 0, 20}, {0, 1, 0}), contact3({80, 0, 20}, {0, 1, 0}), contact3({0, 30, 20}, {1, 0, 0})};
  return layout;
}

TEST(FixtureLocating, ThreeTwoOneBlockIsLocatedAndItsDatumsNamed) {
  // Three clamps, each pushing into one datum on the line of action through its locators'
  // centroid (the primary's at (50, 70/3), rounded), so every locator carries load.
  Fixture_layout<3> layout = block();
  layout.contacts.push_back(contact3({50, 70.0 / 3.0, 40}, {0, 0, -1}, Fixture_role::clamp));
  layout.contacts.push_back(contact3({50, 60, 20}, {0, -1, 0}, Fixture_role::clamp));
  layout.contacts.push_back(contact3({100, 30, 20}, {-1, 0, 0}, Fixture_role::clamp));
  const Locating_analysis analysis = analyse_locating(layout);
  EXPECT_EQ(analysis.rank, 6);
  EXPECT_TRUE(analysis.deterministic);
  EXPECT_TRUE(analysis.free_motions.empty());
  EXPECT_EQ(analysis.locator_count, 6u);
  EXPECT_EQ(analysis.clamp_count, 3u);
  EXPECT_TRUE(analysis.form_closure);
  // One clamp at the far corner pushing along (-1, -1, -1) into all three datums does not
  // suffice: balancing its moment needs a negative reaction at locator 0 (by hand: the
  // primary weights solve to -0.30, 0.55, 0.75).
  Fixture_layout<3> corner = block();
  corner.contacts.push_back(contact3({100, 60, 40}, {-1, -1, -1}, Fixture_role::clamp));
  EXPECT_FALSE(analyse_locating(corner).form_closure);
  ASSERT_EQ(analysis.datums.size(), 3u);
  EXPECT_EQ(analysis.datums[0].name, "primary");
  EXPECT_EQ(analysis.datums[0].locators, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(analysis.datums[1].locators, (std::vector<std::size_t>{3, 4}));
  EXPECT_EQ(analysis.datums[2].locators, (std::vector<std::size_t>{5}));
  EXPECT_EQ(analysis.datums[2].normal, Eigen::Vector3d(1, 0, 0));
  // Locators alone: the block can be lifted off (e.g. straight up).
  ASSERT_TRUE(analysis.unloading_motion.has_value());
  const Eigen::MatrixXd g = locating_matrix(block(), Fixture_role::locator, true);
  const Eigen::VectorXd opening = g * analysis.unloading_motion->twist;
  EXPECT_GE(opening.minCoeff(), -1e-12);
  EXPECT_GT(opening.sum(), 0.0);
}

TEST(FixtureLocating, WithoutTheClampTheBlockIsNotInFormClosure) {
  const Locating_analysis analysis = analyse_locating(block());
  EXPECT_TRUE(analysis.deterministic);
  EXPECT_FALSE(analysis.form_closure);
}

TEST(FixtureAccuracy, ThreeTwoOneBlockPoseErrorsEqualTheHandDerivation) {
  // Raising primary locator 2 at (50, 50, 0) by delta tilts the plane through the three primary
  // locators to z = delta (y - 10) / 40: at the origin (50, 30, 20) dz = delta / 2, and the
  // tilt is a rotation about x of delta / 40; nothing else moves. Moving the tertiary locator
  // by delta slides the block along x by delta.
  const Locating_accuracy accuracy = locating_accuracy(block(), 0.01);
  ASSERT_TRUE(accuracy.exact);
  Eigen::VectorXd expected_2(6), expected_5(6);
  expected_2 << 0, 0, 0.5, 0.025, 0, 0;
  expected_5 << 1, 0, 0, 0, 0, 0;
  for (int i = 0; i < 6; ++i) {  // exact rationals, rounded once
    EXPECT_DOUBLE_EQ(accuracy.sensitivity(i, 2), expected_2[i]) << i;
    EXPECT_DOUBLE_EQ(accuracy.sensitivity(i, 5), expected_5[i]) << i;
  }
  // A 0.01 mm error of locator 2 alone: dz = 0.005 mm at the origin, 0.25 mrad about x.
  EXPECT_DOUBLE_EQ(0.01 * accuracy.sensitivity(2, 2), 0.005);
  EXPECT_DOUBLE_EQ(0.01 * accuracy.sensitivity(3, 2), 0.00025);
  // Worst case over the box: each translation component of the origin within 0.01 (the
  // primary locators' weights 1/4, 1/4, 1/2 sum to 1), all three at once: 0.01 sqrt(3).
  EXPECT_DOUBLE_EQ(accuracy.worst_components[0], 0.01);
  EXPECT_DOUBLE_EQ(accuracy.worst_components[2], 0.01);
  EXPECT_DOUBLE_EQ(accuracy.worst_translation, 0.01 * std::sqrt(3.0));
  // D-optimality and the condition number are those of G with unit normals.
  const Eigen::MatrixXd g = locating_matrix(block(), Fixture_role::locator, true);
  EXPECT_NEAR(accuracy.d_optimality, (g.transpose() * g).determinant(), 1e-6 * accuracy.d_optimality);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(g);
  EXPECT_NEAR(accuracy.condition_number, svd.singularValues()[0] / svd.singularValues()[5], 1e-9);
  double share_sum = 0.0;
  for (const double share : accuracy.locator_shares) share_sum += share;
  EXPECT_NEAR(share_sum, 1.0, 1e-12);
}

TEST(FixtureAccuracy, DatumPointErrorIsTheWorstVertexOfTheToleranceBox) {
  const Eigen::Vector3d corner(100, 60, 40);
  const Locating_accuracy accuracy = locating_accuracy(block(), 0.01, {corner});
  ASSERT_EQ(accuracy.datum_points.size(), 1u);
  // Brute force over the 64 vertices with the floating-point sensitivity.
  const Eigen::MatrixXd& s = accuracy.sensitivity;
  const Eigen::Vector3d r = corner - Eigen::Vector3d(50, 30, 20);
  double worst = 0.0;
  for (int mask = 0; mask < 64; ++mask) {
    Eigen::VectorXd dd(6);
    for (int i = 0; i < 6; ++i) dd[i] = (mask >> i & 1) ? 0.01 : -0.01;
    const Eigen::VectorXd dq = s * dd;
    worst = std::max(worst, (dq.head<3>() + Eigen::Vector3d(dq.tail<3>()).cross(r)).norm());
  }
  EXPECT_NEAR(accuracy.datum_points[0].worst, worst, 1e-12);
  EXPECT_GT(accuracy.datum_points[0].worst, accuracy.worst_translation);
}

TEST(FixtureLocating, SecondaryLocatorsOnOneVerticalLineLeaveOneRotationFree) {
  // Both secondary locators at x = 50: nothing resists the rotation about the vertical axis
  // through (50, 30), where the tertiary locator's line (y = 30) meets theirs (x = 50).
  Fixture_layout<3> layout = block();
  layout.contacts[3].point = Vector3(50, 0, 10);
  layout.contacts[4].point = Vector3(50, 0, 30);
  const Locating_analysis analysis = analyse_locating(layout);
  EXPECT_EQ(analysis.rank, 5);
  EXPECT_FALSE(analysis.deterministic);
  EXPECT_TRUE(analysis.datums.empty());
  ASSERT_EQ(analysis.free_motions.size(), 1u);
  const Part_motion& motion = analysis.free_motions[0];
  EXPECT_EQ(motion.kind, Part_motion::Kind::rotation);
  EXPECT_EQ(motion.direction.cwiseAbs(), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(motion.point, Eigen::Vector3d(50, 30, 20));
  EXPECT_THROW((void)locating_accuracy(layout, 0.01), Error);
}

TEST(FixtureLocating, TranslationsComeFirstAmongTheFreeMotions) {
  // Only the primary datum: free are x and y translations and the rotation about z.
  Fixture_layout<3> layout = block();
  layout.contacts.resize(3);
  const Locating_analysis analysis = analyse_locating(layout);
  EXPECT_EQ(analysis.rank, 3);
  ASSERT_EQ(analysis.free_motions.size(), 3u);
  EXPECT_EQ(analysis.free_motions[0].kind, Part_motion::Kind::translation);
  EXPECT_EQ(analysis.free_motions[1].kind, Part_motion::Kind::translation);
  EXPECT_EQ(analysis.free_motions[2].kind, Part_motion::Kind::rotation);
  EXPECT_EQ(analysis.free_motions[2].direction.cwiseAbs(), Eigen::Vector3d(0, 0, 1));
  const Eigen::MatrixXd g = locating_matrix(layout, Fixture_role::locator, false);
  for (const Part_motion& motion : analysis.free_motions) EXPECT_LT((g * motion.twist).norm(), 1e-12);
}

TEST(FixtureLocating, ScrewMotionsAreRecognisedExactly) {
  const Part_motion screw = part_motion<3>((Eigen::VectorXd(6) << 0, 0, 2, 0, 0, 1).finished(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(screw.kind, Part_motion::Kind::screw);
  EXPECT_EQ(screw.pitch, 2.0);
  EXPECT_EQ(screw.point, Eigen::Vector3d(1, 2, 3));
  // v = w x (o - p) for p = (0, 0, 0), o = (1, 2, 3), w = z: v = (-2, 1, 0).
  const Part_motion rotation = part_motion<3>((Eigen::VectorXd(6) << -2, 1, 0, 0, 0, 1).finished(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(rotation.kind, Part_motion::Kind::rotation);
  EXPECT_EQ(rotation.point, Eigen::Vector3d(0, 0, 3));
}

/// Three locators whose normal lines meet exactly at (0.5, 0.25): a rotation about that point
/// is free; moving one contact by one ulp along its line's normal makes the layout locate.
TEST(FixtureLocating, ConcurrentNormalsAreRankDeficientExactly) {
  Fixture_layout<2> layout;
  layout.contacts = {{{-1.5, 0.25}, {1, 0}, Fixture_role::locator},
                     {{0.5, -3.0}, {0, 1}, Fixture_role::locator},
                     {{-0.5, -0.75}, {1, 1}, Fixture_role::locator}};
  layout.origin = Vector2(0.1, 0.7);
  const Locating_analysis analysis = analyse_locating(layout);
  EXPECT_EQ(analysis.rank, 2);
  ASSERT_EQ(analysis.free_motions.size(), 1u);
  EXPECT_EQ(analysis.free_motions[0].kind, Part_motion::Kind::rotation);
  EXPECT_EQ(analysis.free_motions[0].point.head<2>(), Eigen::Vector2d(0.5, 0.25));
  layout.contacts[2].point.x() = std::nextafter(-0.5, 0.0);
  const Locating_analysis nudged = analyse_locating(layout);
  EXPECT_EQ(nudged.rank, 3);
  EXPECT_TRUE(nudged.deterministic);
  EXPECT_TRUE(nudged.free_motions.empty());
}

/// The plate 100 x 50 with its top right corner chamfered from (100, 40) to (90, 50): two
/// locators under it, one on its left side, a clamp on the chamfer pushing along (-1, -1).
Fixture_layout<2> plate() {
  Fixture_layout<2> layout;
  layout.origin = Vector2(0, 0);
  layout.contacts = {{{20, 0}, {0, 1}, Fixture_role::locator},
                     {{80, 0}, {0, 1}, Fixture_role::locator},
                     {{0, 25}, {1, 0}, Fixture_role::locator},
                     {{95, 45}, {-1, -1}, Fixture_role::clamp}};
  return layout;
}

TEST(FixtureClamps, PlateClampForceEqualsTheHandStatics) {
  // A cutting force of 100 along +x at (50, 50). With s = c / sqrt(2) the clamp's components:
  // x: l2 = s - 100 >= 0; y: l0 + l1 = s; moments about (0, 0): 20 l0 + 80 l1 = 75 s + 2500,
  // which needs 75 s + 2500 <= 80 s: s >= 500 (the part tips about L1, l0 = 0). So the
  // smallest clamp force is 500 sqrt(2), with reactions (0, 500, 400).
  Fixture_load<2> cut;
  cut.name = "cut";
  cut.force = Vector2(100, 0);
  cut.point = Vector2(50, 50);
  const Clamp_plan plan = plan_clamps(plate(), {cut});
  ASSERT_TRUE(plan.feasible) << plan.reason;
  ASSERT_EQ(plan.forces.size(), 1u);
  EXPECT_NEAR(plan.forces[0], 500 * std::sqrt(2.0), 1e-9);
  ASSERT_EQ(plan.reactions.size(), 1u);
  EXPECT_NEAR(plan.reactions[0][0], 0.0, 1e-9);
  EXPECT_NEAR(plan.reactions[0][1], 500.0, 1e-9);
  EXPECT_NEAR(plan.reactions[0][2], 400.0, 1e-9);
  EXPECT_TRUE(analyse_locating(plate()).form_closure);
  // A clamp limit below the need: infeasible, and the reason says the limits.
  Clamp_limits limits;
  limits.clamp_force = 700.0;
  const Clamp_plan limited = plan_clamps(plate(), {cut}, limits);
  EXPECT_FALSE(limited.feasible);
  EXPECT_FALSE(limited.unresisted_load.has_value());
  EXPECT_THAT(limited.reason, HasSubstr("limits"));
}

TEST(FixtureClamps, GravityOnATiltedPlateLoadsTheDownhillLocators) {
  // The rectangle 100 x 50 turned 30 degrees counterclockwise: in its own frame gravity is
  // m g (-sin 30, -cos 30), so the left locator carries m g sin 30 and the two bottom ones
  // m g cos 30 / 2 each (moments about the corner: 20 l0 + 80 l1 = 50 m g cos 30).
  const double angle = std::numbers::pi / 6, mass = 1.0, g = 9.81;
  const Eigen::Rotation2Dd turn(angle);
  Fixture_layout<2> layout;
  layout.contacts = {{turn * Vector2(20, 0), turn * Vector2(0, 1), Fixture_role::locator},
                     {turn * Vector2(80, 0), turn * Vector2(0, 1), Fixture_role::locator},
                     {turn * Vector2(0, 25), turn * Vector2(1, 0), Fixture_role::locator}};
  layout.origin = turn * Vector2(50, 25);
  const Fixture_load<2> weight = gravity_load<2>(mass, layout.origin, Vector2(0, -g));
  const Clamp_plan plan = plan_clamps(layout, {weight});
  ASSERT_TRUE(plan.feasible) << plan.reason;
  EXPECT_TRUE(plan.forces.empty());
  EXPECT_NEAR(plan.reactions[0][0], mass * g * std::cos(angle) / 2, 1e-9);
  EXPECT_NEAR(plan.reactions[0][1], mass * g * std::cos(angle) / 2, 1e-9);
  EXPECT_NEAR(plan.reactions[0][2], mass * g * std::sin(angle), 1e-9);
  // Turned the other way, gravity pulls the plate off the left locator: no plan, and the
  // escape motion is the slide away from it.
  const Eigen::Rotation2Dd back(-angle);
  for (auto& contact : layout.contacts) {
    contact.point = back * (turn.inverse() * contact.point);
    contact.normal = back * (turn.inverse() * contact.normal);
  }
  layout.origin = back * Vector2(50, 25);
  const Clamp_plan downhill = plan_clamps(layout, {gravity_load<2>(mass, layout.origin, Vector2(0, -g))});
  EXPECT_FALSE(downhill.feasible);
  ASSERT_TRUE(downhill.unresisted_load.has_value());
  ASSERT_TRUE(downhill.escape_motion.has_value());
  EXPECT_GT(downhill.escape_motion->twist.head<2>().dot(Vector2(0, -g)), 0.0);
}

template <int D>
Eigen::VectorXd random_twist(std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd v(D == 2 ? 3 : 6);
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = normal(random);
  return v;
}

/// The clamp LP against the Farkas alternative and the exact form-closure test, on random
/// 3D layouts of 4 to 14 contacts on a unit sphere: a plan exists for a load exactly when no
/// motion opens every contact while the load does positive work on it; a layout in form
/// closure resists every load, and one that is not cannot resist the load along the motion
/// that opens it.
TEST(FixtureClamps, TheLpAgreesWithItsDualAndWithTheExactFormClosureTest) {
  std::mt19937_64 random(20261215);
  std::normal_distribution<double> normal;
  int closed = 0, open = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Fixture_layout<3> layout;
    const int count = 4 + trial % 11;
    for (int i = 0; i < count; ++i) {
      const Vector3 p = Vector3(normal(random), normal(random), normal(random)).normalized();
      const Vector3 n = (-p + 0.6 * Vector3(normal(random), normal(random), normal(random))).normalized();
      layout.contacts.push_back(contact3(p, n, i == 0 ? Fixture_role::clamp : Fixture_role::locator));
    }
    const Locating_analysis analysis = analyse_locating(layout);
    const Eigen::MatrixXd g = locating_matrix(layout, std::nullopt, true);
    for (int l = 0; l < 3; ++l) {
      Fixture_load<3> load;
      const Eigen::VectorXd w = random_twist<3>(random);
      load.force = w.head<3>();
      load.torque = w.tail<3>();
      const Clamp_plan plan = plan_clamps(layout, {load});
      if (analysis.form_closure) {
        EXPECT_TRUE(plan.feasible) << "trial " << trial;
      }
      if (plan.feasible) {
        // Equilibrium with non-negative forces.
        Eigen::VectorXd total = load_wrench<3>(load, layout.origin);
        std::size_t locator = 0, clamp = 0;
        for (std::size_t i = 0; i < layout.contacts.size(); ++i) {
          const double f = layout.contacts[i].role == Fixture_role::locator ? plan.reactions[0][locator++] : plan.forces[clamp++];
          EXPECT_GE(f, 0.0);
          total += f * g.row(static_cast<Eigen::Index>(i)).transpose();
        }
        EXPECT_LT(total.norm(), 1e-7 * (1.0 + w.norm()));
      } else {
        ASSERT_TRUE(plan.escape_motion.has_value()) << plan.reason;
        const Eigen::VectorXd& y = plan.escape_motion->twist;
        EXPECT_GE((g * y).minCoeff(), -1e-9);
        EXPECT_GT(load_wrench<3>(load, layout.origin).dot(y), 0.0);
      }
    }
    if (analysis.form_closure) {
      ++closed;
    } else {
      ++open;
      // Not in form closure: some motion opens every contact; the load along it is unresisted.
      Fixture_layout<3> all_locators = layout;
      for (auto& c : all_locators.contacts) c.role = Fixture_role::locator;
      const std::optional<Part_motion> opening = analyse_locating(all_locators).unloading_motion;
      if (opening) {
        Fixture_load<3> along;
        along.force = opening->twist.head<3>();
        along.torque = opening->twist.tail<3>();
        along.point = layout.origin;
        EXPECT_FALSE(plan_clamps(layout, {along}).feasible) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(closed, 5);
  EXPECT_GT(open, 5);
}

TEST(FixtureBadInput, LayoutsThatCannotBeAnalysedThrowNamingTheContact) {
  Fixture_layout<2> layout = plate();
  layout.contacts[1].normal = Vector2(0, 0);
  EXPECT_THAT([&] { (void)analyse_locating(layout); }, ::testing::ThrowsMessage<Error>(HasSubstr("contacts[1]: normal is zero")));
  layout = plate();
  layout.contacts[2].point.x() = std::nan("");
  EXPECT_THAT([&] { (void)analyse_locating(layout); }, ::testing::ThrowsMessage<Error>(HasSubstr("contacts[2]: point")));
  layout = plate();
  for (auto& c : layout.contacts) c.role = Fixture_role::clamp;
  EXPECT_THAT([&] { (void)analyse_locating(layout); }, ::testing::ThrowsMessage<Error>(HasSubstr("no locator")));
  EXPECT_THROW((void)locating_accuracy(plate(), -1.0), Error);
  Fixture_load<2> bad;
  bad.force = Vector2(std::numeric_limits<double>::infinity(), 0);
  EXPECT_THAT([&] { (void)plan_clamps(plate(), {bad}); }, ::testing::ThrowsMessage<Error>(HasSubstr("loads[0]")));
  Clamp_limits limits;
  limits.locator_reaction = -1.0;
  EXPECT_THROW((void)plan_clamps(plate(), {}, limits), Error);
  // An empty load set needs no clamp force.
  const Clamp_plan none = plan_clamps(plate(), {});
  EXPECT_TRUE(none.feasible);
  EXPECT_EQ(none.forces, std::vector<double>{0.0});
}

}  // namespace
}  // namespace poinsot
