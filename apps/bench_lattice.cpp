/// `poinsot bench lattice`: the complete enumeration of modular fixtures on a lattice (SPEC
/// 11; closure/modular_fixture.h) for the polygons bundled in data/, each at two pitches
/// (the part's larger extent over 4 and over 8) with locators of radius 0.2 pitch, on a plate
/// of `--plate` x `--plate` pitches: fixtures found, the enumeration's counters (poses decided
/// by intervals alone and poses whose exact pose was needed), the process's CPU time and the
/// wall time. With `--target`, instead: issue 16's target part (`lattice_part_10`, 10 edges)
/// on "a 20 x 20 plate" in its three readings: 20 x 20 holes (19 x 19 pitches), 20 x 20 pitches (21 x 21 holes)
/// and 20 x 20 units of the part's outline (20 / pitch pitches).

#include "command_registry.h"
#include "cpu_time.h"
#include "options.h"

#include <poinsot/closure/modular_fixture.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon.h>
#include <poinsot/io/outline.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace poinsot::apps {
namespace {

struct Bench_lattice_arguments {
  std::string data = "data";
  int plate = 20;
  int repeats = 1;
  int threads = 0;
  bool target = false;
};

/// Times of one case: the best of the repeats, wall and CPU of the whole process.
struct Lattice_timing {
  Lattice_fixture_result result;
  double wall = 1e300, cpu = 1e300;
};

Lattice_timing time_case(const Polygon_2& polygon, const Lattice_fixture_options& options, int repeats) {
  Lattice_timing timing;
  for (int k = 0; k < repeats; ++k) {
    const double cpu_start = process_cpu_seconds();
    const auto wall_start = std::chrono::steady_clock::now();
    timing.result = enumerate_lattice_fixtures(polygon.vertices(), options);
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - wall_start;
    timing.cpu = std::min(timing.cpu, process_cpu_seconds() - cpu_start);
    timing.wall = std::min(timing.wall, wall.count());
  }
  return timing;
}

Lattice_fixture_options case_options(const Polygon_2& polygon, int divisions, int plate, int threads) {
  Lattice_fixture_options options;
  options.pitch = polygon.size_scale() / divisions;
  options.locator_radius = 0.2 * options.pitch;
  options.plate_width = options.plate_height = plate;
  options.threads = threads;
  return options;
}

void print_header() {
  std::printf("%-34s %5s %8s %11s %9s %12s %10s %9s %7s %8s %8s\n", "polygon", "edges", "pitch", "plate", "fixtures",
              "hole_triples", "poses", "interval", "exact", "cpu_s", "wall_s");
}

void print_row(const std::string& name, const Polygon_2& polygon, const Lattice_fixture_options& options,
               const Lattice_timing& timing, const std::string& plate) {
  const Lattice_fixture_statistics& s = timing.result.statistics;
  std::printf("%-34s %5zu %8.4g %11s %9zu %12zu %10zu %9zu %7zu %8.3f %8.3f\n", name.c_str(), polygon.size(), options.pitch,
              plate.c_str(), timing.result.count, s.locator_triples, s.poses, s.interval_poses, s.exact_poses, timing.cpu,
              timing.wall);
  std::fflush(stdout);
}

std::string pitches(int plate) { return std::to_string(plate) + "x" + std::to_string(plate) + "p"; }

int run_bench_lattice(const Bench_lattice_arguments& arguments) {
  const char* files[] = {"synthesis/lattice_part_10.json", "synthesis/l_shape.json", "three_finger_bracket.json",
                         "fixture_form_closure.json", "trinkle_fc.json"};
  const char* target = files[0];
  std::printf("bench lattice: locator radius 0.2 pitch, stroke = pitch, threads %s, process CPU and wall seconds "
              "(best of %d); plate NxNp = N x N pitches = (N+1) x (N+1) holes\n",
              arguments.threads == 0 ? "all cores" : std::to_string(arguments.threads).c_str(), arguments.repeats);
  if (!arguments.target) {
    print_header();
    for (const char* name : files) {
      const Polygon_2 polygon(read_outline((std::filesystem::path(arguments.data) / name).string()).vertices());
      for (int divisions : {4, 8}) {
        const Lattice_fixture_options options = case_options(polygon, divisions, arguments.plate, arguments.threads);
        print_row(name, polygon, options, time_case(polygon, options, arguments.repeats), pitches(arguments.plate));
      }
    }
    return 0;
  }
  // issue 16's target: a 10-edge part on a 20 x 20 plate, read as holes, pitches and units
  std::printf("target (issue 16): a 10-edge part on a 20 x 20 plate: 20 x 20 holes, 20 x 20 pitches, 20 x 20 units\n");
  print_header();
  const Polygon_2 polygon(read_outline((std::filesystem::path(arguments.data) / target).string()).vertices());
  for (int divisions : {4, 8}) {
    const double pitch = polygon.size_scale() / divisions;
    const int units = static_cast<int>(std::floor(20.0 / pitch + 1e-9));  // the most pitches within 20 units
    const std::pair<int, std::string> readings[] = {
        {19, "20x20holes"}, {20, "20x20p"}, {units, "20x20u=" + std::to_string(units) + "p"}};
    for (const auto& [plate, label] : readings) {
      const Lattice_fixture_options options = case_options(polygon, divisions, plate, arguments.threads);
      print_row(target, polygon, options, time_case(polygon, options, arguments.repeats), label);
    }
  }
  return 0;
}

const Command_registration registration(
    "bench", "lattice",
    "modular fixtures on a lattice (SPEC 11, Brost-Goldberg): fixtures found and time for the bundled polygons at two "
    "pitches, and issue 16's 10-edge target on a 20 x 20 plate (holes, pitches, units)",
    [](CLI::App& command) {
      auto arguments = std::make_shared<Bench_lattice_arguments>();
      command.add_option("--data", arguments->data, "the data/ directory (default: data, run from the source tree)")->check(non_empty_path());
      add_integer_option(command, "--plate", arguments->plate, 1, 1000, "plate size in pitches (square, default 20)");
      add_integer_option(command, "--repeats", arguments->repeats, 1, 100, "runs per case, the best time reported (default 1)");
      add_threads_option(command, arguments->threads);
      command.add_flag("--target", arguments->target,
                       "instead of the table: issue 16's target part at both pitches on a 20 x 20 plate read as holes, "
                       "pitches and units");
      return [arguments] { return run_bench_lattice(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
