#include "json_reading.h"

#include <poinsot/geometry/error.h>
#include <poinsot/io/grasp_json.h>

#include <cmath>
#include <iostream>
#include <iterator>
#include <sstream>

namespace poinsot {

using namespace json_reading;

namespace {

double read_mu(const Json& value, const Location& where) {
  const double mu = read_number(value, where);
  if (mu < 0.0) where.fail("mu must be >= 0, got " + value.dump());
  return mu;
}

template <int dimension, class Contact>
std::vector<Contact> read_contacts(const Json& problem, std::optional<double> mu, const Location& top) {
  const Location where = top.field("contacts");
  const Json& contacts = require(problem, "contacts", top);
  if (!contacts.is_array()) where.fail("expected an array of contacts, got " + type_name(contacts));
  if (contacts.size() < 2) where.fail("a grasp needs at least 2 contacts, got " + std::to_string(contacts.size()));
  std::vector<Contact> result;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Location at = where.index(i);
    const Json& entry = contacts[i];
    if (!entry.is_object()) at.fail("expected a contact object, got " + type_name(entry));
    if constexpr (dimension == 3) reject_unknown_fields(entry, {"point", "normal", "mu", "model", "torsion"}, at);
    else reject_unknown_fields(entry, {"point", "normal", "mu"}, at);
    Contact contact;
    contact.point = read_vector<dimension>(require(entry, "point", at), at.field("point"));
    contact.normal = read_vector<dimension>(require(entry, "normal", at), at.field("normal"));
    if ((contact.normal.array() == 0.0).all()) at.fail("normal is zero");
    if (const Json* own = optional_field(entry, "mu")) {
      contact.mu = read_mu(*own, at.field("mu"));
    } else if (mu) {
      contact.mu = *mu;
    } else {
      at.fail("no friction coefficient: give \"mu\" at the top level or in the contact");
    }
    result.push_back(contact);
  }
  return result;
}

/// The contact model fields of a spatial problem (SPEC 9): `"model": "hard" | "soft"` and
/// `"torsion": gamma` (a length > 0, required by a soft contact), each at the top level as the
/// default and per contact.
struct Contact_model_fields {
  std::optional<Contact_model> model;
  std::optional<double> torsion;
};

Contact_model_fields read_model_fields(const Json& object, const Location& at) {
  Contact_model_fields fields;
  if (const Json* value = optional_field(object, "model")) {
    if (!value->is_string() || (*value != "hard" && *value != "soft"))
      at.field("model").fail("expected \"hard\" or \"soft\", got " + value->dump());
    fields.model = *value == "soft" ? Contact_model::soft : Contact_model::hard;
  }
  if (const Json* value = optional_field(object, "torsion")) {
    const double torsion = read_number(*value, at.field("torsion"));
    if (!(torsion > 0.0)) at.field("torsion").fail("torsion must be a length > 0, got " + value->dump());
    fields.torsion = torsion;
  }
  return fields;
}

/// applies the model fields (the contact's own, else the problem's) to each contact.
void apply_contact_models(std::vector<Contact_3>& contacts, const Json& problem, const Location& top) {
  const Contact_model_fields defaults = read_model_fields(problem, top);
  const Json& entries = problem.at("contacts");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Location at = top.field("contacts").index(i);
    const Contact_model_fields own = read_model_fields(entries[i], at);
    contacts[i].model = own.model.value_or(defaults.model.value_or(Contact_model::hard));
    const std::optional<double> torsion = own.torsion ? own.torsion : defaults.torsion;
    if (contacts[i].model == Contact_model::soft) {
      if (!torsion) at.fail("a soft contact needs \"torsion\" (a length), in the contact or at the top level");
      contacts[i].torsion = *torsion;
    }
  }
}

Grasp_problem read_problem(const Json& problem, const std::string& prefix, std::size_t line) {
  const Location top(prefix, "");
  if (!problem.is_object()) top.fail("a grasp problem must be a JSON object, got " + type_name(problem));
  Grasp_problem result;
  result.line = line;
  const Json& dimension = require(problem, "dimension", top);
  if (!dimension.is_number()) top.field("dimension").fail("expected 2 or 3, got " + type_name(dimension));
  const double dimension_value = dimension.get<double>();
  if (dimension_value != 2.0 && dimension_value != 3.0)
    top.field("dimension").fail("unknown dimension " + dimension.dump() + " (expected 2 or 3)");
  const int dimension_number = static_cast<int>(dimension_value);
  if (dimension_number == 2) {
    reject_unknown_fields(problem, {"dimension", "mu", "origin", "r_max", "object", "contacts", "name", "comment"}, top);
  } else {
    reject_unknown_fields(problem,
                          {"dimension", "mu", "origin", "r_max", "contacts", "cone_edges", "cone_phase", "model", "torsion",
                           "name", "comment"},
                          top);
  }
  if (const Json* name = optional_field(problem, "name")) {
    if (!name->is_string()) top.field("name").fail("expected a string, got " + type_name(*name));
    result.name = name->get<std::string>();
  }
  std::optional<double> mu;
  if (const Json* value = optional_field(problem, "mu")) mu = read_mu(*value, top.field("mu"));
  std::optional<double> r_max;
  if (const Json* value = optional_field(problem, "r_max")) {
    r_max = read_number(*value, top.field("r_max"));
    if (!(*r_max > 0.0)) top.field("r_max").fail("r_max must be > 0, got " + value->dump());
  }

  // Errors from the geometry layer (validation beyond the checks above) keep the location.
  auto with_prefix = [&](auto&& build) {
    try {
      return build();
    } catch (const Error& error) {
      throw Error(prefix + error.what());
    }
  };

  if (dimension_number == 2) {
    Planar_problem planar;
    std::optional<Vector2> origin;
    if (const Json* value = optional_field(problem, "origin")) origin = read_vector<2>(*value, top.field("origin"));
    if (const Json* object = optional_field(problem, "object")) {
      const Location where = top.field("object");
      if (!object->is_object()) where.fail("expected an object with a \"polygon\", got " + type_name(*object));
      reject_unknown_fields(*object, {"polygon"}, where);
      const Json& polygon = require(*object, "polygon", where);
      const Location polygon_where = where.field("polygon");
      if (!polygon.is_array()) polygon_where.fail("expected an array of [x, y] vertices, got " + type_name(polygon));
      std::vector<Vector2> vertices;
      for (std::size_t i = 0; i < polygon.size(); ++i) vertices.push_back(read_vector<2>(polygon[i], polygon_where.index(i)));
      try {
        planar.polygon.emplace(std::move(vertices));
      } catch (const Error& error) {
        polygon_where.fail(error.what());
      }
    }
    std::vector<Contact_2> contacts = read_contacts<2, Contact_2>(problem, mu, top);
    if (planar.polygon) {
      const double tolerance = 1e-9 * planar.polygon->size_scale();
      for (std::size_t i = 0; i < contacts.size(); ++i) {
        const double distance = planar.polygon->distance_to_boundary(contacts[i].point);
        if (distance > tolerance) {
          std::ostringstream message;
          message << "point (" << contacts[i].point.x() << ", " << contacts[i].point.y()
                  << ") is off the polygon boundary (distance " << distance << ")";
          top.field("contacts").index(i).fail(message.str());
        }
      }
    }
    planar.grasp = with_prefix([&] {
      return make_grasp(std::move(contacts), planar.polygon ? &*planar.polygon : nullptr, origin, r_max);
    });
    result.content = std::move(planar);
  } else {
    Spatial_problem spatial;
    std::optional<Vector3> origin;
    if (const Json* value = optional_field(problem, "origin")) origin = read_vector<3>(*value, top.field("origin"));
    if (const Json* value = optional_field(problem, "cone_edges")) {
      const int edges = read_integer(*value, top.field("cone_edges"));
      if (edges < 3) top.field("cone_edges").fail("a friction pyramid needs at least 3 edges, got " + value->dump());
      spatial.cone.edges = edges;
    }
    if (const Json* value = optional_field(problem, "cone_phase"))
      spatial.cone.phase = read_number(*value, top.field("cone_phase"));
    std::vector<Contact_3> contacts = read_contacts<3, Contact_3>(problem, mu, top);
    apply_contact_models(contacts, problem, top);
    spatial.grasp = with_prefix([&] { return make_grasp(std::move(contacts), origin, r_max); });
    result.content = std::move(spatial);
  }
  return result;
}

bool is_blank(std::string_view line) {
  return line.find_first_not_of(" \t\r\n\f\v") == std::string_view::npos;
}

}  // namespace

int Grasp_problem::dimension() const { return std::holds_alternative<Planar_problem>(content) ? 2 : 3; }

const Planar_problem& Grasp_problem::planar() const {
  if (const Planar_problem* planar = std::get_if<Planar_problem>(&content)) return *planar;
  throw Error("line " + std::to_string(line) + ": a dimension 3 problem where a planar one was expected");
}

const Spatial_problem& Grasp_problem::spatial() const {
  if (const Spatial_problem* spatial = std::get_if<Spatial_problem>(&content)) return *spatial;
  throw Error("line " + std::to_string(line) + ": a dimension 2 problem where a spatial one was expected");
}

std::vector<Grasp_problem> parse_grasp_problems(std::string_view text, const std::string& source) {
  const std::string prefix = source + ": ";
  if (is_blank(text)) throw Error(prefix + "no grasp problem (the input is empty)");
  // A NUL byte is never JSON; some parsers stop at it and silently drop the rest.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const auto [line, column] = line_and_column(text, nul);
    throw Error(prefix + "NUL byte at byte " + std::to_string(nul + 1) + " (line " + std::to_string(line) + ", column " +
                std::to_string(column) + ")");
  }
  // One JSON object (possibly over many lines)?
  try {
    const Json document = Json::parse(text.begin(), text.end());
    const std::size_t first = text.find_first_not_of(" \t\r\n\f\v");
    return {read_problem(document, prefix, line_and_column(text, first).first)};
  } catch (const Json::exception& whole_error) {
    // JSON Lines if the first non-blank line is a complete JSON value on its own.
    std::vector<std::pair<std::size_t, std::string_view>> lines;
    std::size_t start = 0, number = 1;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      const std::string_view line = text.substr(start, end - start);
      if (!is_blank(line)) lines.emplace_back(number, line);
      start = end + 1;
      ++number;
    }
    if (lines.empty() || !Json::accept(lines.front().second.begin(), lines.front().second.end()))
      throw Error(prefix + malformed(text, whole_error));
    std::vector<Grasp_problem> problems;
    for (const auto& [line_number, line] : lines) {
      const std::string line_prefix = prefix + "line " + std::to_string(line_number) + ": ";
      Json document;
      try {
        document = Json::parse(line.begin(), line.end());
      } catch (const Json::exception& error) {
        throw Error(line_prefix + malformed(line, error));
      }
      problems.push_back(read_problem(document, line_prefix, line_number));
    }
    return problems;
  }
}

std::vector<Grasp_problem> read_grasp_problems(const std::string& path) {
  if (path == "-") {
    std::string text(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>{});
    if (std::cin.bad()) throw Error("<stdin>: cannot read");
    return parse_grasp_problems(text, "<stdin>");
  }
  return parse_grasp_problems(read_text_file(path, "a grasp problem file"), path);
}

}  // namespace poinsot
