#pragma once
/// \file schedule_options.h
/// The annealing-schedule options that `synth2d` and `synth3d` share (the thesis schedule,
/// SPEC 4 and appendix A; synthesis/annealing.h): `--steps`, `--moves`, `--cooling`,
/// `--stagnation`, `--max-evaluations`, with their documented ranges.

#include "options.h"

#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/annealing.h>

#include <CLI/CLI.hpp>

#include <string>

namespace poinsot::apps {

/// The schedule as typed (the thesis's defaults).
struct Schedule_arguments {
  int steps = 150;
  int moves = 0;  ///< 0: 100 n
  double cooling = 0.95;
  int stagnation = Annealing_schedule{}.stagnation_steps;
  long long max_evaluations = 0;  ///< 0: no limit
};

/// adds the schedule options to `command`; `moves_scope` says what the moves of a step are
/// shared by (e.g. " over all chains"), empty when nothing shares them.
inline void add_schedule_options(CLI::App& command, Schedule_arguments& arguments, const std::string& moves_scope) {
  command.add_option("--steps", arguments.steps, "temperature steps, 1 to 1e6 (default 150)")
      ->check(integer_range<long long>(1, 1000000));
  command
      .add_option("--moves", arguments.moves, "moves per temperature step" + moves_scope + ", 1 to 1e9 (default 100 n)")
      ->check(integer_range<long long>(1, 1000000000));
  command.add_option("--cooling", arguments.cooling, "cooling factor in (0, 1) (default 0.95)");
  command
      .add_option("--stagnation", arguments.stagnation,
                  "stop after this many steps without a 0.01% gain, 0 to 1e6 (default 30; 0: the full schedule)")
      ->check(integer_range<long long>(0, 1000000));
  command
      .add_option("--max-evaluations", arguments.max_evaluations,
                  "stop after this many evaluations" + moves_scope + ", 0 to 1e12 (0: no limit)")
      ->check(integer_range<long long>(0, 1000000000000LL));
}

/// returns the schedule the arguments ask for. Throws `Error` when the cooling factor is not in (0, 1).
inline Annealing_schedule schedule_from(const Schedule_arguments& arguments) {
  if (!(arguments.cooling > 0.0 && arguments.cooling < 1.0)) throw Error("--cooling must be in (0, 1)");
  Annealing_schedule schedule;
  schedule.temperature_steps = arguments.steps;
  schedule.moves_per_step = arguments.moves;
  schedule.cooling = arguments.cooling;
  schedule.stagnation_steps = arguments.stagnation;
  schedule.max_evaluations = arguments.max_evaluations;
  return schedule;
}

}  // namespace poinsot::apps
