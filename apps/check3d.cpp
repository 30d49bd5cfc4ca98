/// `poinsot check3d FILE`: spatial force closure of grasp problems (issue 4, SPEC 3). Reads
/// one JSON problem or JSON Lines with `"dimension": 3` (io/grasp_json.h), decides each with
/// the chosen method (closure/spatial.h), and prints one JSON line per problem on stdout in
/// input order (io/verdict_json.h). Every input is parsed and every verdict computed before
/// anything is printed: bad input (exit 2) leaves no output at all.

#include "command_registry.h"
#include "problem_context.h"
#include "options.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/io/grasp_json.h>
#include <poinsot/io/verdict_json.h>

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
};

std::string source_name(const std::string& file) { return file == "-" ? std::string("<stdin>") : file; }

int run_check3d(const Check3d_arguments& arguments) {
  if (arguments.edges && *arguments.edges < 3)
    throw Error("--edges: a friction pyramid needs at least 3 edges, got " + std::to_string(*arguments.edges));
  // 1. Parse everything (throws Error on the first bad problem: nothing has been printed).
  const std::vector<Grasp_problem> problems = read_grasp_problems(arguments.file);
  for (const Grasp_problem& problem : problems)
    if (problem.dimension() != 3)
      throw Error(arguments.file + ": line " + std::to_string(problem.line) +
                  ": a dimension 2 problem (use poinsot check2d)");

  // `all` is every method; CLI11 has checked the name.
  const bool every_method = arguments.method == "all";
  const Method method = every_method ? Method::fc1 : method_from_name(arguments.method).value_or(Method::fc1);

  // 2. Compute every verdict and its JSON line, with one checker (its LP workspaces) per
  // pyramid: a file of many grasps does not pay a solver set-up per grasp.
  std::string output;
  std::map<std::pair<int, double>, Spatial_checker> checkers;
  for (const Grasp_problem& problem : problems) {
    Spatial_options options;
    options.certified = !arguments.floating_point;
    // --edges overrides the file's cone_edges, which overrides the default m = 12.
    options.cone = problem.spatial().cone;
    if (arguments.edges) options.cone.edges = *arguments.edges;
    Spatial_checker& checker =
        checkers.try_emplace({options.cone.edges, options.cone.phase}, options).first->second;
    const Grasp_3& grasp = problem.spatial().grasp;
    Verdict_json_context context;
    context.line = problem.line;
    context.name = problem.name;
    try {
      if (!every_method) {
        output += verdict_json(checker.check(grasp, method), grasp, context);
      } else {
        std::vector<Named_verdict> verdicts;
        for (Method each : {Method::fc1, Method::fc2, Method::rayshoot, Method::hull})
          verdicts.push_back({std::string(method_name(each)), checker.check(grasp, each)});
        output += verdicts_json(verdicts, grasp, context);
      }
    } catch (const Error&) {
      rethrow_at(source_name(arguments.file), problem.line);
    }
    output += '\n';
  }

  // 3. Print.
  std::cout << output << std::flush;
  return 0;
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
      command.footer(
          "Verdicts are exact by default: each LP's floating-point basis is certified in exact arithmetic, "
          "with CGAL's exact LP solver as the fallback. "
          "Output: one JSON line per problem, in input order: force_closure, marginal, closure, method, exact, "
          "tolerance, quality (measured fields only), certificate (spanning wrenches for FC; the unresisted "
          "wrench otherwise). Exit status 0 when every problem was decided (FC or not), 2 for bad input or "
          "usage, with one line on stderr naming the problem and its line; nothing is printed then.");
      return [arguments] { return run_check3d(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
