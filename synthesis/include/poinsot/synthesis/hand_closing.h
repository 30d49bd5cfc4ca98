#pragma once
/// \file hand_closing.h
/// Executing one hand posture (SPEC 8, thesis figure 5.7; `../shared/reference/hands-research.md`
/// 1.6, 2.3, 2.4): approach along `z_h` until the first contact, close the fingers with
/// GraspIt's autoGrasp semantics, collect the contacts, then open, back off `d_back` and close
/// again (no re-approach) until the closed hand no longer touches the object. Scoring the
/// closings is the caller's job (the posture planner): this layer only moves the hand and
/// reports where it touches.
///
/// How motion is found (`Closing_method::rays`, the default):
/// * Every hand shape carries deterministic surface samples with spacing at most
///   `Closing_options::sample_spacing` (box faces: cell centres of a grid, plus points along
///   every edge and the corners; spheres and capsule caps: Fibonacci points; cylinders: a
///   grid on the side, Vogel discs on the caps and points on both rims; meshes: a
///   barycentric grid per triangle). A surface point is at most `spacing / sqrt(2)` from a
///   sample, so a curved surface of radius `r` may stand out between samples by at most
///   `spacing^2 / (8 r)`.
/// * Samples are cast along the motion against the scene (Embree), and the scene's feature
///   points (sharp vertices and points every `Grasp_scene::feature_spacing` along sharp edges,
///   see `Grasp_scene::feature_height`) are cast along the inverse motion
///   against the hand's shapes (analytic ray-box/sphere/capsule/cylinder intersection, Embree
///   for mesh shapes). Vertex-face contacts, both ways, are therefore found up to rounding.
/// * A revolute motion is cast as chords of at most `max_chord_angle` of the chain's summed
///   joint rates. A chord of angle `a` at distance `rho` from the axis deviates from the arc
///   by `rho (1 - cos(a / 2)) <= rho a^2 / 8` (0.031 mm at `rho` = 100 mm for the default
///   0.05 rad, 0.005 mm for 0.02 rad); for a chain of revolute joints of summed angle `a` the
///   bound is `rho_max a^2 / 8`. Prismatic and palm motions are straight rays (no chord error).
/// * Before any ray, conservative advancement: a link's search starts where the earliest of its
///   shapes can first come within `contact_tolerance` plus the chord bound of a surface (the
///   distance from its bounding sphere to the scene over a bound on its points' speed, the sum
///   over the chain's revolute joints of `|rate| (reach + |centre| + radius)`), and within a
///   chunk every cluster of samples and every feature point is bounded again at each chord; rays
///   are cast (chords of a quarter of `max_chord_angle`) only by those that may touch in it.
///   Each cluster's bound leaves a ball free of the scene about where it was taken (the scene
///   does not move); a sample whose chord lies inside that ball (less the margin) casts no ray,
///   and an expired bound is renewed from the ball before any new closest-point query. Both
///   skip only rays that cannot hit, so the contacts found are those of casting every sample.
/// * Self-contacts (pairs of non-adjacent links) by conservative advancement with FCL distances,
///   each pair searched ahead along the current motion until its first contact, so that a pair
///   bounds only its own links' motion. Along the closing's initial motion (every closing DOF
///   moving from the open joints) a pair's search does not depend on the palm, so the closings
///   of one posture's back-off loop share it.
/// * The table `z = table_z` is handled analytically (the exact lowest point of each posed
///   box, capsule, sphere, cylinder or mesh), not sampled.
/// * Each contact stops the moving point where its gap along the surface normal at the hit is
///   `contact_tolerance / 2` (at most twice that along the path, for grazing hits), so the
///   gap is in `[0, contact_tolerance / 2]` up to the bounds above; the sag between samples is
///   covered by that gap for curvature radii of at least `spacing^2 / (4 contact_tolerance)`
///   (5 mm for the defaults).
/// * The final pose of every approach and closing is validated by distance queries (FCL) and,
///   if a link penetrates beyond `penetration_tolerance` (an edge-edge contact between
///   samples, a curved shape between samples), the offending joints are bisected back
///   (GraspIt's `interpolateJoints`) until the link no longer overlaps.
///
/// `Closing_method::conservative_advancement` is the baseline of `poinsot bench grasp`: the
/// same semantics with motion found by FCL distance queries only, safe steps
/// `dist / speed_max` until `dist < contact_tolerance / 2`.
///
/// Everything is floating point (rigid transforms are not exact in doubles); lengths are in
/// millimetres (the hand's units) and angles in radians.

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
/// (Embree scene committed, FCL BVHs built, feature points indexed), then shared read-only by
/// every thread.
///
/// Meshes should be outward oriented. A closed mesh (every edge shared by exactly two
/// triangles) is treated as a solid: rays leaving it are not contacts and a hand shape wholly
/// inside it counts as penetrating. An open mesh is a surface: hits from both sides count.
class Grasp_scene {
 public:
  /// Feature points are cast back against the hand: the vertices and points every
  /// `feature_spacing` (mm) along the edges that can stand out by more than `feature_height`
  /// (mm) between hand samples `feature_spacing` apart. A crease of angle `a` between edges of
  /// length `l` stands out by `feature_spacing a / 4 max(1, feature_spacing / (2 l))`: one crease
  /// in a sample cell, or the sag of the smooth surface a fine tessellation approximates. A
  /// cube's edges are features; an icosphere of radius 25 mm refined 5 times is smooth (its
  /// sag between samples, 0.02 mm, is left to the stop's gap).
  static constexpr double feature_spacing = 2.0;
  static constexpr double feature_height = 0.025;

  /// throws `Error` for an empty mesh, a non-finite vertex, a vertex index out of range or a
  /// non-finite `table_z`, naming the mesh ("obstacle 2: vertex 7 is not finite").
  Grasp_scene(const Triangle_mesh& object, std::span<const Triangle_mesh> obstacles, std::optional<double> table_z);
  ~Grasp_scene();
  Grasp_scene(Grasp_scene&&) noexcept;
  Grasp_scene& operator=(Grasp_scene&&) noexcept;

  const Triangle_mesh& object() const;
  std::span<const Triangle_mesh> obstacles() const;
  std::optional<double> table_z() const;
  /// returns the number of feature points cast back against the hand.
  std::size_t feature_point_count() const;

  struct Impl;
  const Impl& impl() const { return *m_impl; }

 private:
  std::unique_ptr<Impl> m_impl;
};

/// How finger motion is found.
enum class Closing_method {
  rays,                      ///< Embree ray casts along the motion (default)
  conservative_advancement,  ///< FCL distance queries, safe steps `dist / speed_max` (the baseline of `bench grasp`)
};

/// Options of posture execution, with their defaults.
struct Closing_options {
  Closing_method method = Closing_method::rays;
  double contact_tolerance = 0.2;       ///< mm: closer than this is contact (GraspIt `Contact::THRESHOLD`), > 0
  double penetration_tolerance = 0.05;  ///< mm: the validated pose may penetrate at most this much, >= 0
  double max_chord_angle = 0.05;        ///< rad: arcs of revolute motion are cast as chords of at most this angle, in (0, 0.5]
  double sample_spacing = 2.0;          ///< mm: largest spacing of the samples on the hand's shapes, > 0
  int max_back_offs = 40;               ///< cap on back-off iterations (SPEC 8 stop rule, risk 4), >= 0
  double d_back = 0.0;                  ///< mm; 0 means the hand's `search.d_back`
  /// the back-off loop's second stop rule (hands-research risk 4, GraspIt's `grasp_tester`
  /// Barrett rule): stop after a closing with fewer contacts than the minimum (3; 2 when every
  /// contact is soft) whose fingers closed to their limits or past the object (every closing
  /// DOF but at most one at its closing limit or moving no link that touches: 2 of the
  /// Barrett's 3). Backing off further only takes the fingers farther from the object.
  /// false: stop only when the closed hand no longer touches.
  bool stop_when_fingers_limited = true;
  /// A parallel jaw (a rigid DOF driving prismatic joints on two or more chains that start at
  /// the palm): when one finger touches, the palm follows that finger's axis so that the
  /// touching finger stays in place while the others keep closing, as the arm's compliance
  /// or the object's sliding would do. Without it a rigid DOF stops all its fingers at the
  /// first contact (GraspIt's RigidDOF), so only an exactly centred object gets two contacts.
  bool centre_parallel_jaw = true;
};

/// A contact found by closing: on the object's surface, with the object's inward normal there
/// (SPEC 1), the link that touches and that link's contact model.
///
/// One contact per touching shape (a shape within `contact_tolerance` of the object), at the
/// centre of its contact patch projected onto the object. The patch holds the object's feature
/// points (`Grasp_scene::feature_height`) within `contact_tolerance` of the shape and, for a soft
/// link, the object points nearest the shape's samples within `contact_tolerance` (a flat pad
/// flush on a flat face gives its patch centre; the patch's torsional resistance is the link's
/// `torsion`). With fewer than two such points the contact is the point of the object nearest
/// the shape (FCL). The normal is the inward normal of the face the point lies on; on an edge or
/// a vertex of the object it is the direction of the nearest pair of points, which lies in the
/// object's normal cone there. When a pad
/// shape (`Hand_shape::pad`) of a link touches, that link's other touching shapes give no contact
/// (a Franka finger's end plate sits 0.02 mm behind its pad).
struct Hand_contact {
  Vector3 point = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();  ///< unit, inward (minus the outward normal of `triangle` inside a face)
  int link = 0;
  int shape = 0;                      ///< index in the link's `shapes`
  std::uint32_t triangle = 0;         ///< the object triangle the point lies on
  double distance = 0.0;              ///< signed distance from the shape to the object, mm
  double mu = 0.0;                    ///< the link's `mu`, or the hand's `search.mu`
  Contact_model model = Contact_model::hard;
  double torsion = 0.0;
};

/// One closed hand: where the palm is, every DOF and joint value, and its contacts.
struct Closed_hand {
  Transform3 palm = Transform3::Identity();  ///< palm frame in the object frame (a centred parallel jaw may have moved it)
  std::vector<double> dofs;
  std::vector<double> joints;                ///< joint values `q` (breakaway joints may differ from `ratio * dof`)
  std::vector<Hand_contact> contacts;        ///< only links with `contact: true`, ordered by link then shape
  double min_distance = 0.0;                 ///< validated signed minimum distance from the hand to the object (>= -penetration_tolerance)
  int back_off = 0;                          ///< 0 for the first closing, `i` after `i` back-off steps of `d_back`
};

/// A posture: the palm's start pose (far enough that the open hand cannot touch the object)
/// and the preshape DOF values. The closing DOFs (`hand.search.closing_dofs`, or every DOF with
/// `close != 0` when that list is empty) start at the hand's open posture whatever `dofs` says.
struct Hand_posture {
  Transform3 palm = Transform3::Identity();
  std::vector<double> dofs;  ///< one per DOF
};

enum class Posture_outcome {
  closed,              ///< the approach reached the object; `closings` holds the first closing and the back-offs
  start_in_collision,  ///< the open hand at its start pose collides with an obstacle, the table or itself, or penetrates the object
  approach_missed,     ///< nothing lies ahead along `z_h`
  approach_blocked,    ///< an obstacle or the table is reached before the object
};

/// What executing one posture gave.
struct Posture_execution {
  Posture_outcome outcome = Posture_outcome::approach_missed;
  /// the first closing (always, when `closed`, even if it lost the object) and one per
  /// back-off step whose closed hand still touches the object
  std::vector<Closed_hand> closings;
  double approach_distance = 0.0;          ///< mm travelled along `z_h` before the first closing
  std::uint64_t rays_cast = 0;             ///< Embree rays plus analytic rays against the hand's shapes
  std::uint64_t distance_queries = 0;      ///< FCL distance and collision queries
  std::uint64_t closest_point_queries = 0; ///< Embree closest-point queries (the rays' broad phase, soft patches)
};

/// A reusable executor for one hand in one scene (the planner's hot loop): the hand's samples,
/// FCL shapes and mesh-shape BVHs are prepared once. `hand` and `scene` must outlive it.
/// `execute` is const and thread-safe: many postures may run at once on one executor.
class Posture_executor {
 public:
  /// validates the hand (`validate_hand`) and the options; throws `Error` naming the problem.
  Posture_executor(const Hand& hand, const Grasp_scene& scene, const Closing_options& options = {});
  ~Posture_executor();
  Posture_executor(Posture_executor&&) noexcept;
  Posture_executor& operator=(Posture_executor&&) noexcept;

  /// executes one posture (figure 5.7) and returns every closing. Deterministic. Throws
  /// `Error` for a posture with the wrong number of DOFs, a non-finite value or a palm that
  /// is not a rigid transform.
  [[nodiscard]] Posture_execution execute(const Hand_posture& posture) const;

  /// returns the number of surface samples on the hand's shapes.
  [[nodiscard]] std::size_t sample_count() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> m_impl;
};

/// executes one posture (figure 5.7) and returns every closing: `Posture_executor(hand, scene,
/// options).execute(posture)`. Deterministic. Thread-safe: many postures may run at once on
/// one scene.
[[nodiscard]] Posture_execution execute_posture(const Hand& hand, const Grasp_scene& scene, const Hand_posture& posture,
                                                const Closing_options& options = {});

/// Self-collision and collision with the scene of a posed hand (distance queries, FCL; the
/// table analytically): returns true when two non-adjacent links (not linked by a joint, not
/// in `hand.ignore_pairs`) overlap deeper than `tolerance`, or a link penetrates an obstacle or
/// the table deeper than `tolerance` (mm, >= 0). `links` are the link frames in the object
/// frame (`link_transforms`). Penetration depth is the largest distance from a point of the
/// shape inside the other body to its surface: exact for spheres and capsules, FCL's EPA
/// estimate for the other shapes (exact for a box or cylinder face pressed flat into a face).
[[nodiscard]] bool hand_collides(const Hand& hand, const Grasp_scene& scene, std::span<const Transform3> links,
                                 double tolerance);

/// returns the signed minimum distance (negative: minus the penetration depth, as in
/// `hand_collides`) from the posed hand's shapes to the object mesh, by FCL distance queries
/// (separation exact to FCL's GJK tolerance, about 1e-6 mm). Links without shapes are ignored;
/// +infinity when no link has a shape.
[[nodiscard]] double hand_object_distance(const Hand& hand, const Grasp_scene& scene, std::span<const Transform3> links);

}  // namespace poinsot
