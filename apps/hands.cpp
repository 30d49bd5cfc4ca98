/// `poinsot hands [--hand NAME|FILE]`: the built-in hands (io/hand_json.h, `data/hands/`), or
/// one hand file checked and described (SPEC 8; the README's "Hand files"). One JSON line per
/// hand on stdout, in millimetres and radians: its DOFs with their ranges, its joints and
/// links, the closing and preshape DOFs, the open posture, the approach, and its sources. A
/// bad hand file exits 2 with one line naming the file and the field.

#include "command_registry.h"

#include <poinsot/geometry/hand.h>
#include <poinsot/io/hand_json.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <memory>

namespace poinsot::apps {
namespace {

using Json = nlohmann::ordered_json;

Json vector_json(const Vector3& v) { return Json::array({v.x() + 0.0, v.y() + 0.0, v.z() + 0.0}); }

std::string_view joint_type_name(Joint_type type) {
  switch (type) {
    case Joint_type::revolute:
      return "revolute";
    case Joint_type::prismatic:
      return "prismatic";
    case Joint_type::fixed:
      return "fixed";
  }
  return "fixed";
}

std::string_view coupling_name(Dof_coupling coupling) {
  switch (coupling) {
    case Dof_coupling::rigid:
      return "rigid";
    case Dof_coupling::breakaway:
      return "breakaway";
    case Dof_coupling::independent:
      return "independent";
  }
  return "rigid";
}

std::string_view shape_name(const Shape_geometry& geometry) {
  static constexpr std::string_view names[] = {"box", "capsule", "cylinder", "sphere", "mesh"};
  return names[geometry.index()];
}

/// the unit of a joint's or DOF's values.
std::string_view value_unit(Joint_type type) { return type == Joint_type::prismatic ? "mm" : "rad"; }

Json dof_names(const Hand& hand, const std::vector<int>& dofs) {
  Json names = Json::array();
  for (const int d : dofs) names.push_back(hand.dofs[d].name);
  return names;
}

/// describes `hand`; `argument` is what `--hand` takes to load it, `file` where it comes from.
Json describe(const Hand& hand, const std::string& argument, const std::string& file) {
  Json result;
  result["hand"] = argument;
  result["name"] = hand.name;
  result["file"] = file;
  result["units"] = {{"length", "mm"}, {"angle", "rad"}};
  Json dofs = Json::array();
  for (std::size_t d = 0; d < hand.dofs.size(); ++d) {
    const Hand_dof& dof = hand.dofs[d];
    dofs.push_back({{"name", dof.name},
                    {"unit", value_unit(dof_joint_type(hand, static_cast<int>(d)))},
                    {"min", dof.min},
                    {"max", dof.max},
                    {"close", dof.close},
                    {"coupling", coupling_name(dof.coupling)},
                    {"open", hand.search.open_posture[d]}});
  }
  result["dofs"] = dofs;
  Json joints = Json::array();
  for (const Hand_joint& joint : hand.joints) {
    Json entry = {{"name", joint.name},
                  {"type", joint_type_name(joint.type)},
                  {"parent", hand.links[joint.parent_link].name},
                  {"child", hand.links[joint.child_link].name}};
    if (joint.type != Joint_type::fixed) {
      entry["dof"] = hand.dofs[joint.dof].name;
      entry["ratio"] = joint.ratio;
      entry["offset"] = joint.offset;
      entry["limits"] = Json::array({joint.lower, joint.upper});
    }
    joints.push_back(entry);
  }
  result["joints"] = joints;
  Json links = Json::array();
  for (const Hand_link& link : hand.links) {
    Json shapes = Json::array();
    bool pad = false;
    for (const Hand_shape& shape : link.shapes) {
      shapes.push_back(shape_name(shape.geometry));
      pad = pad || shape.pad;
    }
    Json entry = {{"name", link.name},
                  {"parent_joint", link.parent_joint < 0 ? Json() : Json(hand.joints[link.parent_joint].name)},
                  {"shapes", shapes},
                  {"pad", pad},
                  {"contact", link.contact},
                  {"model", contact_model_name(link.model)},
                  {"mu", link.mu.value_or(hand.search.mu)}};
    if (link.model == Contact_model::soft) entry["torsion"] = link.torsion;
    links.push_back(entry);
  }
  result["links"] = links;
  result["closing_dofs"] = dof_names(hand, hand.search.closing_dofs);
  result["preshape_dofs"] = dof_names(hand, hand.search.preshape_dofs);
  result["posture"] = hand.search.posture;
  result["approach"] = {{"origin", vector_json(hand.approach_origin)},
                        {"direction", vector_json(hand.approach_direction)}};
  if (hand.tcp) result["tcp"] = vector_json(*hand.tcp);
  result["d_back"] = hand.search.d_back;
  result["mu"] = hand.search.mu;
  result["cone_edges"] = hand.search.cone_edges;
  result["sources"] = hand.sources;
  result["notes"] = hand.notes;
  return result;
}

int run_hands(const std::string& hand_argument) {
  // Everything is loaded before anything is printed: bad input leaves no output.
  std::string output;
  if (hand_argument.empty()) {
    for (const std::string& name : builtin_hand_names())
      output += describe(builtin_hand(name), name, "data/hands/" + name + ".json").dump() + "\n";
  } else {
    const std::vector<std::string> names = builtin_hand_names();
    const bool builtin = std::find(names.begin(), names.end(), hand_argument) != names.end();
    const Hand hand = hand_by_name_or_file(hand_argument);
    output =
        describe(hand, hand_argument, builtin ? "data/hands/" + hand_argument + ".json" : hand_argument).dump() + "\n";
  }
  std::cout << output << std::flush;
  return 0;
}

const Command_registration registration(
    "", "hands", "the built-in robot hands, or one hand file checked and described, as JSON lines",
    [](CLI::App& command) {
      auto hand = std::make_shared<std::string>();
      command.add_option("--hand", *hand,
                         "a built-in hand name (parallel-jaw, barrett, four-finger) or a poinsot-hand/1 file to check "
                         "and describe; without it every built-in hand is listed");
      command.footer(
          "Output: one JSON line per hand (mm and rad): hand (the --hand value), name, file, units, dofs (unit, "
          "min, max, close, coupling, open), joints, links (shapes, pad, contact, model, mu, torsion), "
          "closing_dofs, preshape_dofs, posture, approach, tcp, d_back, mu, cone_edges, sources, notes. "
          "Exit status 0, or 2 with one line on stderr naming the file and the field of a bad hand file.");
      return [hand] { return run_hands(*hand); };
    });

}  // namespace
}  // namespace poinsot::apps
