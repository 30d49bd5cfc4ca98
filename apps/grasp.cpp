/// `poinsot grasp MESH --hand NAME|FILE`: the thesis's robot-hand grasp planner (SPEC 8,
/// issue 10): posture annealing, Embree approach and finger closing, back-off, exact FC_Test_1
/// `Q1` and Ferrari-Canny `r_ball`. One JSON document on stdout (the field names are listed in
/// the README; every grasp carries a `problem` that `poinsot check3d` accepts unchanged), a
/// progress line on a terminal, optionally the glTF/PLY scene with the hand posed in each of
/// the best grasps. Exit 0; 3 when no force-closure grasp was found (a result, with counts);
/// 2 for bad input.

#include "command_registry.h"
#include "html_option.h"
#include "json_output.h"
#include "options.h"
#include "progress.h"

#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/hand_json.h>
#include <poinsot/io/mesh_io.h>
#include <poinsot/synthesis/hand_planner.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <type_traits>
#include <variant>

namespace poinsot::apps {
namespace {

struct Grasp_arguments {
  std::string mesh;
  std::string hand;
  std::vector<std::string> obstacles;
  std::string table;
  int postures = 0;
  int top = 5;
  std::uint64_t seed = 1;
  int threads = 0;
  std::optional<double> mu;
  std::string objective = "q1";
  std::string units = "mm";
  std::string out;
  std::string html;
  std::string closing = "rays";
  bool no_self_check = false;
};

double unit_scale(const std::string& units) {
  if (units == "mm") return 1.0;
  if (units == "cm") return 10.0;
  if (units == "m") return 1000.0;
  throw Error("--units: '" + units + "' is not mm, cm or m");
}

/// the problem field: exactly what `poinsot check3d` reads (io/grasp_json.h)
nlohmann::json problem_json(const Planned_grasp& grasp) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact_3& c : grasp.grasp.contacts) {
    nlohmann::json contact = {{"point", vector_json(c.point)}, {"normal", vector_json(c.normal)}, {"mu", c.mu},
                              {"model", std::string(contact_model_name(c.model))}};
    if (c.model == Contact_model::soft) contact["torsion"] = c.torsion;
    contacts.push_back(contact);
  }
  return {{"dimension", 3}, {"cone_edges", grasp.cone_edges}, {"origin", vector_json(grasp.grasp.origin)},
          {"r_max", grasp.grasp.r_max}, {"contacts", contacts}};
}

nlohmann::json transform_json(const Transform3& transform) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    rows.push_back({transform(r, 0), transform(r, 1), transform(r, 2), transform(r, 3)});
  return rows;
}

nlohmann::json shape_json(const Shape_geometry& shape) {
  return std::visit(
      [](const auto& s) -> nlohmann::json {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box_shape>) return {{"type", "box"}, {"half_extents", vector_json(s.half_extents)}};
        else if constexpr (std::is_same_v<S, Capsule_shape>)
          return {{"type", "capsule"}, {"radius", s.radius}, {"half_length", s.half_length}};
        else if constexpr (std::is_same_v<S, Cylinder_shape>)
          return {{"type", "cylinder"}, {"radius", s.radius}, {"half_length", s.half_length}};
        else if constexpr (std::is_same_v<S, Sphere_shape>) return {{"type", "sphere"}, {"radius", s.radius}};
        else return {{"type", "mesh"}, {"file", s.file}};
      },
      shape);
}

/// every link's every shape, posed: `transform` maps the shape frame (the shape centred at its
/// origin) to the object frame
nlohmann::json links_json(const Hand& hand, const Closed_hand& closed) {
  const std::vector<Transform3> frames = link_transforms(hand, closed.palm, closed.joints);
  nlohmann::json links = nlohmann::json::array();
  for (std::size_t i = 0; i < hand.links.size(); ++i)
    for (const Hand_shape& shape : hand.links[i].shapes)
      links.push_back({{"name", hand.links[i].name}, {"shape", shape_json(shape.geometry)},
                       {"transform", transform_json(frames[i] * shape.pose)}});
  return links;
}

nlohmann::json grasp_json(const Hand& hand, const Planned_grasp& grasp, std::size_t rank) {
  nlohmann::json dofs = nlohmann::json::object(), joints = nlohmann::json::object();
  for (std::size_t d = 0; d < hand.dofs.size(); ++d) dofs[hand.dofs[d].name] = grasp.hand.dofs[d];
  for (std::size_t j = 0; j < hand.joints.size(); ++j) joints[hand.joints[j].name] = grasp.hand.joints[j];
  const Eigen::Quaterniond rotation(grasp.hand.palm.linear());
  // the link touching each contact of the problem, in the problem's (canonical) order
  nlohmann::json contact_links = nlohmann::json::array();
  for (const Contact_3& contact : grasp.grasp.contacts)
    for (const Hand_contact& touch : grasp.hand.contacts)
      if (touch.point == contact.point && touch.normal == contact.normal) {
        contact_links.push_back(hand.links[touch.link].name);
        break;
      }
  nlohmann::json quality = nlohmann::json::object();
  if (grasp.fc1.quality.q1) quality["q1"] = *grasp.fc1.quality.q1;
  if (grasp.hull.quality.r_ball_l1) quality["r_ball_l1"] = *grasp.hull.quality.r_ball_l1;
  const Posture_variables& p = grasp.posture;
  return {{"rank", rank + 1},
          {"problem", problem_json(grasp)},
          {"closure", std::string(closure_name(grasp.fc1.closure))},
          {"exact", grasp.fc1.exact},
          {"quality", quality},
          {"palm", {{"position", vector_json(Vector3(grasp.hand.palm.translation()))},
                    {"quaternion", {rotation.w(), rotation.x(), rotation.y(), rotation.z()}}}},
          {"dofs", dofs},
          {"joints", joints},
          {"contact_links", contact_links},
          {"min_distance", grasp.hand.min_distance},
          {"posture", {{"q1", p.q1}, {"q2", p.q2}, {"q3", p.q3}, {"th1", p.th1}, {"th2", p.th2}, {"r_s", p.r_s},
                       {"preshape", p.preshape}}},
          {"chain", grasp.chain},
          {"posture_index", grasp.posture_index},
          {"back_off", grasp.back_off},
          {"links", links_json(hand, grasp.hand)}};
}

nlohmann::json summary_json(const Hand_planner_summary& s) {
  return {{"postures", s.postures}, {"invalid", s.invalid}, {"start_in_collision", s.start_in_collision},
          {"approach_missed", s.approach_missed}, {"approach_blocked", s.approach_blocked},
          {"no_contact", s.no_contact}, {"closings", s.closings}, {"scored", s.scored},
          {"force_closure", s.force_closure}, {"fc_postures", s.fc_postures},
          {"fc_share", s.postures > 0 ? static_cast<double>(s.fc_postures) / static_cast<double>(s.postures) : 0.0},
          {"accepted", s.accepted}, {"rays_cast", s.rays_cast}, {"distance_queries", s.distance_queries},
          {"seconds", s.seconds}, {"chain_stops", s.chain_stops}};
}

/// the table drawn in pictures: a square plate 1 mm thick under `z`, twice the object's extent
Triangle_mesh table_mesh(const Triangle_mesh& object, double z) {
  const Box_3 box = bounding_box(object);
  const double half = std::max(box.max.x() - box.min.x(), box.max.y() - box.min.y());
  Triangle_mesh plate = box_mesh({half, half, 0.5});
  const Vector3 centre(0.5 * (box.min.x() + box.max.x()), 0.5 * (box.min.y() + box.max.y()), z - 0.5);
  for (Vector3& v : plate.vertices) v += centre;
  return plate;
}

Triangle_mesh posed_hand_mesh(const Hand& hand, const Closed_hand& closed) {
  const std::vector<Transform3> frames = link_transforms(hand, closed.palm, closed.joints);
  Triangle_mesh mesh;
  for (std::size_t i = 0; i < hand.links.size(); ++i)
    for (const Hand_shape& shape : hand.links[i].shapes)
      append_mesh(mesh, transformed(shape_mesh(shape.geometry), frames[i] * shape.pose));
  return mesh;
}

int run_grasp(const Grasp_arguments& args) {
  const double scale = unit_scale(args.units);
  if (args.top < 1) throw Error("--top must be at least 1");
  if (args.postures < 0) throw Error("--postures must be positive");
  if (args.mu && !(std::isfinite(*args.mu) && *args.mu >= 0.0)) throw Error("--mu must be finite and >= 0");
  if (!args.out.empty()) check_scene_path(args.out);
  if (!args.html.empty()) check_html_path(args.html);
  Hand_planner_options options;
  if (args.objective == "q1") options.objective = Grasp_objective::q1;
  else if (args.objective == "rball") options.objective = Grasp_objective::r_ball;
  else throw Error("--objective: '" + args.objective + "' is not q1 or rball");
  if (args.closing == "rays") options.closing.method = Closing_method::rays;
  else if (args.closing == "advancement") options.closing.method = Closing_method::conservative_advancement;
  else throw Error("--closing: '" + args.closing + "' is not rays or advancement");

  const Hand hand = hand_by_name_or_file(args.hand);
  Mesh_load_options load_options;
  load_options.scale = scale;
  load_options.check_self_intersections = !args.no_self_check;
  const Loaded_mesh object = load_mesh(args.mesh, load_options);
  std::vector<Triangle_mesh> obstacles;
  for (const std::string& file : args.obstacles) obstacles.push_back(load_mesh(file, load_options).mesh);
  std::optional<double> table;
  if (!args.table.empty()) {
    if (args.table == "lowest") {
      table = bounding_box(object.mesh).min.z();
    } else {
      std::size_t used = 0;
      double z = 0.0;
      try {
        z = std::stod(args.table, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != args.table.size() || !std::isfinite(z)) throw Error("--table: '" + args.table + "' is not a number or 'lowest'");
      table = z * scale;
    }
  }
  const Grasp_scene scene(object.mesh, obstacles, table);

  options.postures = args.postures;
  options.top = args.top;
  options.seed = args.seed;
  options.threads = args.threads;
  options.mu = args.mu;
  options.frame.centre = object.origin;
  options.frame.r_max = object.r_max;
  auto progress = std::make_shared<Progress>("grasp", 1);
  auto lock = std::make_shared<std::mutex>();
  options.progress = [progress, lock](long long done, long long total) {
    std::lock_guard guard(*lock);
    progress->set_total(total);
    progress->update(done);
  };
  const Hand_planner_result result = plan_hand_grasps(hand, scene, options);
  progress->finish();

  nlohmann::json grasps = nlohmann::json::array();
  for (std::size_t k = 0; k < result.grasps.size(); ++k) grasps.push_back(grasp_json(hand, result.grasps[k], k));
  const nlohmann::json document = {
      {"hand", hand.name},
      {"object", args.mesh},
      {"units", {{"length", "mm"}, {"angle", "rad"}}},
      {"seed", args.seed},
      {"objective", args.objective},
      {"closing", args.closing},
      {"origin", vector_json(object.origin)},
      {"r_max", object.r_max},
      {"summary", summary_json(result.summary)},
      {"grasps", grasps}};
  const std::string text = document.dump() + "\n";

  if (!args.out.empty()) {
    std::vector<Scene_part> parts;
    parts.push_back({"object", {0.7, 0.7, 0.72}, object.mesh});
    for (std::size_t k = 0; k < obstacles.size(); ++k)
      parts.push_back({"obstacle " + std::to_string(k), {0.45, 0.35, 0.25}, obstacles[k]});
    if (table) parts.push_back({"table", {0.55, 0.45, 0.35}, table_mesh(object.mesh, *table)});
    Marker_options markers;
    for (std::size_t k = 0; k < result.grasps.size(); ++k) {
      const Planned_grasp& grasp = result.grasps[k];
      Triangle_mesh mesh = posed_hand_mesh(hand, grasp.hand);
      append_mesh(mesh, contact_markers(grasp.grasp.contacts, object.mesh, markers, "grasp " + std::to_string(k)));
      parts.push_back({"grasp " + std::to_string(k + 1), palette_colour(k), std::move(mesh)});
    }
    write_scene(args.out, parts);
  }
  if (!args.html.empty()) {
    Viewer_page page;
    page.title = "poinsot grasp: " + hand.name + " on " + args.mesh;
    page.notes.push_back(std::to_string(result.grasps.size()) + " distinct force-closure grasps of " +
                         std::to_string(result.summary.postures) + " postures, objective " + args.objective +
                         ", seed " + std::to_string(args.seed) + "; lengths in mm.");
    page.scene.push_back({"object", {0.7, 0.7, 0.72}, object.mesh, 1.0});
    for (std::size_t k = 0; k < obstacles.size(); ++k)
      page.scene.push_back({"obstacle " + std::to_string(k + 1), {0.45, 0.35, 0.25}, obstacles[k], 1.0});
    if (table) page.scene.push_back({"table", {0.55, 0.45, 0.35}, table_mesh(object.mesh, *table), 0.6});
    page.columns = {"Q1", "r_ball L1", "min distance"};
    for (std::size_t k = 0; k < result.grasps.size(); ++k) {
      const Planned_grasp& grasp = result.grasps[k];
      Viewer_result row;
      row.label = "grasp " + std::to_string(k + 1);
      row.verdict = verdict_text(grasp.fc1.closure);
      row.good = grasp.fc1.force_closure();
      row.values = {grasp.fc1.quality.q1, grasp.hull.quality.r_ball_l1, grasp.hand.min_distance};
      row.parts.push_back({row.label + " hand", palette_colour(k), posed_hand_mesh(hand, grasp.hand), 1.0});
      append_parts(row.parts, contact_viewer_parts(grasp.grasp.contacts, object.mesh, Marker_options{},
                                                   {0.1, 0.1, 0.1}, row.label));
      page.results.push_back(std::move(row));
    }
    write_viewer_html(args.html, page);
  }
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
  const Hand_planner_summary& s = result.summary;
  std::fprintf(stderr,
               "poinsot grasp: %s on %s: %lld postures (%lld invalid), %lld closings, %lld scored, %lld force closure, "
               "%lld FC postures (%.1f %%), %.2f s, %.3g rays/s\n",
               hand.name.c_str(), args.mesh.c_str(), s.postures, s.invalid, s.closings, s.scored, s.force_closure,
               s.fc_postures, s.postures > 0 ? 100.0 * s.fc_postures / s.postures : 0.0, s.seconds,
               s.seconds > 0 ? s.rays_cast / s.seconds : 0.0);
  if (result.grasps.empty()) {
    std::fprintf(stderr, "poinsot grasp: no force-closure grasp found\n");
    return 3;
  }
  return 0;
}

const Command_registration registration{
    "", "grasp", "robot-hand grasp planning: posture annealing, finger closing by ray casts, exact Q1 and r_ball (SPEC 8)",
    [](CLI::App& command) {
      auto args = std::make_shared<Grasp_arguments>();
      command.add_option("mesh", args->mesh, "object mesh (OBJ, STL, PLY, OFF, glTF/GLB, ...)")->required();
      command.add_option("--hand", args->hand, "parallel-jaw, barrett, four-finger, or a poinsot-hand/1 file")->required();
      command.add_option("--obstacle", args->obstacles, "obstacle mesh (repeatable), in the object's units");
      command.add_option("--table", args->table, "support plane z = Z (object units), or 'lowest': through the object's lowest point");
      add_integer_option(command, "--postures", args->postures, 0, 10000000, "postures generated (0: table A.1, 1000; four-finger 500)");
      add_integer_option(command, "--top", args->top, 1, 1000, "distinct force-closure grasps reported");
      add_seed_option(command, args->seed, "random seed, 0 to 2^64-1 (same seed, same grasps on any thread count)");
      add_threads_option(command, args->threads);
      command.add_option("--mu", args->mu, "friction at every contact (default: the hand file's)");
      command.add_option("--objective", args->objective, "q1 (FC_Test_1, canonical contact order) or rball")->capture_default_str();
      command.add_option("--units", args->units, "the meshes' length unit: mm, cm or m (results are in mm)")->capture_default_str();
      command.add_option("--out", args->out, "write the scene with the hand in each best grasp (.glb, .gltf or .ply)")
          ->check(non_empty_path());
      add_html_option(command, args->html, "the object, obstacles, table and the hand posed in each grasp with its contacts");
      command.add_option("--closing", args->closing, "rays (Embree) or advancement (FCL conservative advancement, the baseline)")
          ->capture_default_str();
      command.add_flag("--no-self-intersection-check", args->no_self_check, "skip the meshes' self-intersection test");
      command.footer(open_mesh_winding_note);
      return [args] { return run_grasp(*args); };
    }};

}  // namespace
}  // namespace poinsot::apps
