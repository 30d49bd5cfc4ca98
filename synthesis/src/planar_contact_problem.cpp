#include "planar_contact_problem.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/wrench.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace poinsot::detail {
namespace {

constexpr double non_closure_penalty = 5.0;

double wrap(double s) {
  const double t = s - std::floor(s);
  return t >= 1.0 ? 0.0 : t;
}

void validate_intervals(const std::vector<Boundary_interval>& intervals, const std::string& where) {
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    const Boundary_interval& interval = intervals[k];
    if (!(std::isfinite(interval.begin) && std::isfinite(interval.end) && interval.begin >= 0.0 &&
          interval.begin <= 1.0 && interval.end >= 0.0 && interval.end <= 1.0))
      throw Error(where + " interval " + std::to_string(k) + ": begin and end must be in [0, 1]");
  }
  if (!intervals.empty() && std::all_of(intervals.begin(), intervals.end(),
                                        [](const Boundary_interval& i) { return i.length() <= 0.0; }))
    throw Error(where + ": every allowed interval is empty");
}

}  // namespace

double distance_to_hull(const Wrenches_2& points) {
  const Eigen::Index count = points.cols();
  Eigen::Index start = 0;
  for (Eigen::Index j = 1; j < count; ++j)
    if (points.col(j).squaredNorm() < points.col(start).squaredNorm()) start = j;
  Eigen::Vector3d x = points.col(start);
  for (int iteration = 0; iteration < 40; ++iteration) {
    Eigen::Index best = 0;
    double lowest = points.col(0).dot(x);
    for (Eigen::Index j = 1; j < count; ++j) {
      const double value = points.col(j).dot(x);
      if (value < lowest) lowest = value, best = j;
    }
    const double gap = x.squaredNorm() - lowest;  // Frank-Wolfe duality gap
    if (gap <= 1e-10) break;
    const Eigen::Vector3d direction = points.col(best) - x;
    const double length2 = direction.squaredNorm();
    if (length2 <= 0.0) break;
    const double step = std::clamp(-x.dot(direction) / length2, 0.0, 1.0);
    x += step * direction;
  }
  return x.norm();
}

/// returns det(G^T G) of the locators' locating matrix (SPEC 11): rows `[n, (c - o) x n / r_max]`
/// with unit normals. Floating point.
double scaled_d_optimality(const Grasp_2& grasp, const std::vector<bool>& clamp) {
  Eigen::Matrix3d normal_matrix = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < grasp.contacts.size(); ++i) {
    if (!clamp.empty() && clamp[i]) continue;
    const Vector2 n = unit_normal(grasp.contacts[i]);
    const Vector2 r = (grasp.contacts[i].point - grasp.origin) / grasp.r_max;
    const Eigen::Vector3d g(n.x(), n.y(), r.x() * n.y() - r.y() * n.x());
    normal_matrix += g * g.transpose();
  }
  return normal_matrix.determinant();
}

Planar_contact_problem::Planar_contact_problem(const Planar_boundary& boundary, const Planar_synthesis_options& options)
    : m_boundary(boundary), m_options(options), m_contacts(options.contacts), m_checker([&] {
        Geometric_options geometric = options.geometric;
        // The hot loop needs the verdict, and Q_G only when it is the objective.
        geometric.compute_quality = options.objective == Planar_objective::q_g;
        geometric.keep_polygon = false;
        geometric.compute_certificate = false;
        return geometric;
      }()) {
  if (m_contacts < 1) throw Error("synthesis needs at least 1 contact, got " + std::to_string(m_contacts));
  if (!options.contact_mu.empty() && static_cast<int>(options.contact_mu.size()) != m_contacts)
    throw Error("per-contact friction lists " + std::to_string(options.contact_mu.size()) + " values for " +
                std::to_string(m_contacts) + " contacts");
  m_mu = options.contact_mu.empty() ? std::vector<double>(m_contacts, options.mu) : options.contact_mu;
  for (int i = 0; i < m_contacts; ++i)
    if (!(std::isfinite(m_mu[i]) && m_mu[i] >= 0.0))
      throw Error("contact " + std::to_string(i) + ": friction mu must be finite and >= 0");
  const Planar_constraints& constraints = options.constraints;
  validate_intervals(constraints.shared_intervals, "shared");
  if (!constraints.contact_intervals.empty() && static_cast<int>(constraints.contact_intervals.size()) != m_contacts)
    throw Error("per-contact intervals are given for " + std::to_string(constraints.contact_intervals.size()) +
                " contacts, not " + std::to_string(m_contacts));
  m_intervals.assign(m_contacts, constraints.shared_intervals);
  for (std::size_t i = 0; i < constraints.contact_intervals.size(); ++i) {
    validate_intervals(constraints.contact_intervals[i], "contact " + std::to_string(i));
    if (!constraints.contact_intervals[i].empty()) m_intervals[i] = constraints.contact_intervals[i];
  }
  if (!(std::isfinite(constraints.min_arc_spacing) && constraints.min_arc_spacing >= 0.0))
    throw Error("minimum arc-length spacing must be finite and >= 0");
  if (!(std::isfinite(constraints.min_euclidean_spacing) && constraints.min_euclidean_spacing >= 0.0))
    throw Error("minimum Euclidean spacing must be finite and >= 0");
  if (!options.clamp.empty() && static_cast<int>(options.clamp.size()) != m_contacts)
    throw Error("the clamp roles list " + std::to_string(options.clamp.size()) + " values for " + std::to_string(m_contacts) +
                " contacts");
  if (options.objective == Planar_objective::d_optimality &&
      m_contacts - std::count(options.clamp.begin(), options.clamp.end(), true) < 3)
    throw Error("the D-optimality objective needs at least 3 locators");
  if (options.top < 1) throw Error("top must be >= 1");
  if (!(std::isfinite(options.distinct_distance) && options.distinct_distance > 0.0 && options.distinct_distance <= 0.5))
    throw Error("distinct distance must be in (0, 0.5]");
  for (int i = 1; i < m_contacts; ++i) {
    const bool same_intervals =
        m_intervals[i].size() == m_intervals[0].size() &&
        std::equal(m_intervals[i].begin(), m_intervals[i].end(), m_intervals[0].begin(),
                   [](const Boundary_interval& a, const Boundary_interval& b) { return a.begin == b.begin && a.end == b.end; });
    const bool same_role = options.clamp.empty() || options.clamp[i] == options.clamp[0];
    if (m_mu[i] != m_mu[0] || !same_intervals || !same_role) m_interchangeable = false;
  }
  m_grasp.origin = boundary.centroid();
  m_grasp.r_max = boundary.r_max();
  m_grasp.contacts.resize(m_contacts);
}

double Planar_contact_problem::sample_allowed(int contact, Random& random) const {
  const std::vector<Boundary_interval>& intervals = m_intervals[contact];
  if (intervals.empty()) return random.uniform();
  double total = 0.0;
  for (const Boundary_interval& interval : intervals) total += interval.length();
  double pick = random.uniform() * total;
  for (const Boundary_interval& interval : intervals) {
    const double length = interval.length();
    if (length <= 0.0) continue;
    if (pick < length) return wrap(interval.begin + pick);
    pick -= length;
  }
  for (auto it = intervals.rbegin(); it != intervals.rend(); ++it)
    if (it->length() > 0.0) return wrap(it->begin);
  return 0.0;
}

std::optional<Boundary_point> Planar_contact_problem::allowed_point(int contact, double s) const {
  const std::vector<Boundary_interval>& intervals = m_intervals[contact];
  if (!intervals.empty() &&
      std::none_of(intervals.begin(), intervals.end(), [s](const Boundary_interval& i) { return i.contains(s); }))
    return std::nullopt;
  Boundary_point point = m_boundary.at(s);
  if (!point.valid) return std::nullopt;
  return point;
}

bool Planar_contact_problem::spacing_ok(const State& state, int moved) const {
  const Planar_constraints& constraints = m_options.constraints;
  if (constraints.min_arc_spacing <= 0.0 && constraints.min_euclidean_spacing <= 0.0) return true;
  const double perimeter = m_boundary.perimeter();
  for (int i = 0; i < m_contacts; ++i) {
    for (int j = i + 1; j < m_contacts; ++j) {
      if (moved >= 0 && i != moved && j != moved) continue;
      if (Planar_boundary::circular_distance(state.s[i], state.s[j]) * perimeter < constraints.min_arc_spacing) return false;
      if ((state.points[i].point - state.points[j].point).norm() < constraints.min_euclidean_spacing) return false;
    }
  }
  return true;
}

Planar_contact_problem::State Planar_contact_problem::random_state(Random& random) {
  State state{std::vector<double>(m_contacts), std::vector<Boundary_point>(m_contacts)};
  for (int attempt = 0; attempt < 1000; ++attempt) {
    bool placed = true;
    for (int i = 0; i < m_contacts && placed; ++i) {
      placed = false;
      for (int draw = 0; draw < 100 && !placed; ++draw) {
        state.s[i] = sample_allowed(i, random);
        if (const auto point = allowed_point(i, state.s[i])) state.points[i] = *point, placed = true;
      }
    }
    if (placed && spacing_ok(state, -1)) return state;
  }
  throw Error("the constraints leave no room for " + std::to_string(m_contacts) +
              " contacts: 1000 random draws found no layout within the allowed intervals, away from corners and "
              "respecting the minimum spacing");
}

Planar_contact_problem::State Planar_contact_problem::neighbour(const State& state, double ratio, Random& random) {
  State next = state;
  const int contact = static_cast<int>(random.index(static_cast<std::uint64_t>(m_contacts)));
  const double sigma = std::max(1e-3, 0.15 * std::sqrt(ratio));
  for (int attempt = 0; attempt < 50; ++attempt) {
    next.s[contact] =
        random.uniform() < 0.1 ? sample_allowed(contact, random) : wrap(state.s[contact] + sigma * random.normal());
    const auto point = allowed_point(contact, next.s[contact]);
    if (!point) continue;
    next.points[contact] = *point;
    if (spacing_ok(next, contact)) return next;
  }
  return state;
}

Grasp_2 Planar_contact_problem::grasp(const std::vector<double>& s) const {
  Grasp_2 result;
  result.origin = m_boundary.centroid();
  result.r_max = m_boundary.r_max();
  result.contacts.resize(m_contacts);
  for (int i = 0; i < m_contacts; ++i) {
    const Boundary_point point = m_boundary.at(s[i]);
    result.contacts[i] = Contact_2{point.point, point.normal, m_mu[i]};
  }
  return result;
}

double Planar_contact_problem::objective_of_energy(double energy) const {
  switch (m_options.objective) {
    case Planar_objective::q_g: return -energy;
    case Planar_objective::lp: return -1.0 / energy - 1.0;
    case Planar_objective::r_ball: return -energy;
    case Planar_objective::d_optimality: return -energy;
  }
  return -energy;
}

double Planar_contact_problem::energy(const State& state) {
  ++m_evaluations;
  for (int i = 0; i < m_contacts; ++i) m_grasp.contacts[i] = Contact_2{state.points[i].point, state.points[i].normal, m_mu[i]};
  const Geometric_result& result = m_checker.check(m_grasp);
  if (!result.verdict.force_closure()) return non_closure_penalty + distance_to_hull(primitive_wrenches(m_grasp));
  if (m_first_closure < 0) m_first_closure = m_evaluations;
  double objective = 0.0, energy = 0.0;
  switch (m_options.objective) {
    case Planar_objective::q_g:
      objective = result.verdict.quality.q_g.value_or(-4.0);
      energy = -objective;
      break;
    case Planar_objective::lp: {
      const Verdict lp = m_lp_checker.check(m_grasp);
      // The geometric test decided closure; without an LP optimum the layout scores worst.
      objective = lp.quality.lp_mean.value_or(std::numeric_limits<double>::infinity());
      energy = std::isfinite(objective) ? -1.0 / (1.0 + objective) : 0.0;
      break;
    }
    case Planar_objective::r_ball: {
      Hull_options measures;
      measures.compute_linf = false;  // the objective is the L1 r_ball only
      const Verdict hull = check_hull(m_grasp, measures);
      objective = hull.quality.r_ball_l1.value_or(0.0);
      energy = -objective;
      break;
    }
    case Planar_objective::d_optimality:
      objective = scaled_d_optimality(m_grasp, m_options.clamp);
      energy = -objective;
      break;
  }
  archive_layout(state.s, energy, objective);
  return energy;
}

void Planar_contact_problem::archive_layout(const std::vector<double>& state, double energy, double objective) {
  const std::size_t capacity = static_cast<std::size_t>(m_options.top);
  if (m_archive.size() == capacity &&
      std::none_of(m_archive.begin(), m_archive.end(), [&](const Archived_layout& a) { return energy < a.energy; }))
    return;
  // A better layout replaces every archived one it is not distinct from; a worse one near an
  // archived layout is dropped. The archive stays pairwise distinct.
  for (const Archived_layout& kept : m_archive)
    if (kept.energy <= energy && layout_distance(kept.s, state, m_interchangeable) < m_options.distinct_distance) return;
  std::erase_if(m_archive, [&](const Archived_layout& kept) {
    return layout_distance(kept.s, state, m_interchangeable) < m_options.distinct_distance;
  });
  m_archive.push_back({state, energy, objective});
  std::stable_sort(m_archive.begin(), m_archive.end(),
                   [](const Archived_layout& a, const Archived_layout& b) { return a.energy < b.energy; });
  if (m_archive.size() > capacity) m_archive.resize(capacity);
}

std::vector<Archived_layout> Planar_contact_problem::archive() const { return m_archive; }

}  // namespace poinsot::detail
