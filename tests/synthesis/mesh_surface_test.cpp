// The mesh-surface parameterisation of spatial synthesis: samples and steps lie on their
// triangle with inward unit normals, samples are area-uniform, steps cross edges and wrap
// around corners, interpolated normals of a tessellated sphere pass through its centre.

#include "support/test_meshes.h"

#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/mesh_surface.h>

#include <gtest/gtest.h>

#include <cmath>

namespace poinsot {
namespace {

/// the distance from `p` to the triangle's plane and whether its barycentric coordinates are inside
double distance_to_triangle_plane(const Triangle_mesh& mesh, const Surface_location& location) {
  const auto [a, b, c] = mesh.corners(location.where.triangle);
  const Vector3 normal = (b - a).cross(c - a).normalized();
  return std::abs((location.point - a).dot(normal));
}

void expect_on_surface(const Mesh_surface& surface, const Surface_location& location) {
  const Triangle_mesh& mesh = surface.mesh();
  ASSERT_LT(location.where.triangle, mesh.size());
  EXPECT_GE(location.where.u, 0.0);
  EXPECT_GE(location.where.v, 0.0);
  EXPECT_LE(location.where.u + location.where.v, 1.0 + 1e-15);
  const auto [a, b, c] = mesh.corners(location.where.triangle);
  const Vector3 expected =
      (1.0 - location.where.u - location.where.v) * a + location.where.u * b + location.where.v * c;
  EXPECT_LT((expected - location.point).norm(), 1e-14 * surface.diagonal());
  EXPECT_LT(distance_to_triangle_plane(mesh, location), 1e-14 * surface.diagonal());
  EXPECT_NEAR(location.normal.norm(), 1.0, 1e-14);
}

TEST(MeshSurface, SamplesLieOnTheirTrianglesWithInwardNormals) {
  const Triangle_mesh sphere = icosphere(2, 3.0, Vector3(1, 2, 3));
  const Mesh_surface surface(sphere);
  Random random(7);
  for (int k = 0; k < 2000; ++k) {
    const Surface_location location = surface.sample(random);
    expect_on_surface(surface, location);
    // inward: towards the centre of the convex part
    EXPECT_GT(location.normal.dot(Vector3(1, 2, 3) - location.point), 0.0);
  }
}

TEST(MeshSurface, SamplesAreAreaUniform) {
  // a 4 x 1 x 1 box: the four long faces hold 16/18 of the area, the two ends 2/18
  const Triangle_mesh box = testing::box(4.0, 1.0, 1.0);
  const Mesh_surface surface(box);
  EXPECT_NEAR(surface.area(), 18.0, 1e-12);
  Random random(11);
  const int count = 90000;
  int ends = 0, top = 0;
  for (int k = 0; k < count; ++k) {
    const Surface_location location = surface.sample(random);
    if (std::abs(location.point.x()) < 1e-12 || std::abs(location.point.x() - 4.0) < 1e-12) ++ends;
    if (std::abs(location.point.z() - 1.0) < 1e-12) ++top;
  }
  // binomial standard deviations: about 94 and 122
  EXPECT_NEAR(ends, count * 2.0 / 18.0, 500);
  EXPECT_NEAR(top, count * 4.0 / 18.0, 600);
}

TEST(MeshSurface, ShortStepsOnAFaceKeepTheirLength) {
  const Triangle_mesh cube = testing::unit_cube();
  const Mesh_surface surface(cube);
  // the centre of the top face (z = 1), triangle 2 or 3
  Surface_location start;
  for (std::uint32_t t = 0; t < cube.size(); ++t) {
    const Surface_location location = surface.at({t, 1.0 / 3.0, 1.0 / 3.0});
    if (std::abs(location.point.z() - 1.0) < 1e-15) start = surface.closest(Vector3(0.5, 0.5, 1.0), 0.1, location);
  }
  ASSERT_NEAR(start.point.z(), 1.0, 1e-15);
  EXPECT_NEAR(start.normal.z(), -1.0, 1e-15);
  Random random(3);
  for (int k = 0; k < 200; ++k) {
    const Surface_location next = surface.step(start, 0.2, random);
    expect_on_surface(surface, next);
    EXPECT_NEAR(next.point.z(), 1.0, 1e-14);
    EXPECT_NEAR((next.point - start.point).norm(), 0.2, 1e-12);  // the step stays in the face's plane
  }
}

TEST(MeshSurface, LongStepsCrossEdgesAndWrapAroundCorners) {
  const Triangle_mesh cube = testing::unit_cube();
  const Mesh_surface surface(cube);
  Surface_location start = surface.closest(Vector3(0.9, 0.5, 1.0), 0.01, surface.at({2, 0.3, 0.3}));
  ASSERT_NEAR(start.point.z(), 1.0, 1e-15);
  Random random(5);
  int other_faces = 0;
  for (int k = 0; k < 400; ++k) {
    const Surface_location next = surface.step(start, 0.5, random);
    expect_on_surface(surface, next);
    const bool on_top = std::abs(next.point.z() - 1.0) < 1e-12;
    if (!on_top) {
      ++other_faces;
      // it went over the x = 1 edge: the closest point of a target beyond it is on that face or the edge
      EXPECT_NEAR(next.point.x(), 1.0, 1e-12);
    }
  }
  EXPECT_GT(other_faces, 50);  // about a third of the directions leave over the near edge
}

TEST(MeshSurface, InterpolatedNormalsOfATessellatedSpherePassThroughItsCentre) {
  const Vector3 centre(0.5, -1.0, 2.0);
  const Triangle_mesh sphere = icosphere(3, 2.0, centre);
  const Mesh_surface surface(sphere, Surface_normals::interpolated);
  ASSERT_EQ(surface.vertex_normals().size(), sphere.vertices.size());
  for (std::size_t i = 0; i < sphere.vertices.size(); ++i)
    EXPECT_LT((surface.vertex_normals()[i] - (sphere.vertices[i] - centre).normalized()).norm(), 1e-12);
  Random random(13);
  for (int k = 0; k < 1000; ++k) {
    const Surface_location location = surface.sample(random);
    expect_on_surface(surface, location);
    // the normal line through the point meets the centre
    EXPECT_LT((location.point - centre).cross(location.normal).norm(), 1e-12);
    EXPECT_GT(location.normal.dot(centre - location.point), 0.0);
  }
  // flat normals do not: the facets are tilted against the radius away from their centres
  const Mesh_surface flat(sphere);
  double largest = 0.0;
  for (int k = 0; k < 200; ++k) {
    const Surface_location location = flat.sample(random);
    largest = std::max(largest, (location.point - centre).cross(location.normal).norm());
  }
  EXPECT_GT(largest, 1e-2);
}

TEST(MeshSurface, FlatRegionsKeepTheAreaWeightedVertexNormal) {
  // a cube's corner vertices: their rings lie on the cube's circumsphere, so the radial
  // direction; on a flat 2x2 grid the inner vertex's normal is the face normal
  Triangle_mesh grid;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) grid.vertices.emplace_back(i, j, 0.0);
  for (std::uint32_t j = 0; j < 2; ++j)
    for (std::uint32_t i = 0; i < 2; ++i) {
      const std::uint32_t a = 3 * j + i;
      grid.triangles.push_back({a, a + 1, a + 4});
      grid.triangles.push_back({a, a + 4, a + 3});
    }
  const std::vector<Vector3> normals = compute_vertex_normals(grid);
  EXPECT_LT((normals[4] - Vector3::UnitZ()).norm(), 1e-15);
  const std::vector<Vector3> cube = compute_vertex_normals(testing::unit_cube());
  EXPECT_LT((cube[6] - Vector3(1, 1, 1).normalized()).norm(), 1e-12);
}

TEST(MeshSurface, BarycentricCoordinatesOfKnownPoints) {
  const Vector3 a(0, 0, 0), b(2, 0, 0), c(0, 4, 0);
  const Surface_point inside = barycentric_in_triangle(Vector3(0.5, 1.0, 0.3), a, b, c, 9);
  EXPECT_EQ(inside.triangle, 9u);
  EXPECT_NEAR(inside.u, 0.25, 1e-15);
  EXPECT_NEAR(inside.v, 0.25, 1e-15);
  const Surface_point outside = barycentric_in_triangle(Vector3(-1.0, -1.0, 0.0), a, b, c, 0);
  EXPECT_EQ(outside.u, 0.0);
  EXPECT_EQ(outside.v, 0.0);
}

TEST(MeshSurface, RefusesMeshesWithoutArea) {
  Triangle_mesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  EXPECT_THROW(Mesh_surface surface(flat), Error);
}

}  // namespace
}  // namespace poinsot
