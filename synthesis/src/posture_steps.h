#pragma once
/// \file posture_steps.h
/// Private: the steps of one posture's execution (figure 5.7), each in its own file:
/// the approach along `z_h` (hand_approach.cpp), the closing of the fingers with its
/// validation (finger_closing.cpp) and the contacts of a closed hand (hand_contacts.cpp).

#include <poinsot/synthesis/hand_closing.h>

#include "hand_motion.h"
#include "prepared_hand.h"

#include <vector>

namespace poinsot::detail {

/// How an approach ended.
struct Approach_result {
  Posture_outcome outcome = Posture_outcome::approach_missed;  ///< `closed` when the object was reached
  double distance = 0.0;  ///< mm travelled along the direction (validated pose)
};

/// translates the hand (`start`, open, collision-free) along the unit `direction` (object frame)
/// until it is `contact_tolerance / 2` from the object, by the options' method.
Approach_result approach(const Prepared_hand& hand, const Hand_state& start, const Vector3& direction,
                         Query_counters& counters);

/// A closed hand and the report of its pose (within `contact_tolerance`).
struct Closed_state {
  Hand_state state;
  Pose_report report;
};

/// What the self pairs' searches found along a closing's initial motion (every closing DOF
/// moving from the open joints at its closing rate), shared by the closings of one posture: the
/// back-off loop's closings start from the same joints with the same rates and differ only by
/// the palm's position, which the relative motion of two links does not see. Per self pair, in
/// the closing parameter counted from the closing's start: no contact before `clear_until`, the
/// first contact at `event` once found. Valid for the closings from `joints` only.
struct Self_pair_memo {
  std::vector<double> joints;
  std::vector<double> clear_until;
  std::vector<double> event;
};

/// closes the hand from `start` (GraspIt autoGrasp semantics, hand_closing.h) by the options'
/// method, validates the final pose and bisects offending joints back; returns the closed state.
/// `memo` (optional) carries the self pairs' searches along the initial motion from one closing
/// of a posture to the next (reset when `start`'s joints differ from the memo's).
Closed_state close_fingers(const Prepared_hand& hand, const Hand_state& start, Query_counters& counters,
                           Self_pair_memo* memo = nullptr);

/// returns the contacts of the posed hand (`frames`: link frames; `report`: its pose report with
/// `near >= contact_tolerance`), ordered by link then shape.
std::vector<Hand_contact> find_contacts(const Prepared_hand& hand, const std::vector<Transform3>& frames,
                                        const Pose_report& report, Query_counters& counters);

/// returns the parameter `t` of the ray `origin + t direction` at the plane of triangle
/// `triangle` of `mesh`, in double (refines Embree's float `t`); `fallback` when the ray is
/// parallel to the plane.
double refine_hit(const Triangle_mesh& mesh, std::uint32_t triangle, const Vector3& origin, const Vector3& direction,
                  double fallback);

/// returns the parameter step (in units of `motion`) that leaves a gap of `tolerance / 2` along
/// the normal before a hit: `tolerance / 2 / (|motion| cos)`, the cosine between the surface normal
/// and the motion clamped at 0.5 (a grazing hit backs off at most `tolerance` along the path, so
/// a link sliding along a surface within the tolerance is not stopped by what lies ahead of it). `normal` may be zero (unknown: along the path).
double stop_margin(double tolerance, const Vector3& normal, const Vector3& motion);

/// returns the `lambda` in [0, 1] at which the segment [b0, b1] translated by `lambda t` first
/// meets the segment [p, q] (solving `b0 + u (b1 - b0) + lambda t = p + w (q - p)` for `u, w` in
/// [0, 1]), or nothing when it does not or the three directions are (nearly) coplanar (a
/// parallel pair meets at an end point first, which the vertex rays find).
std::optional<double> edge_edge_translation(const Vector3& b0, const Vector3& b1, const Vector3& t, const Vector3& p,
                                            const Vector3& q);

/// Largest `lambda` in [0, 1] for which `feasible(lambda)` holds, by bisection, given that
/// `feasible(0)` holds (GraspIt's `interpolateJoints`); stops when the bracket is below `resolution`.
template <typename Feasible>
double bisect_feasible(Feasible&& feasible, double resolution) {
  double low = 0.0, high = 1.0;
  if (feasible(1.0)) return 1.0;
  for (int i = 0; i < 60 && high - low > resolution; ++i) {
    const double mid = 0.5 * (low + high);
    if (feasible(mid)) low = mid;
    else high = mid;
  }
  return low;
}

}  // namespace poinsot::detail
