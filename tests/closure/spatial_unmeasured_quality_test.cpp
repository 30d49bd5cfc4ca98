// FC_Test_1's `q1` and FC_Test_2's `q2` are LP optima. For a grasp that is force closure by
// less than floating point resolves (here two contacts on one facet of a 48-sided cylinder and
// one opposite, exact m_ball 3e-17) the floating-point LP calls it marginal and CGAL's exact LP
// decides; the optimum then comes from the exact LP too. It used to be reported as `q1 = 0`,
// the best possible value of a minimised quality, so a planner ranked it first (issue 10's
// bench cylinder).

#include <poinsot/closure/spatial.h>

#include <gtest/gtest.h>

namespace poinsot {
namespace {

Grasp_3 barely_closed_cylinder_grasp() {
  std::vector<Contact_3> contacts = {
      {{-39, -27.767366910193232, -21.306650015305223}, {0, 0.7518398074789775, 0.65934581510006862}, 1.0},
      {{5, 24.748737341529157, -24.748737341529168}, {4.2811699174005569e-14, -0.72641067083738098, 0.68726089463433482}, 1.0},
      {{17, -27.767366910193232, -21.306650015305223}, {0, 0.7518398074789775, 0.65934581510006862}, 1.0}};
  return make_grasp(std::move(contacts), Vector3::Zero(), 78.262379212492647);
}

TEST(SpatialUnmeasuredQuality, ExactlyDecidedClosureReportsTheExactOptimum) {
  const Grasp_3 grasp = barely_closed_cylinder_grasp();
  Spatial_checker checker;
  for (const Method method : {Method::fc1, Method::fc2}) {
    const Verdict verdict = checker.check(grasp, method);
    EXPECT_TRUE(verdict.force_closure()) << method_name(method);
    EXPECT_TRUE(verdict.exact);
    const std::optional<double> quality = method == Method::fc1 ? verdict.quality.q1 : verdict.quality.q2;
    ASSERT_TRUE(quality.has_value()) << method_name(method);
    EXPECT_GT(*quality, 0.0);
  }
}

}  // namespace
}  // namespace poinsot
