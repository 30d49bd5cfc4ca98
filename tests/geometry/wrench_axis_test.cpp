// The central axis of a wrench (geometry/wrench_axis.h): the push or screw it describes
// reproduces the wrench, and pure torques are told apart.

#include <poinsot/geometry/wrench_axis.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace poinsot {
namespace {

using ::testing::HasSubstr;

TEST(WrenchAxis, PlanarPushReproducesTheWrench) {
  const Vector2 o(1.0, -2.0);
  for (const Vector3& wrench : {Vector3(1, 0, 3), Vector3(-0.5, 2, -1), Vector3(0, -1, 0.25), Vector3(3, 4, 0)}) {
    const Planar_push push = planar_push(wrench, o);
    ASSERT_FALSE(push.pure_torque);
    EXPECT_NEAR(push.direction.norm(), 1.0, 1e-15);
    const Vector2 force = push.force * push.direction;
    EXPECT_TRUE(force.isApprox(wrench.head<2>()));
    // The moment of the force applied at the point, about o, is the wrench's torque ...
    EXPECT_NEAR(cross(push.point - o, force), wrench[2], 1e-12);
    // ... and the point is the foot of the perpendicular from o.
    EXPECT_NEAR((push.point - o).dot(push.direction), 0.0, 1e-12);
  }
  const Planar_push torque = planar_push(Vector3(0, 0, -2), o);
  EXPECT_TRUE(torque.pure_torque);
  EXPECT_EQ(torque.torque, -2.0);
  EXPECT_EQ(describe_unresisted(torque), "a pure clockwise torque is not resisted");
  EXPECT_EQ(describe_unresisted(planar_push(Vector3(1, 0, 0), Vector2(2, 3))),
            "a push along (1, 0) at (2, 3) is not resisted");
}

TEST(WrenchAxis, SpatialScrewReproducesTheWrench) {
  const Vector3 o(0.5, 1.0, -1.0);
  Vector6 wrench;
  wrench << 1, -2, 0.5, 0.3, 1.1, -0.7;
  const Spatial_screw screw = spatial_screw(wrench, o);
  ASSERT_FALSE(screw.pure_torque);
  const Vector3 force = wrench.head<3>();
  // t = (p - o) x f + pitch f.
  EXPECT_TRUE(((screw.point - o).cross(force) + screw.pitch * force).isApprox(wrench.tail<3>().eval(), 1e-12));
  EXPECT_NEAR((screw.point - o).dot(force), 0.0, 1e-12);
  Vector6 pure;
  pure << 0, 0, 0, 0, 0, 2;
  EXPECT_TRUE(spatial_screw(pure, o).pure_torque);
  EXPECT_THAT(describe_unresisted(spatial_screw(pure, o)), HasSubstr("pure torque about (0, 0, 1)"));
}

}  // namespace
}  // namespace poinsot
