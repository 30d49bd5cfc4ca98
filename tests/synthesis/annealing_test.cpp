// The generic annealing engine (thesis appendix A.3): schedule, eq. A.3, stops, determinism.

#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/annealing.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace poinsot {
namespace {

/// A rugged one-dimensional landscape on [0, 10): many local minima, global minimum near
/// x = 7.85 (f = x/4 sin... ) found by dense sampling in the test.
struct Rugged_problem {
  using State = double;
  long long energies = 0;
  static double f(double x) { return std::sin(3.0 * x) + 0.3 * std::cos(7.0 * x) + 0.05 * (x - 6.0) * (x - 6.0); }
  int dimension() const { return 1; }
  double random_state(Random& random) { return random.uniform(0.0, 10.0); }
  double neighbour(double x, double ratio, Random& random) {
    const double y = x + std::max(0.01, 2.0 * ratio) * random.normal();
    return std::clamp(y, 0.0, 10.0);
  }
  double energy(double x) {
    ++energies;
    return f(x);
  }
};

/// Every move goes uphill by exactly 1: the median increase is 1.
struct Staircase_problem {
  using State = int;
  int dimension() const { return 2; }
  int random_state(Random&) { return 0; }
  int neighbour(int x, double, Random&) { return x + 1; }
  double energy(int x) { return x; }
};

TEST(Annealing, FindsTheGlobalMinimumOfARuggedLandscape) {
  double best_x = 0.0, best_f = 1e300;
  for (int k = 0; k <= 100000; ++k) {
    const double x = k * 1e-4;
    if (Rugged_problem::f(x) < best_f) best_f = Rugged_problem::f(x), best_x = x;
  }
  Rugged_problem problem;
  Random random(7);
  Annealing_schedule schedule;
  schedule.temperature_steps = 60;
  const auto result = anneal(problem, schedule, random);
  EXPECT_NEAR(result.best, best_x, 1e-2);
  EXPECT_NEAR(result.best_energy, best_f, 1e-4);
  EXPECT_EQ(result.evaluations, problem.energies);
  // Best energies never increase from step to step.
  for (std::size_t k = 1; k < result.best_energy_per_step.size(); ++k)
    EXPECT_LE(result.best_energy_per_step[k], result.best_energy_per_step[k - 1]);
}

TEST(Annealing, SameSeedSameRunDifferentSeedDifferentRun) {
  Annealing_schedule schedule;
  schedule.temperature_steps = 10;
  Rugged_problem p1, p2, p3;
  Random r1(42), r2(42), r3(43);
  const auto a = anneal(p1, schedule, r1), b = anneal(p2, schedule, r2), c = anneal(p3, schedule, r3);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.best_energy_per_step, b.best_energy_per_step);
  EXPECT_EQ(a.initial_temperature, b.initial_temperature);
  EXPECT_NE(a.best_energy_per_step, c.best_energy_per_step);
}

TEST(Annealing, InitialTemperatureAcceptsTheMedianUphillMoveWithProbabilityOneHalf) {
  Staircase_problem problem;
  Random random(1);
  Annealing_schedule schedule;
  schedule.temperature_steps = 1;
  schedule.moves_per_step = 1;
  const auto result = anneal(problem, schedule, random);
  // Eq. A.3: T0 = -J_m / ln 0.5 with J_m = 1, so exp(-J_m / T0) = 1/2.
  EXPECT_NEAR(result.initial_temperature, 1.0 / std::log(2.0), 1e-15);
  EXPECT_NEAR(std::exp(-1.0 / result.initial_temperature), 0.5, 1e-15);
}

TEST(Annealing, ThesisScheduleByDefaultAndEvaluationCount) {
  const Annealing_schedule schedule;
  EXPECT_EQ(schedule.temperature_steps, 150);
  EXPECT_DOUBLE_EQ(schedule.cooling, 0.95);
  EXPECT_EQ(schedule.moves_per_step, 0);  // 100 n
  Staircase_problem problem;  // dimension 2: 200 moves per step; never improves after calibration
  Random random(3);
  Annealing_schedule full = schedule;
  full.stagnation_steps = 0;
  full.temperature_steps = 5;
  const auto result = anneal(problem, full, random);
  EXPECT_EQ(result.temperature_steps, 5);
  EXPECT_EQ(result.evaluations, 1 + full.calibration_moves + 5 * 200);
  EXPECT_EQ(result.stop_reason, "schedule");
}

TEST(Annealing, StopsOnStagnationAndOnTheEvaluationBudget) {
  Staircase_problem problem;  // the best never improves during the steps
  Random random(3);
  Annealing_schedule schedule;
  schedule.stagnation_steps = 3;
  const auto stagnated = anneal(problem, schedule, random);
  EXPECT_EQ(stagnated.stop_reason, "stagnation");
  EXPECT_EQ(stagnated.temperature_steps, 3);
  Annealing_schedule budget;
  budget.max_evaluations = 777;
  Rugged_problem rugged;
  const auto limited = anneal(rugged, budget, random);
  EXPECT_EQ(limited.evaluations, 777);
  EXPECT_EQ(limited.stop_reason, "evaluations");
}

TEST(Annealing, BadSchedulesThrow) {
  Rugged_problem problem;
  Random random(1);
  for (auto change : std::vector<std::function<void(Annealing_schedule&)>>{
           [](Annealing_schedule& s) { s.temperature_steps = 0; }, [](Annealing_schedule& s) { s.cooling = 1.0; },
           [](Annealing_schedule& s) { s.cooling = 0.0; }, [](Annealing_schedule& s) { s.initial_temperature = -1.0; },
           [](Annealing_schedule& s) { s.calibration_moves = 0; }, [](Annealing_schedule& s) { s.moves_per_step = -2; }}) {
    Annealing_schedule schedule;
    change(schedule);
    EXPECT_THROW(anneal(problem, schedule, random), Error);
  }
}

TEST(Annealing, RandomSearchEvaluatesExactlyItsBudget) {
  Rugged_problem problem;
  Random random(5);
  const auto result = random_search(problem, 1000, random);
  EXPECT_EQ(result.evaluations, 1000);
  EXPECT_EQ(problem.energies, 1000);
  EXPECT_DOUBLE_EQ(result.best_energy, Rugged_problem::f(result.best));
  EXPECT_THROW(random_search(problem, 0, random), Error);
}

}  // namespace
}  // namespace poinsot
