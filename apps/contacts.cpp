/// `poinsot contacts MESH`: heuristic contact generation on a mesh (SPEC 4; Fischer-Hirzinger
/// three-ray, Borst four-ray, antipodal pairs), ranked by FC_Test_1 `Q1` and `r_ball`.
/// JSON Lines of the evaluated candidates (best first) on stdout, a summary on stderr, a
/// progress line when stderr is a terminal, optionally the mesh with the best grasps' contact
/// markers and friction cones (`--out best.glb|.gltf|.ply`). Exit 0, or 2 for bad input.

#include "command_registry.h"
#include "options.h"
#include "progress.h"

#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/ray_scene.h>
#include <poinsot/io/mesh_io.h>
#include <poinsot/synthesis/contact_generation.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace poinsot::apps {
namespace {

struct Contacts_arguments {
  std::string mesh;
  std::string kind = "three-ray";
  std::size_t count = 1000;
  double mu = 0.5;
  std::uint64_t seed = 1;
  int threads = 0;
  std::string out;
  int best = 5;
  double scale = 1.0;
  int edges = 12;
  std::string rank = "q1";
  std::size_t hull_count = 10;
  double min_spacing = 0.0;
  double max_span = INFINITY;
  std::vector<double> support_normal;
  double support_distance = -INFINITY;
  std::size_t top = 0;
  bool no_self_check = false;
};

nlohmann::json vector_json(const Vector3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

void put_quality(nlohmann::json& line, const char* key, const std::optional<double>& value) {
  if (value && std::isfinite(*value)) line[key] = *value;
}

int run_contacts(const Contacts_arguments& args) {
  Contact_generation_options options;
  if (args.kind == "three-ray") options.kind = Contact_kind::three_ray;
  else if (args.kind == "four-ray") options.kind = Contact_kind::four_ray;
  else if (args.kind == "antipodal") options.kind = Contact_kind::antipodal;
  else throw Error("--kind: '" + args.kind + "' is not three-ray, four-ray or antipodal");
  if (args.rank == "q1") options.ranking = Contact_ranking::q1;
  else if (args.rank == "q2") options.ranking = Contact_ranking::q2;
  else if (args.rank == "r_ball") options.ranking = Contact_ranking::r_ball;
  else throw Error("--rank: '" + args.rank + "' is not q1, q2 or r_ball");
  if (!(std::isfinite(args.mu) && args.mu >= 0.0)) throw Error("--mu must be finite and >= 0");
  if (args.edges < 3) throw Error("--edges must be at least 3");
  if (args.count == 0) throw Error("--count must be positive");
  if (!args.out.empty()) check_scene_path(args.out);
  options.count = args.count;
  options.mu = args.mu;
  options.seed = args.seed;
  options.threads = args.threads;
  options.cone.edges = args.edges;
  options.hull_count = args.hull_count;
  options.min_spacing = args.min_spacing;
  options.max_span = args.max_span;

  Mesh_load_options load_options;
  load_options.scale = args.scale;
  load_options.check_self_intersections = !args.no_self_check;
  const Loaded_mesh loaded = load_mesh(args.mesh, load_options);
  if (std::isfinite(args.support_distance)) {
    Vector3 normal = Vector3::UnitZ();
    if (!args.support_normal.empty()) {
      if (args.support_normal.size() != 3) throw Error("--support-normal needs three numbers");
      normal = {args.support_normal[0], args.support_normal[1], args.support_normal[2]};
      if (!(normal.norm() > 0.0) || !normal.allFinite()) throw Error("--support-normal must be non-zero and finite");
    }
    normal.normalize();
    // the support plane touches the mesh at its lowest point along the normal
    Support_plane plane;
    plane.normal = normal;
    plane.point = loaded.mesh.vertices.front();
    for (const Vector3& p : loaded.mesh.vertices)
      if (p.dot(normal) < plane.point.dot(normal)) plane.point = p;
    options.support = plane;
    options.min_support_distance = args.support_distance;
  }

  Ray_scene scene;
  const std::uint32_t object = scene.add_mesh(loaded.mesh);
  scene.commit();
  auto progress = std::make_shared<Progress>("contacts", static_cast<long long>(args.count));
  options.progress = [progress](std::size_t done) { progress->update(static_cast<long long>(done)); };
  const Contact_generation_result result = generate_contacts(scene, object, loaded.origin, loaded.r_max, options);
  progress->update(static_cast<long long>(args.count));
  progress->finish();

  const std::size_t shown = args.top > 0 ? std::min(args.top, result.candidates.size()) : result.candidates.size();
  std::string text;
  for (std::size_t rank = 0; rank < shown; ++rank) {
    const Contact_candidate& candidate = result.candidates[rank];
    nlohmann::json line;
    line["rank"] = rank + 1;
    line["trial"] = candidate.index;
    line["kind"] = contact_kind_name(options.kind);
    line["closure"] = closure_name(candidate.fc1.closure);
    put_quality(line, "q1", candidate.fc1.quality.q1);
    if (candidate.fc2) put_quality(line, "q2", candidate.fc2->quality.q2);
    if (candidate.hull) {
      line["hull_closure"] = closure_name(candidate.hull->closure);
      put_quality(line, "r_ball_l1", candidate.hull->quality.r_ball_l1);
      put_quality(line, "volume", candidate.hull->quality.volume);
    }
    nlohmann::json contacts = nlohmann::json::array();
    for (std::size_t i = 0; i < candidate.contacts.size(); ++i) {
      const Contact_3& contact = candidate.contacts[i];
      contacts.push_back({{"point", vector_json(contact.point)},
                          {"normal", vector_json(contact.normal)},
                          {"mu", contact.mu},
                          {"triangle", candidate.triangles[i]}});
    }
    line["contacts"] = contacts;
    text += line.dump();
    text += '\n';
  }
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);

  if (!args.out.empty()) {
    std::vector<std::vector<Contact_3>> grasps;
    for (const Contact_candidate& candidate : result.candidates) {
      if (static_cast<int>(grasps.size()) >= args.best || !candidate.fc1.force_closure()) break;
      grasps.push_back(candidate.contacts);
    }
    write_mesh_with_contacts(args.out, loaded.mesh, grasps);
  }

  const Mesh_report& report = loaded.report;
  for (const std::string& warning : report.warnings) std::cerr << "poinsot contacts: warning: " << warning << "\n";
  const double rate = result.seconds > 0 ? static_cast<double>(result.candidates.size()) / result.seconds : 0.0;
  std::fprintf(stderr,
               "poinsot contacts: %s: %zu triangles, %s, volume %.6g, r_max %.6g\n"
               "poinsot contacts: %s, mu %.3g, seed %llu: %zu trials, %zu ray misses, %zu not antipodal, %zu filtered, "
               "%zu evaluated, %zu force closure (%.1f %%), %.3f s (%.0f evaluated candidates/s)\n",
               args.mesh.c_str(), loaded.mesh.size(), report.closed ? "closed" : "open", loaded.volume, loaded.r_max,
               std::string(contact_kind_name(options.kind)).c_str(), args.mu,
               static_cast<unsigned long long>(args.seed), result.trials, result.ray_missed, result.not_antipodal,
               result.filtered, result.candidates.size(), result.force_closure,
               result.candidates.empty() ? 0.0 : 100.0 * result.force_closure / result.candidates.size(), result.seconds,
               rate);
  if (!args.out.empty())
    std::fprintf(stderr, "poinsot contacts: wrote %s (best %d force-closure grasps)\n", args.out.c_str(),
                 std::min<int>(args.best, static_cast<int>(result.force_closure)));
  return 0;
}

const Command_registration registration{
    "", "contacts", "heuristic contact generation on a mesh (three-ray, four-ray, antipodal), ranked by Q1 and r_ball",
    [](CLI::App& command) {
      auto args = std::make_shared<Contacts_arguments>();
      command.add_option("mesh", args->mesh, "mesh file (OBJ, STL, PLY, OFF, glTF/GLB, ...)")->required();
      command.add_option("--kind", args->kind, "three-ray, four-ray or antipodal")->capture_default_str();
      command.add_option("--count", args->count, "trials (candidates proposed), 1 to 1e9")->check(integer_range<long long>(1, 1000000000))->capture_default_str();
      command.add_option("--mu", args->mu, "Coulomb friction coefficient")->capture_default_str();
      add_seed_option(command, args->seed, "random seed, 0 to 2^64-1 (same seed, same candidates on any thread count)")
          ->capture_default_str();
      add_threads_option(command, args->threads);
      command.add_option("--out", args->out, "write the mesh with the best grasps' markers (.glb, .gltf or .ply)")->check(non_empty_path());
      command.add_option("--best", args->best, "force-closure grasps drawn in --out, 0 to 1000")->check(integer_range<long long>(0, 1000))->capture_default_str();
      command.add_option("--scale", args->scale, "multiply coordinates (unit change)")->capture_default_str();
      command.add_option("--edges", args->edges, "friction pyramid edges m, 3 to 1024")->check(integer_range<long long>(3, 1024))->capture_default_str();
      command.add_option("--rank", args->rank, "q1 (FC_Test_1, contacts in canonical order), q2 (FC_Test_2: mean over every contact, "
                         "order-free, n LPs) or r_ball (Ferrari-Canny, Qhull: slowest)")->capture_default_str();
      command.add_option("--hull-count", args->hull_count, "with --rank q1: r_ball measured on this many best, 0 to 1e9")->check(integer_range<long long>(0, 1000000000))
          ->capture_default_str();
      command.add_option("--min-spacing", args->min_spacing, "smallest distance between two contacts")
          ->capture_default_str();
      command.add_option("--max-span", args->max_span, "largest distance between two contacts (jaw width, finger span)");
      command.add_option("--support-distance", args->support_distance,
                         "every contact at least this far above the support plane (the plane under the mesh)");
      command.add_option("--support-normal", args->support_normal, "support plane normal X Y Z (default 0 0 1)")
          ->expected(3);
      command.add_option("--top", args->top, "print only the best N candidates (0: all), up to 1e9")->check(integer_range<long long>(0, 1000000000))->capture_default_str();
      command.add_flag("--no-self-intersection-check", args->no_self_check, "skip the self-intersection test");
      return [args] { return run_contacts(*args); };
    }};

}  // namespace
}  // namespace poinsot::apps
