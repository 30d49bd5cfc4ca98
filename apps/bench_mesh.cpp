/// `poinsot bench mesh`: where the time of loading a big mesh goes, stage by stage (import,
/// weld, cleaning, edges, orientation, self-intersection, mass properties, ray-scene build),
/// for given files or for 1M-triangle meshes made at run time (assimp-testmodels' Wuson cut
/// 17 x 17, and an icosphere: both written as GLB to a scratch folder); the self-intersection
/// test on the fans of issue 11; and, with `--baseline BINARY` (an older `poinsot`), whole
/// `poinsot contacts` processes of both binaries side by side on the same files (wall, CPU
/// and memory, best of `--runs`), with ratios. Markdown tables on stdout.

#include "command_registry.h"
#include "cpu_time.h"
#include "options.h"
#include "process_timing.h"

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/mesh_repair.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/geometry/ray_scene.h>
#include <poinsot/io/mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>


namespace poinsot::apps {
namespace {

struct Bench_mesh_arguments {
  std::vector<std::string> files;
  std::string model = "/usr/share/assimp/models/OFF/Wuson.off";
  std::size_t triangles = 1000000;
  std::string baseline;
  int runs = 2;
  bool self_intersection = true;
  std::size_t count = 1000;
  std::string keep;  ///< folder for the made meshes (kept); default a temporary one, removed
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// One load of a file, stage by stage.
struct Load_timing {
  Mesh_stage_seconds stages;
  double scene = 0.0;  ///< Ray_scene add_mesh + commit (Embree BVH)
  double wall = 0.0;   ///< load_mesh and the scene, wall
  double cpu = 0.0;    ///< the same, CPU seconds of the process (all threads)
  double self_intersection_cpu = 0.0;
  bool self_intersecting = false;
  std::size_t triangles = 0;
  bool closed = false;
  std::size_t components = 0;
};

/// loads `path` as `contacts` does and builds its ray scene, then times the
/// self-intersection test on the loaded mesh on its own (`load_mesh` skips it above 300 000
/// triangles by default, so it is left out of the totals).
Load_timing time_load(const std::string& path) {
  Load_timing timing;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = process_cpu_seconds();
  Mesh_load_options options;
  options.check_self_intersections = false;
  const Loaded_mesh loaded = load_mesh(path, options);
  const auto scene_start = std::chrono::steady_clock::now();
  Ray_scene scene;
  scene.add_mesh(loaded.mesh);
  scene.commit();
  timing.scene = seconds_since(scene_start);
  timing.wall = seconds_since(start);
  timing.cpu = process_cpu_seconds() - cpu_start;
  timing.stages = loaded.seconds;
  const auto test_start = std::chrono::steady_clock::now();
  const double test_cpu = thread_cpu_seconds();
  timing.self_intersecting = has_self_intersections(loaded.mesh);
  timing.stages.self_intersection = seconds_since(test_start);
  timing.self_intersection_cpu = thread_cpu_seconds() - test_cpu;
  timing.triangles = loaded.mesh.size();
  timing.closed = loaded.report.closed;
  timing.components = loaded.report.components;
  return timing;
}

/// returns the printf-formatted text.
template <class... Values>
std::string format(const char* pattern, Values... values) {
  const int size = std::snprintf(nullptr, 0, pattern, values...);
  std::string text(static_cast<std::size_t>(std::max(size, 0)) + 1, '\0');
  std::snprintf(text.data(), text.size(), pattern, values...);
  text.pop_back();
  return text;
}

/// runs `make` in a child process, so that the memory it takes does not count in the peak
/// memory of the processes this one starts later (Linux carries a parent's peak over into
/// the children it starts).
void in_child_process(const std::function<void()>& make) {
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw Error("bench mesh: cannot start a process to make the meshes");
  if (pid == 0) {
    int status = 0;
    try {
      make();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "poinsot: error: %s\n", e.what());
      status = 2;
    }
    std::fflush(stderr);
    _exit(status);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw Error("bench mesh: making the meshes failed");
}

std::string this_binary() {
  std::error_code code;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", code);
  if (code) throw Error("bench mesh: cannot find this program's path");
  return self.string();
}

int run_bench_mesh(const Bench_mesh_arguments& args) {
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  std::printf(
      "# poinsot bench mesh\n\nload average at start %.2f (other processes share the %u cores); every figure "
      "the faster of %d runs\n\n",
      load[0], std::thread::hardware_concurrency(), args.runs);

  // the files: given, or made at run time
  std::vector<std::pair<std::string, std::string>> files;  // (label, path)
  std::filesystem::path scratch;
  if (args.files.empty()) {
    scratch = args.keep.empty()
                  ? std::filesystem::temp_directory_path() / ("poinsot_bench_mesh_" + std::to_string(::getpid()))
                  : std::filesystem::path(args.keep);
    std::filesystem::create_directories(scratch);
    Mesh_load_options options;
    options.check_self_intersections = false;
    const std::size_t model_size = load_mesh(args.model, options).mesh.size();
    const int factor =
        std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(args.triangles) / model_size))));
    int levels = 0;
    while (20.0 * std::pow(4.0, levels) < static_cast<double>(args.triangles)) ++levels;
    const std::string subdivided = (scratch / "subdivided.glb").string(), sphere = (scratch / "icosphere.glb").string();
    in_child_process([&] {
      Mesh_load_options load_options;
      load_options.check_self_intersections = false;
      Scene_part part;
      part.name = "object";
      part.mesh = subdivide_uniform(load_mesh(args.model, load_options).mesh, factor);
      write_scene(subdivided, std::span<const Scene_part>(&part, 1));
      part.mesh = icosphere(levels, 1.0);
      write_scene(sphere, std::span<const Scene_part>(&part, 1));
    });
    files.push_back({std::filesystem::path(args.model).filename().string() + " cut " + std::to_string(factor) + " x " +
                         std::to_string(factor) + " (GLB)",
                     subdivided});
    files.push_back({"icosphere, " + std::to_string(levels) + " levels (GLB, closed)", sphere});
  } else {
    for (const std::string& file : args.files) files.push_back({std::filesystem::path(file).filename().string(), file});
  }

  // whole processes first, while this process is small: Linux carries a parent's peak
  // memory over into the children it starts
  std::string processes;
  if (!args.baseline.empty()) {
    std::string& out = processes;
    const std::string self = this_binary();
    out += format(
        "## Whole `poinsot contacts FILE --count %zu --top 3` processes, this build against %s\n\n"
        "| file | build | wall s | CPU s | max RSS MB | baseline / this (wall) | baseline / this (CPU) |\n"
        "|---|---|---|---|---|---|---|\n",
        args.count, args.baseline.c_str());
    for (const auto& [label, path] : files) {
      const std::vector<std::string> tail = {"contacts", path, "--count", std::to_string(args.count), "--top", "3"};
      std::vector<std::string> old_command = {args.baseline}, new_command = {self};
      old_command.insert(old_command.end(), tail.begin(), tail.end());
      new_command.insert(new_command.end(), tail.begin(), tail.end());
      // alternate, so that both meet the same load
      Process_timing old_best, new_best;
      for (int r = 0; r < args.runs; ++r) {
        const Process_timing o = run_process(old_command), n = run_process(new_command);
        if (o.wall < old_best.wall) old_best = o;
        if (n.wall < new_best.wall) new_best = n;
      }
      out += format("| %s | baseline | %.2f | %.2f | %.0f | | |\n", label.c_str(), old_best.wall, old_best.cpu,
                    old_best.max_rss_mb);
      out += format("| %s | this | %.2f | %.2f | %.0f | %.1f | %.1f |\n", label.c_str(), new_best.wall, new_best.cpu,
                    new_best.max_rss_mb, old_best.wall / new_best.wall, old_best.cpu / new_best.cpu);
      if (old_best.status != 0 || new_best.status != 0)
        out += format("| %s | exit statuses %d (baseline), %d (this) | | | | | |\n", label.c_str(), old_best.status,
                      new_best.status);
    }
    out += format("\n");
  }
  std::printf(
      "## Loading, stage by stage (s, wall; `load_mesh` then the Embree scene)\n\n"
      "| file | triangles | closed | components | import | weld | clean | edges | orientation | properties | "
      "scene build | total wall | total CPU | self-intersection test (wall, CPU) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [label, path] : files) {
    Load_timing best;
    best.wall = INFINITY;
    for (int r = 0; r < args.runs; ++r) {
      const Load_timing t = time_load(path);
      if (t.wall < best.wall) best = t;
    }
    const Mesh_stage_seconds& s = best.stages;
    std::printf(
        "| %s | %zu | %s | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f, %.3f (%s) |\n",
        label.c_str(), best.triangles, best.closed ? "yes" : "no", best.components, s.import, s.weld, s.clean, s.edges,
        s.orientation, s.properties, best.scene, best.wall, best.cpu, s.self_intersection, best.self_intersection_cpu,
        best.self_intersecting ? "intersects" : "none");
  }
  std::printf(
      "\nTotals: `load_mesh` as `contacts` runs it and the Embree scene; total CPU is the process's, "
      "all threads (Embree builds on both cores). The self-intersection test is timed apart on the loaded "
      "mesh: `load_mesh` skips it above 300 000 triangles by default (`self_intersection_limit`).\n\n");

  if (args.self_intersection) {
    std::printf(
        "## Self-intersection test on fans (issue 11: 26 s and 50 s with CGAL's does_self_intersect)\n\n"
        "| mesh | triangles | intersects | wall s | CPU s |\n|---|---|---|---|---|\n");
    const std::vector<std::pair<std::string, Triangle_mesh>> fans = {
        {"cylinder with 10 000-segment fan caps", fan_cylinder_mesh(10000)}, {"flat fan", flat_fan_mesh(20000)}};
    for (const auto& [name, mesh] : fans) {
      double wall = INFINITY, cpu = INFINITY;
      bool found = false;
      for (int r = 0; r < args.runs; ++r) {
        const auto start = std::chrono::steady_clock::now();
        const double cpu_start = thread_cpu_seconds();
        found = has_self_intersections(mesh);
        cpu = std::min(cpu, thread_cpu_seconds() - cpu_start);
        wall = std::min(wall, seconds_since(start));
      }
      std::printf("| %s | %zu | %s | %.3f | %.3f |\n", name.c_str(), mesh.size(), found ? "yes" : "no", wall, cpu);
    }
    std::printf("\n");
  }

  std::fputs(processes.c_str(), stdout);
  if (!scratch.empty() && args.keep.empty()) {
    std::error_code code;
    std::filesystem::remove_all(scratch, code);
  }
  return 0;
}

const Command_registration registration{
    "bench", "mesh",
    "mesh loading stage by stage on 1M-triangle meshes (or given files), the self-intersection test on fans, and "
    "whole contacts processes against an older build",
    [](CLI::App& command) {
      auto args = std::make_shared<Bench_mesh_arguments>();
      command.add_option("files", args->files, "mesh files (default: 1M-triangle meshes made at run time)");
      command.add_option("--model", args->model, "model to subdivide when no file is given")->capture_default_str();
      add_integer_option<std::size_t>(command, "--triangles", args->triangles, 1, 100000000,
                                      "made meshes have at least this many triangles, 1 to 1e8");
      command.add_option("--baseline", args->baseline, "an older poinsot binary to compare whole contacts runs with");
      add_integer_option(command, "--runs", args->runs, 1, 100,
                         "runs of each measurement (the fastest counts), 1 to 100");
      add_integer_option<std::size_t>(command, "--count", args->count, 1, 1000000000,
                                      "contacts trials in the whole-process runs, 1 to 1e9");
      command.add_option("--keep", args->keep, "write the made meshes to this folder and keep them");
      command.add_flag("!--no-self-intersection", args->self_intersection, "skip the fans' self-intersection test");
      return [args] { return run_bench_mesh(*args); };
    }};

}  // namespace
}  // namespace poinsot::apps
