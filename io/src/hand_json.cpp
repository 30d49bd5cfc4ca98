/// Reading `poinsot-hand/1` files (io/hand_json.h; the format of hands-research.md 5.1 as
/// the README documents it): units converted to mm and radians, chains ordered by their
/// parents, DH and URDF joints mapped to the contract's `before * motion * after`, shapes
/// mapped to their centred forms, names resolved to indices, then `validate_hand`.

#include "json_reading.h"

#include <poinsot/geometry/error.h>
#include <poinsot/io/hand_json.h>
#include <poinsot/io/mesh_io.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <optional>

namespace poinsot {

using namespace json_reading;

namespace {

/// Multipliers from the file's units to millimetres and radians.
struct Units {
  double length = 1.0;
  double angle = 1.0;
};

/// returns the value paired with the string `value` among `choices`; fails naming them all
/// ("unknown length unit \"inch\" (expected mm, cm or m)").
template <class Value>
Value read_choice(const Json& value, const Location& where, const std::string& what,
                  std::initializer_list<std::pair<std::string_view, Value>> choices) {
  const std::string name = read_string(value, where);
  for (const auto& [key, result] : choices)
    if (key == name) return result;
  std::string expected;
  std::size_t i = 0;
  for (const auto& choice : choices) {
    expected += std::string(i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + std::string(choice.first);
    ++i;
  }
  where.fail("unknown " + what + " \"" + name + "\" (expected " + expected + ")");
}

Units read_units(const Json& top, const Location& where) {
  const Location at = where.field("units");
  const Json& units = require(top, "units", where);
  require_object(units, R"(an object {"length": "mm"|"cm"|"m", "angle": "deg"|"rad"})", at);
  reject_unknown_fields(units, {"length", "angle"}, at);
  Units result;
  result.length = read_choice<double>(require(units, "length", at), at.field("length"), "length unit",
                                      {{"mm", 1.0}, {"cm", 10.0}, {"m", 1000.0}});
  result.angle = read_choice<double>(require(units, "angle", at), at.field("angle"), "angle unit",
                                     {{"deg", std::numbers::pi / 180.0}, {"rad", 1.0}});
  return result;
}

std::string read_name(const Json& object, const Location& where) {
  const std::string name = read_string(require(object, "name", where), where.field("name"));
  if (name.empty()) where.field("name").fail("a name must not be empty");
  return name;
}

std::vector<std::string> read_strings(const Json& value, const Location& where) {
  require_array(value, "an array of strings", where);
  std::vector<std::string> strings;
  for (std::size_t i = 0; i < value.size(); ++i) strings.push_back(read_string(value[i], where.index(i)));
  return strings;
}

/// `comment` may be a string or an array of strings anywhere; it is ignored.
void check_comment(const Json& object, const Location& where) {
  if (const Json* comment = optional_field(object, "comment"))
    if (!comment->is_string()) read_strings(*comment, where.field("comment"));
}

double read_positive(const Json& value, const Location& where, double scale) {
  const double number = read_number(value, where);
  if (!(number > 0.0)) where.fail("must be > 0, got " + value.dump());
  return number * scale;
}

Vector3 read_length_vector(const Json& value, const Location& where, const Units& units) {
  return read_vector<3>(value, where) * units.length;
}

Vector3 read_direction(const Json& value, const Location& where) {
  const Vector3 direction = read_vector<3>(value, where);
  if (direction.norm() == 0.0) where.fail("direction is zero");
  return direction.normalized();
}

/// URDF's roll-pitch-yaw: `R = Rz(yaw) Ry(pitch) Rx(roll)`.
Eigen::Matrix3d rpy_rotation(const Vector3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vector3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vector3::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d read_rpy(const Json& object, const Location& where, const Units& units) {
  if (const Json* rpy = optional_field(object, "rpy"))
    return rpy_rotation(read_vector<3>(*rpy, where.field("rpy")) * units.angle);
  return Eigen::Matrix3d::Identity();
}

/// a rotation taking the x axis to the unit `direction` (the contract's capsules and cylinders
/// lie along their frame's x axis).
Eigen::Matrix3d rotation_from_x(const Vector3& direction) {
  return Eigen::Quaterniond::FromTwoVectors(Vector3::UnitX(), direction).toRotationMatrix();
}

/// `{"xyz": [...], "rpy": [...]}` (URDF origin) or, for chain bases, `{"xyz": [...],
/// "rotations": [["y", 180], ["z", -90]]}`: rotations about the current frame's axes, composed
/// left to right (GraspIt's `<transform>`). Every field is optional.
Transform3 read_pose(const Json& value, const Location& where, const Units& units, bool allow_rotations) {
  require_object(
      value, allow_rotations ? R"(an object {"xyz", "rpy"} or {"xyz", "rotations"})" : R"(an object {"xyz", "rpy"})",
      where);
  if (allow_rotations)
    reject_unknown_fields(value, {"xyz", "rpy", "rotations", "comment"}, where);
  else
    reject_unknown_fields(value, {"xyz", "rpy", "comment"}, where);
  check_comment(value, where);
  Transform3 pose = Transform3::Identity();
  if (const Json* xyz = optional_field(value, "xyz"))
    pose.translation() = read_length_vector(*xyz, where.field("xyz"), units);
  const Json* rotations = optional_field(value, "rotations");
  if (rotations && optional_field(value, "rpy")) where.fail("give either \"rpy\" or \"rotations\", not both");
  pose.linear() = read_rpy(value, where, units);
  if (rotations) {
    const Location at = where.field("rotations");
    require_array(*rotations, R"(an array of [axis, angle] pairs such as ["y", 180])", at);
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    for (std::size_t i = 0; i < rotations->size(); ++i) {
      const Json& entry = (*rotations)[i];
      const Location here = at.index(i);
      if (!entry.is_array() || entry.size() != 2) here.fail(R"(expected an [axis, angle] pair such as ["y", 180])");
      const Vector3 unit = read_choice<Vector3>(
          entry[0], here.index(0), "axis", {{"x", Vector3::UnitX()}, {"y", Vector3::UnitY()}, {"z", Vector3::UnitZ()}});
      rotation =
          rotation * Eigen::AngleAxisd(read_number(entry[1], here.index(1)) * units.angle, unit).toRotationMatrix();
    }
    pose.linear() = rotation;
  }
  return pose;
}

Hand_shape read_shape(const Json& value, const Location& where, const Units& units,
                      const std::filesystem::path& base_dir) {
  require_object(value, "a shape object", where);
  const std::string type = read_string(require(value, "type", where), where.field("type"));
  const std::set<std::string_view> common = {"type", "role", "comment"};
  auto known = [&](std::initializer_list<std::string_view> own) {
    std::set<std::string_view> fields = common;
    fields.insert(own.begin(), own.end());
    reject_unknown_fields(value, fields, where);
  };
  Hand_shape shape;
  if (type == "box") {
    known({"center", "size", "rpy"});
    const Vector3 size = read_length_vector(require(value, "size", where), where.field("size"), units);
    if (!(size.array() > 0.0).all()) where.field("size").fail("every side must be > 0");
    shape.geometry = Box_shape{size / 2.0};
    if (const Json* center = optional_field(value, "center"))
      shape.pose.translation() = read_length_vector(*center, where.field("center"), units);
    shape.pose.linear() = read_rpy(value, where, units);
  } else if (type == "capsule") {
    known({"p0", "p1", "radius"});
    const Vector3 p0 = read_length_vector(require(value, "p0", where), where.field("p0"), units);
    const Vector3 p1 = read_length_vector(require(value, "p1", where), where.field("p1"), units);
    const double radius = read_positive(require(value, "radius", where), where.field("radius"), units.length);
    const Vector3 segment = p1 - p0;
    shape.geometry = Capsule_shape{radius, segment.norm() / 2.0};
    shape.pose.translation() = (p0 + p1) / 2.0;
    if (segment.norm() > 0.0) shape.pose.linear() = rotation_from_x(segment.normalized());
  } else if (type == "sphere") {
    known({"center", "radius"});
    shape.geometry = Sphere_shape{read_positive(require(value, "radius", where), where.field("radius"), units.length)};
    if (const Json* center = optional_field(value, "center"))
      shape.pose.translation() = read_length_vector(*center, where.field("center"), units);
  } else if (type == "cylinder") {
    known({"center", "axis", "radius", "length"});
    const double radius = read_positive(require(value, "radius", where), where.field("radius"), units.length);
    const double length = read_positive(require(value, "length", where), where.field("length"), units.length);
    shape.geometry = Cylinder_shape{radius, length / 2.0};
    if (const Json* center = optional_field(value, "center"))
      shape.pose.translation() = read_length_vector(*center, where.field("center"), units);
    shape.pose.linear() = rotation_from_x(read_direction(require(value, "axis", where), where.field("axis")));
  } else if (type == "mesh") {
    known({"file", "scale", "origin"});
    const Location at = where.field("file");
    const std::string file = read_string(require(value, "file", where), at);
    if (file.empty()) at.fail("a mesh file name must not be empty");
    double scale = 1.0;
    if (const Json* given = optional_field(value, "scale")) scale = read_positive(*given, where.field("scale"), 1.0);
    const std::filesystem::path path =
        std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : base_dir / file;
    Mesh_load_options options;
    options.scale = scale * units.length;
    Loaded_mesh loaded;
    try {
      loaded = load_mesh(path.string(), options);
    } catch (const Error& error) {
      at.fail(error.what());
    }
    if (!loaded.report.closed)
      at.fail("mesh '" + file + "' is not closed (" + std::to_string(loaded.report.boundary_edges) + " boundary and " +
              std::to_string(loaded.report.non_manifold_edges) +
              " non-manifold edges): a collision shape must be a closed surface");
    shape.geometry = Mesh_shape{file, std::make_shared<const Triangle_mesh>(std::move(loaded.mesh))};
    if (const Json* origin = optional_field(value, "origin"))
      shape.pose = read_pose(*origin, where.field("origin"), units, false);
  } else {
    where.field("type").fail("unknown shape type \"" + type + "\" (expected box, capsule, sphere, cylinder or mesh)");
  }
  if (const Json* role = optional_field(value, "role"))
    shape.pad = read_choice<bool>(*role, where.field("role"), "role", {{"pad", true}});
  check_comment(value, where);
  return shape;
}

/// reads the fields a palm and a chain link share (everything but `after`).
Hand_link read_link(const Json& value, const Location& where, const Units& units, const std::filesystem::path& base_dir,
                    bool is_palm) {
  require_object(value, "a link object", where);
  if (is_palm)
    reject_unknown_fields(value, {"name", "shapes", "contact", "model", "mu", "torsion", "comment"}, where);
  else
    reject_unknown_fields(value, {"name", "after", "shapes", "contact", "model", "mu", "torsion", "comment"}, where);
  check_comment(value, where);
  Hand_link link;
  link.name = read_name(value, where);
  if (const Json* shapes = optional_field(value, "shapes")) {
    const Location at = where.field("shapes");
    require_array(*shapes, "an array of shapes", at);
    for (std::size_t i = 0; i < shapes->size(); ++i)
      link.shapes.push_back(read_shape((*shapes)[i], at.index(i), units, base_dir));
  }
  if (const Json* contact = optional_field(value, "contact"))
    link.contact = read_boolean(*contact, where.field("contact"));
  if (const Json* model = optional_field(value, "model"))
    link.model = read_choice<Contact_model>(*model, where.field("model"), "contact model",
                                            {{"hard", Contact_model::hard}, {"soft", Contact_model::soft}});
  if (const Json* mu = optional_field(value, "mu")) {
    const double friction = read_number(*mu, where.field("mu"));
    if (friction < 0.0) where.field("mu").fail("mu must be >= 0, got " + mu->dump());
    link.mu = friction;
  }
  if (const Json* torsion = optional_field(value, "torsion")) {
    if (link.model != Contact_model::soft)
      where.field("torsion").fail(R"(torsion is for soft links only (add "model": "soft"))");
    link.torsion = read_positive(*torsion, where.field("torsion"), units.length);
  } else if (link.model == Contact_model::soft) {
    where.fail("a soft link needs \"torsion\" (the torsional friction gamma, a length)");
  }
  return link;
}

/// A DOF as read: the values are in the file's units until the joints say which.
struct Read_dof {
  Hand_dof dof;
  Location where;
};

std::vector<Read_dof> read_dofs(const Json& top, const Location& where) {
  const Location at = where.field("dofs");
  const Json& dofs = require(top, "dofs", where);
  require_array(dofs, "an array of DOF objects", at);
  std::vector<Read_dof> result;
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    const Location here = at.index(i);
    const Json& value = dofs[i];
    require_object(value, "a DOF object", here);
    reject_unknown_fields(value, {"name", "min", "max", "close", "coupling", "comment"}, here);
    check_comment(value, here);
    Hand_dof dof;
    dof.name = read_name(value, here);
    for (const Read_dof& other : result)
      if (other.dof.name == dof.name) here.field("name").fail("two DOFs are called '" + dof.name + "'");
    dof.min = read_number(require(value, "min", here), here.field("min"));
    dof.max = read_number(require(value, "max", here), here.field("max"));
    if (dof.min > dof.max) here.field("max").fail("max must be >= min");
    dof.close = read_integer(require(value, "close", here), here.field("close"));
    if (dof.close < -1 || dof.close > 1)
      here.field("close").fail("close must be -1, 0 or 1, got " + std::to_string(dof.close));
    if (const Json* coupling = optional_field(value, "coupling"))
      dof.coupling = read_choice<Dof_coupling>(*coupling, here.field("coupling"), "coupling",
                                               {{"rigid", Dof_coupling::rigid},
                                                {"breakaway", Dof_coupling::breakaway},
                                                {"independent", Dof_coupling::independent}});
    result.push_back({dof, here});
  }
  return result;
}

std::string name_list(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return list.empty() ? "none" : list;
}

/// A joint as read, with its limits possibly still to default from its DOF.
struct Read_joint {
  Hand_joint joint;
  bool has_limits = false;
  Location where;
};

Read_joint read_joint(const Json& value, const Location& where, const Units& units, const std::vector<Read_dof>& dofs) {
  require_object(value, "a joint object", where);
  reject_unknown_fields(value, {"name", "type", "dh", "origin", "axis", "dof", "ratio", "offset", "limits", "comment"},
                        where);
  check_comment(value, where);
  Read_joint read{{}, false, where};
  Hand_joint& joint = read.joint;
  joint.name = read_name(value, where);
  joint.type = read_choice<Joint_type>(
      require(value, "type", where), where.field("type"), "joint type",
      {{"revolute", Joint_type::revolute}, {"prismatic", Joint_type::prismatic}, {"fixed", Joint_type::fixed}});
  const bool moving = joint.type != Joint_type::fixed;
  // Values of this joint (offset, limits) are angles for a revolute joint, lengths for a prismatic one.
  const double value_unit = joint.type == Joint_type::prismatic ? units.length : units.angle;

  const Json* dh = optional_field(value, "dh");
  const Json* origin = optional_field(value, "origin");
  const Json* axis = optional_field(value, "axis");
  if (dh && (origin || axis)) where.fail("give either \"dh\" or \"origin\" and \"axis\", not both");
  if (dh) {
    const Location at = where.field("dh");
    require_object(*dh, R"(an object {"theta", "d", "a", "alpha"})", at);
    reject_unknown_fields(*dh, {"theta", "d", "a", "alpha"}, at);
    auto parameter = [&](std::string_view name, double scale) {
      const Json* given = optional_field(*dh, name);
      return given ? read_number(*given, at.field(name)) * scale : 0.0;
    };
    if (joint.type == Joint_type::revolute && optional_field(*dh, "theta"))
      at.field("theta").fail("theta is a revolute joint's variable: give its constant part as the joint's \"offset\"");
    if (joint.type == Joint_type::prismatic && optional_field(*dh, "d"))
      at.field("d").fail("d is a prismatic joint's variable: give its constant part as the joint's \"offset\"");
    const double theta = parameter("theta", units.angle), d = parameter("d", units.length);
    const double a = parameter("a", units.length), alpha = parameter("alpha", units.angle);
    const Transform3 rz(Eigen::AngleAxisd(theta, Vector3::UnitZ()));
    const Transform3 tz(Eigen::Translation3d(0.0, 0.0, d));
    const Transform3 tx_rx = Eigen::Translation3d(a, 0.0, 0.0) * Eigen::AngleAxisd(alpha, Vector3::UnitX());
    joint.axis = Vector3::UnitZ();
    switch (joint.type) {
      case Joint_type::revolute:  // theta = q + offset
        joint.after = tz * tx_rx;
        break;
      case Joint_type::prismatic:  // d = q + offset
        joint.before = rz;
        joint.after = tx_rx;
        break;
      case Joint_type::fixed:
        joint.before = rz * tz * tx_rx;
        break;
    }
  } else {
    if (origin) joint.before = read_pose(*origin, where.field("origin"), units, false);
    if (moving)
      joint.axis = read_direction(require(value, "axis", where), where.field("axis"));
    else if (axis)
      where.field("axis").fail("a fixed joint has no axis");
    if (!origin && !moving) where.fail(R"(a fixed joint needs "dh" or "origin")");
  }

  if (!moving) {
    for (const char* field : {"dof", "ratio", "offset", "limits"})
      if (optional_field(value, field)) where.field(field).fail("a fixed joint has no " + std::string(field));
    return read;
  }
  const Location dof_at = where.field("dof");
  const std::string dof_name = read_string(require(value, "dof", where), dof_at);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    if (dofs[i].dof.name == dof_name) joint.dof = static_cast<int>(i);
    names.push_back(dofs[i].dof.name);
  }
  if (joint.dof < 0) dof_at.fail("no DOF called '" + dof_name + "' (the DOFs are " + name_list(names) + ")");
  if (const Json* ratio = optional_field(value, "ratio")) {
    joint.ratio = read_number(*ratio, where.field("ratio"));
    if (joint.ratio == 0.0) where.field("ratio").fail("ratio must not be 0 (use a fixed joint)");
  }
  if (const Json* offset = optional_field(value, "offset"))
    joint.offset = read_number(*offset, where.field("offset")) * value_unit;
  if (const Json* limits = optional_field(value, "limits")) {
    const Location at = where.field("limits");
    if (!limits->is_array() || limits->size() != 2) at.fail("expected [lower, upper]");
    joint.lower = read_number((*limits)[0], at.index(0)) * value_unit;
    joint.upper = read_number((*limits)[1], at.index(1)) * value_unit;
    if (joint.lower > joint.upper) at.fail("lower must be <= upper");
    read.has_limits = true;
  }
  return read;
}

/// A chain as read: its joints in order and the link after each.
struct Read_chain {
  std::string name;
  std::string parent;  ///< a link name; empty for the palm
  Location where;
  std::vector<Read_joint> joints;
  std::vector<Hand_link> links;  ///< `links[k]` comes after `joints[k]`
};

Read_chain read_chain(const Json& value, const Location& where, const Units& units, const std::vector<Read_dof>& dofs,
                      const std::filesystem::path& base_dir) {
  require_object(value, "a chain object", where);
  reject_unknown_fields(value, {"name", "parent", "base", "joints", "links", "comment"}, where);
  check_comment(value, where);
  Read_chain chain{read_name(value, where), "", where, {}, {}};
  if (const Json* parent = optional_field(value, "parent")) chain.parent = read_string(*parent, where.field("parent"));
  Transform3 base = Transform3::Identity();
  if (const Json* given = optional_field(value, "base")) base = read_pose(*given, where.field("base"), units, true);

  const Location joints_at = where.field("joints");
  const Json& joints = require(value, "joints", where);
  require_array(joints, "an array of joints", joints_at);
  if (joints.empty()) joints_at.fail("a chain needs at least one joint");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    chain.joints.push_back(read_joint(joints[i], joints_at.index(i), units, dofs));
    for (std::size_t k = 0; k < i; ++k)
      if (chain.joints[k].joint.name == chain.joints[i].joint.name)
        joints_at.index(i).field("name").fail("two joints of this chain are called '" + chain.joints[i].joint.name +
                                              "'");
  }
  // The chain's base transform is folded into its first joint's `before` (hand.h).
  chain.joints.front().joint.before = base * chain.joints.front().joint.before;

  const Location links_at = where.field("links");
  const Json& links = require(value, "links", where);
  require_array(links, "an array of links", links_at);
  std::vector<std::optional<Hand_link>> after(chain.joints.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Location here = links_at.index(i);
    Hand_link link = read_link(links[i], here, units, base_dir, false);
    const std::string joint_name = read_string(require(links[i], "after", here), here.field("after"));
    std::size_t k = 0;
    while (k < chain.joints.size() && chain.joints[k].joint.name != joint_name) ++k;
    if (k == chain.joints.size()) {
      std::vector<std::string> names;
      for (const Read_joint& joint : chain.joints) names.push_back(joint.joint.name);
      here.field("after").fail("no joint called '" + joint_name + "' in chain '" + chain.name + "' (its joints are " +
                               name_list(names) + ")");
    }
    if (after[k])
      here.field("after").fail("joint '" + joint_name + "' already has link '" + after[k]->name + "' after it");
    after[k] = std::move(link);
  }
  for (std::size_t k = 0; k < after.size(); ++k) {
    if (!after[k])
      links_at.fail("joint '" + chain.joints[k].joint.name +
                    "' has no link after it (add {\"name\": ..., \"after\": \"" + chain.joints[k].joint.name +
                    "\"}; a link may have no shapes)");
    chain.links.push_back(std::move(*after[k]));
  }
  return chain;
}

/// returns the chains in an order where each chain's parent link is the palm or a link of an
/// earlier chain; fails on a parent that names no link and on a cycle.
std::vector<std::size_t> chain_order(const std::vector<Read_chain>& chains, const std::string& palm) {
  std::map<std::string, std::size_t> owner;  // link name -> chain index
  for (std::size_t c = 0; c < chains.size(); ++c)
    for (const Hand_link& link : chains[c].links) owner[link.name] = c;
  std::vector<std::optional<std::size_t>> parent(chains.size());
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const std::string& name = chains[c].parent;
    if (name.empty() || name == palm) continue;
    const auto it = owner.find(name);
    if (it == owner.end()) chains[c].where.field("parent").fail("no link called '" + name + "'");
    if (it->second == c) chains[c].where.field("parent").fail("'" + name + "' is a link of this chain itself");
    parent[c] = it->second;
  }
  std::vector<std::size_t> order;
  std::vector<int> state(chains.size(), 0);  // 0 unvisited, 1 on the current path, 2 placed
  for (std::size_t start = 0; start < chains.size(); ++start) {
    std::vector<std::size_t> path;
    std::size_t c = start;
    while (state[c] == 0 && parent[c]) {  // walk up to a placed chain, the palm, or a cycle
      state[c] = 1;
      path.push_back(c);
      c = *parent[c];
    }
    if (state[c] == 1) {
      std::string cycle = chains[c].name;
      for (auto it = std::find(path.begin(), path.end(), c); it != path.end(); ++it)
        cycle += " -> " + chains[parent[*it].value()].name;
      chains[c].where.field("parent").fail("the chains' parents form a cycle (" + cycle + ")");
    }
    if (state[c] == 0) {
      state[c] = 2;
      order.push_back(c);
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      state[*it] = 2;
      order.push_back(*it);
    }
  }
  return order;
}

int link_index_of(const Hand& hand, const std::string& name, const Location& where) {
  const int index = hand.link_index(name);
  if (index < 0) where.fail("no link called '" + name + "'");
  return index;
}

int dof_index_of(const Hand& hand, const std::string& name, const Location& where) {
  const int index = hand.dof_index(name);
  if (index < 0) {
    std::vector<std::string> names;
    for (const Hand_dof& dof : hand.dofs) names.push_back(dof.name);
    where.fail("no DOF called '" + name + "' (the DOFs are " + name_list(names) + ")");
  }
  return index;
}

std::vector<int> read_dof_list(const Json& value, const Location& where, const Hand& hand) {
  const std::vector<std::string> names = read_strings(value, where);
  std::vector<int> indices;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int index = dof_index_of(hand, names[i], where.index(i));
    if (std::find(indices.begin(), indices.end(), index) != indices.end())
      where.index(i).fail("DOF '" + names[i] + "' is listed twice");
    indices.push_back(index);
  }
  return indices;
}

void read_search(const Json& top, const Location& root, Hand& hand, const Units& units,
                 const std::vector<double>& dof_units) {
  Hand_search& search = hand.search;
  search.closing_dofs.clear();
  for (std::size_t d = 0; d < hand.dofs.size(); ++d)
    if (hand.dofs[d].close != 0) search.closing_dofs.push_back(static_cast<int>(d));
  // The open hand by default: a closing DOF at its opening end (thesis l. 1631: "the hand is
  // fully open"; l. 1821: the joints at their lower limits), any other DOF at the value of its
  // range nearest to 0 (a spread).
  search.open_posture.clear();
  for (const Hand_dof& dof : hand.dofs)
    search.open_posture.push_back(dof.close > 0   ? dof.min
                                  : dof.close < 0 ? dof.max
                                                  : std::clamp(0.0, dof.min, dof.max));

  const Json* given = optional_field(top, "search");
  const Location where = root.field("search");
  if (given) {
    require_object(*given, "a search object", where);
    reject_unknown_fields(
        *given, {"preshape_dofs", "closing_dofs", "open_posture", "d_back", "mu", "cone_edges", "posture", "comment"},
        where);
    check_comment(*given, where);
    if (const Json* value = optional_field(*given, "preshape_dofs"))
      search.preshape_dofs = read_dof_list(*value, where.field("preshape_dofs"), hand);
    if (const Json* value = optional_field(*given, "closing_dofs")) {
      const Location at = where.field("closing_dofs");
      search.closing_dofs = read_dof_list(*value, at, hand);
      for (std::size_t i = 0; i < search.closing_dofs.size(); ++i)
        if (hand.dofs[search.closing_dofs[i]].close == 0)
          at.index(i).fail("DOF '" + hand.dofs[search.closing_dofs[i]].name + "' has close 0: it does not close");
    }
    if (const Json* value = optional_field(*given, "open_posture")) {
      const Location at = where.field("open_posture");
      require_object(*value, R"(an object {"DOF name": value, ...})", at);
      for (auto it = value->begin(); it != value->end(); ++it) {
        const Location here = at.field(it.key());
        const int d = dof_index_of(hand, it.key(), here);
        const double open = read_number(it.value(), here) * dof_units[d];
        const Hand_dof& dof = hand.dofs[d];
        if (open < dof.min || open > dof.max) here.fail("outside the DOF's range [min, max]");
        search.open_posture[d] = open;
      }
    }
    if (const Json* value = optional_field(*given, "d_back"))
      search.d_back = read_positive(*value, where.field("d_back"), units.length);
    if (const Json* value = optional_field(*given, "mu")) {
      search.mu = read_number(*value, where.field("mu"));
      if (search.mu < 0.0) where.field("mu").fail("mu must be >= 0, got " + value->dump());
    }
    if (const Json* value = optional_field(*given, "cone_edges")) {
      search.cone_edges = read_integer(*value, where.field("cone_edges"));
      if (search.cone_edges < 3)
        where.field("cone_edges").fail("a friction pyramid needs at least 3 edges, got " + value->dump());
    }
    if (const Json* value = optional_field(*given, "posture"))
      search.posture =
          read_choice<std::string>(*value, where.field("posture"), "posture",
                                   {{"barrett", "barrett"}, {"pose", "pose"}, {"four-finger", "four-finger"}});
  }
  // The parameterisations fix how many preshape variables there are (SPEC 8).
  const std::size_t preshapes = search.preshape_dofs.size();
  const std::size_t expected = search.posture == "barrett" ? 1 : search.posture == "four-finger" ? 4 : 0;
  if (preshapes != expected) {
    const char* which = search.posture == "barrett"       ? "the spread q4 (eq. 5.4)"
                        : search.posture == "four-finger" ? "the spreads l2, l5, l8, l11 (eq. 5.9)"
                                                          : "none (the 6 pose variables only)";
    where.field("preshape_dofs")
        .fail("posture \"" + search.posture + "\" needs " + std::to_string(expected) + " preshape DOFs, " + which +
              ", got " + std::to_string(preshapes));
  }
}

Hand read_hand(const Json& top, const std::string& source, const std::filesystem::path& base_dir) {
  const Location root(source + ": ", "");
  require_object(top, "a hand object", root);
  reject_unknown_fields(top,
                        {"format", "name", "units", "sources", "notes", "comment", "palm", "approach", "tcp", "dofs",
                         "chains", "ignore_pairs", "search"},
                        root);
  check_comment(top, root);
  const std::string format = read_string(require(top, "format", root), root.field("format"));
  if (format != "poinsot-hand/1")
    root.field("format").fail("unsupported format \"" + format + "\" (expected poinsot-hand/1)");
  Hand hand;
  hand.name = read_name(top, root);
  const Units units = read_units(top, root);
  if (const Json* value = optional_field(top, "sources")) hand.sources = read_strings(*value, root.field("sources"));
  if (const Json* value = optional_field(top, "notes")) hand.notes = read_strings(*value, root.field("notes"));

  std::vector<Read_dof> dofs = read_dofs(top, root);
  hand.links.push_back(read_link(require(top, "palm", root), root.field("palm"), units, base_dir, true));

  std::vector<Read_chain> chains;
  if (const Json* value = optional_field(top, "chains")) {
    const Location at = root.field("chains");
    require_array(*value, "an array of chains", at);
    for (std::size_t i = 0; i < value->size(); ++i) {
      chains.push_back(read_chain((*value)[i], at.index(i), units, dofs, base_dir));
      for (std::size_t k = 0; k < i; ++k)
        if (chains[k].name == chains[i].name)
          at.index(i).field("name").fail("two chains are called '" + chains[i].name + "'");
    }
  }
  // Names are unique per kind across the hand.
  {
    std::map<std::string, std::string> links = {{hand.links[0].name, "palm.name"}}, joints;
    for (const Read_chain& chain : chains) {
      for (std::size_t k = 0; k < chain.links.size(); ++k) {
        const auto [it, inserted] = links.try_emplace(chain.links[k].name, chain.where.path());
        if (!inserted)
          chain.where.field("links").fail("link name '" + chain.links[k].name + "' is used twice (also in " +
                                          it->second + ")");
      }
      for (const Read_joint& joint : chain.joints) {
        const auto [it, inserted] = joints.try_emplace(joint.joint.name, chain.where.path());
        if (!inserted)
          joint.where.field("name").fail("joint name '" + joint.joint.name + "' is used twice (also in " + it->second +
                                         ")");
      }
    }
  }

  std::vector<bool> has_limits;  // per hand joint: the file gave its limits
  for (const std::size_t c : chain_order(chains, hand.links[0].name)) {
    Read_chain& chain = chains[c];
    int parent = chain.parent.empty() ? 0 : hand.link_index(chain.parent);
    for (std::size_t k = 0; k < chain.joints.size(); ++k) {
      Hand_joint joint = chain.joints[k].joint;
      joint.parent_link = parent;
      joint.child_link = static_cast<int>(hand.links.size());
      Hand_link link = std::move(chain.links[k]);
      link.parent_joint = static_cast<int>(hand.joints.size());
      hand.links.push_back(std::move(link));
      hand.joints.push_back(joint);
      has_limits.push_back(chain.joints[k].has_limits);
      parent = joint.child_link;
    }
  }

  // Each DOF takes the unit of the joints it drives: an angle for revolute, a length for prismatic.
  std::vector<double> dof_units(dofs.size(), 1.0);
  for (std::size_t d = 0; d < dofs.size(); ++d) {
    std::vector<const Hand_joint*> driven;
    for (const Hand_joint& joint : hand.joints)
      if (joint.dof == static_cast<int>(d)) driven.push_back(&joint);
    if (driven.empty()) dofs[d].where.fail("DOF '" + dofs[d].dof.name + "' drives no joint");
    for (const Hand_joint* joint : driven)
      if (joint->type != driven.front()->type)
        dofs[d].where.fail("DOF '" + dofs[d].dof.name + "' drives both revolute and prismatic joints ('" +
                           driven.front()->name + "', '" + joint->name + "'): its unit would be ambiguous");
    if (dofs[d].dof.coupling == Dof_coupling::independent && driven.size() > 1)
      dofs[d]
          .where.field("coupling")
          .fail("an independent DOF drives one joint, '" + dofs[d].dof.name + "' drives " +
                std::to_string(driven.size()) + " (use rigid or breakaway)");
    dof_units[d] = driven.front()->type == Joint_type::prismatic ? units.length : units.angle;
    dofs[d].dof.min *= dof_units[d];
    dofs[d].dof.max *= dof_units[d];
    hand.dofs.push_back(dofs[d].dof);
  }
  // Joint limits default to the DOF's range through the ratio.
  for (std::size_t j = 0; j < hand.joints.size(); ++j) {
    Hand_joint& joint = hand.joints[j];
    if (joint.type == Joint_type::fixed || has_limits[j]) continue;
    const Hand_dof& dof = hand.dofs[joint.dof];
    joint.lower = std::min(joint.ratio * dof.min, joint.ratio * dof.max);
    joint.upper = std::max(joint.ratio * dof.min, joint.ratio * dof.max);
  }

  if (const Json* value = optional_field(top, "ignore_pairs")) {
    const Location at = root.field("ignore_pairs");
    require_array(*value, "an array of [link, link] pairs", at);
    for (std::size_t i = 0; i < value->size(); ++i) {
      const Location here = at.index(i);
      const Json& pair = (*value)[i];
      if (!pair.is_array() || pair.size() != 2) here.fail("expected a [link, link] pair of names");
      const int a = link_index_of(hand, read_string(pair[0], here.index(0)), here.index(0));
      const int b = link_index_of(hand, read_string(pair[1], here.index(1)), here.index(1));
      if (a == b) here.fail("a link is paired with itself");
      hand.ignore_pairs.emplace_back(a, b);
    }
  }
  if (const Json* value = optional_field(top, "approach")) {
    const Location at = root.field("approach");
    require_object(*value, R"(an object {"origin": [x, y, z], "direction": [x, y, z]})", at);
    reject_unknown_fields(*value, {"origin", "direction", "comment"}, at);
    check_comment(*value, at);
    if (const Json* origin = optional_field(*value, "origin"))
      hand.approach_origin = read_length_vector(*origin, at.field("origin"), units);
    if (const Json* direction = optional_field(*value, "direction"))
      hand.approach_direction = read_direction(*direction, at.field("direction"));
  }
  if (const Json* value = optional_field(top, "tcp")) {
    const Location at = root.field("tcp");
    require_object(*value, R"(an object {"xyz": [x, y, z]})", at);
    reject_unknown_fields(*value, {"xyz", "comment"}, at);
    check_comment(*value, at);
    hand.tcp = read_length_vector(require(*value, "xyz", at), at.field("xyz"), units);
  }
  read_search(top, root, hand, units, dof_units);

  try {
    validate_hand(hand);
  } catch (const Error& error) {
    throw Error(source + ": " + error.what());
  }
  return hand;
}

}  // namespace

Hand parse_hand(std::string_view json, const std::string& source_name, const std::filesystem::path& base_dir) {
  Json document;
  try {
    document = Json::parse(json.begin(), json.end());
  } catch (const Json::exception& error) {
    throw Error(source_name + ": " + malformed(json, error));
  }
  return read_hand(document, source_name, base_dir);
}

Hand load_hand(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw Error(path.string() + ": no such file");
  return parse_hand(read_text_file(path.string(), "a hand file"), path.string(), path.parent_path());
}

}  // namespace poinsot
