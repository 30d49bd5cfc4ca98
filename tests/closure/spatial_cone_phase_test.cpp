// The pyramid's phase (issue 11): any finite phase is taken modulo 2 pi. A phase of 1e17 or
// more used to absorb the edges' own angles 2 pi j / m and collapse the pyramid onto one edge;
// now its edges are those of the reduced phase, m distinct edges 2 pi / m apart, and the
// spatial verdicts are those of the reduced phase.

#include "spatial_test_grasps.h"

#include <poinsot/geometry/friction_cone.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace poinsot {
namespace {

TEST(spatial_cone_phase, a_huge_phase_is_taken_modulo_two_pi) {
  const Contact_3 contact{Vector3(1, 2, 3), Vector3(0.3, -0.4, 1.2), 0.5};
  const Vector3 zhat = unit_normal(contact);
  for (double phase : {7.0, -20.0, 1e10, 1e17, -1e17, 1e22, 1e300, -1.7e308}) {
    const double reduced = std::atan2(std::sin(phase), std::cos(phase));
    ASSERT_LE(std::abs(reduced), std::numbers::pi);
    for (int m : {3, 4, 12}) {
      const std::vector<Vector3> edges = cone_edges(contact, {m, phase});
      const std::vector<Vector3> expected = cone_edges(contact, {m, reduced});
      ASSERT_EQ(edges.size(), static_cast<std::size_t>(m));
      for (int j = 0; j < m; ++j) {
        EXPECT_EQ(edges[j], expected[j]) << "phase " << phase << " m " << m;
        EXPECT_NEAR(edges[j].dot(zhat), 1.0, 1e-12);
        EXPECT_NEAR((edges[j] - zhat).norm(), contact.mu, 1e-12);
        // consecutive edges 2 pi / m apart about the normal: the pyramid has not collapsed
        const Vector3 a = edges[j] - zhat, b = edges[(j + 1) % m] - zhat;
        EXPECT_NEAR(std::atan2(a.cross(b).dot(zhat), a.dot(b)), 2.0 * std::numbers::pi / m, 1e-9) << "phase " << phase;
      }
    }
  }
}

TEST(spatial_cone_phase, liu_grasp_verdicts_with_a_huge_phase_are_those_of_the_reduced_phase) {
  for (double mu : {0.3, 0.5}) {
    const Grasp_3 grasp = testing::liu_grasp(mu);
    for (double phase : {1e17, 1e20, -3e300}) {
      Spatial_options huge, reduced;
      huge.cone.phase = phase;
      reduced.cone.phase = std::atan2(std::sin(phase), std::cos(phase));
      Spatial_checker huge_checker(huge), reduced_checker(reduced);
      for (const auto& method : testing::every_method())
        EXPECT_EQ(method.run(huge_checker, grasp).closure, method.run(reduced_checker, grasp).closure)
            << method.name << " mu " << mu << " phase " << phase;
    }
  }
}

}  // namespace
}  // namespace poinsot
