/// `poinsot contacts MESH`: heuristic contact generation on a mesh (SPEC 4; Fischer-Hirzinger
/// three-ray, Borst four-ray, antipodal pairs), ranked by FC_Test_1 `Q1` and `r_ball`.
/// JSON Lines of the evaluated candidates (best first) on stdout, a summary on stderr, a
/// progress line when stderr is a terminal, optionally the mesh with the best grasps' contact
/// markers and friction cones (`--out best.glb|.gltf|.ply`). Exit 0, or 2 for bad input.

#include "command_registry.h"
#include "html_option.h"
#include "json_output.h"
#include "options.h"
#include "progress.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/ray_scene.h>
#include <poinsot/io/mesh_io.h>
#include <poinsot/synthesis/contact_generation.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <thread>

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
  std::string html;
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

void put_quality(nlohmann::json& line, const char* key, const std::optional<double>& value) {
  if (value && std::isfinite(*value)) line[key] = *value;
}


/// The `Q1` order of a candidate (which candidates get `r_ball` with `q1` and `q2`
/// ranking): force closure first, then by `Q1`, then by trial index.
struct Q1_key {
  bool force_closure;
  double q1;
  std::size_t index;
  bool operator<(const Q1_key& other) const {
    if (force_closure != other.force_closure) return force_closure;
    if (force_closure && q1 != other.q1) return q1 < other.q1;
    return index < other.index;
  }
};

Q1_key q1_key(const Contact_candidate& c) {
  return {c.fc1.force_closure(), c.fc1.quality.q1.value_or(INFINITY), c.index};
}

/// The best `capacity` items seen so far under `before` (a max-heap on the order, whose top
/// is the worst kept).
template <class Item, class Before>
class Best_kept {
 public:
  Best_kept(std::size_t capacity, Before before) : m_capacity(capacity), m_before(before) {}
  void offer(Item item) {
    if (m_capacity == 0) return;
    if (m_items.size() == m_capacity) {
      if (!m_before(item, m_items.front())) return;
      std::pop_heap(m_items.begin(), m_items.end(), m_before);
      m_items.back() = std::move(item);
    } else {
      m_items.push_back(std::move(item));
    }
    std::push_heap(m_items.begin(), m_items.end(), m_before);
  }
  std::vector<Item> take() { return std::move(m_items); }

 private:
  std::size_t m_capacity;
  Before m_before;
  std::vector<Item> m_items;
};

/// runs trials `0 .. count-1` as `Contact_generator::generate` does but keeps only the
/// best `keep` candidates (memory bounded by `keep`, not by `count`): the same candidates,
/// verdicts and order as the first `keep` of `generate`'s, and the same counts. `r_ball` is
/// measured as `generate` measures it: on every FC candidate with `r_ball` ranking, else on
/// the kept candidates among the `hull_count` best by `Q1`. Each worker keeps its own best
/// and its own checker (GLPK's environment is thread-local); the orders are total, so the
/// outcome does not depend on the threads.
struct Kept_result {
  Contact_generation_result result;  ///< `candidates`: the best `keep`
  std::size_t evaluated = 0;         ///< evaluated candidates, kept or not
};

Kept_result generate_best(const Contact_generator& generator, const Contact_generation_options& options,
                          std::size_t keep) {
  const auto started = std::chrono::steady_clock::now();
  Spatial_options spatial;
  spatial.cone = options.cone;
  spatial.compute_linf = false;
  spatial.certificate = false;
  const Contact_ranking ranking = options.ranking;
  auto by_rank = [ranking](const Contact_candidate& a, const Contact_candidate& b) { return ranks_before(a, b, ranking); };
  using Kept = Best_kept<Contact_candidate, decltype(by_rank)>;
  using Kept_keys = Best_kept<Q1_key, std::less<Q1_key>>;
  const bool hull_all_fc = ranking == Contact_ranking::r_ball;
  struct Worker {
    Kept best;
    Kept_keys hull_keys;
    std::size_t evaluated = 0, ray_missed = 0, not_antipodal = 0, filtered = 0, force_closure = 0;
    std::exception_ptr error;
  };
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const int workers = options.threads > 0 ? options.threads : static_cast<int>(hardware);
  std::vector<Worker> results;
  for (int w = 0; w < workers; ++w)
    results.push_back({Kept(keep, by_rank), Kept_keys(hull_all_fc ? 0 : options.hull_count, std::less<Q1_key>()), 0, 0, 0, 0, 0, nullptr});
  constexpr std::size_t block = 32;
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  auto work = [&](int w) {
    Worker& worker = results[w];
    try {
      Spatial_checker checker(spatial);
      for (std::size_t begin; !failed && (begin = next.fetch_add(block)) < options.count;) {
        const std::size_t end = std::min(options.count, begin + block);
        for (std::size_t i = begin; i < end; ++i) {
          Contact_proposal proposal = generator.propose(i);
          switch (proposal.status) {
            case Candidate_status::accepted: break;
            case Candidate_status::ray_missed: ++worker.ray_missed; continue;
            case Candidate_status::not_antipodal: ++worker.not_antipodal; continue;
            default: ++worker.filtered; continue;
          }
          Contact_candidate candidate;
          candidate.index = i;
          candidate.fc1 = checker.fc1(generator.grasp(proposal.contacts));
          if (ranking == Contact_ranking::q2) candidate.fc2 = checker.fc2(generator.grasp(proposal.contacts));
          if (hull_all_fc && candidate.fc1.force_closure()) candidate.hull = checker.hull(generator.grasp(proposal.contacts));
          candidate.contacts = std::move(proposal.contacts);
          candidate.triangles = std::move(proposal.triangles);
          ++worker.evaluated;
          worker.force_closure += candidate.fc1.force_closure();
          worker.hull_keys.offer(q1_key(candidate));
          worker.best.offer(std::move(candidate));
        }
        const std::size_t finished = done += end - begin;
        if (w == 0 && options.progress) options.progress(finished);
      }
    } catch (...) {
      worker.error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) threads.emplace_back(work, w);
  work(0);
  for (std::thread& thread : threads) thread.join();
  Kept_result kept;
  Contact_generation_result& result = kept.result;
  result.trials = options.count;
  std::vector<Q1_key> hull_keys;
  for (Worker& worker : results) {
    if (worker.error) std::rethrow_exception(worker.error);
    kept.evaluated += worker.evaluated;
    result.ray_missed += worker.ray_missed;
    result.not_antipodal += worker.not_antipodal;
    result.filtered += worker.filtered;
    result.force_closure += worker.force_closure;
    for (Contact_candidate& candidate : worker.best.take()) result.candidates.push_back(std::move(candidate));
    for (const Q1_key& key : worker.hull_keys.take()) hull_keys.push_back(key);
  }
  std::sort(result.candidates.begin(), result.candidates.end(), by_rank);
  if (result.candidates.size() > keep) result.candidates.resize(keep);
  if (!hull_all_fc) {
    // r_ball on the kept candidates among the hull_count best by Q1 (of all evaluated)
    std::sort(hull_keys.begin(), hull_keys.end());
    if (hull_keys.size() > options.hull_count) hull_keys.resize(options.hull_count);
    Spatial_checker checker(spatial);
    for (Contact_candidate& candidate : result.candidates)
      if (std::binary_search(hull_keys.begin(), hull_keys.end(), q1_key(candidate)))
        candidate.hull = checker.hull(generator.grasp(candidate.contacts));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return kept;
}

/// returns the file's own number of the face under triangle `triangle` of the loaded mesh
/// (null when the loader could not tell).
nlohmann::json file_face(const Loaded_mesh& loaded, std::uint32_t triangle) {
  if (triangle >= loaded.source_triangle.size() || loaded.source_triangle[triangle] == UINT32_MAX) return nullptr;
  return loaded.source_triangle[triangle];
}

/// the --html page: the mesh and the best --best candidates (force closure or not), each with
/// its contacts and friction cones
Viewer_page contacts_page(const Contacts_arguments& args, const Loaded_mesh& loaded,
                          const Contact_generation_result& result, std::size_t evaluated, Contact_kind kind) {
  Viewer_page page;
  page.title = "poinsot contacts: " + std::string(contact_kind_name(kind)) + " on " + args.mesh;
  page.notes.push_back("The best " + std::to_string(std::min<std::size_t>(args.best, result.candidates.size())) +
                       " of " + std::to_string(evaluated) + " evaluated candidates (--best), mu " +
                       number_text(args.mu) + ", seed " + std::to_string(args.seed) + ".");
  page.scene.push_back({"object", {0.7, 0.7, 0.72}, loaded.mesh, 1.0});
  page.columns = {"Q1", "Q2", "r_ball L1", "hull volume"};
  for (std::size_t k = 0; k < result.candidates.size() && static_cast<int>(k) < args.best; ++k) {
    const Contact_candidate& candidate = result.candidates[k];
    Viewer_result row;
    row.label = "candidate " + std::to_string(k + 1) + " (trial " + std::to_string(candidate.index) + ")";
    row.verdict = verdict_text(candidate.fc1.closure);
    row.good = candidate.fc1.force_closure();
    row.values = {candidate.fc1.quality.q1, candidate.fc2 ? candidate.fc2->quality.q2 : std::nullopt,
                  candidate.hull ? candidate.hull->quality.r_ball_l1 : std::nullopt,
                  candidate.hull ? candidate.hull->quality.volume : std::nullopt};
    row.parts = contact_viewer_parts(candidate.contacts, loaded.mesh, Marker_options{}, palette_colour(k), row.label);
    page.results.push_back(std::move(row));
  }
  return page;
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
  if (!args.html.empty()) check_html_path(args.html);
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
    }
    options.support = lowest_support_plane(loaded.mesh, normal);
    options.min_support_distance = args.support_distance;
  }

  Ray_scene scene;
  const std::uint32_t object = scene.add_mesh(loaded.mesh);
  scene.commit();
  auto progress = std::make_shared<Progress>("contacts", static_cast<long long>(args.count));
  options.progress = [progress](std::size_t done) { progress->update(static_cast<long long>(done)); };
  // with --top, only the candidates printed or drawn are kept (memory does not grow with --count)
  const std::size_t keep = args.top > 0 ? std::max<std::size_t>(args.top, args.out.empty() && args.html.empty() ? 0 : args.best) : 0;
  const Contact_generator generator(scene, object, loaded.origin, loaded.r_max, options);
  Kept_result kept;
  if (keep > 0) {
    kept = generate_best(generator, options, keep);
  } else {
    kept.result = generator.generate();
    kept.evaluated = kept.result.candidates.size();
  }
  const Contact_generation_result& result = kept.result;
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
                          {"triangle", file_face(loaded, candidate.triangles[i])}});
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
  if (!args.html.empty()) write_viewer_html(args.html, contacts_page(args, loaded, result, kept.evaluated, options.kind));

  const Mesh_report& report = loaded.report;
  for (const std::string& warning : report.warnings) std::cerr << "poinsot contacts: warning: " << warning << "\n";
  const double rate = result.seconds > 0 ? static_cast<double>(kept.evaluated) / result.seconds : 0.0;
  std::fprintf(stderr,
               "poinsot contacts: %s: %zu triangles, %s, volume %.6g, r_max %.6g\n"
               "poinsot contacts: %s, mu %.3g, seed %llu: %zu trials, %zu ray misses, %zu not antipodal, %zu filtered, "
               "%zu evaluated, %zu force closure (%.1f %%), %.3f s (%.0f evaluated candidates/s)\n",
               args.mesh.c_str(), loaded.mesh.size(), report.closed ? "closed" : "open", loaded.volume, loaded.r_max,
               std::string(contact_kind_name(options.kind)).c_str(), args.mu,
               static_cast<unsigned long long>(args.seed), result.trials, result.ray_missed, result.not_antipodal,
               result.filtered, kept.evaluated, result.force_closure,
               kept.evaluated == 0 ? 0.0 : 100.0 * result.force_closure / kept.evaluated, result.seconds,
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
      command.footer(
          std::string(open_mesh_winding_note) +
          " Output \"triangle\" numbers are the file's own faces (a polygon's triangles share its number).");
      command.add_option("--kind", args->kind, "three-ray, four-ray or antipodal")->capture_default_str();
      command.add_option("--count", args->count, "trials (candidates proposed), 1 to 1e9")->check(integer_range<long long>(1, 1000000000))->capture_default_str();
      command.add_option("--mu", args->mu, "Coulomb friction coefficient")->capture_default_str();
      add_seed_option(command, args->seed, "random seed, 0 to 2^64-1 (same seed, same candidates on any thread count)")
          ->capture_default_str();
      add_threads_option(command, args->threads);
      command.add_option("--out", args->out, "write the mesh with the best grasps' markers (.glb, .gltf or .ply)")->check(non_empty_path());
      add_html_option(command, args->html, "the best --best candidates, force closure or not, with contacts and friction cones");
      command.add_option("--best", args->best, "force-closure grasps drawn in --out, candidates shown by --html, 0 to 1000")->check(integer_range<long long>(0, 1000))->capture_default_str();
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
      command.add_option("--top", args->top, "print only the best N candidates, keeping only them (and --best) in memory (0: all), up to 1e9")->check(integer_range<long long>(0, 1000000000))->capture_default_str();
      command.add_flag("--no-self-intersection-check", args->no_self_check, "skip the self-intersection test");
      return [args] { return run_contacts(*args); };
    }};

}  // namespace
}  // namespace poinsot::apps
