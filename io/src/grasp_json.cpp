#include "grasp_json_fast.h"
#include "json_reading.h"

#include <poinsot/geometry/error.h>
#include <poinsot/io/grasp_json.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <sstream>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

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

/// The input of a reader: a string, or a file mapped into memory (no copy, no page-by-page
/// faults: a million-grasp file is several hundred megabytes).
class Input_text {
 public:
  Input_text() = default;
  /// takes `text` (before any `map`).
  void assign(std::string text) {
    m_text = std::move(text);
    m_data = m_text.data();
    m_size = m_text.size();
  }
  /// maps the regular file open as `descriptor` (from byte `offset`) of `size` bytes; false
  /// when it cannot be mapped (the caller reads it instead).
  bool map(int descriptor, std::size_t offset, std::size_t size) {
    const std::size_t length = offset + size;
    void* address = ::mmap(nullptr, length, PROT_READ, MAP_PRIVATE | MAP_POPULATE, descriptor, 0);
    if (address == MAP_FAILED) return false;
    m_map = address;
    m_map_length = length;
    m_data = static_cast<const char*>(address) + offset;
    m_size = size;
    return true;
  }
  ~Input_text() {
    if (m_map) ::munmap(m_map, m_map_length);
  }
  Input_text(const Input_text&) = delete;
  Input_text& operator=(const Input_text&) = delete;

  [[nodiscard]] std::string_view view() const { return {m_data, m_size}; }
  /// returns how many bytes may be read after byte `offset` (the string's padding, the rest
  /// of the mapping's last page).
  [[nodiscard]] std::size_t readable_after(std::size_t offset) const {
    if (m_map) {
      const auto page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
      const std::size_t mapped = (m_map_length + page - 1) / page * page;
      return mapped - (static_cast<std::size_t>(m_data - static_cast<const char*>(m_map)) + offset);
    }
    return m_text.size() - offset;
  }
  /// adds `count` readable bytes after the end of a string input (none to a mapped file).
  void pad(std::size_t count) {
    if (m_map) return;
    m_text.append(count, ' ');
    m_data = m_text.data();
  }

 private:
  std::string m_text;
  void* m_map = nullptr;
  std::size_t m_map_length = 0;
  const char* m_data = nullptr;
  std::size_t m_size = 0;
};

struct Grasp_problem_reader::Impl {
  Input_text input;
  std::string source, prefix;
  Json_parser parser = Json_parser::fast;
  std::optional<Json> document;  ///< the single JSON object, when the input is one
  std::size_t document_line = 0;
  std::size_t position = 0;     ///< where the next JSON line starts
  std::size_t next_number = 1;  ///< its 1-based line number
  std::size_t line = 0;         ///< the line of the problem last read
  std::size_t reference_lines = 0;
  fast_json::Fast_problem_parser fast;

  /// checks the input as a whole and finds its form (one object, or JSON Lines).
  void start();
};

namespace {
constexpr std::size_t padding = 64;  // simdjson::SIMDJSON_PADDING
}  // namespace

Grasp_problem_reader::Grasp_problem_reader(std::string text, std::string source, Json_parser parser)
    : m_impl(std::make_unique<Impl>()) {
  m_impl->input.assign(std::move(text));
  m_impl->source = std::move(source);
  m_impl->parser = parser;
  m_impl->start();
}

Grasp_problem_reader::Grasp_problem_reader(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) { m_impl->start(); }

namespace {

/// throws the message of the first NUL byte of `text` if there is one at or after `from`.
void reject_nul(std::string_view text, std::size_t from, const std::string& prefix) {
  if (from >= text.size()) return;
  const void* nul = std::memchr(text.data() + from, '\0', text.size() - from);
  if (!nul) return;
  const auto at = static_cast<std::size_t>(static_cast<const char*>(nul) - text.data());
  const auto [line, column] = line_and_column(text, at);
  throw Grasp_input_error(prefix + "NUL byte at byte " + std::to_string(at + 1) + " (line " + std::to_string(line) +
                          ", column " + std::to_string(column) + ")");
}

}  // namespace

void Grasp_problem_reader::Impl::start() {
  prefix = source + ": ";
  const std::string_view text = input.view();
  if (is_blank(text)) throw Error(prefix + "no grasp problem (the input is empty)");
  // A NUL byte is never JSON; some parsers stop at it and silently drop the rest. One object
  // is checked here; JSON Lines line by line as they are read (`next`), which saves a pass
  // over a big file.
  // One JSON object (possibly over many lines)? For JSON Lines nlohmann stops at the second
  // object, so this costs one line.
  try {
    document = Json::parse(text.begin(), text.end());
  } catch (const Json::exception& whole_error) {
    // JSON Lines if the first non-blank line is a complete JSON value on its own.
    std::size_t start = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      const std::string_view first = text.substr(start, end - start);
      if (!is_blank(first)) {
        if (!Json::accept(first.begin(), first.end())) {
          reject_nul(text, 0, prefix);
          throw Error(prefix + malformed(text, whole_error));
        }
        break;
      }
      start = end + 1;
    }
    input.pad(padding);
    return;
  }
  reject_nul(text, 0, prefix);
  document_line = line_and_column(text, text.find_first_not_of(" \t\r\n\f\v")).first;
}

Grasp_problem_reader Grasp_problem_reader::open(const std::string& path, Json_parser parser) {
  if (path == "-") {
    // Standard input redirected from a regular file is mapped like a named file.
    struct stat status {};
    const off_t offset = ::lseek(0, 0, SEEK_CUR);
    if (::fstat(0, &status) == 0 && S_ISREG(status.st_mode) && offset >= 0 && status.st_size - offset > (1 << 20)) {
      auto impl = std::make_unique<Impl>();
      if (impl->input.map(0, static_cast<std::size_t>(offset), static_cast<std::size_t>(status.st_size - offset))) {
        impl->source = "<stdin>";
        impl->parser = parser;
        return Grasp_problem_reader(std::move(impl));
      }
    }
    return Grasp_problem_reader(read_standard_input(), "<stdin>", parser);
  }
  // A big regular file is mapped; anything else (small, a FIFO, unreadable) is read, with
  // read_text_file's messages.
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error) && std::filesystem::file_size(path, error) > (1 << 20)) {
    const int descriptor = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (descriptor >= 0) {
      struct stat status {};
      auto impl = std::make_unique<Impl>();
      const bool mapped = ::fstat(descriptor, &status) == 0 && S_ISREG(status.st_mode) && status.st_size > 0 &&
                          impl->input.map(descriptor, 0, static_cast<std::size_t>(status.st_size));
      ::close(descriptor);
      if (mapped) {
        impl->source = path;
        impl->parser = parser;
        return Grasp_problem_reader(std::move(impl));
      }
    }
  }
  return Grasp_problem_reader(read_text_file(path, "a grasp problem file"), path, parser);
}

Grasp_problem_reader::~Grasp_problem_reader() = default;
Grasp_problem_reader::Grasp_problem_reader(Grasp_problem_reader&&) noexcept = default;
Grasp_problem_reader& Grasp_problem_reader::operator=(Grasp_problem_reader&&) noexcept = default;

std::size_t Grasp_problem_reader::line() const { return m_impl->line; }
std::size_t Grasp_problem_reader::reference_lines() const { return m_impl->reference_lines; }
std::size_t Grasp_problem_reader::input_size() const { return m_impl->input.view().size(); }
const std::string& Grasp_problem_reader::source() const { return m_impl->source; }

bool Grasp_problem_reader::next(Grasp_problem& problem) {
  Impl& impl = *m_impl;
  if (impl.document) {
    if (impl.document_line == 0) return false;
    impl.line = impl.document_line;
    impl.document_line = 0;
    const Json document = std::move(*impl.document);
    problem = read_problem(document, impl.prefix, impl.line);
    return true;
  }
  const char* const text = impl.input.view().data();
  const std::size_t size = impl.input.view().size();
  while (impl.position <= size) {
    const std::size_t start = impl.position;
    const void* newline = std::memchr(text + start, '\n', size - start);
    const std::size_t end = newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - text) : size;
    const std::string_view line(text + start, end - start);
    const std::size_t number = impl.next_number++;
    impl.position = end + 1;
    if (std::memchr(line.data(), '\0', line.size())) reject_nul(impl.input.view(), start, impl.prefix);
    if (is_blank(line)) continue;
    impl.line = number;
    if (impl.parser == Json_parser::fast &&
        impl.fast.parse(line, impl.input.readable_after(end), number, problem))
      return true;
    ++impl.reference_lines;
    const std::string line_prefix = impl.prefix + "line " + std::to_string(number) + ": ";
    try {
      Json document;
      try {
        document = Json::parse(line.begin(), line.end());
      } catch (const Json::exception& error) {
        throw Error(line_prefix + malformed(line, error));
      }
      problem = read_problem(document, line_prefix, number);
    } catch (const Error&) {
      reject_nul(impl.input.view(), impl.position, impl.prefix);  // a NUL byte later wins
      throw;
    }
    return true;
  }
  return false;
}

std::vector<Grasp_problem> parse_grasp_problems(std::string_view text, const std::string& source, Json_parser parser) {
  Grasp_problem_reader reader{std::string(text), source, parser};
  std::vector<Grasp_problem> problems;
  for (Grasp_problem problem; reader.next(problem);) problems.push_back(problem);
  return problems;
}

std::vector<Grasp_problem> read_grasp_problems(const std::string& path) {
  Grasp_problem_reader reader = Grasp_problem_reader::open(path);
  std::vector<Grasp_problem> problems;
  for (Grasp_problem problem; reader.next(problem);) problems.push_back(problem);
  return problems;
}

}  // namespace poinsot
