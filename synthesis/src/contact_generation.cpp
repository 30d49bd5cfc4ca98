#include <poinsot/geometry/error.h>
#include <poinsot/geometry/grasp.h>
#include <poinsot/synthesis/contact_generation.h>
#include <poinsot/synthesis/random.h>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

namespace poinsot {
namespace {

/// returns trial `index`'s random stream, seeded from (seed, trial index) only.
Split_mix trial_random(std::uint64_t seed, std::size_t index) {
  return Split_mix(Split_mix::mix(seed ^ Split_mix::mix(0x5DEECE66Dull + static_cast<std::uint64_t>(index))));
}

/// a uniformly random rotation (Shoemake's quaternion from three uniforms)
Eigen::Matrix3d random_rotation(Split_mix& random) {
  const double u1 = random.uniform(), u2 = random.uniform(), u3 = random.uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(a * std::sin(2 * std::numbers::pi * u2), a * std::cos(2 * std::numbers::pi * u2),
                             b * std::sin(2 * std::numbers::pi * u3), b * std::cos(2 * std::numbers::pi * u3));
  return q.normalized().toRotationMatrix();
}

std::vector<Vector3> frame_directions(Contact_kind kind) {
  std::vector<Vector3> directions;
  if (kind == Contact_kind::three_ray) {
    for (int k = 0; k < 3; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / 3.0;
      directions.emplace_back(std::cos(angle), std::sin(angle), 0.0);
    }
  } else {
    const double horizontal = std::sqrt(8.0) / 3.0;
    for (int k = 0; k < 3; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / 3.0;
      directions.emplace_back(horizontal * std::cos(angle), horizontal * std::sin(angle), -1.0 / 3.0);
    }
    directions.emplace_back(0.0, 0.0, 1.0);
  }
  return directions;
}

Contact_3 contact_at(const Ray_hit& hit, double mu) {
  Contact_3 contact;
  contact.point = hit.point;
  contact.normal = hit.inward_normal();
  contact.mu = mu;
  return contact;
}

/// sorts a proposal's contacts (and their triangles) into the canonical order, so that `Q1`
/// is a function of the contact set (SPEC 3).
void put_in_canonical_order(Contact_proposal& proposal) {
  std::vector<Contact_3> contacts;
  std::vector<std::uint32_t> triangles;
  for (std::size_t i : canonical_contact_permutation(proposal.contacts)) {
    contacts.push_back(proposal.contacts[i]);
    triangles.push_back(proposal.triangles[i]);
  }
  proposal.contacts = std::move(contacts);
  proposal.triangles = std::move(triangles);
}

}  // namespace

bool ranks_before(const Contact_candidate& a, const Contact_candidate& b, Contact_ranking ranking) {
  if (a.fc1.force_closure() != b.fc1.force_closure()) return a.fc1.force_closure();
  if (a.fc1.force_closure()) {
    if (ranking == Contact_ranking::r_ball) {
      const double ra = a.hull && a.hull->quality.r_ball_l1 ? *a.hull->quality.r_ball_l1 : -INFINITY;
      const double rb = b.hull && b.hull->quality.r_ball_l1 ? *b.hull->quality.r_ball_l1 : -INFINITY;
      if (ra != rb) return ra > rb;
    }
    if (ranking == Contact_ranking::q2 && a.fc2 && b.fc2) {
      const double qa = a.fc2->quality.q2.value_or(INFINITY), qb = b.fc2->quality.q2.value_or(INFINITY);
      if (qa != qb) return qa < qb;
    }
    const double qa = a.fc1.quality.q1.value_or(INFINITY), qb = b.fc1.quality.q1.value_or(INFINITY);
    if (qa != qb) return qa < qb;
  }
  return a.index < b.index;
}

Support_plane lowest_support_plane(const Triangle_mesh& mesh, const Vector3& normal) {
  if (!(normal.norm() > 0.0) || !normal.allFinite()) throw Error("--support-normal must be non-zero and finite");
  if (mesh.vertices.empty()) throw Error("support plane: the mesh has no vertex");
  Support_plane plane;
  plane.normal = normal.normalized();
  plane.point = mesh.vertices.front();
  for (const Vector3& p : mesh.vertices)
    if (p.dot(plane.normal) < plane.point.dot(plane.normal)) plane.point = p;
  return plane;
}

std::string_view contact_kind_name(Contact_kind kind) {
  switch (kind) {
    case Contact_kind::three_ray: return "three-ray";
    case Contact_kind::four_ray: return "four-ray";
    case Contact_kind::antipodal: return "antipodal";
  }
  return "unknown";
}

Contact_generator::Contact_generator(const Ray_scene& scene, std::uint32_t object, const Vector3& origin, double r_max,
                                     Contact_generation_options options)
    : m_scene(&scene),
      m_object(object),
      m_origin(origin),
      m_r_max(r_max),
      m_options(std::move(options)),
      m_box(bounding_box(scene.mesh(object))),
      m_sampler(scene.mesh(object)) {
  if (!scene.committed()) throw Error("contact generation: the ray scene is not committed");
  if (!(std::isfinite(m_options.mu) && m_options.mu >= 0.0)) throw Error("contact generation: mu must be finite and >= 0");
  if (!origin.allFinite()) throw Error("contact generation: origin is not finite");
  if (!(std::isfinite(r_max) && r_max > 0.0)) throw Error("contact generation: r_max must be finite and positive");
  if (m_options.support && !(m_options.support->normal.norm() > 0.0 && m_options.support->point.allFinite()))
    throw Error("contact generation: support plane needs a finite point and a non-zero normal");
  if (m_options.min_spacing < 0.0 || !(m_options.max_span > 0.0))
    throw Error("contact generation: min spacing must be >= 0 and max span > 0");
}

Grasp_3 Contact_generator::grasp(const std::vector<Contact_3>& contacts) const {
  Grasp_3 grasp;
  grasp.contacts = contacts;
  grasp.origin = m_origin;
  grasp.r_max = m_r_max;
  return grasp;
}

Contact_proposal Contact_generator::propose(std::size_t index) const {
  Split_mix random = trial_random(m_options.seed, index);
  Contact_proposal proposal;
  proposal.status = Candidate_status::ray_missed;
  const double mu = m_options.mu;
  if (m_options.kind == Contact_kind::antipodal) {
    const double r_triangle = random.uniform(), r_u = random.uniform(), r_v = random.uniform();
    const Surface_point sample = m_sampler.sample(r_triangle, r_u, r_v);
    const Triangle_mesh& mesh = m_scene->mesh(m_object);
    Vector3 outward = triangle_normal(mesh, sample.triangle);
    outward.normalize();
    Ray ray;
    ray.origin = m_sampler.position(sample);
    ray.direction = -outward;
    ray.t_near = m_scene->offset(ray);
    std::optional<Ray_hit> exit = m_scene->first_hit(ray);
    while (exit && exit->geometry != m_object) {  // pass through obstacles
      ray.t_near = exit->t + m_scene->offset(ray);
      exit = m_scene->first_hit(ray);
    }
    if (!exit) return proposal;
    Contact_3 first;
    first.point = ray.origin;
    first.normal = -outward;
    first.mu = mu;
    const Contact_3 second = contact_at(*exit, mu);
    // the jaw line is along the first normal; the second normal must lie in the friction
    // cone of the opposite direction: angle(-first.normal, second.normal) <= atan(mu)
    const double cosine = (-first.normal).dot(second.normal);
    proposal.contacts = {first, second};
    proposal.triangles = {sample.triangle, exit->triangle};
    if (!(cosine > 0.0 && cosine >= 1.0 / std::sqrt(1.0 + mu * mu))) {
      proposal.status = Candidate_status::not_antipodal;
      return proposal;
    }
  } else {
    const Vector3 start(m_box.min.x() + random.uniform() * (m_box.max.x() - m_box.min.x()),
                        m_box.min.y() + random.uniform() * (m_box.max.y() - m_box.min.y()),
                        m_box.min.z() + random.uniform() * (m_box.max.z() - m_box.min.z()));
    const Eigen::Matrix3d frame = random_rotation(random);
    for (const Vector3& local : frame_directions(m_options.kind)) {
      Ray ray;
      ray.origin = start;
      ray.direction = frame * local;
      std::vector<Ray_hit> hits = m_scene->all_hits(ray, 256);
      std::erase_if(hits, [&](const Ray_hit& hit) { return hit.geometry != m_object; });
      // the random choice is drawn even on a miss, so that every trial uses the same draws
      const double choice = random.uniform();
      if (hits.empty()) return proposal;
      const Ray_hit& hit = hits[static_cast<std::size_t>(choice * static_cast<double>(hits.size())) % hits.size()];
      proposal.contacts.push_back(contact_at(hit, mu));
      proposal.triangles.push_back(hit.triangle);
    }
  }
  // filters
  if (m_options.support) {
    const Vector3 normal = m_options.support->normal.normalized();
    for (const Contact_3& contact : proposal.contacts)
      if ((contact.point - m_options.support->point).dot(normal) < m_options.min_support_distance) {
        proposal.status = Candidate_status::near_support;
        return proposal;
      }
  }
  for (std::size_t i = 0; i < proposal.contacts.size(); ++i)
    for (std::size_t j = i + 1; j < proposal.contacts.size(); ++j) {
      const double distance = (proposal.contacts[i].point - proposal.contacts[j].point).norm();
      if (distance > m_options.max_span) {
        proposal.status = Candidate_status::span_too_large;
        return proposal;
      }
      if (distance < m_options.min_spacing) {
        proposal.status = Candidate_status::spacing_too_small;
        return proposal;
      }
    }
  proposal.status = Candidate_status::accepted;
  put_in_canonical_order(proposal);
  return proposal;
}

Contact_generation_result Contact_generator::generate() const {
  const auto started = std::chrono::steady_clock::now();
  const std::size_t count = m_options.count;
  Spatial_options spatial;
  spatial.cone = m_options.cone;
  spatial.compute_linf = false;
  // Ranking needs verdicts and qualities only.
  spatial.certificate = false;
  std::vector<Contact_proposal> proposals(count);
  std::vector<std::optional<Verdict>> verdicts(count), second_verdicts(count);
  // GLPK keeps its environment in thread-local storage: an LP object must be freed on the
  // thread that made it. So each worker is one long TBB task that owns its checker from
  // creation to destruction and pulls blocks of trials from a shared counter; results are
  // stored by trial index, so the outcome does not depend on which worker ran which block.
  const int workers = m_options.threads > 0 ? m_options.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(workers);
  constexpr std::size_t block = 32;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  const std::thread::id caller = std::this_thread::get_id();
  arena.execute([&] {
    tbb::task_group group;
    for (int w = 0; w < workers; ++w)
      group.run([&] {
        Spatial_checker checker(spatial);
        for (std::size_t begin; (begin = next.fetch_add(block)) < count;) {
          const std::size_t end = std::min(count, begin + block);
          for (std::size_t i = begin; i < end; ++i) {
            proposals[i] = propose(i);
            if (proposals[i].status != Candidate_status::accepted) continue;
            verdicts[i] = checker.fc1(grasp(proposals[i].contacts));
            if (m_options.ranking == Contact_ranking::q2) second_verdicts[i] = checker.fc2(grasp(proposals[i].contacts));
          }
          const std::size_t finished = done += end - begin;
          if (m_options.progress && std::this_thread::get_id() == caller) m_options.progress(finished);
        }
      });
    group.wait();
  });

  Contact_generation_result result;
  result.trials = count;
  for (std::size_t i = 0; i < count; ++i) {
    Contact_proposal& proposal = proposals[i];
    switch (proposal.status) {
      case Candidate_status::accepted: {
        Contact_candidate candidate;
        candidate.index = i;
        candidate.contacts = std::move(proposal.contacts);
        candidate.triangles = std::move(proposal.triangles);
        candidate.fc1 = std::move(*verdicts[i]);
        candidate.fc2 = std::move(second_verdicts[i]);
        result.force_closure += candidate.fc1.force_closure();
        result.candidates.push_back(std::move(candidate));
        break;
      }
      case Candidate_status::ray_missed: ++result.ray_missed; break;
      case Candidate_status::not_antipodal: ++result.not_antipodal; break;
      default: ++result.filtered; break;
    }
  }
  const Contact_ranking ranking = m_options.ranking;
  auto by_rank = [ranking](const Contact_candidate& a, const Contact_candidate& b) { return ranks_before(a, b, ranking); };
  // r_ball (Qhull in R^6): on every FC candidate for r_ball ranking, else on the best few
  std::sort(result.candidates.begin(), result.candidates.end(),
            [](const Contact_candidate& a, const Contact_candidate& b) { return ranks_before(a, b, Contact_ranking::q1); });
  const std::size_t hull_count =
      ranking == Contact_ranking::r_ball ? result.force_closure : std::min(m_options.hull_count, result.candidates.size());
  std::atomic<std::size_t> next_hull{0};
  arena.execute([&] {
    tbb::task_group group;
    for (int w = 0; w < workers; ++w)
      group.run([&] {
        Spatial_checker checker(spatial);
        for (std::size_t i; (i = next_hull.fetch_add(1)) < hull_count;)
          result.candidates[i].hull = checker.hull(grasp(result.candidates[i].contacts));
      });
    group.wait();
  });
  std::sort(result.candidates.begin(), result.candidates.end(), by_rank);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

Contact_generation_result generate_contacts(const Ray_scene& scene, std::uint32_t object, const Vector3& origin,
                                            double r_max, const Contact_generation_options& options) {
  return Contact_generator(scene, object, origin, r_max, options).generate();
}

}  // namespace poinsot
