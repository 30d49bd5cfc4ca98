// Certificates are typed by dimension and method (verdict.h): the geometric test gives forces
// through o, the other planar methods planar wrenches, every spatial method spatial wrenches,
// whatever the verdict; a certificate turned off is `std::monostate`. Within an alternative
// an FC verdict lists what spans and nothing unresisted, any other verdict lists nothing.

#include "planar_baselines_test_grasps.h"
#include "spatial_test_grasps.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/closure/spatial.h>

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

namespace poinsot {
namespace {

/// A grasp of each closure status: FC, marginal and not in equilibrium.
std::vector<Grasp_2> planar_grasps() {
  return {test::trinkle({-1, -3}),                           // FC (SPEC 5)
          test::trinkle({-4, -7}),                           // marginal: the exact end of the FC interval
          test::ellipse_grasp({0.1, 0.2, 0.3}, 0.2),         // not in equilibrium: bunched on one side
          test::antipodal(0.0)};                             // marginal: two opposed frictionless fingers
}

/// checks that an FC verdict's certificate lists what spans and nothing unresisted, and that a
/// verdict that is not FC lists nothing that spans.
template <class Certificate_alternative, class List>
void expect_consistent(const Verdict& verdict, const Certificate_alternative& certificate, const List& list,
                       const std::string& label) {
  if (verdict.force_closure()) {
    EXPECT_FALSE(list.empty()) << label;
    EXPECT_FALSE(certificate.unresisted_wrench.has_value()) << label;
  } else {
    EXPECT_TRUE(list.empty()) << label;
  }
}

TEST(CertificateAlternative, GeometricTestGivesForcesThroughTheOrigin) {
  std::vector<Closure> seen;
  for (const Grasp_2& grasp : planar_grasps()) {
    const Geometric_result result = check_geometric(grasp);
    ASSERT_TRUE(std::holds_alternative<Planar_force_certificate>(result.verdict.certificate));
    const auto& certificate = std::get<Planar_force_certificate>(result.verdict.certificate);
    expect_consistent(result.verdict, certificate, certificate.forces, "geometric");
    if (!result.verdict.force_closure()) {
      EXPECT_TRUE(certificate.unresisted_wrench.has_value());
    }
    seen.push_back(result.verdict.closure);
  }
  EXPECT_EQ(seen, (std::vector<Closure>{Closure::force_closure, Closure::marginal, Closure::not_in_equilibrium,
                                        Closure::marginal}));
}

TEST(CertificateAlternative, OtherPlanarMethodsGiveWrenches) {
  for (const Grasp_2& grasp : planar_grasps()) {
    for (bool exact : {false, true}) {
      const std::vector<std::pair<std::string, Verdict>> verdicts = {
          {"lp 3.2", check_lp(grasp, {.rule = Planar_lp_rule::proposition_3_2, .exact = exact})},
          {"lp 3.3", check_lp(grasp, {.rule = Planar_lp_rule::proposition_3_3, .exact = exact})},
          {"rayshoot", check_ray_shooting(grasp, {.exact = exact})},
          {"hull", check_hull(grasp)}};
      for (const auto& [name, verdict] : verdicts) {
        ASSERT_TRUE(std::holds_alternative<Planar_wrench_certificate>(verdict.certificate)) << name;
        const auto& certificate = std::get<Planar_wrench_certificate>(verdict.certificate);
        expect_consistent(verdict, certificate, certificate.spanning, name);
      }
    }
  }
}

TEST(CertificateAlternative, SpatialMethodsGiveSpatialWrenchesInEveryMode) {
  // Liu's grasp is not FC at mu = 0.3 and FC at 0.5 (SPEC 5); two hard antipodal fingers are
  // marginal.
  Contact_3 left, right;
  left.point = Vector3(-1, 0, 0), left.normal = Vector3(1, 0, 0), left.mu = 0.5;
  right.point = Vector3(1, 0, 0), right.normal = Vector3(-1, 0, 0), right.mu = 0.5;
  const std::vector<Grasp_3> grasps = {testing::liu_grasp(0.3), testing::liu_grasp(0.5), make_grasp({left, right})};
  Spatial_options floating, glpk;
  floating.certified = false;
  glpk.solver = Spatial_lp_solver::glpk;
  int fc = 0, not_fc = 0;
  for (const Spatial_options& options : {Spatial_options{}, floating, glpk}) {
    Spatial_checker checker(options);
    for (const Grasp_3& grasp : grasps)
      for (const testing::Method_case& method : testing::every_method()) {
        const Verdict verdict = method.run(checker, grasp);
        ASSERT_TRUE(std::holds_alternative<Spatial_wrench_certificate>(verdict.certificate)) << method.name;
        const auto& certificate = std::get<Spatial_wrench_certificate>(verdict.certificate);
        expect_consistent(verdict, certificate, certificate.spanning, method.name);
        ++(verdict.force_closure() ? fc : not_fc);
      }
  }
  EXPECT_GT(fc, 0);
  EXPECT_GT(not_fc, 0);
}

TEST(CertificateAlternative, CertificateTurnedOffIsMonostate) {
  Geometric_options geometric;
  geometric.compute_certificate = false;
  Geometric_checker planar(geometric);
  for (const Grasp_2& grasp : planar_grasps())
    EXPECT_TRUE(std::holds_alternative<std::monostate>(planar.check(grasp).verdict.certificate));
  Spatial_options options;
  options.certificate = false;
  Spatial_checker spatial(options);
  for (const testing::Method_case& method : testing::every_method())
    for (double mu : {0.3, 0.5})
      EXPECT_TRUE(std::holds_alternative<std::monostate>(method.run(spatial, testing::liu_grasp(mu)).certificate))
          << method.name;
}

TEST(CertificateAlternative, ReusedGeometricCheckerSwitchesBetweenVerdictsWithinItsAlternative) {
  // The checker empties its certificate in place (no allocation in the hot loop): an FC grasp
  // after a non-FC one must not keep the old unresisted wrench, and the other way round.
  Geometric_checker checker;
  for (int round = 0; round < 2; ++round)
    for (const Grasp_2& grasp : planar_grasps()) {
      const Verdict& verdict = checker.check(grasp).verdict;
      const auto& certificate = std::get<Planar_force_certificate>(verdict.certificate);
      expect_consistent(verdict, certificate, certificate.forces, "reused geometric");
    }
}

}  // namespace
}  // namespace poinsot
