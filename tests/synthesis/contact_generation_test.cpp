// Heuristic contact generation (SPEC 4; issue 5): candidates on the surface with inward
// normals, verdicts equal to a direct Spatial_checker call, determinism across thread
// counts, the filters, and known answers on a sphere.

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/ray_scene.h>
#include <poinsot/synthesis/contact_generation.h>

#include <gtest/gtest.h>

#include <cmath>

namespace poinsot {
namespace {


/// an elongated box [0,4]x[0,2]x[0,1] cut into a fine grid (outward triangles)
Triangle_mesh long_box() {
  Triangle_mesh mesh;
  mesh.vertices = {{0, 0, 0}, {4, 0, 0}, {4, 2, 0}, {0, 2, 0}, {0, 0, 1}, {4, 0, 1}, {4, 2, 1}, {0, 2, 1}};
  mesh.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                    {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return subdivide_uniform(mesh, 4);
}

struct Fixture {
  Triangle_mesh mesh;
  Ray_scene scene;
  std::uint32_t object = 0;
  Vector3 origin;
  double r_max;
  explicit Fixture(Triangle_mesh m) : mesh(std::move(m)) {
    object = scene.add_mesh(mesh);
    scene.commit();
    const Mesh_properties properties = mesh_properties(mesh);
    origin = properties.volume_centroid;
    r_max = max_distance_from(mesh, origin);
  }
};

const Vector3 sphere_centre(1.0, -2.0, 0.5);

void expect_on_surface_with_inward_normals(const Fixture& f, const Contact_generation_result& result) {
  Ray_scene reference(Ray_backend::aabb_tree);
  reference.add_mesh(f.mesh);
  reference.commit();
  const double size = bounding_box(f.mesh).diagonal();
  for (const Contact_candidate& candidate : result.candidates) {
    ASSERT_EQ(candidate.contacts.size(), candidate.triangles.size());
    for (std::size_t i = 0; i < candidate.contacts.size(); ++i) {
      const Contact_3& contact = candidate.contacts[i];
      const auto closest = reference.closest_point(contact.point);
      ASSERT_TRUE(closest);
      EXPECT_LT(closest->distance, 1e-5 * size);
      // on the recorded triangle, normal = the inward unit normal of that triangle
      const auto [a, b, c] = f.mesh.corners(candidate.triangles[i]);
      const Vector3 outward = triangle_normal(f.mesh, candidate.triangles[i]).normalized();
      EXPECT_NEAR(outward.dot(contact.point - a), 0.0, 1e-5 * size);
      EXPECT_NEAR((contact.normal + outward).norm(), 0.0, 1e-5);
      EXPECT_NEAR(contact.normal.norm(), 1.0, 1e-6);
    }
  }
}

TEST(ContactGeneration, ThreeRayCandidatesOnASphere) {
  const Fixture f(icosphere(3, 2.0, sphere_centre));
  Contact_generation_options options;
  options.count = 400;
  options.mu = 0.5;
  options.seed = 5;
  const Contact_generation_result result = generate_contacts(f.scene, f.object, f.origin, f.r_max, options);
  EXPECT_EQ(result.trials, 400u);
  EXPECT_EQ(result.trials, result.candidates.size() + result.ray_missed + result.not_antipodal + result.filtered);
  // the frame origin is uniform in the bounding box: about pi/6 of the trials start inside the
  // ball, where every ray crosses; outside rays miss often
  EXPECT_GT(result.candidates.size(), 100u);
  EXPECT_GT(result.ray_missed, 0u);
  EXPECT_GT(result.force_closure, 0u);
  expect_on_surface_with_inward_normals(f, result);
  for (const Contact_candidate& candidate : result.candidates) {
    ASSERT_EQ(candidate.contacts.size(), 3u);
    for (const Contact_3& contact : candidate.contacts) {
      EXPECT_NEAR((contact.point - sphere_centre).norm(), 2.0, 0.03);
      EXPECT_LT(contact.normal.dot(contact.point - sphere_centre), 0.0);  // inward
    }
  }
  // ranking: FC first, Q1 ascending among them, r_ball measured on the best ten
  for (std::size_t i = 0; i + 1 < result.candidates.size(); ++i) {
    const Contact_candidate &a = result.candidates[i], &b = result.candidates[i + 1];
    EXPECT_GE(a.fc1.force_closure(), b.fc1.force_closure());
    if (a.fc1.force_closure() && b.fc1.force_closure()) { EXPECT_LE(*a.fc1.quality.q1, *b.fc1.quality.q1); }
  }
  for (std::size_t i = 0; i < std::min<std::size_t>(10, result.candidates.size()); ++i)
    EXPECT_TRUE(result.candidates[i].hull.has_value());
}

TEST(ContactGeneration, VerdictsEqualADirectSpatialCheckerCall) {
  const Fixture f(long_box());
  Contact_generation_options options;
  options.kind = Contact_kind::four_ray;
  options.count = 300;
  options.mu = 0.3;
  options.seed = 9;
  const Contact_generator generator(f.scene, f.object, f.origin, f.r_max, options);
  const Contact_generation_result result = generator.generate();
  ASSERT_GT(result.candidates.size(), 50u);
  expect_on_surface_with_inward_normals(f, result);
  Spatial_options spatial;
  spatial.compute_linf = false;
  Spatial_checker checker(spatial);
  std::size_t fc = 0;
  for (const Contact_candidate& candidate : result.candidates) {
    ASSERT_EQ(candidate.contacts.size(), 4u);
    Grasp_3 grasp;
    grasp.contacts = candidate.contacts;
    grasp.origin = f.origin;
    grasp.r_max = f.r_max;
    const Verdict direct = checker.fc1(grasp);
    EXPECT_EQ(direct.closure, candidate.fc1.closure) << candidate.index;
    if (direct.quality.q1 && std::isfinite(*direct.quality.q1)) {
      ASSERT_TRUE(candidate.fc1.quality.q1);
      EXPECT_DOUBLE_EQ(*direct.quality.q1, *candidate.fc1.quality.q1);
    }
    fc += direct.force_closure();
    // proposals are reproducible one by one
    const Contact_proposal again = generator.propose(candidate.index);
    ASSERT_EQ(again.status, Candidate_status::accepted);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(again.contacts[i].point, candidate.contacts[i].point);
  }
  EXPECT_EQ(fc, result.force_closure);
  EXPECT_GT(fc, 0u);
}

TEST(ContactGeneration, SameSeedSameCandidatesOnOneAndTwoThreads) {
  const Fixture f(long_box());
  for (Contact_kind kind : {Contact_kind::three_ray, Contact_kind::four_ray}) {
    Contact_generation_options options;
    options.kind = kind;
    options.count = 300;
    options.seed = 77;
    options.threads = 1;
    const Contact_generation_result one = generate_contacts(f.scene, f.object, f.origin, f.r_max, options);
    options.threads = 2;
    const Contact_generation_result two = generate_contacts(f.scene, f.object, f.origin, f.r_max, options);
    ASSERT_EQ(one.candidates.size(), two.candidates.size());
    EXPECT_EQ(one.ray_missed, two.ray_missed);
    EXPECT_EQ(one.force_closure, two.force_closure);
    for (std::size_t i = 0; i < one.candidates.size(); ++i) {
      EXPECT_EQ(one.candidates[i].index, two.candidates[i].index);
      EXPECT_EQ(one.candidates[i].fc1.closure, two.candidates[i].fc1.closure);
      for (std::size_t k = 0; k < one.candidates[i].contacts.size(); ++k)
        EXPECT_EQ(one.candidates[i].contacts[k].point, two.candidates[i].contacts[k].point);
    }
    options.seed = 78;
    const Contact_generation_result other = generate_contacts(f.scene, f.object, f.origin, f.r_max, options);
    ASSERT_FALSE(other.candidates.empty());
    EXPECT_NE(other.candidates.front().contacts.front().point, one.candidates.front().contacts.front().point);
  }
}

/// returns the accepted proposals of trials 0 .. count-1 (geometry only, no closure test)
std::vector<Contact_proposal> accepted_proposals(const Contact_generator& generator, std::size_t count,
                                                 std::size_t* filtered = nullptr) {
  std::vector<Contact_proposal> accepted;
  for (std::size_t i = 0; i < count; ++i) {
    Contact_proposal proposal = generator.propose(i);
    if (proposal.status == Candidate_status::accepted) accepted.push_back(std::move(proposal));
    else if (filtered && proposal.status != Candidate_status::ray_missed && proposal.status != Candidate_status::not_antipodal)
      ++*filtered;
  }
  return accepted;
}

TEST(ContactGeneration, AntipodalPairsOnASphereAreOpposed) {
  const Fixture f(icosphere(3, 2.0, sphere_centre));
  Contact_generation_options options;
  options.kind = Contact_kind::antipodal;
  options.mu = 0.2;
  const Contact_generator generator(f.scene, f.object, f.origin, f.r_max, options);
  const std::vector<Contact_proposal> accepted = accepted_proposals(generator, 200);
  // from any surface point the inward normal runs to (nearly) the opposite point
  EXPECT_GE(accepted.size(), 190u);
  Contact_generation_result as_result;
  for (const Contact_proposal& proposal : accepted) {
    ASSERT_EQ(proposal.contacts.size(), 2u);
    const Contact_3 &a = proposal.contacts[0], &b = proposal.contacts[1];
    const Vector3 line = (b.point - a.point).normalized();
    EXPECT_GE(line.dot(a.normal), std::cos(std::atan(0.2)) - 1e-12);
    EXPECT_GE((-line).dot(b.normal), std::cos(std::atan(0.2)) - 1e-12);
    EXPECT_NEAR((b.point - a.point).norm(), 4.0, 0.05);
    as_result.candidates.push_back({0, proposal.contacts, proposal.triangles, {}, {}, {}});
  }
  expect_on_surface_with_inward_normals(f, as_result);
}

TEST(ContactGeneration, AntipodalPairsAreNeverForceClosure) {
  // two point contacts cannot resist a torque about the line joining them: never FC in 3D
  const Fixture f(icosphere(2, 2.0, sphere_centre));
  Contact_generation_options options;
  options.kind = Contact_kind::antipodal;
  options.count = 50;
  options.mu = 0.5;
  options.hull_count = 0;
  const Contact_generation_result result = generate_contacts(f.scene, f.object, f.origin, f.r_max, options);
  EXPECT_GT(result.candidates.size(), 40u);
  EXPECT_EQ(result.force_closure, 0u);
}

TEST(ContactGeneration, AntipodalAcceptanceFollowsTheFrictionCone) {
  // on the box, opposite faces are parallel: accepted even without friction; exits with a
  // normal outside the cone (next to edges and corners) are rejected, less often with more
  // friction
  const Fixture f(long_box());
  Contact_generation_options options;
  options.kind = Contact_kind::antipodal;
  options.mu = 0.0;
  const std::size_t frictionless = accepted_proposals(Contact_generator(f.scene, f.object, f.origin, f.r_max, options), 400).size();
  options.mu = 1.0;
  const std::size_t frictional = accepted_proposals(Contact_generator(f.scene, f.object, f.origin, f.r_max, options), 400).size();
  EXPECT_GE(frictional, frictionless);
  EXPECT_GT(frictionless, 300u);
}

TEST(ContactGeneration, FiltersRejectWhatTheyShould) {
  const Fixture f(icosphere(3, 2.0, sphere_centre));
  Contact_generation_options options;
  options.kind = Contact_kind::antipodal;
  options.count = 100;
  options.max_span = 3.0;  // shorter than the diameter 4
  std::size_t filtered = 0;
  EXPECT_EQ(accepted_proposals(Contact_generator(f.scene, f.object, f.origin, f.r_max, options), 100, &filtered).size(), 0u);
  EXPECT_GT(filtered, 90u);
  Contact_generation_result result;

  options = {};
  options.count = 300;
  options.min_spacing = 2.0;
  result = generate_contacts(f.scene, f.object, f.origin, f.r_max, options);
  for (const Contact_candidate& candidate : result.candidates)
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = i + 1; j < 3; ++j)
        EXPECT_GE((candidate.contacts[i].point - candidate.contacts[j].point).norm(), 2.0);

  options = {};
  options.count = 300;
  options.support = Support_plane{sphere_centre - Vector3(0, 0, 2.0), Vector3(0, 0, 3.0)};
  options.min_support_distance = 1.0;
  result = generate_contacts(f.scene, f.object, f.origin, f.r_max, options);
  EXPECT_GT(result.filtered, 0u);
  for (const Contact_candidate& candidate : result.candidates)
    for (const Contact_3& contact : candidate.contacts) EXPECT_GE(contact.point.z(), sphere_centre.z() - 1.0);
}

TEST(ContactGeneration, BadInputIsAnError) {
  const Fixture f(long_box());
  Contact_generation_options options;
  options.mu = -0.1;
  EXPECT_THROW(Contact_generator(f.scene, f.object, f.origin, f.r_max, options), Error);
  options.mu = 0.5;
  EXPECT_THROW(Contact_generator(f.scene, f.object, f.origin, 0.0, options), Error);
  EXPECT_THROW(Contact_generator(f.scene, f.object, Vector3(NAN, 0, 0), 1.0, options), Error);
  Ray_scene uncommitted;
  uncommitted.add_mesh(f.mesh);
  EXPECT_THROW(Contact_generator(uncommitted, 0, f.origin, f.r_max, options), Error);
}

}  // namespace
}  // namespace poinsot

namespace poinsot {
namespace {

// SPEC 3: `Q1` depends on which contact is first. Candidates come in canonical order, so
// their `Q1` is a function of the contact set; `q2` ranking uses FC_Test_2's mean over every
// contact, which is the same in any order.
TEST(ContactGeneration, CanonicalOrderAndOrderFreeRanking) {
  const Fixture f(long_box());
  Contact_generation_options options;
  options.count = 200;
  options.mu = 0.5;
  options.seed = 4;
  options.ranking = Contact_ranking::q2;
  const Contact_generation_result result = Contact_generator(f.scene, f.object, f.origin, f.r_max, options).generate();
  ASSERT_GT(result.force_closure, 5u);
  Spatial_checker checker;
  double previous = 0.0;
  for (std::size_t r = 0; r < result.force_closure; ++r) {
    const Contact_candidate& candidate = result.candidates[r];
    ASSERT_TRUE(candidate.fc2 && candidate.fc2->quality.q2);
    EXPECT_GE(*candidate.fc2->quality.q2, previous);  // best (smallest) first
    previous = *candidate.fc2->quality.q2;
    Grasp_3 grasp{candidate.contacts, f.origin, f.r_max};
    EXPECT_EQ(canonical_contact_order(grasp).contacts[0].point, grasp.contacts[0].point);
    std::reverse(grasp.contacts.begin(), grasp.contacts.end());
    EXPECT_NEAR(*checker.fc2(grasp).quality.q2, *candidate.fc2->quality.q2, 1e-9 * previous);
    EXPECT_EQ(*checker.fc1(canonical_contact_order(grasp)).quality.q1, *candidate.fc1.quality.q1);
  }
}

}  // namespace
}  // namespace poinsot
