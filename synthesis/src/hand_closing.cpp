// One posture's execution (SPEC 8, figure 5.7): start check, approach, first closing, then the
// back-off loop; and the public collision and distance queries (hand_closing.h).

#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/hand_closing.h>

#include "posture_steps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace poinsot {
namespace {

void check_options(const Closing_options& options) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(options.contact_tolerance)) throw Error("closing options: contact_tolerance must be positive");
  if (!(std::isfinite(options.penetration_tolerance) && options.penetration_tolerance >= 0.0))
    throw Error("closing options: penetration_tolerance must be finite and >= 0");
  if (!(positive(options.max_chord_angle) && options.max_chord_angle <= 0.5))
    throw Error("closing options: max_chord_angle must be in (0, 0.5] rad");
  if (!positive(options.sample_spacing)) throw Error("closing options: sample_spacing must be positive");
  if (options.max_back_offs < 0) throw Error("closing options: max_back_offs must be >= 0");
  if (!(std::isfinite(options.d_back) && options.d_back >= 0.0)) throw Error("closing options: d_back must be finite and >= 0");
}

bool is_rigid(const Transform3& t) {
  if (!t.matrix().allFinite()) return false;
  const Eigen::Matrix3d r = t.linear();
  return (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9 && r.determinant() > 0.0;
}

void check_links(const Hand& hand, std::span<const Transform3> links) {
  if (links.size() != hand.links.size())
    throw Error("hand '" + hand.name + "': " + std::to_string(links.size()) + " link transforms for " +
                std::to_string(hand.links.size()) + " links");
  for (std::size_t l = 0; l < links.size(); ++l)
    if (!is_rigid(links[l])) throw Error("hand '" + hand.name + "': link " + std::to_string(l) + " transform is not a finite rigid transform");
}

/// the second stop rule of the back-off loop (`Closing_options::stop_when_fingers_limited`)
bool fingers_limited_without_grasp(const detail::Prepared_hand& hand, const Closed_hand& closed) {
  const bool all_soft = std::all_of(closed.contacts.begin(), closed.contacts.end(),
                                    [](const Hand_contact& c) { return c.model == Contact_model::soft; });
  const std::size_t needed = all_soft && !closed.contacts.empty() ? 2 : 3;
  if (closed.contacts.size() >= needed) return false;
  const Hand& h = hand.hand;
  int closing = 0, limited = 0;
  for (std::size_t d = 0; d < h.dofs.size(); ++d) {
    if (!hand.closing_dof[d] || h.dofs[d].close == 0.0) continue;
    ++closing;
    const Hand_dof& dof = h.dofs[d];
    const double slack = 1e-9 * (1.0 + dof.max - dof.min);
    bool touches = false;  // some link the DOF moves touches the object
    for (const Hand_contact& c : closed.contacts)
      for (int j : hand.links[c.link].chain) touches = touches || h.joints[j].dof == static_cast<int>(d);
    if (!touches || (dof.close > 0 ? closed.dofs[d] >= dof.max - slack : closed.dofs[d] <= dof.min + slack)) ++limited;
  }
  return closing > 0 && limited >= std::max(1, closing - 1);
}

}  // namespace

struct Posture_executor::Impl {
  Impl(const Hand& hand, const Grasp_scene& scene, const Closing_options& options) : prepared(hand, scene, options) {}
  detail::Prepared_hand prepared;

  Closed_hand closed_hand(const detail::Closed_state& result, int back_off, detail::Query_counters& counters) const {
    const detail::Hand_state& state = result.state;
    Closed_hand closed;
    closed.palm = state.palm;
    closed.dofs = state.dofs;
    closed.joints = state.joints;
    closed.back_off = back_off;
    const std::vector<Transform3> frames = detail::link_frames(prepared, state);
    closed.contacts = detail::find_contacts(prepared, frames, result.report, counters);
    // the report holds every shape within the contact tolerance of a surface: its minimum is the
    // hand's when it is within the tolerance; otherwise the exact minimum is needed
    closed.min_distance = result.report.near_object_distance();
    if (!(closed.min_distance <= prepared.options.contact_tolerance))
      closed.min_distance = prepared.object_distance(frames, false, counters);
    return closed;
  }
};

Posture_executor::Posture_executor(const Hand& hand, const Grasp_scene& scene, const Closing_options& options) {
  validate_hand(hand);
  check_options(options);
  m_impl = std::make_unique<Impl>(hand, scene, options);
}

Posture_executor::~Posture_executor() = default;
Posture_executor::Posture_executor(Posture_executor&&) noexcept = default;
Posture_executor& Posture_executor::operator=(Posture_executor&&) noexcept = default;

std::size_t Posture_executor::sample_count() const { return m_impl->prepared.sample_count; }

Posture_execution Posture_executor::execute(const Hand_posture& posture) const {
  const detail::Prepared_hand& hand = m_impl->prepared;
  const Hand& h = hand.hand;
  const Closing_options& options = hand.options;
  if (posture.dofs.size() != h.dofs.size())
    throw Error("posture: " + std::to_string(posture.dofs.size()) + " DOF values for " + std::to_string(h.dofs.size()) +
                " DOFs of hand '" + h.name + "'");
  for (std::size_t d = 0; d < posture.dofs.size(); ++d)
    if (!std::isfinite(posture.dofs[d])) throw Error("posture: DOF '" + h.dofs[d].name + "' is not finite");
  if (!is_rigid(posture.palm)) throw Error("posture: the palm pose is not a finite rigid transform");

  detail::Query_counters counters;
  Posture_execution execution;
  auto finish = [&](Posture_outcome outcome) {
    execution.outcome = outcome;
    execution.rays_cast = counters.rays;
    execution.distance_queries = counters.distance_queries;
    execution.closest_point_queries = counters.closest_point_queries;
    return execution;
  };

  // the open hand: preshape DOFs from the posture, closing DOFs at the open posture
  detail::Hand_state open;
  open.palm = posture.palm;
  open.dofs = posture.dofs;
  for (std::size_t d = 0; d < h.dofs.size(); ++d) {
    if (hand.closing_dof[d]) open.dofs[d] = h.search.open_posture[d];
    open.dofs[d] = std::clamp(open.dofs[d], h.dofs[d].min, h.dofs[d].max);
  }
  open.joints = joint_values_from_dofs(h, open.dofs);
  for (std::size_t j = 0; j < h.joints.size(); ++j)
    if (h.joints[j].type != Joint_type::fixed) open.joints[j] = std::clamp(open.joints[j], h.joints[j].lower, h.joints[j].upper);

  if (hand.collides(detail::link_frames(hand, open), options.penetration_tolerance, true, counters))
    return finish(Posture_outcome::start_in_collision);
  const Vector3 z = (posture.palm.linear() * h.approach_direction).normalized();
  const detail::Approach_result approached = detail::approach(hand, open, z, counters);
  if (approached.outcome != Posture_outcome::closed) return finish(approached.outcome);
  execution.approach_distance = approached.distance;

  detail::Hand_state start = open;
  start.palm.translation() += approached.distance * z;
  const Vector3 approach_position = start.palm.translation();
  // the closings of the back-off loop share their self pairs' searches along the initial motion
  detail::Self_pair_memo memo;
  execution.closings.push_back(m_impl->closed_hand(detail::close_fingers(hand, start, counters, &memo), 0, counters));
  const double d_back = options.d_back > 0.0 ? options.d_back : h.search.d_back;
  for (int i = 1; i <= options.max_back_offs; ++i) {
    if (!(execution.closings.back().min_distance <= options.contact_tolerance)) break;  // no longer touches
    if (options.stop_when_fingers_limited && fingers_limited_without_grasp(hand, execution.closings.back())) break;
    detail::Hand_state backed = open;
    backed.palm.translation() = approach_position - (i * d_back) * z;
    // on the approach's path the open hand is clear of everything; beyond its start, check
    if (i * d_back > approached.distance &&
        hand.collides(detail::link_frames(hand, backed), options.penetration_tolerance, true, counters))
      break;
    Closed_hand closed = m_impl->closed_hand(detail::close_fingers(hand, backed, counters, &memo), i, counters);
    if (!(closed.min_distance <= options.contact_tolerance)) break;
    execution.closings.push_back(std::move(closed));
  }
  return finish(Posture_outcome::closed);
}

Posture_execution execute_posture(const Hand& hand, const Grasp_scene& scene, const Hand_posture& posture,
                                  const Closing_options& options) {
  return Posture_executor(hand, scene, options).execute(posture);
}

bool hand_collides(const Hand& hand, const Grasp_scene& scene, std::span<const Transform3> links, double tolerance) {
  validate_hand(hand);
  check_links(hand, links);
  if (!(std::isfinite(tolerance) && tolerance >= 0.0)) throw Error("hand_collides: tolerance must be finite and >= 0");
  const detail::Prepared_hand prepared(hand, scene, Closing_options{}, false);
  detail::Query_counters counters;
  return prepared.collides(std::vector<Transform3>(links.begin(), links.end()), tolerance, false, counters);
}

double hand_object_distance(const Hand& hand, const Grasp_scene& scene, std::span<const Transform3> links) {
  validate_hand(hand);
  check_links(hand, links);
  const detail::Prepared_hand prepared(hand, scene, Closing_options{}, false);
  detail::Query_counters counters;
  return prepared.object_distance(std::vector<Transform3>(links.begin(), links.end()), true, counters);
}

}  // namespace poinsot
