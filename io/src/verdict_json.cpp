#include <poinsot/io/verdict_json.h>

#include <poinsot/geometry/error.h>
#include <poinsot/geometry/number_text.h>
#include <poinsot/geometry/wrench_axis.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <variant>

namespace poinsot {
namespace {

using Json = nlohmann::ordered_json;

template <class Vector>
Json array(const Vector& v) {
  Json values = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) values.push_back(v[i] + 0.0);  // + 0.0 turns -0 into 0
  return values;
}

Json quality_json(const Quality& quality) {
  Json result = Json::object();
  auto add = [&](const char* key, const std::optional<double>& value) {
    if (value && std::isfinite(*value)) result[key] = *value;
  };
  add("q_g", quality.q_g);
  add("lp_mean", quality.lp_mean);
  add("q1", quality.q1);
  add("q2", quality.q2);
  add("m_ball", quality.m_ball);
  add("r_ball_l1", quality.r_ball_l1);
  add("r_ball_linf", quality.r_ball_linf);
  add("volume", quality.volume);
  return result;
}

Json no_certificate(const Verdict& verdict) {
  return {{"kind", "none"}, {"text", std::string(method_name(verdict.method)) + " gives no certificate"}};
}

template <class Wrench>
Json spanning_wrenches(const std::vector<Wrench>& spanning) {
  Json wrenches = Json::array();
  for (const Wrench& wrench : spanning) wrenches.push_back(array(wrench));
  return {{"kind", "spanning_wrenches"},
          {"wrenches", wrenches},
          {"text", std::to_string(spanning.size()) + " wrenches positively span the wrench space"}};
}

Json forces_through_origin(const std::vector<Vector2>& forces, const Grasp_2& grasp, const Verdict_json_context& context) {
  Json listed = Json::array();
  for (const Vector2& force : forces) listed.push_back(array(force));
  Json result = {{"kind", "forces_through_origin"}, {"origin", array(grasp.origin)}, {"forces", listed}};
  if (context.forces && context.forces->size() == forces.size()) {
    Json sources = Json::array();
    for (const Force_through_origin& force : *context.forces) {
      Json edges = Json::array({force.first_edge});
      if (force.second_edge >= 0) edges.push_back(force.second_edge);
      sources.push_back({{"edges", edges}, {"configuration", std::string(configuration_name(force.configuration))}});
    }
    result["sources"] = sources;
  }
  result["text"] = std::to_string(forces.size()) + " forces through o = (" + short_number(grasp.origin.x()) + ", " +
                   short_number(grasp.origin.y()) + ") positively span the plane";
  return result;
}

Json unresisted_planar(const Vector3& wrench, const Grasp_2& grasp) {
  const Planar_push push = planar_push(wrench, grasp.origin);
  if (push.pure_torque)
    return {{"kind", "unresisted_torque"},
            {"wrench", array(wrench)},
            {"torque", push.torque},
            {"text", describe_unresisted(push)}};
  return {{"kind", "unresisted_push"},
          {"wrench", array(wrench)},
          {"direction", array(push.direction)},
          {"point", array(push.point)},
          {"text", describe_unresisted(push)}};
}

Json unresisted_spatial(const Vector6& wrench, const Grasp_3& grasp) {
  const Spatial_screw screw = spatial_screw(wrench, grasp.origin);
  if (screw.pure_torque)
    return {{"kind", "unresisted_torque"},
            {"wrench", array(wrench)},
            {"torque", array(screw.torque)},
            {"text", describe_unresisted(screw)}};
  return {{"kind", "unresisted_wrench"},
          {"wrench", array(wrench)},
          {"direction", array(screw.direction)},
          {"point", array(screw.point)},
          {"pitch", screw.pitch},
          {"text", describe_unresisted(screw)}};
}

/// returns the certificate's FC list when the verdict is FC and the list is not empty, its
/// unresisted wrench when the verdict is not FC and there is one, "none" otherwise.
template <class List, class Wrench, class List_json, class Wrench_json>
Json listed_or_unresisted(const Verdict& verdict, const List& list, const std::optional<Wrench>& unresisted,
                          List_json list_json, Wrench_json wrench_json) {
  if (verdict.force_closure()) return list.empty() ? no_certificate(verdict) : list_json(list);
  return unresisted ? wrench_json(*unresisted) : no_certificate(verdict);
}

Json planar_certificate(const Verdict& verdict, const Grasp_2& grasp, const Verdict_json_context& context) {
  auto unresisted = [&](const Vector3& wrench) { return unresisted_planar(wrench, grasp); };
  if (const auto* geometric = std::get_if<Planar_force_certificate>(&verdict.certificate)) {
    auto forces = [&](const std::vector<Vector2>& list) { return forces_through_origin(list, grasp, context); };
    return listed_or_unresisted(verdict, geometric->forces, geometric->unresisted_wrench, forces, unresisted);
  }
  if (const auto* wrenches = std::get_if<Planar_wrench_certificate>(&verdict.certificate))
    return listed_or_unresisted(verdict, wrenches->spanning, wrenches->unresisted_wrench,
                                spanning_wrenches<Vector3>, unresisted);
  return no_certificate(verdict);
}

Json spatial_certificate(const Verdict& verdict, const Grasp_3& grasp) {
  const auto* wrenches = std::get_if<Spatial_wrench_certificate>(&verdict.certificate);
  if (!wrenches) return no_certificate(verdict);
  auto unresisted = [&](const Vector6& wrench) { return unresisted_spatial(wrench, grasp); };
  return listed_or_unresisted(verdict, wrenches->spanning, wrenches->unresisted_wrench, spanning_wrenches<Vector6>,
                              unresisted);
}

/// the per-verdict fields, in their fixed order.
Json verdict_fields(const Verdict& verdict, Json certificate) {
  Json result = Json::object();
  result["force_closure"] = verdict.force_closure();
  result["marginal"] = verdict.marginal();
  result["closure"] = std::string(closure_name(verdict.closure));
  result["method"] = std::string(method_name(verdict.method));
  result["exact"] = verdict.exact;
  if (!verdict.exact) result["tolerance"] = verdict.tolerance;
  result["quality"] = quality_json(verdict.quality);
  result["certificate"] = std::move(certificate);
  if (!verdict.note.empty()) result["note"] = verdict.note;
  return result;
}

Json with_context(const Verdict_json_context& context, const Json& fields) {
  Json result = Json::object();
  if (!context.name.empty()) result["name"] = context.name;
  if (context.line > 0) result["line"] = context.line;
  for (auto it = fields.begin(); it != fields.end(); ++it) result[it.key()] = it.value();
  return result;
}

std::string dump(const Json& json) {
  // Non-finite numbers cannot appear (qualities are filtered, the rest are finite by
  // construction); replace invalid UTF-8 in names rather than throw.
  return json.dump(-1, ' ', false, Json::error_handler_t::replace);
}

template <class Grasp, class Certificate_of>
std::string several(std::span<const Named_verdict> verdicts, const Grasp& grasp, const Verdict_json_context& context,
                    Certificate_of certificate_of) {
  if (verdicts.empty()) throw Error("verdicts_json: no verdict");
  Json methods = Json::object();
  bool agree = true;
  for (const Named_verdict& entry : verdicts) {
    Verdict_json_context own = context;
    if (&entry != &verdicts.front()) own.forces = nullptr;
    methods[entry.key] = verdict_fields(entry.verdict, certificate_of(entry.verdict, own));
    agree = agree && entry.verdict.force_closure() == verdicts.front().verdict.force_closure();
  }
  Json result = with_context(context, verdict_fields(verdicts.front().verdict, certificate_of(verdicts.front().verdict, context)));
  result["methods"] = std::move(methods);
  result["agree"] = agree;
  return dump(result);
}

}  // namespace

std::string verdict_json(const Verdict& verdict, const Grasp_2& grasp, const Verdict_json_context& context) {
  return dump(with_context(context, verdict_fields(verdict, planar_certificate(verdict, grasp, context))));
}

std::string verdict_json(const Verdict& verdict, const Grasp_3& grasp, const Verdict_json_context& context) {
  return dump(with_context(context, verdict_fields(verdict, spatial_certificate(verdict, grasp))));
}

std::string verdicts_json(std::span<const Named_verdict> verdicts, const Grasp_2& grasp,
                          const Verdict_json_context& context) {
  return several(verdicts, grasp, context, [&](const Verdict& verdict, const Verdict_json_context& own) {
    return planar_certificate(verdict, grasp, own);
  });
}

std::string verdicts_json(std::span<const Named_verdict> verdicts, const Grasp_3& grasp,
                          const Verdict_json_context& context) {
  return several(verdicts, grasp, context,
                 [&](const Verdict& verdict, const Verdict_json_context&) { return spatial_certificate(verdict, grasp); });
}

}  // namespace poinsot
