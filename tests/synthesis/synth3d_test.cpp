// Spatial synthesis over mesh surfaces (synthesis/synth3d.h): contacts on the surface with
// inward normals, verdicts re-checked by every spatial method, known references (a cube's
// 7-contact fixture, the regular tetrahedron on a sphere), impossible problems with their
// proof, constraints respected, reproducibility across thread counts, annealing against
// random search at equal evaluations.

#include "support/test_meshes.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/ray_scene.h>
#include <poinsot/io/mesh_io.h>
#include <poinsot/synthesis/synth3d.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace poinsot {
namespace {

struct Part {
  Triangle_mesh mesh;
  Vector3 origin;
  double r_max;
};

Part part(Triangle_mesh mesh) {
  const Mesh_properties properties = mesh_properties(mesh);
  const Vector3 origin = properties.volume_centroid;
  const double r_max = max_distance_from(mesh, origin);
  return {std::move(mesh), origin, r_max};
}

/// a short schedule for tests: 40 steps, stagnation after 15
Spatial_synthesis_options quick(int contacts, double mu) {
  Spatial_synthesis_options options;
  options.contacts = contacts;
  options.mu = mu;
  options.schedule.temperature_steps = 40;
  options.schedule.stagnation_steps = 15;
  return options;
}

void expect_valid_layout(const Mesh_surface& surface, const Spatial_layout& layout) {
  const Triangle_mesh& mesh = surface.mesh();
  ASSERT_EQ(layout.contacts.size(), layout.grasp.contacts.size());
  for (std::size_t i = 0; i < layout.contacts.size(); ++i) {
    const Surface_location& at = layout.contacts[i].location;
    const auto [a, b, c] = mesh.corners(at.where.triangle);
    // on its triangle (barycentric, inside) up to rounding
    const Vector3 point = (1 - at.where.u - at.where.v) * a + at.where.u * b + at.where.v * c;
    EXPECT_LT((point - at.point).norm(), 1e-12 * surface.diagonal());
    EXPECT_GE(at.where.u, 0.0);
    EXPECT_GE(at.where.v, 0.0);
    EXPECT_LE(at.where.u + at.where.v, 1.0 + 1e-15);
    // the grasp's contact is that point with the inward unit normal
    EXPECT_EQ(layout.grasp.contacts[i].point, at.point);
    EXPECT_EQ(layout.grasp.contacts[i].normal, at.normal);
    EXPECT_NEAR(at.normal.norm(), 1.0, 1e-12);
    if (surface.normals() == Surface_normals::flat) {
      EXPECT_LT((at.normal + triangle_normal(mesh, at.where.triangle).normalized()).norm(), 1e-12);
    }
  }
  // the canonical order, and every method's verdict agrees with the exact FC_Test_1
  EXPECT_EQ(canonical_contact_permutation(layout.grasp.contacts), (std::vector<std::size_t>{[&] {
              std::vector<std::size_t> identity(layout.grasp.contacts.size());
              for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = i;
              return identity;
            }()}));
  EXPECT_TRUE(layout.fc1.force_closure());
  EXPECT_TRUE(layout.fc1.exact);
  EXPECT_TRUE(layout.fc2.force_closure());
  EXPECT_TRUE(layout.ray_shooting.force_closure());
  EXPECT_TRUE(layout.hull.force_closure());
  Spatial_checker fresh;
  EXPECT_TRUE(fresh.fc1(layout.grasp).force_closure());
}

TEST(Synth3d, CubeFixtureOfSevenFrictionlessContactsIsFormClosure) {
  const Part cube = part(testing::unit_cube());
  const Mesh_surface surface(cube.mesh);
  Spatial_synthesis_options options = quick(7, 0.0);
  options.fixture = true;
  options.objective = Spatial_objective::d_optimal;
  options.top = 3;
  const Spatial_synthesis_result result = synthesise_spatial(surface, cube.origin, cube.r_max, options);
  ASSERT_TRUE(result.feasible) << result.reason;
  ASSERT_TRUE(result.surface_conditioning);
  EXPECT_GT(*result.surface_conditioning, 0.5);
  for (const Spatial_layout& layout : result.layouts) {
    expect_valid_layout(surface, layout);
    ASSERT_TRUE(layout.locating);
    EXPECT_EQ(layout.locating->rank, 6);
    EXPECT_GT(layout.locating->det_gtg, 0.0);
    EXPECT_EQ(layout.objective, layout.locating->det_gtg);
    EXPECT_EQ(std::count_if(layout.contacts.begin(), layout.contacts.end(),
                            [](const Layout_contact& c) { return c.role == Contact_role::locator; }),
              6);
    for (const Contact_3& c : layout.grasp.contacts) EXPECT_EQ(c.mu, 0.0);
    // away from the cube's edges (the default margin: 1 % of the diagonal)
    for (const Contact_3& c : layout.grasp.contacts) {
      int on_boundary = 0;
      for (int k = 0; k < 3; ++k)
        on_boundary += c.point[k] < 0.01 * std::sqrt(3.0) || c.point[k] > 1 - 0.01 * std::sqrt(3.0);
      EXPECT_EQ(on_boundary, 1) << c.point.transpose();
    }
  }
  // best first
  for (std::size_t k = 1; k < result.layouts.size(); ++k)
    EXPECT_GE(result.layouts[k - 1].objective, result.layouts[k].objective);
}

TEST(Synth3d, SphereFixtureIsProvenImpossible) {
  const Part sphere = part(icosphere(3, 1.0, Vector3(0.2, 0.3, 0.4)));
  const Mesh_surface surface(sphere.mesh, Surface_normals::interpolated);
  Spatial_synthesis_options options = quick(7, 0.0);
  options.fixture = true;
  options.objective = Spatial_objective::d_optimal;
  const Spatial_synthesis_result result = synthesise_spatial(surface, sphere.origin, sphere.r_max, options);
  EXPECT_FALSE(result.feasible);
  EXPECT_TRUE(result.proven_impossible);
  EXPECT_EQ(result.evaluations, 0);
  EXPECT_NE(result.reason.find("rank at most 3"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("passes through the point (0.2, 0.3, 0.4)"), std::string::npos) << result.reason;
  const Surface_locating_rank rank = surface_locating_rank(surface, sphere.origin, sphere.r_max);
  EXPECT_EQ(rank.rank, 3);
  // the flat-faceted polyhedron is not a sphere: its facets give the rows full rank
  const Mesh_surface flat(sphere.mesh);
  EXPECT_EQ(surface_locating_rank(flat, sphere.origin, sphere.r_max).rank, 6);
}

/// an open tube of axis z: `rings` rings of `segments` vertices from z = 0 to z = height,
/// every quad split along the same diagonal, outward triangles
Triangle_mesh tube(double radius, double height, int segments, int rings) {
  Triangle_mesh mesh;
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      const double angle = 2.0 * M_PI * k / segments;
      mesh.vertices.emplace_back(radius * std::cos(angle), radius * std::sin(angle), height * r / (rings - 1));
    }
  const auto n = static_cast<std::uint32_t>(segments);
  for (std::uint32_t r = 0; r + 1 < static_cast<std::uint32_t>(rings); ++r)
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t a = r * n + k, b = r * n + (k + 1) % n;
      mesh.triangles.push_back({a, b, b + n});
      mesh.triangles.push_back({a, b + n, a + n});
    }
  return mesh;
}

TEST(Synth3d, SurfaceOfRevolutionLeavesTheRotationAboutItsAxisFree) {
  // the middle strips of a 48-sided tube: every normal is horizontal, so the translation
  // along the axis is free (flat normals: rank 5); with interpolated normals the vertex
  // normals there are radial, every normal meets the axis, and the rotation about it is free
  // as well (rank 4)
  const Triangle_mesh mesh = tube(1.0, 4.0, 48, 5);
  const Vector3 origin(0, 0, 2);
  const double r_max = max_distance_from(mesh, origin);
  const Mesh_surface surface(mesh, Surface_normals::interpolated);
  std::vector<std::uint32_t> middle;
  for (std::uint32_t t = 0; t < mesh.size(); ++t) {
    const auto corners = mesh.corners(t);
    if (std::all_of(corners.begin(), corners.end(), [](const Vector3& p) { return p.z() > 0.5 && p.z() < 3.5; }))
      middle.push_back(t);
  }
  ASSERT_EQ(middle.size(), 4u * 48u);
  const Surface_locating_rank rank = surface_locating_rank(surface, origin, r_max, middle);
  EXPECT_EQ(rank.rank, 4);
  EXPECT_NE(rank.free_motion.find("rotation about the axis through (0, 0, 2)"), std::string::npos) << rank.free_motion;
  EXPECT_NE(rank.free_motion.find("along (0, 0, "), std::string::npos) << rank.free_motion;
  Spatial_synthesis_options options = quick(8, 0.0);
  options.fixture = true;
  options.constraints.triangles = middle;
  const Spatial_synthesis_result result = synthesise_spatial(surface, origin, r_max, options);
  EXPECT_TRUE(result.proven_impossible) << result.reason;
  EXPECT_NE(result.reason.find("rank at most 4"), std::string::npos) << result.reason;
  // with flat normals the facets' tilts resist the rotation: only the translation is free
  const Mesh_surface flat(mesh);
  const Surface_locating_rank faceted = surface_locating_rank(flat, origin, r_max, middle);
  EXPECT_EQ(faceted.rank, 5);
  EXPECT_NE(faceted.free_motion.find("translation along (0, 0, "), std::string::npos) << faceted.free_motion;
}

TEST(Synth3d, TooFewContactsAreProvenImpossible) {
  const Part cube = part(testing::unit_cube());
  const Mesh_surface surface(cube.mesh);
  Spatial_synthesis_options fixture = quick(6, 0.0);
  fixture.fixture = true;
  fixture.clamps = 0;
  const Spatial_synthesis_result six = synthesise_spatial(surface, cube.origin, cube.r_max, fixture);
  EXPECT_TRUE(six.proven_impossible);
  EXPECT_NE(six.reason.find("at least 7 frictionless contacts"), std::string::npos) << six.reason;
  const Spatial_synthesis_result pinch = synthesise_spatial(surface, cube.origin, cube.r_max, quick(2, 0.5));
  EXPECT_TRUE(pinch.proven_impossible);
  EXPECT_NE(pinch.reason.find("two hard contacts"), std::string::npos) << pinch.reason;
  // two soft contacts can: an antipodal pinch
  Spatial_synthesis_options soft = quick(2, 0.5);
  soft.model = Contact_model::soft;
  soft.torsion = 0.05;
  const Spatial_synthesis_result soft_pinch = synthesise_spatial(surface, cube.origin, cube.r_max, soft);
  ASSERT_TRUE(soft_pinch.feasible) << soft_pinch.reason;
  for (const Contact_3& c : soft_pinch.layouts.front().grasp.contacts) EXPECT_EQ(c.model, Contact_model::soft);
  expect_valid_layout(surface, soft_pinch.layouts.front());
}

TEST(Synth3d, SphereRBallMatchesTheRegularTetrahedron) {
  const Part sphere = part(icosphere(3, 1.0));
  const Mesh_surface surface(sphere.mesh);
  // the reference: contacts at the vertices of a regular tetrahedron, projected on the mesh
  const std::vector<Vector3> tetrahedron = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  std::vector<Contact_3> reference;
  for (const Vector3& corner : tetrahedron) {
    const Surface_location at = surface.closest(corner.normalized(), 0.5, surface.at({0, 0.3, 0.3}));
    reference.push_back({at.point, at.normal, 0.5});
  }
  Spatial_options hull_options;
  hull_options.compute_linf = false;
  Spatial_checker checker(hull_options);
  const Verdict tetrahedral = checker.hull(make_grasp(reference, sphere.origin, sphere.r_max));
  ASSERT_TRUE(tetrahedral.force_closure());
  const double expected = *tetrahedral.quality.r_ball_l1;
  Spatial_synthesis_options options = quick(4, 0.5);
  options.objective = Spatial_objective::r_ball;
  options.schedule.temperature_steps = 60;
  const Spatial_synthesis_result result = synthesise_spatial(surface, sphere.origin, sphere.r_max, options);
  ASSERT_TRUE(result.feasible) << result.reason;
  expect_valid_layout(surface, result.layouts.front());
  const double found = result.layouts.front().objective;
  EXPECT_EQ(found, *result.layouts.front().hull.quality.r_ball_l1);
  // the final Qhull pattern search starts from the annealed layout and never loses
  ASSERT_TRUE(result.layouts.front().annealed_objective);
  EXPECT_GE(found, *result.layouts.front().annealed_objective);
  EXPECT_GT(result.layouts.front().polish_evaluations, 1);
  EXPECT_LE(result.layouts.front().polish_evaluations, options.polish_evaluations);
  // within 2 % of the tetrahedron or above it (measured without the final search: 2 to 7 %
  // below it, the annealing scoring an upper bound of r_ball; see synth3d.h)
  EXPECT_GT(found, 0.98 * expected) << "found " << found << ", tetrahedron " << expected;
  std::printf("sphere, 4 hard contacts, mu 0.5: annealed r_ball %.5f, after the final search %.5f (%d Qhull calls), "
              "regular tetrahedron %.5f (%+.1f %%)\n",
              *result.layouts.front().annealed_objective, found, result.layouts.front().polish_evaluations, expected,
              100.0 * (found / expected - 1.0));
}

std::vector<std::vector<Vector3>> points_of(const Spatial_synthesis_result& result) {
  std::vector<std::vector<Vector3>> all;
  for (const Spatial_layout& layout : result.layouts) {
    std::vector<Vector3> points;
    for (const Layout_contact& c : layout.contacts) points.push_back(c.location.point);
    all.push_back(points);
  }
  return all;
}

TEST(Synth3d, SameSeedSameLayoutsOnAnyThreadCount) {
  const Part box = part(testing::box(2.0, 1.0, 0.5));
  const Mesh_surface surface(box.mesh);
  Spatial_synthesis_options options = quick(4, 0.4);
  options.top = 3;
  options.seed = 99;
  options.threads = 1;
  const Spatial_synthesis_result one = synthesise_spatial(surface, box.origin, box.r_max, options);
  options.threads = 2;
  const Spatial_synthesis_result two = synthesise_spatial(surface, box.origin, box.r_max, options);
  options.threads = 3;
  const Spatial_synthesis_result three = synthesise_spatial(surface, box.origin, box.r_max, options);
  ASSERT_TRUE(one.feasible);
  EXPECT_EQ(points_of(one), points_of(two));
  EXPECT_EQ(points_of(one), points_of(three));
  EXPECT_EQ(one.evaluations, two.evaluations);
  for (std::size_t k = 0; k < one.layouts.size(); ++k) EXPECT_EQ(one.layouts[k].objective, two.layouts[k].objective);
  // a different seed searches differently
  options.seed = 100;
  EXPECT_NE(points_of(synthesise_spatial(surface, box.origin, box.r_max, options)), points_of(one));
  // top-k layouts are pairwise distinct
  for (std::size_t a = 0; a < one.layouts.size(); ++a)
    for (std::size_t b = a + 1; b < one.layouts.size(); ++b)
      EXPECT_GE(hausdorff_distance(points_of(one)[a], points_of(one)[b]), one.distinct_distance);
}

TEST(Synth3d, SpacingRegionAndSupportAreRespected) {
  const Part cube = part(testing::unit_cube());
  const Mesh_surface surface(cube.mesh);
  Spatial_synthesis_options options = quick(4, 0.5);
  options.top = 3;
  options.constraints.min_spacing = 0.6;
  options.constraints.boxes.push_back({Vector3(0.3, -1, -1), Vector3(2, 2, 2)});
  options.constraints.support = Support_plane{Vector3::Zero(), Vector3::UnitZ()};
  options.constraints.min_support_distance = 0.2;
  const Spatial_synthesis_result result = synthesise_spatial(surface, cube.origin, cube.r_max, options);
  ASSERT_TRUE(result.feasible) << result.reason;
  for (const Spatial_layout& layout : result.layouts) {
    expect_valid_layout(surface, layout);
    for (std::size_t i = 0; i < layout.grasp.contacts.size(); ++i) {
      const Vector3& p = layout.grasp.contacts[i].point;
      EXPECT_GE(p.x(), 0.3);
      EXPECT_GE(p.z(), 0.2);
      for (std::size_t j = i + 1; j < layout.grasp.contacts.size(); ++j)
        EXPECT_GE((p - layout.grasp.contacts[j].point).norm(), 0.6);
    }
  }
  // a normal cone: only faces whose outward normal is within 10 degrees of +-x or +-y
  Spatial_synthesis_options sides = quick(4, 0.5);
  for (const Vector3& d : {Vector3(1, 0, 0), Vector3(-1, 0, 0), Vector3(0, 1, 0), Vector3(0, -1, 0)})
    sides.constraints.normal_cones.push_back({d, 10.0 * M_PI / 180.0});
  const Spatial_synthesis_result around = synthesise_spatial(surface, cube.origin, cube.r_max, sides);
  ASSERT_TRUE(around.feasible) << around.reason;
  for (const Contact_3& c : around.layouts.front().grasp.contacts) EXPECT_NEAR(c.normal.z(), 0.0, 1e-12);
}

TEST(Synth3d, ReachRaysMissTheObstacle) {
  // a plate just beyond the face x = 1: no contact there may be reached along its normal
  const Part cube = part(testing::unit_cube());
  const Mesh_surface surface(cube.mesh);
  const Triangle_mesh plate = testing::box_between(Vector3(1.05, -1, -1), Vector3(1.3, 2, 2));
  Spatial_synthesis_options options = quick(4, 0.5);
  options.top = 4;
  options.constraints.reach = 0.2;
  options.constraints.obstacles.push_back(plate);
  const Spatial_synthesis_result result = synthesise_spatial(surface, cube.origin, cube.r_max, options);
  ASSERT_TRUE(result.feasible) << result.reason;
  Ray_scene scene;
  scene.add_mesh(cube.mesh);
  scene.add_mesh(plate);
  scene.commit();
  for (const Spatial_layout& layout : result.layouts)
    for (const Contact_3& c : layout.grasp.contacts) {
      EXPECT_LT(c.point.x(), 1.0 - 1e-9) << "a contact on the blocked face";
      Ray ray{c.point, -c.normal, 1e-6, 0.2};
      EXPECT_FALSE(scene.occluded(ray));
    }
  // without the reach constraint the blocked face is used
  Spatial_synthesis_options free = quick(4, 0.5);
  free.top = 4;
  bool uses_face = false;
  for (const Spatial_layout& layout : synthesise_spatial(surface, cube.origin, cube.r_max, free).layouts)
    for (const Contact_3& c : layout.grasp.contacts) uses_face = uses_face || c.point.x() == 1.0;
  EXPECT_TRUE(uses_face);
}

/// median best Q1 of annealing and of random search at the annealing's evaluations
std::pair<double, double> median_q1(const Part& object, const Mesh_surface& surface, int seeds) {
  std::vector<double> annealed, random;
  for (int seed = 1; seed <= seeds; ++seed) {
    Spatial_synthesis_options options;
    options.contacts = 4;
    options.mu = 0.3;
    options.seed = static_cast<std::uint64_t>(seed);
    options.schedule.temperature_steps = 30;
    options.schedule.moves_per_step = 100;
    options.schedule.stagnation_steps = 0;
    const Spatial_synthesis_result a = synthesise_spatial(surface, object.origin, object.r_max, options);
    const Spatial_synthesis_result r =
        random_search_spatial(surface, object.origin, object.r_max, options, a.evaluations);
    annealed.push_back(a.feasible ? a.layouts.front().objective : 1e9);
    random.push_back(r.feasible ? r.layouts.front().objective : 1e9);
  }
  std::sort(annealed.begin(), annealed.end());
  std::sort(random.begin(), random.end());
  return {annealed[annealed.size() / 2], random[random.size() / 2]};
}

TEST(Synth3d, AnnealingBeatsRandomSearchAtEqualEvaluations) {
  const Part box = part(testing::box(3.0, 1.0, 0.6));
  const Mesh_surface box_surface(box.mesh, Surface_normals::flat);
  const auto [box_annealed, box_random] = median_q1(box, box_surface, 5);
  std::printf("box 3 x 1 x 0.6, 4 contacts, mu 0.3, 3 000 evaluations: median best Q1 annealing %.4f, random %.4f\n",
              box_annealed, box_random);
  EXPECT_LT(box_annealed, box_random);
  const std::string duck_file = "/usr/share/assimp/models/Collada/duck.dae";
  if (!std::filesystem::exists(duck_file)) GTEST_SKIP() << "assimp-testmodels' duck is not installed";
  Mesh_load_options load;
  load.check_self_intersections = false;
  const Loaded_mesh loaded = load_mesh(duck_file, load);
  const Part duck{loaded.mesh, loaded.origin, loaded.r_max};
  const Mesh_surface duck_surface(duck.mesh);
  const auto [duck_annealed, duck_random] = median_q1(duck, duck_surface, 5);
  std::printf("duck, 4 contacts, mu 0.3, 3 000 evaluations: median best Q1 annealing %.4f, random %.4f\n",
              duck_annealed, duck_random);
  EXPECT_LT(duck_annealed, duck_random);
}

TEST(Synth3d, BadOptionsThrowProjectErrors) {
  const Part cube = part(testing::unit_cube());
  const Mesh_surface surface(cube.mesh);
  auto fails = [&](auto change) {
    Spatial_synthesis_options options = quick(4, 0.5);
    change(options);
    EXPECT_THROW((void)synthesise_spatial(surface, cube.origin, cube.r_max, options), Error);
  };
  fails([](Spatial_synthesis_options& o) { o.contacts = 0; });
  fails([](Spatial_synthesis_options& o) { o.contacts = 17; });
  fails([](Spatial_synthesis_options& o) { o.mu = -0.1; });
  fails([](Spatial_synthesis_options& o) { o.mu = NAN; });
  fails([](Spatial_synthesis_options& o) { o.model = Contact_model::soft; });               // no torsion
  fails([](Spatial_synthesis_options& o) { o.objective = Spatial_objective::d_optimal; });  // not a fixture
  fails([](Spatial_synthesis_options& o) { o.fixture = true, o.contacts = 7, o.clamps = 2; });
  fails([](Spatial_synthesis_options& o) { o.top = 0; });
  fails([](Spatial_synthesis_options& o) { o.chains = 0; });
  fails([](Spatial_synthesis_options& o) { o.constraints.min_spacing = -1; });
  fails([](Spatial_synthesis_options& o) { o.constraints.normal_cones.push_back({Vector3::Zero(), 0.1}); });
  fails([](Spatial_synthesis_options& o) { o.constraints.boxes.push_back({Vector3(1, 1, 1), Vector3(0, 0, 0)}); });
  fails([](Spatial_synthesis_options& o) { o.constraints.triangles.push_back(12); });
  fails([](Spatial_synthesis_options& o) { o.schedule.cooling = 1.0; });
  // constraints that leave no room
  fails([](Spatial_synthesis_options& o) { o.constraints.boxes.push_back({Vector3(5, 5, 5), Vector3(6, 6, 6)}); });
  fails([](Spatial_synthesis_options& o) { o.constraints.min_spacing = 10.0; });
  EXPECT_THROW((void)synthesise_spatial(surface, cube.origin, 0.0, quick(4, 0.5)), Error);
}

}  // namespace
}  // namespace poinsot
