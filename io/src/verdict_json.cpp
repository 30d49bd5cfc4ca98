#include <poinsot/io/verdict_json.h>

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/number_text.h>
#include <poinsot/geometry/wrench_axis.h>
#include <poinsot/io/json_text.h>

#include <cmath>
#include <cstring>
#include <string_view>
#include <charconv>
#include <variant>

namespace poinsot {
namespace {

/// Writes JSON straight into a string: objects, arrays and values with their commas, in the
/// order they are called (the fields' fixed order), compact as nlohmann::json's `dump()`.
class Writer {
 public:
  explicit Writer(std::string& out) : m_out(out) {}

  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }
  /// writes `"name":`; the value follows. \pre `name` needs no escape (the fixed keys; a
  /// method key of `--method all`).
  void key(std::string_view name) {
    separate();
    m_out += '"';
    m_out += name;
    m_out += "\":";
    m_need_comma = false;
  }
  void value(double number) {
    separate();
    append_json_number(m_out, number);
    m_need_comma = true;
  }
  void value(bool flag) {
    separate();
    m_out += flag ? "true" : "false";
    m_need_comma = true;
  }
  void value(std::string_view text) {
    separate();
    append_json_string(m_out, text);
    m_need_comma = true;
  }
  void value(const char* text) { value(std::string_view(text)); }
  void integer(long long number) {
    separate();
    char buffer[24];
    m_out.append(buffer, static_cast<std::size_t>(std::to_chars(buffer, buffer + sizeof buffer, number).ptr - buffer));
    m_need_comma = true;
  }
  /// writes the coordinates of `v` as an array (-0 written as 0).
  template <class Vector>
  void vector(const Vector& v) {
    begin_array();
    for (Eigen::Index i = 0; i < v.size(); ++i) value(v[i] + 0.0);
    end_array();
  }
  template <class Value>
  void field(std::string_view name, const Value& v) {
    key(name);
    value(v);
  }

 private:
  void separate() {
    if (m_need_comma) m_out += ',';
  }
  void open(char bracket) {
    separate();
    m_out += bracket;
    m_need_comma = false;
  }
  void close(char bracket) {
    m_out += bracket;
    m_need_comma = true;
  }

  std::string& m_out;
  bool m_need_comma = false;
};

void write_quality(Writer& w, const Quality& quality) {
  w.key("quality");
  w.begin_object();
  for_each_measured(quality, [&](const char* key, double value) { w.field(key, value); });
  w.end_object();
}

void no_certificate(Writer& w, const Verdict& verdict) {
  w.begin_object();
  w.field("kind", "none");
  w.key("text");
  std::string text(method_name(verdict.method));
  text += " gives no certificate";
  w.value(std::string_view(text));
  w.end_object();
}

template <class Wrench>
void spanning_wrenches(Writer& w, const std::vector<Wrench>& spanning) {
  w.begin_object();
  w.field("kind", "spanning_wrenches");
  w.key("wrenches");
  w.begin_array();
  for (const Wrench& wrench : spanning) w.vector(wrench);
  w.end_array();
  w.key("text");
  w.value(std::string_view(std::to_string(spanning.size()) + " wrenches positively span the wrench space"));
  w.end_object();
}

void forces_through_origin(Writer& w, const std::vector<Vector2>& forces, const Grasp_2& grasp,
                           const Verdict_json_context& context) {
  w.begin_object();
  w.field("kind", "forces_through_origin");
  w.key("origin");
  w.vector(grasp.origin);
  w.key("forces");
  w.begin_array();
  for (const Vector2& force : forces) w.vector(force);
  w.end_array();
  if (context.forces && context.forces->size() == forces.size()) {
    w.key("sources");
    w.begin_array();
    for (const Force_through_origin& force : *context.forces) {
      w.begin_object();
      w.key("edges");
      w.begin_array();
      w.integer(force.first_edge);
      if (force.second_edge >= 0) w.integer(force.second_edge);
      w.end_array();
      w.field("configuration", configuration_name(force.configuration));
      w.end_object();
    }
    w.end_array();
  }
  w.key("text");
  w.value(std::string_view(std::to_string(forces.size()) + " forces through o = (" + short_number(grasp.origin.x()) +
                           ", " + short_number(grasp.origin.y()) + ") positively span the plane"));
  w.end_object();
}

void unresisted_planar(Writer& w, const Vector3& wrench, const Grasp_2& grasp) {
  const Planar_push push = planar_push(wrench, grasp.origin);
  w.begin_object();
  w.field("kind", push.pure_torque ? "unresisted_torque" : "unresisted_push");
  w.key("wrench");
  w.vector(wrench);
  if (push.pure_torque) {
    w.field("torque", push.torque);
  } else {
    w.key("direction");
    w.vector(push.direction);
    w.key("point");
    w.vector(push.point);
  }
  w.key("text");
  w.value(std::string_view(describe_unresisted(push)));
  w.end_object();
}

void unresisted_spatial(Writer& w, const Vector6& wrench, const Grasp_3& grasp) {
  const Spatial_screw screw = spatial_screw(wrench, grasp.origin);
  w.begin_object();
  w.field("kind", screw.pure_torque ? "unresisted_torque" : "unresisted_wrench");
  w.key("wrench");
  w.vector(wrench);
  if (screw.pure_torque) {
    w.key("torque");
    w.vector(screw.torque);
  } else {
    w.key("direction");
    w.vector(screw.direction);
    w.key("point");
    w.vector(screw.point);
    w.field("pitch", screw.pitch);
  }
  w.key("text");
  w.value(std::string_view(describe_unresisted(screw)));
  w.end_object();
}

/// writes the certificate's FC list when the verdict is FC and the list is not empty, its
/// unresisted wrench when the verdict is not FC and there is one, "none" otherwise.
template <class List, class Wrench, class List_json, class Wrench_json>
void listed_or_unresisted(Writer& w, const Verdict& verdict, const List& list, const std::optional<Wrench>& unresisted,
                          List_json list_json, Wrench_json wrench_json) {
  if (verdict.force_closure()) {
    if (list.empty()) no_certificate(w, verdict);
    else list_json(list);
  } else if (unresisted) {
    wrench_json(*unresisted);
  } else {
    no_certificate(w, verdict);
  }
}

void planar_certificate(Writer& w, const Verdict& verdict, const Grasp_2& grasp, const Verdict_json_context& context) {
  auto unresisted = [&](const Vector3& wrench) { unresisted_planar(w, wrench, grasp); };
  if (const auto* geometric = std::get_if<Planar_force_certificate>(&verdict.certificate)) {
    auto forces = [&](const std::vector<Vector2>& list) { forces_through_origin(w, list, grasp, context); };
    listed_or_unresisted(w, verdict, geometric->forces, geometric->unresisted_wrench, forces, unresisted);
  } else if (const auto* wrenches = std::get_if<Planar_wrench_certificate>(&verdict.certificate)) {
    auto spanning = [&](const std::vector<Vector3>& list) { spanning_wrenches(w, list); };
    listed_or_unresisted(w, verdict, wrenches->spanning, wrenches->unresisted_wrench, spanning, unresisted);
  } else {
    no_certificate(w, verdict);
  }
}

void spatial_certificate(Writer& w, const Verdict& verdict, const Grasp_3& grasp, const Verdict_json_context&) {
  const auto* wrenches = std::get_if<Spatial_wrench_certificate>(&verdict.certificate);
  if (!wrenches) {
    no_certificate(w, verdict);
    return;
  }
  auto unresisted = [&](const Vector6& wrench) { unresisted_spatial(w, wrench, grasp); };
  auto spanning = [&](const std::vector<Vector6>& list) { spanning_wrenches(w, list); };
  listed_or_unresisted(w, verdict, wrenches->spanning, wrenches->unresisted_wrench, spanning, unresisted);
}

/// writes the per-verdict fields, in their fixed order, inside an object already open.
template <class Grasp, class Certificate>
void verdict_fields(Writer& w, const Verdict& verdict, const Grasp& grasp, const Verdict_json_context& context,
                    Certificate certificate) {
  w.field("force_closure", verdict.force_closure());
  w.field("marginal", verdict.marginal());
  w.field("closure", closure_name(verdict.closure));
  w.field("method", method_name(verdict.method));
  w.field("exact", verdict.exact);
  if (!verdict.exact) w.field("tolerance", verdict.tolerance);
  write_quality(w, verdict.quality);
  w.key("certificate");
  certificate(w, verdict, grasp, context);
  if (!verdict.note.empty()) w.field("note", std::string_view(verdict.note));
}

void context_fields(Writer& w, const Verdict_json_context& context) {
  if (!context.name.empty()) w.field("name", std::string_view(context.name));
  if (context.line > 0) {
    w.key("line");
    w.integer(static_cast<long long>(context.line));
  }
}

template <class Grasp, class Certificate>
void one(std::string& out, const Verdict& verdict, const Grasp& grasp, const Verdict_json_context& context,
         Certificate certificate) {
  Writer w(out);
  w.begin_object();
  context_fields(w, context);
  verdict_fields(w, verdict, grasp, context, certificate);
  w.end_object();
}

template <class Grasp, class Certificate>
void several(std::string& out, std::span<const Named_verdict> verdicts, const Grasp& grasp,
             const Verdict_json_context& context, Certificate certificate) {
  if (verdicts.empty()) throw Error("verdicts_json: no verdict");
  Writer w(out);
  w.begin_object();
  context_fields(w, context);
  verdict_fields(w, verdicts.front().verdict, grasp, context, certificate);
  w.key("methods");
  w.begin_object();
  bool agree = true;
  for (const Named_verdict& entry : verdicts) {
    Verdict_json_context own = context;
    if (&entry != &verdicts.front()) own.forces = nullptr;
    w.key(entry.key);
    w.begin_object();
    verdict_fields(w, entry.verdict, grasp, own, certificate);
    w.end_object();
    agree = agree && entry.verdict.force_closure() == verdicts.front().verdict.force_closure();
  }
  w.end_object();
  w.field("agree", agree);
  w.end_object();
}

/// writes the brief line (the fields as `Writer` would write them) on the stack and appends it
/// in one piece: it is the line of every grasp of a labelling run, and the `Writer`'s many
/// small appends were most of its cost.
void brief(std::string& out, const Verdict& verdict, std::size_t line, const bool* agree) {
  // {"line":N,"closure":"...","quality":{8 fields at most},"agree":false}: under 512 bytes
  char buffer[512];
  char* p = buffer;
  auto put = [&p](std::string_view text) {
    std::memcpy(p, text.data(), text.size());
    p += text.size();
  };
  put("{");
  if (line > 0) {
    put("\"line\":");
    p = std::to_chars(p, p + 24, line).ptr;
    put(",");
  }
  put("\"closure\":\"");
  put(closure_name(verdict.closure));  // an identifier: no escapes
  put("\",\"quality\":{");
  bool first = true;
  for_each_measured(verdict.quality, [&](const char* key, double value) {
    put(first ? "\"" : ",\"");
    first = false;
    put(key);
    put("\":");
    p = write_json_number(p, value);
  });
  put("}");
  if (agree) put(*agree ? ",\"agree\":true" : ",\"agree\":false");
  put("}");
  out.append(buffer, static_cast<std::size_t>(p - buffer));
}

bool all_agree(std::span<const Named_verdict> verdicts) {
  if (verdicts.empty()) throw Error("verdicts_json: no verdict");
  for (const Named_verdict& entry : verdicts)
    if (entry.verdict.force_closure() != verdicts.front().verdict.force_closure()) return false;
  return true;
}

}  // namespace

void append_verdict_json(std::string& out, const Verdict& verdict, const Grasp_2& grasp,
                         const Verdict_json_context& context) {
  one(out, verdict, grasp, context, planar_certificate);
}

void append_verdict_json(std::string& out, const Verdict& verdict, const Grasp_3& grasp,
                         const Verdict_json_context& context) {
  one(out, verdict, grasp, context, spatial_certificate);
}

void append_verdicts_json(std::string& out, std::span<const Named_verdict> verdicts, const Grasp_2& grasp,
                          const Verdict_json_context& context) {
  several(out, verdicts, grasp, context, planar_certificate);
}

void append_verdicts_json(std::string& out, std::span<const Named_verdict> verdicts, const Grasp_3& grasp,
                          const Verdict_json_context& context) {
  several(out, verdicts, grasp, context, spatial_certificate);
}

void append_brief_json(std::string& out, const Verdict& verdict, std::size_t line) { brief(out, verdict, line, nullptr); }

void append_brief_json(std::string& out, std::span<const Named_verdict> verdicts, std::size_t line) {
  const bool agree = all_agree(verdicts);
  brief(out, verdicts.front().verdict, line, &agree);
}

std::string verdict_json(const Verdict& verdict, const Grasp_2& grasp, const Verdict_json_context& context) {
  std::string out;
  append_verdict_json(out, verdict, grasp, context);
  return out;
}

std::string verdict_json(const Verdict& verdict, const Grasp_3& grasp, const Verdict_json_context& context) {
  std::string out;
  append_verdict_json(out, verdict, grasp, context);
  return out;
}

std::string verdicts_json(std::span<const Named_verdict> verdicts, const Grasp_2& grasp,
                          const Verdict_json_context& context) {
  std::string out;
  append_verdicts_json(out, verdicts, grasp, context);
  return out;
}

std::string verdicts_json(std::span<const Named_verdict> verdicts, const Grasp_3& grasp,
                          const Verdict_json_context& context) {
  std::string out;
  append_verdicts_json(out, verdicts, grasp, context);
  return out;
}

}  // namespace poinsot
