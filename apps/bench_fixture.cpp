/// `poinsot bench fixture`: the fixture analysis (SPEC 11; closure/fixture.h) on seeded random
/// 3D layouts -- `--locators` locators and `--clamps` clamps at random points of a 100 x 60 x
/// 40 box, each pushing into the face it lies on -- and the same for 2D plates: per stage (the
/// locating analysis with its exact rank, form-closure test and unloading LP; the exact
/// accuracy measures; the clamp LP for `--loads` random loads) the mean CPU time per layout
/// and layouts per second, one thread.

#include "command_registry.h"
#include "cpu_time.h"
#include "options.h"

#include <poinsot/closure/fixture.h>
#include <poinsot/synthesis/random.h>

#include <cstdio>
#include <memory>

namespace poinsot::apps {
namespace {

struct Bench_fixture_arguments {
  int layouts = 20000;
  int locators = 6;
  int clamps = 3;
  int loads = 3;
  std::uint64_t seed = 1;
};

/// returns a random point on a face of the box [0, size] and the face's inward normal.
template <int D>
std::pair<Eigen::Matrix<double, D, 1>, Eigen::Matrix<double, D, 1>> random_boundary_point(
    Random& random, const Eigen::Matrix<double, D, 1>& size) {
  const int axis = static_cast<int>(random.uniform(0.0, D)) % D;
  const bool far = random.uniform(0.0, 1.0) < 0.5;
  Eigen::Matrix<double, D, 1> point, normal = Eigen::Matrix<double, D, 1>::Zero();
  for (int k = 0; k < D; ++k) point[k] = random.uniform(0.0, size[k]);
  point[axis] = far ? size[axis] : 0.0;
  normal[axis] = far ? -1.0 : 1.0;
  return {point, normal};
}

template <int D>
std::vector<Fixture_layout<D>> random_layouts(const Bench_fixture_arguments& arguments, std::uint64_t seed) {
  Random random(seed);
  Eigen::Matrix<double, D, 1> size;
  if constexpr (D == 2) size << 100, 60;
  else size << 100, 60, 40;
  std::vector<Fixture_layout<D>> layouts(static_cast<std::size_t>(arguments.layouts));
  for (Fixture_layout<D>& layout : layouts) {
    layout.origin = 0.5 * size;
    for (int i = 0; i < arguments.locators + arguments.clamps; ++i) {
      const auto [point, normal] = random_boundary_point<D>(random, size);
      layout.contacts.push_back({point, normal, i < arguments.locators ? Fixture_role::locator : Fixture_role::clamp});
    }
  }
  return layouts;
}

template <int D>
void run_dimension(const Bench_fixture_arguments& arguments) {
  const std::vector<Fixture_layout<D>> layouts = random_layouts<D>(arguments, arguments.seed + D);
  Random random(arguments.seed * 31 + D);
  std::vector<Fixture_load<D>> loads(static_cast<std::size_t>(arguments.loads));
  for (Fixture_load<D>& load : loads)
    for (int k = 0; k < D; ++k) load.force[k] = random.uniform(-100.0, 100.0), load.point[k] = random.uniform(0.0, 40.0);
  long located = 0, closed = 0, planned = 0, inconsistent = 0;
  double analysis_seconds = 0.0, accuracy_seconds = 0.0, clamp_seconds = 0.0;
  for (const Fixture_layout<D>& layout : layouts) {
    double start = thread_cpu_seconds();
    const Locating_analysis analysis = analyse_locating<D>(layout);
    analysis_seconds += thread_cpu_seconds() - start;
    located += analysis.deterministic;
    closed += analysis.form_closure;
    if (analysis.deterministic) {
      start = thread_cpu_seconds();
      (void)locating_accuracy<D>(layout, 0.01);
      accuracy_seconds += thread_cpu_seconds() - start;
    }
    start = thread_cpu_seconds();
    const bool feasible = plan_clamps<D>(layout, loads).feasible;
    planned += feasible;
    // Located and in form closure: a large enough preload along the internal force resists
    // any load set, so the LP must find a plan (a check of the LP against the exact verdict).
    inconsistent += analysis.deterministic && analysis.form_closure && !feasible;
    clamp_seconds += thread_cpu_seconds() - start;
  }
  const double n = static_cast<double>(layouts.size());
  std::printf("\n%dD: %zu layouts, %d locators + %d clamps, %d loads: %ld located (rank %d), %ld in form closure, "
              "%ld with a clamp plan, %ld located and in form closure without one (must be 0)\n",
              D, layouts.size(), arguments.locators, arguments.clamps, arguments.loads, located, D == 2 ? 3 : 6, closed,
              planned, inconsistent);
  std::printf("%-44s %12s %14s\n", "stage", "us/layout", "layouts/s");
  auto row = [](const char* name, double seconds, double count) {
    std::printf("%-44s %12.2f %14.0f\n", name, 1e6 * seconds / count, count / seconds);
  };
  row("locating analysis (rank, motions, FC, LP)", analysis_seconds, n);
  if (located > 0) row("accuracy (exact G^+, worst cases)", accuracy_seconds, static_cast<double>(located));
  row("clamp plan (one LP over every load)", clamp_seconds, n);
}

int run_bench_fixture(const Bench_fixture_arguments& arguments) {
  std::printf("bench fixture: seed %llu, one thread, CPU time of the thread\n",
              static_cast<unsigned long long>(arguments.seed));
  run_dimension<2>(arguments);
  run_dimension<3>(arguments);
  return 0;
}

const Command_registration registration(
    "bench", "fixture", "fixture analysis on random layouts (SPEC 11): time per layout of each stage",
    [](CLI::App& command) {
      auto arguments = std::make_shared<Bench_fixture_arguments>();
      command.add_option("--layouts", arguments->layouts, "random layouts per dimension, 1 to 1e8 (default 20000)")
          ->check(integer_range<long long>(1, 100000000));
      command.add_option("--locators", arguments->locators, "locators per layout, 1 to 20 (default 6)")
          ->check(integer_range<long long>(1, 20));
      command.add_option("--clamps", arguments->clamps, "clamps per layout, 0 to 20 (default 3)")
          ->check(integer_range<long long>(0, 20));
      command.add_option("--loads", arguments->loads, "random loads per clamp plan, 0 to 100 (default 3)")
          ->check(integer_range<long long>(0, 100));
      add_seed_option(command, arguments->seed, "random seed, 0 to 2^64-1 (default 1)");
      return [arguments] { return run_bench_fixture(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
