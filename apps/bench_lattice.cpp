/// `poinsot bench lattice`: the complete enumeration of modular fixtures on a lattice (SPEC
/// 11; closure/modular_fixture.h) for the polygons bundled in data/, each at two pitches
/// (the part's larger extent over 4 and over 8) with locators of radius 0.2 pitch, on a
/// 20 x 20 plate: fixtures found, the enumeration's counters (poses decided by intervals alone
/// and poses whose exact pose was needed) and the CPU time of one thread.

#include "command_registry.h"
#include "cpu_time.h"
#include "options.h"

#include <poinsot/closure/modular_fixture.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon.h>
#include <poinsot/io/outline.h>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace poinsot::apps {
namespace {

struct Bench_lattice_arguments {
  std::string data = "data";
  int plate = 20;
  int repeats = 1;
};

int run_bench_lattice(const Bench_lattice_arguments& arguments) {
  const char* files[] = {"synthesis/lattice_part_10.json", "synthesis/l_shape.json", "three_finger_bracket.json",
                         "fixture_form_closure.json", "trinkle_fc.json"};
  std::printf("bench lattice: %d x %d plate, locator radius 0.2 pitch, stroke = pitch, one thread, CPU seconds "
              "(best of %d)\n",
              arguments.plate, arguments.plate, arguments.repeats);
  std::printf("%-34s %5s %8s %9s %12s %10s %9s %7s %9s\n", "polygon", "edges", "pitch", "fixtures", "hole_triples",
              "poses", "interval", "exact", "seconds");
  std::fflush(stdout);
  for (const char* name : files) {
    const std::string path = (std::filesystem::path(arguments.data) / name).string();
    const Outline outline = read_outline(path);
    const Polygon_2 polygon(outline.vertices());
    for (int divisions : {4, 8}) {
      Lattice_fixture_options options;
      options.pitch = polygon.size_scale() / divisions;
      options.locator_radius = 0.2 * options.pitch;
      options.plate_width = options.plate_height = arguments.plate;
      double best = 1e300;
      Lattice_fixture_result result;
      for (int k = 0; k < arguments.repeats; ++k) {
        const double start = thread_cpu_seconds();
        result = enumerate_lattice_fixtures(polygon.vertices(), options);
        best = std::min(best, thread_cpu_seconds() - start);
      }
      std::printf("%-34s %5zu %8.4g %9zu %12zu %10zu %9zu %7zu %9.3f\n", name, polygon.size(), options.pitch, result.count,
                  result.statistics.locator_triples, result.statistics.poses, result.statistics.interval_poses,
                  result.statistics.exact_poses, best);
      std::fflush(stdout);
    }
  }
  return 0;
}

const Command_registration registration(
    "bench", "lattice",
    "modular fixtures on a lattice (SPEC 11, Brost-Goldberg): fixtures found and time for the bundled polygons at two pitches",
    [](CLI::App& command) {
      auto arguments = std::make_shared<Bench_lattice_arguments>();
      command.add_option("--data", arguments->data, "the data/ directory (default: data, run from the source tree)")->check(non_empty_path());
      add_integer_option(command, "--plate", arguments->plate, 1, 1000, "plate size in pitches (square, default 20)");
      add_integer_option(command, "--repeats", arguments->repeats, 1, 100, "runs per case, the best time reported (default 1)");
      return [arguments] { return run_bench_lattice(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
