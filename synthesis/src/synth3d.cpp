#include <poinsot/geometry/error.h>
#include <poinsot/geometry/wrench.h>
#include <poinsot/synthesis/synth3d.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>
#include <sstream>
#include <tuple>
#include <unordered_map>

namespace poinsot {

std::string_view objective_name(Spatial_objective objective) {
  switch (objective) {
    case Spatial_objective::q1:
      return "q1";
    case Spatial_objective::q2:
      return "q2";
    case Spatial_objective::r_ball:
      return "rball";
    case Spatial_objective::d_optimal:
      return "dopt";
  }
  return "q1";
}

Spatial_objective parse_spatial_objective(std::string_view name) {
  if (name == "q1") return Spatial_objective::q1;
  if (name == "q2") return Spatial_objective::q2;
  if (name == "rball") return Spatial_objective::r_ball;
  if (name == "dopt") return Spatial_objective::d_optimal;
  throw Error("unknown objective '" + std::string(name) + "' (expected q1, q2, rball or dopt)");
}

std::string_view contact_role_name(Contact_role role) {
  switch (role) {
    case Contact_role::finger:
      return "finger";
    case Contact_role::locator:
      return "locator";
    case Contact_role::clamp:
      return "clamp";
  }
  return "finger";
}

double hausdorff_distance(const std::vector<Vector3>& a, const std::vector<Vector3>& b) {
  auto directed = [](const std::vector<Vector3>& from, const std::vector<Vector3>& to) {
    double largest = 0.0;
    for (const Vector3& p : from) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vector3& q : to) nearest = std::min(nearest, (p - q).squaredNorm());
      largest = std::max(largest, nearest);
    }
    return std::sqrt(largest);
  };
  return std::max(directed(a, b), directed(b, a));
}

namespace {

constexpr double non_closure_penalty = 5.0;
constexpr int ball_direction_count = 256;

using Clock = std::chrono::steady_clock;

/// returns "(x, y, z)"; components below 1e-9 of `scale` (default: the largest component)
/// are rounding and printed as 0.
std::string format_vector(const Vector3& v, double scale = 0.0) {
  std::ostringstream text;
  text.precision(6);
  const double largest = std::max(scale, v.cwiseAbs().maxCoeff());
  auto clean = [&](double c) { return std::abs(c) <= 1e-9 * largest ? 0.0 : c; };
  text << "(" << clean(v.x()) << ", " << clean(v.y()) << ", " << clean(v.z()) << ")";
  return text.str();
}

/// returns the distance from the origin to the convex hull of the columns (Frank-Wolfe with
/// exact line search, at most 40 iterations; a guide for the search, floating point).
double distance_to_hull(const Wrenches_3& points) {
  const Eigen::Index count = points.cols();
  if (count == 0) return 1.0;
  Eigen::Index start = 0;
  for (Eigen::Index j = 1; j < count; ++j)
    if (points.col(j).squaredNorm() < points.col(start).squaredNorm()) start = j;
  Vector6 x = points.col(start);
  for (int iteration = 0; iteration < 40; ++iteration) {
    Eigen::Index best = 0;
    const Eigen::VectorXd values = points.transpose() * x;
    const double lowest = values.minCoeff(&best);
    if (x.squaredNorm() - lowest <= 1e-10) break;  // Frank-Wolfe duality gap
    const Vector6 direction = points.col(best) - x;
    const double length2 = direction.squaredNorm();
    if (length2 <= 0.0) break;
    x += std::clamp(-x.dot(direction) / length2, 0.0, 1.0) * direction;
  }
  return x.norm();
}

/// 512 fixed unit directions of R^6 (SplitMix64 with a fixed seed, Box-Muller), plus nothing
/// else: the same on every run and machine.
const Eigen::Matrix<double, 6, Eigen::Dynamic>& ball_directions() {
  static const Eigen::Matrix<double, 6, Eigen::Dynamic> directions = [] {
    Eigen::Matrix<double, 6, Eigen::Dynamic> d(6, ball_direction_count);
    Split_mix random(0x5eed5eedull);
    for (int k = 0; k < ball_direction_count; ++k) {
      for (int i = 0; i < 6; ++i) {
        const double u1 = 1.0 - random.uniform(), u2 = random.uniform();
        d(i, k) = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
      }
      d.col(k).normalize();
    }
    return d;
  }();
  return directions;
}

/// an upper bound of the L1 r_ball: the least support value over the fixed directions.
double estimated_r_ball(const Wrenches_3& wrenches) {
  const Eigen::MatrixXd support = wrenches.transpose() * ball_directions();
  const Eigen::RowVectorXd heights = support.colwise().maxCoeff();
  double best = heights.minCoeff();
  // refine from the six lowest directions: projected subgradient steps on the sphere
  // (geometric step decay) towards the nearest facet's normal; every value seen is the
  // support value of a unit direction, so the estimate stays an upper bound as it tightens
  constexpr int start_count = 6;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(heights.size()));
  for (Eigen::Index k = 0; k < heights.size(); ++k) order[static_cast<std::size_t>(k)] = k;
  std::partial_sort(order.begin(), order.begin() + start_count, order.end(),
                    [&](Eigen::Index a, Eigen::Index b) { return heights[a] < heights[b]; });
  for (int s = 0; s < start_count; ++s) {
    Vector6 u = ball_directions().col(order[static_cast<std::size_t>(s)]);
    double step = 0.4;
    for (int iteration = 0; iteration < 50; ++iteration, step *= 0.9) {
      Eigen::Index j = 0;
      const double h = (wrenches.transpose() * u).maxCoeff(&j);
      best = std::min(best, h);
      const Vector6 w = wrenches.col(j);
      const Vector6 tangent = w - w.dot(u) * u;
      const double length = tangent.norm();
      if (length <= 1e-12 * w.norm()) break;  // u is the facet's normal direction
      u = (u - step * tangent / length).normalized();
    }
  }
  return std::max(0.0, best);
}

/// The locating row of a frictionless contact (SPEC 11), torque over r_max.
Vector6 locating_row(const Vector3& point, const Vector3& unit_normal, const Vector3& origin, double r_max) {
  Vector6 row;
  row.head<3>() = unit_normal;
  row.tail<3>() = (point - origin).cross(unit_normal) / r_max;
  return row;
}

double gram_determinant(const std::vector<Vector6>& rows, std::uint32_t mask) {
  Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (mask & (1u << i)) gram.selfadjointView<Eigen::Lower>().rankUpdate(rows[i]);
  gram = gram.selfadjointView<Eigen::Lower>();
  return std::max(0.0, gram.determinant());
}

/// returns the locator subset (bit mask) of `locators` rows with the largest det(G^T G), and
/// that determinant: every subset when there are at most 128, else greedy removal.
std::pair<double, std::uint32_t> best_locators(const std::vector<Vector6>& rows, int locators) {
  const int n = static_cast<int>(rows.size());
  const std::uint32_t all = n >= 32 ? ~0u : (1u << n) - 1u;
  if (locators >= n) return {gram_determinant(rows, all), all};
  double subsets = 1.0;
  for (int k = 0; k < n - locators; ++k) subsets = subsets * (n - k) / (k + 1);
  std::pair<double, std::uint32_t> best{-1.0, 0u};
  if (subsets <= 128.0) {
    for (std::uint32_t mask = 0; mask <= all; ++mask) {
      if (std::popcount(mask) != locators) continue;
      const double det = gram_determinant(rows, mask);
      if (det > best.first) best = {det, mask};
    }
    return best;
  }
  std::uint32_t mask = all;
  while (std::popcount(mask) > locators) {
    std::pair<double, std::uint32_t> step{-1.0, mask};
    for (int i = 0; i < n; ++i)
      if (mask & (1u << i)) {
        const std::uint32_t fewer = mask & ~(1u << i);
        const double det = gram_determinant(rows, fewer);
        if (det > step.first) step = {det, fewer};
      }
    mask = step.second;
    best = step;
  }
  return best;
}

/// The sharp edges of a surface (creases bending by more than the angle) in a uniform grid of
/// cells at least twice the margin: each edge is listed in the 27 cells around samples spaced
/// half a cell along it, so a point's own cell lists every sharp edge within the margin.
class Sharp_edges {
 public:
  Sharp_edges(const Mesh_surface& surface, double angle, double margin) : m_margin(margin) {
    for (const Surface_crease& crease : surface.creases())
      if (crease.angle > angle) m_segments.push_back({crease.from, crease.to});
    if (m_segments.empty() || !(margin > 0.0)) return;
    // cells of at least twice the margin: a point within the margin of an edge is then within
    // 0.56 cells of one of the samples spaced half a cell along it, so in a neighbouring cell
    m_cell = std::max(2.0 * margin, surface.diagonal() / 1000.0);
    for (std::uint32_t e = 0; e < m_segments.size(); ++e) {
      const auto& [p, q] = m_segments[e];
      const int samples = 1 + static_cast<int>(std::ceil((q - p).norm() / (0.5 * m_cell)));
      for (int k = 0; k <= samples; ++k) {
        const Vector3 at = p + (static_cast<double>(k) / samples) * (q - p);
        const Eigen::Array3d cell = (at.array() / m_cell).floor();
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
              std::vector<std::uint32_t>& listed = m_cells[key(cell.x() + dx, cell.y() + dy, cell.z() + dz)];
              if (listed.empty() || listed.back() != e) listed.push_back(e);
            }
      }
    }
  }

  bool empty() const { return m_segments.empty(); }
  std::size_t size() const { return m_segments.size(); }

  /// returns whether `point` is closer than the margin to a sharp edge.
  bool near(const Vector3& point) const {
    if (m_cells.empty()) return false;
    const Eigen::Array3d cell = (point.array() / m_cell).floor();
    const auto found = m_cells.find(key(cell.x(), cell.y(), cell.z()));
    if (found == m_cells.end()) return false;
    for (std::uint32_t e : found->second) {
      const auto& [p, q] = m_segments[e];
      const Vector3 d = q - p;
      const double length2 = d.squaredNorm();
      const double s = length2 > 0.0 ? std::clamp((point - p).dot(d) / length2, 0.0, 1.0) : 0.0;
      if ((point - (p + s * d)).squaredNorm() < m_margin * m_margin) return true;
    }
    return false;
  }

 private:
  static std::uint64_t key(double x, double y, double z) {
    auto part = [](double c) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(c) & 0x1FFFFF); };
    return part(x) | part(y) << 21 | part(z) << 42;
  }

  double m_margin;
  double m_cell = 1.0;
  std::vector<std::pair<Vector3, Vector3>> m_segments;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> m_cells;
};

/// What every chain shares (read only once built).
struct Prepared {
  const Mesh_surface* surface = nullptr;
  Vector3 origin = Vector3::Zero();
  double r_max = 1.0;
  Spatial_synthesis_options options;
  double mu = 0.0;
  int locators = 0;
  double distinct = 0.0;
  std::vector<Vector3> cone_directions;  ///< unit
  std::vector<double> cone_cosines;
  std::vector<char> triangle_allowed;  ///< empty: every triangle
  std::vector<std::uint32_t> candidate_triangles;
  std::optional<Area_sampler> region_sampler;
  std::unique_ptr<Ray_scene> reach_scene;
  std::optional<Sharp_edges> sharp_edges;
  Vector3 support_normal = Vector3::UnitZ();
  Clock::time_point start;

  bool allowed(const Surface_location& location) const {
    if (!(location.normal.squaredNorm() > 0.5)) return false;
    if (!triangle_allowed.empty() && !triangle_allowed[location.where.triangle]) return false;
    const Surface_constraints& c = options.constraints;
    if (!cone_directions.empty()) {
      bool inside = false;
      for (std::size_t k = 0; k < cone_directions.size() && !inside; ++k)
        inside = -location.normal.dot(cone_directions[k]) >= cone_cosines[k];
      if (!inside) return false;
    }
    if (!c.boxes.empty() && std::none_of(c.boxes.begin(), c.boxes.end(), [&](const Box_3& box) {
          return (location.point.array() >= box.min.array()).all() && (location.point.array() <= box.max.array()).all();
        }))
      return false;
    if (sharp_edges && sharp_edges->near(location.point)) return false;
    if (c.support && (location.point - c.support->point).dot(support_normal) < c.min_support_distance) return false;
    if (reach_scene) {
      Ray ray;
      ray.origin = location.point;
      ray.direction = -location.normal;
      ray.t_near = reach_scene->offset(ray);
      ray.t_far = c.reach;
      if (reach_scene->occluded(ray)) return false;
    }
    return true;
  }

  Surface_location sample(Random& random) const {
    return region_sampler ? surface->at(region_sampler->sample(random)) : surface->sample(random);
  }

  Contact_3 contact(const Surface_location& location) const {
    Contact_3 contact;
    contact.point = location.point;
    contact.normal = location.normal;
    contact.mu = mu;
    contact.model = options.model;
    contact.torsion = options.model == Contact_model::soft ? options.torsion : 0.0;
    return contact;
  }
};

using Layout_state = std::vector<Surface_location>;

/// layouts each chain keeps: `top`, or for r_ball (estimated during the search, ranked by
/// Qhull at the end) max(4 top, 16), so that the estimate's errors do not decide alone
std::size_t archive_capacity(const Spatial_synthesis_options& options) {
  const auto top = static_cast<std::size_t>(options.top);
  return options.objective == Spatial_objective::r_ball ? std::max<std::size_t>(4 * top, 16) : top;
}

struct Archived {
  Layout_state contacts;
  std::vector<Vector3> points;
  double energy = 0.0;
  int chain = 0;
  long long evaluation = 0;
};

/// keeps `archive` the best `capacity` pairwise-distinct layouts (a better layout replaces
/// the kept ones closer than `distinct` to it; a worse one near a kept one is dropped).
void offer(std::vector<Archived>& archive, std::size_t capacity, double distinct, Archived candidate) {
  if (archive.size() == capacity &&
      std::none_of(archive.begin(), archive.end(), [&](const Archived& a) { return candidate.energy < a.energy; }))
    return;
  for (const Archived& kept : archive)
    if (kept.energy <= candidate.energy && hausdorff_distance(kept.points, candidate.points) < distinct) return;
  std::erase_if(archive,
                [&](const Archived& kept) { return hausdorff_distance(kept.points, candidate.points) < distinct; });
  archive.push_back(std::move(candidate));
  std::stable_sort(archive.begin(), archive.end(), [](const Archived& a, const Archived& b) {
    if (a.energy != b.energy) return a.energy < b.energy;
    if (a.chain != b.chain) return a.chain < b.chain;
    return a.evaluation < b.evaluation;
  });
  if (archive.size() > capacity) archive.resize(capacity);
}

/// The annealing problem of one chain (see synth3d.h for the energy and moves).
class Chain_problem {
 public:
  using State = Layout_state;

  Chain_problem(const Prepared& prepared, int chain)
      : m_prepared(prepared), m_chain(chain), m_n(prepared.options.contacts), m_checker([&] {
          Spatial_options spatial;
          spatial.cone = prepared.options.cone;
          spatial.certificate = false;
          spatial.compute_linf = false;
          return spatial;
        }()) {
    m_grasp.origin = prepared.origin;
    m_grasp.r_max = prepared.r_max;
    m_capacity = archive_capacity(prepared.options);
  }

  int dimension() const { return m_n; }

  State random_state(Random& random) {
    State state(static_cast<std::size_t>(m_n));
    for (int attempt = 0; attempt < 1000; ++attempt) {
      bool placed = true;
      for (int i = 0; i < m_n && placed; ++i) {
        placed = false;
        for (int draw = 0; draw < 100 && !placed; ++draw) {
          state[i] = m_prepared.sample(random);
          placed = m_prepared.allowed(state[i]) && spacing_ok(state, i, i);
        }
      }
      if (placed) return state;
    }
    throw Error("the constraints leave no room for " + std::to_string(m_n) +
                " contacts: 1000 random draws found no layout within the allowed regions, reachable, clear of the "
                "support and respecting the minimum spacing");
  }

  State neighbour(const State& state, double ratio, Random& random) {
    State next = state;
    const int k = static_cast<int>(random.index(static_cast<std::uint64_t>(m_n)));
    const double sigma = std::max(1e-3, 0.15 * std::sqrt(ratio)) * m_prepared.surface->diagonal();
    for (int attempt = 0; attempt < 50; ++attempt) {
      const Surface_location candidate =
          random.uniform() < 0.1 ? m_prepared.sample(random)
                                 : m_prepared.surface->step(state[k], sigma * std::abs(random.normal()), random);
      if (!m_prepared.allowed(candidate)) continue;
      next[k] = candidate;
      if (spacing_ok(next, k, m_n)) return next;
    }
    return state;
  }

  double energy(const State& state) {
    ++m_evaluations;
    m_contacts.clear();
    for (const Surface_location& location : state) m_contacts.push_back(m_prepared.contact(location));
    m_order = canonical_contact_permutation(m_contacts);
    m_grasp.contacts.clear();
    for (std::size_t i : m_order) m_grasp.contacts.push_back(m_contacts[i]);
    const Verdict verdict = m_checker.fc1(m_grasp);
    if (!verdict.force_closure())
      return non_closure_penalty + distance_to_hull(primitive_wrenches(m_grasp, m_prepared.options.cone));
    if (m_first_closure < 0) {
      m_first_closure = m_evaluations;
      m_first_closure_seconds = std::chrono::duration<double>(Clock::now() - m_prepared.start).count();
    }
    double energy = 0.0;
    switch (m_prepared.options.objective) {
      case Spatial_objective::q1: {
        const double q = verdict.quality.q1.value_or(std::numeric_limits<double>::infinity());
        energy = std::isfinite(q) ? -1.0 / (1.0 + q) : 0.0;
        break;
      }
      case Spatial_objective::q2: {
        const Verdict second = m_checker.fc2(m_grasp);
        const double q = second.quality.q2.value_or(std::numeric_limits<double>::infinity());
        energy = std::isfinite(q) ? -1.0 / (1.0 + q) : 0.0;
        break;
      }
      case Spatial_objective::r_ball:
        energy = -estimated_r_ball(primitive_wrenches(m_grasp, m_prepared.options.cone));
        break;
      case Spatial_objective::d_optimal: {
        m_rows.clear();
        for (const Contact_3& c : m_grasp.contacts)
          m_rows.push_back(locating_row(c.point, c.normal.normalized(), m_prepared.origin, m_prepared.r_max));
        const double det = best_locators(m_rows, m_prepared.locators).first;
        energy = -std::pow(det, 1.0 / 6.0) / (2.0 * m_prepared.locators / 6.0);
        break;
      }
    }
    Archived candidate;
    candidate.contacts = state;
    for (const Surface_location& location : state) candidate.points.push_back(location.point);
    candidate.energy = energy;
    candidate.chain = m_chain;
    candidate.evaluation = m_evaluations;
    offer(m_archive, m_capacity, m_prepared.distinct, std::move(candidate));
    return energy;
  }

  std::vector<Archived>& archive() { return m_archive; }
  long long evaluations() const { return m_evaluations; }
  long long first_closure() const { return m_first_closure; }
  double first_closure_seconds() const { return m_first_closure_seconds; }

 private:
  /// checks the spacing of contacts `[0, count)` against contact `moved`.
  bool spacing_ok(const State& state, int moved, int count) const {
    const double spacing = m_prepared.options.constraints.min_spacing;
    if (spacing <= 0.0) return true;
    for (int j = 0; j < count; ++j)
      if (j != moved && (state[j].point - state[moved].point).norm() < spacing) return false;
    return true;
  }

  const Prepared& m_prepared;
  int m_chain;
  int m_n;
  Spatial_checker m_checker;
  Grasp_3 m_grasp;
  std::vector<Contact_3> m_contacts;
  std::vector<std::size_t> m_order;
  std::vector<Vector6> m_rows;
  std::vector<Archived> m_archive;
  std::size_t m_capacity = 1;
  long long m_evaluations = 0;
  long long m_first_closure = -1;
  double m_first_closure_seconds = -1.0;
};

int primitive_wrench_count(const Spatial_synthesis_options& options, double mu) {
  const int per_contact = (mu > 0.0 ? options.cone.edges : 1) + (options.model == Contact_model::soft ? 2 : 0);
  return per_contact * options.contacts;
}

void validate(const Spatial_synthesis_options& options, const Mesh_surface& surface) {
  const int n = options.contacts;
  if (n < 1 || n > 16) throw Error("synth3d: contacts must be 1 to 16, got " + std::to_string(n));
  if (!(std::isfinite(options.mu) && options.mu >= 0.0)) throw Error("synth3d: friction mu must be finite and >= 0");
  if (options.model == Contact_model::soft && !(std::isfinite(options.torsion) && options.torsion > 0.0))
    throw Error("synth3d: a soft contact needs a finite torsion gamma > 0");
  if (options.fixture && options.model == Contact_model::soft)
    throw Error("synth3d: fixture locators and clamps are frictionless hard contacts (no soft model)");
  if (options.fixture && (options.clamps < 0 || options.clamps > std::max(0, n - 6)))
    throw Error("synth3d: clamps must be 0 to contacts - 6 (" + std::to_string(std::max(0, n - 6)) + "), got " +
                std::to_string(options.clamps));
  if (options.objective == Spatial_objective::d_optimal && !options.fixture)
    throw Error("synth3d: the dopt objective (D-optimal locating matrix) is for fixtures (--fixture)");
  if (options.cone.edges < 3) throw Error("synth3d: a friction pyramid needs at least 3 edges");
  if (options.top < 1) throw Error("synth3d: top must be >= 1");
  if (options.chains < 1) throw Error("synth3d: chains must be >= 1");
  if (options.threads < 0) throw Error("synth3d: threads must be >= 0");
  if (!(std::isfinite(options.distinct_distance) && options.distinct_distance >= 0.0))
    throw Error("synth3d: the distinct distance must be finite and >= 0");
  validate_schedule(options.schedule);
  const Surface_constraints& c = options.constraints;
  for (std::size_t k = 0; k < c.normal_cones.size(); ++k) {
    const Normal_cone& cone = c.normal_cones[k];
    if (!cone.direction.allFinite() || !(cone.direction.norm() > 0.0))
      throw Error("synth3d: normal cone " + std::to_string(k) + ": the direction must be finite and non-zero");
    if (!(cone.half_angle >= 0.0 && cone.half_angle <= std::numbers::pi))
      throw Error("synth3d: normal cone " + std::to_string(k) + ": the half-angle must be in [0, 180] degrees");
  }
  for (std::size_t k = 0; k < c.boxes.size(); ++k) {
    const Box_3& box = c.boxes[k];
    if (!box.min.allFinite() || !box.max.allFinite() || !(box.min.array() <= box.max.array()).all())
      throw Error("synth3d: box " + std::to_string(k) + ": corners must be finite with min <= max");
  }
  for (std::uint32_t t : c.triangles)
    if (t >= surface.mesh().size())
      throw Error("synth3d: allowed triangle " + std::to_string(t) + " is not in the mesh (" +
                  std::to_string(surface.mesh().size()) + " triangles)");
  if (!(std::isfinite(c.min_spacing) && c.min_spacing >= 0.0))
    throw Error("synth3d: minimum spacing must be finite and >= 0");
  if (!std::isfinite(c.edge_margin)) throw Error("synth3d: the edge margin must be finite");
  if (!(c.sharp_angle >= 0.0 && c.sharp_angle <= std::numbers::pi))
    throw Error("synth3d: the sharp-edge angle must be in [0, 180] degrees");
  if (!(std::isfinite(c.reach) && c.reach >= 0.0)) throw Error("synth3d: reach must be finite and >= 0");
  if (c.support) {
    if (!c.support->normal.allFinite() || !(c.support->normal.norm() > 0.0) || !c.support->point.allFinite())
      throw Error("synth3d: the support plane needs a finite point and a non-zero normal");
    if (!std::isfinite(c.min_support_distance)) throw Error("synth3d: the support distance must be finite");
  }
}

std::unique_ptr<Prepared> prepare(const Mesh_surface& surface, const Vector3& origin, double r_max,
                                  const Spatial_synthesis_options& options) {
  validate(options, surface);
  if (!origin.allFinite()) throw Error("synth3d: the origin must be finite");
  if (!(std::isfinite(r_max) && r_max > 0.0)) throw Error("synth3d: r_max must be finite and > 0");
  auto prepared = std::make_unique<Prepared>();
  prepared->surface = &surface;
  prepared->origin = origin;
  prepared->r_max = r_max;
  prepared->options = options;
  prepared->options.progress = nullptr;
  prepared->mu = options.fixture ? 0.0 : options.mu;
  prepared->locators = options.fixture ? options.contacts - options.clamps : options.contacts;
  prepared->distinct = options.distinct_distance > 0.0 ? options.distinct_distance : 0.05 * surface.diagonal();
  const Surface_constraints& c = options.constraints;
  for (const Normal_cone& cone : c.normal_cones) {
    prepared->cone_directions.push_back(cone.direction.normalized());
    prepared->cone_cosines.push_back(std::cos(cone.half_angle) - 1e-12);
  }
  if (c.support) prepared->support_normal = c.support->normal.normalized();
  const Triangle_mesh& mesh = surface.mesh();
  // triangles that can hold an allowed point: the listed ones, meeting a box, and (flat
  // normals) facing into a cone; the sampler draws from them, the point test decides
  const bool restricted = !c.triangles.empty() || !c.boxes.empty() ||
                          (!c.normal_cones.empty() && surface.normals() == Surface_normals::flat);
  if (restricted) {
    std::vector<char> listed;
    if (!c.triangles.empty()) {
      listed.assign(mesh.size(), 0);
      for (std::uint32_t t : c.triangles) listed[t] = 1;
    }
    prepared->triangle_allowed.assign(mesh.size(), 0);
    for (std::uint32_t t = 0; t < mesh.size(); ++t) {
      if (!listed.empty() && !listed[t]) continue;
      const auto corners = mesh.corners(t);
      if (!c.boxes.empty()) {
        Vector3 low = corners[0].cwiseMin(corners[1]).cwiseMin(corners[2]);
        Vector3 high = corners[0].cwiseMax(corners[1]).cwiseMax(corners[2]);
        if (std::none_of(c.boxes.begin(), c.boxes.end(), [&](const Box_3& box) {
              return (low.array() <= box.max.array()).all() && (high.array() >= box.min.array()).all();
            }))
          continue;
      }
      if (!c.normal_cones.empty() && surface.normals() == Surface_normals::flat) {
        const Vector3 outward = -surface.triangle_inward_normal(t);
        bool inside = false;
        for (std::size_t k = 0; k < prepared->cone_directions.size() && !inside; ++k)
          inside = outward.dot(prepared->cone_directions[k]) >= prepared->cone_cosines[k];
        if (!inside) continue;
      }
      if (triangle_normal(mesh, t).squaredNorm() <= 0.0) continue;
      prepared->triangle_allowed[t] = 1;
      prepared->candidate_triangles.push_back(t);
    }
    if (prepared->candidate_triangles.empty())
      throw Error("synth3d: no triangle of the mesh lies in the allowed regions");
    prepared->region_sampler.emplace(mesh, prepared->candidate_triangles);
  }
  const double margin = c.edge_margin < 0.0 ? 0.01 * surface.diagonal() : c.edge_margin;
  if (margin > 0.0) prepared->sharp_edges.emplace(surface, c.sharp_angle, margin);
  if (c.reach > 0.0) {
    prepared->reach_scene = std::make_unique<Ray_scene>(Ray_backend::embree);
    prepared->reach_scene->add_mesh(mesh);
    for (const Triangle_mesh& obstacle : c.obstacles) prepared->reach_scene->add_mesh(obstacle);
    prepared->reach_scene->commit();
  }
  return prepared;
}

/// returns the motion every row leaves free, in words, from the Gram matrix's null vectors.
std::string describe_free_motion(const std::vector<Vector6>& null_vectors, const Vector3& origin, double r_max) {
  // a twist (v, w) at the origin: rows annihilate (xi_f, xi_m) with v = xi_f, w = xi_m / r_max
  std::vector<Vector3> v, w;
  for (const Vector6& xi : null_vectors) {
    v.push_back(xi.head<3>());
    w.push_back(xi.tail<3>() / r_max);
  }
  std::ostringstream text;
  text.precision(6);
  if (null_vectors.size() >= 3) {
    // rotations about one point c: v_k = (c - o) x w_k = -[w_k]x (c - o)
    Eigen::MatrixXd a(3 * null_vectors.size(), 3);
    Eigen::VectorXd b(3 * null_vectors.size());
    for (std::size_t k = 0; k < null_vectors.size(); ++k) {
      Eigen::Matrix3d cross;
      cross << 0, -w[k].z(), w[k].y(), w[k].z(), 0, -w[k].x(), -w[k].y(), w[k].x(), 0;
      a.block(3 * k, 0, 3, 3) = -cross;
      b.segment(3 * k, 3) = v[k];
    }
    const Eigen::Vector3d offset = a.colPivHouseholderQr().solve(b);
    const double residual = (a * offset - b).norm();
    if (residual <= 1e-6 * std::max(1.0, b.norm()) && a.norm() > 0.0) {
      text << "every possible contact normal passes through the point " << format_vector(origin + offset, r_max)
           << ", so no frictionless contact resists a rotation about it";
      return text.str();
    }
  }
  const Vector3& vk = v.front();
  const Vector3& wk = w.front();
  if (wk.norm() > 1e-9 * std::max(vk.norm(), 1e-300)) {
    const double w2 = wk.squaredNorm();
    const Vector3 point = origin + wk.cross(vk) / w2;
    const double pitch = wk.dot(vk) / w2;
    text << "no frictionless contact resists a " << (std::abs(pitch) <= 1e-9 * r_max ? "rotation" : "screw motion")
         << " about the axis through " << format_vector(point, r_max) << " along " << format_vector(wk.normalized());
    if (std::abs(pitch) > 1e-9 * r_max) text << " (pitch " << pitch << ")";
    text << ": every contact normal meets that axis";
  } else {
    text << "no frictionless contact resists a translation along " << format_vector(vk.normalized());
  }
  if (null_vectors.size() > 1) text << " (" << null_vectors.size() << " independent free motions)";
  return text.str();
}

}  // namespace

Surface_locating_rank surface_locating_rank(const Mesh_surface& surface, const Vector3& origin, double r_max,
                                            const std::vector<std::uint32_t>& triangles) {
  const Triangle_mesh& mesh = surface.mesh();
  Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
  auto add = [&](const Vector6& row) {
    const double length = row.norm();
    if (length > 0.0 && std::isfinite(length)) gram.selfadjointView<Eigen::Lower>().rankUpdate(row / length);
  };
  const std::size_t count = triangles.empty() ? mesh.size() : triangles.size();
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint32_t t = triangles.empty() ? static_cast<std::uint32_t>(k) : triangles[k];
    const auto corners = mesh.corners(t);
    if (surface.normals() == Surface_normals::flat) {
      // a constant normal: the rows are affine in the point, spanned by the corners' rows
      const Vector3 n = surface.triangle_inward_normal(t);
      if (n.isZero()) continue;
      for (const Vector3& p : corners) add(locating_row(p, n, origin, r_max));
    } else {
      // an interpolated normal n(w) = sum w_j n_j (up to its positive length, which changes
      // no span) at p(w) = sum w_i v_i: the row is quadratic in w; the six coefficients span it
      const Mesh_triangle& tri = mesh.triangles[t];
      std::array<Vector3, 3> n;
      for (int j = 0; j < 3; ++j) n[j] = -surface.vertex_normals()[tri[j]];
      for (int i = 0; i < 3; ++i)
        for (int j = i; j < 3; ++j) {
          Vector6 row;
          if (i == j) {
            row.head<3>() = n[i];
            row.tail<3>() = (corners[i] - origin).cross(n[i]) / r_max;
          } else {
            row.head<3>() = n[i] + n[j];
            row.tail<3>() = ((corners[i] - origin).cross(n[j]) + (corners[j] - origin).cross(n[i])) / r_max;
          }
          add(row);
        }
    }
  }
  gram = gram.selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(gram);
  Surface_locating_rank result;
  const double largest = std::max(eigen.eigenvalues()[5], 0.0);
  std::vector<Vector6> null_vectors;
  for (int i = 5; i >= 0; --i) {
    const double value = std::max(eigen.eigenvalues()[i], 0.0);
    result.singular_values.push_back(std::sqrt(value));
    if (value > 1e-10 * largest && largest > 0.0)
      ++result.rank;
    else
      null_vectors.push_back(eigen.eigenvectors().col(i));
  }
  if (result.rank < 6 && !null_vectors.empty()) result.free_motion = describe_free_motion(null_vectors, origin, r_max);
  return result;
}

namespace {

/// returns why closure is impossible before any search, or an empty string; fills the surface
/// conditioning of a frictionless problem.
std::string impossibility(const Prepared& prepared, Spatial_synthesis_result& result) {
  const Spatial_synthesis_options& options = prepared.options;
  const int n = options.contacts;
  const int wrenches = primitive_wrench_count(options, prepared.mu);
  std::ostringstream reason;
  const bool frictionless = prepared.mu == 0.0 && options.model == Contact_model::hard;
  if (frictionless && n < 7) {
    reason << "form closure of a rigid part in 3D needs at least 7 frictionless contacts; " << n
           << " cannot close it (their " << n
           << " contact wrenches cannot positively span the 6-dimensional wrench space)";
    return reason.str();
  }
  if (wrenches < 7) {
    reason << n << " contacts give only " << wrenches
           << " primitive wrenches; at least 7 are needed to positively span the 6-dimensional wrench space";
    return reason.str();
  }
  if (n < 2) return "a single contact cannot hold a part: its forces all pass through one point";
  if (n == 2 && options.model == Contact_model::hard)
    return "two hard contacts can never be in force closure: they cannot resist a torque about the line through them "
           "(at best marginal; soft contacts with torsional friction can, --soft GAMMA)";
  if (frictionless) {
    const Surface_locating_rank rank =
        surface_locating_rank(*prepared.surface, prepared.origin, prepared.r_max, prepared.candidate_triangles);
    result.surface_conditioning =
        rank.singular_values.front() > 0.0 ? rank.singular_values.back() / rank.singular_values.front() : 0.0;
    if (rank.rank < 6) {
      reason << "form closure is impossible on this surface: the locating matrix of every set of frictionless contacts "
             << (prepared.candidate_triangles.empty() ? "on it" : "in the allowed regions") << " has rank at most "
             << rank.rank << " < 6 (" << surface_normals_name(prepared.surface->normals())
             << " normals): " << rank.free_motion << " (add friction, or fixture another face or shape)";
      return reason.str();
    }
    if (*result.surface_conditioning < 1e-2) {
      std::ostringstream warning;
      warning.precision(3);
      warning << "the surface's locating matrix is nearly rank deficient (smallest / largest singular value "
              << *result.surface_conditioning << "): the part almost moves freely, so any form closure rests on small "
              << "facet tilts and locator errors are strongly amplified";
      result.warnings.push_back(warning.str());
    }
  }
  return {};
}

Spatial_layout finish_layout(const Prepared& prepared, const Archived& archived, Spatial_checker& checker) {
  Spatial_layout layout;
  std::vector<Contact_3> contacts;
  for (const Surface_location& location : archived.contacts) contacts.push_back(prepared.contact(location));
  const std::vector<std::size_t> order = canonical_contact_permutation(contacts);
  layout.grasp.origin = prepared.origin;
  layout.grasp.r_max = prepared.r_max;
  for (std::size_t i : order) {
    layout.grasp.contacts.push_back(contacts[i]);
    layout.contacts.push_back({archived.contacts[i], Contact_role::finger});
  }
  layout.fc1 = checker.fc1(layout.grasp);
  layout.fc2 = checker.fc2(layout.grasp);
  layout.ray_shooting = checker.ray_shooting(layout.grasp);
  layout.hull = checker.hull(layout.grasp);
  layout.chain = archived.chain;
  layout.evaluation = archived.evaluation;
  const Spatial_synthesis_options& options = prepared.options;
  if (options.fixture) {
    std::vector<Vector6> rows;
    for (const Contact_3& c : layout.grasp.contacts)
      rows.push_back(locating_row(c.point, c.normal.normalized(), prepared.origin, prepared.r_max));
    const auto [det, mask] = best_locators(rows, prepared.locators);
    Eigen::MatrixXd g(prepared.locators, 6);
    int row = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const bool locator = (mask >> i) & 1u;
      layout.contacts[i].role = locator ? Contact_role::locator : Contact_role::clamp;
      if (locator) g.row(row++) = rows[i].transpose();
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(g);
    const Eigen::VectorXd& singular = svd.singularValues();
    Locating_summary summary;
    summary.det_gtg = det;
    for (Eigen::Index i = 0; i < singular.size(); ++i) summary.rank += singular[i] > 1e-9 * singular[0];
    summary.condition = summary.rank == 6 ? singular[0] / singular[5] : std::numeric_limits<double>::infinity();
    layout.locating = summary;
  }
  switch (options.objective) {
    case Spatial_objective::q1:
      layout.objective = layout.fc1.quality.q1.value_or(NAN);
      break;
    case Spatial_objective::q2:
      layout.objective = layout.fc2.quality.q2.value_or(NAN);
      break;
    case Spatial_objective::r_ball:
      layout.objective = layout.hull.quality.r_ball_l1.value_or(0.0);
      break;
    case Spatial_objective::d_optimal:
      layout.objective = layout.locating ? layout.locating->det_gtg : 0.0;
      break;
  }
  return layout;
}

/// returns Qhull's L1 r_ball of the contacts at `locations` (canonical order), -inf when the
/// hull does not contain the origin strictly.
double qhull_r_ball(const Prepared& prepared, const Layout_state& locations, Spatial_checker& checker) {
  std::vector<Contact_3> contacts;
  for (const Surface_location& location : locations) contacts.push_back(prepared.contact(location));
  Grasp_3 grasp;
  grasp.origin = prepared.origin;
  grasp.r_max = prepared.r_max;
  for (std::size_t i : canonical_contact_permutation(contacts)) grasp.contacts.push_back(contacts[i]);
  const Verdict verdict = checker.hull(grasp);
  const double r = verdict.quality.r_ball_l1.value_or(-std::numeric_limits<double>::infinity());
  return r > 0.0 ? r : -std::numeric_limits<double>::infinity();
}

/// the final local search of an r_ball layout on Qhull's value (synth3d.h): deterministic
/// pattern search over the contacts' tangent planes. Returns the Qhull calls it made.
int polish_r_ball(const Prepared& prepared, Layout_state& locations, Spatial_checker& checker) {
  const int budget = prepared.options.polish_evaluations;
  const double diagonal = prepared.surface->diagonal();
  const double spacing = prepared.options.constraints.min_spacing;
  int used = 0;
  double best = qhull_r_ball(prepared, locations, checker);
  ++used;
  for (double step = 0.02 * diagonal; step >= 1e-4 * diagonal && used < budget;) {
    bool improved = false;
    for (std::size_t k = 0; k < locations.size() && used < budget; ++k) {
      const Vector3 t1 = locations[k].normal.unitOrthogonal();
      const Vector3 t2 = locations[k].normal.cross(t1).normalized();
      for (const Vector3& direction : {Vector3(t1), Vector3(-t1), Vector3(t2), Vector3(-t2)}) {
        if (used >= budget) break;
        const Surface_location moved =
            prepared.surface->closest(locations[k].point + step * direction, 2.0 * step, locations[k]);
        if (moved.where.triangle == locations[k].where.triangle && (moved.point - locations[k].point).norm() == 0.0)
          continue;
        if (!prepared.allowed(moved)) continue;
        if (spacing > 0.0 && std::any_of(locations.begin(), locations.end(), [&](const Surface_location& other) {
              return &other != &locations[k] && (other.point - moved.point).norm() < spacing;
            }))
          continue;
        Layout_state candidate = locations;
        candidate[k] = moved;
        const double r = qhull_r_ball(prepared, candidate, checker);
        ++used;
        if (r > best) {
          best = r;
          locations = std::move(candidate);
          improved = true;
          break;
        }
      }
    }
    if (!improved) step *= 0.5;
  }
  return used;
}

/// merges the chains' archives (chain order), re-checks, ranks and keeps the best `top`.
void finish(const Prepared& prepared, std::vector<std::vector<Archived>>& archives, Spatial_synthesis_result& result) {
  std::vector<Archived> merged;
  const std::size_t capacity = archive_capacity(prepared.options);
  for (std::vector<Archived>& archive : archives)
    for (Archived& archived : archive) offer(merged, capacity, prepared.distinct, std::move(archived));
  Spatial_options spatial;
  spatial.cone = prepared.options.cone;
  spatial.compute_linf = false;
  Spatial_checker checker(spatial);
  std::vector<Spatial_layout> layouts;
  for (const Archived& archived : merged) layouts.push_back(finish_layout(prepared, archived, checker));
  if (prepared.options.objective == Spatial_objective::r_ball)
    std::stable_sort(layouts.begin(), layouts.end(),
                     [](const Spatial_layout& a, const Spatial_layout& b) { return a.objective > b.objective; });
  auto repeats = [&](const Spatial_layout& layout) {
    std::vector<Vector3> points;
    for (const Layout_contact& c : layout.contacts) points.push_back(c.location.point);
    return std::any_of(result.layouts.begin(), result.layouts.end(), [&](const Spatial_layout& kept) {
      std::vector<Vector3> other;
      for (const Layout_contact& c : kept.contacts) other.push_back(c.location.point);
      return hausdorff_distance(points, other) < prepared.distinct;
    });
  };
  for (Spatial_layout& layout : layouts) {
    if (static_cast<int>(result.layouts.size()) >= prepared.options.top) break;
    if (!layout.fc1.force_closure() || repeats(layout)) continue;
    if (prepared.options.objective == Spatial_objective::r_ball && prepared.options.polish_evaluations > 0) {
      Archived polished;
      for (const Layout_contact& c : layout.contacts) polished.contacts.push_back(c.location);
      const int used = polish_r_ball(prepared, polished.contacts, checker);
      polished.chain = layout.chain;
      polished.evaluation = layout.evaluation;
      Spatial_layout better = finish_layout(prepared, polished, checker);
      const double annealed = layout.objective;
      // kept only when still force closure (the exact verdict), better, and distinct
      if (better.fc1.force_closure() && better.objective > annealed && !repeats(better)) layout = std::move(better);
      layout.annealed_objective = annealed;
      layout.polish_evaluations = used;
    }
    result.layouts.push_back(std::move(layout));
  }
  result.feasible = !result.layouts.empty();
  if (!result.feasible) {
    std::ostringstream reason;
    reason << "no " << (prepared.mu == 0.0 ? "form-closure" : "force-closure") << " layout of "
           << prepared.options.contacts << " contacts was found in " << result.evaluations
           << " evaluations (a failed search, not a proof that none exists: try more contacts, friction, a longer "
              "schedule or fewer constraints)";
    result.reason = reason.str();
  }
}

enum class Search { annealing, random };

Spatial_synthesis_result run(const Mesh_surface& surface, const Vector3& origin, double r_max,
                             const Spatial_synthesis_options& options, Search search, long long random_evaluations) {
  const Clock::time_point start = Clock::now();
  std::unique_ptr<Prepared> prepared = prepare(surface, origin, r_max, options);
  prepared->start = start;
  Spatial_synthesis_result result;
  result.distinct_distance = prepared->distinct;
  if (std::string reason = impossibility(*prepared, result); !reason.empty()) {
    result.reason = std::move(reason);
    result.proven_impossible = true;
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  }
  const int chains = options.chains;
  Annealing_schedule schedule = options.schedule;
  const long long moves = schedule.moves_per_step > 0 ? schedule.moves_per_step : 100LL * options.contacts;
  schedule.moves_per_step = static_cast<int>((moves + chains - 1) / chains);
  const long long total_evaluations = options.schedule.max_evaluations;
  std::vector<std::vector<Archived>> archives(static_cast<std::size_t>(chains));
  std::vector<Chain_summary> summaries(static_cast<std::size_t>(chains));
  std::vector<double> first_seconds(static_cast<std::size_t>(chains), -1.0);
  std::atomic<long long> steps_done{0};
  std::mutex progress_mutex;
  const long long steps_planned = static_cast<long long>(chains) * options.schedule.temperature_steps;
  const int workers = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(workers);
  arena.execute([&] {
    tbb::parallel_for(0, chains, [&](int c) {
      // the evaluation budgets split evenly over the chains, the remainder to the first ones
      auto share = [&](long long total) { return total / chains + (c < total % chains ? 1 : 0); };
      Chain_problem problem(*prepared, c);
      Random random(Random::derive_seed(options.seed, static_cast<std::uint64_t>(c)));
      Chain_summary& summary = summaries[c];
      if (search == Search::annealing) {
        Annealing_schedule own = schedule;
        if (total_evaluations > 0) own.max_evaluations = std::max(1LL, share(total_evaluations));
        Annealing_observer observer;
        if (options.progress)
          observer = [&](int, int, double) {
            const long long done = ++steps_done;
            const std::lock_guard lock(progress_mutex);
            options.progress(done, steps_planned);
          };
        const auto outcome = anneal(problem, own, random, observer);
        summary.initial_temperature = outcome.initial_temperature;
        summary.temperature_steps = outcome.temperature_steps;
        summary.stop_reason = outcome.stop_reason;
      } else {
        const long long own = std::max(1LL, share(random_evaluations));
        const auto outcome = random_search(problem, own, random);
        summary.stop_reason = outcome.stop_reason;
      }
      summary.evaluations = problem.evaluations();
      summary.first_closure_evaluation = problem.first_closure();
      first_seconds[c] = problem.first_closure_seconds();
      archives[c] = std::move(problem.archive());
    });
  });
  for (int c = 0; c < chains; ++c) {
    const Chain_summary& summary = summaries[c];
    result.evaluations += summary.evaluations;
    if (summary.first_closure_evaluation >= 0 &&
        (result.first_closure_evaluation < 0 || summary.first_closure_evaluation < result.first_closure_evaluation))
      result.first_closure_evaluation = summary.first_closure_evaluation;
    if (first_seconds[c] >= 0.0 &&
        (result.first_closure_seconds < 0.0 || first_seconds[c] < result.first_closure_seconds))
      result.first_closure_seconds = first_seconds[c];
  }
  result.chains = std::move(summaries);
  finish(*prepared, archives, result);
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace

Spatial_synthesis_result synthesise_spatial(const Mesh_surface& surface, const Vector3& origin, double r_max,
                                            const Spatial_synthesis_options& options) {
  return run(surface, origin, r_max, options, Search::annealing, 0);
}

Spatial_synthesis_result random_search_spatial(const Mesh_surface& surface, const Vector3& origin, double r_max,
                                               const Spatial_synthesis_options& options, long long evaluations) {
  if (evaluations < 1) throw Error("synth3d: random search needs at least 1 evaluation");
  return run(surface, origin, r_max, options, Search::random, evaluations);
}

}  // namespace poinsot
