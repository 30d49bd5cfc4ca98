#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/hand_planner.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

namespace poinsot {
namespace {

constexpr double invalid_energy = 200.0;

/// The table A.1 budgets of a hand (the four-finger hand has its own column).
struct Budgets {
  int postures;
  int max_invalid;
  double temperature;
};

Budgets resolve_budgets(const Hand& hand, const Hand_planner_options& options) {
  const bool four_finger = hand.search.posture == "four-finger";
  Budgets budgets{four_finger ? 500 : 1000, four_finger ? 200 : 500, four_finger ? 80.0 : 150.0};
  if (options.postures > 0) budgets.postures = options.postures;
  if (options.max_invalid >= 0) budgets.max_invalid = options.max_invalid;
  if (options.initial_temperature) budgets.temperature = *options.initial_temperature;
  return budgets;
}

void validate_options(const Hand_planner_options& options) {
  if (options.postures < 0) throw Error("hand planner: postures must be >= 0");
  if (options.chains < 1) throw Error("hand planner: chains must be >= 1");
  if (options.top < 1) throw Error("hand planner: top must be >= 1");
  if (options.mu && !(std::isfinite(*options.mu) && *options.mu >= 0.0)) throw Error("hand planner: mu must be finite and >= 0");
  if (options.initial_temperature && !(std::isfinite(*options.initial_temperature) && *options.initial_temperature > 0.0))
    throw Error("hand planner: initial temperature must be finite and positive");
  if (!(std::isfinite(options.distinct_distance) && options.distinct_distance >= 0.0))
    throw Error("hand planner: distinct distance must be finite and >= 0");
  if (!(options.frame.centre.allFinite() && std::isfinite(options.frame.r_max) && options.frame.r_max > 0.0))
    throw Error("hand planner: the object's centre and r_max must be finite (r_max > 0)");
}

/// the contacts of a closing as spatial contacts (SPEC 1, 9)
std::vector<Contact_3> spatial_contacts(const Closed_hand& closed) {
  std::vector<Contact_3> contacts;
  for (const Hand_contact& c : closed.contacts) contacts.push_back({c.point, c.normal, c.mu, c.model, c.torsion});
  return contacts;
}

std::size_t minimum_contacts(const std::vector<Contact_3>& contacts) {
  const bool all_soft = std::all_of(contacts.begin(), contacts.end(),
                                    [](const Contact_3& c) { return c.model == Contact_model::soft; });
  return all_soft ? 2 : 3;
}

/// the graded energy of a touching, non-FC closing (see the file comment of the header)
double non_fc_energy(const std::vector<Contact_3>& contacts, const Verdict* fc1) {
  const std::size_t needed = minimum_contacts(contacts);
  const double missing = contacts.size() < needed ? static_cast<double>(needed - contacts.size()) : 0.0;
  Vector3 mean = Vector3::Zero();
  for (const Contact_3& c : contacts) mean += c.normal.normalized();
  if (!contacts.empty()) mean /= static_cast<double>(contacts.size());
  const bool not_in_equilibrium = fc1 == nullptr || fc1->closure == Closure::not_in_equilibrium;
  return 100.0 + 10.0 * missing + 5.0 * mean.norm() + (not_in_equilibrium ? 5.0 : 0.0);
}

/// One annealing chain's state and tallies.
struct Chain {
  std::vector<Planned_grasp> candidates;
  Hand_planner_summary summary;
  std::string stop = "postures";
};

class Chain_runner {
 public:
  Chain_runner(const Hand& hand, const Grasp_scene& scene, const Hand_planner_options& options, int index)
      : m_hand(hand), m_scene(scene), m_options(options), m_index(index) {
    Spatial_options spatial;
    spatial.cone.edges = hand.search.cone_edges;
    m_checker = Spatial_checker(spatial);
  }

  /// evaluates one posture: returns its energy and whether it was invalid
  std::pair<double, bool> evaluate(const Posture_variables& posture, long long posture_index, Chain& chain) {
    Hand_posture start{posture_palm(m_hand, m_options.frame, posture), posture_dofs(m_hand, posture)};
    const Posture_execution execution = execute_posture(m_hand, m_scene, start, m_options.closing);
    Hand_planner_summary& s = chain.summary;
    ++s.postures;
    s.rays_cast += execution.rays_cast;
    s.distance_queries += execution.distance_queries;
    switch (execution.outcome) {
      case Posture_outcome::start_in_collision: ++s.start_in_collision, ++s.invalid; return {invalid_energy, true};
      case Posture_outcome::approach_missed: ++s.approach_missed, ++s.invalid; return {invalid_energy, true};
      case Posture_outcome::approach_blocked: ++s.approach_blocked, ++s.invalid; return {invalid_energy, true};
      case Posture_outcome::closed: break;
    }
    double best = invalid_energy;
    bool touched = false, fc = false;
    for (std::size_t k = 0; k < execution.closings.size(); ++k) {
      Closed_hand closed = execution.closings[k];
      ++s.closings;
      if (m_options.mu)
        for (Hand_contact& c : closed.contacts) c.mu = *m_options.mu;
      std::vector<Contact_3> contacts = spatial_contacts(closed);
      if (contacts.empty()) continue;
      touched = true;
      if (contacts.size() < minimum_contacts(contacts)) {
        best = std::min(best, non_fc_energy(contacts, nullptr));
        continue;
      }
      ++s.scored;
      Grasp_3 grasp = canonical_contact_order({std::move(contacts), m_options.frame.centre, m_options.frame.r_max});
      Verdict fc1 = m_checker.fc1(grasp);
      if (!fc1.force_closure()) {
        best = std::min(best, non_fc_energy(grasp.contacts, &fc1));
        continue;
      }
      ++s.force_closure;
      fc = true;
      Verdict hull = m_checker.hull(grasp);
      const double r_ball = hull.quality.r_ball_l1.value_or(0.0);
      const double energy = m_options.objective == Grasp_objective::q1 ? fc1.quality.q1.value_or(invalid_energy) : 1.0 - r_ball;
      best = std::min(best, energy);
      chain.candidates.push_back({std::move(closed), std::move(grasp), m_hand.search.cone_edges, std::move(fc1),
                                  std::move(hull), posture, m_index, posture_index, static_cast<int>(k), energy});
    }
    if (fc) ++s.fc_postures;
    if (!touched) {
      ++s.no_contact, ++s.invalid;
      return {invalid_energy, true};
    }
    return {best, false};
  }

 private:
  const Hand& m_hand;
  const Grasp_scene& m_scene;
  const Hand_planner_options& m_options;
  int m_index;
  Spatial_checker m_checker;
};

Chain run_chain(const Hand& hand, const Grasp_scene& scene, const Hand_planner_options& options, const Budgets& budgets,
                int index, int postures, int max_invalid, std::atomic<long long>& done, long long total) {
  Chain chain;
  if (postures <= 0) return chain;
  Chain_runner runner(hand, scene, options, index);
  Random random(Random::derive_seed(options.seed, static_cast<std::uint64_t>(index)));
  auto report = [&] {
    const long long now = ++done;
    if (options.progress) options.progress(now, total);
  };
  Posture_variables current = random_posture(hand, options.frame, random);
  auto [current_energy, current_invalid] = runner.evaluate(current, 0, chain);
  report();
  for (int k = 1; k < postures; ++k) {
    if (chain.summary.invalid > max_invalid) {
      chain.stop = "invalid";
      break;
    }
    const double progress = postures > 1 ? static_cast<double>(k) / (postures - 1) : 1.0;
    const double temperature = budgets.temperature * std::pow(1e-4, progress);
    const double scale = std::max(0.02, 0.5 * std::sqrt(temperature / budgets.temperature));
    // from an invalid state, draw a fresh posture rather than walk (no endless neighbour loops)
    Posture_variables candidate = current_invalid ? random_posture(hand, options.frame, random)
                                                  : neighbour_posture(hand, options.frame, current, scale, random);
    const auto [energy, invalid] = runner.evaluate(candidate, k, chain);
    report();
    const double increase = energy - current_energy;
    if (current_invalid || increase <= 0.0 || random.uniform() < std::exp(-increase / temperature)) {
      current = std::move(candidate);
      current_energy = energy;
      current_invalid = invalid;
      ++chain.summary.accepted;
    }
  }
  if (chain.summary.invalid > max_invalid) chain.stop = "invalid";
  return chain;
}

bool same_grasp(const Planned_grasp& a, const Planned_grasp& b, double distance) {
  const double moved = (a.hand.palm.translation() - b.hand.palm.translation()).norm();
  const double turned = Eigen::AngleAxisd(a.hand.palm.linear().transpose() * b.hand.palm.linear()).angle();
  return moved <= distance && turned < 0.1;
}

void add(Hand_planner_summary& to, const Hand_planner_summary& from) {
  to.postures += from.postures;
  to.invalid += from.invalid;
  to.start_in_collision += from.start_in_collision;
  to.approach_missed += from.approach_missed;
  to.approach_blocked += from.approach_blocked;
  to.no_contact += from.no_contact;
  to.closings += from.closings;
  to.scored += from.scored;
  to.force_closure += from.force_closure;
  to.fc_postures += from.fc_postures;
  to.accepted += from.accepted;
  to.rays_cast += from.rays_cast;
  to.distance_queries += from.distance_queries;
}

}  // namespace

std::optional<Scored_closing> score_closing(const Closed_hand& closed, const Posture_frame& frame, int cone_edges) {
  std::vector<Contact_3> contacts = spatial_contacts(closed);
  if (contacts.empty() || contacts.size() < minimum_contacts(contacts)) return std::nullopt;
  Spatial_options options;
  options.cone.edges = cone_edges;
  Spatial_checker checker(options);
  Scored_closing scored;
  scored.grasp = canonical_contact_order({std::move(contacts), frame.centre, frame.r_max});
  scored.fc1 = checker.fc1(scored.grasp);
  scored.hull = checker.hull(scored.grasp);
  return scored;
}

Hand_planner_result plan_hand_grasps(const Hand& hand, const Grasp_scene& scene, const Hand_planner_options& options) {
  validate_options(options);
  validate_hand(hand);
  const auto start = std::chrono::steady_clock::now();
  const Budgets budgets = resolve_budgets(hand, options);
  std::vector<Chain> chains(static_cast<std::size_t>(options.chains));
  std::atomic<long long> done{0};
  const int workers = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(workers);
  arena.execute([&] {
    tbb::parallel_for(0, options.chains, [&](int c) {
      // the budgets split evenly over the chains, the remainder to the first ones
      const int postures = budgets.postures / options.chains + (c < budgets.postures % options.chains ? 1 : 0);
      const int invalid = budgets.max_invalid / options.chains + (c < budgets.max_invalid % options.chains ? 1 : 0);
      chains[c] = run_chain(hand, scene, options, budgets, c, postures, invalid, done, budgets.postures);
    });
  });

  Hand_planner_result result;
  std::vector<Planned_grasp> candidates;
  for (Chain& chain : chains) {
    add(result.summary, chain.summary);
    result.summary.chain_stops.push_back(chain.stop);
    for (Planned_grasp& grasp : chain.candidates) candidates.push_back(std::move(grasp));
  }
  // best first; ties broken by where the grasp was found, so the order is reproducible
  std::stable_sort(candidates.begin(), candidates.end(), [](const Planned_grasp& a, const Planned_grasp& b) {
    if (a.energy != b.energy) return a.energy < b.energy;
    if (a.chain != b.chain) return a.chain < b.chain;
    if (a.posture_index != b.posture_index) return a.posture_index < b.posture_index;
    return a.back_off < b.back_off;
  });
  for (Planned_grasp& candidate : candidates) {
    if (static_cast<int>(result.grasps.size()) >= options.top) break;
    const bool repeated = std::any_of(result.grasps.begin(), result.grasps.end(), [&](const Planned_grasp& kept) {
      return same_grasp(kept, candidate, options.distinct_distance);
    });
    if (!repeated) result.grasps.push_back(std::move(candidate));
  }
  result.summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace poinsot
