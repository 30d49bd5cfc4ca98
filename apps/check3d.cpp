/// `poinsot check3d FILE`: spatial force closure of grasp problems (issue 4, SPEC 3). Reads
/// one JSON problem or JSON Lines with `"dimension": 3` (io/grasp_json.h), decides each with
/// the chosen method (closure/spatial.h), and prints one JSON line per problem on stdout in
/// input order (io/verdict_json.h). Problems are read, decided and their lines written into
/// one buffer one at a time, printed at the end or streamed (problem_context.h
/// `Standard_output`): bad input (exit 2) leaves no output at all,
/// unless `--skip-bad` reports each bad problem in its place. `--brief` prints the short
/// labelling line.

#include "command_registry.h"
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
};

int run_check3d(const Check3d_arguments& arguments) {
  if (arguments.edges && *arguments.edges < 3)
    throw Error("--edges: a friction pyramid needs at least 3 edges, got " + std::to_string(*arguments.edges));
  const std::string source = source_name(arguments.file);
  // The input as a whole (unreadable, empty, not JSON): an error before anything else.
  Grasp_problem_reader reader = Grasp_problem_reader::open(arguments.file);

  // `all` is every method; CLI11 has checked the name.
  const bool every_method = arguments.method == "all";
  const Method method = every_method ? Method::fc1 : method_from_name(arguments.method).value_or(Method::fc1);

  // One checker (its LP workspaces) per pyramid: a file of many grasps does not pay a solver
  // set-up per grasp.
  std::map<std::pair<int, double>, Spatial_checker> checkers;
  std::vector<Named_verdict> verdicts;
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
      if (arguments.brief) append_brief_json(output, verdict, problem.line);
      else append_verdict_json(output, verdict, grasp, context);
    } else {
      verdicts.clear();
      for (Method each : {Method::fc1, Method::fc2, Method::rayshoot, Method::hull})
        verdicts.push_back({std::string(method_name(each)), checker.check(grasp, each)});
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
      out, decide, [](const Grasp_problem&) {});
  if (!checked.dimension_error.empty()) throw Error(checked.dimension_error);
  if (checked.decide_error) std::rethrow_exception(checked.decide_error);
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
      command.add_flag("--brief", arguments->brief,
                       "one short line per problem, for labelling many grasps: line, closure and quality only "
                       "(no name, no certificate; with --method all also agree)");
      command.add_flag("--skip-bad", arguments->skip_bad,
                       "JSON Lines: report a bad problem as {\"line\": N, \"error\": \"...\"} in its place and go on "
                       "(exit status 2 after all lines when any was bad)");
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
