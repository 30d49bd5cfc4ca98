// Mesh validation and repair (geometry/mesh_repair.h, issue 5): mass properties against
// closed forms, orientation fixing, nested shells, open meshes, self-intersections,
// non-manifold edges and degenerate triangles, each on a small mesh built inline.

#include "support/test_meshes.h"

#include <poinsot/geometry/mesh_repair.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace poinsot {
namespace {

using testing::box;

TEST(MeshRepair, BoxVolumeCentroidAndRmaxMatchClosedForms) {
  Triangle_mesh mesh = box(2.0, 3.0, 4.0);
  for (Vector3& p : mesh.vertices) p += Vector3(10.0, -5.0, 1.0);
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "box");
  EXPECT_TRUE(loaded.report.closed);
  EXPECT_TRUE(loaded.report.outward);
  EXPECT_EQ(loaded.report.flipped_triangles, 0u);
  EXPECT_EQ(loaded.report.self_intersecting, std::optional<bool>(false));
  EXPECT_NEAR(loaded.volume, 24.0, 1e-12);
  EXPECT_NEAR((loaded.origin - Vector3(11.0, -3.5, 3.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(loaded.r_max, std::sqrt(1.0 + 2.25 + 4.0), 1e-12);
  EXPECT_NEAR(loaded.properties.area, 2 * (6.0 + 8.0 + 12.0), 1e-12);
}

TEST(MeshRepair, IcosphereVolumeAndCentroidConvergeToTheBall) {
  const double radius = 2.0;
  const Loaded_mesh loaded = prepare_mesh(icosphere(4, radius), {}, "sphere");
  ASSERT_TRUE(loaded.report.closed);
  ASSERT_TRUE(loaded.report.outward);
  const double ball = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  // an inscribed polyhedron: slightly smaller, within 0.5 % at 5120 triangles
  EXPECT_LT(loaded.volume, ball);
  EXPECT_GT(loaded.volume, 0.995 * ball);
  EXPECT_LT(loaded.origin.norm(), 1e-12);
  EXPECT_NEAR(loaded.r_max, radius, 1e-12);
}

TEST(MeshRepair, FlippedFacesOfACubeAreFixed) {
  Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  for (int i : {0, 3, 4, 9}) std::swap(mesh.triangles[i][1], mesh.triangles[i][2]);
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "flipped cube");
  EXPECT_FALSE(loaded.report.consistently_oriented);
  EXPECT_EQ(loaded.report.flipped_triangles, 4u);
  EXPECT_TRUE(loaded.report.outward);
  EXPECT_NEAR(loaded.volume, 1.0, 1e-12);
  // every triangle's normal now points away from the centre
  for (std::size_t i = 0; i < loaded.mesh.size(); ++i) {
    const auto [a, b, c] = loaded.mesh.corners(i);
    EXPECT_GT(triangle_normal(loaded.mesh, i).dot((a + b + c) / 3.0 - loaded.origin), 0.0) << i;
  }
}

TEST(MeshRepair, InsideOutCubeIsTurnedOutward) {
  Triangle_mesh mesh = box(1.0, 2.0, 1.0);
  for (Mesh_triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "inside-out cube");
  EXPECT_TRUE(loaded.report.consistently_oriented);
  EXPECT_EQ(loaded.report.flipped_triangles, 12u);
  EXPECT_NEAR(loaded.volume, 2.0, 1e-12);
}

TEST(MeshRepair, NestedShellBoundsAHollowVolume) {
  Triangle_mesh outer = box(4.0, 4.0, 4.0);
  Triangle_mesh inner = box(2.0, 2.0, 2.0);
  const auto base = static_cast<std::uint32_t>(outer.vertices.size());
  for (const Vector3& p : inner.vertices) outer.vertices.push_back(p + Vector3(1, 1, 1));
  for (const Mesh_triangle& t : inner.triangles) outer.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  const Loaded_mesh loaded = prepare_mesh(outer, {}, "hollow box");
  EXPECT_EQ(loaded.report.components, 2u);
  EXPECT_TRUE(loaded.report.outward);
  EXPECT_NEAR(loaded.volume, 64.0 - 8.0, 1e-12);  // the inner shell now faces inward
}

TEST(MeshRepair, OpenMeshFallsBackToTheAreaCentroid) {
  Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  mesh.triangles.resize(10);  // remove the y = 1 face... and one more: two faces open
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "open box");
  EXPECT_FALSE(loaded.report.closed);
  EXPECT_GT(loaded.report.boundary_edges, 0u);
  EXPECT_EQ(loaded.volume, 0.0);
  EXPECT_NEAR((loaded.origin - loaded.properties.area_centroid).norm(), 0.0, 0.0);
  bool warned = false;
  for (const std::string& w : loaded.report.warnings) warned |= w.find("area centroid") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(MeshRepair, SelfIntersectionAndNonManifoldEdgesAreReported) {
  Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  const Triangle_mesh second = box(1.0, 1.0, 1.0);
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vector3& p : second.vertices) mesh.vertices.push_back(p + Vector3(0.5, 0.5, 0.5));
  for (const Mesh_triangle& t : second.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  EXPECT_EQ(prepare_mesh(mesh, {}, "two boxes").report.self_intersecting, std::optional<bool>(true));

  // two cubes touching at one corner (a non-manifold vertex) touch but do not intersect
  Triangle_mesh corner = box(1.0, 1.0, 1.0);
  const auto corner_base = static_cast<std::uint32_t>(corner.vertices.size());
  for (const Vector3& p : second.vertices) corner.vertices.push_back(p + Vector3(1.0, 1.0, 1.0));
  for (const Mesh_triangle& t : second.triangles) {
    Mesh_triangle moved;
    for (int k = 0; k < 3; ++k) moved[k] = t[k] == 0 ? 6 : t[k] + corner_base;  // share the corner (1, 1, 1)
    corner.triangles.push_back(moved);
  }
  EXPECT_EQ(prepare_mesh(corner, {}, "corner cubes").report.self_intersecting, std::optional<bool>(false));

  Triangle_mesh fin = box(1.0, 1.0, 1.0);
  fin.vertices.push_back({0.5, 0.5, 2.0});
  fin.triangles.push_back({4, 5, 8});  // a fin on the top edge 4-5: three triangles share it
  const Loaded_mesh finned = prepare_mesh(fin, {}, "finned box");
  EXPECT_EQ(finned.report.non_manifold_edges, 1u);
  EXPECT_FALSE(finned.report.closed);
}

TEST(MeshRepair, DegenerateTrianglesAreCountedExactly) {
  Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  mesh.vertices.push_back({0.5, 0.0, 0.0});
  mesh.triangles.push_back({0, 8, 1});  // collinear
  mesh.triangles.push_back({0, 0, 1});  // repeated index
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "degenerate");
  EXPECT_EQ(loaded.report.degenerate_triangles, 1u);
  EXPECT_EQ(loaded.report.removed_triangles, 1u);
}

/// returns whether some warning contains `fragment`
bool warns(const Mesh_report& report, const std::string& fragment) {
  for (const std::string& w : report.warnings)
    if (w.find(fragment) != std::string::npos) return true;
  return false;
}

TEST(MeshRepair, OutwardTestAtTheHighestVertexMatchesTheSignOfTheVolume) {
  // closed meshes in many orientations, given outward and inside out: every one comes out
  // outward, flipped entirely or not at all. Exact quarter turns keep flat tops, where many
  // vertices tie for highest (the exact test's degenerate branches).
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  Triangle_mesh bumpy = icosphere(2, 1.0);
  for (Vector3& p : bumpy.vertices) p *= 1.0 + 0.3 * std::sin(5.0 * p.x()) * std::cos(3.0 * p.y());  // not convex
  const std::vector<Triangle_mesh> shapes = {bumpy, subdivide_uniform(box(1.0, 2.0, 3.0), 3), icosphere(1, 2.0)};
  std::vector<Eigen::Matrix3d> rotations;
  for (int axis = 0; axis < 3; ++axis)
    for (int quarter = 0; quarter < 4; ++quarter) {
      Eigen::Matrix3d r = Eigen::Matrix3d::Zero();  // exact quarter turns
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      r(axis, axis) = 1.0;
      const int c[4] = {1, 0, -1, 0}, d[4] = {0, 1, 0, -1};
      r(a, a) = c[quarter], r(a, b) = -d[quarter], r(b, a) = d[quarter], r(b, b) = c[quarter];
      rotations.push_back(r);
    }
  for (int i = 0; i < 12; ++i)
    rotations.push_back(Eigen::Quaterniond(normal(random), normal(random), normal(random), normal(random))
                            .normalized()
                            .toRotationMatrix());
  for (std::size_t s = 0; s < shapes.size(); ++s)
    for (std::size_t r = 0; r < rotations.size(); ++r)
      for (bool inside_out : {false, true}) {
        SCOPED_TRACE("shape " + std::to_string(s) + " rotation " + std::to_string(r) +
                     (inside_out ? " inside out" : ""));
        Triangle_mesh mesh = shapes[s];
        for (Vector3& p : mesh.vertices) p = rotations[r] * p;
        if (inside_out)
          for (Mesh_triangle& t : mesh.triangles) std::swap(t[1], t[2]);
        const Loaded_mesh loaded = prepare_mesh(mesh, {}, "shape");
        ASSERT_TRUE(loaded.report.outward);
        EXPECT_GT(loaded.volume, 0.0);
        EXPECT_EQ(loaded.report.flipped_triangles, inside_out ? mesh.size() : 0u);
        EXPECT_FALSE(warns(loaded.report, "signed volume"));
      }
}

TEST(MeshRepair, SourceTrianglesSkipTheRemovedOnes) {
  Triangle_mesh mesh = box(1.0, 1.0, 1.0);
  mesh.triangles.insert(mesh.triangles.begin() + 3, {0, 0, 1});  // repeated index: removed
  mesh.triangles.insert(mesh.triangles.begin() + 7, {2, 5, 2});
  const Loaded_mesh loaded = prepare_mesh(mesh, {}, "box");
  ASSERT_EQ(loaded.source_triangle.size(), 12u);
  const std::vector<std::uint32_t> expected = {0, 1, 2, 4, 5, 6, 8, 9, 10, 11, 12, 13};
  EXPECT_EQ(loaded.source_triangle, expected);
  for (std::size_t i = 0; i < loaded.mesh.size(); ++i) {
    // the same corners as the input face (vertices are renumbered, and the triangle may
    // have been turned over by orientation fixing)
    const Mesh_triangle& input = mesh.triangles[loaded.source_triangle[i]];
    for (std::uint32_t v : loaded.mesh.triangles[i]) {
      const Vector3& p = loaded.mesh.vertices[v];
      EXPECT_TRUE(p == mesh.vertices[input[0]] || p == mesh.vertices[input[1]] || p == mesh.vertices[input[2]]) << i;
    }
  }
}

/// an open cup: the icosphere without the triangles above z = 0.5, outward
Triangle_mesh cup(const Vector3& offset) {
  Triangle_mesh mesh = icosphere(2, 1.0);
  std::erase_if(mesh.triangles, [&](const Mesh_triangle& t) {
    return mesh.vertices[t[0]].z() + mesh.vertices[t[1]].z() + mesh.vertices[t[2]].z() > 1.5;
  });
  for (Vector3& p : mesh.vertices) p += offset;
  return mesh;
}

TEST(MeshRepair, OpenPartsWoundAgainstEachOtherAreReported) {
  auto two_cups = [](bool second_reversed) {
    Triangle_mesh mesh = cup(Vector3::Zero());
    Triangle_mesh other = cup(Vector3(3.0, 0.0, 0.0));
    if (second_reversed)
      for (Mesh_triangle& t : other.triangles) std::swap(t[1], t[2]);
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const Mesh_triangle& t : other.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    return prepare_mesh(mesh, {}, "cups");
  };
  EXPECT_FALSE(warns(two_cups(false).report, "wound inconsistently"));
  const Loaded_mesh against = two_cups(true);
  EXPECT_TRUE(warns(against.report, "wound inconsistently between parts: 1 parts face outward and 1 inward"));
  EXPECT_FALSE(against.report.closed);
  // a closed part turned outward beside an open part wound inward in the file
  Triangle_mesh mixed = box(1.0, 1.0, 1.0);
  Triangle_mesh inward = cup(Vector3(3.0, 0.0, 0.0));
  for (Mesh_triangle& t : inward.triangles) std::swap(t[1], t[2]);
  const auto base = static_cast<std::uint32_t>(mixed.vertices.size());
  mixed.vertices.insert(mixed.vertices.end(), inward.vertices.begin(), inward.vertices.end());
  for (const Mesh_triangle& t : inward.triangles) mixed.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  EXPECT_TRUE(warns(prepare_mesh(mixed, {}, "box and cup").report, "wound inconsistently"));
}

}  // namespace
}  // namespace poinsot
