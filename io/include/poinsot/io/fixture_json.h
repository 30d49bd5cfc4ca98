#pragma once
/// \file fixture_json.h
/// Fixture layout files and fixture reports (SPEC 11; `poinsot fixture analyse`).
///
/// A layout is the grasp problem JSON (grasp_json.h) with a role per contact and loads:
///
///   {"dimension": 3, "name": "3-2-1 block", "origin": [x, y, z],
///    "contacts": [{"point": [x, y, z], "normal": [nx, ny, nz], "role": "locator"}, ...,
///                 {"point": [...], "normal": [...], "role": "clamp"}],
///    "loads": [{"name": "drill", "force": [fx, fy, fz], "point": [x, y, z], "torque": [tx, ty, tz]}],
///    "gravity": {"mass": 2.5, "centre_of_mass": [x, y, z], "acceleration": [0, 0, -9.81]},
///    "limits": {"clamp_force": 500, "locator_reaction": 2000}}
///
/// Contacts are frictionless (a fixture's locators and clamps, SPEC 11): `mu`, if given at
/// the top level or in a contact, must be 0. `role` is "locator" (the default) or "clamp".
/// 2D layouts may give `object.polygon` (drawn, and its area centroid is the default origin
/// and centre of mass); otherwise the origin defaults to the contacts' centroid and the
/// centre of mass to the origin. A 2D torque is a number. `gravity.acceleration` defaults to
/// (0, -9.81) in 2D and (0, 0, -9.81) in 3D, in the file's units. The loads the clamps must
/// resist: each machining load combined with gravity (named "drill + gravity"), and gravity
/// alone; without gravity the machining loads; without either, none. Any other field is
/// rejected. One layout, or JSON Lines with one layout per line; errors name the file, the
/// line (JSON Lines) and the field, on one line.

#include <poinsot/closure/fixture.h>
#include <poinsot/geometry/polygon.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace poinsot {

/// A layout with its loads and limits, in dimension D.
template <int D>
struct Fixture_spec {
  Fixture_layout<D> layout;
  std::vector<Fixture_load<D>> loads;  ///< the loads to resist (gravity combined as the file comment says)
  Clamp_limits limits;
};

struct Fixture_problem {
  std::size_t line = 1;
  std::string name;
  std::variant<Fixture_spec<2>, Fixture_spec<3>> content;
  std::optional<Polygon_2> polygon;  ///< 2D `object.polygon`, if given
  [[nodiscard]] int dimension() const { return content.index() == 0 ? 2 : 3; }
};

/// parses layouts (one JSON object or JSON Lines); `source` names the input in messages.
std::vector<Fixture_problem> parse_fixture_layouts(std::string_view text, const std::string& source);

/// reads layouts from the file at `path` ("-": standard input).
std::vector<Fixture_problem> read_fixture_layouts(const std::string& path);

/// reads a load file (`{"loads": [...], "gravity": {...}}`, the layout's fields) for layouts
/// of dimension D with the given default centre of mass; the loads replace a layout's own.
template <int D>
std::vector<Fixture_load<D>> read_fixture_loads(const std::string& path, const Eigen::Matrix<double, D, 1>& centre_of_mass);

/// What `fixture_report_json` reports.
struct Fixture_report {
  Locating_analysis analysis;
  std::optional<Locating_accuracy> accuracy;  ///< nothing when the layout is not deterministic
  std::string accuracy_note;                  ///< why there is no accuracy (printed as `accuracy_note`)
  Clamp_plan clamp;
  std::vector<std::string> load_names;
};

/// returns the report of one layout as one line of JSON (no newline): the fixed fields
/// `rank`, `deterministic`, `free_motions`, `form_closure`, `accuracy` (with `d_optimality`
/// and `condition_number`) and `clamp` (`feasible`, `forces`, `reactions`), the rest as the
/// README documents, and `problem`: the layout as a grasp problem (`mu` 0) that `check2d` or
/// `check3d` accepts unchanged.
std::string fixture_report_json(const Fixture_problem& problem, const Fixture_report& report);

}  // namespace poinsot
