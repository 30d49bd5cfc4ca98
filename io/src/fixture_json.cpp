/// \file fixture_json.cpp
/// Fixture layout files and reports (fixture_json.h; SPEC 11).

#include "json_reading.h"

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/number_text.h>
#include <poinsot/io/fixture_json.h>

#include <iostream>
#include <iterator>
#include <sstream>

namespace poinsot {

using namespace json_reading;

namespace {

template <int D>
using Vector = Eigen::Matrix<double, D, 1>;

template <int D>
Vector<D> default_acceleration() {
  Vector<D> g = Vector<D>::Zero();
  g[D - 1] = -9.81;
  return g;
}

double read_non_negative(const Json& value, const Location& where, const std::string& what) {
  const double number = read_number(value, where);
  if (number < 0.0) where.fail(what + " must be >= 0, got " + value.dump());
  return number;
}

void require_frictionless(const Json& object, const Location& where) {
  if (const Json* mu = optional_field(object, "mu"))
    if (read_number(*mu, where.field("mu")) != 0.0)
      where.field("mu").fail("fixture contacts are frictionless: mu must be 0, got " + mu->dump());
}

template <int D>
Fixture_load<D> read_load(const Json& entry, const Vector<D>& origin, const Location& at) {
  require_object(entry, "a load object", at);
  reject_unknown_fields(entry, {"name", "force", "point", "torque", "comment"}, at);
  Fixture_load<D> load;
  if (const Json* name = optional_field(entry, "name")) load.name = read_string(*name, at.field("name"));
  load.force = read_vector<D>(require(entry, "force", at), at.field("force"));
  load.point = origin;
  if (const Json* point = optional_field(entry, "point")) load.point = read_vector<D>(*point, at.field("point"));
  if (const Json* torque = optional_field(entry, "torque")) {
    if constexpr (D == 2) load.torque[0] = read_number(*torque, at.field("torque"));
    else load.torque = read_vector<3>(*torque, at.field("torque"));
  }
  return load;
}

/// returns `a + b` as one load: the sum of the forces through `a.point`, with the moment of
/// `b`'s force about it added to the torque.
template <int D>
Fixture_load<D> combined(const Fixture_load<D>& a, const Fixture_load<D>& b) {
  Fixture_load<D> sum = a;
  sum.name = (a.name.empty() ? std::string("load") : a.name) + " + " + b.name;
  sum.force = a.force + b.force;
  const Vector<D> r = b.point - a.point;
  if constexpr (D == 2) sum.torque[0] += b.torque[0] + r.x() * b.force.y() - r.y() * b.force.x();
  else sum.torque += b.torque + r.cross(b.force);
  return sum;
}

/// reads `loads` and `gravity` of `object` (a layout or a load file) into the loads to resist.
template <int D>
std::vector<Fixture_load<D>> read_load_set(const Json& object, const Vector<D>& origin, const Vector<D>& centre_of_mass,
                                           const Location& top) {
  std::vector<Fixture_load<D>> machining;
  if (const Json* loads = optional_field(object, "loads")) {
    require_array(*loads, "an array of loads", top.field("loads"));
    for (std::size_t i = 0; i < loads->size(); ++i) machining.push_back(read_load<D>((*loads)[i], origin, top.field("loads").index(i)));
  }
  const Json* gravity = optional_field(object, "gravity");
  if (!gravity) return machining;
  const Location where = top.field("gravity");
  require_object(*gravity, "a gravity object", where);
  reject_unknown_fields(*gravity, {"mass", "centre_of_mass", "acceleration"}, where);
  const double mass = read_non_negative(require(*gravity, "mass", where), where.field("mass"), "mass");
  Vector<D> com = centre_of_mass;
  if (const Json* value = optional_field(*gravity, "centre_of_mass")) com = read_vector<D>(*value, where.field("centre_of_mass"));
  Vector<D> acceleration = default_acceleration<D>();
  if (const Json* value = optional_field(*gravity, "acceleration"))
    acceleration = read_vector<D>(*value, where.field("acceleration"));
  const Fixture_load<D> weight = gravity_load<D>(mass, com, acceleration);
  std::vector<Fixture_load<D>> loads;
  for (const Fixture_load<D>& load : machining) loads.push_back(combined<D>(load, weight));
  loads.push_back(weight);
  return loads;
}

template <int D>
Fixture_spec<D> read_spec(const Json& problem, const Location& top, std::optional<Polygon_2>& polygon) {
  Fixture_spec<D> spec;
  const Json& contacts = require(problem, "contacts", top);
  require_array(contacts, "an array of contacts", top.field("contacts"));
  if (contacts.empty()) top.field("contacts").fail("a layout needs at least one contact");
  Vector<D> centroid = Vector<D>::Zero();
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Location at = top.field("contacts").index(i);
    const Json& entry = contacts[i];
    require_object(entry, "a contact object", at);
    reject_unknown_fields(entry, {"point", "normal", "role", "mu", "name"}, at);
    require_frictionless(entry, at);
    Fixture_contact<D> contact;
    contact.point = read_vector<D>(require(entry, "point", at), at.field("point"));
    contact.normal = read_vector<D>(require(entry, "normal", at), at.field("normal"));
    if ((contact.normal.array() == 0.0).all()) at.field("normal").fail("normal is zero");
    if (const Json* role = optional_field(entry, "role")) {
      if (!role->is_string() || (*role != "locator" && *role != "clamp"))
        at.field("role").fail("expected \"locator\" or \"clamp\", got " + role->dump());
      contact.role = *role == "clamp" ? Fixture_role::clamp : Fixture_role::locator;
    }
    if (polygon) {
      const double distance = polygon->distance_to_boundary(contact.point.template head<2>());
      if (distance > 1e-9 * polygon->size_scale())
        at.field("point").fail("the point is off the polygon boundary (distance " + short_number(distance) + ")");
    }
    centroid += contact.point / static_cast<double>(contacts.size());
    spec.layout.contacts.push_back(contact);
  }
  if (!centroid.allFinite()) top.field("contacts").fail("the contacts' centroid overflows");
  Vector<D> origin = centroid;
  if constexpr (D == 2)
    if (polygon) origin = polygon->centroid();
  if (const Json* value = optional_field(problem, "origin")) origin = read_vector<D>(*value, top.field("origin"));
  spec.layout.origin = origin;
  if (std::none_of(spec.layout.contacts.begin(), spec.layout.contacts.end(),
                   [](const Fixture_contact<D>& c) { return c.role == Fixture_role::locator; }))
    top.field("contacts").fail("the layout has no locator (every contact is a clamp)");
  spec.loads = read_load_set<D>(problem, origin, origin, top);
  if (const Json* limits = optional_field(problem, "limits")) {
    const Location where = top.field("limits");
    require_object(*limits, "a limits object", where);
    reject_unknown_fields(*limits, {"clamp_force", "locator_reaction"}, where);
    if (const Json* value = optional_field(*limits, "clamp_force"))
      spec.limits.clamp_force = read_non_negative(*value, where.field("clamp_force"), "clamp_force");
    if (const Json* value = optional_field(*limits, "locator_reaction"))
      spec.limits.locator_reaction = read_non_negative(*value, where.field("locator_reaction"), "locator_reaction");
  }
  return spec;
}

Fixture_problem read_layout(const Json_document& document) {
  const Json& problem = document.value;
  const Location top(document.prefix, "");
  require_object(problem, "a fixture layout object", top);
  Fixture_problem result;
  result.line = document.line;
  const Json& dimension = require(problem, "dimension", top);
  if (!dimension.is_number() || (dimension != 2 && dimension != 3))
    top.field("dimension").fail("expected 2 or 3, got " + dimension.dump());
  const bool planar = dimension == 2;
  if (planar)
    reject_unknown_fields(problem, {"dimension", "name", "comment", "origin", "mu", "object", "contacts", "loads", "gravity", "limits"}, top);
  else
    reject_unknown_fields(problem, {"dimension", "name", "comment", "origin", "mu", "contacts", "loads", "gravity", "limits"}, top);
  if (const Json* name = optional_field(problem, "name")) result.name = read_string(*name, top.field("name"));
  require_frictionless(problem, top);
  if (planar) {
    if (const Json* object = optional_field(problem, "object")) {
      const Location where = top.field("object");
      require_object(*object, "an object with a \"polygon\"", where);
      reject_unknown_fields(*object, {"polygon"}, where);
      const Json& vertices_json = require(*object, "polygon", where);
      require_array(vertices_json, "an array of [x, y] vertices", where.field("polygon"));
      std::vector<Vector2> vertices;
      for (std::size_t i = 0; i < vertices_json.size(); ++i)
        vertices.push_back(read_vector<2>(vertices_json[i], where.field("polygon").index(i)));
      try {
        result.polygon.emplace(std::move(vertices));
      } catch (const Error& error) {
        where.field("polygon").fail(error.what());
      }
    }
    result.content = read_spec<2>(problem, top, result.polygon);
  } else {
    result.content = read_spec<3>(problem, top, result.polygon);
  }
  return result;
}

// --- the report ---

template <int D>
Json point_json(const Eigen::Vector3d& p) {
  Json array = Json::array();
  for (int k = 0; k < D; ++k) array.push_back(p[k]);
  return array;
}

Json vector_json(const Eigen::VectorXd& v) {
  Json array = Json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) array.push_back(v[k]);
  return array;
}

std::string coordinates(const Eigen::Vector3d& p, int dimension) {
  std::string text = "(" + short_number(p.x()) + ", " + short_number(p.y());
  if (dimension == 3) text += ", " + short_number(p.z());
  return text + ")";
}

std::string describe(const Part_motion& motion, int dimension) {
  switch (motion.kind) {
    case Part_motion::Kind::translation: return "slide along " + coordinates(motion.direction, dimension);
    case Part_motion::Kind::rotation:
      if (dimension == 2)
        return std::string(motion.direction.z() > 0 ? "rotate counterclockwise" : "rotate clockwise") + " about " +
               coordinates(motion.point, 2);
      return "rotate about the axis through " + coordinates(motion.point, 3) + " along " + coordinates(motion.direction, 3);
    case Part_motion::Kind::screw:
      return "screw about the axis through " + coordinates(motion.point, 3) + " along " + coordinates(motion.direction, 3) +
             " (pitch " + short_number(motion.pitch) + " per radian)";
  }
  return {};
}

Json motion_json(const Part_motion& motion, int dimension) {
  Json json;
  json["kind"] = motion_kind_name(motion.kind);
  if (dimension == 2 && motion.kind != Part_motion::Kind::translation) json["direction"] = point_json<3>(motion.direction);
  else json["direction"] = dimension == 2 ? point_json<2>(motion.direction) : point_json<3>(motion.direction);
  json["point"] = dimension == 2 ? point_json<2>(motion.point) : point_json<3>(motion.point);
  if (motion.kind == Part_motion::Kind::screw) json["pitch"] = motion.pitch;
  json["twist"] = vector_json(motion.twist);
  json["description"] = describe(motion, dimension);
  return json;
}

template <int D>
Json grasp_problem_json(const Fixture_problem& problem, const Fixture_spec<D>& spec) {
  Json json;
  json["dimension"] = D;
  if (!problem.name.empty()) json["name"] = problem.name;
  json["mu"] = 0;
  json["origin"] = vector_json(spec.layout.origin);
  if constexpr (D == 2)
    if (problem.polygon) {
      Json polygon = Json::array();
      for (const Vector2& v : problem.polygon->vertices()) polygon.push_back({v.x(), v.y()});
      json["object"] = {{"polygon", polygon}};
    }
  Json contacts = Json::array();
  for (const Fixture_contact<D>& c : spec.layout.contacts)
    contacts.push_back({{"point", vector_json(c.point)}, {"normal", vector_json(c.normal)}});
  json["contacts"] = contacts;
  return json;
}

template <int D>
Json report_json(const Fixture_problem& problem, const Fixture_spec<D>& spec, const Fixture_report& report) {
  const Locating_analysis& a = report.analysis;
  Json json;
  if (!problem.name.empty()) json["name"] = problem.name;
  json["line"] = problem.line;
  json["dimension"] = D;
  json["locators"] = a.locator_count;
  json["clamps"] = a.clamp_count;
  json["rank"] = a.rank;
  json["deterministic"] = a.deterministic;
  Json free = Json::array();
  for (const Part_motion& motion : a.free_motions) free.push_back(motion_json(motion, D));
  json["free_motions"] = free;
  json["form_closure"] = a.form_closure;
  json["closure"] = a.form_closure ? "form_closure" : a.marginal ? "marginal" : "not_in_equilibrium";
  if (!a.datums.empty()) {
    json["layout"] = D == 2 ? "2-1" : "3-2-1";
    Json datums = Json::array();
    for (const Datum& d : a.datums)
      datums.push_back({{"name", d.name}, {"locators", d.locators}, {"normal", D == 2 ? point_json<2>(d.normal) : point_json<3>(d.normal)},
                        {"explanation", d.explanation}});
    json["datums"] = datums;
  }
  json["unloading_motion"] = a.unloading_motion ? motion_json(*a.unloading_motion, D) : Json(nullptr);
  if (report.accuracy) {
    const Locating_accuracy& acc = *report.accuracy;
    Json accuracy;
    accuracy["tolerance"] = acc.tolerance;
    accuracy["d_optimality"] = acc.d_optimality;
    accuracy["condition_number"] = acc.condition_number;
    accuracy["worst_translation"] = acc.worst_translation;
    accuracy["worst_rotation"] = acc.worst_rotation;
    accuracy["worst_components"] = vector_json(acc.worst_components);
    accuracy["locator_shares"] = acc.locator_shares;
    accuracy["dominant_locator"] = acc.dominant_locator;
    Json sensitivity = Json::array();
    for (Eigen::Index i = 0; i < acc.sensitivity.rows(); ++i) sensitivity.push_back(vector_json(acc.sensitivity.row(i).transpose()));
    accuracy["sensitivity"] = sensitivity;
    Json datum_points = Json::array();
    for (const Datum_point_error& e : acc.datum_points) {
      datum_points.push_back({{"point", D == 2 ? point_json<2>(e.point) : point_json<3>(e.point)},
                              {"worst", e.worst},
                              {"worst_components", D == 2 ? point_json<2>(e.worst_components) : point_json<3>(e.worst_components)},
                              {"locator_shares", e.locator_shares},
                              {"dominant_locator", e.dominant_locator}});
    }
    accuracy["datum_points"] = datum_points;
    accuracy["exact"] = acc.exact;
    json["accuracy"] = accuracy;
  } else {
    json["accuracy"] = nullptr;
    if (!report.accuracy_note.empty()) json["accuracy_note"] = report.accuracy_note;
  }
  const Clamp_plan& plan = report.clamp;
  Json clamp;
  clamp["feasible"] = plan.feasible;
  clamp["loads"] = report.load_names;
  if (plan.feasible) {
    clamp["forces"] = plan.forces;
    clamp["total_force"] = plan.total_force;
    clamp["reactions"] = plan.reactions;
  } else {
    clamp["forces"] = nullptr;
    clamp["reactions"] = nullptr;
    if (plan.unresisted_load) clamp["unresisted_load"] = *plan.unresisted_load;
    if (plan.escape_motion) clamp["escape_motion"] = motion_json(*plan.escape_motion, D);
    clamp["reason"] = plan.reason;
  }
  json["clamp"] = clamp;
  json["problem"] = grasp_problem_json<D>(problem, spec);
  return json;
}

}  // namespace

std::vector<Fixture_problem> parse_fixture_layouts(std::string_view text, const std::string& source) {
  std::vector<Fixture_problem> problems;
  for (const Json_document& document : json_documents(text, source, "no fixture layout")) problems.push_back(read_layout(document));
  return problems;
}

std::vector<Fixture_problem> read_fixture_layouts(const std::string& path) {
  if (path == "-") {
    std::string text(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>{});
    if (std::cin.bad()) throw Error("<stdin>: cannot read");
    return parse_fixture_layouts(text, "<stdin>");
  }
  return parse_fixture_layouts(read_text_file(path, "a fixture layout file"), path);
}

template <int D>
std::vector<Fixture_load<D>> read_fixture_loads(const std::string& path, const Eigen::Matrix<double, D, 1>& centre_of_mass) {
  const std::vector<Json_document> documents = json_documents(read_text_file(path, "a load file"), path, "no loads");
  if (documents.size() != 1) throw Error(path + ": a load file holds one JSON object, got " + std::to_string(documents.size()));
  const Location top(documents.front().prefix, "");
  require_object(documents.front().value, "a load object with \"loads\" and/or \"gravity\"", top);
  reject_unknown_fields(documents.front().value, {"loads", "gravity", "comment"}, top);
  return read_load_set<D>(documents.front().value, centre_of_mass, centre_of_mass, top);
}

template std::vector<Fixture_load<2>> read_fixture_loads<2>(const std::string&, const Eigen::Matrix<double, 2, 1>&);
template std::vector<Fixture_load<3>> read_fixture_loads<3>(const std::string&, const Eigen::Matrix<double, 3, 1>&);

std::string fixture_report_json(const Fixture_problem& problem, const Fixture_report& report) {
  if (const auto* planar = std::get_if<Fixture_spec<2>>(&problem.content)) return report_json<2>(problem, *planar, report).dump();
  return report_json<3>(problem, std::get<Fixture_spec<3>>(problem.content), report).dump();
}

}  // namespace poinsot
