/// `poinsot bench synth3d`: spatial synthesis over mesh surfaces (synthesis/synth3d.h) by
/// simulated annealing against random search at the same number of evaluations, on an
/// ellipsoid mesh, a cube, the duck and a >= 1M-triangle mesh (Wuson from assimp-testmodels,
/// subdivided), with 4-contact grasps (mu = 0.5, Q1) and 7-contact fixtures (mu = 0,
/// D-optimality with form closure): wall time, evaluations per second, evaluations and time
/// to the first closure layout, best quality. Median over seeds.

#include "command_registry.h"
#include "options.h"

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/mesh.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/mesh_io.h>
#include <poinsot/synthesis/mesh_surface.h>
#include <poinsot/synthesis/synth3d.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace poinsot::apps {
namespace {

struct Bench_arguments {
  int seeds = 1;
  int threads = 2;
  std::string objects = "ellipsoid,cube,duck,wuson-1m";
  std::string models = "/usr/share/assimp/models";
};

struct Bench_object {
  std::string name;
  Triangle_mesh mesh;
};

Triangle_mesh scaled_to(Triangle_mesh mesh, double diagonal) {
  const Box_3 box = bounding_box(mesh);
  const Vector3 centre = 0.5 * (box.min + box.max);
  const double factor = diagonal / box.diagonal();
  for (Vector3& v : mesh.vertices) v = (v - centre) * factor;
  return mesh;
}

Bench_object make_object(const std::string& name, const std::string& models) {
  if (name == "ellipsoid") {
    Triangle_mesh mesh = icosphere(4, 1.0);
    for (Vector3& v : mesh.vertices) v = Vector3(2.0 * v.x(), v.y(), v.z());
    return {"ellipsoid 2x1x1 (icosphere 4, 5 120 triangles)", mesh};
  }
  if (name == "cube") return {"cube 1x1x1 (12 triangles)", box_mesh({0.5, 0.5, 0.5})};
  Mesh_load_options options;
  options.check_self_intersections = false;
  if (name == "duck") {
    Triangle_mesh mesh = load_mesh(models + "/Collada/duck.dae", options).mesh;
    return {"duck (" + std::to_string(mesh.size()) + " triangles)", scaled_to(std::move(mesh), 160.0)};
  }
  if (name == "wuson-1m") {
    const Triangle_mesh model = load_mesh(models + "/STL/Wuson.stl", options).mesh;
    // every triangle cut into factor^2: at least a million triangles
    const int factor = static_cast<int>(std::ceil(std::sqrt(1e6 / static_cast<double>(model.size()))));
    Triangle_mesh mesh = subdivide_uniform(model, factor);
    return {"Wuson x" + std::to_string(factor * factor) + " (" + std::to_string(mesh.size()) + " triangles)",
            scaled_to(std::move(mesh), 160.0)};
  }
  throw Error("--objects: unknown object '" + name + "' (ellipsoid, cube, duck, wuson-1m)");
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string count_text(double v) { return v < 0 ? std::string("never") : std::to_string(static_cast<long long>(v)); }

int run_bench(const Bench_arguments& args) {
  std::vector<std::string> names;
  std::stringstream list(args.objects);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) names.push_back(item);
  std::printf(
      "poinsot bench synth3d: annealing (thesis schedule: 150 steps x 100 n moves shared by 4 chains, cooling "
      "0.95, stagnation stop) vs random search with the same number of evaluations; median of %d seed(s); %d "
      "threads\n\n",
      args.seeds, args.threads);
  std::printf(
      "| object | mode | n | SA wall s | SA CPU s | evaluations | evals/s | first FC eval | first FC ms | SA best | RS "
      "best | "
      "measure |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& name : names) {
    const auto load_start = std::chrono::steady_clock::now();
    const Bench_object object = make_object(name, args.models);
    const Mesh_properties properties = mesh_properties(object.mesh);
    const Vector3 origin = properties.volume_centroid;
    const double r_max = max_distance_from(object.mesh, origin);
    const Mesh_surface surface(object.mesh);
    const double prepare_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
    for (const bool fixture : {false, true}) {
      std::vector<double> seconds, cpu, evaluations, rate, first, first_ms, sa_best, rs_best;
      Spatial_synthesis_options options;
      options.fixture = fixture;
      options.contacts = fixture ? 7 : 4;
      options.mu = fixture ? 0.0 : 0.5;
      options.objective = fixture ? Spatial_objective::d_optimal : Spatial_objective::q1;
      options.threads = args.threads;
      for (int seed = 1; seed <= args.seeds; ++seed) {
        options.seed = static_cast<std::uint64_t>(seed);
        const std::clock_t cpu_start = std::clock();
        const Spatial_synthesis_result annealed = synthesise_spatial(surface, origin, r_max, options);
        cpu.push_back(static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
        const Spatial_synthesis_result random =
            random_search_spatial(surface, origin, r_max, options, std::max(1LL, annealed.evaluations));
        seconds.push_back(annealed.seconds);
        evaluations.push_back(static_cast<double>(annealed.evaluations));
        rate.push_back(annealed.evaluations / annealed.seconds);
        first.push_back(static_cast<double>(annealed.first_closure_evaluation));
        first_ms.push_back(annealed.first_closure_seconds >= 0 ? 1e3 * annealed.first_closure_seconds : -1.0);
        sa_best.push_back(annealed.feasible ? annealed.layouts.front().objective : NAN);
        rs_best.push_back(random.feasible ? random.layouts.front().objective : NAN);
        if (annealed.proven_impossible) std::printf("(impossible: %s)\n", annealed.reason.c_str());
      }
      std::printf("| %s | %s | %d | %.3f | %.3f | %.0f | %.3g | %s | %.1f | %.4g | %.4g | %s |\n", object.name.c_str(),
                  fixture ? "fixture" : "grasp mu 0.5", options.contacts, median(seconds), median(cpu),
                  median(evaluations), median(rate), count_text(median(first)).c_str(), median(first_ms),
                  median(sa_best), median(rs_best), fixture ? "det(G^T G), larger better" : "Q1, smaller better");
      std::fflush(stdout);
    }
    std::printf("| %s | (mesh preparation: %.2f s) | | | | | | | | | | |\n", object.name.c_str(), prepare_seconds);
  }
  std::printf(
      "\nSA time includes the search's set-up (sharp-edge grid; fixtures: the surface's locating rank) and "
      "re-checking every returned layout with FC_Test_1, FC_Test_2, ray shooting and Qhull; CPU is the process's "
      "over all threads. evals/s: per wall second. first FC eval: evaluations of the fastest chain until its "
      "first closure layout; first FC ms: wall time from the call to it. Mesh preparation (once per mesh, not "
      "in SA time): mass properties, Embree scene, creases.\n");
  return 0;
}

const Command_registration registration{
    "bench", "synth3d", "spatial synthesis on meshes: annealing vs random search at an equal evaluation budget",
    [](CLI::App& command) {
      auto args = std::make_shared<Bench_arguments>();
      command.add_option("--seeds", args->seeds, "runs per case, 1 to 1000 (median reported; default 1)")
          ->check(integer_range<long long>(1, 1000));
      command.add_option("--threads", args->threads, "worker threads, 0 to 256 (default 2; 0: all cores)")
          ->check(integer_range<long long>(0, max_threads));
      command.add_option("--objects", args->objects, "comma-separated: ellipsoid, cube, duck, wuson-1m")
          ->capture_default_str();
      command.add_option("--models", args->models, "assimp-testmodels folder")->capture_default_str();
      return [args] { return run_bench(*args); };
    }};

}  // namespace
}  // namespace poinsot::apps
