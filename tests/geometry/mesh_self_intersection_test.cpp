// The self-intersection test (geometry/mesh_repair.h `has_self_intersections`, issue 11):
// triangle fans, whose boxes all contain the hub, are checked without pairing every two
// triangles, and stay exact and complete: fans with one folded triangle, triangles crossing
// far apart in index, fans crossing fans, and random small fans checked against CGAL's own
// `does_self_intersect`. Times are printed, not asserted (the machine is shared).

#include "support/test_meshes.h"

#include <poinsot/geometry/mesh_repair.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <iostream>
#include <numbers>
#include <random>

namespace poinsot {
namespace {

/// a flat disc of `n` triangles around the hub 0 at `centre` in the plane through it
/// spanned by `u` and `v`, rim radius `radius`
Triangle_mesh flat_fan(int n, const Vector3& centre = Vector3::Zero(), const Vector3& u = Vector3::UnitX(),
                       const Vector3& v = Vector3::UnitY(), double radius = 1.0) {
  Triangle_mesh mesh;
  mesh.vertices.push_back(centre);
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / n;
    mesh.vertices.push_back(centre + radius * (std::cos(angle) * u + std::sin(angle) * v));
  }
  for (int i = 0; i < n; ++i)
    mesh.triangles.push_back({0, static_cast<std::uint32_t>(1 + i), static_cast<std::uint32_t>(1 + (i + 1) % n)});
  return mesh;
}

/// a closed cylinder of radius 1 and height 1 with `n` segments and fan caps: 4 n triangles
Triangle_mesh fan_cylinder(int n) {
  Triangle_mesh mesh;
  mesh.vertices = {{0, 0, 0}, {0, 0, 1}};
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / n;
    mesh.vertices.push_back({std::cos(angle), std::sin(angle), 0.0});
    mesh.vertices.push_back({std::cos(angle), std::sin(angle), 1.0});
  }
  auto bottom = [&](int i) { return static_cast<std::uint32_t>(2 + 2 * (i % n)); };
  auto top = [&](int i) { return static_cast<std::uint32_t>(3 + 2 * (i % n)); };
  for (int i = 0; i < n; ++i) {
    mesh.triangles.push_back({0, bottom(i + 1), bottom(i)});
    mesh.triangles.push_back({1, top(i), top(i + 1)});
    mesh.triangles.push_back({bottom(i), bottom(i + 1), top(i + 1)});
    mesh.triangles.push_back({bottom(i), top(i + 1), top(i)});
  }
  return mesh;
}

/// appends `other` to `mesh` (no shared vertices)
void append(Triangle_mesh& mesh, const Triangle_mesh& other) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const Mesh_triangle& t : other.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

/// appends the triangle with corners `a`, `b`, `c` (new vertices)
void append_triangle(Triangle_mesh& mesh, const Vector3& a, const Vector3& b, const Vector3& c) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), {a, b, c});
  mesh.triangles.push_back({base, base + 1, base + 2});
}

/// returns `has_self_intersections(mesh)` and prints how long it took (wall and CPU time:
/// the machine is shared)
bool timed_check(const Triangle_mesh& mesh, const std::string& name) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const bool result = has_self_intersections(mesh);
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ measured ] " << name << ": " << mesh.size() << " triangles, " << seconds << " s wall, " << cpu
            << " s CPU\n";
  return result;
}

TEST(MeshSelfIntersection, FanCylinderAndFlatFanAreCheckedWithoutPairingTheirFans) {
  // issue 11: 26 s and 50 s with CGAL's does_self_intersect
  EXPECT_FALSE(timed_check(fan_cylinder(10000), "cylinder with 10 000-segment fan caps"));
  EXPECT_FALSE(timed_check(flat_fan(20000), "flat 20 000-triangle fan"));
  // the same cylinder tilted: its long side triangles are not along the axes
  Triangle_mesh tilted = fan_cylinder(10000);
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.3, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  for (Vector3& p : tilted.vertices) p = rotation * p;
  EXPECT_FALSE(timed_check(tilted, "tilted cylinder with 10 000-segment fan caps"));
  // and through prepare_mesh, which reports it
  const Loaded_mesh cylinder = prepare_mesh(fan_cylinder(10000), {}, "fan cylinder");
  EXPECT_EQ(cylinder.report.self_intersecting, std::optional<bool>(false));
  EXPECT_TRUE(cylinder.report.closed);
  EXPECT_NEAR(cylinder.volume, std::numbers::pi, 1e-6);
}

TEST(MeshSelfIntersection, FoldedFanTrianglesAreFound) {
  const int n = 4000;
  // a triangle on the hub whose far edge dips through the fan: shares only the hub
  Triangle_mesh dipping = flat_fan(n);
  const double a1 = 0.3, a2 = 0.35;
  dipping.vertices.push_back({0.5 * std::cos(a1), 0.5 * std::sin(a1), 0.1});
  dipping.vertices.push_back({0.5 * std::cos(a2), 0.5 * std::sin(a2), -0.1});
  const auto last = static_cast<std::uint32_t>(dipping.vertices.size());
  dipping.triangles.push_back({0, last - 2, last - 1});
  EXPECT_TRUE(timed_check(dipping, "fan with a triangle dipping through it"));

  // a rim vertex moved past its neighbours: its two triangles fold over the next ones
  Triangle_mesh folded = flat_fan(n);
  const double angle = 2.0 * std::numbers::pi * 13.0 / n;
  folded.vertices[10] = {std::cos(angle), std::sin(angle), 0.0};
  EXPECT_TRUE(timed_check(folded, "fan with a folded triangle"));

  // the same rim vertex lifted out of the plane only: a cone-like dent, no fold
  Triangle_mesh lifted = flat_fan(n);
  lifted.vertices[10].z() = 0.01;
  EXPECT_FALSE(timed_check(lifted, "fan with a lifted rim vertex"));

  // a fold on the far side, folded over its neighbour through a shared edge
  Triangle_mesh doubled = flat_fan(n);
  doubled.triangles.push_back({0, 20, 22});  // covers triangles 19 and 20: coplanar, same side
  EXPECT_TRUE(timed_check(doubled, "fan with a doubled triangle"));
}

TEST(MeshSelfIntersection, CrossingTrianglesFarApartInIndexAreFound) {
  // a spike through a sphere, added after its 20 480 triangles, crossing triangle 0
  Triangle_mesh sphere = icosphere(5, 1.0);
  EXPECT_FALSE(timed_check(sphere, "icosphere"));
  const auto [a, b, c] = sphere.corners(0);
  const Vector3 centre = (a + b + c) / 3.0, normal = triangle_normal(sphere, 0).normalized();
  append_triangle(sphere, centre - 0.1 * normal, centre + 0.1 * normal, centre + 0.1 * normal + 0.001 * (b - a));
  EXPECT_TRUE(timed_check(sphere, "icosphere with a spike"));

  // a small triangle through a fan near its hub, not touching the hub: no shared vertex
  Triangle_mesh fan = flat_fan(4000);
  append_triangle(fan, {0.01, 0.001, -0.5}, {0.01, 0.001, 0.5}, {0.02, -0.003, 0.5});
  EXPECT_TRUE(timed_check(fan, "fan pierced near its hub"));
  // the same triangle beside the fan's disc
  Triangle_mesh beside = flat_fan(4000);
  append_triangle(beside, {1.01, 0.001, -0.5}, {1.01, 0.001, 0.5}, {1.02, -0.003, 0.5});
  EXPECT_FALSE(timed_check(beside, "fan with a triangle beside it"));
}

TEST(MeshSelfIntersection, FansCrossingFansAreFound) {
  // two discs with their own hubs in perpendicular planes: they cross along a chord
  Triangle_mesh crossing = flat_fan(3000);
  append(crossing, flat_fan(3000, {0, 0, 0.5}, Vector3::UnitY(), Vector3::UnitZ()));
  EXPECT_TRUE(timed_check(crossing, "two crossing fans"));
  Triangle_mesh apart = flat_fan(3000);
  append(apart, flat_fan(3000, {0, 0, 2.0}, Vector3::UnitY(), Vector3::UnitZ()));
  EXPECT_FALSE(timed_check(apart, "two fans apart"));
  // many hubs (every group number bit is used): a stack of parallel fans, then one that
  // crosses the third of them
  Triangle_mesh stack;
  for (int k = 0; k < 9; ++k) append(stack, flat_fan(200, {0, 0, 0.1 * k}));
  EXPECT_FALSE(timed_check(stack, "nine parallel fans"));
  append(stack,
         flat_fan(200, {0, 0.5, 0.2}, Vector3::UnitX(), (Vector3::UnitY() + 0.001 * Vector3::UnitZ()).normalized()));
  EXPECT_TRUE(timed_check(stack, "nine parallel fans and a tilted one"));
}

TEST(MeshSelfIntersection, ZeroAreaTrianglesCountAsIntersections) {
  // CGAL's convention, kept from before
  Triangle_mesh mesh = testing::box(1.0, 1.0, 1.0);
  EXPECT_FALSE(has_self_intersections(mesh));
  mesh.vertices.push_back({0.5, 0.0, 0.0});
  mesh.triangles.push_back({0, 8, 1});
  EXPECT_TRUE(has_self_intersections(mesh));
}

TEST(MeshSelfIntersection, TouchingAtCoincidentVerticesIsNotAnIntersection) {
  // two cubes meeting at one corner given twice (two vertex indices, one position)
  Triangle_mesh corner = testing::box(1.0, 1.0, 1.0);
  Triangle_mesh second = testing::box(1.0, 1.0, 1.0);
  for (Vector3& p : second.vertices) p += Vector3(1.0, 1.0, 1.0);
  append(corner, second);
  EXPECT_FALSE(has_self_intersections(corner));
  // the second cube moved a little into the first
  for (std::size_t i = 8; i < corner.vertices.size(); ++i) corner.vertices[i] -= Vector3(0.01, 0.01, 0.01);
  EXPECT_TRUE(has_self_intersections(corner));
}

// ---------------------------------------------------------------------------------------
// against CGAL's does_self_intersect on random polygon meshes

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Surface_mesh = CGAL::Surface_mesh<Kernel::Point_3>;

bool cgal_does_self_intersect(const Triangle_mesh& mesh) {
  std::vector<Kernel::Point_3> points;
  for (const Vector3& p : mesh.vertices) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::array<std::size_t, 3>> polygons;
  for (const Mesh_triangle& t : mesh.triangles) polygons.push_back({t[0], t[1], t[2]});
  Surface_mesh sm;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, sm);
  EXPECT_EQ(sm.number_of_faces(), mesh.size());
  return CGAL::Polygon_mesh_processing::does_self_intersect(sm);
}

TEST(MeshSelfIntersection, AgreesWithCgalOnRandomFansConesAndCylinders) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int intersecting = 0, clean = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int n = 30 + static_cast<int>(unit(random) * 40);  // hubs of degree 30 to 70
    Triangle_mesh mesh = trial % 3 == 2 ? fan_cylinder(n) : flat_fan(n);
    if (trial % 3 == 1) mesh.vertices[0].z() = 0.3 + unit(random);  // a cone
    // jitter every rim vertex a little, and fold a few: an angle moved by up to 3 segments,
    // a height by up to 0.3
    for (std::size_t i = 1; i < mesh.vertices.size(); ++i) {
      Vector3& p = mesh.vertices[i];
      if (p.x() == 0.0 && p.y() == 0.0) continue;  // a cylinder's hub
      double angle = std::atan2(p.y(), p.x());
      const bool fold = unit(random) < 0.02;
      angle += (fold ? 3.0 * (2.0 * unit(random) - 1.0) : 0.2 * (unit(random) - 0.5)) * 2.0 * std::numbers::pi / n;
      const double radius = 1.0 + 0.05 * (unit(random) - 0.5);
      p = {radius * std::cos(angle), radius * std::sin(angle), p.z() + (fold ? 0.3 : 0.01) * (unit(random) - 0.5)};
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    const bool expected = cgal_does_self_intersect(mesh);
    EXPECT_EQ(has_self_intersections(mesh), expected);
    (expected ? intersecting : clean)++;
  }
  // both answers were exercised
  EXPECT_GT(intersecting, 10);
  EXPECT_GT(clean, 10);
}

TEST(MeshSelfIntersection, AgreesWithCgalOnPerturbedSpheres) {
  std::mt19937_64 random(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  int intersecting = 0, clean = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Triangle_mesh mesh = icosphere(2, 1.0);
    const double jitter = trial < 15 ? 0.01 : 0.15;  // the large jitter makes folds
    for (Vector3& p : mesh.vertices) p += jitter * Vector3(normal(random), normal(random), normal(random));
    SCOPED_TRACE("trial " + std::to_string(trial));
    const bool expected = cgal_does_self_intersect(mesh);
    EXPECT_EQ(has_self_intersections(mesh), expected);
    (expected ? intersecting : clean)++;
  }
  EXPECT_GT(intersecting, 3);
  EXPECT_GT(clean, 3);
}

}  // namespace
}  // namespace poinsot
