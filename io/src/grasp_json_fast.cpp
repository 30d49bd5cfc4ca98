#include "grasp_json_fast.h"

#include <poinsot/geometry/error.h>

#include <simdjson.h>

#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace poinsot::fast_json {

namespace ondemand = simdjson::ondemand;

namespace {

/// An array of up to 3 finite numbers as read (its length checked against the dimension
/// once the dimension is known: the fields may come in any order).
struct Raw_vector {
  std::array<double, 3> values{};
  int size = 0;
  bool present = false;
};

struct Raw_contact {
  Raw_vector point, normal;
  std::optional<double> mu, torsion;
  std::optional<Contact_model> model;
  bool spatial_fields = false;  ///< "model" or "torsion" given (unknown fields in 2D)
};

/// The top-level fields of one problem, as read.
struct Raw_problem {
  std::optional<double> dimension, mu, r_max, cone_edges, cone_phase, torsion;
  std::optional<Contact_model> model;
  Raw_vector origin;
  bool has_object = false, has_contacts = false, has_name = false;
  std::vector<Vector2> polygon;
  std::vector<Raw_contact> contacts;
  std::size_t contact_count = 0;  ///< entries of `contacts` in use (the rest is kept storage)
};

/// returns whether the JSON number token `token` (as simdjson found it: the number, maybe
/// followed by white space or by other bytes that make it invalid, which simdjson then
/// rejects) has at most 19 significant digits (leading zeros do not count). Most tokens are
/// decided by their length alone: their significant digits are at most the length less a
/// sign, a leading zero and the point after it; only longer ones are counted digit by digit
/// (counting every token's digits was about a third of the parse in `check2d --brief`).
bool has_at_most_19_digits(std::string_view token) {
  std::size_t bound = token.size(), i = 0;
  if (i < token.size() && token[i] == '-') --bound, ++i;
  if (i < token.size() && token[i] == '0') {
    --bound, ++i;
    if (i < token.size() && token[i] == '.') --bound;
  }
  if (bound <= 19) return true;
  std::size_t digits = 0;
  for (const char c : token) {
    if (c == 'e' || c == 'E' || !((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+')) break;
    if (c >= '0' && c <= '9' && (digits > 0 || c != '0')) ++digits;  // leading zeros do not count
  }
  return digits <= 19;
}

/// reads a finite JSON number to the nearest double, as nlohmann::json does (it converts an
/// integer token from its int64 or uint64, which rounds the same); false for anything else, a
/// non-finite value, and a negative zero (nlohmann reads the token "-0" as +0 and "-0.0" as
/// -0: the reference reader decides those).
bool read_number(ondemand::value value, double& result) {
  // more than 19 significant digits: Debian's simdjson rounds some such literals wrongly (the
  // 73-digit mu 0.36397023426620237...74 came back as 3.6e-55: found by fuzz_grasp_json); the
  // reference reader decides them
  if (!has_at_most_19_digits(value.raw_json_token())) return false;
  if (value.get_double().get(result)) return false;
  return std::isfinite(result) && !(result == 0.0 && std::signbit(result));
}

bool read_number(ondemand::value value, std::optional<double>& result) {
  double number = 0.0;
  if (!read_number(value, number)) return false;
  result = number;
  return true;
}

bool read_vector(ondemand::value value, Raw_vector& vector) {
  ondemand::array array;
  if (value.get_array().get(array)) return false;
  vector.size = 0;
  for (auto element : array) {
    ondemand::value item;
    if (std::move(element).get(item) || vector.size == 3) return false;
    if (!read_number(item, vector.values[static_cast<std::size_t>(vector.size)])) return false;
    ++vector.size;
  }
  vector.present = true;
  return true;
}

bool read_model(ondemand::value value, std::optional<Contact_model>& model) {
  std::string_view text;
  if (value.get_string().get(text)) return false;
  if (text == "hard")
    model = Contact_model::hard;
  else if (text == "soft")
    model = Contact_model::soft;
  else
    return false;
  return true;
}

/// reads and checks any JSON value completely (a "comment"): On-Demand skips what is not read,
/// so an ignored field must still be read to be validated as the reference reader does.
bool validate_any(ondemand::value value) {
  ondemand::json_type type;
  if (value.type().get(type)) return false;
  switch (type) {
    case ondemand::json_type::object: {
      ondemand::object object;
      if (value.get_object().get(object)) return false;
      for (auto entry : object) {
        ondemand::field field;
        std::string_view key;
        if (std::move(entry).get(field) || field.unescaped_key().get(key) || !validate_any(field.value())) return false;
      }
      return true;
    }
    case ondemand::json_type::array: {
      ondemand::array array;
      if (value.get_array().get(array)) return false;
      for (auto element : array) {
        ondemand::value item;
        if (std::move(element).get(item) || !validate_any(item)) return false;
      }
      return true;
    }
    case ondemand::json_type::number: {
      double number = 0.0;
      return read_number(value, number);
    }
    case ondemand::json_type::string: {
      std::string_view text;
      return !value.get_string().get(text);
    }
    case ondemand::json_type::boolean: {
      bool flag = false;
      return !value.get_bool().get(flag);
    }
    case ondemand::json_type::null: {
      bool null = false;
      return !value.is_null().get(null) && null;
    }
  }
  return false;
}

// Keys are compared as they are in the line (`raw_json_string`, no unescaping, no copy): a
// key written with escapes ("po\u0069nt") matches no field and the line goes to the reference
// reader, which reads it. The keys of a "comment" are unescaped, to be validated.

bool read_contact(ondemand::value value, Raw_contact& contact) {
  ondemand::object object;
  if (value.get_object().get(object)) return false;
  contact = Raw_contact{};
  unsigned seen = 0;
  for (auto entry : object) {
    ondemand::field field;
    if (std::move(entry).get(field)) return false;
    const ondemand::raw_json_string key = field.key();  // a raw key (see above)
    unsigned bit = 0;
    bool ok = false;
    if (key == "point")
      bit = 1, ok = read_vector(field.value(), contact.point);
    else if (key == "normal")
      bit = 2, ok = read_vector(field.value(), contact.normal);
    else if (key == "mu")
      bit = 4, ok = read_number(field.value(), contact.mu) && *contact.mu >= 0.0;
    else if (key == "model")
      bit = 8, ok = read_model(field.value(), contact.model), contact.spatial_fields = true;
    else if (key == "torsion")
      bit = 16, ok = read_number(field.value(), contact.torsion) && *contact.torsion > 0.0,
      contact.spatial_fields = true;
    if (!ok || (seen & bit)) return false;  // a bad or unknown field, or a duplicate key
    seen |= bit;
  }
  return contact.point.present && contact.normal.present;
}

bool read_polygon(ondemand::value value, std::vector<Vector2>& vertices) {
  ondemand::object object;
  if (value.get_object().get(object)) return false;
  bool found = false;
  for (auto entry : object) {
    ondemand::field field;
    if (std::move(entry).get(field) || !(field.key() == "polygon") || found) return false;  // a raw key (see above)
    found = true;
    ondemand::array array;
    if (field.value().get_array().get(array)) return false;
    vertices.clear();
    for (auto element : array) {
      ondemand::value item;
      Raw_vector vertex;
      if (std::move(element).get(item) || !read_vector(item, vertex) || vertex.size != 2) return false;
      vertices.emplace_back(vertex.values[0], vertex.values[1]);
    }
  }
  return found;
}

/// reads the top-level object of one problem into `raw` (and the name into `name`).
bool read_raw(ondemand::document& document, Raw_problem& raw, std::string& name) {
  ondemand::object object;
  if (document.get_object().get(object)) return false;
  unsigned seen = 0;
  for (auto entry : object) {
    ondemand::field field;
    if (std::move(entry).get(field)) return false;
    const ondemand::raw_json_string key = field.key();  // a raw key (see above)
    ondemand::value value = field.value();
    unsigned bit = 0;
    bool ok = false;
    if (key == "dimension") {
      bit = 1u << 0;
      ok = read_number(value, raw.dimension);
    } else if (key == "mu") {
      bit = 1u << 1;
      ok = read_number(value, raw.mu) && *raw.mu >= 0.0;
    } else if (key == "contacts") {
      bit = 1u << 2;
      ondemand::array array;
      ok = !value.get_array().get(array);
      raw.contact_count = 0;
      if (ok)
        for (auto element : array) {
          ondemand::value item;
          if (raw.contact_count == raw.contacts.size()) raw.contacts.emplace_back();
          if (std::move(element).get(item) || !read_contact(item, raw.contacts[raw.contact_count])) return false;
          ++raw.contact_count;
        }
      raw.has_contacts = ok;
    } else if (key == "origin") {
      bit = 1u << 3;
      ok = read_vector(value, raw.origin);
    } else if (key == "r_max") {
      bit = 1u << 4;
      ok = read_number(value, raw.r_max) && *raw.r_max > 0.0;
    } else if (key == "name") {
      bit = 1u << 5;
      std::string_view text;
      ok = !value.get_string().get(text);
      if (ok) name.assign(text);
      raw.has_name = ok;
    } else if (key == "comment") {
      bit = 1u << 6;
      ok = validate_any(value);
    } else if (key == "object") {
      bit = 1u << 7;
      ok = raw.has_object = read_polygon(value, raw.polygon);
    } else if (key == "cone_edges") {
      bit = 1u << 8;
      ok = read_number(value, raw.cone_edges);
      ok = ok && *raw.cone_edges == std::floor(*raw.cone_edges) && std::abs(*raw.cone_edges) <= 1e9 &&
           *raw.cone_edges >= 3;
    } else if (key == "cone_phase") {
      bit = 1u << 9;
      ok = read_number(value, raw.cone_phase);
    } else if (key == "model") {
      bit = 1u << 10;
      ok = read_model(value, raw.model);
    } else if (key == "torsion") {
      bit = 1u << 11;
      ok = read_number(value, raw.torsion) && *raw.torsion > 0.0;
    }
    if (!ok || (seen & bit)) return false;  // a bad or unknown field, or a duplicate key
    seen |= bit;
  }
  // more after the object? (at the end, the current location is out of bounds)
  if (document.current_location().error() != simdjson::OUT_OF_BOUNDS) return false;
  constexpr unsigned spatial_only = (1u << 8) | (1u << 9) | (1u << 10) | (1u << 11), planar_only = 1u << 7;
  if (!raw.dimension || !raw.has_contacts) return false;
  if (*raw.dimension == 2.0) return !(seen & spatial_only);
  if (*raw.dimension == 3.0) return !(seen & planar_only);
  return false;
}

template <int dimension>
bool vector_of(const Raw_vector& raw, Eigen::Matrix<double, dimension, 1>& vector) {
  if (raw.size != dimension) return false;
  for (int i = 0; i < dimension; ++i) vector[i] = raw.values[static_cast<std::size_t>(i)];
  return true;
}

/// fills `contacts` (reusing its storage) from the raw contacts: the checks of the reference
/// reader's `read_contacts`.
template <int dimension, class Contact>
bool make_contacts(const Raw_problem& raw, std::vector<Contact>& contacts) {
  if (raw.contact_count < 2) return false;
  contacts.resize(raw.contact_count);
  for (std::size_t i = 0; i < raw.contact_count; ++i) {
    const Raw_contact& entry = raw.contacts[i];
    Contact& contact = contacts[i];
    contact = Contact{};
    if (dimension == 2 && entry.spatial_fields) return false;
    if (!vector_of<dimension>(entry.point, contact.point) || !vector_of<dimension>(entry.normal, contact.normal))
      return false;
    if ((contact.normal.array() == 0.0).all()) return false;
    if (entry.mu)
      contact.mu = *entry.mu;
    else if (raw.mu)
      contact.mu = *raw.mu;
    else
      return false;
  }
  return true;
}

bool make_planar(const Raw_problem& raw, Grasp_problem& problem) {
  Planar_problem* planar = std::get_if<Planar_problem>(&problem.content);
  if (!planar) planar = &problem.content.emplace<Planar_problem>();
  std::optional<Vector2> origin;
  if (raw.origin.present && !vector_of<2>(raw.origin, origin.emplace())) return false;
  planar->polygon.reset();
  if (raw.has_object) {
    try {
      planar->polygon.emplace(raw.polygon);
    } catch (const Error&) {
      return false;
    }
  }
  std::vector<Contact_2> contacts = std::move(planar->grasp.contacts);
  if (!make_contacts<2>(raw, contacts)) return false;
  if (planar->polygon) {
    const double tolerance = 1e-9 * planar->polygon->size_scale();
    for (const Contact_2& contact : contacts)
      if (planar->polygon->distance_to_boundary(contact.point) > tolerance) return false;
  }
  try {
    planar->grasp = make_grasp(std::move(contacts), planar->polygon ? &*planar->polygon : nullptr, origin, raw.r_max);
  } catch (const Error&) {
    return false;
  }
  return true;
}

bool make_spatial(const Raw_problem& raw, Grasp_problem& problem) {
  Spatial_problem* spatial = std::get_if<Spatial_problem>(&problem.content);
  if (!spatial) spatial = &problem.content.emplace<Spatial_problem>();
  std::optional<Vector3> origin;
  if (raw.origin.present && !vector_of<3>(raw.origin, origin.emplace())) return false;
  spatial->cone = Cone_options_3{};
  if (raw.cone_edges) spatial->cone.edges = static_cast<int>(*raw.cone_edges);
  if (raw.cone_phase) spatial->cone.phase = *raw.cone_phase;
  std::vector<Contact_3> contacts = std::move(spatial->grasp.contacts);
  if (!make_contacts<3>(raw, contacts)) return false;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Raw_contact& entry = raw.contacts[i];
    contacts[i].model = entry.model ? *entry.model : raw.model.value_or(Contact_model::hard);
    const std::optional<double> torsion = entry.torsion ? entry.torsion : raw.torsion;
    if (contacts[i].model == Contact_model::soft) {
      if (!torsion) return false;
      contacts[i].torsion = *torsion;
    }
  }
  try {
    spatial->grasp = make_grasp(std::move(contacts), origin, raw.r_max);
  } catch (const Error&) {
    return false;
  }
  return true;
}

}  // namespace

struct Fast_problem_parser::Impl {
  ondemand::parser parser;
  Raw_problem raw;
  std::string padded;  ///< a copy of a line too near the end of its buffer
};

Fast_problem_parser::Fast_problem_parser() : m_impl(std::make_unique<Impl>()) {}
Fast_problem_parser::~Fast_problem_parser() = default;

bool Fast_problem_parser::parse(std::string_view line, std::size_t readable_after, std::size_t line_number,
                                Grasp_problem& problem) {
  Impl& impl = *m_impl;
  const char* data = line.data();
  if (readable_after < simdjson::SIMDJSON_PADDING) {
    impl.padded.assign(line);
    impl.padded.append(simdjson::SIMDJSON_PADDING, ' ');
    data = impl.padded.data();
  }
  ondemand::document document;
  if (impl.parser.iterate(data, line.size(), line.size() + simdjson::SIMDJSON_PADDING).get(document)) return false;
  Raw_problem& raw = impl.raw;
  raw.dimension.reset();
  raw.mu.reset();
  raw.r_max.reset();
  raw.cone_edges.reset();
  raw.cone_phase.reset();
  raw.torsion.reset();
  raw.model.reset();
  raw.origin = Raw_vector{};
  raw.has_object = raw.has_contacts = raw.has_name = false;
  raw.contact_count = 0;
  if (!read_raw(document, raw, problem.name)) return false;
  if (!raw.has_name) problem.name.clear();
  problem.line = line_number;
  return *raw.dimension == 2.0 ? make_planar(raw, problem) : make_spatial(raw, problem);
}

}  // namespace poinsot::fast_json
