#pragma once
/// \file fixture.h
/// Fixture analysis (SPEC 11; Asada & By 1985): the locating matrix of a layout of
/// frictionless locators and clamps, deterministic location and the motions left free, the
/// 3-2-1 (2D: 2-1) datum structure, loading and unloading, locating accuracy, and clamp
/// planning against a set of external loads.
///
/// Conventions. A contact touches the part at `point` with the inward `normal` (SPEC 1: the
/// direction the locator or clamp pushes; any non-zero length; measures use the unit normal).
/// A motion of the part is a twist `dq = (v, w)` about the layout's `origin` `o`: `v` the
/// velocity of (the material point at) `o`, `w` the angular velocity (a scalar in 2D). The
/// locating matrix row of contact `i` is `g_i = [n_i^T, ((c_i - o) x n_i)^T]` (3 columns in
/// 2D, 6 in 3D): `g_i . dq` is how fast the part moves away from contact `i` along its normal
/// (positive: the contact opens; negative: the part would run into the locator). The same row
/// is the unit wrench contact `i` applies to the part. Lengths are in the file's units and
/// the rotation columns are not scaled (`d_optimality` and `condition_number` therefore depend
/// on the units, as in Asada and By).
///
/// Which results are exact. The rank, the determinacy, the free motions' kinds and the 3-2-1
/// grouping are exact for the given doubles (rational elimination on the rows built from the
/// input normals, `n` and `(c - o) x n` formed exactly). Form closure is the project's exact
/// verdict (2D: the geometric test; 3D: the certified FC_Test_1). With up to 10 locators the
/// accuracy measures (`G^+`, D-optimality, the worst cases and shares) are computed in exact
/// rationals from the rows of the rounded unit normals and rounded once at the end (a square
/// root for the Euclidean worst cases); with more, and always the condition number (singular
/// values), floating point. The LPs (unloading motions, clamp forces, escape motions) are
/// solved by GLPK's floating-point simplex (feasibility tolerance 1e-9; GLPK's exact simplex
/// was tried and returned optima 3e-9 off the exact optimum of the same double data, so it is
/// not used); when form closure holds (exact) every load can be resisted.

#include <poinsot/geometry/types.h>

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace poinsot {

enum class Fixture_role {
  locator,  ///< a fixed support that defines the part's position
  clamp,    ///< a pusher that holds the part against the locators with a preload
};

/// returns "locator" or "clamp".
const char* role_name(Fixture_role role);

/// One frictionless contact of a layout.
template <int D>
struct Fixture_contact {
  Eigen::Matrix<double, D, 1> point;
  Eigen::Matrix<double, D, 1> normal;  ///< inward (into the part), any non-zero finite length
  Fixture_role role = Fixture_role::locator;
};

/// An external load on the part: a force through `point`, plus a pure torque (2D: `torque[0]`
/// is the scalar z torque; 3D: a vector). Gravity is a load (`gravity_load`).
template <int D>
struct Fixture_load {
  std::string name;
  Eigen::Matrix<double, D, 1> force = Eigen::Matrix<double, D, 1>::Zero();
  Eigen::Matrix<double, D, 1> point = Eigen::Matrix<double, D, 1>::Zero();
  Eigen::Matrix<double, D == 2 ? 1 : 3, 1> torque = Eigen::Matrix<double, D == 2 ? 1 : 3, 1>::Zero();
};

template <int D>
struct Fixture_layout {
  std::vector<Fixture_contact<D>> contacts;
  Eigen::Matrix<double, D, 1> origin = Eigen::Matrix<double, D, 1>::Zero();  ///< reference point `o`
};

/// A motion of the part as a screw: a translation along `direction`; a rotation about the
/// axis through `point` along `direction` (2D: `direction` is +-z, (0, 0, +-1)); or a screw
/// (3D) that also translates `pitch` length units per radian along the axis. `twist` is the
/// basis vector itself, `(v, w)` about the layout's origin.
struct Part_motion {
  enum class Kind { translation, rotation, screw };
  Kind kind = Kind::translation;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< unit
  Eigen::Vector3d point = Eigen::Vector3d::Zero();      ///< on the axis, the one nearest `o` (2D: z = 0)
  double pitch = 0.0;
  Eigen::VectorXd twist;
};

/// returns "translation", "rotation" or "screw".
const char* motion_kind_name(Part_motion::Kind kind);

/// returns the screw form of a twist `(v, w)` about `origin` (dimension 2: 3 entries, 3: 6).
/// The kind is decided exactly (a zero angular part; a zero `w . v`).
template <int D>
Part_motion part_motion(const Eigen::VectorXd& twist, const Eigen::Matrix<double, D, 1>& origin);

/// One datum of a 3-2-1 (2D: 2-1) layout: the locators that share one normal direction.
struct Datum {
  std::string name;                 ///< "primary", "secondary", "tertiary"
  std::vector<std::size_t> locators;  ///< indices into the layout's contacts
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< the common unit normal (2D: z = 0)
  std::string explanation;          ///< what this datum fixes, in words
};

/// The locating analysis of a layout (SPEC 11). Every field is about the locators only,
/// except `form_closure`, which uses every contact.
struct Locating_analysis {
  int dimension = 2;
  std::size_t locator_count = 0, clamp_count = 0;
  int rank = 0;                      ///< of the locators' locating matrix, exact
  bool deterministic = false;        ///< rank 3 (2D) / 6 (3D): the locators fix the part's pose, exact
  std::vector<Part_motion> free_motions;  ///< a basis of the motions no locator notices (G dq = 0); translations first
  bool form_closure = false;         ///< every contact (locators and clamps, frictionless) in form closure, exact
  bool marginal = false;             ///< in equilibrium but not form closure, exact
  /// A 3-2-1 (2D: 2-1) layout: deterministic, exactly 6 (3) locators in groups of 3, 2, 1
  /// (2, 1) with parallel normals of one sense (exact); empty otherwise.
  std::vector<Datum> datums;
  /// A motion that opens every locator (G dq >= 0, not all zero, with the most total opening;
  /// loading and unloading need one), or nothing when the locators alone hold the part in
  /// form closure (the part cannot be put in or taken out).
  std::optional<Part_motion> unloading_motion;
};

/// returns the locating matrix of the contacts with role `role` (or every contact when
/// `role` is empty), one row per contact in layout order; with `unit_normals` the rows use
/// the unit normals (the accuracy measures), else the input normals (exact rows for the rank).
template <int D>
Eigen::MatrixXd locating_matrix(const Fixture_layout<D>& layout, std::optional<Fixture_role> role, bool unit_normals);

/// analyses the layout (see `Locating_analysis`). Throws `Error` for an invalid layout (no
/// locator, a point or normal not finite, a zero normal, an origin not finite); the message
/// names the contact.
template <int D>
Locating_analysis analyse_locating(const Fixture_layout<D>& layout);

/// The locating accuracy of a deterministic layout (SPEC 11): locator errors `dd` along the
/// unit normals move the part by `dq = G^+ dd`.
struct Datum_point_error {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< where the error is measured (2D: z = 0)
  double worst = 0.0;                               ///< max |dp| over the tolerance box
  Eigen::Vector3d worst_components = Eigen::Vector3d::Zero();  ///< max |dp_x|, |dp_y|, |dp_z| (each its own worst case)
  std::vector<double> locator_shares;               ///< each locator's share of the worst case (sums to 1)
  std::size_t dominant_locator = 0;                 ///< index into the layout's contacts
};

struct Locating_accuracy {
  double tolerance = 0.0;          ///< `eps`: every locator within +-eps along its normal
  double d_optimality = 0.0;       ///< det(G^T G), unit normals
  double condition_number = 0.0;   ///< sigma_max / sigma_min of G
  double worst_translation = 0.0;  ///< max |dt| of the origin over the tolerance box
  double worst_rotation = 0.0;     ///< max |dtheta| (radians) over the tolerance box
  Eigen::VectorXd worst_components;  ///< max |dq_j| for each twist component (each its own worst case)
  /// each locator's share of the worst-case translation error (sums to 1; the dominant
  /// locator contributes most when the part must be located accurately at `o`)
  std::vector<double> locator_shares;
  std::size_t dominant_locator = 0;  ///< index into the layout's contacts
  Eigen::MatrixXd sensitivity;     ///< G^+: column i is the pose change for a unit error of locator i
  std::vector<Datum_point_error> datum_points;
  bool exact = false;              ///< computed in exact rationals (up to 10 locators), rounded once at the end
};

/// returns the accuracy for locator tolerance `tolerance` (>= 0, finite) at the given datum
/// points (in layout coordinates). The worst cases are maxima of a convex function over the
/// box's vertices, enumerated (up to 20 locators; more throw `Error`). Throws `Error` when the
/// layout is not deterministic.
template <int D>
Locating_accuracy locating_accuracy(const Fixture_layout<D>& layout, double tolerance,
                                    const std::vector<Eigen::Matrix<double, D, 1>>& datum_points = {});

/// Limits on the clamp plan (infinite: no limit).
struct Clamp_limits {
  double clamp_force = std::numeric_limits<double>::infinity();     ///< largest clamp preload
  double locator_reaction = std::numeric_limits<double>::infinity();  ///< largest locator reaction
};

/// The clamp plan: fixed clamp preloads `forces` (one per clamp, in layout order) for which
/// every load is resisted by non-negative locator reactions within the limits; the smallest in
/// total (min sum of the preloads, an LP).
struct Clamp_plan {
  bool feasible = false;
  std::vector<double> forces;                      ///< per clamp, in layout order
  std::vector<std::vector<double>> reactions;      ///< per load, per locator (layout order)
  double total_force = 0.0;
  /// when infeasible: the first load that no clamp force can resist (even without limits),
  /// and the motion it drives the part along (every contact opens or slides, the load does
  /// positive work); or, when each load alone could be resisted, the reason (the limits).
  std::optional<std::size_t> unresisted_load;
  std::optional<Part_motion> escape_motion;
  std::string reason;
};

/// returns the wrench of `load` about `origin` (3 or 6 entries: force, then torque).
template <int D>
Eigen::VectorXd load_wrench(const Fixture_load<D>& load, const Eigen::Matrix<double, D, 1>& origin);

/// returns the load of gravity: `mass * acceleration` through `centre_of_mass`.
template <int D>
Fixture_load<D> gravity_load(double mass, const Eigen::Matrix<double, D, 1>& centre_of_mass,
                             const Eigen::Matrix<double, D, 1>& acceleration);

/// plans the clamp forces for `loads` (see `Clamp_plan`). With no load the plan is the zero
/// preload. Throws `Error` for an invalid layout or load (not finite), a negative limit, or
/// `Solver_failure` when GLPK fails on valid input.
template <int D>
Clamp_plan plan_clamps(const Fixture_layout<D>& layout, const std::vector<Fixture_load<D>>& loads,
                       const Clamp_limits& limits = {});

}  // namespace poinsot
