/// `poinsot check3d FILE`: spatial force closure of grasp problems (issue 4, SPEC 3). Reads
/// one JSON problem or JSON Lines with `"dimension": 3` (io/grasp_json.h), decides each with
/// the chosen method (closure/spatial.h), and prints one JSON line per problem on stdout in
/// input order (io/verdict_json.h). Problems are read, decided and their lines written into
/// one buffer one at a time, printed at the end or streamed (problem_context.h
/// `Standard_output`): bad input (exit 2) leaves no output at all,
/// unless `--skip-bad` reports each bad problem in its place. `--brief` prints the short
/// labelling line.

#include "command_registry.h"
#include "html_option.h"
#include "problem_context.h"
#include "options.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/io/grasp_json.h>
#include <poinsot/io/verdict_json.h>

#include <exception>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

namespace poinsot::apps {
namespace {

struct Check3d_arguments {
  std::string file;
  std::string method = "fc1";
  std::optional<int> edges;
  bool floating_point = false;
  bool brief = false;
  bool skip_bad = false;
  int threads = 0;  ///< 0: the cores this process may use
  std::string html;
};

/// The --html page of the decided problems: each problem's contacts and friction cones (sized
/// from its r_max; there is no object), its origin, its verdict and qualities; the first
/// `max_rows` problems (the page says when there were more).
struct Html_problems {
  static constexpr std::size_t max_rows = 1000;
  Viewer_page page;
  std::size_t decided = 0;
  explicit Html_problems(const std::string& source) {
    page.title = "poinsot check3d: " + source;
    page.columns = {"Q1", "Q2", "r_ball L1"};
    page.notes.push_back("Each problem's contacts, friction cones and origin (grey); there is no object mesh.");
  }
  void add(const Grasp_problem& problem, const Verdict& verdict) {
    if (++decided > max_rows) {
      if (decided == max_rows + 1) page.notes.push_back("Only the first " + std::to_string(max_rows) + " problems are shown.");
      return;
    }
    const Grasp_3& grasp = problem.spatial().grasp;
    Viewer_result row;
    row.label = problem.name.empty() ? "line " + std::to_string(problem.line) : problem.name;
    row.verdict = verdict_text(verdict.closure);
    row.good = verdict.force_closure();
    row.values = {verdict.quality.q1, verdict.quality.q2, verdict.quality.r_ball_l1};
    Marker_options markers;
    markers.marker_radius = 0.04 * grasp.r_max;
    markers.cone_height = 0.3 * grasp.r_max;
    const Colour colour = palette_colour(page.results.size());
    row.parts = contact_viewer_parts(grasp.contacts, Triangle_mesh{}, markers, colour, row.label);
    row.parts.push_back({row.label + " origin", {0.5, 0.5, 0.5}, icosphere(1, 0.03 * grasp.r_max, grasp.origin), 1.0});
    page.results.push_back(std::move(row));
  }
};

int run_check3d(const Check3d_arguments& arguments) {
  if (arguments.edges && *arguments.edges < 3)
    throw Error("--edges: a friction pyramid needs at least 3 edges, got " + std::to_string(*arguments.edges));
  const std::string source = source_name(arguments.file);
  if (!arguments.html.empty()) check_html_path(arguments.html);
  // The input as a whole (unreadable, empty, not JSON): an error before anything else.
  Grasp_problem_reader reader = Grasp_problem_reader::open(arguments.file);

  // `all` is every method; CLI11 has checked the name.
  const bool every_method = arguments.method == "all";
  const Method method = every_method ? Method::fc1 : method_from_name(arguments.method).value_or(Method::fc1);

  // One checker (its LP workspaces) per pyramid: a file of many grasps does not pay a solver
  // set-up per grasp.
  std::map<std::pair<int, double>, Spatial_checker> checkers;
  std::vector<Named_verdict> verdicts;
  Html_problems page(source);
  Verdict page_verdict;
  auto decide = [&](const Grasp_problem& problem, std::string& output) {
    Spatial_options options;
    options.certified = !arguments.floating_point;
    options.certificate = !arguments.brief;  // --brief prints none (the closure is unaffected)
    // --edges overrides the file's cone_edges, which overrides the default m = 12.
    options.cone = problem.spatial().cone;
    if (arguments.edges) options.cone.edges = *arguments.edges;
    Spatial_checker& checker = checkers.try_emplace({options.cone.edges, options.cone.phase}, options).first->second;
    const Grasp_3& grasp = problem.spatial().grasp;
    Verdict_json_context context;
    if (!arguments.brief) {
      context.line = problem.line;
      context.name = problem.name;
    }
    if (!every_method) {
      const Verdict verdict = checker.check(grasp, method);
      if (!arguments.html.empty()) page_verdict = verdict;
      if (arguments.brief) append_brief_json(output, verdict, problem.line);
      else append_verdict_json(output, verdict, grasp, context);
    } else {
      verdicts.clear();
      for (Method each : {Method::fc1, Method::fc2, Method::rayshoot, Method::hull})
        verdicts.push_back({std::string(method_name(each)), checker.check(grasp, each)});
      if (!arguments.html.empty()) page_verdict = verdicts.front().verdict;
      if (arguments.brief) append_brief_json(output, verdicts, problem.line);
      else append_verdicts_json(output, verdicts, grasp, context);
    }
    output += '\n';
  };

  // Read, decide and write into one buffer, problem by problem (problem_context.h); printed at
  // the end. The error reported without --skip-bad is as if the whole file were read first: a
  // malformed or invalid problem anywhere, else the first dimension 2 problem, else the first
  // that could not be decided.
  Standard_output out;  // streams into a regular file, cut back if the input is bad
  const Checked_problems checked = check_problems(
      reader, source, 3, arguments.skip_bad, reader.input_size() / (arguments.brief ? 2 : 1) * (every_method ? 4 : 2),
      out, arguments.threads, decide, [&](const Grasp_problem& problem) {
        if (!arguments.html.empty()) page.add(problem, page_verdict);
      });
  if (!checked.dimension_error.empty()) throw Error(checked.dimension_error);
  if (checked.decide_error) std::rethrow_exception(checked.decide_error);
  if (!arguments.html.empty()) write_viewer_html(arguments.html, page.page);
  out.finish(checked.output);
  return checked.skipped.status(source, checked.problems);
}

const Command_registration registration(
    "", "check3d", "spatial force closure of grasp problems (JSON or JSON Lines), one JSON line per problem",
    [](CLI::App& command) {
      auto arguments = std::make_shared<Check3d_arguments>();
      command.add_option("file", arguments->file, "grasp problem file: one JSON object or JSON Lines; - reads stdin")
          ->required();
      command.add_option("--method", arguments->method,
                         "fc1 (default: FC_Test_1, Proposition 4.3, quality q1), fc2 (FC_Test_2, Proposition 4.5, "
                         "q2), rayshoot (Liu / Zheng-Qian), hull (Ferrari-Canny with Qhull: r_ball_l1, volume, "
                         "r_ball_linf for small grasps), or all (every method; the top-level fields are fc1's, "
                         "\"methods\" has each, \"agree\" says whether all gave the same force_closure)")
          ->check(CLI::IsMember({"fc1", "fc2", "rayshoot", "hull", "all"}));
      command.add_option("--edges", arguments->edges,
                         "friction pyramid edges m, 3 to 1024; overrides the file's cone_edges (default 12)")
          ->check(integer_range<long long>(3, 1024));
      command.add_flag("--float", arguments->floating_point,
                       "floating-point verdicts with a tolerance (the thesis's tests as stated) instead of the "
                       "default exact ones; for comparison");
      add_labelling_flags(command, arguments->brief, arguments->skip_bad, arguments->threads);
      add_html_option(command, arguments->html, "each decided problem's contacts and friction cones, its verdict and qualities");
      command.footer(
          "Verdicts are exact by default: each LP's floating-point basis is certified in exact arithmetic, "
          "with CGAL's exact LP solver as the fallback. "
          "Output: one JSON line per problem, in input order: force_closure, marginal, closure, method, exact, "
          "tolerance, quality (measured fields only), certificate (spanning wrenches for FC; the unresisted "
          "wrench otherwise). Exit status 0 when every problem was decided (FC or not), 2 for bad input or "
          "usage, with one line on stderr naming the problem and its line; nothing is printed then: one bad line "
          "stops the whole file. With --skip-bad each bad problem is an error line in the output instead, the "
          "others are decided, and the exit status is 2 (after writing every line) when any was bad; an input "
          "that is bad as a whole (unreadable, empty, a NUL byte, not JSON) and a solver failure (exit 1) still "
          "stop it.");
      return [arguments] { return run_check3d(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
