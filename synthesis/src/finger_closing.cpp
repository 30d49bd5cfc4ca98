// Closing the fingers with GraspIt's autoGrasp semantics (hands-research 2.3), event-driven:
// every closing DOF advances towards its closing limit; the earliest contact of a moving link
// (with the object, an obstacle, the table or another link) stops that link's joint and every
// joint before it in its chain; a rigid DOF stops with any of its joints, a breakaway DOF lets
// its other joints go on; limits stop joints and DOFs. The first contact of each moving link is
// found by ray casts along the motion (or, for the baseline, by conservative advancement with
// FCL distances); self-contacts always by conservative advancement, each self pair searched
// ahead along the current motion (not cutting the other links' intervals) until its first
// contact or the interval's end. The final pose is validated by distance queries and offending
// joints are bisected back.

#include "posture_steps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace poinsot::detail {

double refine_hit(const Triangle_mesh& mesh, std::uint32_t triangle, const Vector3& origin, const Vector3& direction,
                  double fallback) {
  const auto [a, b, c] = mesh.corners(triangle);
  const Vector3 n = (b - a).cross(c - a);
  const double denominator = n.dot(direction);
  if (!(std::abs(denominator) > 1e-12 * n.norm() * direction.norm())) return fallback;
  const double t = n.dot(a - origin) / denominator;
  // keep Embree's answer when the refinement moves it by more than the float noise
  return std::abs(t - fallback) <= 1e-4 * (1.0 + std::abs(fallback)) ? t : fallback;
}

std::optional<double> edge_edge_translation(const Vector3& b0, const Vector3& b1, const Vector3& t, const Vector3& p,
                                            const Vector3& q) {
  const Vector3 e = b1 - b0, f = p - q, r = p - b0;
  // [e t f] (u, lambda, w) = r, by Cramer's rule
  const Vector3 tf = t.cross(f);
  const double det = e.dot(tf);
  const double scale = e.norm() * t.norm() * f.norm();
  if (!(std::abs(det) > 1e-9 * scale)) return std::nullopt;
  const double u = r.dot(tf) / det;
  const double lambda = e.dot(r.cross(f)) / det;
  const double w = e.dot(t.cross(r)) / det;
  if (u < 0.0 || u > 1.0 || w < 0.0 || w > 1.0 || lambda < 0.0 || lambda > 1.0) return std::nullopt;
  return lambda;
}

double stop_margin(double tolerance, const Vector3& normal, const Vector3& motion) {
  const double length = motion.norm();
  if (!(length > 0.0)) return 0.0;
  const double cosine = normal.norm() > 0.0 ? std::abs(normal.dot(motion)) / (normal.norm() * length) : 1.0;
  return 0.5 * tolerance / (length * std::max(cosine, 0.5));
}

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr int max_events = 4000;       // fail-safe on the number of intervals of one closing
constexpr int max_ca_steps = 500;      // GraspIt's moveDOFToContacts fail-safe, per link search
constexpr int max_pair_steps = 200;    // distance queries of one self pair per search call (it resumes next interval)
constexpr int chords_per_chunk = 2;    // chords cast together between two broad-phase checks
/// chords of this fraction of `max_chord_angle`: a cluster casts rays once its distance to a surface
/// is below its speed times a chord, so shorter chords cast fewer rays (and bound fewer feature
/// points) near the surface; the chord deviation bound only shrinks
constexpr double chord_fraction = 0.25;
constexpr double simultaneous = 1e-9;  // events closer than this in `s` are simultaneous
constexpr double back_facing = 0.05;   // a sample moving against its normal by more than this is culled
/// conservative advancement aims at a gap of this many contact tolerances and stops below 1/2
constexpr double target_gap = 0.4;

/// A ball that holds no surface of the scene (object frame); `radius = -infinity`: none.
struct Free_ball {
  Vector3 centre = Vector3::Zero();
  double radius = -std::numeric_limits<double>::infinity();
};

/// What a link's search for its first contact found, valid while its motion is unchanged; all
/// values relative to the current state.
struct Link_search {
  bool valid = false;
  double clear_until = 0.0;  ///< no contact event before this
  double event = infinity;   ///< the stop of the first contact, once found
  std::vector<double> shape_skip;                 ///< per link shape: clear of every surface before this
  std::vector<std::vector<double>> cluster_skip;  ///< per link shape, per cluster
  /// per link shape, per cluster: a ball of the object frame that holds no surface of the scene
  /// (about the cluster's centre where it was last bounded; the scene does not move, so it stays
  /// free while the cluster moves on): a sample whose chord lies inside it cannot hit
  std::vector<std::vector<Free_ball>> cluster_ball;
  /// per link shape: the feature-point cells its sweep may reach before `points_until`, the
  /// offset of each cell's points in `point_skip` and of its groups in `group_skip`, and per
  /// cell, per group and per point the parameter before which it cannot be reached
  std::vector<std::vector<std::uint32_t>> cells;
  std::vector<std::vector<std::uint32_t>> cell_offset;
  std::vector<std::vector<std::uint32_t>> group_offset;
  std::vector<std::vector<double>> cell_skip;
  std::vector<std::vector<double>> group_skip;
  std::vector<std::vector<double>> point_skip;
  std::vector<double> points_until;

  void shift(double ds) {
    if (!valid) return;
    clear_until = std::max(0.0, clear_until - ds);
    event -= ds;
    for (double& s : shape_skip) s -= ds;
    for (std::vector<double>& c : cluster_skip)
      for (double& s : c) s -= ds;
    for (std::vector<double>& c : point_skip)
      for (double& s : c) s -= ds;
    for (std::vector<double>& c : cell_skip)
      for (double& s : c) s -= ds;
    for (std::vector<double>& c : group_skip)
      for (double& s : c) s -= ds;
    for (double& s : points_until) s -= ds;
  }
};

/// What a self pair's conservative advancement found, valid while the motions of both its links
/// are unchanged; values relative to the current state.
struct Pair_search {
  bool valid = false;
  double clear_until = 0.0;  ///< no contact before this
  double event = infinity;   ///< the first contact (approaching, within `contact_tolerance / 2`), once found

  void shift(double ds) {
    if (!valid) return;
    clear_until = std::max(0.0, clear_until - ds);
    event -= ds;
  }
};

class Closing {
 public:
  /// `verify` (per link; empty: none): check those links at every interval's end by distance
  /// queries and stop one that slipped past a contact where it first touches (bisection in the
  /// interval; the slow path)
  /// `memo` (optional): the self pairs' searches along the initial motion, shared with the other
  /// closings of the posture (`Self_pair_memo`)
  Closing(const Prepared_hand& hand, const Hand_state& start, Query_counters& counters, std::vector<bool> verify = {},
          Self_pair_memo* memo = nullptr)
      : m_hand(hand), m_options(hand.options), m_counters(counters), m_verify(std::move(verify)), m_state(start) {
    const Hand& h = hand.hand;
    if (memo) {
      if (memo->joints != start.joints || memo->event.size() != hand.self_pairs.size()) {
        memo->joints = start.joints;
        memo->clear_until.assign(hand.self_pairs.size(), 0.0);
        memo->event.assign(hand.self_pairs.size(), infinity);
      }
      m_memo = memo;
    }
    m_initial.assign(h.links.size(), true);
    m_joint_moving.assign(h.joints.size(), false);
    m_dof_active.assign(h.dofs.size(), false);
    m_anchor.assign(h.dofs.size(), -1);
    m_searches.resize(h.links.size());
    m_shape_nearest.resize(hand.shapes.size());
    m_pairs.resize(hand.self_pairs.size());
    for (std::size_t d = 0; d < h.dofs.size(); ++d) {
      if (!hand.closing_dof[d]) continue;
      const Hand_dof& dof = h.dofs[d];
      if (dof.close > 0 ? m_state.dofs[d] >= dof.max : m_state.dofs[d] <= dof.min) continue;
      m_dof_active[d] = true;
      for (std::size_t j = 0; j < h.joints.size(); ++j)
        if (h.joints[j].dof == static_cast<int>(d) && h.joints[j].type != Joint_type::fixed && h.joints[j].ratio != 0.0)
          m_joint_moving[j] = true;
      if (std::none_of(h.joints.begin(), h.joints.end(), [&](const Hand_joint& joint) {
            return joint.dof == static_cast<int>(d) && m_joint_moving[&joint - h.joints.data()];
          }))
        m_dof_active[d] = false;
    }
    // joints already at the limit they move towards
    const Hand_rates rates = compute_rates(link_frames(m_hand, m_state));
    for (std::size_t j = 0; j < h.joints.size(); ++j)
      if (m_joint_moving[j] && remaining_to_limit(static_cast<int>(j), rates) <= 0.0) stop_joint(static_cast<int>(j), false);
  }

  Hand_state run() {
    for (int iteration = 0; iteration < max_events; ++iteration) {
      if (std::none_of(m_dof_active.begin(), m_dof_active.end(), [](bool a) { return a; })) break;
      const std::vector<Transform3> frames = link_frames(m_hand, m_state);
      m_rates = compute_rates(frames);
      m_motions.assign(m_hand.links.size(), Link_motion{});
      for (std::size_t l = 0; l < m_hand.links.size(); ++l)
        m_motions[l] = link_motion(m_hand, frames, m_rates, static_cast<int>(l));
      invalidate_changed_searches();

      // limits
      double ds_cap = infinity;
      for (std::size_t j = 0; j < m_joint_moving.size(); ++j)
        if (m_joint_moving[j]) ds_cap = std::min(ds_cap, remaining_to_limit(static_cast<int>(j), m_rates));
      for (std::size_t d = 0; d < m_dof_active.size(); ++d)
        if (m_dof_active[d]) ds_cap = std::min(ds_cap, remaining_to_dof_limit(static_cast<int>(d)));
      if (!(ds_cap > simultaneous)) {
        apply_limits(simultaneous);
        continue;
      }
      // the scene: the first contact of every moving link
      std::vector<double> events(m_hand.links.size(), infinity);
      double ds = ds_cap;
      for (std::size_t l = 0; l < m_hand.links.size(); ++l) {
        if (!m_motions[l].moving || m_hand.links[l].shapes.empty()) continue;
        events[l] = search(static_cast<int>(l), ds + simultaneous);
        ds = std::min(ds, events[l]);
      }
      // self-contacts: each self pair's conservative advancement, as far as this interval goes
      ds = std::min(ds, self_events(frames, ds, events));
      ds = std::max(ds, 0.0);
      if (!m_verify.empty()) ds = verify_interval(events, ds);
      m_state = advance(m_state, m_rates, ds);
      m_elapsed += ds;
      for (Link_search& search : m_searches) search.shift(ds);
      for (Pair_search& pair : m_pairs) pair.shift(ds);
      for (std::size_t l = 0; l < m_hand.links.size(); ++l)
        if (events[l] <= ds + simultaneous) stop_link(static_cast<int>(l));
      apply_limits(simultaneous);
    }
    return m_state;
  }

 private:
  // ---- DOF and joint bookkeeping ---------------------------------------------------------------

  Hand_rates compute_rates(const std::vector<Transform3>& frames) const {
    const Hand& h = m_hand.hand;
    Hand_rates rates;
    rates.joints.assign(h.joints.size(), 0.0);
    rates.dofs.assign(h.dofs.size(), 0.0);
    for (std::size_t d = 0; d < h.dofs.size(); ++d)
      if (m_dof_active[d]) rates.dofs[d] = h.dofs[d].close;
    for (std::size_t j = 0; j < h.joints.size(); ++j)
      if (m_joint_moving[j]) rates.joints[j] = h.dofs[h.joints[j].dof].close * h.joints[j].ratio;
    for (std::size_t d = 0; d < h.dofs.size(); ++d)
      if (m_anchor[d] >= 0) rates.palm -= rates.joints[m_anchor[d]] * joint_axis(h, frames, m_anchor[d]).direction;
    return rates;
  }

  double remaining_to_limit(int j, const Hand_rates& rates) const {
    const Hand_joint& joint = m_hand.hand.joints[j];
    const double rate = rates.joints[j];
    if (rate > 0.0) return (joint.upper - m_state.joints[j]) / rate;
    if (rate < 0.0) return (joint.lower - m_state.joints[j]) / rate;
    return infinity;
  }

  double remaining_to_dof_limit(int d) const {
    const Hand_dof& dof = m_hand.hand.dofs[d];
    return dof.close > 0 ? dof.max - m_state.dofs[d] : m_state.dofs[d] - dof.min;
  }

  /// stops the joints that reached a limit (within `slack`) and the DOFs at their closing limit
  void apply_limits(double slack) {
    const Hand& h = m_hand.hand;
    // the frames matter only for an anchored (centring) jaw's palm rate, which no limit test reads
    const bool anchored = std::any_of(m_anchor.begin(), m_anchor.end(), [](int a) { return a >= 0; });
    const Hand_rates rates = compute_rates(anchored ? link_frames(m_hand, m_state) : std::vector<Transform3>{});
    for (std::size_t j = 0; j < h.joints.size(); ++j)
      if (m_joint_moving[j] && remaining_to_limit(static_cast<int>(j), rates) <= slack) {
        const Hand_joint& joint = h.joints[j];
        m_state.joints[j] = std::clamp(m_state.joints[j], joint.lower, joint.upper);
        stop_joint(static_cast<int>(j), false);
      }
    for (std::size_t d = 0; d < h.dofs.size(); ++d)
      if (m_dof_active[d] && remaining_to_dof_limit(static_cast<int>(d)) <= slack) {
        m_state.dofs[d] = std::clamp(m_state.dofs[d], h.dofs[d].min, h.dofs[d].max);
        stop_dof(static_cast<int>(d));
      }
  }

  bool centring(int d) const {
    const Hand& h = m_hand.hand;
    if (!m_options.centre_parallel_jaw || h.dofs[d].coupling != Dof_coupling::rigid) return false;
    int count = 0;
    for (const Hand_joint& joint : h.joints) {
      if (joint.dof != d) continue;
      if (joint.type != Joint_type::prismatic || joint.parent_link != 0) return false;
      ++count;
    }
    return count >= 2;
  }

  void stop_dof(int d) {
    m_dof_active[d] = false;
    m_anchor[d] = -1;
    for (std::size_t j = 0; j < m_joint_moving.size(); ++j)
      if (m_hand.hand.joints[j].dof == d) m_joint_moving[j] = false;
  }

  /// stops joint `j` (a contact on its side when `contact`, else a limit)
  void stop_joint(int j, bool contact) {
    if (!m_joint_moving[j]) return;
    const Hand& h = m_hand.hand;
    const int d = h.joints[j].dof;
    switch (h.dofs[d].coupling) {
      case Dof_coupling::rigid:
        if (contact && m_anchor[d] < 0 && centring(d)) {
          m_anchor[d] = j;  // the palm follows this finger; the others keep closing
          return;
        }
        if (m_anchor[d] == j) return;  // the anchored finger stands still in the world already
        stop_dof(d);
        return;
      case Dof_coupling::breakaway:
      case Dof_coupling::independent:
        m_joint_moving[j] = false;
        for (std::size_t k = 0; k < h.joints.size(); ++k)
          if (h.joints[k].dof == d && m_joint_moving[k]) return;
        m_dof_active[d] = false;
        return;
    }
  }

  /// a contact on link `l`: its joint and every joint before it in the chain stop; a moving palm stops
  void stop_link(int l) {
    const bool palm_moving = m_rates.palm.squaredNorm() > 0.0;
    const std::vector<int>& chain = m_hand.links[l].chain;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) stop_joint(*it, true);
    if (palm_moving)
      for (std::size_t d = 0; d < m_anchor.size(); ++d)
        if (m_anchor[d] >= 0) stop_dof(static_cast<int>(d));
  }

  /// a link whose motion changed searches again from the current state; when its joints only
  /// slowed down or stopped (and its chain does not mix rotation and translation), its broad-phase
  /// skips stay valid: they are lower bounds from distances and speed bounds, not from the path
  void invalidate_changed_searches() {
    const Hand& h = m_hand.hand;
    const bool first = m_previous_rates.joints.empty();
    const bool palm_changed = first || m_previous_rates.palm != m_rates.palm;
    std::vector<bool> link_changed(h.links.size(), false);
    for (std::size_t l = 0; l < h.links.size(); ++l) {
      bool changed = palm_changed, slower = !palm_changed;
      for (int j : m_hand.links[l].chain) {
        changed = changed || m_previous_rates.joints[j] != m_rates.joints[j];
        slower = slower && std::abs(m_rates.joints[j]) <= std::abs(m_previous_rates.joints[j]);
      }
      link_changed[l] = changed;
      if (!changed) continue;
      if (!first) m_initial[l] = false;
      Link_search& search = m_searches[l];
      const bool mixed = m_motions[l].angular > 0.0 && m_motions[l].linear > 0.0;
      if (slower && !mixed && search.valid) {
        search.event = infinity;
        search.clear_until = 0.0;
      } else {
        search = Link_search{};
      }
    }
    // a self pair's search follows the motion of both its links along their paths
    for (std::size_t p = 0; p < m_pairs.size(); ++p) {
      const auto [a, b] = m_hand.self_pairs[p];
      if (link_changed[m_hand.shapes[a].link] || link_changed[m_hand.shapes[b].link]) m_pairs[p] = Pair_search{};
    }
    m_previous_rates = m_rates;
  }

  // ---- self-contacts -------------------------------------------------------------------------

  double link_speed(int link, const Prepared_shape& shape, double window) const {
    return m_motions[link].moving ? speed_bound(m_motions[link], shape.centre, shape.radius, window) : 0.0;
  }

  /// returns a step (at most `cap`) within which the pair `(sa, sb)` of links without a
  /// translation cannot close its gap by `room`, from their relative motion: every pair of points
  /// of the two shapes approaches at the normal component of `u(q) = v_b(q) - v_a(q)` (the rigid
  /// velocity field of `a` evaluated at the point `q` of `b`; the `omega_a x (q_b - q_a)` term is
  /// normal to their join), and along the window `|u| <= U0 + K s` with `U0 = |u(c_b)| +
  /// |omega_b - omega_a| r_b` and `K = 2 W_b^2 R_b + W_a^2 R_a + W_a (S_a + S_b)` (the chains'
  /// accelerations; `R` bounds on the distances of `b`'s points to the chains' axes, `S` speed
  /// bounds). Two fingers closing side by side have a small `u`, where the sum of their speeds
  /// would allow only tiny steps. Returns 0 when it does not apply.
  double relative_step(const Prepared_shape& sa, const Prepared_shape& sb, const std::vector<Transform3>& frames,
                       double room, double cap) const {
    const Link_motion& ma = m_motions[sa.link];
    const Link_motion& mb = m_motions[sb.link];
    if (ma.linear > 0.0 || mb.linear > 0.0 || !(room > 0.0)) return 0.0;
    const Hand& h = m_hand.hand;
    const Vector3 cb = frames[sb.link] * sb.centre;
    Vector3 wa = Vector3::Zero(), wb = Vector3::Zero();
    double ra = 0.0;
    for (int j : m_hand.links[sa.link].chain) {
      if (h.joints[j].type != Joint_type::revolute || m_rates.joints[j] == 0.0) continue;
      const Joint_axis axis = joint_axis(h, frames, j);
      wa += m_rates.joints[j] * axis.direction;
      ra = std::max(ra, (cb - axis.point).norm());
    }
    for (int j : m_hand.links[sb.link].chain)
      if (h.joints[j].type == Joint_type::revolute && m_rates.joints[j] != 0.0)
        wb += m_rates.joints[j] * joint_axis(h, frames, j).direction;
    const Vector3 u0 = point_velocity(m_hand, frames, m_rates, sb.link, cb) - point_velocity(m_hand, frames, m_rates, sa.link, cb);
    const double speed_a = link_speed(sa.link, sa, cap), speed_b = link_speed(sb.link, sb, cap);
    double reach_b = 0.0;
    for (double reach : mb.reach) reach_b = std::max(reach_b, reach);
    const double r_b = reach_b + sb.centre.norm() + sb.radius;
    const double r_a = ra + sb.radius + (speed_a + speed_b) * cap;
    const double u = u0.norm() + (wb - wa).norm() * sb.radius;
    const double k = 2.0 * mb.angular * mb.angular * r_b + ma.angular * ma.angular * r_a + ma.angular * (speed_a + speed_b);
    double t = infinity;
    if (k > 0.0) t = 2.0 * room / (u + std::sqrt(u * u + 2.0 * k * room));  // the root of u t + k t^2 / 2 = room
    else if (u > 0.0) t = room / u;
    return std::min(t, cap);
  }

  /// returns the earliest self-contact event (at most `cap`; +infinity when none) and sets
  /// `events` of the links of the pairs that touch then (the moving ones). Each pair with a moving
  /// link is searched from where its last search ended, by conservative advancement along the
  /// current motion (`pair_search`), so that a self pair bounds only its own links' motion, not the
  /// length of every link's search.
  double self_events(const std::vector<Transform3>& frames, double cap, std::vector<double>& events) {
    double first = infinity;
    for (std::size_t p = 0; p < m_hand.self_pairs.size(); ++p) {
      const auto [a, b] = m_hand.self_pairs[p];
      const int la = m_hand.shapes[a].link, lb = m_hand.shapes[b].link;
      if (!m_motions[la].moving && !m_motions[lb].moving) continue;
      Pair_search& pair = m_pairs[p];
      if (!pair.valid) pair = Pair_search{true, 0.0, infinity};
      const double limit = std::min(cap, first) + simultaneous;
      if (pair.event == infinity && pair.clear_until < limit) {
        if (m_memo && m_initial[la] && m_initial[lb]) {
          // both links on the initial motion: resume from what this posture's closings found
          const double event = m_memo->event[p] - m_elapsed;
          if (m_memo->event[p] < infinity) pair.clear_until = pair.event = std::max(event, 0.0);
          else pair.clear_until = std::max(pair.clear_until, m_memo->clear_until[p] - m_elapsed);
          if (pair.event == infinity && pair.clear_until < limit) {
            pair_search(p, frames, limit);
            m_memo->clear_until[p] = std::max(m_memo->clear_until[p], m_elapsed + pair.clear_until);
            if (pair.event < infinity) m_memo->event[p] = m_elapsed + pair.event;
          }
        } else {
          pair_search(p, frames, limit);
        }
      }
      if (pair.event > limit) {
        first = std::min(first, pair.clear_until);  // (a fail-safe may end the search early)
        continue;
      }
      first = std::min(first, pair.event);
    }
    if (first == infinity) return infinity;
    for (std::size_t p = 0; p < m_hand.self_pairs.size(); ++p) {
      const Pair_search& pair = m_pairs[p];
      if (!pair.valid || pair.event > first + simultaneous) continue;
      const auto [a, b] = m_hand.self_pairs[p];
      for (int shape : {a, b}) {
        const int l = m_hand.shapes[shape].link;
        if (m_motions[l].moving) events[l] = std::min(events[l], pair.event);
      }
    }
    return first;
  }

  /// conservative advancement of self pair `p` from its `clear_until` towards `to` along the
  /// current motion: steps `(dist - target_gap tolerance) / (speed_a + speed_b)` (or the longer
  /// `relative_step` of two chains turning together) until `dist < contact_tolerance / 2` while
  /// approaching (the event); a pair within that gap but sliding along or leaving steps by
  /// `contact_tolerance / 2` over its speed. Bounding spheres first: no distance query while they
  /// allow the rest of the window.
  void pair_search(std::size_t p, const std::vector<Transform3>& frames, double to) {
    Pair_search& pair = m_pairs[p];
    const auto [a, b] = m_hand.self_pairs[p];
    const Prepared_shape& sa = m_hand.shapes[a];
    const Prepared_shape& sb = m_hand.shapes[b];
    const double tolerance = m_options.contact_tolerance;
    const double window = std::max(to, pair.clear_until + simultaneous);
    const double speed = link_speed(sa.link, sa, window) + link_speed(sb.link, sb, window);
    if (!(speed > 0.0)) {
      pair.clear_until = infinity;
      return;
    }
    double s = pair.clear_until;
    std::vector<Transform3> at;
    for (int step = 0; step < max_pair_steps && s < to; ++step) {
      const std::vector<Transform3>& posed = s == 0.0 ? frames : (at = link_frames(m_hand, advance(m_state, m_rates, s)));
      const double gap = (posed[sa.link] * sa.centre - posed[sb.link] * sb.centre).norm() - sa.radius - sb.radius;
      const double sphere_step = (gap - target_gap * tolerance) / speed;
      if (sphere_step >= to - s) {
        s = to;
        break;
      }
      const std::optional<Separation> sep = m_hand.self_separation(p, posed, infinity, m_counters);
      if (sep->distance < 0.5 * tolerance) {
        bool approaching = !sep->has_points || sep->distance <= 0.0;
        if (!approaching) {
          const Vector3 normal = sep->on_other - sep->on_shape;
          const Vector3 relative = point_velocity(m_hand, posed, m_rates, sa.link, sep->on_shape) -
                                   point_velocity(m_hand, posed, m_rates, sb.link, sep->on_other);
          approaching = relative.dot(normal) > 1e-6 * relative.norm() * normal.norm();
        }
        if (approaching) {
          pair.clear_until = s;
          pair.event = s;
          return;
        }
        s += 0.5 * tolerance / speed;  // sliding along or leaving
        continue;
      }
      const double room = sep->distance - target_gap * tolerance;
      s += std::max(room / speed, relative_step(sa, sb, posed, room, to - s));
    }
    pair.clear_until = std::min(s, to);  // the fail-safe: searched again from here next interval
    if (s >= to) pair.clear_until = to;
  }

  // ---- the first contact of a link with the scene --------------------------------------------

  double search(int link, double cap) {
    Link_search& cache = m_searches[link];
    if (!cache.valid) {
      cache = Link_search{};
      cache.valid = true;
      const std::vector<int>& shapes = m_hand.links[link].shapes;
      cache.shape_skip.assign(shapes.size(), 0.0);
      cache.cluster_skip.resize(shapes.size());
      cache.cluster_ball.resize(shapes.size());
      cache.cells.resize(shapes.size());
      cache.cell_offset.resize(shapes.size());
      cache.cell_skip.resize(shapes.size());
      cache.group_offset.resize(shapes.size());
      cache.group_skip.resize(shapes.size());
      cache.point_skip.resize(shapes.size());
      cache.points_until.assign(shapes.size(), -infinity);
      for (std::size_t i = 0; i < shapes.size(); ++i)
      {
        cache.cluster_skip[i].assign(m_hand.shapes[shapes[i]].clusters.size(), 0.0);
        cache.cluster_ball[i].assign(m_hand.shapes[shapes[i]].clusters.size(), Free_ball{});
      }
    }
    if (cache.event < infinity) return cache.event <= cap ? cache.event : infinity;
    if (cache.clear_until >= cap) return infinity;
    const double event = m_options.method == Closing_method::rays ? search_rays(link, cache.clear_until, cap, cache)
                                                                  : search_advancement(link, cache.clear_until, cap);
    if (event < infinity) cache.event = event;
    else cache.clear_until = cap;
    return event;
  }

  /// whether some mesh's bounding box lies within `reach` of `point`
  bool near_a_mesh(const Vector3& point, double reach) const { return box_gap(point) <= reach; }

  /// the distance from `point` to the nearest mesh's bounding box
  double box_gap(const Vector3& point) const {
    double gap = infinity;
    for (const Box_3& box : m_hand.scene.boxes)
      gap = std::min(gap, (box.min - point).cwiseMax(point - box.max).cwiseMax(0.0).norm());
    return gap;
  }

  /// the table: the first node interval where the shape's lowest point comes within
  /// `contact_tolerance / 2` while descending, refined by bisection
  double table_event(int link, const Prepared_shape& shape, const std::vector<double>& nodes,
                     const std::vector<Transform3>& poses) const {
    const double z = *m_hand.scene.table_z;
    const double target = 0.5 * m_options.contact_tolerance;
    auto gap_at = [&](double s) {
      return table_gap(*shape.shape, link_frame_at(m_hand, m_state, m_rates, link, s) * shape.shape->pose, z);
    };
    double previous = table_gap(*shape.shape, poses[0] * shape.shape->pose, z);
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
      const double next = table_gap(*shape.shape, poses[k + 1] * shape.shape->pose, z);
      if (next <= target && next < previous) {
        if (previous <= target) return nodes[k];
        double low = nodes[k], high = nodes[k + 1];
        for (int i = 0; i < 40 && high - low > 1e-12 * (1.0 + high); ++i) {
          const double mid = 0.5 * (low + high);
          if (gap_at(mid) > target) low = mid;
          else high = mid;
        }
        return low;
      }
      previous = next;
    }
    return infinity;
  }

  /// rays: chords of the motion from `from` to `to`, cast chunk by chunk (a broad phase on each
  /// chunk's shapes and clusters), chord by chord within a chunk; returns the stop of the first
  /// contact (the touching point `contact_tolerance / 2` along its path before the hit)
  double search_rays(int link, double from, double to, Link_search& cache) {
    const Link_motion& motion = m_motions[link];
    if (!(to > from)) return infinity;
    const double tolerance = m_options.contact_tolerance;
    const double h = motion.angular > 0.0 ? chord_fraction * m_options.max_chord_angle / motion.angular : to - from;
    const int per_chunk = motion.angular > 0.0 ? chords_per_chunk : 1;
    const std::vector<int>& link_shapes = m_hand.links[link].shapes;
    const Grasp_scene::Impl& scene = m_hand.scene;
    double rho = 0.0;
    for (double reach : motion.reach) rho = std::max(rho, reach);
    for (int s : link_shapes) rho = std::max(rho, m_hand.shapes[s].centre.norm() + m_hand.shapes[s].radius);
    const double deviation = chord_deviation(motion, rho + motion.linear * (to - from), std::min(h, to - from));
    const double margin = tolerance + deviation;

    struct Active_cluster {
      const Sample_cluster* cluster;
      double* skip;      // in the search's cache
      Free_ball* ball;   // in the search's cache
      double speed = 0.0;  // bound on the speed of its points in this chunk
    };
    struct Active_shape {
      const Prepared_shape* shape;
      std::vector<Active_cluster> clusters;
      std::vector<std::uint32_t> points;  // feature points near its sweep
      std::vector<double*> point_skip;    // per point: its skip in the search's cache
      std::vector<Transform3> inverse;    // object frame to shape frame, per node
      double speed = 0.0;                 // bound on the speed of the shape's points
      Primitive_distance distance;        // from a point of the shape frame
    };
    // the buffers live on with the thread (a closing calls this per link and event, a posture
    // closes some twenty times): no allocation, and no page faults on the large ray arrays
    struct Scratch {
      std::vector<double> nodes;
      std::vector<Transform3> poses;
      std::vector<Active_shape> active;  // the first `used` are this chunk's
      std::vector<Ray> rays;
      std::vector<std::pair<double, double>> ray_chord;  // per ray: chord start and length in s
      std::vector<std::optional<Ray_hit>> hits;
    };
    static thread_local Scratch scratch;
    std::vector<double>& nodes = scratch.nodes;
    std::vector<Transform3>& poses = scratch.poses;
    std::vector<Ray>& rays = scratch.rays;
    std::vector<std::pair<double, double>>& ray_chord = scratch.ray_chord;
    std::vector<std::optional<Ray_hit>>& hits = scratch.hits;
    for (double s = from; s < to;) {
      // conservative advancement: no shape can touch before the earliest of their broad-phase
      // bounds, so the chunk starts there (the table is checked node by node, so not with a table)
      if (!scene.table_z) {
        const double clear = *std::min_element(cache.shape_skip.begin(), cache.shape_skip.end());
        if (clear >= to) break;
        s = std::max(s, clear);
      }
      nodes.clear();
      poses.clear();
      nodes.push_back(s);
      for (int k = 0; k < per_chunk && nodes.back() < to; ++k) nodes.push_back(std::min(to, nodes.back() + h));
      // the poses at the nodes, computed when a shape needs them (most of a closing's steps,
      // cut short by self pairs, have every shape skipped by its broad-phase bound)
      auto need_poses = [&] {
        if (poses.empty())
          for (double node : nodes) poses.push_back(link_frame_at(m_hand, m_state, m_rates, link, node));
      };
      const int chords = static_cast<int>(nodes.size()) - 1;
      const double chunk_end = nodes.back();
      // the parameter before which `cluster` cannot touch, from the pose at node `k`: its sweep
      // against the meshes' bounding boxes (free), else, inside a mesh's box, the exact distance to
      // the scene within the chunk's reach (a miss: it cannot get there before the chunk's end)
      // (`ball`: the free ball about the centre that the bound found). A mixed motion's speed
      // bound holds for this chunk's window only: its bounds end at the chunk's end.
      const bool mixed = motion.angular > 0.0 && motion.linear > 0.0;
      // (`speed`: the cluster's speed bound in this chunk)
      auto cluster_skip = [&](const Sample_cluster& cluster, double speed, int k, Free_ball& ball) {
        const double at = nodes[k];
        const Vector3 centre = poses[k] * cluster.centre;
        auto until = [&](double clear) { return mixed ? std::min(chunk_end, at + clear / speed) : at + clear / speed; };
        // the free ball of its last bound first: the cluster moved less than its speed bound
        // allowed, so the ball often still clears it past this chord, at no query
        if (ball.radius > -infinity) {
          const double clear = ball.radius - (centre - ball.centre).norm() - cluster.radius - margin;
          if (clear > 0.0 && until(clear) >= nodes[std::min(k + 1, chords)]) return until(clear);
        }
        ball = Free_ball{centre, box_gap(centre)};
        const double gap = ball.radius - cluster.radius - margin;
        if (gap > 0.0) return at + gap / speed;
        const double travel = speed * (chunk_end - at);
        ++m_counters.closest_point_queries;
        const double within = cluster.radius + margin + travel;
        const std::optional<Closest_point> nearest = scene.rays.closest_point(centre, within);
        ball.radius = nearest ? nearest->distance : within;
        const double clear = nearest ? nearest->distance - cluster.radius - margin : travel;
        return clear > 0.0 ? until(clear) : at;
      };
      double best = infinity;
      std::size_t used = 0;
      for (std::size_t i = 0; i < link_shapes.size(); ++i) {
        const Prepared_shape& shape = m_hand.shapes[link_shapes[i]];
        if (scene.table_z) {
          need_poses();
          best = std::min(best, table_event(link, shape, nodes, poses));
        }
        // broad phase: the shape's bounding sphere against every surface of the scene
        if (cache.shape_skip[i] >= chunk_end) continue;
        need_poses();
        if (cache.shape_skip[i] <= s) {
          const double speed = speed_bound(motion, shape.centre, shape.radius, to - s);
          const double reach = shape.radius + speed * (to - s) + margin;
          if (!near_a_mesh(poses[0] * shape.centre, reach)) {
            cache.shape_skip[i] = to;
            continue;
          }
          // the surface point this shape's last query found is at most `known` away: a search
          // radius of `known` finds the same nearest distance and visits fewer triangles. (The
          // bound is the exact distance, not a cheaper lower bound: the next chunk starts at the
          // earliest shape bound, so the chords, and the stops found on them, depend on it.)
          const Vector3 centre = poses[0] * shape.centre;
          const std::optional<Vector3>& last = m_shape_nearest[link_shapes[i]];
          const double known = last ? (centre - *last).norm() * (1.0 + 1e-9) + 1e-9 : infinity;
          if (known - shape.radius - margin <= 0.0) {
            cache.shape_skip[i] = s;  // what the query would give: the sphere is within reach of that point
          } else {
            ++m_counters.closest_point_queries;
            std::optional<Closest_point> nearest = scene.rays.closest_point(centre, std::min(reach, known));
            if (!nearest && known < reach) nearest = scene.rays.closest_point(centre, reach);  // (rounding: never)
            if (!nearest) {
              cache.shape_skip[i] = to;
              continue;
            }
            m_shape_nearest[link_shapes[i]] = nearest->point;
            const double clear = nearest->distance - shape.radius - margin;
            cache.shape_skip[i] = clear > 0.0 ? s + clear / speed : s;
            if (cache.shape_skip[i] >= chunk_end) continue;
          }
        }
        if (used == scratch.active.size()) scratch.active.emplace_back();
        Active_shape& a = scratch.active[used++];
        a.shape = &shape;
        a.clusters.clear();
        a.points.clear();
        a.point_skip.clear();
        a.inverse.clear();
        for (std::size_t c = 0; c < shape.clusters.size(); ++c) {
          const Sample_cluster& cluster = shape.clusters[c];
          double& skip = cache.cluster_skip[i][c];
          if (skip >= chunk_end) continue;
          Free_ball& ball = cache.cluster_ball[i][c];
          const double speed = speed_bound(motion, cluster.centre, cluster.radius, chunk_end - s);
          if (skip <= s) {
            skip = cluster_skip(cluster, speed, 0, ball);
            if (skip >= chunk_end) continue;
          }
          a.clusters.push_back({&cluster, &skip, &ball, speed});
        }
        // the scene's feature points that the shape's sweep may reach: their grid cells listed once
        // for the rest of the window, each cell and each point skipped until the shape's travel
        // could bring it within reach (the gap from a fixed point closes at most as fast as the
        // shape's points move)
        const Point_grid& grid = scene.feature_grid;
        const Vector3 c0 = poses[0] * shape.centre;
        const double speed = speed_bound(motion, shape.centre, shape.radius, to - s);
        if (cache.points_until[i] < chunk_end) {
          const double within = shape.radius + speed * (to - s) + margin + grid.cell_radius();
          cache.cells[i].clear();
          cache.cell_offset[i].clear();
          cache.group_offset[i].clear();
          std::uint32_t offset = 0, group_offset = 0;
          grid.for_each_cell_in_box(Box_3{c0 - Vector3::Constant(within), c0 + Vector3::Constant(within)},
                                    [&](std::uint32_t c) {
                                      if ((grid.cells()[c].centre - c0).squaredNorm() > within * within) return;
                                      cache.cells[i].push_back(c);
                                      cache.cell_offset[i].push_back(offset);
                                      cache.group_offset[i].push_back(group_offset);
                                      offset += grid.cells()[c].end - grid.cells()[c].begin;
                                      group_offset += grid.cells()[c].group_end - grid.cells()[c].group_begin;
                                    });
          cache.cell_skip[i].assign(cache.cells[i].size(), -infinity);
          cache.group_skip[i].assign(group_offset, -infinity);
          cache.point_skip[i].assign(offset, -infinity);
          cache.points_until[i] = to;
        }
        const Transform3 to_shape = (poses[0] * shape.shape->pose).inverse();
        a.distance = Primitive_distance(shape.shape->geometry);
        auto distance_to_shape = [&](const Vector3& p) { return a.distance(to_shape * p); };
        auto skip_after = [&](double d) { return d > margin ? s + (d - margin) / speed : s; };
        a.speed = speed;
        for (std::size_t ci = 0; ci < cache.cells[i].size(); ++ci) {
          double& cell_skip = cache.cell_skip[i][ci];
          if (cell_skip >= chunk_end) continue;
          const Point_grid::Cell& cell = grid.cells()[cache.cells[i][ci]];
          if (cell_skip <= s) {
            cell_skip = skip_after(distance_to_shape(cell.centre) - grid.cell_radius());
            if (cell_skip >= chunk_end) continue;
          }
          // the cell's groups, then the points of the groups that may be reached in this chunk
          for (std::uint32_t g = cell.group_begin; g < cell.group_end; ++g) {
            double& group_skip = cache.group_skip[i][cache.group_offset[i][ci] + (g - cell.group_begin)];
            if (group_skip >= chunk_end) continue;
            const Point_grid::Group& group = grid.groups()[g];
            if (group_skip <= s && group.end - group.begin > 1) {  // (a lone point is bounded below)
              group_skip = skip_after(distance_to_shape(group.centre) - group.radius);
              if (group_skip >= chunk_end) continue;
            }
            for (std::uint32_t q = group.begin; q < group.end; ++q) {
              double& skip = cache.point_skip[i][cache.cell_offset[i][ci] + (q - cell.begin)];
              if (skip >= chunk_end) continue;
              const std::uint32_t point = grid.grouped()[q];
              if (skip <= s) {
                skip = skip_after(distance_to_shape(scene.feature_points[point]));
                if (skip >= chunk_end) continue;
              }
              a.points.push_back(point);
              a.point_skip.push_back(&skip);
            }
          }
        }
        if (!a.points.empty())
          for (const Transform3& pose : poses) a.inverse.push_back((pose * shape.shape->pose).inverse());
      }
      if (used == 0) {  // nothing to cast in this chunk
        if (best < infinity) return std::max(best, 0.0);
        s = chunk_end;
        continue;
      }
      const std::span<Active_shape> active(scratch.active.data(), used);
      // chord by chord: the first chord with a hit holds the earliest contact
      for (int k = 0; k < chords && nodes[k] < best; ++k) {
        const double step = nodes[k + 1] - nodes[k];
        rays.clear();
        ray_chord.clear();
        double found = infinity;
        // the chord's motion in the link frame at its start: a sample's chord is `relative * p - p`
        // there, so the back-facing test needs no world coordinates (rotations keep lengths and
        // angles) and only the samples that cast are posed
        const Transform3 relative = poses[k].inverse() * poses[k + 1];
        const Eigen::Matrix3d turn = relative.linear(), rotation = poses[k].linear();
        const Vector3 shift = relative.translation(), origin = poses[k].translation();
        for (Active_shape& a : active) {
          const Prepared_shape& shape = *a.shape;
          // a cluster or point whose bound ran out before this chord is bounded again from this
          // chord's start: only those near a surface cast rays
          for (Active_cluster& ac : a.clusters) {
            if (*ac.skip >= nodes[k + 1]) continue;
            if (k > 0 && *ac.skip <= nodes[k] && (*ac.skip = cluster_skip(*ac.cluster, ac.speed, k, *ac.ball)) >= nodes[k + 1])
              continue;
            // a sample whose chord lies inside the cluster's free ball (shrunk by the margin) has
            // no surface to hit: not cast. Inside for sure when its distance from the cluster's
            // centre is below `inner` (the ball's radius, less the centre's distance from the
            // ball's centre and a bound on the chord's length); else both chord ends are tested.
            const double free = ac.ball->radius - margin;
            const double free_squared = free > 0.0 ? free * free : -1.0;
            const Vector3 centre_now = rotation * ac.cluster->centre + origin;
            const double inner = free - (centre_now - ac.ball->centre).norm() - ac.speed * step;
            const double inner_squared = inner > 0.0 ? inner * inner : -1.0;
            const Vector3& centre = ac.cluster->centre;
            for (std::size_t n = ac.cluster->begin; n < ac.cluster->end; ++n) {
              const Shape_sample& sample = shape.samples[n];
              if ((sample.point - centre).squaredNorm() < inner_squared) continue;
              const Vector3 local = turn * sample.point + shift - sample.point;
              // squared: a chord longer than 1e-12 and, unless a feature, not moving against the
              // normal by more than `back_facing` of its length
              const double squared = local.squaredNorm();
              if (!(squared > 1e-24)) continue;
              if (!sample.feature) {
                const double facing = sample.normal.dot(local);
                if (facing < 0.0 && facing * facing > back_facing * back_facing * squared) continue;
              }
              const Vector3 start = rotation * sample.point + origin, chord = rotation * local;
              if ((start - ac.ball->centre).squaredNorm() < free_squared &&
                  (start + chord - ac.ball->centre).squaredNorm() < free_squared)
                continue;
              rays.push_back(Ray{start, chord, 0.0, 1.0});
              ray_chord.emplace_back(nodes[k], step);
            }
          }
          // reverse rays: the feature points along the inverse motion, against the shape
          for (std::size_t q = 0; q < a.points.size(); ++q) {
            double& skip = *a.point_skip[q];
            if (skip >= nodes[k + 1]) continue;
            const std::uint32_t point = a.points[q];
            const Vector3& p = scene.feature_points[point];
            const Vector3 here = a.inverse[k] * p;
            if (k > 0 && skip <= nodes[k]) {
              const double d = a.distance(here);
              skip = d > margin ? nodes[k] + (d - margin) / a.speed : nodes[k];
              if (skip >= nodes[k + 1]) continue;
            }
            const Vector3 there = a.inverse[k + 1] * p;
            ++m_counters.rays;
            if (const std::optional<double> lambda = segment_entry(shape.shape->geometry, shape.mesh_rays.get(), here, there)) {
              const Vector3 along = there - here;
              const Vector3 normal = surface_normal(shape.shape->geometry, here + *lambda * along);
              found = std::min(found, nodes[k] + (*lambda - stop_margin(tolerance, normal, along)) * step);
            }
          }
        }
        // a translating box: its edges against the scene's sharp edges, exactly (the samples and the
        // feature points along edges leave an edge-edge contact up to a spacing times a slope)
        if (motion.angular == 0.0) {
          const Vector3 t = poses[k + 1].translation() - poses[k].translation();
          for (const Active_shape& a : active) {
            if (a.shape->edges.empty()) continue;
            const Vector3 c = poses[k] * a.shape->centre;
            const Vector3 reach = Vector3::Constant(a.shape->radius + margin);
            const Box_3 swept{c.cwiseMin(c + t) - reach, c.cwiseMax(c + t) + reach};
            scene.edge_grid.for_each_in_box(swept, scene.feature_edges, [&](std::uint32_t e) {
              const Feature_edge& edge = scene.feature_edges[e];
              for (const auto& [e0, e1] : a.shape->edges) {
                const Vector3 b0 = poses[k] * e0, b1 = poses[k] * e1;
                ++m_counters.rays;
                if (const std::optional<double> lambda = edge_edge_translation(b0, b1, t, edge.a, edge.b)) {
                  const Vector3 normal = (b1 - b0).cross(edge.b - edge.a);
                  found = std::min(found, nodes[k] + (*lambda - stop_margin(tolerance, normal, t)) * step);
                }
              }
            });
          }
        }
        if (!rays.empty()) {
          hits.assign(rays.size(), std::nullopt);
          scene.rays.first_hits(rays, hits);
          m_counters.rays += rays.size();
          for (std::size_t r = 0; r < rays.size(); ++r) {
            if (!hits[r]) continue;
            const Ray_hit& hit = *hits[r];
            if (scene.closed[hit.geometry] && hit.normal.dot(rays[r].direction) >= 0.0) continue;  // leaving a solid
            const double t = refine_hit(scene.mesh(hit.geometry), hit.triangle, rays[r].origin, rays[r].direction, hit.t);
            found = std::min(found, ray_chord[r].first + (t - stop_margin(tolerance, hit.normal, rays[r].direction)) *
                                                             ray_chord[r].second);
          }
        }
        best = std::min(best, found);
        if (found < infinity) break;
      }
      if (best < infinity) return std::max(best, 0.0);
      s = chunk_end;
    }
    return infinity;
  }

  /// conservative advancement with FCL: steps `(dist - contact_tolerance / 4) / speed_max` until
  /// `dist < contact_tolerance / 2`
  double search_advancement(int link, double from, double to) {
    const Link_motion& motion = m_motions[link];
    const double tolerance = m_options.contact_tolerance;
    const std::vector<int>& link_shapes = m_hand.links[link].shapes;
    double s = from;
    for (int step = 0; step < max_ca_steps && s < to; ++step) {
      const Transform3 frame = link_frame_at(m_hand, m_state, m_rates, link, s);
      double distance = infinity;
      Separation nearest;
      for (int si : link_shapes) {
        const Transform3 world = m_hand.shape_world(si, frame);
        const Separation sep = m_hand.object_separation(si, world, false, m_counters);
        if (sep.distance < distance) {
          distance = sep.distance;
          nearest = sep;
        }
        const double obstacles = m_hand.scene_penetration(si, world, infinity, m_counters);
        if (obstacles < distance) {
          distance = obstacles;
          nearest = Separation{};
          nearest.distance = obstacles;  // direction unknown: treated as approaching
        }
      }
      double speed = 0.0;
      for (int si : link_shapes)
        speed = std::max(speed, speed_bound(motion, m_hand.shapes[si].centre, m_hand.shapes[si].radius, to - s));
      if (!(speed > 0.0)) return infinity;
      if (distance < 0.5 * tolerance) {
        bool approaching = !nearest.has_points || nearest.distance <= 0.0;
        if (!approaching) {
          const Hand_state at = advance(m_state, m_rates, s);
          const std::vector<Transform3> at_frames = link_frames(m_hand, at);
          const Vector3 velocity = point_velocity(m_hand, at_frames, m_rates, link, nearest.on_shape);
          const Vector3 normal = nearest.on_other - nearest.on_shape;
          approaching = velocity.dot(normal) > 1e-6 * velocity.norm() * normal.norm();  // not sliding along
        }
        if (approaching) return s;
        s += 0.5 * tolerance / speed;  // sliding along or leaving the surface
        continue;
      }
      s += (distance - target_gap * tolerance) / speed;
    }
    return s < to ? s : infinity;  // the fail-safe stops the link where it is
  }

  /// the most negative signed distance of `link` to the object, the obstacles and the table
  double link_penetration(int link, const Transform3& frame) {
    double worst = infinity;
    for (int s : m_hand.links[link].shapes) {
      const Prepared_shape& shape = m_hand.shapes[s];
      const Transform3 world = m_hand.shape_world(s, frame);
      ++m_counters.closest_point_queries;
      if (m_hand.scene.rays.closest_point(frame * shape.centre, shape.radius)) {
        worst = std::min(worst, m_hand.object_separation(s, world, false, m_counters).distance);
        worst = std::min(worst, m_hand.scene_penetration(s, world, 0.0, m_counters));
      } else if (m_hand.scene.table_z) {
        worst = std::min(worst, table_gap(*shape.shape, world, *m_hand.scene.table_z));
      }
    }
    return worst;
  }

  /// the slow path: a moving link that overlaps something at the end of the interval gets an event
  /// where it first touches; returns the (possibly shortened) interval
  double verify_interval(std::vector<double>& events, double ds) {
    if (!(ds > 0.0)) return ds;
    double shortest = ds;
    for (std::size_t l = 0; l < m_hand.links.size(); ++l) {
      if (!m_verify[l] || !m_motions[l].moving || m_hand.links[l].shapes.empty()) continue;
      const int link = static_cast<int>(l);
      if (link_penetration(link, link_frame_at(m_hand, m_state, m_rates, link, ds)) >= 0.0) continue;
      const double floor = std::min(0.0, link_penetration(link, link_frame_at(m_hand, m_state, m_rates, link, 0.0)));
      const double lambda = bisect_feasible(
          [&](double f) { return link_penetration(link, link_frame_at(m_hand, m_state, m_rates, link, f * ds)) >= floor; },
          1e-7);
      events[l] = std::min(events[l], lambda * ds);
      shortest = std::min(shortest, events[l]);
    }
    return shortest;
  }

  const Prepared_hand& m_hand;
  const Closing_options& m_options;
  Query_counters& m_counters;
  std::vector<bool> m_verify;  // per link, or empty
  Hand_state m_state;
  std::vector<bool> m_joint_moving;
  std::vector<bool> m_dof_active;
  std::vector<int> m_anchor;  // per DOF: the joint of the finger a centred parallel jaw keeps in place
  Hand_rates m_rates;
  Hand_rates m_previous_rates;
  std::vector<Link_motion> m_motions;
  std::vector<Link_search> m_searches;
  std::vector<Pair_search> m_pairs;  // per self pair
  Self_pair_memo* m_memo = nullptr;
  std::vector<bool> m_initial;  // per link: its motion has not changed since the closing's start
  std::vector<std::optional<Vector3>> m_shape_nearest;  // per hand shape: the surface point its last bound found
  double m_elapsed = 0.0;       // the closing parameter advanced since the start
};

// ---- validation ------------------------------------------------------------------------------

/// returns the most negative signed distance of the links in `affected` to the object, the
/// obstacles, the table and the other links
double worst_distance(const Prepared_hand& hand, const std::vector<Transform3>& frames, const std::vector<bool>& affected,
                      Query_counters& counters) {
  double worst = infinity;
  for (std::size_t s = 0; s < hand.shapes.size(); ++s) {
    const Prepared_shape& shape = hand.shapes[s];
    if (!affected[shape.link]) continue;
    const Transform3 world = hand.shape_world(static_cast<int>(s), frames[shape.link]);
    ++counters.closest_point_queries;
    if (hand.scene.rays.closest_point(frames[shape.link] * shape.centre, shape.radius)) {
      worst = std::min(worst, hand.object_separation(static_cast<int>(s), world, false, counters).distance);
      worst = std::min(worst, hand.scene_penetration(static_cast<int>(s), world, 0.0, counters));
    } else if (hand.scene.table_z) {
      worst = std::min(worst, table_gap(*shape.shape, world, *hand.scene.table_z));
    }
  }
  for (std::size_t p = 0; p < hand.self_pairs.size(); ++p) {
    const auto [a, b] = hand.self_pairs[p];
    if (!affected[hand.shapes[a].link] && !affected[hand.shapes[b].link]) continue;
    if (const std::optional<Separation> sep = hand.self_separation(p, frames, 0.0, counters))
      worst = std::min(worst, sep->distance);
  }
  return worst;
}

/// bisects back the joints of offending links (GraspIt `interpolateJoints`) until they no longer
/// overlap (or, when the start of the closing already did within the tolerance, no deeper)
Hand_state validate(const Prepared_hand& hand, const Hand_state& start, Hand_state final_state, Query_counters& counters) {
  const double tolerance = hand.options.penetration_tolerance;
  std::vector<bool> offending;
  if (!hand.collides(link_frames(hand, final_state), tolerance, true, counters, &offending)) return final_state;
  const Hand& h = hand.hand;
  const bool palm_moved = (start.palm.translation() - final_state.palm.translation()).norm() > 0.0;
  // groups: one per finger (first joint of the chain); the palm, or a moved palm, is one group of everything
  std::vector<int> roots;
  for (std::size_t l = 0; l < h.links.size(); ++l) {
    if (!offending[l]) continue;
    const int root = (l == 0 || palm_moved) ? -1 : hand.links[l].chain.front();
    if (std::find(roots.begin(), roots.end(), root) == roots.end()) roots.push_back(root);
  }
  if (std::find(roots.begin(), roots.end(), -1) != roots.end()) roots.assign(1, -1);
  for (int root : roots) {
    std::vector<bool> joints(h.joints.size(), false), affected(h.links.size(), false);
    for (std::size_t l = 0; l < h.links.size(); ++l) {
      const std::vector<int>& chain = hand.links[l].chain;
      if (root == -1 || (!chain.empty() && chain.front() == root)) {
        affected[l] = true;
        for (int j : chain) joints[j] = true;
      }
    }
    std::vector<bool> dofs(h.dofs.size(), false);
    for (std::size_t j = 0; j < h.joints.size(); ++j)
      if (joints[j] && h.joints[j].dof >= 0) dofs[h.joints[j].dof] = true;
    auto at = [&](double lambda) {
      Hand_state state = final_state;
      for (std::size_t j = 0; j < h.joints.size(); ++j)
        if (joints[j]) state.joints[j] = start.joints[j] + lambda * (final_state.joints[j] - start.joints[j]);
      for (std::size_t d = 0; d < h.dofs.size(); ++d)
        if (dofs[d]) state.dofs[d] = start.dofs[d] + lambda * (final_state.dofs[d] - start.dofs[d]);
      if (root == -1)
        state.palm.translation() =
            start.palm.translation() + lambda * (final_state.palm.translation() - start.palm.translation());
      return state;
    };
    const double at_start = worst_distance(hand, link_frames(hand, at(0.0)), affected, counters);
    const double floor = at_start >= 0.0 ? 0.0 : std::max(at_start, -tolerance);
    const double lambda = bisect_feasible(
        [&](double l) { return worst_distance(hand, link_frames(hand, at(l)), affected, counters) >= floor; }, 1e-6);
    final_state = at(lambda);
  }
  return final_state;
}

}  // namespace

Closed_state close_fingers(const Prepared_hand& hand, const Hand_state& start, Query_counters& counters,
                           Self_pair_memo* memo) {
  // the fast path: motion by the options' method only, then one validation; a link that slipped
  // past a contact between samples (an edge-edge contact) sends the closing down the slow path
  const Closing_options& options = hand.options;
  Closed_state closed{Closing(hand, start, counters, {}, memo).run(), {}};
  closed.report = hand.report(link_frames(hand, closed.state), options.contact_tolerance, options.penetration_tolerance, counters);
  if (!closed.report.any_offending) return closed;
  // the slow path checks the offending links and every link their chains move
  std::vector<bool> verify = closed.report.offending;
  for (std::size_t l = 0; l < hand.links.size(); ++l)
    for (std::size_t m = 0; m < hand.links.size(); ++m)
      if (closed.report.offending[m] && !hand.links[m].chain.empty() && !hand.links[l].chain.empty() &&
          hand.links[l].chain.front() == hand.links[m].chain.front())
        verify[l] = true;
  closed.state = validate(hand, start, Closing(hand, start, counters, verify, memo).run(), counters);
  closed.report = hand.report(link_frames(hand, closed.state), options.contact_tolerance, options.penetration_tolerance, counters);
  return closed;
}

}  // namespace poinsot::detail
