// Triangle mesh helpers: bounding box, mass properties, midpoint subdivision, sampling.

#include "support/test_meshes.h"

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace poinsot {
namespace {

using testing::unit_cube;

TEST(Mesh, CubePropertiesAreClosedForms) {
  const Mesh_properties p = mesh_properties(unit_cube());
  EXPECT_NEAR(p.signed_volume, 1.0, 1e-15);
  EXPECT_NEAR(p.area, 6.0, 1e-15);
  EXPECT_NEAR((p.volume_centroid - Vector3(0.5, 0.5, 0.5)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p.area_centroid - Vector3(0.5, 0.5, 0.5)).norm(), 0.0, 1e-15);
  EXPECT_EQ(p.box.min, Vector3(0, 0, 0));
  EXPECT_EQ(p.box.max, Vector3(1, 1, 1));
  EXPECT_NEAR(max_distance_from(unit_cube(), p.volume_centroid), std::sqrt(0.75), 1e-15);
}

TEST(Mesh, ReversedCubeHasNegativeVolume) {
  Triangle_mesh mesh = unit_cube();
  for (Mesh_triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(mesh_properties(mesh).signed_volume, -1.0, 1e-15);
}

TEST(Mesh, SubdivisionKeepsSurfaceVolumeAndClosure) {
  const Triangle_mesh cube = unit_cube();
  Triangle_mesh fine = subdivide_midpoint(subdivide_midpoint(cube));
  EXPECT_EQ(fine.size(), 16 * cube.size());
  // Euler characteristic of a sphere: V - E + F = 2 with E = 3F/2
  EXPECT_EQ(static_cast<long>(fine.vertices.size()) - 3 * static_cast<long>(fine.size()) / 2 +
                static_cast<long>(fine.size()),
            2);
  const Mesh_properties p = mesh_properties(fine);
  EXPECT_NEAR(p.signed_volume, 1.0, 1e-14);
  EXPECT_NEAR(p.area, 6.0, 1e-14);
}

TEST(Mesh, SamplerIsAreaUniform) {
  // a mesh of two triangles, one with three times the other's area
  Triangle_mesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {10, 0, 0}, {13, 0, 0}, {10, 1, 0}, {5, 5, 5}};
  mesh.triangles = {{0, 1, 2}, {6, 6, 6}, {3, 4, 5}};  // a zero-area triangle in between is never picked
  const Surface_sampler sampler(mesh);
  int counts[3] = {0, 0, 0};
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) / n;
    const Surface_point s = sampler.sample(r, std::fmod(r * 7.31, 1.0), std::fmod(r * 3.77, 1.0));
    ++counts[s.triangle];
    const Vector3 p = sampler.position(s);
    EXPECT_GE(s.u, 0.0);
    EXPECT_GE(s.v, 0.0);
    EXPECT_LE(s.u + s.v, 1.0);
    EXPECT_NEAR(p.z(), 0.0, 0.0);
  }
  EXPECT_EQ(counts[1], 0);
  EXPECT_NEAR(counts[2], 3 * counts[0], 2);
  Triangle_mesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  EXPECT_THROW(Surface_sampler{flat}, Error);
}

}  // namespace
}  // namespace poinsot

namespace poinsot {
namespace {

TEST(Mesh, UniformSubdivisionKeepsAClosedSurface) {
  Triangle_mesh cube;
  cube.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  cube.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                    {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  for (int n : {1, 2, 3, 5}) {
    const Triangle_mesh fine = subdivide_uniform(cube, n);
    EXPECT_EQ(fine.size(), static_cast<std::size_t>(n * n) * cube.size());
    // closed genus-0 surface: V - E + F = 2, E = 3F / 2 (so no duplicated edge vertices)
    EXPECT_EQ(static_cast<long>(fine.vertices.size()) - static_cast<long>(fine.size()) / 2, 2) << n;
    const Mesh_properties p = mesh_properties(fine);
    EXPECT_NEAR(p.signed_volume, 1.0, 1e-13);
    EXPECT_NEAR(p.area, 6.0, 1e-13);
  }
  const Triangle_mesh two = subdivide_uniform(cube, 2), midpoint = subdivide_midpoint(cube);
  EXPECT_EQ(two.vertices.size(), midpoint.vertices.size());
  EXPECT_THROW(subdivide_uniform(cube, 0), Error);
}

}  // namespace
}  // namespace poinsot
