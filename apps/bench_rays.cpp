/// `poinsot bench rays`: ray casting on a large mesh made at run time by uniform subdivision
/// of a shipped real model (default: Wuson from assimp-testmodels, about 1.08 M triangles),
/// side by side in one run (each figure the faster of two passes): BVH build times, rays per second for the poinsot Embree wrapper
/// (single rays and 8-wide packets), raw `rtcIntersect1` on the same rays, and CGAL's
/// AABB_tree, with ratios; 1 against 2 threads; and contact generation throughput.

#include "command_registry.h"
#include "options.h"
#include "cpu_time.h"

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/ray_scene.h>
#include <poinsot/io/mesh_io.h>
#include <poinsot/synthesis/contact_generation.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace poinsot::apps {
namespace {

struct Bench_rays_arguments {
  std::string model = "/usr/share/assimp/models/OFF/Wuson.off";
  std::size_t triangles = 1000000;
  std::size_t rays = 1000000;
  std::size_t aabb_rays = 200000;
  std::size_t candidates = 40000;
  std::uint64_t seed = 1;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// rays from a sphere around the mesh aimed at uniform points of its bounding box
std::vector<Ray> random_rays(const Box_3& box, std::size_t count, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  const Vector3 centre = 0.5 * (box.min + box.max);
  const double radius = box.diagonal();
  std::vector<Ray> rays(count);
  for (Ray& ray : rays) {
    const Vector3 on_sphere = Vector3(normal(generator), normal(generator), normal(generator)).normalized();
    const Vector3 target = box.min + Vector3(unit(generator), unit(generator), unit(generator)).cwiseProduct(box.max - box.min);
    ray.origin = centre + radius * on_sphere;
    ray.direction = (target - ray.origin).normalized();
  }
  return rays;
}

struct Timing {
  double wall = 0.0;
  double cpu = 0.0;  ///< CPU seconds summed over the worker threads
};

/// runs `work(begin, end)` on `threads` threads over [0, count); returns wall and CPU time.
/// On a shared machine the wall time of 2 threads shows the cores other jobs left us; the CPU
/// time shows the per-core rate.
template <class Work>
Timing timed_split_once(std::size_t count, int threads, Work work) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> cpu(threads, 0.0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      const double begin = thread_cpu_seconds();
      work(count * t / threads, count * (t + 1) / threads);
      cpu[t] = thread_cpu_seconds() - begin;
    });
  for (std::thread& thread : pool) thread.join();
  Timing timing;
  timing.wall = seconds_since(start);
  for (double c : cpu) timing.cpu += c;
  return timing;
}

/// the faster of two runs (the machine is shared: the slower one met more interference)
template <class Work>
Timing timed_split(std::size_t count, int threads, Work work) {
  const Timing first = timed_split_once(count, threads, work);
  const Timing second = timed_split_once(count, threads, work);
  return first.wall <= second.wall ? first : second;
}

struct Row {
  std::string method;
  int threads;
  std::size_t rays;
  Timing time;
  std::size_t hits;
};

int run_bench_rays(const Bench_rays_arguments& args) {
  if (args.triangles == 0 || args.rays == 0) throw Error("--triangles and --rays must be positive");
  Mesh_load_options load_options;
  load_options.check_self_intersections = false;
  const Loaded_mesh loaded = load_mesh(args.model, load_options);
  const int factor =
      std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(args.triangles) / loaded.mesh.size()))));
  auto start = std::chrono::steady_clock::now();
  const Triangle_mesh mesh = subdivide_uniform(loaded.mesh, factor);
  const double subdivide_seconds = seconds_since(start);
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  std::printf("# poinsot bench rays\n\nload average at start %.2f (other processes share the cores)\nmodel %s (%zu triangles), each triangle cut into %d x %d: %zu triangles, %zu "
              "vertices (%.2f s)\nhardware threads: %u\n\n",
              load[0], args.model.c_str(), loaded.mesh.size(), factor, factor, mesh.size(), mesh.vertices.size(),
              subdivide_seconds, std::thread::hardware_concurrency());

  start = std::chrono::steady_clock::now();
  Ray_scene embree(Ray_backend::embree);
  const std::uint32_t object = embree.add_mesh(mesh);
  embree.commit();
  const double embree_build = seconds_since(start);
  start = std::chrono::steady_clock::now();
  Ray_scene aabb(Ray_backend::aabb_tree);
  aabb.add_mesh(mesh);
  aabb.commit();
  const double aabb_build = seconds_since(start);
  std::printf("| structure | build (s) |\n|---|---|\n| Embree BVH (robust, medium quality) | %.3f |\n"
              "| CGAL AABB_tree (+ distance accelerator) | %.3f |\n\n",
              embree_build, aabb_build);

  const std::vector<Ray> rays = random_rays(bounding_box(mesh), args.rays, args.seed);
  std::vector<std::optional<Ray_hit>> hits(rays.size());
  std::vector<double> raw_t(rays.size()), wrapper_t(rays.size());
  std::vector<Row> rows;
  auto count_hits = [&] {
    return static_cast<std::size_t>(std::count_if(hits.begin(), hits.end(), [](const auto& h) { return h.has_value(); }));
  };
  auto count_raw = [&] {
    return static_cast<std::size_t>(std::count_if(raw_t.begin(), raw_t.end(), [](double t) { return std::isfinite(t); }));
  };
  // warm-up: one full pass pages in the BVH and the rays
  embree.raw_first_hit_distances(rays, raw_t);
  for (int threads : {1, 2}) {
    Timing s = timed_split(rays.size(), threads, [&](std::size_t b, std::size_t e) {
      embree.raw_first_hit_distances(std::span(rays).subspan(b, e - b), std::span(raw_t).subspan(b, e - b));
    });
    rows.push_back({"raw rtcIntersect1", threads, rays.size(), s, count_raw()});
    // a caller uses each hit as it comes: keep its distance, as the raw loop does
    s = timed_split(rays.size(), threads, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) {
        const std::optional<Ray_hit> hit = embree.first_hit(rays[i]);
        wrapper_t[i] = hit ? hit->t : INFINITY;
      }
    });
    rows.push_back({"poinsot Ray_scene::first_hit (Embree)", threads, rays.size(), s,
                    static_cast<std::size_t>(std::count_if(wrapper_t.begin(), wrapper_t.end(), [](double t) { return std::isfinite(t); }))});
    s = timed_split(rays.size(), threads, [&](std::size_t b, std::size_t e) {
      embree.first_hits(std::span(rays).subspan(b, e - b), std::span(hits).subspan(b, e - b));
    });
    rows.push_back({"poinsot Ray_scene::first_hits (Embree rtcIntersect8)", threads, rays.size(), s, count_hits()});
  }
  // the wrapper's hits are raw Embree's
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) mismatches += wrapper_t[i] != raw_t[i];
  const std::size_t aabb_count = std::min(args.aabb_rays, rays.size());
  {
    const std::span<const Ray> subset = std::span(rays).first(aabb_count);
    std::vector<double> aabb_t(aabb_count);
    for (int threads : {1, 2}) {
      const Timing s = timed_split(aabb_count, threads, [&](std::size_t b, std::size_t e) {
        aabb.raw_first_hit_distances(subset.subspan(b, e - b), std::span(aabb_t).subspan(b, e - b));
      });
      rows.push_back({"CGAL AABB_tree first_intersection", threads, aabb_count, s,
                      static_cast<std::size_t>(std::count_if(aabb_t.begin(), aabb_t.end(), [](double t) { return std::isfinite(t); }))});
    }
  }
  const double reference = rows.front().rays / rows.front().time.wall;  // raw rtcIntersect1, 1 thread
  std::printf("| method | threads | rays | hits | M rays/s (wall) | vs raw rtcIntersect1 (1 thread) | M rays per CPU-second |\n"
              "|---|---|---|---|---|---|---|\n");
  for (const Row& row : rows) {
    const double rate = row.rays / row.time.wall;
    std::printf("| %s | %d | %zu | %zu | %.3f | %.2f | %.3f |\n", row.method.c_str(), row.threads, row.rays, row.hits,
                rate / 1e6, rate / reference, row.rays / row.time.cpu / 1e6);
  }
  auto rate_of = [&](const std::string& method, int threads) {
    for (const Row& row : rows)
      if (row.method == method && row.threads == threads) return row.rays / row.time.wall;
    return 0.0;
  };
  const double wrapper1 = rate_of("poinsot Ray_scene::first_hit (Embree)", 1);
  const double wrapper2 = rate_of("poinsot Ray_scene::first_hit (Embree)", 2);
  const double aabb1 = rate_of("CGAL AABB_tree first_intersection", 1);
  std::printf("\n| ratio | measured | target |\n|---|---|---|\n");
  std::printf("| poinsot Embree / CGAL AABB_tree (1 thread) | %.2f | >= 4 |\n", wrapper1 / aabb1);
  std::printf("| poinsot Embree / raw rtcIntersect1 (1 thread) | %.3f | >= 0.90 |\n", wrapper1 / reference);
  std::printf("| poinsot Embree 2 threads / 1 thread | %.2f | >= 1.8 |\n", wrapper2 / wrapper1);
  std::printf("| wrapper hits differing from raw rtcIntersect1 | %zu of %zu | 0 |\n\n", mismatches, rays.size());

  // contact generation throughput on the same mesh
  if (args.candidates > 0) {
    std::printf("| contact generation (three-ray, mu 0.5, m 12, FC_Test_1) | threads | trials | evaluated | FC | s | "
                "evaluated/s (wall) | evaluated per CPU-second |\n|---|---|---|---|---|---|---|---|\n");
    std::vector<double> rates;
    for (int threads : {1, 2}) {
      Contact_generation_options options;
      options.count = threads == 1 ? args.candidates / 2 : args.candidates;
      options.seed = args.seed;
      options.threads = threads;
      const double cpu_before = process_cpu_seconds();
      const Contact_generation_result result = generate_contacts(embree, object, loaded.origin, loaded.r_max, options);
      const double cpu = process_cpu_seconds() - cpu_before;
      const double rate = result.candidates.size() / result.seconds;
      rates.push_back(rate);
      std::printf("| poinsot Contact_generator | %d | %zu | %zu | %zu | %.3f | %.0f | %.0f |\n", threads, result.trials,
                  result.candidates.size(), result.force_closure, result.seconds, rate, result.candidates.size() / cpu);
    }
    std::printf("\n2 threads / 1 thread: %.2f; target >= 20000 evaluated candidates/s on 2 cores\n", rates[1] / rates[0]);
  }
  return 0;
}

const Command_registration registration{
    "bench", "rays", "ray casting on a >= 1M-triangle mesh: Embree wrapper, packets, raw Embree, CGAL AABB_tree",
    [](CLI::App& command) {
      auto args = std::make_shared<Bench_rays_arguments>();
      command.add_option("--model", args->model, "closed model to subdivide")->capture_default_str();
      command.add_option("--triangles", args->triangles, "at least this many triangles, 1 to 1e9")->check(integer_range<long long>(1, 1000000000))->capture_default_str();
      command.add_option("--rays", args->rays, "rays per Embree measurement, 1 to 1e9")->check(integer_range<long long>(1, 1000000000))->capture_default_str();
      command.add_option("--aabb-rays", args->aabb_rays, "rays for the (slower) AABB_tree, 1 to 1e9")->check(integer_range<long long>(1, 1000000000))->capture_default_str();
      command.add_option("--candidates", args->candidates, "contact-generation trials on 2 threads (half on 1; 0: skip), up to 1e9")
          ->check(integer_range<long long>(0, 1000000000))
          ->capture_default_str();
      add_seed_option(command, args->seed, "random seed, 0 to 2^64-1");
      return [args] { return run_bench_rays(*args); };
    }};

}  // namespace
}  // namespace poinsot::apps
