/// `poinsot bench synth2d`: planar synthesis by simulated annealing against random search at
/// the same number of quality evaluations, on the thesis's ellipse (5 contacts, mu = 0.364,
/// the full default schedule) and on three non-convex polygons. Single-threaded.

#include "command_registry.h"
#include "cpu_time.h"

#include <poinsot/geometry/ellipse_boundary.h>
#include <poinsot/geometry/polygon_boundary.h>
#include <poinsot/synthesis/planar_synthesis.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace poinsot::apps {
namespace {

struct Bench_case {
  std::string name;
  std::unique_ptr<Planar_boundary> boundary;
  int contacts;
  double mu;
  bool full_schedule;  ///< no stagnation stop
};

struct Run_figures {
  double seconds = 0.0;
  long long evaluations = 0;
  long long first_closure = -1;
  double best = -4.0;
  bool feasible = false;
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

Run_figures figures(const Planar_synthesis_result& result, double seconds) {
  Run_figures f;
  f.seconds = seconds;
  f.evaluations = result.evaluations;
  f.first_closure = result.first_closure_evaluation;
  f.feasible = result.feasible;
  if (result.feasible) f.best = result.layouts.front().objective;
  return f;
}

int run_bench(int seeds) {
  std::vector<Bench_case> cases;
  cases.push_back({"ellipse 2x1, full schedule", std::make_unique<Ellipse_boundary>(2.0, 1.0), 5, 0.364, true});
  cases.push_back({"ellipse 2x1, default (stagnation stop)", std::make_unique<Ellipse_boundary>(2.0, 1.0), 5, 0.364, false});
  cases.push_back({"L polygon (6 vertices)",
                   std::make_unique<Polygon_boundary>(Polygon_2({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}})), 3,
                   0.364, false});
  cases.push_back(
      {"chevron star (8 vertices)",
       std::make_unique<Polygon_boundary>(Polygon_2({{0, 0}, {3, 1}, {6, 0}, {5, 2}, {6, 4}, {3, 3}, {0, 4}, {1, 2}})), 4,
       0.364, false});
  cases.push_back({"T polygon, 4 locators mu=0",
                   std::make_unique<Polygon_boundary>(
                       Polygon_2({{0, 0}, {5, 0}, {5, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {0, 1}})),
                   4, 0.0, false});
  std::printf("poinsot bench synth2d: simulated annealing (thesis schedule: 150 steps x 100 n moves, cooling 0.95, "
              "T0 by eq. A.3; default runs stop after 30 steps without a 0.01%% improvement) vs random search with the same number of evaluations; objective Q_G; median of %d seeds; "
              "one thread\n\n",
              seeds);
  std::printf("| case | n | mu | SA wall ms | SA CPU ms | evaluations | evals/CPU s | SA first FC eval | SA best Q_G | RS first FC eval | "
              "RS best Q_G | SA - RS |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Bench_case& c : cases) {
    std::vector<double> sa_ms, sa_cpu_ms, sa_eval, sa_rate, sa_first, sa_best, rs_first, rs_best;
    for (int seed = 1; seed <= seeds; ++seed) {
      Planar_synthesis_options options;
      options.contacts = c.contacts;
      options.mu = c.mu;
      options.seed = static_cast<std::uint64_t>(seed);
      if (c.full_schedule) options.schedule.stagnation_steps = 0;
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = thread_cpu_seconds();
      const Planar_synthesis_result annealed = synthesise_planar(*c.boundary, options);
      const double cpu = thread_cpu_seconds() - cpu_start;
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const Run_figures a = figures(annealed, seconds);
      const Planar_synthesis_result random = random_search_planar(*c.boundary, options, std::max(1LL, a.evaluations));
      const Run_figures r = figures(random, 0.0);
      sa_ms.push_back(1e3 * a.seconds);
      sa_cpu_ms.push_back(1e3 * cpu);
      sa_eval.push_back(static_cast<double>(a.evaluations));
      sa_rate.push_back(a.evaluations / cpu);
      sa_first.push_back(a.first_closure >= 0 ? static_cast<double>(a.first_closure) : 1e18);
      sa_best.push_back(a.best);
      rs_first.push_back(r.first_closure >= 0 ? static_cast<double>(r.first_closure) : 1e18);
      rs_best.push_back(r.best);
    }
    auto count = [](double v) { return v >= 1e18 ? std::string("never") : std::to_string(static_cast<long long>(v)); };
    std::printf("| %s | %d | %.3g | %.1f | %.1f | %.0f | %.3g | %s | %.4f | %s | %.4f | %+.4f |\n", c.name.c_str(),
                c.contacts, c.mu, median(sa_ms), median(sa_cpu_ms), median(sa_eval), median(sa_rate), count(median(sa_first)).c_str(), median(sa_best),
                count(median(rs_first)).c_str(), median(rs_best), median(sa_best) - median(rs_best));
    std::fflush(stdout);
  }
  std::printf("\nSA = simulated annealing, RS = random search; first FC eval = number of evaluations until the first "
              "force-closure layout. SA time (wall, and CPU time of the thread) includes checking every returned layout with all four planar methods. "
              "Thesis (Matlab, Pentium-M 1.7 GHz): ellipse, 5 contacts, 1.06 s for the whole run.\n");
  return 0;
}

const Command_registration registration{
    "bench", "synth2d", "planar synthesis: annealing vs random search at an equal evaluation budget",
    [](CLI::App& command) {
      auto seeds = std::make_shared<int>(5);
      command.add_option("--seeds", *seeds, "runs per case (median reported; default 5)")->check(CLI::Range(1, 1000));
      return [seeds] { return run_bench(*seeds); };
    }};

}  // namespace
}  // namespace poinsot::apps
