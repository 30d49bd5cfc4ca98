// Normals of any finite non-zero length (issue 11): 1e-300, 5e-324 (the least subnormal) and
// 1e300 give the verdict of the unit normals for every spatial method, on FC, marginal and
// not-in-equilibrium grasps, hard and soft.

#include "spatial_test_grasps.h"

#include <gtest/gtest.h>

#include <random>

namespace poinsot {
namespace {

using testing::every_method;

/// the grasp with every (axis-aligned, unit) normal scaled to `length`: exact, 5e-324 included
Grasp_3 with_normal_length(Grasp_3 grasp, double length) {
  for (Contact_3& contact : grasp.contacts) contact.normal *= length;
  return grasp;
}

/// axis-aligned normals: scaling them by any power is exact, so the verdicts must agree exactly
std::vector<Grasp_3> grasps() {
  std::vector<Grasp_3> result;
  result.push_back(testing::liu_grasp(0.5));   // force closure
  result.push_back(testing::liu_grasp(0.0));   // frictionless: not FC
  Grasp_3 pinch = make_grasp(std::vector<Contact_3>{{Vector3(1, 0, 0), Vector3(-1, 0, 0), 0.5}, {Vector3(-1, 0, 0), Vector3(1, 0, 0), 0.5}});
  result.push_back(pinch);  // hard pinch: marginal
  for (Contact_3& c : pinch.contacts) c.model = Contact_model::soft, c.torsion = 0.1;
  result.push_back(pinch);  // soft pinch: FC
  return result;
}

TEST(SpatialExtremeNormals, EveryMethodGivesTheUnitNormalsVerdict) {
  Spatial_checker checker;
  for (const Grasp_3& grasp : grasps())
    for (const auto& method : every_method()) {
      const Closure unit = method.run(checker, grasp).closure;
      for (double length : {1e-300, 5e-324, 1e300, 1e-30, 1e30}) {
        const Grasp_3 scaled = with_normal_length(grasp, length);
        EXPECT_EQ(method.run(checker, scaled).closure, unit)
            << method.name << " normal length " << length << " unit verdict " << closure_name(unit);
      }
    }
}

}  // namespace
}  // namespace poinsot
