// Ray_scene: Embree and CGAL AABB_tree backends agree on hits, normals, all-hits, occlusion
// and closest points; packets equal single rays; concurrent tracing is safe (issue 5).

#include "support/test_meshes.h"

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/ray_scene.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

namespace poinsot {
namespace {

using testing::unit_cube;

/// reads a triangle/quad OFF file (the shipped assimp test models), fanning polygons
Triangle_mesh read_off(const std::string& path) {
  std::ifstream in(path);
  std::string magic;
  in >> magic;
  std::size_t vertices = 0, faces = 0, edges = 0;
  in >> vertices >> faces >> edges;
  Triangle_mesh mesh;
  for (std::size_t i = 0; i < vertices; ++i) {
    Vector3 p;
    in >> p.x() >> p.y() >> p.z();
    mesh.vertices.push_back(p);
  }
  for (std::size_t f = 0; f < faces; ++f) {
    std::size_t n = 0;
    in >> n;
    std::vector<std::uint32_t> polygon(n);
    for (auto& index : polygon) in >> index;
    for (std::size_t k = 1; k + 1 < n; ++k) mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
  }
  return mesh;
}

Ray_scene scene_of(const Triangle_mesh& mesh, Ray_backend backend) {
  Ray_scene scene(backend);
  scene.add_mesh(mesh);
  scene.commit();
  return scene;
}

/// random rays from a sphere around the box, aimed at random points in the box
std::vector<Ray> random_rays(const Box_3& box, std::size_t count, unsigned seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  const Vector3 centre = 0.5 * (box.min + box.max);
  const double radius = box.diagonal();
  std::vector<Ray> rays;
  for (std::size_t i = 0; i < count; ++i) {
    Vector3 on_sphere(normal(generator), normal(generator), normal(generator));
    Vector3 target = box.min + Vector3(unit(generator), unit(generator), unit(generator)).cwiseProduct(box.max - box.min);
    Ray ray;
    ray.origin = centre + radius * on_sphere.normalized();
    ray.direction = target - ray.origin;
    rays.push_back(ray);
  }
  return rays;
}

TEST(RayScene, CubeHitPointNormalAndTriangle) {
  for (Ray_backend backend : {Ray_backend::embree, Ray_backend::aabb_tree}) {
    const Ray_scene scene = scene_of(unit_cube(), backend);
    Ray ray;
    ray.origin = {0.25, 0.5, 3.0};
    ray.direction = {0.0, 0.0, -2.0};
    const std::optional<Ray_hit> hit = scene.first_hit(ray);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 1.0, 1e-6);
    EXPECT_NEAR((hit->point - Vector3(0.25, 0.5, 1.0)).norm(), 0.0, 1e-6);
    EXPECT_NEAR((hit->normal - Vector3(0, 0, 1)).norm(), 0.0, 1e-6);
    EXPECT_NEAR((hit->inward_normal() - Vector3(0, 0, -1)).norm(), 0.0, 1e-6);
    EXPECT_TRUE(hit->triangle == 2 || hit->triangle == 3);
    ray.t_far = 0.9;
    EXPECT_FALSE(scene.first_hit(ray));
    EXPECT_FALSE(scene.occluded(ray));
    ray.t_far = 1.1;
    EXPECT_TRUE(scene.occluded(ray));
    ray.direction = {0.0, 0.0, 1.0};
    EXPECT_FALSE(scene.first_hit(ray));
  }
}

TEST(RayScene, RaysThroughEdgesAndVerticesCrossTwice) {
  // rays aimed exactly at a cube edge (shared by two triangles), a face diagonal and a vertex
  const std::vector<Ray> rays = {{{0.5, -1.0, 0.5}, {0.0, 1.0, 0.0}},   // face centre, on the diagonal of two triangles
                                 {{0.3, -1.0, 0.3}, {0.0, 1.0, 0.0}},   // on the triangle diagonal of face y = 0
                                 {{-1.0, -1.0, 0.5}, {1.0, 1.0, 0.0}},  // through the vertical edges x = y = 0 and x = y = 1
                                 {{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}}};  // through vertices 0 and 6
  for (Ray_backend backend : {Ray_backend::embree, Ray_backend::aabb_tree}) {
    const Ray_scene scene = scene_of(unit_cube(), backend);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const std::vector<Ray_hit> hits = scene.all_hits(rays[i]);
      EXPECT_EQ(hits.size(), 2u) << "ray " << i << " backend " << static_cast<int>(backend);
      if (hits.size() == 2) { EXPECT_LT(hits[0].t, hits[1].t); }
    }
  }
}

class Shipped_mesh : public ::testing::TestWithParam<std::string> {};

TEST_P(Shipped_mesh, EmbreeAndAabbTreeAgreeOnRandomRays) {
  const Triangle_mesh mesh = read_off(GetParam());
  ASSERT_GT(mesh.size(), 0u);
  const Ray_scene embree = scene_of(mesh, Ray_backend::embree);
  const Ray_scene aabb = scene_of(mesh, Ray_backend::aabb_tree);
  const Box_3 box = bounding_box(mesh);
  const double size = box.diagonal();
  const std::vector<Ray> rays = random_rays(box, 3000, 7);
  std::vector<std::optional<Ray_hit>> packet(rays.size());
  embree.first_hits(rays, packet);
  std::size_t hits = 0, agree = 0, normals_agree = 0, crossing_counts_agree = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto a = embree.first_hit(rays[i]);
    const auto b = aabb.first_hit(rays[i]);
    // packets return exactly what single rays return
    ASSERT_EQ(a.has_value(), packet[i].has_value()) << i;
    if (a) {
      EXPECT_EQ(a->t, packet[i]->t);
      EXPECT_EQ(a->triangle, packet[i]->triangle);
    }
    if (a.has_value() != b.has_value()) continue;
    ++agree;
    if (!a) continue;
    ++hits;
    // same point to float precision, normals of the same (or a coplanar) triangle
    const double length = rays[i].direction.norm();
    if (std::abs(a->t - b->t) * length < 1e-5 * size) {
      if (a->normal.dot(b->normal) > 1.0 - 1e-6) ++normals_agree;
    }
    crossing_counts_agree += embree.all_hits(rays[i]).size() == aabb.all_hits(rays[i]).size();
  }
  EXPECT_GT(hits, rays.size() / 4);
  // float (Embree) and double (CGAL) traversal may differ on rays grazing an edge
  EXPECT_GE(agree, rays.size() - rays.size() / 200);
  EXPECT_GE(normals_agree, hits - hits / 100);
  EXPECT_GE(crossing_counts_agree, hits - hits / 50);
}

TEST_P(Shipped_mesh, ClosestPointsAgree) {
  const Triangle_mesh mesh = read_off(GetParam());
  const Ray_scene embree = scene_of(mesh, Ray_backend::embree);
  const Ray_scene aabb = scene_of(mesh, Ray_backend::aabb_tree);
  const Box_3 box = bounding_box(mesh);
  std::mt19937_64 generator(3);
  std::uniform_real_distribution<double> unit(-0.2, 1.2);
  for (int i = 0; i < 300; ++i) {
    const Vector3 q = box.min + Vector3(unit(generator), unit(generator), unit(generator)).cwiseProduct(box.max - box.min);
    const auto a = embree.closest_point(q);
    const auto b = aabb.closest_point(q);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->distance, b->distance, 1e-9 * box.diagonal()) << i;
  }
  EXPECT_FALSE(embree.closest_point(box.max + Vector3::Constant(box.diagonal()), 1e-3 * box.diagonal()));
}

INSTANTIATE_TEST_SUITE_P(AssimpTestModels, Shipped_mesh,
                         ::testing::Values("/usr/share/assimp/models/OFF/Wuson.off",
                                           "/usr/share/assimp/models/OFF/Cube.off"));

TEST(RayScene, ConcurrentTracingGivesTheSameHits) {
  const Triangle_mesh mesh = read_off("/usr/share/assimp/models/OFF/Wuson.off");
  const Ray_scene scene = scene_of(mesh, Ray_backend::embree);
  const std::vector<Ray> rays = random_rays(bounding_box(mesh), 20000, 11);
  std::vector<double> serial(rays.size()), parallel(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) serial[i] = scene.first_hit(rays[i]) ? scene.first_hit(rays[i])->t : -1.0;
  std::vector<std::thread> threads;
  for (int w = 0; w < 2; ++w)
    threads.emplace_back([&, w] {
      for (std::size_t i = w; i < rays.size(); i += 2) {
        const auto hit = scene.first_hit(rays[i]);
        parallel[i] = hit ? hit->t : -1.0;
      }
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(serial, parallel);
  // the raw baseline sees the same distances
  std::vector<double> raw(rays.size());
  scene.raw_first_hit_distances(rays, raw);
  for (std::size_t i = 0; i < rays.size(); ++i) EXPECT_EQ(raw[i], serial[i] < 0 ? INFINITY : serial[i]);
}

TEST(RayScene, MultipleGeometriesKeepTheirIds) {
  Triangle_mesh second = unit_cube();
  for (Vector3& p : second.vertices) p += Vector3(3.0, 0.0, 0.0);
  for (Ray_backend backend : {Ray_backend::embree, Ray_backend::aabb_tree}) {
    Ray_scene scene(backend);
    EXPECT_EQ(scene.add_mesh(unit_cube()), 0u);
    EXPECT_EQ(scene.add_mesh(second), 1u);
    scene.commit();
    const std::vector<Ray_hit> hits = scene.all_hits({{-1.0, 0.5, 0.5}, {1.0, 0.0, 0.0}});
    ASSERT_EQ(hits.size(), 4u);
    EXPECT_EQ(hits[0].geometry, 0u);
    EXPECT_EQ(hits[3].geometry, 1u);
    EXPECT_NEAR(hits[2].t, 4.0, 1e-6);
    EXPECT_LT(hits[0].normal.x(), -0.999);  // entering: outward normal faces the ray
    EXPECT_GT(hits[1].normal.x(), 0.999);
  }
}

TEST(RayScene, BadMeshesAreErrors) {
  Ray_scene scene;
  EXPECT_THROW(scene.commit(), Error);
  Triangle_mesh bad = unit_cube();
  bad.triangles.push_back({0, 1, 99});
  EXPECT_THROW(scene.add_mesh(bad), Error);
  bad = unit_cube();
  bad.vertices[3].x() = NAN;
  EXPECT_THROW(scene.add_mesh(bad), Error);
  EXPECT_THROW(scene.add_mesh(Triangle_mesh{}), Error);
  scene.add_mesh(unit_cube());
  scene.commit();
  EXPECT_THROW(scene.add_mesh(unit_cube()), Error);
}

}  // namespace
}  // namespace poinsot
