/// `poinsot bench grasp`: the robot-hand planner (SPEC 8) on the thesis's table 5.2 objects
/// (sizes chosen for the Barrett and printed), two real models from assimp-testmodels (the
/// duck, Wuson) and a >= 1M-triangle subdivision of Wuson (1 078 548 triangles): per object and
/// hand, the elapsed and the process CPU time for the posture budget (CPU time is robust on a
/// shared machine), closings scored, FC share, best `Q1` and `r_ball`, rays cast and rays
/// per second, beside the thesis's figures. Then closing by Embree ray casts against closing by
/// FCL conservative advancement on the same postures, side by side in one run (CPU time of the
/// one thread).

#include "command_registry.h"
#include "cpu_time.h"
#include "options.h"

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/hand_json.h>
#include <poinsot/io/mesh_io.h>
#include <poinsot/synthesis/hand_planner.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <sstream>

namespace poinsot::apps {
namespace {

struct Bench_grasp_arguments {
  int postures = 1000;
  int compare_postures = 100;
  std::string objects = "cube,box,book,cylinder,sphere,cone,diamond,polyhedron,compound,duck,wuson,wuson-1m";
  std::string others = "cube,cylinder,sphere";  ///< objects the parallel jaw and the four-finger hand also grasp
  std::string models = "/usr/share/assimp/models";
  std::uint64_t seed = 1;
  int threads = 0;
};

struct Bench_object {
  std::string name;
  std::string size;  ///< the dimensions, for the table
  Triangle_mesh mesh;
};

Triangle_mesh centred(Triangle_mesh mesh) {
  const Box_3 box = bounding_box(mesh);
  const Vector3 centre = 0.5 * (box.min + box.max);
  for (Vector3& v : mesh.vertices) v -= centre;
  return mesh;
}

Triangle_mesh scaled_to(Triangle_mesh mesh, double diagonal) {
  const double factor = diagonal / bounding_box(mesh).diagonal();
  for (Vector3& v : mesh.vertices) v *= factor;
  return centred(std::move(mesh));
}

/// two cones base to base: the thesis's "diamond"
Triangle_mesh diamond(double radius, double height) {
  Triangle_mesh top = cone_mesh(radius, height, 8);
  Triangle_mesh bottom = top;
  for (Vector3& v : bottom.vertices) v = Vector3(v.x(), -v.y(), -v.z());  // a half turn about x: still outward
  // weld the shared rim: drop the two base discs, keep the lateral faces
  Triangle_mesh mesh;
  auto lateral = [](const Triangle_mesh& cone) {
    Triangle_mesh sides;
    sides.vertices = cone.vertices;
    for (const Mesh_triangle& t : cone.triangles) {
      const bool base = std::all_of(t.begin(), t.end(), [&](std::uint32_t i) { return cone.vertices[i].z() == 0.0; });
      if (!base) sides.triangles.push_back(t);
    }
    return sides;
  };
  append_mesh(mesh, lateral(top));
  append_mesh(mesh, lateral(bottom));
  return mesh;
}

/// the model scaled to `diagonal` mm; with `at_least` triangles, uniformly subdivided (each
/// triangle into `n^2`) to at least that many
Bench_object load_model(const std::string& name, const std::string& path, double diagonal, std::size_t at_least = 0) {
  Mesh_load_options options;
  options.check_self_intersections = false;
  Triangle_mesh mesh = load_mesh(path, options).mesh;
  if (at_least > mesh.size()) {
    int n = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(at_least) / static_cast<double>(mesh.size()))));
    while (mesh.size() * static_cast<std::size_t>(n) * static_cast<std::size_t>(n) < at_least) ++n;
    mesh = subdivide_uniform(mesh, n);
  }
  mesh = scaled_to(std::move(mesh), diagonal);
  const Box_3 box = bounding_box(mesh);
  char size[96];
  std::snprintf(size, sizeof size, "%.0f x %.0f x %.0f", box.max.x() - box.min.x(), box.max.y() - box.min.y(),
                box.max.z() - box.min.z());
  return {name, size, std::move(mesh)};
}

Bench_object make_object(const std::string& name, const std::string& models) {
  if (name == "cube") return {name, "80 x 80 x 80", box_mesh({40, 40, 40})};
  if (name == "box") return {name, "120 x 60 x 40", box_mesh({60, 30, 20})};
  if (name == "book") return {name, "150 x 110 x 30", box_mesh({75, 55, 15})};
  if (name == "cylinder") return {name, "r 35, length 140", cylinder_mesh(35, 70, 48)};
  if (name == "sphere") return {name, "r 45", icosphere(3, 45)};
  if (name == "cone") return {name, "r 45, height 100", centred(cone_mesh(45, 100, 48))};
  if (name == "diamond") return {name, "r 45, 2 x 50 high, 8 sides", diamond(45, 50)};
  if (name == "polyhedron") return {name, "icosahedron r 50", icosphere(0, 50)};
  if (name == "compound") {
    // a mallet: a box head on a cylinder handle, two closed solids touching at a face
    Triangle_mesh mesh = box_mesh({25, 25, 50});
    Triangle_mesh handle = transformed(cylinder_mesh(12, 50, 32), Transform3(Eigen::Translation3d(75, 0, 0)));
    append_mesh(mesh, handle);
    return {name, "head 50 x 50 x 100, handle r 12 x 100", centred(std::move(mesh))};
  }
  if (name == "duck") return load_model(name, models + "/Collada/duck.dae", 160.0);
  if (name == "wuson") return load_model(name, models + "/STL/Wuson.stl", 160.0);
  if (name == "wuson-1m") return load_model(name, models + "/STL/Wuson.stl", 160.0, 1000000);
  throw Error("--objects: unknown object '" + name + "'");
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream stream(list);
  for (std::string item; std::getline(stream, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

Posture_frame frame_of(const Triangle_mesh& mesh) {
  const Mesh_properties properties = mesh_properties(mesh);
  Posture_frame frame;
  frame.centre = properties.volume_centroid;
  frame.r_max = max_distance_from(mesh, frame.centre);
  return frame;
}

void plan_row(const std::string& hand_name, const Bench_object& object, const Bench_grasp_arguments& args) {
  const Hand hand = builtin_hand(hand_name);
  const Grasp_scene scene(object.mesh, {}, std::nullopt);
  Hand_planner_options options;
  options.postures = hand_name == "four-finger" ? std::max(1, args.postures / 2) : args.postures;
  options.seed = args.seed;
  options.threads = args.threads;
  options.top = 1;
  options.frame = frame_of(object.mesh);
  const double cpu_start = process_cpu_seconds();
  const Hand_planner_result result = plan_hand_grasps(hand, scene, options);
  const double cpu = process_cpu_seconds() - cpu_start;
  const Hand_planner_summary& s = result.summary;
  std::string q1 = "-", r_ball = "-";
  if (!result.grasps.empty()) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", result.grasps[0].fc1.quality.q1.value_or(NAN));
    q1 = text;
    // best r_ball over the run is reported by a second, r_ball-objective figure only when asked;
    // here: the r_ball of the best-Q1 grasp
    std::snprintf(text, sizeof text, "%.3f", result.grasps[0].hull.quality.r_ball_l1.value_or(NAN));
    r_ball = text;
  }
  std::printf("| %s | %s | %s | %zu | %lld | %.2f | %.2f | %lld | %lld | %.0f %% | %s | %s | %.3g | %.3g |\n", object.name.c_str(),
              object.size.c_str(), hand_name.c_str(), object.mesh.size(), s.postures, s.seconds, cpu, s.invalid, s.scored,
              s.postures > 0 ? 100.0 * s.fc_postures / s.postures : 0.0, q1.c_str(), r_ball.c_str(),
              static_cast<double>(s.rays_cast), s.seconds > 0 ? s.rays_cast / s.seconds : 0.0);
  std::fflush(stdout);
}

/// closes the same postures by rays and by conservative advancement, one thread each
void compare_closing(const Bench_object& object, const Bench_grasp_arguments& args) {
  const Hand hand = builtin_hand("barrett");
  const Grasp_scene scene(object.mesh, {}, std::nullopt);
  const Posture_frame frame = frame_of(object.mesh);
  Random random(args.seed);
  std::vector<Hand_posture> postures;
  for (int k = 0; k < args.compare_postures; ++k) {
    const Posture_variables v = random_posture(hand, frame, random);
    postures.push_back({posture_palm(hand, frame, v), posture_dofs(hand, v)});
  }
  double seconds[2] = {0, 0};
  long long closings[2] = {0, 0}, contacts[2] = {0, 0};
  std::uint64_t queries[2] = {0, 0}, rays[2] = {0, 0};
  for (int method = 0; method < 2; ++method) {
    Closing_options options;
    options.method = method == 0 ? Closing_method::rays : Closing_method::conservative_advancement;
    // one executor per method, prepared before the clock starts, as the planner does
    const Posture_executor executor(hand, scene, options);
    const double start = thread_cpu_seconds();
    for (const Hand_posture& posture : postures) {
      const Posture_execution execution = executor.execute(posture);
      closings[method] += static_cast<long long>(execution.closings.size());
      for (const Closed_hand& closed : execution.closings) contacts[method] += static_cast<long long>(closed.contacts.size());
      queries[method] += execution.distance_queries;
      rays[method] += execution.rays_cast;
    }
    seconds[method] = thread_cpu_seconds() - start;
  }
  std::printf("| %s | %zu | %d | %.3f | %lld | %lld | %.3g | %.3f | %lld | %lld | %.3g | **%.1fx** |\n", object.name.c_str(),
              object.mesh.size(), args.compare_postures, seconds[0], closings[0], contacts[0], static_cast<double>(rays[0]),
              seconds[1], closings[1], contacts[1], static_cast<double>(queries[1]),
              seconds[0] > 0 ? seconds[1] / seconds[0] : 0.0);
  std::fflush(stdout);
}

int run_bench_grasp(const Bench_grasp_arguments& args) {
  if (args.postures < 1 || args.compare_postures < 0) throw Error("--postures must be positive");
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  std::printf("# poinsot bench grasp\n\nload average at start %.2f; %d postures per object (four-finger: half), seed %llu\n\n",
              load[0], args.postures, static_cast<unsigned long long>(args.seed));
  std::printf("| object | size (mm) | hand | triangles | postures | time (s) | CPU (s) | invalid | closings scored | FC share "
              "| best Q1 | its r_ball | rays | rays/s |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<Bench_object> objects;
  for (const std::string& name : split(args.objects)) objects.push_back(make_object(name, args.models));
  for (const Bench_object& object : objects) plan_row("barrett", object, args);
  for (const std::string& hand : {std::string("parallel-jaw"), std::string("four-finger")})
    for (const std::string& name : split(args.others))
      for (const Bench_object& object : objects)
        if (object.name == name) plan_row(hand, object, args);
  std::printf("\nThesis (table 5.2, Barrett, Pentium-M 1.7 GHz, GraspIt + GLPK): 45-139 s per object for 1000 postures, "
              "FC share >= 47 %%, best Q1 0.71-0.78, r_ball 0.115-0.676; real models 61-486 s.\n\n");
  if (args.compare_postures > 0) {
    std::printf("Closing the same %d random Barrett postures, one thread (CPU time of the thread): Embree ray casts "
                "against FCL conservative advancement\n\n| object | triangles | postures | rays: CPU (s) | closings | contacts | rays cast | "
                "advancement: CPU (s) | closings | contacts | distance queries | advancement / rays |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|\n",
                args.compare_postures);
    for (const Bench_object& object : objects) compare_closing(object, args);
  }
  return 0;
}

const Command_registration registration{
    "bench", "grasp", "robot-hand planner on the thesis's objects and real models; closing by rays vs FCL advancement",
    [](CLI::App& command) {
      auto args = std::make_shared<Bench_grasp_arguments>();
      add_integer_option(command, "--postures", args->postures, 1, 10000000, "postures per object (table A.1: 1000)");
      add_integer_option(command, "--compare-postures", args->compare_postures, 0, 100000,
                         "postures closed by both methods (0: skip)");
      command.add_option("--objects", args->objects, "comma-separated objects")->capture_default_str();
      command.add_option("--others", args->others, "objects also grasped by the parallel jaw and four-finger hand")
          ->capture_default_str();
      command.add_option("--models", args->models, "assimp-testmodels directory")->capture_default_str();
      add_seed_option(command, args->seed, "random seed, 0 to 2^64-1");
      add_threads_option(command, args->threads);
      return [args] { return run_bench_grasp(*args); };
    }};

}  // namespace
}  // namespace poinsot::apps
