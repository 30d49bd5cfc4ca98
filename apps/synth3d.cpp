/// `poinsot synth3d MESH`: spatial grasp and fixture synthesis over a mesh surface by simulated
/// annealing (SPEC 10, 11; synthesis/synth3d.h). One JSON document on stdout whose every
/// layout carries a `problem` that `poinsot check3d` accepts unchanged; a progress line on
/// stderr when it is a terminal; the mesh with every layout's contacts in `--out` (glTF or
/// PLY). Exit 0 with layouts, 3 when none is returned (the JSON says why, and whether it is a
/// proof), 2 for bad input.

#include "command_registry.h"
#include "html_option.h"
#include "json_output.h"
#include "options.h"
#include "progress.h"
#include "schedule_options.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/error.h>
#include <poinsot/io/atomic_file.h>
#include <poinsot/io/mesh_io.h>
#include <poinsot/synthesis/mesh_surface.h>
#include <poinsot/synthesis/synth3d.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

namespace poinsot::apps {
namespace {

struct Synth3d_arguments {
  std::string mesh;
  int contacts = 0;
  double mu = 0.5;
  std::optional<double> soft;
  bool fixture = false;
  std::optional<int> clamps;
  std::string objective;
  std::string normals = "flat";
  std::vector<std::string> regions;
  double min_spacing = 0.0;
  std::optional<double> edge_margin;
  double sharp_angle = 30.0;
  double reach = 0.0;
  std::vector<std::string> obstacles;
  std::vector<double> support_normal;
  std::optional<double> support_distance;
  int top = 1;
  double distinct = 0.0;
  std::uint64_t seed = 1;
  int threads = 0;
  int chains = 4;
  int edges = 12;
  Schedule_arguments schedule;
  int polish = Spatial_synthesis_options{}.polish_evaluations;
  double scale = 1.0;
  bool no_self_check = false;
  std::string out;
  std::string html;
};

/// The triangle selections of `--region`: one mask per kind given (faces, group, material),
/// each the union of its regions; the allowed triangles are in every mask.
struct Triangle_regions {
  std::vector<std::pair<long long, long long>> face_ranges;
  std::vector<std::string> groups;
  std::vector<std::string> materials;
};

/// splits "A,B,C" into its non-empty items.
std::vector<std::string> comma_items(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

/// adds one `--region` to the constraints: cone:X,Y,Z,DEG | box:X0,Y0,Z0,X1,Y1,Z1 |
/// faces:A[-B],... | group:NAME,... | material:NAME,...
void add_region(const std::string& text, Surface_constraints& constraints, Triangle_regions& regions) {
  const auto colon = text.find(':');
  const std::string kind = colon == std::string::npos ? text : text.substr(0, colon);
  const std::string body = colon == std::string::npos ? std::string() : text.substr(colon + 1);
  const std::string what = "--region " + text;
  if (kind == "cone") {
    const std::vector<double> v = numbers_from_text(body, what);
    if (v.size() != 4) throw Error(what + ": a cone is cone:X,Y,Z,DEGREES (outward normal within DEGREES of X,Y,Z)");
    if (!(v[3] >= 0.0 && v[3] <= 180.0)) throw Error(what + ": the half-angle must be in [0, 180] degrees");
    const Vector3 direction(v[0], v[1], v[2]);
    if (!(direction.norm() > 0.0)) throw Error(what + ": the cone direction is zero");
    constraints.normal_cones.push_back({direction, v[3] * std::numbers::pi / 180.0});
  } else if (kind == "box") {
    const std::vector<double> v = numbers_from_text(body, what);
    if (v.size() != 6) throw Error(what + ": a box is box:XMIN,YMIN,ZMIN,XMAX,YMAX,ZMAX");
    Box_3 box{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
    if (!(box.min.array() <= box.max.array()).all()) throw Error(what + ": a minimum corner exceeds the maximum");
    constraints.boxes.push_back(box);
  } else if (kind == "faces") {
    const std::vector<std::string> items = comma_items(body);
    for (const std::string& item : items) {
      const auto dash = item.find('-', 1);
      const double first = number_from_text(dash == std::string::npos ? item : item.substr(0, dash), what);
      const double last = dash == std::string::npos ? first : number_from_text(item.substr(dash + 1), what);
      if (first != std::floor(first) || last != std::floor(last) || first < 0 || last < first)
        throw Error(what + ": '" + item + "' is not a face number or a range A-B of the file's faces");
      regions.face_ranges.emplace_back(static_cast<long long>(first), static_cast<long long>(last));
    }
    if (items.empty()) throw Error(what + ": no face given");
  } else if (kind == "group" || kind == "material") {
    const std::vector<std::string> names = comma_items(body);
    if (names.empty()) throw Error(what + ": no name given");
    std::vector<std::string>& list = kind == "group" ? regions.groups : regions.materials;
    list.insert(list.end(), names.begin(), names.end());
  } else {
    throw Error(what + ": the kind must be cone, box, faces, group or material");
  }
}

/// puts in `constraints.triangles` the triangles of `loaded` allowed by the face, group and
/// material regions (none given: no restriction). Throws `Error` when they leave no triangle.
void select_triangles(const Triangle_regions& regions, const Loaded_mesh& loaded, Surface_constraints& constraints) {
  std::vector<std::vector<bool>> masks;
  if (!regions.face_ranges.empty()) {
    std::vector<bool>& mask = masks.emplace_back(loaded.mesh.size(), false);
    for (std::uint32_t t = 0; t < loaded.mesh.size(); ++t) {
      const long long face = t < loaded.source_triangle.size() ? loaded.source_triangle[t] : t;
      mask[t] = std::any_of(regions.face_ranges.begin(), regions.face_ranges.end(),
                            [&](const auto& range) { return face >= range.first && face <= range.second; });
    }
    if (std::none_of(mask.begin(), mask.end(), [](bool b) { return b; }))
      throw Error("--region faces: no face of the mesh file has those numbers");
  }
  if (!regions.groups.empty()) masks.push_back(triangles_named(loaded, Part_name::group, regions.groups, "--region group"));
  if (!regions.materials.empty())
    masks.push_back(triangles_named(loaded, Part_name::material, regions.materials, "--region material"));
  if (masks.empty()) return;
  for (std::uint32_t t = 0; t < loaded.mesh.size(); ++t)
    if (std::all_of(masks.begin(), masks.end(), [&](const std::vector<bool>& mask) { return mask[t]; }))
      constraints.triangles.push_back(t);
  if (constraints.triangles.empty())
    throw Error("--region: the face, group and material regions have no triangle in common");
}

/// the problem: exactly what `poinsot check3d` reads (io/grasp_json.h)
nlohmann::json problem_json(const Spatial_layout& layout, int cone_edges, std::size_t rank) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const Contact_3& c : layout.grasp.contacts) {
    nlohmann::json contact = {{"point", vector_json(c.point)},
                              {"normal", vector_json(c.normal)},
                              {"mu", c.mu},
                              {"model", std::string(contact_model_name(c.model))}};
    if (c.model == Contact_model::soft) contact["torsion"] = c.torsion;
    contacts.push_back(contact);
  }
  return {{"dimension", 3},
          {"name", "synth3d layout " + std::to_string(rank)},
          {"cone_edges", cone_edges},
          {"origin", vector_json(layout.grasp.origin)},
          {"r_max", layout.grasp.r_max},
          {"contacts", contacts}};
}

nlohmann::json layout_json(const Spatial_layout& layout, const Loaded_mesh& loaded, int cone_edges, std::size_t rank) {
  nlohmann::json quality = nlohmann::json::object();
  auto put = [&](const char* key, const std::optional<double>& value) {
    if (value && std::isfinite(*value)) quality[key] = *value;
  };
  put("q1", layout.fc1.quality.q1);
  put("q2", layout.fc2.quality.q2);
  put("r_ball_l1", layout.hull.quality.r_ball_l1);
  put("volume", layout.hull.quality.volume);
  nlohmann::json methods = nlohmann::json::object();
  bool agree = true;
  for (const Verdict* v : {&layout.fc1, &layout.fc2, &layout.ray_shooting, &layout.hull}) {
    nlohmann::json entry = {{"closure", std::string(closure_name(v->closure))}, {"exact", v->exact}};
    if (!v->note.empty()) entry["note"] = v->note;
    methods[std::string(method_name(v->method))] = entry;
    agree = agree && v->closure == layout.fc1.closure;
  }
  nlohmann::json contacts = nlohmann::json::array();
  for (std::size_t i = 0; i < layout.contacts.size(); ++i) {
    const Layout_contact& c = layout.contacts[i];
    const std::uint32_t t = c.location.where.triangle;
    nlohmann::json face = t < loaded.source_triangle.size() && loaded.source_triangle[t] != UINT32_MAX
                              ? nlohmann::json(loaded.source_triangle[t])
                              : nlohmann::json();
    contacts.push_back(
        {{"point", vector_json(c.location.point)},
         {"normal", vector_json(c.location.normal)},
         {"triangle", face},
         {"mesh_triangle", t},
         {"barycentric", {1.0 - c.location.where.u - c.location.where.v, c.location.where.u, c.location.where.v}},
         {"role", std::string(contact_role_name(c.role))}});
    if (t < loaded.triangle_part.size()) {
      const Mesh_part& part = loaded.parts[loaded.triangle_part[t]];
      contacts.back()["group"] = part.group;
      contacts.back()["material"] = part.material;
    }
  }
  nlohmann::json out = {{"rank", rank},
                        {"objective", number_or_null(layout.objective)},
                        {"closure", std::string(closure_name(layout.fc1.closure))},
                        {"exact", layout.fc1.exact},
                        {"quality", quality},
                        {"methods", methods},
                        {"methods_agree", agree},
                        {"contacts", contacts},
                        {"problem", problem_json(layout, cone_edges, rank)},
                        {"chain", layout.chain},
                        {"evaluation", layout.evaluation}};
  if (layout.annealed_objective) {
    out["annealed_objective"] = number_or_null(*layout.annealed_objective);
    out["polish_evaluations"] = layout.polish_evaluations;
  }
  if (layout.locating) {
    out["locating"] = {{"det_gtg", layout.locating->det_gtg},
                       {"rank", layout.locating->rank},
                       {"condition", number_or_null(layout.locating->condition)}};
    // The layout as a file `poinsot fixture analyse` reads unchanged (roles, the same origin).
    nlohmann::json fixture_contacts = nlohmann::json::array();
    for (const Layout_contact& c : layout.contacts)
      fixture_contacts.push_back({{"point", vector_json(c.location.point)},
                                  {"normal", vector_json(c.location.normal)},
                                  {"role", std::string(contact_role_name(c.role))}});
    out["fixture_layout"] = {{"dimension", 3}, {"origin", vector_json(layout.grasp.origin)}, {"contacts", fixture_contacts}};
  }
  return out;
}

/// draws the part and every layout's contacts (palette colour k for layout k; a fixture's
/// clamps a darker shade).
void draw(const std::string& path, const Loaded_mesh& loaded, const Spatial_synthesis_result& result) {
  std::vector<Scene_part> parts;
  parts.push_back({"part", {0.7, 0.7, 0.72}, loaded.mesh});
  for (std::size_t k = 0; k < result.layouts.size(); ++k) {
    const Spatial_layout& layout = result.layouts[k];
    std::vector<Contact_3> holders, clamps;
    for (std::size_t i = 0; i < layout.contacts.size(); ++i)
      (layout.contacts[i].role == Contact_role::clamp ? clamps : holders).push_back(layout.grasp.contacts[i]);
    const Colour colour = palette_colour(k);
    const std::string name = "layout " + std::to_string(k + 1);
    if (!holders.empty())
      parts.push_back({name + (clamps.empty() ? "" : " locators"), colour,
                       contact_markers(holders, loaded.mesh, Marker_options{}, name)});
    if (!clamps.empty())
      parts.push_back({name + " clamps",
                       {0.5 * colour[0], 0.5 * colour[1], 0.5 * colour[2]},
                       contact_markers(clamps, loaded.mesh, Marker_options{}, name)});
  }
  write_scene(path, parts);
}

/// the --html page: the part, the obstacles and every layout's contacts (fixtures: locators
/// blue, clamps orange, as `fixture analyse` draws them; grasps: palette colour k, with
/// friction cones)
Viewer_page synth3d_page(const Synth3d_arguments& args, const Loaded_mesh& loaded,
                         const Spatial_synthesis_options& options, const Spatial_synthesis_result& result) {
  constexpr Colour locator_colour{0.12, 0.47, 0.71}, clamp_colour{1.0, 0.5, 0.05};
  Viewer_page page;
  page.title = std::string("poinsot synth3d") + (options.fixture ? " --fixture" : "") + " on " + args.mesh;
  page.notes.push_back(std::to_string(result.layouts.size()) + " layouts of " + std::to_string(options.contacts) +
                       " contacts, objective " + std::string(objective_name(options.objective)) + ", mu " +
                       number_text(options.mu) + ", seed " + std::to_string(options.seed) + ".");
  if (!result.feasible) page.notes.push_back("No layout: " + result.reason);
  page.scene.push_back({"part", {0.7, 0.7, 0.72}, loaded.mesh, 1.0});
  for (std::size_t k = 0; k < options.constraints.obstacles.size(); ++k)
    page.scene.push_back({"obstacle " + std::to_string(k + 1), {0.45, 0.35, 0.25}, options.constraints.obstacles[k], 1.0});
  if (options.fixture) page.legend = {{"locator", locator_colour}, {"clamp", clamp_colour}};
  page.columns = {"objective", "Q1", "Q2", "r_ball L1"};
  if (options.fixture) page.columns.push_back("locating condition");
  for (std::size_t k = 0; k < result.layouts.size(); ++k) {
    const Spatial_layout& layout = result.layouts[k];
    Viewer_result row;
    row.label = "layout " + std::to_string(k + 1);
    row.verdict = verdict_text(layout.fc1.closure);
    row.good = layout.fc1.force_closure();
    row.values = {layout.objective, layout.fc1.quality.q1, layout.fc2.quality.q2, layout.hull.quality.r_ball_l1};
    if (options.fixture)
      row.values.push_back(layout.locating ? std::optional<double>(layout.locating->condition) : std::nullopt);
    std::vector<Contact_3> locators, clamps;
    for (std::size_t i = 0; i < layout.contacts.size(); ++i)
      (layout.contacts[i].role == Contact_role::clamp ? clamps : locators).push_back(layout.grasp.contacts[i]);
    const Colour colour = options.fixture ? locator_colour : palette_colour(k);
    append_parts(row.parts, contact_viewer_parts(locators, loaded.mesh, Marker_options{}, colour,
                                                 row.label + (options.fixture ? " locators" : "")));
    if (!clamps.empty())
      append_parts(row.parts, contact_viewer_parts(clamps, loaded.mesh, Marker_options{}, clamp_colour, row.label + " clamps"));
    page.results.push_back(std::move(row));
  }
  return page;
}

int run_synth3d(const Synth3d_arguments& args) {
  if (!args.out.empty()) check_scene_path(args.out);
  if (!args.html.empty()) check_html_path(args.html);
  if (!(std::isfinite(args.mu) && args.mu >= 0.0)) throw Error("--mu must be finite and >= 0");
  if (args.soft && !(std::isfinite(*args.soft) && *args.soft > 0.0))
    throw Error("--soft: the torsion GAMMA must be > 0");
  if (args.soft && args.fixture)
    throw Error("--soft and --fixture exclude each other (fixture contacts are frictionless)");
  if (args.clamps && !args.fixture) throw Error("--clamps needs --fixture");
  if (!(std::isfinite(args.min_spacing) && args.min_spacing >= 0.0))
    throw Error("--min-spacing must be finite and >= 0");
  if (!(std::isfinite(args.reach) && args.reach >= 0.0)) throw Error("--reach must be finite and >= 0");
  if (!args.obstacles.empty() && args.reach <= 0.0)
    throw Error("--obstacle needs --reach L (the obstacles block the reach rays)");
  if (!(std::isfinite(args.distinct) && args.distinct >= 0.0)) throw Error("--distinct must be finite and >= 0");
  if (!(std::isfinite(args.scale) && args.scale > 0.0)) throw Error("--scale must be finite and > 0");

  Spatial_synthesis_options options;
  options.fixture = args.fixture;
  options.contacts = args.contacts > 0 ? args.contacts : (args.fixture ? 7 : 4);
  options.mu = args.fixture ? 0.0 : args.mu;
  if (args.soft) {
    options.model = Contact_model::soft;
    options.torsion = *args.soft;
  }
  options.clamps = args.clamps.value_or(args.fixture && options.contacts >= 7 ? 1 : 0);
  options.objective = parse_spatial_objective(args.objective.empty() ? (args.fixture ? "dopt" : "q1") : args.objective);
  if (options.objective == Spatial_objective::d_optimal && !args.fixture)
    throw Error("--objective dopt (D-optimal locating matrix) needs --fixture");
  const Surface_normals normals = args.normals == "flat" ? Surface_normals::flat
                                  : args.normals == "interpolated"
                                      ? Surface_normals::interpolated
                                      : throw Error("--normals: '" + args.normals + "' is not flat or interpolated");
  options.cone.edges = args.edges;
  options.top = args.top;
  options.distinct_distance = args.distinct;
  options.seed = args.seed;
  options.threads = args.threads;
  options.chains = args.chains;
  options.schedule = schedule_from(args.schedule);
  options.polish_evaluations = args.polish;
  options.constraints.min_spacing = args.min_spacing;
  if (args.edge_margin) {
    if (!(std::isfinite(*args.edge_margin) && *args.edge_margin >= 0.0))
      throw Error("--edge-margin must be finite and >= 0");
    options.constraints.edge_margin = *args.edge_margin;
  }
  if (!(args.sharp_angle >= 0.0 && args.sharp_angle <= 180.0)) throw Error("--sharp-angle must be in [0, 180] degrees");
  options.constraints.sharp_angle = args.sharp_angle * std::numbers::pi / 180.0;
  options.constraints.reach = args.reach;

  Mesh_load_options load_options;
  load_options.scale = args.scale;
  load_options.check_self_intersections = !args.no_self_check;
  const Loaded_mesh loaded = load_mesh(args.mesh, load_options);
  for (const std::string& obstacle : args.obstacles)
    options.constraints.obstacles.push_back(load_mesh(obstacle, load_options).mesh);
  Triangle_regions triangle_regions;
  for (const std::string& region : args.regions) add_region(region, options.constraints, triangle_regions);
  select_triangles(triangle_regions, loaded, options.constraints);
  if (args.support_distance) {
    Vector3 normal = Vector3::UnitZ();
    if (!args.support_normal.empty()) {
      normal = {args.support_normal[0], args.support_normal[1], args.support_normal[2]};
    }
    options.constraints.support = lowest_support_plane(loaded.mesh, normal);
    options.constraints.min_support_distance = *args.support_distance;
  } else if (!args.support_normal.empty()) {
    throw Error("--support-normal needs --support-distance D");
  }

  const Mesh_surface surface(loaded.mesh, normals);
  Progress progress("synth3d", static_cast<long long>(options.chains) * options.schedule.temperature_steps);
  options.progress = [&](long long done, long long) { progress.update(done); };
  const Spatial_synthesis_result result = synthesise_spatial(surface, loaded.origin, loaded.r_max, options);
  progress.finish();

  nlohmann::json output = {
      {"mesh",
       {{"source", args.mesh},
        {"triangles", loaded.mesh.size()},
        {"closed", loaded.report.closed},
        {"volume", loaded.volume},
        {"area", surface.area()},
        {"origin", vector_json(loaded.origin)},
        {"r_max", loaded.r_max},
        {"normals", std::string(surface_normals_name(normals))}}},
      {"contacts", options.contacts},
      {"mu", options.mu},
      {"model", std::string(contact_model_name(options.model))},
      {"fixture", options.fixture},
      {"objective", std::string(objective_name(options.objective))},
      {"q1_contact_order", "canonical (point, then normal, lexicographically)"},
      {"cone_edges", options.cone.edges},
      {"feasible", result.feasible},
  };
  if (options.model == Contact_model::soft) output["torsion"] = options.torsion;
  if (options.fixture) {
    output["locators"] = options.contacts - options.clamps;
    output["clamps"] = options.clamps;
  }
  if (!result.feasible) {
    output["reason"] = result.reason;
    output["proven_impossible"] = result.proven_impossible;
  }
  if (result.surface_conditioning) output["surface_conditioning"] = *result.surface_conditioning;
  nlohmann::json layouts = nlohmann::json::array();
  for (std::size_t k = 0; k < result.layouts.size(); ++k)
    layouts.push_back(layout_json(result.layouts[k], loaded, options.cone.edges, k + 1));
  output["layouts"] = layouts;
  output["distinct_distance"] = result.distinct_distance;
  nlohmann::json chains = nlohmann::json::array();
  for (const Chain_summary& chain : result.chains)
    chains.push_back(
        {{"evaluations", chain.evaluations},
         {"first_closure_evaluation",
          chain.first_closure_evaluation >= 0 ? nlohmann::json(chain.first_closure_evaluation) : nlohmann::json()},
         {"initial_temperature", chain.initial_temperature},
         {"temperature_steps", chain.temperature_steps},
         {"stop_reason", chain.stop_reason}});
  output["search"] = {
      {"method", "simulated_annealing"},
      {"seed", options.seed},
      {"chains", options.chains},
      {"evaluations", result.evaluations},
      {"first_closure_evaluation",
       result.first_closure_evaluation >= 0 ? nlohmann::json(result.first_closure_evaluation) : nlohmann::json()},
      {"first_closure_seconds", number_or_null(result.first_closure_seconds)},
      {"seconds", result.seconds},
      {"per_chain", chains}};
  nlohmann::json warnings = nlohmann::json::array();
  for (const std::string& warning : loaded.report.warnings) warnings.push_back(warning);
  for (const std::string& warning : result.warnings) warnings.push_back(warning);
  output["warnings"] = warnings;
  if (!args.out.empty()) draw(args.out, loaded, result);
  if (!args.html.empty()) write_viewer_html(args.html, synth3d_page(args, loaded, options, result));
  std::cout << output.dump(2) << "\n";
  if (!result.feasible) std::cerr << "poinsot: no layout: " << result.reason << "\n";
  return result.feasible ? 0 : 3;
}

const Command_registration registration{
    "", "synth3d",
    "synthesise spatial grasp or fixture layouts on a mesh surface by simulated annealing (exit 0: layouts found, 3: "
    "none, with the reason in the JSON, 2: bad input)",
    [](CLI::App& command) {
      auto args = std::make_shared<Synth3d_arguments>();
      command.add_option("mesh", args->mesh, "mesh file (OBJ, STL, PLY, OFF, glTF/GLB, ...)")->required();
      command
          .add_option("--contacts,-n", args->contacts, "number of contacts, 1 to 16 (default 4, or 7 with --fixture)")
          ->check(integer_range<long long>(1, 16));
      command.add_option("--mu", args->mu, "Coulomb friction of every contact (default 0.5)");
      command.add_option("--soft", args->soft,
                         "soft-finger contacts with torsional friction GAMMA (a length, model units)");
      command.add_flag("--fixture", args->fixture,
                       "fixture mode: frictionless locators and clamps (mu = 0), 7 by default");
      command.add_option("--clamps", args->clamps, "fixture mode: how many contacts are clamps, 0 to 10 (default 1)")
          ->check(integer_range<long long>(0, 10));
      command
          .add_option("--objective", args->objective,
                      "q1 (default: FC_Test_1 Q1, contacts in canonical order), q2 (FC_Test_2, order-free), rball "
                      "(Ferrari-Canny L1), dopt (fixtures, the default there: D-optimal locating matrix)")
          ->check(CLI::IsMember({"q1", "q2", "rball", "dopt"}));
      command
          .add_option("--normals", args->normals, "contact normals: flat (triangle normals, default) or interpolated")
          ->check(CLI::IsMember({"flat", "interpolated"}));
      command.add_option("--region", args->regions,
                         "allowed region (repeatable; a union within a kind, an intersection across kinds): "
                         "cone:X,Y,Z,DEG (outward normal within DEG of X,Y,Z), box:X0,Y0,Z0,X1,Y1,Z1, "
                         "faces:A-B,C,... (the file's face numbers), group:NAME,... (OBJ g/o names, node or mesh "
                         "names), material:NAME,...");
      command.add_option("--min-spacing", args->min_spacing, "least distance between two contacts");
      command.add_option(
          "--edge-margin", args->edge_margin,
          "least distance from a contact to a sharp edge (default 1% of the box diagonal; 0 allows edges)");
      command.add_option("--sharp-angle", args->sharp_angle,
                         "dihedral angle in degrees above which an edge is sharp (default 30)");
      command.add_option("--reach", args->reach,
                         "every contact reachable: the segment of this length along its outward normal misses the part "
                         "and the obstacles");
      command.add_option("--obstacle", args->obstacles, "obstacle mesh the reach segments must miss (repeatable)");
      command.add_option("--support-distance", args->support_distance,
                         "every contact at least this far above the support plane (the plane under the mesh)");
      command.add_option("--support-normal", args->support_normal, "support plane normal X Y Z (default 0 0 1)")
          ->expected(3);
      command.add_option("--top", args->top, "distinct layouts returned, 1 to 1000 (default 1)")
          ->check(integer_range<long long>(1, 1000));
      command.add_option(
          "--distinct", args->distinct,
          "least Hausdorff distance between returned layouts' contact sets (default 5% of the box diagonal)");
      add_seed_option(command, args->seed, "random seed, 0 to 2^64-1 (same seed, same layouts on any thread count)");
      add_threads_option(command, args->threads);
      command
          .add_option("--chains", args->chains,
                      "independent annealing chains, 1 to 256 (default 4; fixed whatever --threads)")
          ->check(integer_range<long long>(1, 256));
      command.add_option("--edges", args->edges, "friction pyramid edges m, 3 to 1024 (default 12)")
          ->check(integer_range<long long>(3, 1024));
      add_schedule_options(command, args->schedule, " over all chains");
      command
          .add_option("--polish", args->polish,
                      "objective rball: Qhull evaluations of the final local search from each returned layout, 0 to "
                      "100000 (default 96; 0: none)")
          ->check(integer_range<long long>(0, 100000));
      command.add_option("--scale", args->scale, "multiply coordinates (unit change)");
      command.add_flag("--no-self-intersection-check", args->no_self_check, "skip the self-intersection test");
      command.add_option("--out", args->out, "write the mesh with every layout's contacts (.glb, .gltf or .ply)")
          ->check(non_empty_path());
      add_html_option(command, args->html, "the part, obstacles and every layout's contacts; fixtures by role");
      command.footer(
          "Each layout's \"problem\" is a spatial grasp problem that poinsot check3d accepts unchanged (contacts in "
          "the canonical order that Q1 is computed in). Contact \"triangle\" numbers are the file's own faces; "
          "\"barycentric\" are the weights of the corners of the loaded triangle \"mesh_triangle\". A fixture whose "
          "surface leaves a motion free for every frictionless contact (a sphere, a surface of revolution) is "
          "answered with exit 3 and the motion, before any search. " +
          std::string(open_mesh_winding_note));
      return [args] { return run_synth3d(*args); };
    }};

}  // namespace
}  // namespace poinsot::apps
