/// `poinsot check2d FILE`: planar force closure of grasp problems (issue 2, SPEC 2). Reads one
/// JSON problem or JSON Lines (io/grasp_json.h), decides each with the chosen method, prints
/// one JSON line per problem on stdout in input order (io/verdict_json.h), and optionally
/// draws the geometric test's picture (io/grasp_svg.h). Every input is parsed before anything
/// is computed, and everything is computed before anything is written: bad input (exit 2)
/// leaves no output at all.

#include "command_registry.h"
#include "problem_context.h"
#include "options.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/error.h>
#include <poinsot/io/atomic_file.h>
#include <poinsot/io/grasp_json.h>
#include <poinsot/io/grasp_svg.h>
#include <poinsot/io/verdict_json.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

namespace poinsot::apps {
namespace {

struct Check2d_arguments {
  std::string file;
  std::string method = "geometric";
  std::string lp_rule = "3.2";
  std::string svg;
  bool exact = false;
  double w1 = 1.0, w2 = 1.0;
};

/// returns the SVG path of problem `problem` of `count`: OUT itself for one problem,
/// OUT-<line>.svg (the stem, a dash, the input line number, the extension) for several.
std::string svg_path(const std::string& base, const Grasp_problem& problem, std::size_t count) {
  if (count == 1) return base;
  const std::filesystem::path path(base);
  std::filesystem::path numbered = path;
  numbered.replace_filename(path.stem().string() + "-" + std::to_string(problem.line) +
                            (path.has_extension() ? path.extension().string() : std::string(".svg")));
  return numbered.string();
}

int run_check2d(const Check2d_arguments& arguments) {
  if (!std::isfinite(arguments.w1) || !std::isfinite(arguments.w2)) throw Error("--w1 and --w2 must be finite");
  // 1. Parse everything (throws Error on the first bad problem: nothing has been written).
  const std::vector<Grasp_problem> problems = read_grasp_problems(arguments.file);
  for (const Grasp_problem& problem : problems)
    if (problem.dimension() != 2)
      throw Error(arguments.file + ": line " + std::to_string(problem.line) +
                  ": a dimension 3 problem (use poinsot check3d)");
  if (!arguments.svg.empty())
    for (const Grasp_problem& problem : problems) check_output_path(svg_path(arguments.svg, problem, problems.size()));

  Geometric_options geometric_options;
  geometric_options.w1 = arguments.w1;
  geometric_options.w2 = arguments.w2;
  geometric_options.keep_polygon = !arguments.svg.empty();  // only the picture draws Q_G's polygon
  Planar_lp_options lp_options;
  lp_options.rule = arguments.lp_rule == "3.3" ? Planar_lp_rule::proposition_3_3 : Planar_lp_rule::proposition_3_2;
  lp_options.exact = arguments.exact;
  Planar_lp_options lp_3_2_options = lp_options;  // --method all lists both rules
  lp_3_2_options.rule = Planar_lp_rule::proposition_3_2;
  Planar_lp_options lp_3_3_options = lp_options;
  lp_3_3_options.rule = Planar_lp_rule::proposition_3_3;
  Ray_shooting_options ray_options;
  ray_options.exact = arguments.exact;

  // 2. Compute every verdict, JSON line and picture (one checker per method: GLPK workspaces
  // are kept between problems).
  Geometric_checker checker(geometric_options);
  Planar_lp_checker lp_checker(lp_options), lp_3_2_checker(lp_3_2_options), lp_3_3_checker(lp_3_3_options);
  Planar_ray_shooting_checker ray_checker(ray_options);
  std::string output;
  std::vector<std::pair<std::string, std::string>> pictures;
  std::size_t current_line = 0;
  try {
  for (const Grasp_problem& problem : problems) {
    current_line = problem.line;
    const Grasp_2& grasp = problem.planar().grasp;
    Verdict_json_context context;
    context.line = problem.line;
    context.name = problem.name;
    const bool needs_geometric = arguments.method == "geometric" || arguments.method == "all" || !arguments.svg.empty();
    Geometric_result geometric;
    if (needs_geometric) geometric = checker.check(grasp);
    if (arguments.method == "geometric" || arguments.method == "all") context.forces = &geometric.forces;
    if (arguments.method == "geometric") {
      output += verdict_json(geometric.verdict, grasp, context);
    } else if (arguments.method == "lp") {
      output += verdict_json(lp_checker.check(grasp), grasp, context);
    } else if (arguments.method == "rayshoot") {
      output += verdict_json(ray_checker.check(grasp), grasp, context);
    } else if (arguments.method == "hull") {
      output += verdict_json(check_hull(grasp), grasp, context);
    } else {
      const std::vector<Named_verdict> verdicts = {
          {"geometric", geometric.verdict},
          {"lp", lp_3_2_checker.check(grasp)},
          {"lp_3_3", lp_3_3_checker.check(grasp)},
          {"rayshoot", ray_checker.check(grasp)},
          {"hull", check_hull(grasp)},
      };
      output += verdicts_json(verdicts, grasp, context);
    }
    output += '\n';
    if (!arguments.svg.empty()) {
      Grasp_svg_options svg_options;
      const std::string source = arguments.file == "-" ? std::string("<stdin>")
                                                       : std::filesystem::path(arguments.file).filename().string();
      svg_options.title = source + " line " + std::to_string(problem.line) +
                          (problem.name.empty() ? std::string() : ": " + problem.name);
      pictures.emplace_back(svg_path(arguments.svg, problem, problems.size()),
                            grasp_svg(grasp, problem.planar().polygon ? &*problem.planar().polygon : nullptr, geometric, svg_options));
    }
  }

  } catch (const Error&) {
    rethrow_at(arguments.file == "-" ? std::string("<stdin>") : arguments.file, current_line);
  }

  // 3. Write: the pictures all or none, then the JSON lines.
  write_files_atomically(pictures);
  std::cout << output << std::flush;
  return 0;
}

const Command_registration registration(
    "", "check2d", "planar force closure of grasp problems (JSON or JSON Lines), one JSON line per problem",
    [](CLI::App& command) {
      auto arguments = std::make_shared<Check2d_arguments>();
      command.add_option("file", arguments->file, "grasp problem file: one JSON object or JSON Lines; - reads stdin")
          ->required();
      command.add_option("--method", arguments->method,
                         "geometric (default, exact), lp, rayshoot, hull, or all (every method, the LP by both "
                         "rules as lp and lp_3_3; the top-level fields are the geometric test's, \"methods\" has "
                         "each, \"agree\" says whether all gave the same force_closure)")
          ->check(CLI::IsMember({"geometric", "lp", "rayshoot", "hull", "all"}));
      command.add_option("--lp-rule", arguments->lp_rule, "proposition the LP variant decides by: 3.2 (default) or 3.3")
          ->check(CLI::IsMember({"3.2", "3.3"}));
      command.add_option("--svg", arguments->svg,
                         "draw the geometric test's picture: to OUT.svg for a single problem; with several problems "
                         "one file per problem, OUT-<line>.svg with <line> the problem's input line")
          ->check(non_empty_path());
      command.add_flag("--exact", arguments->exact, "lp and rayshoot: re-solve with GLPK's exact rational simplex");
      command.add_option("--w1", arguments->w1, "weight of the polygon area in Q_G (default 1)");
      command.add_option("--w2", arguments->w2, "weight of the squared centroid distance in Q_G (default 1)");
      command.footer(
          "Output: one JSON line per problem, in input order: force_closure, marginal, closure, method, exact, "
          "quality (measured fields only), certificate (forces through o for FC; the unresisted push otherwise). "
          "Exit status 0 when every problem was decided (FC or not), 2 for bad input or usage, with one line on "
          "stderr naming the problem and its line; nothing is printed or written then.");
      return [arguments] { return run_check2d(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
