#pragma once
/// \file contact_generation.h
/// Heuristic contact generation on a mesh (SPEC 4, "Heuristic contact generation"; Fischer &
/// Hirzinger 1997, Borst 1999): candidate grasps from ray casts, filtered, then evaluated and
/// ranked by the spatial force-closure tests (FC_Test_1 `Q1`, Ferrari-Canny `r_ball`).
///
/// Reproducible: candidate `i` is drawn from its own random stream derived from `(seed, i)`,
/// never from a thread, and results are collected by index, so the same seed gives the same
/// candidates, verdicts and ranking on any thread count.

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/contact.h>
#include <poinsot/geometry/mesh.h>
#include <poinsot/geometry/ray_scene.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

namespace poinsot {

/// How a candidate is proposed.
enum class Contact_kind {
  three_ray,  ///< Fischer-Hirzinger: a random frame in the bounding box, rays along x and x rotated by 120 and 240 degrees about z
  four_ray,   ///< Borst: four rays from a random point along the directions of a regular tetrahedron (three at 120 degrees about z, tilted down by asin(1/3), and z)
  antipodal,  ///< parallel jaw: a random surface point, a ray along its inward normal, the exit point; accepted when both normals lie in the friction cone of the line joining them
};

/// returns "three-ray", "four-ray" or "antipodal".
std::string_view contact_kind_name(Contact_kind kind);

/// How candidates are ordered, best first (force-closure candidates always come first).
enum class Contact_ranking {
  /// FC_Test_1 `Q1` ascending (smaller is better), with the contacts in canonical order
  /// (`canonical_contact_order`); `r_ball` measured on the best `hull_count`
  q1,
  /// FC_Test_2 `q2` ascending: the mean LP optimum over every contact, which does not depend
  /// on the contacts' order (n LPs per candidate instead of one); `r_ball` on the best `hull_count`
  q2,
  r_ball,  ///< Ferrari-Canny L1 `r_ball` descending, measured on every FC candidate (Qhull; slower)
};

/// A support surface (table) the grasp must keep away from: the plane through `point` with
/// unit-length-independent `normal` pointing from the support towards the object.
struct Support_plane {
  Vector3 point = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();
};

/// returns the support plane with unit normal along `normal` that touches the mesh from below
/// (through its lowest vertex along `normal`). Throws `Error` for a zero or non-finite normal
/// or a mesh without vertices.
[[nodiscard]] Support_plane lowest_support_plane(const Triangle_mesh& mesh, const Vector3& normal);

/// Options of `generate_contacts`, with their defaults.
struct Contact_generation_options {
  Contact_kind kind = Contact_kind::three_ray;
  std::size_t count = 1000;       ///< trials: candidates proposed (each may be rejected before evaluation)
  double mu = 0.5;                ///< friction coefficient of every contact, >= 0
  std::uint64_t seed = 1;
  int threads = 0;                ///< worker threads; 0 = TBB's default
  Cone_options_3 cone;            ///< friction pyramid (m = 12 edges by default)
  std::optional<Support_plane> support;  ///< filter: every contact at least `min_support_distance` above it
  double min_support_distance = 0.0;
  double max_span = std::numeric_limits<double>::infinity();  ///< filter: largest distance between two contacts (jaw width, finger span)
  double min_spacing = 0.0;       ///< filter: smallest distance between two contacts
  Contact_ranking ranking = Contact_ranking::q1;
  std::size_t hull_count = 10;    ///< with `q1` ranking, `r_ball` is measured on this many best candidates
  /// called on the calling thread with the number of finished trials (for a progress bar)
  std::function<void(std::size_t done)> progress;
};

/// Why a trial produced no evaluated candidate.
enum class Candidate_status {
  accepted,
  ray_missed,        ///< a ray found no crossing of the object
  not_antipodal,     ///< antipodal: the exit normal lies outside the friction cone of the jaw line
  near_support,      ///< a contact lies closer to the support plane than allowed
  span_too_large,    ///< two contacts farther apart than `max_span`
  spacing_too_small, ///< two contacts closer than `min_spacing`
};

/// One proposed grasp: its contacts (points on the object surface, inward unit normals).
struct Contact_proposal {
  Candidate_status status = Candidate_status::ray_missed;
  std::vector<Contact_3> contacts;
  std::vector<std::uint32_t> triangles;  ///< the object triangle under each contact
};

/// An evaluated candidate.
struct Contact_candidate {
  std::size_t index = 0;   ///< trial index (its random stream)
  std::vector<Contact_3> contacts;       ///< in canonical order (`canonical_contact_order`)
  std::vector<std::uint32_t> triangles;  ///< the triangle of each contact
  Verdict fc1;             ///< FC_Test_1 verdict, `Q1` in `fc1.quality.q1`
  std::optional<Verdict> fc2;   ///< FC_Test_2 (`q2`) with `q2` ranking
  std::optional<Verdict> hull;  ///< Ferrari-Canny (`r_ball_l1`) when measured
};

/// returns whether candidate `a` ranks before `b` under `ranking` (the order of the generator's
/// results, best first): force closure first, then the ranking's measure (`r_ball` descending,
/// `q2` or `Q1` ascending, `Q1` breaking ties), then the trial index. Exact on the stored values.
[[nodiscard]] bool ranks_before(const Contact_candidate& a, const Contact_candidate& b, Contact_ranking ranking);

/// The outcome of a run.
struct Contact_generation_result {
  std::vector<Contact_candidate> candidates;  ///< evaluated candidates, best first
  std::size_t trials = 0;
  std::size_t ray_missed = 0;
  std::size_t not_antipodal = 0;
  std::size_t filtered = 0;        ///< rejected by the support, span or spacing filters
  std::size_t force_closure = 0;   ///< candidates FC by FC_Test_1
  double seconds = 0.0;            ///< wall time of the run
};

/// Proposes and evaluates candidates on one object of a ray scene.
class Contact_generator {
 public:
  /// prepares generation on geometry `object` of `scene` (committed), with the grasp origin
  /// `origin` (the object's volume centroid by SPEC 1) and torque scale `r_max > 0`. The scene
  /// must outlive the generator. Throws `Error` for `mu < 0`, a non-finite origin, `r_max <= 0`,
  /// an uncommitted scene or an unknown geometry.
  Contact_generator(const Ray_scene& scene, std::uint32_t object, const Vector3& origin, double r_max,
                    Contact_generation_options options);

  /// returns trial `index`'s proposal: deterministic in `(seed, index)`, filters applied; an
  /// accepted proposal's contacts are in canonical order (`canonical_contact_order`).
  /// Floating point (ray casts). Thread-safe.
  Contact_proposal propose(std::size_t index) const;

  /// returns the grasp of a proposal's contacts with this generator's origin and r_max.
  Grasp_3 grasp(const std::vector<Contact_3>& contacts) const;

  /// runs trials `0 .. count-1` on `threads` threads (one Spatial_checker per worker, made and
  /// freed on that worker's thread: GLPK keeps its environment in thread-local storage),
  /// evaluates every accepted proposal with FC_Test_1,
  /// measures `r_ball` as the ranking asks, and returns the ranked candidates. The order is
  /// FC first, then by the ranking measure, then by trial index.
  Contact_generation_result generate() const;

 private:
  const Ray_scene* m_scene;
  std::uint32_t m_object;
  Vector3 m_origin;
  double m_r_max;
  Contact_generation_options m_options;
  Box_3 m_box;
  Surface_sampler m_sampler;
};

/// One-shot form of `Contact_generator(...).generate()`.
Contact_generation_result generate_contacts(const Ray_scene& scene, std::uint32_t object, const Vector3& origin,
                                            double r_max, const Contact_generation_options& options);

}  // namespace poinsot
