/// \file fixture.cpp
/// `poinsot fixture analyse FILE`: the locating analysis, accuracy and clamp plan of fixture
/// layouts (SPEC 11; closure/fixture.h). Reads one layout or JSON Lines (io/fixture_json.h),
/// prints one JSON report per layout on stdout in input order, and draws each layout (2D:
/// SVG, 3D: glTF/PLY). Every layout is parsed and analysed before anything is printed or
/// written: bad input (exit 2) leaves no output at all.

#include "command_registry.h"
#include "html_option.h"
#include "options.h"
#include "problem_context.h"

#include <poinsot/closure/fixture.h>
#include <poinsot/geometry/error.h>
#include <poinsot/geometry/primitive_mesh.h>
#include <poinsot/io/atomic_file.h>
#include <poinsot/io/fixture_json.h>
#include <poinsot/io/fixture_pictures.h>
#include <poinsot/io/mesh_io.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

namespace poinsot::apps {
namespace {

struct Fixture_arguments {
  std::string file;
  double tolerance = 0.01;
  std::vector<std::string> datums;
  std::string load_file;
  std::string svg;
  std::string out;
  std::string html;
};

/// returns the picture path of one layout: `base` for a single layout, `stem-<line>.ext` for several.
std::string picture_path(const std::string& base, std::size_t line, std::size_t count) {
  if (count == 1) return base;
  const std::filesystem::path path(base);
  return (path.parent_path() / (path.stem().string() + "-" + std::to_string(line) + path.extension().string())).string();
}

/// parses "X,Y" or "X,Y,Z" into a point of the layout's dimension.
template <int D>
Eigen::Matrix<double, D, 1> datum_point(const std::string& text) {
  const std::vector<double> values = numbers_from_text(text, "--datum");
  if (values.size() != static_cast<std::size_t>(D))
    throw Error("--datum: \"" + text + "\" has " + std::to_string(values.size()) + " coordinates, the layout has dimension " +
                std::to_string(D));
  return Eigen::Map<const Eigen::Matrix<double, D, 1>>(values.data());
}

template <int D>
std::vector<Eigen::Matrix<double, D, 1>> datum_points(const Fixture_arguments& arguments) {
  std::vector<Eigen::Matrix<double, D, 1>> datums;
  for (const std::string& text : arguments.datums) datums.push_back(datum_point<D>(text));
  return datums;
}

/// The most locators `locating_accuracy` enumerates the tolerance box's vertices for.
constexpr std::size_t max_accuracy_locators = 20;

template <int D>
Fixture_report analyse(const Fixture_spec<D>& spec, const std::vector<Eigen::Matrix<double, D, 1>>& datums,
                       const Fixture_arguments& arguments) {
  Fixture_report report;
  report.analysis = analyse_locating<D>(spec.layout);
  if (!report.analysis.deterministic)
    report.accuracy_note = "the locators do not fix the part (see free_motions)";
  else if (report.analysis.locator_count > max_accuracy_locators)
    report.accuracy_note = "the worst cases are enumerated for at most " + std::to_string(max_accuracy_locators) +
                           " locators; this layout has " + std::to_string(report.analysis.locator_count);
  else
    report.accuracy = locating_accuracy<D>(spec.layout, arguments.tolerance, datums);
  report.clamp = plan_clamps<D>(spec.layout, spec.loads, spec.limits);
  for (const Fixture_load<D>& load : spec.loads) report.load_names.push_back(load.name);
  return report;
}

/// the --html page: every 3D layout of the file, its locators and clamps coloured by role and
/// the first load's reaction arrows (the pictures of `--out`)
Viewer_page fixture_page(const std::string& source, const std::vector<Fixture_problem>& problems,
                         const std::vector<Fixture_report>& reports) {
  Viewer_page page;
  page.title = "poinsot fixture analyse: " + source;
  page.notes.push_back(std::to_string(problems.size()) + " layouts. Arrows: locators and clamps push into the part "
                       "at their contacts; reactions (under each layout's first load) are drawn in proportion to the "
                       "force, the largest at a fixed length. The grey box is the contacts' bounding box (a layout file has no part "
                       "shape).");
  page.columns = {"locators", "clamps", "D-optimality", "condition", "worst translation", "clamp force"};
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Fixture_report& report = reports[i];
    Viewer_result row;
    row.label = problems[i].name.empty() ? "line " + std::to_string(problems[i].line) : problems[i].name;
    row.verdict = report.analysis.form_closure ? "form closure" : report.analysis.deterministic ? "deterministic" : "not deterministic";
    if (!report.load_names.empty() && !report.clamp.feasible) row.verdict += ", clamping infeasible";
    row.good = report.analysis.deterministic && (report.load_names.empty() || report.clamp.feasible);
    const auto accuracy = [&](double Locating_accuracy::*field) {
      return report.accuracy ? std::optional<double>((*report.accuracy).*field) : std::nullopt;
    };
    row.values = {static_cast<double>(report.analysis.locator_count), static_cast<double>(report.analysis.clamp_count),
                  accuracy(&Locating_accuracy::d_optimality), accuracy(&Locating_accuracy::condition_number),
                  accuracy(&Locating_accuracy::worst_translation),
                  report.clamp.feasible && report.analysis.clamp_count > 0 ? std::optional<double>(report.clamp.total_force) : std::nullopt};
    // the part's shape is not in a layout file: its contacts' bounding box, see-through, for depth
    const auto& contacts = std::get<Fixture_spec<3>>(problems[i].content).layout.contacts;
    Box_3 box{contacts.front().point, contacts.front().point};
    for (const auto& c : contacts) {
      box.min = box.min.cwiseMin(c.point);
      box.max = box.max.cwiseMax(c.point);
    }
    const Vector3 half = (0.5 * (box.max - box.min)).cwiseMax(Vector3::Constant(0.01 * std::max(box.diagonal(), 1e-9)));
    Triangle_mesh outline = box_mesh(half);
    for (Vector3& v : outline.vertices) v += 0.5 * (box.min + box.max);
    row.parts.push_back({row.label + " contacts' bounding box", {0.7, 0.7, 0.72}, std::move(outline), 0.25});
    for (const Scene_part& part : fixture_scene_parts(problems[i], report)) {
      row.parts.push_back(viewer_part(part));
      row.parts.back().name = row.label + " " + part.name;
      if (std::none_of(page.legend.begin(), page.legend.end(), [&](const Viewer_legend& l) { return l.label == part.name; }))
        page.legend.push_back({part.name, part.colour});
    }
    page.results.push_back(std::move(row));
  }
  return page;
}

int run_fixture_analyse(const Fixture_arguments& arguments) {
  if (!(arguments.tolerance >= 0.0) || !std::isfinite(arguments.tolerance))
    throw Error("--tolerance: must be finite and >= 0");
  const std::string source = arguments.file == "-" ? std::string("<stdin>") : arguments.file;
  std::vector<Fixture_problem> problems = read_fixture_layouts(arguments.file);
  for (const Fixture_problem& problem : problems) {
    if (!arguments.svg.empty() && problem.dimension() != 2)
      throw Error(source + ": line " + std::to_string(problem.line) + ": --svg draws 2D layouts; use --out for a 3D one");
    if (!arguments.html.empty() && problem.dimension() != 3)
      throw Error(source + ": line " + std::to_string(problem.line) + ": --html shows 3D layouts; use --svg for a 2D one");
    if (!arguments.out.empty() && problem.dimension() != 3)
      throw Error(source + ": line " + std::to_string(problem.line) + ": --out draws 3D layouts; use --svg for a 2D one");
  }
  if (!arguments.html.empty()) check_html_path(arguments.html);
  std::vector<std::pair<std::string, std::string>> pictures;
  for (const Fixture_problem& problem : problems) {
    if (!arguments.svg.empty()) check_output_path(picture_path(arguments.svg, problem.line, problems.size()));
    if (!arguments.out.empty()) check_scene_path(picture_path(arguments.out, problem.line, problems.size()));
  }
  // Options that depend on the layout's dimension, read before any analysis (their errors name the option or file).
  auto has_dimension = [&](int d) {
    return std::any_of(problems.begin(), problems.end(), [d](const Fixture_problem& p) { return p.dimension() == d; });
  };
  const auto datums_2 = has_dimension(2) ? datum_points<2>(arguments) : std::vector<Eigen::Vector2d>{};
  const auto datums_3 = has_dimension(3) ? datum_points<3>(arguments) : std::vector<Eigen::Vector3d>{};
  for (Fixture_problem& problem : problems)
    if (!arguments.load_file.empty())
      std::visit([&](auto& spec) { spec.loads = read_fixture_loads(arguments.load_file, spec.layout.origin); }, problem.content);
  std::vector<Fixture_report> reports;
  for (const Fixture_problem& problem : problems) {
    try {
      if (const auto* planar = std::get_if<Fixture_spec<2>>(&problem.content)) reports.push_back(analyse<2>(*planar, datums_2, arguments));
      else reports.push_back(analyse<3>(std::get<Fixture_spec<3>>(problem.content), datums_3, arguments));
    } catch (const Error&) {
      rethrow_at(source, problem.line);
    }
  }
  // Every layout analysed: write the pictures (SVG all or none), then print.
  std::string output;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    output += fixture_report_json(problems[i], reports[i]) + '\n';
    if (!arguments.svg.empty())
      pictures.emplace_back(picture_path(arguments.svg, problems[i].line, problems.size()), fixture_svg(problems[i], reports[i]));
  }
  if (!arguments.out.empty())
    for (std::size_t i = 0; i < problems.size(); ++i)
      write_fixture_scene(picture_path(arguments.out, problems[i].line, problems.size()), problems[i], reports[i]);
  if (!arguments.html.empty()) write_viewer_html(arguments.html, fixture_page(source, problems, reports));
  write_files_atomically(pictures);
  std::cout << output << std::flush;
  return 0;
}

const Command_registration registration(
    "fixture", "analyse",
    "locating analysis, accuracy and clamp plan of fixture layouts (JSON or JSON Lines), one JSON report per layout",
    [](CLI::App& command) {
      auto arguments = std::make_shared<Fixture_arguments>();
      command.add_option("file", arguments->file, "layout file: one JSON object or JSON Lines; - reads stdin")->required();
      command.add_option("--tolerance", arguments->tolerance,
                         "locator tolerance eps (file units, default 0.01): every locator within +-eps along its normal");
      command.add_option("--datum", arguments->datums, "a point X,Y (2D) or X,Y,Z (3D) whose worst-case error to report; repeatable")
          ->allow_extra_args(false);
      command.add_option("--load", arguments->load_file,
                         "load file ({\"loads\": [...], \"gravity\": {...}}): replaces every layout's own loads")
          ->check(non_empty_path());
      auto* svg = command.add_option("--svg", arguments->svg,
                                     "draw each 2D layout to OUT.svg (several layouts: OUT-<line>.svg)")
                      ->check(non_empty_path());
      command.add_option("--out", arguments->out, "draw each 3D layout to OUT.glb, .gltf or .ply (several: OUT-<line>.glb)")
          ->check(non_empty_path())
          ->excludes(svg);
      add_html_option(command, arguments->html, "every 3D layout: locators and clamps by role, reaction arrows");
      command.footer(
          "Output: one JSON line per layout, in input order: rank, deterministic, free_motions, form_closure, "
          "layout/datums (3-2-1), unloading_motion, accuracy (d_optimality, condition_number, worst cases), clamp "
          "(feasible, forces, reactions) and problem (the layout as a grasp problem check2d/check3d accepts). "
          "Exit status 0 when every layout was analysed, 2 for bad input or usage (one line on stderr naming "
          "the layout's line; nothing is printed or written then).");
      return [arguments] { return run_fixture_analyse(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
