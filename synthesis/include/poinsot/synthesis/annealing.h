#pragma once
/// \file annealing.h
/// A generic simulated-annealing engine (Kirkpatrick 1983; thesis appendix A.3, Algorithm 2)
/// with the thesis's schedule as the default (table 3.1: 150 temperature steps, `100 n`
/// moves per step, cooling factor 0.95) and the initial temperature of eq. A.3. It knows
/// nothing about grasps: a problem supplies states, moves and an energy to minimise.
///
/// Reproducibility: the run depends only on the problem and the `Random` it is given.

#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/random.h>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace poinsot {

/// What the engine needs from a problem. `energy` is minimised; `neighbour` receives the
/// temperature ratio `T / T0` in (0, 1] so that step sizes can shrink as the search cools;
/// `dimension` (the number of decision variables, `n`) sets the default moves per step.
template <class P>
concept Annealing_problem = requires(P& problem, const typename P::State& state, Random& random, double ratio) {
  { problem.random_state(random) } -> std::same_as<typename P::State>;
  { problem.neighbour(state, ratio, random) } -> std::same_as<typename P::State>;
  { problem.energy(state) } -> std::convertible_to<double>;
  { problem.dimension() } -> std::convertible_to<int>;
};

/// The schedule. Defaults are the thesis's (table 3.1, eq. A.3) plus a stagnation stop.
struct Annealing_schedule {
  int temperature_steps = 150;  ///< maximum number of temperature steps
  int moves_per_step = 0;       ///< moves per step; 0 means `100 * dimension()`
  double cooling = 0.95;        ///< T <- cooling * T after each step, in (0, 1)
  /// initial temperature; empty: eq. A.3, `T0 = -J_m / ln 0.5` with `J_m` the median energy
  /// increase over `calibration_moves` random-walk moves from the initial state, so that the
  /// median uphill move is accepted with probability 1/2 (1 when no move goes uphill).
  std::optional<double> initial_temperature;
  int calibration_moves = 100;
  /// stop after this many consecutive temperature steps without a new best energy (the
  /// thesis's "solution unchanged for long enough"); 0 never stops early.
  int stagnation_steps = 30;
  /// a step improves on the best only when it lowers the best energy by more than
  /// `stagnation_tolerance * max(1, |best energy|)` since the last improving step (so that
  /// ever smaller refinements do not keep a converged search running).
  double stagnation_tolerance = 1e-4;
  /// stop once this many energies have been evaluated (calibration included); 0: no limit.
  long long max_evaluations = 0;
};

/// The outcome of one run.
template <class State>
struct Annealing_result {
  State best;
  double best_energy = 0.0;
  long long evaluations = 0;       ///< energy evaluations, calibration included
  int temperature_steps = 0;       ///< temperature steps completed
  double initial_temperature = 0.0;
  std::string stop_reason;         ///< "schedule", "stagnation" or "evaluations"
  std::vector<double> best_energy_per_step;  ///< best energy after each temperature step
};

/// Called after each temperature step with (steps done, steps planned, best energy).
using Annealing_observer = std::function<void(int, int, double)>;

/// validates a schedule; throws `Error` naming the bad field.
inline void validate_schedule(const Annealing_schedule& schedule) {
  if (schedule.temperature_steps < 1) throw Error("annealing: temperature_steps must be >= 1");
  if (schedule.moves_per_step < 0) throw Error("annealing: moves_per_step must be >= 0");
  if (!(schedule.cooling > 0.0 && schedule.cooling < 1.0)) throw Error("annealing: cooling must be in (0, 1)");
  if (schedule.initial_temperature && !(std::isfinite(*schedule.initial_temperature) && *schedule.initial_temperature > 0.0))
    throw Error("annealing: initial temperature must be finite and positive");
  if (schedule.calibration_moves < 1) throw Error("annealing: calibration_moves must be >= 1");
  if (schedule.stagnation_steps < 0) throw Error("annealing: stagnation_steps must be >= 0");
  if (!(std::isfinite(schedule.stagnation_tolerance) && schedule.stagnation_tolerance >= 0.0))
    throw Error("annealing: stagnation_tolerance must be finite and >= 0");
  if (schedule.max_evaluations < 0) throw Error("annealing: max_evaluations must be >= 0");
}

/// minimises the problem's energy by simulated annealing: from a random initial state,
/// `moves_per_step` neighbour moves per temperature step, each accepted when it lowers the
/// energy or with probability `exp(-dE / T)` otherwise (Metropolis, eq. A.2); the best state
/// ever evaluated is returned. Throws `Error` for a bad schedule.
template <Annealing_problem Problem>
Annealing_result<typename Problem::State> anneal(Problem& problem, const Annealing_schedule& schedule, Random& random,
                                                  const Annealing_observer& observer = {}) {
  using State = typename Problem::State;
  validate_schedule(schedule);
  Annealing_result<State> result;
  auto out_of_budget = [&] { return schedule.max_evaluations > 0 && result.evaluations >= schedule.max_evaluations; };
  auto evaluate = [&](const State& state) {
    ++result.evaluations;
    return static_cast<double>(problem.energy(state));
  };

  State current = problem.random_state(random);
  double current_energy = evaluate(current);
  result.best = current;
  result.best_energy = current_energy;

  // Eq. A.3: median uphill move of a random walk.
  double temperature = 0.0;
  if (schedule.initial_temperature) {
    temperature = *schedule.initial_temperature;
  } else {
    std::vector<double> uphill;
    State walker = current;
    double walker_energy = current_energy;
    for (int k = 0; k < schedule.calibration_moves && !out_of_budget(); ++k) {
      State next = problem.neighbour(walker, 1.0, random);
      const double next_energy = evaluate(next);
      if (next_energy > walker_energy) uphill.push_back(next_energy - walker_energy);
      if (next_energy < result.best_energy) result.best = next, result.best_energy = next_energy;
      walker = std::move(next);
      walker_energy = next_energy;
    }
    if (uphill.empty()) {
      temperature = 1.0;
    } else {
      const auto middle = uphill.begin() + static_cast<std::ptrdiff_t>(uphill.size() / 2);
      std::nth_element(uphill.begin(), middle, uphill.end());
      double median = *middle;
      if (uphill.size() % 2 == 0) median = 0.5 * (median + *std::max_element(uphill.begin(), middle));
      temperature = -median / std::log(0.5);
    }
  }
  result.initial_temperature = temperature;

  const int moves = schedule.moves_per_step > 0 ? schedule.moves_per_step : 100 * std::max(1, problem.dimension());
  int steps_without_improvement = 0;
  double reference_energy = result.best_energy;  // best energy at the last improving step
  result.stop_reason = "schedule";
  for (int step = 0; step < schedule.temperature_steps; ++step) {
    const double ratio = temperature / result.initial_temperature;
    for (int move = 0; move < moves; ++move) {
      if (out_of_budget()) break;
      State candidate = problem.neighbour(current, ratio, random);
      const double energy = evaluate(candidate);
      const double increase = energy - current_energy;
      if (increase <= 0.0 || random.uniform() < std::exp(-increase / temperature)) {
        current = std::move(candidate);
        current_energy = energy;
        if (current_energy < result.best_energy) result.best = current, result.best_energy = current_energy;
      }
    }
    ++result.temperature_steps;
    result.best_energy_per_step.push_back(result.best_energy);
    if (observer) observer(result.temperature_steps, schedule.temperature_steps, result.best_energy);
    if (out_of_budget()) {
      result.stop_reason = "evaluations";
      break;
    }
    const double margin = schedule.stagnation_tolerance * std::max(1.0, std::abs(reference_energy));
    if (result.best_energy < reference_energy - margin) {
      steps_without_improvement = 0;
      reference_energy = result.best_energy;
    } else {
      ++steps_without_improvement;
    }
    if (schedule.stagnation_steps > 0 && steps_without_improvement >= schedule.stagnation_steps) {
      result.stop_reason = "stagnation";
      break;
    }
    temperature *= schedule.cooling;
  }
  return result;
}

/// the baseline: evaluates `evaluations` independent random states and returns the best (in
/// the same result type; `temperature_steps` is 0). \pre evaluations >= 1.
template <Annealing_problem Problem>
Annealing_result<typename Problem::State> random_search(Problem& problem, long long evaluations, Random& random) {
  if (evaluations < 1) throw Error("random search: evaluations must be >= 1");
  Annealing_result<typename Problem::State> result;
  result.stop_reason = "evaluations";
  for (long long k = 0; k < evaluations; ++k) {
    auto state = problem.random_state(random);
    const double energy = problem.energy(state);
    ++result.evaluations;
    if (k == 0 || energy < result.best_energy) result.best = std::move(state), result.best_energy = energy;
  }
  return result;
}

}  // namespace poinsot
