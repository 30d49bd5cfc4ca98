/// `poinsot check2d FILE`: planar force closure of grasp problems (issue 2, SPEC 2). Reads one
/// JSON problem or JSON Lines (io/grasp_json.h), decides each with the chosen method, prints
/// one JSON line per problem on stdout in input order (io/verdict_json.h), and optionally
/// draws the geometric test's picture (io/grasp_svg.h). Problems are read, decided and their
/// lines written into one buffer one at a time (a file of millions of grasps is not held as
/// problems), and the buffer is printed at the end, or as it grows into a regular file that is
/// cut back on failure (problem_context.h `Standard_output`): bad input (exit 2) leaves no output at
/// all, unless `--skip-bad` reports each bad problem in its place. `--brief` prints the short
/// labelling line.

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
#include <exception>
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
  bool brief = false;
  bool skip_bad = false;
  int threads = 0;  ///< 0: the cores this process may use
  double w1 = 1.0, w2 = 1.0;
};

/// returns the SVG path of the problem at input line `line` of `count`: OUT itself for one problem,
/// OUT-<line>.svg (the stem, a dash, the input line number, the extension) for several.
std::string svg_path(const std::string& base, std::size_t line, std::size_t count) {
  if (count == 1) return base;
  const std::filesystem::path path(base);
  std::filesystem::path numbered = path;
  numbered.replace_filename(path.stem().string() + "-" + std::to_string(line) +
                            (path.has_extension() ? path.extension().string() : std::string(".svg")));
  return numbered.string();
}

int run_check2d(const Check2d_arguments& arguments) {
  if (!std::isfinite(arguments.w1) || !std::isfinite(arguments.w2)) throw Error("--w1 and --w2 must be finite");
  const std::string source = source_name(arguments.file);
  // The input as a whole (unreadable, empty, not JSON): an error before anything else.
  Grasp_problem_reader reader = Grasp_problem_reader::open(arguments.file);

  Geometric_options geometric_options;
  geometric_options.w1 = arguments.w1;
  geometric_options.w2 = arguments.w2;
  geometric_options.keep_polygon = !arguments.svg.empty();  // only the picture draws Q_G's polygon
  // --brief prints no certificate: the checker need not find the deciding forces (the picture
  // draws them).
  geometric_options.compute_certificate = !arguments.brief || !arguments.svg.empty();
  Planar_lp_options lp_options;
  lp_options.rule = arguments.lp_rule == "3.3" ? Planar_lp_rule::proposition_3_3 : Planar_lp_rule::proposition_3_2;
  lp_options.exact = arguments.exact;
  Planar_lp_options lp_3_2_options = lp_options;  // --method all lists both rules
  lp_3_2_options.rule = Planar_lp_rule::proposition_3_2;
  Planar_lp_options lp_3_3_options = lp_options;
  lp_3_3_options.rule = Planar_lp_rule::proposition_3_3;
  Ray_shooting_options ray_options;
  ray_options.exact = arguments.exact;

  // One checker per method: GLPK workspaces are kept between problems.
  Geometric_checker checker(geometric_options);
  Planar_lp_checker lp_checker(lp_options), lp_3_2_checker(lp_3_2_options), lp_3_3_checker(lp_3_3_options);
  Planar_ray_shooting_checker ray_checker(ray_options);
  const bool every_method = arguments.method == "all";
  const bool needs_geometric = arguments.method == "geometric" || every_method || !arguments.svg.empty();
  Geometric_result geometric;
  Verdict other;  // the verdict of another method

  // appends the line of one problem to `output`.
  auto decide = [&](const Grasp_problem& problem, std::string& output) {
    const Grasp_2& grasp = problem.planar().grasp;
    if (needs_geometric) geometric = checker.check(grasp);
    if (every_method) {
      const std::vector<Named_verdict> verdicts = {
          {"geometric", geometric.verdict},
          {"lp", lp_3_2_checker.check(grasp)},
          {"lp_3_3", lp_3_3_checker.check(grasp)},
          {"rayshoot", ray_checker.check(grasp)},
          {"hull", check_hull(grasp)},
      };
      if (arguments.brief) {
        append_brief_json(output, verdicts, problem.line);
      } else {
        Verdict_json_context context;
        context.line = problem.line;
        context.name = problem.name;
        context.forces = &geometric.forces;
        append_verdicts_json(output, verdicts, grasp, context);
      }
    } else {
      const Verdict* verdict = &geometric.verdict;
      if (arguments.method == "lp") verdict = &(other = lp_checker.check(grasp));
      else if (arguments.method == "rayshoot") verdict = &(other = ray_checker.check(grasp));
      else if (arguments.method == "hull") verdict = &(other = check_hull(grasp));
      if (arguments.brief) {
        append_brief_json(output, *verdict, problem.line);
      } else {
        Verdict_json_context context;
        context.line = problem.line;
        context.name = problem.name;
        if (arguments.method == "geometric") context.forces = &geometric.forces;
        append_verdict_json(output, *verdict, grasp, context);
      }
    }
    output += '\n';
  };

  // Read, decide and write into one buffer, problem by problem (problem_context.h); the error
  // reported without --skip-bad is as if the whole file were read first: a malformed or
  // invalid problem anywhere, else the first dimension 3 problem, else an unwritable picture,
  // else the first problem that could not be decided.
  std::vector<std::pair<std::size_t, std::string>> pictures;  // (input line, SVG text)
  Standard_output out;  // streams into a regular file, cut back if the input is bad
  Checked_problems checked = check_problems(
      reader, source, 2, arguments.skip_bad, reader.input_size() / (arguments.brief ? 2 : 1) * (every_method ? 4 : 2),
      out, arguments.threads, decide, [&](const Grasp_problem& problem) {
        if (!arguments.svg.empty()) {
          Grasp_svg_options svg_options;
          const std::string title = arguments.file == "-" ? std::string("<stdin>")
                                                          : std::filesystem::path(arguments.file).filename().string();
          svg_options.title = title + " line " + std::to_string(problem.line) +
                              (problem.name.empty() ? std::string() : ": " + problem.name);
          const Planar_problem& planar = problem.planar();
          pictures.emplace_back(problem.line,
                                grasp_svg(planar.grasp, planar.polygon ? &*planar.polygon : nullptr, geometric, svg_options));
        }
      });
  if (!checked.dimension_error.empty()) throw Error(checked.dimension_error);
  std::vector<std::pair<std::string, std::string>> files;
  for (auto& [line, picture] : pictures) {
    files.emplace_back(svg_path(arguments.svg, line, checked.problems), std::move(picture));
    check_output_path(files.back().first);
  }
  if (checked.decide_error) std::rethrow_exception(checked.decide_error);

  // Write: the pictures all or none, then the JSON lines.
  write_files_atomically(files);
  out.finish(checked.output);
  return checked.skipped.status(source, checked.problems);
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
      add_labelling_flags(command, arguments->brief, arguments->skip_bad, arguments->threads);
      command.add_option("--w1", arguments->w1, "weight of the polygon area in Q_G (default 1)");
      command.add_option("--w2", arguments->w2, "weight of the squared centroid distance in Q_G (default 1)");
      command.footer(
          "Output: one JSON line per problem, in input order: force_closure, marginal, closure, method, exact, "
          "quality (measured fields only), certificate (forces through o for FC; the unresisted push otherwise). "
          "Exit status 0 when every problem was decided (FC or not), 2 for bad input or usage, with one line on "
          "stderr naming the problem and its line; nothing is printed or written then: one bad line stops the "
          "whole file. With --skip-bad each bad problem is an error line in the output instead, the others are "
          "decided, and the exit status is 2 (after writing every line) when any was bad; an input that is bad "
          "as a whole (unreadable, empty, a NUL byte, not JSON) and a solver failure (exit 1) still stop it.");
      return [arguments] { return run_check2d(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
