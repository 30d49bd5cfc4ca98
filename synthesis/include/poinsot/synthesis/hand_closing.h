#pragma once
/// \file hand_closing.h
/// Executing one hand posture (SPEC 8, thesis figure 5.7): approach along `z_h` until the
/// first contact, close the fingers with GraspIt's autoGrasp semantics, collect the contacts,
/// then open, back off `d_back` and close again until the closed hand no longer reaches the
/// object. Scoring the closings is the caller's job (the posture planner): this layer only
/// moves the hand and reports where it touches.
///
/// Motion is found by Embree ray casts (hand samples against the scene, scene vertices back
/// against the hand); the final pose of every closing is validated by exact-distance queries
/// (FCL) and corrected by bisection. All lengths are in millimetres (the hand's units).

#include <poinsot/geometry/contact.h>
#include <poinsot/geometry/hand.h>
#include <poinsot/geometry/mesh.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace poinsot {

/// The world a hand grasps in: the object, obstacle meshes and an optional support plane
/// `z = table_z` (the half-space below it is solid), all in the object frame, mm. Built once
/// (BVHs committed), then shared read-only by every thread.
class Grasp_scene {
 public:
  /// throws `Error` for an empty or non-finite mesh.
  Grasp_scene(const Triangle_mesh& object, std::span<const Triangle_mesh> obstacles, std::optional<double> table_z);
  ~Grasp_scene();
  Grasp_scene(Grasp_scene&&) noexcept;
  Grasp_scene& operator=(Grasp_scene&&) noexcept;

  const Triangle_mesh& object() const;
  std::optional<double> table_z() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// How finger motion is found.
enum class Closing_method {
  rays,                      ///< Embree ray casts along the motion (default)
  conservative_advancement,  ///< FCL distance queries, safe steps `dist / rho_max` (the baseline of `bench grasp`)
};

struct Closing_options {
  Closing_method method = Closing_method::rays;
  double contact_tolerance = 0.2;  ///< mm: closer than this is contact (GraspIt `Contact::THRESHOLD`)
  double penetration_tolerance = 0.05;  ///< mm: the validated pose may penetrate at most this much
  double max_chord_angle = 0.02;   ///< rad: arcs of revolute motion are cast as chords of at most this angle
  int max_back_offs = 40;          ///< cap on back-off iterations (SPEC 8 stop rule, risk 4)
  double d_back = 0.0;             ///< mm; 0 means the hand's `search.d_back`
};

/// A contact found by closing: on the object's surface, with the object's inward normal there
/// (SPEC 1), the link that touches and that link's contact model.
struct Hand_contact {
  Vector3 point = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();  ///< unit, inward
  int link = 0;
  int shape = 0;
  double mu = 0.0;
  Contact_model model = Contact_model::hard;
  double torsion = 0.0;
};

/// One closed hand: where the palm is, every DOF and joint value, and its contacts.
struct Closed_hand {
  Transform3 palm = Transform3::Identity();  ///< palm frame in the object frame
  std::vector<double> dofs;
  std::vector<double> joints;                ///< joint values `q` (breakaway joints may differ from `ratio * dof`)
  std::vector<Hand_contact> contacts;        ///< only links with `contact: true`
  double min_distance = 0.0;                 ///< validated minimum distance from the hand to the object (>= -penetration_tolerance)
};

/// A posture: the palm's start pose (far enough that the open hand cannot touch the object)
/// and the preshape DOF values (the closing DOFs start at the hand's open posture).
struct Hand_posture {
  Transform3 palm = Transform3::Identity();
  std::vector<double> dofs;  ///< one per DOF
};

enum class Posture_outcome {
  closed,              ///< at least one closing touched the object (see `closings`)
  start_in_collision,  ///< the open hand at its start pose collides with something or itself
  approach_missed,     ///< the approach ray fan never reaches the object
  approach_blocked,    ///< an obstacle or the table is hit before the object
};

/// What executing one posture gave.
struct Posture_execution {
  Posture_outcome outcome = Posture_outcome::approach_missed;
  std::vector<Closed_hand> closings;  ///< the first closing and one per back-off step that still touches
  std::uint64_t rays_cast = 0;
  std::uint64_t distance_queries = 0;
};

/// executes one posture (figure 5.7) and returns every closing. Deterministic. Thread-safe:
/// many postures may run at once on one scene.
[[nodiscard]] Posture_execution execute_posture(const Hand& hand, const Grasp_scene& scene, const Hand_posture& posture,
                                                const Closing_options& options = {});

/// Self-collision and collision with the scene of a posed hand (exact distance, FCL):
/// returns true when two non-adjacent, non-ignored links overlap deeper than `tolerance`, or a
/// link penetrates an obstacle or the table deeper than `tolerance`.
[[nodiscard]] bool hand_collides(const Hand& hand, const Grasp_scene& scene, std::span<const Transform3> links,
                                 double tolerance);

/// returns the signed minimum distance (negative: penetration depth) from the posed hand's
/// shapes to the object mesh, by exact-distance queries.
[[nodiscard]] double hand_object_distance(const Hand& hand, const Grasp_scene& scene, std::span<const Transform3> links);

}  // namespace poinsot
