// Primitive solids: closed, consistently and outward oriented, volumes converging to the
// closed forms as the facet count grows (inscribed polyhedra: always below).

#include <poinsot/geometry/mesh_repair.h>
#include <poinsot/geometry/primitive_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace poinsot {
namespace {

constexpr double pi = std::numbers::pi;

/// checks the mesh is closed, consistently oriented with no triangle flipped, outward, and
/// returns its volume
double checked_volume(const Triangle_mesh& mesh) {
  Mesh_repair_options options;
  const Loaded_mesh loaded = prepare_mesh(mesh, options, "primitive");
  EXPECT_TRUE(loaded.report.closed);
  EXPECT_TRUE(loaded.report.consistently_oriented);
  EXPECT_EQ(loaded.report.flipped_triangles, 0u);
  EXPECT_TRUE(loaded.report.outward);
  EXPECT_EQ(loaded.report.self_intersecting, std::optional<bool>(false));
  return mesh_properties(mesh).signed_volume;
}

TEST(PrimitiveMesh, BoxIsExact) {
  EXPECT_DOUBLE_EQ(checked_volume(box_mesh({1.0, 2.0, 3.0})), 48.0);
}

TEST(PrimitiveMesh, CylinderCapsuleConeVolumesConvergeFromBelow) {
  const double r = 2.0, h = 3.0;
  for (int segments : {16, 64, 256}) {
    // an inscribed n-gon has area (n/2) r^2 sin(2 pi / n)
    const double polygon = 0.5 * segments * r * r * std::sin(2.0 * pi / segments);
    EXPECT_NEAR(checked_volume(cylinder_mesh(r, h, segments)), polygon * 2.0 * h, 1e-9 * polygon * h);
    EXPECT_NEAR(checked_volume(cone_mesh(r, h, segments)), polygon * h / 3.0, 1e-9 * polygon * h);
    const double capsule = checked_volume(capsule_mesh(r, h, segments));
    const double exact = pi * r * r * 2.0 * h + 4.0 / 3.0 * pi * r * r * r;
    EXPECT_LT(capsule, exact);
    EXPECT_GT(capsule, exact * (1.0 - 40.0 / (segments * segments)));
  }
}

TEST(PrimitiveMesh, ConeApexIsOnZ) {
  const Triangle_mesh cone = cone_mesh(1.0, 5.0, 12);
  const Box_3 box = bounding_box(cone);
  EXPECT_DOUBLE_EQ(box.min.z(), 0.0);
  EXPECT_DOUBLE_EQ(box.max.z(), 5.0);
}

TEST(PrimitiveMesh, ShapeMeshFollowsTheShapeFrame) {
  const Box_3 capsule = bounding_box(shape_mesh(Capsule_shape{1.0, 4.0}));
  EXPECT_NEAR(capsule.min.x(), -5.0, 1e-12);
  EXPECT_NEAR(capsule.max.x(), 5.0, 1e-12);
  EXPECT_LE(capsule.max.y(), 1.0 + 1e-12);
  Transform3 pose = Transform3::Identity();
  pose.translate(Vector3(10, 0, 0));
  const Box_3 moved = bounding_box(transformed(shape_mesh(Box_shape{Vector3(1, 1, 1)}), pose));
  EXPECT_EQ(moved.min, Vector3(9, -1, -1));
}

TEST(PrimitiveMesh, AppendKeepsBothSolids) {
  Triangle_mesh two = box_mesh({1, 1, 1});
  Triangle_mesh other = box_mesh({1, 1, 1});
  for (Vector3& v : other.vertices) v.x() += 5.0;
  append_mesh(two, other);
  EXPECT_DOUBLE_EQ(checked_volume(two), 16.0);
}

}  // namespace
}  // namespace poinsot
