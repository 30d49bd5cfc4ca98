/// `poinsot bench fc3d`: the thesis's spatial experiment (SPEC 5/6): seeded random grasps of
/// the ellipsoid R = 2, r = 1 with 4 contacts at uniform (phi, theta), mu = 0.4, m = 12, o at
/// the centre, r_max = R -- and the same with 10 and 18 contacts -- decided by every spatial
/// method on the same grasps in one run. Per method: grasps evaluated, FC count, mean CPU time
/// per grasp (the thread's, robust on a shared machine), ratio to the thesis's floating-point
/// FC_Test_1 (dense fast path, verdict only), elapsed time, disagreements with the exact
/// (certified) FC_Test_1, and how many grasps needed the exact LP stage. Qhull is slow, so it
/// runs on the first `--hull-grasps` grasps only.

#include "command_registry.h"
#include "options.h"
#include "cpu_time.h"

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/random.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

namespace poinsot::apps {
namespace {

struct Bench_fc3d_arguments {
  int grasps = 1000;
  std::uint64_t seed = 1;
  std::vector<int> contacts = {4, 10, 18};
  int hull_grasps = 100;
  bool json = false;
};

/// returns `count` ellipsoid grasps (SPEC 5): c = (R cos phi cos th, R cos phi sin th,
/// r sin phi), inward normal -(r cos phi cos th, r cos phi sin th, R sin phi)/|.|, phi uniform
/// in [-pi/2, pi/2], th uniform in [0, 2 pi), o = 0, r_max = R.
std::vector<Grasp_3> ellipsoid_grasps(int count, int contacts, double mu, std::uint64_t seed) {
  Random random(seed);
  const double R = 2.0, r = 1.0;
  std::vector<Grasp_3> grasps;
  grasps.reserve(static_cast<std::size_t>(count));
  for (int g = 0; g < count; ++g) {
    std::vector<Contact_3> points;
    for (int i = 0; i < contacts; ++i) {
      const double phi = random.uniform(-0.5 * std::numbers::pi, 0.5 * std::numbers::pi);
      const double theta = random.uniform(0.0, 2.0 * std::numbers::pi);
      Contact_3 contact;
      contact.point = Vector3(R * std::cos(phi) * std::cos(theta), R * std::cos(phi) * std::sin(theta), r * std::sin(phi));
      contact.normal =
          -Vector3(r * std::cos(phi) * std::cos(theta), r * std::cos(phi) * std::sin(theta), R * std::sin(phi)).normalized();
      contact.mu = mu;
      points.push_back(contact);
    }
    grasps.push_back(make_grasp(std::move(points), Vector3::Zero(), R));
  }
  return grasps;
}

struct Fc3d_method_row {
  std::string name;
  std::function<bool(const Grasp_3&)> decide;
  int limit = 0;  ///< grasps evaluated (a prefix of the set)
  std::shared_ptr<Spatial_checker> checker;  ///< to count the grasps that needed the exact LP stage
  long long fc = 0, disagreements = 0, exact_stage = 0;
  double mean_microseconds = 0.0, mean_wall_microseconds = 0.0;
  int passes = 0;
};

struct Fc3d_table {
  int contacts = 0;
  std::vector<Fc3d_method_row> rows;
};

Spatial_options options_for(Spatial_lp_solver solver, bool certificate, bool certified = true) {
  Spatial_options options;
  options.solver = solver;
  options.certificate = certificate;
  options.certified = certified;
  options.compute_linf = false;
  return options;
}

Fc3d_table run_one(const Bench_fc3d_arguments& arguments, int contacts) {
  const std::vector<Grasp_3> grasps = ellipsoid_grasps(arguments.grasps, contacts, 0.4, arguments.seed);
  auto checker = [](Spatial_lp_solver solver, bool certificate, bool certified) {
    return std::make_shared<Spatial_checker>(options_for(solver, certificate, certified));
  };
  const auto dense = Spatial_lp_solver::dense, glpk = Spatial_lp_solver::glpk;
  const int all = arguments.grasps;
  const int hull_limit = std::min(all, arguments.hull_grasps);
  Fc3d_table table;
  table.contacts = contacts;
  auto& rows = table.rows;
  // Row 0 is the reference of the disagreements (exact), row 1 the base of the ratios.
  auto add = [&rows](std::string name, std::shared_ptr<Spatial_checker> c, Verdict (Spatial_checker::*method)(const Grasp_3&),
                     int limit) {
    rows.push_back({std::move(name), [c, method](const Grasp_3& g) { return ((*c).*method)(g).force_closure(); }, limit, c});
  };
  add("fc1 exact (default)", checker(dense, false, true), &Spatial_checker::fc1, all);
  add("fc1 float (thesis)", checker(dense, false, false), &Spatial_checker::fc1, all);
  add("fc1 exact + certificate", checker(dense, true, true), &Spatial_checker::fc1, all);
  add("fc1 float + certificate", checker(dense, true, false), &Spatial_checker::fc1, all);
  add("fc1 glpk float", checker(glpk, false, false), &Spatial_checker::fc1, all);
  add("fc2 exact", checker(dense, false, true), &Spatial_checker::fc2, all);
  add("fc2 glpk float", checker(glpk, false, false), &Spatial_checker::fc2, all);
  add("rayshoot glpk float", checker(glpk, false, false), &Spatial_checker::ray_shooting, all);
  add("rayshoot exact", checker(dense, false, true), &Spatial_checker::ray_shooting, all);
  add("hull qhull (r_ball L1)", checker(dense, false, true), &Spatial_checker::hull, hull_limit);

  std::vector<char> reference;
  for (Fc3d_method_row& row : rows) {
    if (row.limit == 0) continue;
    std::vector<char> verdicts(static_cast<std::size_t>(row.limit));
    double seconds = 0.0, wall_seconds = 0.0;
    long long exact_stage = 0;
    using Clock = std::chrono::steady_clock;
    do {  // fast methods repeat until 0.2 s of CPU time so that the mean is not a clock artefact
      const auto start = Clock::now();
      const double cpu_start = thread_cpu_seconds();
      for (int i = 0; i < row.limit; ++i) {
        const long before = row.checker->exact_fallbacks();
        verdicts[static_cast<std::size_t>(i)] = row.decide(grasps[i]) ? 1 : 0;
        exact_stage += row.checker->exact_fallbacks() > before;
      }
      seconds += thread_cpu_seconds() - cpu_start;
      wall_seconds += std::chrono::duration<double>(Clock::now() - start).count();
      ++row.passes;
    } while (seconds < 0.2 && row.passes < 50);
    const double evaluations = static_cast<double>(row.limit) * row.passes;
    row.mean_microseconds = 1e6 * seconds / evaluations;
    row.mean_wall_microseconds = 1e6 * wall_seconds / evaluations;
    row.exact_stage = exact_stage / row.passes;
    if (reference.empty()) reference = verdicts;
    for (int i = 0; i < row.limit; ++i) {
      row.fc += verdicts[static_cast<std::size_t>(i)];
      row.disagreements += verdicts[static_cast<std::size_t>(i)] != reference[static_cast<std::size_t>(i)];
    }
  }
  return table;
}

int run_bench_fc3d(const Bench_fc3d_arguments& arguments) {
  if (arguments.grasps < 1) throw Error("--grasps must be at least 1");
  for (int n : arguments.contacts)
    if (n < 2) throw Error("--contacts: every count must be at least 2, got " + std::to_string(n));
  if (arguments.hull_grasps < 0) throw Error("--hull-grasps must be >= 0");
  std::vector<Fc3d_table> tables;
  for (int n : arguments.contacts) tables.push_back(run_one(arguments, n));

  if (arguments.json) {
    nlohmann::ordered_json out;
    out["benchmark"] = "fc3d";
    out["object"] = "ellipsoid R = 2, r = 1";
    out["mu"] = 0.4;
    out["cone_edges"] = 12;
    out["grasps"] = arguments.grasps;
    out["seed"] = arguments.seed;
    out["tables"] = nlohmann::ordered_json::array();
    bool agree = true;
    for (const Fc3d_table& table : tables) {
      nlohmann::ordered_json methods = nlohmann::ordered_json::array();
      const double base = table.rows[1].mean_microseconds;
      for (const Fc3d_method_row& row : table.rows) {
        methods.push_back({{"method", row.name},
                           {"grasps", row.limit},
                           {"fc", row.fc},
                           {"mean_microseconds", row.mean_microseconds},
                           {"mean_wall_microseconds", row.mean_wall_microseconds},
                           {"ratio_to_float_fc1", row.mean_microseconds / base},
                           {"disagreements_with_exact_fc1", row.disagreements},
                           {"exact_stage_grasps", row.exact_stage},
                           {"passes", row.passes}});
        agree = agree && row.disagreements == 0;
      }
      out["tables"].push_back({{"contacts", table.contacts}, {"methods", methods}});
    }
    out["all_agree"] = agree;
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::printf("bench fc3d: ellipsoid R = 2, r = 1, mu = 0.4, m = 12, %d grasps per table, seed %llu, one thread\n",
              arguments.grasps, static_cast<unsigned long long>(arguments.seed));
  for (const Fc3d_table& table : tables) {
    std::printf("\n%d contacts\n", table.contacts);
    std::printf("%-26s %7s %6s %12s %12s %12s %14s %12s\n", "method", "grasps", "FC", "us/grasp", "x fc1 float",
                "wall us", "disagreements", "exact stage");
    const double base = table.rows[1].mean_microseconds;
    for (const Fc3d_method_row& row : table.rows)
      if (row.limit > 0)
        std::printf("%-26s %7d %6lld %12.2f %12.2f %12.2f %14lld %12lld\n", row.name.c_str(), row.limit, row.fc,
                    row.mean_microseconds, row.mean_microseconds / base, row.mean_wall_microseconds, row.disagreements,
                    row.exact_stage);
  }
  return 0;
}

const Command_registration registration(
    "bench", "fc3d",
    "spatial force closure, every method on the thesis's ellipsoid grasps (SPEC 5/6): counts and time per grasp",
    [](CLI::App& command) {
      auto arguments = std::make_shared<Bench_fc3d_arguments>();
      command.add_option("--grasps", arguments->grasps, "random grasps per contact count, 1 to 1e9 (default 1000, as the thesis)")
          ->check(integer_range<long long>(1, 1000000000));
      add_seed_option(command, arguments->seed, "random seed, 0 to 2^64-1 (default 1)");
      command.add_option("--contacts", arguments->contacts, "contact counts, one table each, 2 to 1000 (default 4 10 18)")
          ->check(integer_range<long long>(2, 1000));
      command.add_option("--hull-grasps", arguments->hull_grasps,
                         "Qhull runs on the first N grasps only, 0 to 1e9 (default 100; it is slow in R^6)")
          ->check(integer_range<long long>(0, 1000000000));
      command.add_flag("--json", arguments->json, "print one JSON object instead of the tables");
      command.footer(
          "Every method decides the same grasps in one run. 'us/grasp' is the mean CPU time of the (single) "
          "thread per grasp, 'wall us' the elapsed time, which a busy machine inflates; 'x fc1 float' divides "
          "by the thesis's floating-point FC_Test_1 with the dense simplex and no certificate. 'exact' rows "
          "certify every LP's basis in exact arithmetic (the default verdicts); 'float' rows decide with a "
          "tolerance. 'dense' is the specialised 6/7-row simplex, 'glpk' GLPK's simplex for every LP; "
          "'+ certificate' adds the spanning wrenches or the unresisted wrench. 'disagreements' counts "
          "force-closure verdicts that differ from the exact FC_Test_1's; 'exact stage' the grasps whose "
          "verdict needed CGAL's exact LP solver (a basis the certification rejected).");
      return [arguments] { return run_bench_fc3d(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
