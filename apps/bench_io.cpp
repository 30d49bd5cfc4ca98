/// `poinsot bench io`: how fast `check2d` and `check3d` label JSON Lines grasps (issue 11,
/// Throughput). Writes `--grasps` seeded 4-contact grasps (planar: on an ellipse; spatial: on
/// an ellipsoid) as JSON Lines to a scratch folder, then
/// 1. whole processes side by side in one run (CPU time of the child, wall time, peak memory;
///    standard output into a regular file of the scratch folder):
///    `check2d` default, `check2d --brief`, `check2d --brief --method geometric` and
///    `--method rayshoot`, `check3d --brief` (fc1), `check2d --brief --threads 1`, and with
///    `--baseline BINARY` (an older `poinsot`) the same commands, without `--brief` when it
///    does not have it and always without `--threads`;
/// 2. in this process, the stages one after the other on the same files, in batches of 1 000
///    problems: parse (the reader), decide (the checker alone, set up as for --brief: the
///    in-core verdict time) and write (the default and the brief lines into one buffer), per
///    grasp, CPU time of this thread.
/// Prints Markdown tables with the targets of issue 11 and whether each is met (`check2d
/// --brief` by wall time on every core this process may use, and by CPU time on one thread).

#include "command_registry.h"
#include "cpu_time.h"
#include "options.h"
#include "process_timing.h"
#include "problem_context.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/io/grasp_json.h>
#include <poinsot/io/json_text.h>
#include <poinsot/io/verdict_json.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace poinsot::apps {
namespace {

struct Bench_io_arguments {
  std::size_t grasps = 1000000;
  std::uint64_t seed = 1;
  int runs = 1;
  std::string baseline;
  std::string keep;  ///< folder for the made files (kept); default a temporary one, removed
};

/// writes `count` planar grasps (4 contacts on the ellipse x = 2 cos t, y = sin t, inward
/// normals, mu 0.3) as JSON Lines to `path`.
void write_planar_grasps(const std::string& path, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
  std::string text;
  text.reserve(count * 200);
  for (std::size_t i = 0; i < count; ++i) {
    text += R"({"dimension":2,"mu":0.3,"contacts":[)";
    for (int k = 0; k < 4; ++k) {
      const double t = angle(random);
      const double nx = -std::cos(t), ny = -2.0 * std::sin(t), length = std::hypot(nx, ny);
      text += k ? R"(,{"point":[)" : R"({"point":[)";
      append_json_number(text, 2.0 * std::cos(t));
      text += ',';
      append_json_number(text, std::sin(t));
      text += R"(],"normal":[)";
      append_json_number(text, nx / length);
      text += ',';
      append_json_number(text, ny / length);
      text += "]}";
    }
    text += "]}\n";
  }
  std::ofstream(path, std::ios::binary) << text;
}

/// writes `count` spatial grasps (4 contacts on the ellipsoid with semi-axes 2, 1.5, 1,
/// inward normals, mu 0.5, the default 12-edge pyramid) as JSON Lines to `path`.
void write_spatial_grasps(const std::string& path, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed + 1);
  std::normal_distribution<double> gaussian;
  const double a = 2.0, b = 1.5, c = 1.0;
  std::string text;
  text.reserve(count * 260);
  for (std::size_t i = 0; i < count; ++i) {
    text += R"({"dimension":3,"mu":0.5,"contacts":[)";
    for (int k = 0; k < 4; ++k) {
      Vector3 u(gaussian(random), gaussian(random), gaussian(random));
      u.normalize();
      const Vector3 point(a * u.x(), b * u.y(), c * u.z());
      const Vector3 normal = -Vector3(point.x() / (a * a), point.y() / (b * b), point.z() / (c * c)).normalized();
      text += k ? R"(,{"point":[)" : R"({"point":[)";
      for (int j = 0; j < 3; ++j) {
        if (j) text += ',';
        append_json_number(text, point[j]);
      }
      text += R"(],"normal":[)";
      for (int j = 0; j < 3; ++j) {
        if (j) text += ',';
        append_json_number(text, normal[j]);
      }
      text += "]}";
    }
    text += "]}\n";
  }
  std::ofstream(path, std::ios::binary) << text;
}

/// runs the command `runs` times, its standard output into the file `output` (as a user
/// labelling grasps would), and keeps the fastest (CPU time); throws when it fails.
Process_timing best_of(const std::vector<std::string>& arguments, int runs, const std::string& output) {
  Process_timing best;
  for (int run = 0; run < runs; ++run) {
    const Process_timing timing = run_process(arguments, output);
    if (timing.status != 0)
      throw Error("bench io: " + arguments[1] + " exited with status " + std::to_string(timing.status));
    if (timing.cpu < best.cpu) best = timing;
  }
  return best;
}

/// returns the path of the running executable.
std::string own_executable() {
  std::error_code error;
  const std::filesystem::path path = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw Error("bench io: cannot find the poinsot executable (/proc/self/exe)");
  return path.string();
}

/// returns whether the poinsot binary `program` has `check2d --brief` (builds before issue 11's
/// `--brief` have not: their rows run the same command with the full lines).
bool has_brief(const std::string& program) {
  const std::string command = "'" + program + "' check2d --help 2>/dev/null";
  std::FILE* help = ::popen(command.c_str(), "r");
  if (!help) return false;
  std::string text;
  char buffer[4096];
  for (std::size_t read; (read = std::fread(buffer, 1, sizeof buffer, help)) > 0;) text.append(buffer, read);
  ::pclose(help);
  return text.find("--brief") != std::string::npos;
}

/// CPU time of this thread around `work`, in seconds.
template <class Work>
double cpu_seconds(Work&& work) {
  const double start = thread_cpu_seconds();
  work();
  return thread_cpu_seconds() - start;
}

std::string microseconds(double seconds, std::size_t grasps) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", 1e6 * seconds / static_cast<double>(grasps));
  return text;
}

std::string fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

/// The in-process stages of one file and method, in seconds for the whole file.
struct Stages {
  double parse = 0.0, decide = 0.0, write_default = 0.0, write_brief = 0.0;
  std::size_t force_closure = 0;
};

/// times the stages of `check2d` (`planar`) or `check3d` on the file at `path`, batch by batch
/// (1 000 problems: parsed, then decided, then written in full and in brief), so that each
/// stage works on problems in cache as the command's problem-by-problem loop does, and the
/// clock is read twice per batch, not per problem. `method` is "geometric", "rayshoot" or
/// "fc1"; the checkers are set up as the commands set them up (no certificate for --brief: the
/// decide stage is timed both ways, the brief write takes the brief verdicts).
Stages stages_of(const std::string& path, const std::string& method) {
  constexpr std::size_t batch = 1000;
  Stages stages;
  std::vector<Grasp_problem> problems(batch);
  std::vector<Geometric_result> geometric(batch);
  std::vector<Verdict> verdicts(batch);
  auto geometric_options = [](bool certificate) {
    Geometric_options options;
    options.keep_polygon = false;  // as check2d without --svg
    options.compute_certificate = certificate;
    return options;
  };
  Geometric_checker checker(geometric_options(true)), brief_checker(geometric_options(false));
  Planar_ray_shooting_checker ray_checker;
  Spatial_checker spatial_checker;
  Spatial_options brief_options;
  brief_options.certificate = false;
  Spatial_checker spatial_brief_checker(brief_options);
  std::string output;
  reserve_output(output, batch * 8000);
  Grasp_problem_reader reader = Grasp_problem_reader::open(path);
  for (bool more = true; more;) {
    std::size_t count = 0;
    stages.parse += cpu_seconds([&] {
      while (count < batch && (more = reader.next(problems[count]))) ++count;
    });
    auto decide = [&](bool brief) {
      return cpu_seconds([&] {
        for (std::size_t i = 0; i < count; ++i) {
          if (method == "geometric") geometric[i] = (brief ? brief_checker : checker).check(problems[i].planar().grasp);
          else if (method == "rayshoot") verdicts[i] = ray_checker.check(problems[i].planar().grasp);
          else verdicts[i] = (brief ? spatial_brief_checker : spatial_checker).check(problems[i].spatial().grasp, Method::fc1);
        }
      });
    };
    auto verdict = [&](std::size_t i) -> const Verdict& { return method == "geometric" ? geometric[i].verdict : verdicts[i]; };
    decide(false);
    output.clear();
    stages.write_default += cpu_seconds([&] {
      for (std::size_t i = 0; i < count; ++i) {
        Verdict_json_context context;
        context.line = problems[i].line;
        context.name = problems[i].name;
        if (method == "geometric") context.forces = &geometric[i].forces;
        if (method == "fc1") append_verdict_json(output, verdict(i), problems[i].spatial().grasp, context);
        else append_verdict_json(output, verdict(i), problems[i].planar().grasp, context);
        output += '\n';
      }
    });
    stages.decide += decide(true);
    for (std::size_t i = 0; i < count; ++i) stages.force_closure += verdict(i).force_closure();
    output.clear();
    stages.write_brief += cpu_seconds([&] {
      for (std::size_t i = 0; i < count; ++i) {
        append_brief_json(output, verdict(i), problems[i].line);
        output += '\n';
      }
    });
  }
  return stages;
}

int run_bench_io(const Bench_io_arguments& arguments) {
  namespace fs = std::filesystem;
  const std::size_t n = arguments.grasps;
  const fs::path folder = arguments.keep.empty()
                              ? fs::temp_directory_path() / ("poinsot_bench_io_" + std::to_string(::getpid()))
                              : fs::path(arguments.keep);
  fs::create_directories(folder);
  struct Cleanup {
    fs::path folder;
    bool remove;
    ~Cleanup() {
      std::error_code error;
      if (remove) fs::remove_all(folder, error);
    }
  } cleanup{folder, arguments.keep.empty()};
  const std::string planar = (folder / "planar.jsonl").string(), spatial = (folder / "spatial.jsonl").string();
  const std::string output = (folder / "output.jsonl").string();  // the commands' standard output
  // Made in a child process: Linux carries a parent's peak memory into the children it
  // starts, which would hide the commands' own peak memory.
  std::fflush(stdout);
  const pid_t maker = fork();
  if (maker < 0) throw Error("bench io: cannot start a process to make the grasps");
  if (maker == 0) {
    write_planar_grasps(planar, n, arguments.seed);
    write_spatial_grasps(spatial, n, arguments.seed);
    _exit(0);
  }
  int made = 0;
  waitpid(maker, &made, 0);
  if (!WIFEXITED(made) || WEXITSTATUS(made) != 0) throw Error("bench io: making the grasps failed");

  std::printf("## bench io: %zu grasps of 4 contacts, seed %llu (planar file %.0f MB, spatial %.0f MB)\n\n", n,
              static_cast<unsigned long long>(arguments.seed), static_cast<double>(fs::file_size(planar)) / 1e6,
              static_cast<double>(fs::file_size(spatial)) / 1e6);

  // 1. Whole processes, side by side.
  const std::string self = own_executable();
  struct Command_row {
    std::string label;
    std::vector<std::string> arguments;  ///< after the program
    bool brief;
    Process_timing ours, theirs;
  };
  std::vector<Command_row> rows = {
      {"check2d (default)", {"check2d", planar}, false, {}, {}},
      {"check2d --brief", {"check2d", "--brief", planar}, true, {}, {}},
      {"check2d --brief --method geometric", {"check2d", "--brief", "--method", "geometric", planar}, true, {}, {}},
      {"check2d --brief --method rayshoot", {"check2d", "--brief", "--method", "rayshoot", planar}, true, {}, {}},
      {"check3d --brief (fc1)", {"check3d", "--brief", spatial}, true, {}, {}},
      {"check2d --brief --threads 1", {"check2d", "--brief", "--threads", "1", planar}, true, {}, {}},
  };
  const bool baseline_brief = !arguments.baseline.empty() && has_brief(arguments.baseline);
  auto baseline_arguments = [&](const std::vector<std::string>& command) {
    std::vector<std::string> theirs = {arguments.baseline};
    for (std::size_t i = 0; i < command.size(); ++i) {
      if (command[i] == "--threads") {  // a baseline of one thread may not have the option
        ++i;
        continue;
      }
      if (baseline_brief || command[i] != "--brief") theirs.push_back(command[i]);
    }
    return theirs;
  };
  for (Command_row& row : rows) {
    std::vector<std::string> ours = {self};
    ours.insert(ours.end(), row.arguments.begin(), row.arguments.end());
    row.ours = best_of(ours, arguments.runs, output);
    if (!arguments.baseline.empty()) {
      const std::vector<std::string> theirs = baseline_arguments(row.arguments);
      // The baseline's command of an earlier row (the same without --brief) is not run again.
      bool done = false;
      for (const Command_row& earlier : rows) {
        if (&earlier == &row) break;
        const std::vector<std::string> before = baseline_arguments(earlier.arguments);
        if (before == theirs || (before.size() + 2 == theirs.size() && theirs[theirs.size() - 3] == "--method" &&
                                 theirs[theirs.size() - 2] == "geometric" &&
                                 std::equal(before.begin(), before.end() - 1, theirs.begin()))) {
          row.theirs = earlier.theirs;
          done = true;
          break;
        }
      }
      if (!done) row.theirs = best_of(theirs, arguments.runs, output);
    }
  }
  std::printf(
      "### Whole processes (us per grasp; CPU time of the process, wall in brackets; best of %d; standard output "
      "into a file)\n\n",
      arguments.runs);
  if (arguments.baseline.empty()) {
    std::printf("| command | this build | peak MB |\n|---|---:|---:|\n");
    for (const Command_row& row : rows)
      std::printf("| %s | %s (%s) | %.0f |\n", row.label.c_str(), microseconds(row.ours.cpu, n).c_str(),
                  microseconds(row.ours.wall, n).c_str(), row.ours.max_rss_mb);
  } else {
    std::printf(baseline_brief ? "baseline: %s (the same commands, once for rows that are the same command)\n\n"
                               : "baseline: %s (no --brief there: it runs the same command with the full lines, once "
                                 "for the rows that are then the same command)\n\n",
                arguments.baseline.c_str());
    std::printf("| command | this build | peak MB | baseline | peak MB | baseline / this build (CPU) |\n");
    std::printf("|---|---:|---:|---:|---:|---:|\n");
    for (const Command_row& row : rows)
      std::printf("| %s | %s (%s) | %.0f | %s (%s) | %.0f | %s |\n", row.label.c_str(),
                  microseconds(row.ours.cpu, n).c_str(), microseconds(row.ours.wall, n).c_str(), row.ours.max_rss_mb,
                  microseconds(row.theirs.cpu, n).c_str(), microseconds(row.theirs.wall, n).c_str(),
                  row.theirs.max_rss_mb, fixed(row.theirs.cpu / row.ours.cpu, 2).c_str());
  }

  // 2. In-process stages (after the processes, for the same reason).
  const Stages geometric = stages_of(planar, "geometric"), rayshoot = stages_of(planar, "rayshoot"),
               fc1 = stages_of(spatial, "fc1");
  std::printf("\n### In-process stages (us per grasp, CPU time of one thread, batches of 1 000 problems)\n\n");
  std::printf("| problems, method | FC | parse | decide (in-core verdict, as --brief) | write default | write brief |\n");
  std::printf("|---|---:|---:|---:|---:|---:|\n");
  auto stage_row = [&](const char* name, const Stages& s) {
    std::printf("| %s | %zu | %s | %s | %s | %s |\n", name, s.force_closure, microseconds(s.parse, n).c_str(),
                microseconds(s.decide, n).c_str(), microseconds(s.write_default, n).c_str(),
                microseconds(s.write_brief, n).c_str());
  };
  stage_row("planar, geometric", geometric);
  stage_row("planar, rayshoot", rayshoot);
  stage_row("spatial, fc1", fc1);

  // 3. The targets of issue 11 (CPU times: the box is shared, wall time is noisy).
  const double default_us = 1e6 * rows[0].ours.cpu / static_cast<double>(n);
  // --brief reads on one thread while another decides (all cores, 2 here): its figure is the
  // wall time; on one thread (--threads 1) the CPU time.
  const double brief_us = 1e6 * rows[1].ours.wall / static_cast<double>(n);
  const double brief_one_us = 1e6 * rows[5].ours.cpu / static_cast<double>(n);
  const double spatial_ratio = rows[4].ours.cpu / fc1.decide;
  const double method_ratio = rows[3].ours.cpu / rows[2].ours.cpu;
  auto met = [](bool yes) { return yes ? "met" : "NOT met"; };
  std::printf("\n### Targets (issue 11)\n\n| target | measured | |\n|---|---:|---|\n");
  std::printf("| check2d default <= 4 us per grasp | %.3f us | %s |\n", default_us, met(default_us <= 4.0));
  std::printf("| check2d --brief <= 1.5 us per grasp (%d cores, wall time) | %.3f us | %s |\n", reading_threads(0),
              brief_us, met(brief_us <= 1.5));
  std::printf("| check2d --brief --threads 1 <= 1.5 us per grasp (CPU time) | %.3f us | %s |\n", brief_one_us,
              met(brief_one_us <= 1.5));
  std::printf("| check3d --brief (fc1) <= 2x its in-core verdict time (%s us) | %.2fx | %s |\n",
              microseconds(fc1.decide, n).c_str(), spatial_ratio, met(spatial_ratio <= 2.0));
  std::printf("| check2d --brief: geometric >= 5x faster than rayshoot (whole processes) | %.2fx | %s |\n",
              method_ratio, met(method_ratio >= 5.0));
  return 0;
}

const Command_registration registration{
    "bench", "io",
    "check2d and check3d on JSON Lines grasps: parse, decide and write per grasp, whole processes (and an older "
    "build), against the issue 11 targets",
    [](CLI::App& command) {
      auto args = std::make_shared<Bench_io_arguments>();
      add_integer_option<std::size_t>(command, "--grasps", args->grasps, 1, 100000000,
                                      "grasps per file (planar and spatial), 1 to 1e8");
      add_seed_option(command, args->seed, "seed of the made grasps");
      add_integer_option(command, "--runs", args->runs, 1, 100, "runs of each process (the fastest counts), 1 to 100");
      command.add_option("--baseline", args->baseline, "an older poinsot binary to run the same commands with");
      command.add_option("--keep", args->keep, "write the made files to this folder and keep them")
          ->check(non_empty_path());
      return [args] { return run_bench_io(*args); };
    }};

}  // namespace
}  // namespace poinsot::apps
