/// `poinsot synth2d`: planar grasp and fixture synthesis by simulated annealing (SPEC 4).
/// JSON on stdout; a progress line on stderr when it is a terminal; exit status 0 when a
/// closure layout is returned, 3 when none is (the JSON then says "feasible": false and
/// why), 2 for bad input.

#include "command_registry.h"
#include "json_output.h"
#include "options.h"
#include "schedule_options.h"
#include "progress.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/geometry/ellipse_boundary.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/friction_cone.h>
#include <poinsot/io/atomic_file.h>
#include <poinsot/io/outline.h>
#include <poinsot/io/svg.h>
#include <poinsot/synthesis/planar_synthesis.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

namespace poinsot::apps {
namespace {

struct Synth2d_arguments {
  std::string shape;
  std::vector<double> ellipse;
  int contacts = 0;
  double mu = 0.364;
  bool fixture = false;
  int clamps = 0;
  std::vector<double> contact_mu;
  std::string objective = "qg";
  int top = 1;
  double distinct = 0.02;
  std::uint64_t seed = 1;
  std::string svg;
  std::optional<double> corner_margin;
  bool allow_corners = false;
  std::vector<std::string> intervals;
  std::vector<std::string> contact_intervals;
  double min_arc_spacing = 0.0;
  double min_spacing = 0.0;
  Schedule_arguments schedule;
};

Boundary_interval parse_interval(const std::string& text, const std::string& what) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw Error(what + ": '" + text + "' is not BEGIN:END");
  return {number_from_text(text.substr(0, colon), what), number_from_text(text.substr(colon + 1), what)};
}

nlohmann::json qualities_json(const Planar_layout& layout) {
  nlohmann::json q = nlohmann::json::object();
  auto put = [&](const char* key, const std::optional<double>& value) {
    if (value && std::isfinite(*value)) q[key] = *value;
  };
  put("q_g", layout.geometric.quality.q_g);
  put("lp_mean", layout.lp.quality.lp_mean);
  put("r_ball_l1", layout.hull.quality.r_ball_l1);
  put("r_ball_linf", layout.hull.quality.r_ball_linf);
  put("volume", layout.hull.quality.volume);
  return q;
}

/// returns the layout's JSON; for a fixture (`clamp` not empty) each contact has its `role`, and
/// `fixture_layout` is the layout as a file `poinsot fixture analyse` reads unchanged.
nlohmann::json layout_json(const Planar_layout& layout, std::size_t rank, const std::vector<bool>& clamp) {
  nlohmann::json contacts = nlohmann::json::array(), fixture_contacts = nlohmann::json::array();
  for (std::size_t i = 0; i < layout.s.size(); ++i) {
    const Contact_2& c = layout.grasp.contacts[i];
    contacts.push_back({{"s", layout.s[i]}, {"point", vector_json(c.point)}, {"normal", vector_json(c.normal)}, {"mu", c.mu}});
    if (!clamp.empty()) {
      const char* role = clamp[i] ? "clamp" : "locator";
      contacts.back()["role"] = role;
      fixture_contacts.push_back({{"point", vector_json(c.point)}, {"normal", vector_json(c.normal)}, {"role", role}});
    }
  }
  nlohmann::json methods = nlohmann::json::object();
  bool agree = true;
  for (const Verdict* v : {&layout.geometric, &layout.lp, &layout.hull, &layout.ray_shooting}) {
    nlohmann::json entry = {{"closure", std::string(closure_name(v->closure))}, {"exact", v->exact}};
    if (!v->note.empty()) entry["note"] = v->note;
    methods[std::string(method_name(v->method))] = entry;
    agree = agree && v->force_closure() == layout.geometric.force_closure();
  }
  nlohmann::json json = {{"rank", rank},
          {"s", layout.s},
          {"objective", number_or_null(layout.objective)},
          {"closure", std::string(closure_name(layout.geometric.closure))},
          {"contacts", contacts},
          {"qualities", qualities_json(layout)},
          {"methods", methods},
          {"methods_agree", agree}};
  if (!clamp.empty())
    json["fixture_layout"] = {{"dimension", 2}, {"origin", vector_json(layout.grasp.origin)}, {"contacts", fixture_contacts}};
  return json;
}


/// draws the part, every returned layout's contacts with their friction cones (the best
/// layout in colour, the others faint) and the best layout's quality.
std::string draw(const Planar_boundary& boundary, const Planar_synthesis_result& result, const std::string& objective) {
  const std::vector<Vector2> outline = boundary.outline();
  Bounding_box_2 box;
  box.extend(outline);
  const double cone_length = 0.18 * boundary.r_max();
  box.extend(boundary.centroid(), boundary.r_max() + 0.1 * cone_length);
  Svg_canvas svg(box);
  svg.set_title("poinsot synth2d: " + boundary.description());
  svg.begin_group("part", boundary.description());
  svg.polygon(outline, stroked("black", 1.5).with_fill("#e8e8e8"));
  svg.end_group();
  svg.marker(boundary.centroid(), 3.0, filled("black"));
  for (std::size_t rank = result.layouts.size(); rank-- > 0;) {
    const Planar_layout& layout = result.layouts[rank];
    const bool best = rank == 0;
    const std::string colour = best ? "#d62728" : "#1f77b4";
    svg.begin_group(best ? "best-layout" : "layout", "layout " + std::to_string(rank + 1));
    for (const Contact_2& contact : layout.grasp.contacts) {
      const Cone_edges_2 edges = unit_cone_edges(contact);
      // The cone is drawn inside the part, from the contact along each edge.
      for (int e = 0; e < edges.count; ++e)
        svg.line(contact.point, contact.point + cone_length * edges.edges[e],
                 stroked(colour, best ? 1.5 : 1.0).with_opacity(best ? 1.0 : 0.4));
      svg.arrow(contact.point - cone_length * contact.normal.normalized(), contact.point,
                stroked(colour, best ? 2.0 : 1.0).with_opacity(best ? 1.0 : 0.4), best ? 9.0 : 6.0);
      svg.marker(contact.point, best ? 4.0 : 3.0, filled(colour, best ? 1.0 : 0.4));
    }
    svg.end_group();
  }
  std::ostringstream caption;
  caption.precision(4);
  if (result.feasible) {
    const Planar_layout& best = result.layouts.front();
    caption << result.layouts.front().s.size() << " contacts, " << closure_name(best.geometric.closure) << ", " << objective
            << " = " << best.objective;
    if (best.geometric.quality.q_g && objective != "qg") caption << ", Q_G = " << *best.geometric.quality.q_g;
  } else {
    caption << "no layout: " << result.reason.substr(0, 90) << (result.reason.size() > 90 ? "..." : "");
  }
  Svg_text_style caption_style;
  caption_style.font_size = 13.0;
  svg.text_at_pixels(Vector2(10.0, 20.0), caption.str(), caption_style);
  return svg.str();
}

int run_synth2d(const Synth2d_arguments& arguments) {
  if (!arguments.svg.empty()) check_output_path(arguments.svg);
  Boundary_options boundary_options;
  boundary_options.corner_margin = arguments.corner_margin;
  boundary_options.allow_corners = arguments.allow_corners;
  std::unique_ptr<Planar_boundary> boundary;
  std::string source;
  if (!arguments.ellipse.empty()) {
    if (!arguments.shape.empty()) throw Error("give either a SHAPE file or --ellipse, not both");
    if (arguments.ellipse.size() != 2) throw Error("--ellipse takes RX,RY");
    boundary = std::make_unique<Ellipse_boundary>(arguments.ellipse[0], arguments.ellipse[1], Vector2::Zero(),
                                                  boundary_options);
    source = "--ellipse";
  } else {
    if (arguments.shape.empty()) throw Error("give a SHAPE file (.json, .dxf, .svg) or --ellipse RX,RY");
    boundary = read_boundary(arguments.shape, boundary_options);
    source = arguments.shape;
  }

  Planar_synthesis_options options;
  options.contacts = arguments.contacts > 0 ? arguments.contacts : (arguments.fixture ? 4 : 3);
  options.mu = arguments.fixture ? 0.0 : arguments.mu;
  options.contact_mu = arguments.contact_mu;
  options.objective = parse_planar_objective(arguments.objective);
  if (options.objective == Planar_objective::d_optimality && !arguments.fixture)
    throw Error("--objective dopt: the D-optimality of a locating matrix needs --fixture");
  if (arguments.clamps > 0 && !arguments.fixture) throw Error("--clamps: clamps are fixture roles, give --fixture");
  if (arguments.clamps >= options.contacts)
    throw Error("--clamps: " + std::to_string(arguments.clamps) + " clamps leave no locator among " +
                std::to_string(options.contacts) + " contacts");
  if (arguments.fixture) {
    options.clamp.assign(static_cast<std::size_t>(options.contacts), false);
    for (int i = options.contacts - arguments.clamps; i < options.contacts; ++i) options.clamp[static_cast<std::size_t>(i)] = true;
  }
  options.top = arguments.top;
  options.distinct_distance = arguments.distinct;
  options.seed = arguments.seed;
  options.schedule = schedule_from(arguments.schedule);
  for (const std::string& text : arguments.intervals)
    options.constraints.shared_intervals.push_back(parse_interval(text, "--interval"));
  if (!arguments.contact_intervals.empty()) {
    options.constraints.contact_intervals.assign(options.contacts, {});
    for (const std::string& text : arguments.contact_intervals) {
      const auto colon = text.find(':');
      if (colon == std::string::npos) throw Error("--contact-interval: '" + text + "' is not I:BEGIN:END");
      const double index = number_from_text(text.substr(0, colon), "--contact-interval");
      if (index != std::floor(index) || index < 0 || index >= options.contacts)
        throw Error("--contact-interval: contact index '" + text.substr(0, colon) + "' is not in 0.." +
                    std::to_string(options.contacts - 1));
      options.constraints.contact_intervals[static_cast<std::size_t>(index)].push_back(
          parse_interval(text.substr(colon + 1), "--contact-interval"));
    }
  }
  options.constraints.min_arc_spacing = arguments.min_arc_spacing;
  options.constraints.min_euclidean_spacing = arguments.min_spacing;
  Progress progress("synth2d", options.schedule.temperature_steps);
  options.progress = [&](int done, int) { progress.update(done); };

  const Planar_synthesis_result result = synthesise_planar(*boundary, options);
  progress.finish();

  std::vector<double> mu = options.contact_mu.empty() ? std::vector<double>(options.contacts, options.mu) : options.contact_mu;
  nlohmann::json output = {
      {"shape", {{"source", source},
                 {"description", boundary->description()},
                 {"perimeter", boundary->perimeter()},
                 {"origin", vector_json(boundary->centroid())},
                 {"r_max", boundary->r_max()},
                 {"corner_margin", boundary->corner_margin()},
                 {"corners_allowed", boundary->corners_allowed()}}},
      {"contacts", options.contacts},
      {"mu", mu},
      {"objective", std::string(objective_name(options.objective))},
      {"feasible", result.feasible},
  };
  if (!result.feasible) {
    output["reason"] = result.reason;
    output["proven_impossible"] = result.proven_impossible;
  }
  nlohmann::json layouts = nlohmann::json::array();
  for (std::size_t k = 0; k < result.layouts.size(); ++k) layouts.push_back(layout_json(result.layouts[k], k + 1, options.clamp));
  output["layouts"] = layouts;
  output["distinct_distance"] = options.distinct_distance;
  output["search"] = {{"method", "simulated_annealing"},
                      {"seed", options.seed},
                      {"evaluations", result.evaluations},
                      {"first_closure_evaluation", result.first_closure_evaluation >= 0
                                                       ? nlohmann::json(result.first_closure_evaluation)
                                                       : nlohmann::json()},
                      {"initial_temperature", result.initial_temperature},
                      {"temperature_steps", result.temperature_steps},
                      {"stop_reason", result.stop_reason}};
  if (!arguments.svg.empty()) write_file_atomically(arguments.svg, draw(*boundary, result, arguments.objective));
  std::cout << output.dump(2) << "\n";
  if (!result.feasible) std::cerr << "poinsot: no layout: " << result.reason << "\n";
  return result.feasible ? 0 : 3;
}

const Command_registration registration{
    "", "synth2d",
    "synthesise planar grasp or fixture layouts by simulated annealing (exit 0: layouts found, 3: none, with the reason "
    "in the JSON, 2: bad input)",
    [](CLI::App& command) {
      auto arguments = std::make_shared<Synth2d_arguments>();
      command.add_option("shape", arguments->shape, "part outline: .json polygon, .dxf or .svg");
      command.add_option("--ellipse", arguments->ellipse, "use the ellipse RX,RY centred at the origin instead of a file")
          ->delimiter(',')
          ->expected(2);
      command.add_option("--contacts,-n", arguments->contacts, "number of contacts, 2 to 100 (default 3, or 4 with --fixture)")
          ->check(integer_range<long long>(2, 100));
      command.add_option("--mu", arguments->mu, "Coulomb friction of every contact (default 0.364, alpha = 20 deg)");
      command.add_flag("--fixture", arguments->fixture, "fixture mode: frictionless locators (mu = 0), 4 by default");
      command.add_option("--contact-mu", arguments->contact_mu, "per-contact friction MU0,MU1,... (overrides --mu)")
          ->delimiter(',');
      command.add_option("--clamps", arguments->clamps,
                         "fixture mode: the last K contacts are clamps, the others locators (default 0); the D-optimality "
                         "objective counts the locators")
          ->check(integer_range<long long>(0, 99));
      command.add_option("--objective", arguments->objective,
                         "qg (default), lp, rball, or dopt (fixtures: det(G^T G) of the locators, lever arms / r_max)")
          ->check(CLI::IsMember({"qg", "lp", "rball", "dopt"}));
      command.add_option("--top", arguments->top, "number of distinct layouts to return, 1 to 1000 (default 1)")
          ->check(integer_range<long long>(1, 1000));
      command.add_option("--distinct", arguments->distinct,
                         "least layout distance (largest matched contact gap, in s) between returned layouts (default 0.02)");
      add_seed_option(command, arguments->seed, "random seed, 0 to 2^64-1 (default 1)");
      command.add_option("--svg", arguments->svg, "write a picture of the part and the layouts to this SVG file")->check(non_empty_path());
      command.add_option("--corner-margin", arguments->corner_margin,
                         "arc length around corners where contacts are rejected (default 0.5% of the perimeter)");
      command.add_flag("--allow-corners", arguments->allow_corners, "accept contacts at and near corners");
      command.add_option("--interval", arguments->intervals, "allowed boundary interval BEGIN:END in s for every contact (repeatable)");
      command.add_option("--contact-interval", arguments->contact_intervals,
                         "allowed interval I:BEGIN:END for contact I only (repeatable)");
      command.add_option("--min-arc-spacing", arguments->min_arc_spacing, "least arc length between contacts");
      command.add_option("--min-spacing", arguments->min_spacing, "least Euclidean distance between contacts");
      add_schedule_options(command, arguments->schedule, "");
      return [arguments] { return run_synth2d(*arguments); };
    }};

}  // namespace
}  // namespace poinsot::apps
