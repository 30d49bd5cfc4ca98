/// `poinsot bench closing`: executing postures (approach, closing, back-offs; SPEC 8) with the
/// motion found by Embree rays against conservative advancement with FCL distance queries, on
/// the same postures in the same run: CPU time per posture and per closing, closings, rays,
/// distance and closest-point queries, and the ratio. Objects: a 40 mm cube, icospheres of
/// radius 25 mm refined 3 and 5 times (1 280 and 20 480 triangles), and a real model (assimp's
/// Wuson, scaled to a 120 mm diagonal) when installed. Hands: the stand-ins of geometry/coded_hands.h.

#include "command_registry.h"
#include "cpu_time.h"

#include <poinsot/geometry/coded_hands.h>
#include <poinsot/geometry/error.h>
#include <poinsot/io/mesh_io.h>
#include <poinsot/synthesis/hand_closing.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace poinsot::apps {
namespace {

struct Bench_closing_arguments {
  int directions = 32;
  int rolls = 4;
  int rounds = 2;
  int back_offs = 40;
  std::string model = "/usr/share/assimp/models/OFF/Wuson.off";
};

struct Object {
  std::string name;
  Triangle_mesh mesh;
};

Triangle_mesh cube(double side) {
  const double h = 0.5 * side;
  Triangle_mesh mesh;
  mesh.vertices = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h}, {-h, -h, h}, {h, -h, h}, {h, h, h}, {-h, h, h}};
  mesh.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                    {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  return mesh;
}

/// the mesh centred on its bounding box and scaled to `diagonal` mm
Triangle_mesh normalised(Triangle_mesh mesh, double diagonal) {
  const Box_3 box = bounding_box(mesh);
  const Vector3 centre = 0.5 * (box.min + box.max);
  const double scale = diagonal / box.diagonal();
  for (Vector3& v : mesh.vertices) v = scale * (v - centre);
  return mesh;
}

/// palm poses on a sphere about the origin looking at it: Fibonacci directions, each with `rolls` rolls
std::vector<Transform3> palms_around(double radius, int directions, int rolls) {
  std::vector<Transform3> palms;
  for (int i = 0; i < directions; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / directions;
    const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = i * 2.399963229728653;
    const Vector3 out(ring * std::cos(phi), ring * std::sin(phi), z);
    for (int r = 0; r < rolls; ++r) {
      const Vector3 look = -out;
      Vector3 x = std::abs(look.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
      x = Eigen::AngleAxisd(M_PI * r / rolls, look) * (x - x.dot(look) * look).normalized();
      palms.push_back(coded_hands::palm_looking(radius * out, look, x));
    }
  }
  return palms;
}

struct Totals {
  double cpu = 0.0;  // seconds
  std::size_t postures = 0, closed = 0, closings = 0;
  std::uint64_t rays = 0, distance_queries = 0, closest_points = 0;
};

Totals run_method(const Posture_executor& executor, const std::vector<Hand_posture>& postures) {
  Totals totals;
  const double start = thread_cpu_seconds();
  for (const Hand_posture& posture : postures) {
    const Posture_execution result = executor.execute(posture);
    ++totals.postures;
    totals.closed += result.outcome == Posture_outcome::closed;
    totals.closings += result.closings.size();
    totals.rays += result.rays_cast;
    totals.distance_queries += result.distance_queries;
    totals.closest_points += result.closest_point_queries;
  }
  totals.cpu = thread_cpu_seconds() - start;
  return totals;
}

int run_bench_closing(const Bench_closing_arguments& args) {
  if (args.directions < 1 || args.rolls < 1 || args.rounds < 1 || args.back_offs < 0)
    throw Error("--directions, --rolls and --rounds must be positive, --back-offs >= 0");
  std::vector<Object> objects{{"cube 40 mm (12 triangles)", cube(40.0)},
                              {"icosphere r 25 mm, 3 refinements (1 280 triangles)", icosphere(3, 25.0)},
                              {"icosphere r 25 mm, 5 refinements (20 480 triangles)", icosphere(5, 25.0)}};
  if (!args.model.empty() && std::filesystem::exists(args.model)) {
    Mesh_load_options load_options;
    load_options.check_self_intersections = false;
    const Loaded_mesh loaded = load_mesh(args.model, load_options);
    objects.push_back({std::filesystem::path(args.model).stem().string() + ", 120 mm diagonal (" +
                           std::to_string(loaded.mesh.size()) + " triangles)",
                       normalised(loaded.mesh, 120.0)});
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // one table row at a time
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  std::printf("# poinsot bench closing\n\nload average at start %.2f (other processes share the cores); CPU time of one "
              "thread, the faster of %d rounds per method, the methods interleaved\n%d directions x %d rolls per object, "
              "palm 220 mm + the object's radius from its centre, at most %d back-offs\n\n",
              load[0], args.rounds, args.directions, args.rolls, args.back_offs);
  std::printf("| hand | object | method | closed / postures | closings | ms per posture | ms per closing | rays per closing "
              "| FCL queries per closing | closest points per closing | advancement / rays per posture | per closing |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const Hand hands[] = {coded_hands::two_finger_gripper(), coded_hands::parallel_jaw()};
  for (const Hand& hand : hands) {
    for (const Object& object : objects) {
      const Grasp_scene scene(object.mesh, {}, std::nullopt);
      const double radius = 220.0 + bounding_box(object.mesh).diagonal() / 2.0;
      std::vector<Hand_posture> postures;
      for (const Transform3& palm : palms_around(radius, args.directions, args.rolls))
        postures.push_back({palm, std::vector<double>(hand.dofs.size(), 0.0)});
      Closing_options rays_options;
      rays_options.max_back_offs = args.back_offs;
      Closing_options advancement_options = rays_options;
      advancement_options.method = Closing_method::conservative_advancement;
      const Posture_executor rays(hand, scene, rays_options);
      const Posture_executor advancement(hand, scene, advancement_options);
      Totals best[2];
      for (int round = 0; round < args.rounds; ++round)
        for (int m = 0; m < 2; ++m) {
          const Totals t = run_method(m == 0 ? rays : advancement, postures);
          if (round == 0 || t.cpu < best[m].cpu) best[m] = t;
        }
      for (int m = 0; m < 2; ++m) {
        const Totals& t = best[m];
        const double closings = std::max<double>(1.0, t.closings);
        std::printf("| %s | %s | %s | %zu / %zu | %zu | %.3f | %.3f | %.0f | %.1f | %.0f |", hand.name.c_str(),
                    object.name.c_str(), m == 0 ? "rays (Embree)" : "advancement (FCL)", t.closed, t.postures, t.closings,
                    1e3 * t.cpu / t.postures, 1e3 * t.cpu / closings, t.rays / closings, t.distance_queries / closings,
                    t.closest_points / closings);
        if (m == 1) {
          const double per_posture = best[1].cpu / best[0].cpu;
          const double per_closing =
              (best[1].cpu / std::max<double>(1.0, best[1].closings)) / (best[0].cpu / std::max<double>(1.0, best[0].closings));
          std::printf(" %.2f | %.2f |\n", per_posture, per_closing);
        } else {
          std::printf(" | |\n");
        }
      }
    }
  }
  std::printf("\nThe methods differ where a link grazes the object within the contact tolerance without touching it:\n"
              "advancement stops there, rays go on; so they may count different closings on the same posture.\n");
  return 0;
}

const Command_registration registration{
    "bench", "closing",
    "executing postures: closing by Embree rays against conservative advancement with FCL, same postures, same run",
    [](CLI::App& command) {
      auto args = std::make_shared<Bench_closing_arguments>();
      command.add_option("--directions", args->directions, "approach directions per object")->capture_default_str();
      command.add_option("--rolls", args->rolls, "rolls per direction")->capture_default_str();
      command.add_option("--rounds", args->rounds, "rounds per method (the faster counts)")->capture_default_str();
      command.add_option("--back-offs", args->back_offs, "at most this many back-offs per posture")->capture_default_str();
      command.add_option("--model", args->model, "a real model to add (skipped when missing; '' to skip)")
          ->capture_default_str();
      return [args] { return run_bench_closing(*args); };
    }};

}  // namespace
}  // namespace poinsot::apps
