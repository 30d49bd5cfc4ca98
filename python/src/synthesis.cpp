/// `poinsot.contacts`, `poinsot.synth2d`, `poinsot.synth3d` and `poinsot.grasp`: the mesh and
/// synthesis commands as functions returning NumPy arrays and dicts. Each makes the library
/// calls of its command (apps/contacts.cpp, apps/synth2d.cpp, apps/synth3d.cpp,
/// apps/grasp.cpp) with the same defaults and the same checks of its arguments (the same
/// one-line messages, raised as `ValueError`), so that the same seed gives the command's
/// answer. The GIL is released while the libraries work.

#include "conversions.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/ellipse_boundary.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/polygon_boundary.h>
#include <poinsot/geometry/ray_scene.h>
#include <poinsot/io/hand_json.h>
#include <poinsot/io/outline.h>
#include <poinsot/synthesis/contact_generation.h>
#include <poinsot/synthesis/hand_planner.h>
#include <poinsot/synthesis/planar_synthesis.h>
#include <poinsot/synthesis/synth3d.h>

#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace poinsot::python {
namespace {

py::array_t<double> points_array(const std::vector<Vector3>& points) {
  py::array_t<double> array({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto view = array.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int j = 0; j < 3; ++j) view(static_cast<py::ssize_t>(i), j) = points[i][j];
  return array;
}

py::array_t<double> vector3_array(const Vector3& v) { return points_array({v})[py::int_(0)].cast<py::array_t<double>>(); }

py::dict mesh_summary(const Loaded_mesh& loaded) {
  py::dict mesh;
  mesh["triangles"] = loaded.mesh.size();
  mesh["closed"] = loaded.report.closed;
  mesh["volume"] = loaded.volume;
  mesh["origin"] = vector3_array(loaded.origin);
  mesh["r_max"] = loaded.r_max;
  mesh["warnings"] = loaded.report.warnings;
  return mesh;
}

Vector3 vector3_argument(const std::vector<double>& values, const char* what) {
  if (values.size() != 3) throw Error(std::string(what) + " needs three numbers");
  return {values[0], values[1], values[2]};
}

// ---- load_mesh --------------------------------------------------------------------------

py::dict load_mesh_arrays(const py::object& mesh, const py::object& faces, double scale, bool self_check) {
  const Loaded_mesh loaded = mesh_argument(mesh, faces, scale, self_check);
  py::array_t<std::int64_t> triangles({static_cast<py::ssize_t>(loaded.mesh.size()), py::ssize_t{3}});
  for (std::size_t i = 0; i < loaded.mesh.size(); ++i)
    for (int j = 0; j < 3; ++j) triangles.mutable_at(static_cast<py::ssize_t>(i), j) = loaded.mesh.triangles[i][j];
  py::dict answer = mesh_summary(loaded);
  answer["vertices"] = points_array(loaded.mesh.vertices);
  answer["faces"] = triangles;
  return answer;
}

// ---- contacts ---------------------------------------------------------------------------

py::dict contacts(const py::object& mesh, const py::object& faces, const std::string& kind, std::size_t count, double mu,
                  std::uint64_t seed, int threads, int edges, const std::string& rank, std::size_t hull_count,
                  double min_spacing, double max_span, const py::object& support_distance,
                  const std::vector<double>& support_normal, double scale, bool self_check) {
  // The checks and options of apps/contacts.cpp.
  Contact_generation_options options;
  if (kind == "three-ray") options.kind = Contact_kind::three_ray;
  else if (kind == "four-ray") options.kind = Contact_kind::four_ray;
  else if (kind == "antipodal") options.kind = Contact_kind::antipodal;
  else throw Error("--kind: '" + kind + "' is not three-ray, four-ray or antipodal");
  if (rank == "q1") options.ranking = Contact_ranking::q1;
  else if (rank == "q2") options.ranking = Contact_ranking::q2;
  else if (rank == "r_ball") options.ranking = Contact_ranking::r_ball;
  else throw Error("--rank: '" + rank + "' is not q1, q2 or r_ball");
  if (!(std::isfinite(mu) && mu >= 0.0)) throw Error("--mu must be finite and >= 0");
  if (edges < 3) throw Error("--edges must be at least 3");
  if (count == 0) throw Error("--count must be positive");
  options.count = count;
  options.mu = mu;
  options.seed = seed;
  options.threads = threads;
  options.cone.edges = edges;
  options.hull_count = hull_count;
  options.min_spacing = min_spacing;
  options.max_span = max_span;
  const Loaded_mesh loaded = mesh_argument(mesh, faces, scale, self_check);
  if (!support_distance.is_none()) {
    options.support = lowest_support_plane(loaded.mesh, vector3_argument(support_normal, "--support-normal"));
    options.min_support_distance = support_distance.cast<double>();
  }
  Contact_generation_result result;
  {
    py::gil_scoped_release release;
    Ray_scene scene;
    const std::uint32_t object = scene.add_mesh(loaded.mesh);
    scene.commit();
    result = Contact_generator(scene, object, loaded.origin, loaded.r_max, options).generate();
  }
  // Candidates best first, as `poinsot contacts` prints them (without --top).
  const auto m = static_cast<py::ssize_t>(result.candidates.size());
  const py::ssize_t k = m > 0 ? static_cast<py::ssize_t>(result.candidates.front().contacts.size()) : 0;
  py::array_t<double> points({m, k, py::ssize_t{3}}), normals({m, k, py::ssize_t{3}});
  py::array_t<std::int64_t> triangles({m, k}), trial(m);
  py::array_t<std::int8_t> closure(m), hull_closure(m);
  py::array_t<double> q1 = nan_array({m}), q2 = nan_array({m}), r_ball = nan_array({m}), volume = nan_array({m});
  auto p = points.mutable_unchecked<3>();
  auto n = normals.mutable_unchecked<3>();
  auto t = triangles.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < m; ++i) {
    const Contact_candidate& candidate = result.candidates[static_cast<std::size_t>(i)];
    for (py::ssize_t c = 0; c < k; ++c) {
      const Contact_3& contact = candidate.contacts[static_cast<std::size_t>(c)];
      for (int j = 0; j < 3; ++j) p(i, c, j) = contact.point[j], n(i, c, j) = contact.normal[j];
      t(i, c) = file_face(loaded, candidate.triangles[static_cast<std::size_t>(c)]);
    }
    trial.mutable_at(i) = static_cast<std::int64_t>(candidate.index);
    closure.mutable_at(i) = closure_code(candidate.fc1.closure);
    auto put = [i](py::array_t<double>& array, const std::optional<double>& value) {
      if (value && std::isfinite(*value)) array.mutable_at(i) = *value;
    };
    put(q1, candidate.fc1.quality.q1);
    if (candidate.fc2) put(q2, candidate.fc2->quality.q2);
    hull_closure.mutable_at(i) = candidate.hull ? closure_code(candidate.hull->closure) : closure_code_bad;
    if (candidate.hull) put(r_ball, candidate.hull->quality.r_ball_l1), put(volume, candidate.hull->quality.volume);
  }
  py::dict answer;
  answer["kind"] = std::string(contact_kind_name(options.kind));
  answer["points"] = points;
  answer["normals"] = normals;
  answer["mu"] = mu;
  answer["triangles"] = triangles;
  answer["trial"] = trial;
  answer["closure"] = closure;
  answer["q1"] = q1;
  answer["q2"] = q2;
  answer["hull_closure"] = hull_closure;
  answer["r_ball_l1"] = r_ball;
  answer["volume"] = volume;
  answer["trials"] = result.trials;
  answer["ray_missed"] = result.ray_missed;
  answer["not_antipodal"] = result.not_antipodal;
  answer["filtered"] = result.filtered;
  answer["force_closure"] = result.force_closure;
  answer["seconds"] = result.seconds;
  answer["mesh"] = mesh_summary(loaded);
  return answer;
}

// ---- synth2d ----------------------------------------------------------------------------

py::dict planar_layout_dict(const Planar_layout& layout, const std::vector<bool>& clamp) {
  const auto n = static_cast<py::ssize_t>(layout.grasp.contacts.size());
  py::array_t<double> points({n, py::ssize_t{2}}), normals({n, py::ssize_t{2}}), mu(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const Contact_2& c = layout.grasp.contacts[static_cast<std::size_t>(i)];
    points.mutable_at(i, 0) = c.point.x(), points.mutable_at(i, 1) = c.point.y();
    normals.mutable_at(i, 0) = c.normal.x(), normals.mutable_at(i, 1) = c.normal.y();
    mu.mutable_at(i) = c.mu;
  }
  py::dict qualities;
  auto put = [&](const char* key, const std::optional<double>& value) {
    if (value && std::isfinite(*value)) qualities[key] = *value;
  };
  put("q_g", layout.geometric.quality.q_g);
  put("lp_mean", layout.lp.quality.lp_mean);
  put("r_ball_l1", layout.hull.quality.r_ball_l1);
  put("r_ball_linf", layout.hull.quality.r_ball_linf);
  put("volume", layout.hull.quality.volume);
  py::dict methods;
  for (const Verdict* v : {&layout.geometric, &layout.lp, &layout.hull, &layout.ray_shooting})
    methods[py::str(std::string(method_name(v->method)))] = std::string(closure_name(v->closure));
  py::dict result;
  result["s"] = layout.s;
  result["points"] = points;
  result["normals"] = normals;
  result["mu"] = mu;
  result["objective"] = layout.objective;
  result["closure"] = std::string(closure_name(layout.geometric.closure));
  result["qualities"] = qualities;
  result["methods"] = methods;
  if (!clamp.empty()) {
    std::vector<std::string> roles;
    for (bool is_clamp : clamp) roles.push_back(is_clamp ? "clamp" : "locator");
    result["roles"] = roles;
  }
  return result;
}

py::dict synth2d(const py::object& shape, const py::object& ellipse, int contacts, double mu, bool fixture, int clamps,
                 const std::vector<double>& contact_mu, const std::string& objective, int top, double distinct,
                 std::uint64_t seed, const py::object& corner_margin, bool allow_corners, int steps, int moves,
                 double cooling, int stagnation) {
  // The checks and options of apps/synth2d.cpp.
  Boundary_options boundary_options;
  if (!corner_margin.is_none()) boundary_options.corner_margin = corner_margin.cast<double>();
  boundary_options.allow_corners = allow_corners;
  std::unique_ptr<Planar_boundary> boundary;
  if (!ellipse.is_none()) {
    if (!shape.is_none()) throw Error("give either a SHAPE file or --ellipse, not both");
    const std::vector<double> radii = ellipse.cast<std::vector<double>>();
    if (radii.size() != 2) throw Error("--ellipse takes RX,RY");
    boundary = std::make_unique<Ellipse_boundary>(radii[0], radii[1], Vector2::Zero(), boundary_options);
  } else if (shape.is_none()) {
    throw Error("give a SHAPE file (.json, .dxf, .svg) or --ellipse RX,RY");
  } else if (py::isinstance<py::str>(shape) || py::hasattr(shape, "__fspath__")) {
    boundary = read_boundary(py::str(py::module_::import("os").attr("fspath")(shape)), boundary_options);
  } else {
    const Double_array vertices = Double_array::ensure(shape);
    if (!vertices || vertices.ndim() != 2 || vertices.shape(1) != 2)
      throw Error("shape: give a file path or polygon vertices of shape (M, 2)");
    std::vector<Vector2> outline;
    for (py::ssize_t i = 0; i < vertices.shape(0); ++i) outline.emplace_back(vertices.at(i, 0), vertices.at(i, 1));
    boundary = std::make_unique<Polygon_boundary>(Polygon_2(std::move(outline)), boundary_options);
  }
  if (contacts != 0 && (contacts < 2 || contacts > 100)) throw Error("--contacts: " + std::to_string(contacts) + " is not in 2..100");
  if (top < 1 || top > 1000) throw Error("--top: " + std::to_string(top) + " is not in 1..1000");
  Planar_synthesis_options options;
  options.contacts = contacts > 0 ? contacts : (fixture ? 4 : 3);
  options.mu = fixture ? 0.0 : mu;
  options.contact_mu = contact_mu;
  options.objective = parse_planar_objective(objective);
  if (options.objective == Planar_objective::d_optimality && !fixture)
    throw Error("--objective dopt: the D-optimality of a locating matrix needs --fixture");
  if (clamps > 0 && !fixture) throw Error("--clamps: clamps are fixture roles, give --fixture");
  if (clamps >= options.contacts)
    throw Error("--clamps: " + std::to_string(clamps) + " clamps leave no locator among " + std::to_string(options.contacts) +
                " contacts");
  if (fixture) {
    options.clamp.assign(static_cast<std::size_t>(options.contacts), false);
    for (int i = options.contacts - clamps; i < options.contacts; ++i) options.clamp[static_cast<std::size_t>(i)] = true;
  }
  options.top = top;
  options.distinct_distance = distinct;
  options.seed = seed;
  options.schedule.temperature_steps = steps;
  options.schedule.moves_per_step = moves;
  options.schedule.cooling = cooling;
  options.schedule.stagnation_steps = stagnation;
  Planar_synthesis_result result;
  {
    py::gil_scoped_release release;
    result = synthesise_planar(*boundary, options);
  }
  py::dict answer;
  answer["feasible"] = result.feasible;
  answer["reason"] = result.reason;
  answer["proven_impossible"] = result.proven_impossible;
  answer["objective"] = std::string(objective_name(options.objective));
  answer["origin"] = std::vector<double>{boundary->centroid().x(), boundary->centroid().y()};  // o of every layout
  answer["r_max"] = boundary->r_max();
  py::list layouts;
  for (const Planar_layout& layout : result.layouts) layouts.append(planar_layout_dict(layout, options.clamp));
  answer["layouts"] = layouts;
  answer["evaluations"] = result.evaluations;
  const std::vector<Vector2> outline = boundary->outline();
  py::array_t<double> outline_array({static_cast<py::ssize_t>(outline.size()), py::ssize_t{2}});
  for (std::size_t i = 0; i < outline.size(); ++i)
    outline_array.mutable_at(static_cast<py::ssize_t>(i), 0) = outline[i].x(),
    outline_array.mutable_at(static_cast<py::ssize_t>(i), 1) = outline[i].y();
  answer["outline"] = outline_array;
  return answer;
}

// ---- synth3d ----------------------------------------------------------------------------

py::dict spatial_layout_dict(const Spatial_layout& layout, const Loaded_mesh& loaded) {
  std::vector<Vector3> points, normals;
  std::vector<std::string> roles;
  std::vector<std::int64_t> triangles, mesh_triangles;
  for (const Layout_contact& contact : layout.contacts) {
    points.push_back(contact.location.point);
    normals.push_back(contact.location.normal);
    roles.emplace_back(contact_role_name(contact.role));
    triangles.push_back(file_face(loaded, contact.location.where.triangle));
    mesh_triangles.push_back(contact.location.where.triangle);
  }
  py::dict result;
  result["points"] = points_array(points);
  result["normals"] = points_array(normals);
  result["roles"] = roles;
  result["triangles"] = triangles;  // the file's faces
  result["mesh_triangles"] = mesh_triangles;  // of the repaired mesh
  result["objective"] = layout.objective;
  result["closure"] = std::string(closure_name(layout.fc1.closure));
  py::dict qualities;
  auto put = [&](const char* key, const std::optional<double>& value) {
    if (value && std::isfinite(*value)) qualities[key] = *value;
  };
  put("q1", layout.fc1.quality.q1);
  put("q2", layout.fc2.quality.q2);
  put("r_ball_l1", layout.hull.quality.r_ball_l1);
  put("volume", layout.hull.quality.volume);
  if (layout.locating) qualities["det_gtg"] = layout.locating->det_gtg;
  result["qualities"] = qualities;
  return result;
}

py::dict synth3d(const py::object& mesh, const py::object& faces, int contacts, double mu, const py::object& soft,
                 bool fixture, const py::object& clamps, const std::string& objective, int edges, int top, double distinct,
                 std::uint64_t seed, int threads, int chains, int steps, int moves, double cooling, int stagnation,
                 long long max_evaluations, double min_spacing, const std::string& normals_name, double scale,
                 bool self_check) {
  // The checks and options of apps/synth3d.cpp.
  std::optional<double> torsion;
  if (!soft.is_none()) torsion = soft.cast<double>();
  if (torsion && !(std::isfinite(*torsion) && *torsion > 0.0)) throw Error("--soft: the torsion GAMMA must be > 0");
  if (torsion && fixture) throw Error("--soft and --fixture exclude each other (fixture contacts are frictionless)");
  if (!clamps.is_none() && !fixture) throw Error("--clamps needs --fixture");
  if (!(std::isfinite(min_spacing) && min_spacing >= 0.0)) throw Error("--min-spacing must be finite and >= 0");
  if (!(std::isfinite(distinct) && distinct >= 0.0)) throw Error("--distinct must be finite and >= 0");
  if (!(cooling > 0.0 && cooling < 1.0)) throw Error("--cooling must be in (0, 1)");
  Spatial_synthesis_options options;
  options.fixture = fixture;
  options.contacts = contacts > 0 ? contacts : (fixture ? 7 : 4);
  options.mu = fixture ? 0.0 : mu;
  if (torsion) {
    options.model = Contact_model::soft;
    options.torsion = *torsion;
  }
  options.clamps = clamps.is_none() ? (fixture && options.contacts >= 7 ? 1 : 0) : clamps.cast<int>();
  options.objective = parse_spatial_objective(objective.empty() ? (fixture ? "dopt" : "q1") : objective);
  if (options.objective == Spatial_objective::d_optimal && !fixture)
    throw Error("--objective dopt (D-optimal locating matrix) needs --fixture");
  const Surface_normals normals = normals_name == "flat" ? Surface_normals::flat
                                  : normals_name == "interpolated"
                                      ? Surface_normals::interpolated
                                      : throw Error("--normals: '" + normals_name + "' is not flat or interpolated");
  options.cone.edges = edges;
  options.top = top;
  options.distinct_distance = distinct;
  options.seed = seed;
  options.threads = threads;
  options.chains = chains;
  options.schedule.temperature_steps = steps;
  options.schedule.moves_per_step = moves;
  options.schedule.cooling = cooling;
  options.schedule.stagnation_steps = stagnation;
  options.schedule.max_evaluations = max_evaluations;
  options.constraints.min_spacing = min_spacing;
  const Loaded_mesh loaded = mesh_argument(mesh, faces, scale, self_check);
  Spatial_synthesis_result result;
  {
    py::gil_scoped_release release;
    const Mesh_surface surface(loaded.mesh, normals);
    result = synthesise_spatial(surface, loaded.origin, loaded.r_max, options);
  }
  py::dict answer;
  answer["feasible"] = result.feasible;
  answer["reason"] = result.reason;
  answer["proven_impossible"] = result.proven_impossible;
  answer["objective"] = std::string(objective_name(options.objective));
  py::list layouts;
  for (const Spatial_layout& layout : result.layouts) layouts.append(spatial_layout_dict(layout, loaded));
  answer["layouts"] = layouts;
  answer["evaluations"] = result.evaluations;
  answer["warnings"] = result.warnings;
  answer["mesh"] = mesh_summary(loaded);
  return answer;
}

// ---- grasp ------------------------------------------------------------------------------

py::dict grasp(const py::object& mesh, const std::string& hand_name, const py::object& faces, int postures, int top,
               std::uint64_t seed, int threads, const py::object& mu, const std::string& objective,
               const std::string& units, const std::string& closing, const py::object& table, bool self_check) {
  // The checks and options of apps/grasp.cpp.
  double scale = 1.0;
  if (units == "cm") scale = 10.0;
  else if (units == "m") scale = 1000.0;
  else if (units != "mm") throw Error("--units: '" + units + "' is not mm, cm or m");
  if (top < 1) throw Error("--top must be at least 1");
  if (postures < 0) throw Error("--postures must be positive");
  Hand_planner_options options;
  if (!mu.is_none()) options.mu = mu.cast<double>();
  if (options.mu && !(std::isfinite(*options.mu) && *options.mu >= 0.0)) throw Error("--mu must be finite and >= 0");
  if (objective == "q1") options.objective = Grasp_objective::q1;
  else if (objective == "rball") options.objective = Grasp_objective::r_ball;
  else throw Error("--objective: '" + objective + "' is not q1 or rball");
  if (closing == "rays") options.closing.method = Closing_method::rays;
  else if (closing == "advancement") options.closing.method = Closing_method::conservative_advancement;
  else throw Error("--closing: '" + closing + "' is not rays or advancement");
  const Hand hand = hand_by_name_or_file(hand_name);
  const Loaded_mesh object = mesh_argument(mesh, faces, scale, self_check);
  std::optional<double> table_z;
  if (!table.is_none()) {
    if (py::isinstance<py::str>(table)) {
      if (table.cast<std::string>() != "lowest") throw Error("--table: '" + table.cast<std::string>() + "' is not a number or 'lowest'");
      table_z = bounding_box(object.mesh).min.z();
    } else {
      const double z = table.cast<double>();
      if (!std::isfinite(z)) throw Error("--table: '" + py::str(table).cast<std::string>() + "' is not a number or 'lowest'");
      table_z = z * scale;
    }
  }
  options.postures = postures;
  options.top = top;
  options.seed = seed;
  options.threads = threads;
  options.frame.centre = object.origin;
  options.frame.r_max = object.r_max;
  Hand_planner_result result;
  {
    py::gil_scoped_release release;
    const Grasp_scene scene(object.mesh, {}, table_z);
    result = plan_hand_grasps(hand, scene, options);
  }
  py::list grasps;
  for (const Planned_grasp& planned : result.grasps) {
    std::vector<Vector3> points, normals;
    for (const Contact_3& c : planned.grasp.contacts) points.push_back(c.point), normals.push_back(c.normal);
    py::dict dofs, joints;
    for (std::size_t d = 0; d < hand.dofs.size(); ++d) dofs[py::str(hand.dofs[d].name)] = planned.hand.dofs[d];
    for (std::size_t j = 0; j < hand.joints.size(); ++j) joints[py::str(hand.joints[j].name)] = planned.hand.joints[j];
    py::array_t<double> palm({py::ssize_t{4}, py::ssize_t{4}});
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) palm.mutable_at(r, c) = planned.hand.palm.matrix()(r, c);
    py::dict entry;
    entry["closure"] = std::string(closure_name(planned.fc1.closure));
    entry["exact"] = planned.fc1.exact;
    py::dict quality;
    if (planned.fc1.quality.q1) quality["q1"] = *planned.fc1.quality.q1;
    if (planned.hull.quality.r_ball_l1) quality["r_ball_l1"] = *planned.hull.quality.r_ball_l1;
    entry["quality"] = quality;
    entry["points"] = points_array(points);
    entry["normals"] = points_array(normals);
    entry["mu"] = planned.grasp.contacts.empty() ? 0.0 : planned.grasp.contacts.front().mu;
    entry["cone_edges"] = planned.cone_edges;
    entry["palm"] = palm;
    entry["dofs"] = dofs;
    entry["joints"] = joints;
    grasps.append(entry);
  }
  const Hand_planner_summary& s = result.summary;
  py::dict summary;
  summary["postures"] = s.postures;
  summary["scored"] = s.scored;
  summary["force_closure"] = s.force_closure;
  summary["fc_postures"] = s.fc_postures;
  summary["seconds"] = s.seconds;
  py::dict answer;
  answer["hand"] = hand.name;
  answer["origin"] = vector3_array(object.origin);
  answer["r_max"] = object.r_max;
  answer["summary"] = summary;
  answer["grasps"] = grasps;
  return answer;
}

}  // namespace

void register_synthesis(py::module_& module) {
  using namespace pybind11::literals;
  const double infinity = std::numeric_limits<double>::infinity();
  module.def("load_mesh", &load_mesh_arrays, "mesh"_a, "faces"_a = py::none(), "scale"_a = 1.0, "self_check"_a = true,
             R"(The mesh as poinsot uses it (loaded by assimp, welded, oriented outward): "vertices" [V, 3],
"faces" [F, 3], "closed", "volume", "origin", "r_max", "warnings".)");
  module.def("contacts", &contacts, "mesh"_a, "faces"_a = py::none(), "kind"_a = "three-ray", "count"_a = 1000,
             "mu"_a = 0.5, "seed"_a = 1, "threads"_a = 0, "edges"_a = 12, "rank"_a = "q1", "hull_count"_a = 10,
             "min_spacing"_a = 0.0, "max_span"_a = infinity, "support_distance"_a = py::none(),
             "support_normal"_a = std::vector<double>{0.0, 0.0, 1.0}, "scale"_a = 1.0, "self_check"_a = true,
             R"(Contact candidates on a mesh (`poinsot contacts`): mesh a file path, or vertices[V, 3] with
faces[F, 3]; kind three-ray, four-ray or antipodal. Returns the evaluated candidates best first:
"points" and "normals" [M, k, 3], "triangles" [M, k] (the file's faces), "trial", "closure"
(codes), "q1", "q2", "hull_closure" (BAD: not measured), "r_ball_l1", "volume" (NaN: not
measured), and the counts and mesh summary.)");
  module.def("synth2d", &synth2d, "shape"_a = py::none(), "ellipse"_a = py::none(), "contacts"_a = 0, "mu"_a = 0.364,
             "fixture"_a = false, "clamps"_a = 0, "contact_mu"_a = std::vector<double>{}, "objective"_a = "qg",
             "top"_a = 1, "distinct"_a = 0.02, "seed"_a = 1, "corner_margin"_a = py::none(), "allow_corners"_a = false,
             "steps"_a = 150, "moves"_a = 0, "cooling"_a = 0.95, "stagnation"_a = Annealing_schedule{}.stagnation_steps,
             R"(Planar grasp or fixture synthesis (`poinsot synth2d`): shape a .json/.dxf/.svg path or polygon
vertices[M, 2], or ellipse=(rx, ry). Returns "feasible", "reason", "layouts" (best first: "s",
"points", "normals", "mu", "objective", "closure", "qualities", "methods").)");
  module.def("synth3d", &synth3d, "mesh"_a, "faces"_a = py::none(), "contacts"_a = 0, "mu"_a = 0.5, "soft"_a = py::none(),
             "fixture"_a = false, "clamps"_a = py::none(), "objective"_a = "", "edges"_a = 12, "top"_a = 1,
             "distinct"_a = 0.0, "seed"_a = 1, "threads"_a = 0, "chains"_a = 4,
             "steps"_a = Annealing_schedule{}.temperature_steps, "moves"_a = 0, "cooling"_a = 0.95,
             "stagnation"_a = Annealing_schedule{}.stagnation_steps, "max_evaluations"_a = 0LL, "min_spacing"_a = 0.0,
             "normals"_a = "flat", "scale"_a = 1.0, "self_check"_a = true,
             R"(Spatial grasp or fixture synthesis on a mesh (`poinsot synth3d`). Returns "feasible", "reason",
"layouts" (best first: "points", "normals", "roles", "triangles", "objective", "closure",
"qualities").)");
  module.def("grasp", &grasp, "mesh"_a, "hand"_a = "barrett", "faces"_a = py::none(), "postures"_a = 0, "top"_a = 5,
             "seed"_a = 1, "threads"_a = 0, "mu"_a = py::none(), "objective"_a = "q1", "units"_a = "mm",
             "closing"_a = "rays", "table"_a = py::none(), "self_check"_a = true,
             R"(Robot-hand grasps on a mesh (`poinsot grasp`): hand a built-in name or a hand file. Returns
"grasps" (best first: "closure", "quality", "points", "normals", "palm" 4x4, "dofs", "joints")
and "summary".)");
}

}  // namespace poinsot::python
