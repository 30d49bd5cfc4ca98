/// `poinsot bench fc2d`: the thesis's planar experiment (SPEC 5/6): seeded random grasps of
/// the ellipse rx = 2, ry = 1 with 4 contacts at uniformly random angles and alpha = 20 deg
/// (mu = tan 20 deg), o at the centre, decided by every planar method on the same grasps in
/// one run. Per method: grasps evaluated, FC count, mean time per grasp, ratio to the
/// geometric test, and disagreements with the geometric verdict. The geometric test appears
/// four times: with its certificate (the reference row), with Q_G, with Q_G's polygon kept,
/// and as the bare verdict. Single-threaded; times are
/// the thread's CPU time (robust on a shared machine), the median of five interleaved rounds,
/// with the elapsed time beside them.

#include "command_registry.h"
#include "options.h"
#include "cpu_time.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/random.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <numbers>

namespace poinsot::apps {
namespace {

struct Bench_fc2d_arguments {
  int grasps = 10000;
  std::uint64_t seed = 1;
  int contacts = 4;
  std::string object = "ellipse";
  bool json = false;
};

struct Method_row {
  std::string name;
  std::function<bool(const Grasp_2&)> decide;  ///< returns force_closure
  long long fc = 0;
  long long disagreements = 0;
  double mean_microseconds = 0.0;       ///< this thread's CPU time per grasp (median over the rounds)
  double mean_wall_microseconds = 0.0;  ///< elapsed time per grasp (inflated on a busy machine)
  int passes = 0;                       ///< passes over the grasps, all rounds
};

/// returns `count` ellipse grasps (SPEC 5): c = (2 cos t, sin t), inward unit normal
/// -(cos t, 2 sin t)/|.|, t uniform in [0, 2 pi), o = (0, 0), r_max = 2.
std::vector<Grasp_2> ellipse_grasps(int count, int contacts, double mu, std::uint64_t seed) {
  Random random(seed);
  const double rx = 2.0, ry = 1.0;
  std::vector<Grasp_2> grasps;
  grasps.reserve(static_cast<std::size_t>(count));
  for (int g = 0; g < count; ++g) {
    std::vector<Contact_2> points;
    for (int i = 0; i < contacts; ++i) {
      const double t = random.uniform(0.0, 2.0 * std::numbers::pi);
      Contact_2 contact;
      contact.point = Vector2(rx * std::cos(t), ry * std::sin(t));
      contact.normal = -Vector2(ry * std::cos(t), rx * std::sin(t)).normalized();
      contact.mu = mu;
      points.push_back(contact);
    }
    grasps.push_back(make_grasp(std::move(points), nullptr, Vector2::Zero(), rx));
  }
  return grasps;
}

/// returns `count` grasps of the rectangle [-2, 2] x [-1, 1] with contacts uniform on its
/// perimeter and exact axis-aligned inward normals: the fixture case, where contacts on
/// opposite faces give exactly parallel cone edges, which only exact arithmetic decides.
std::vector<Grasp_2> rectangle_grasps(int count, int contacts, double mu, std::uint64_t seed) {
  Random random(seed);
  const double half_x = 2.0, half_y = 1.0, perimeter = 4.0 * (half_x + half_y);
  std::vector<Grasp_2> grasps;
  grasps.reserve(static_cast<std::size_t>(count));
  for (int g = 0; g < count; ++g) {
    std::vector<Contact_2> points;
    for (int i = 0; i < contacts; ++i) {
      double s = random.uniform(0.0, perimeter);
      Contact_2 contact;
      contact.mu = mu;
      if (s < 2 * half_x) {
        contact = {{-half_x + s, -half_y}, {0, 1}, mu};
      } else if ((s -= 2 * half_x) < 2 * half_y) {
        contact = {{half_x, -half_y + s}, {-1, 0}, mu};
      } else if ((s -= 2 * half_y) < 2 * half_x) {
        contact = {{half_x - s, half_y}, {0, -1}, mu};
      } else {
        s -= 2 * half_x;
        contact = {{-half_x, half_y - s}, {1, 0}, mu};
      }
      points.push_back(contact);
    }
    grasps.push_back(make_grasp(std::move(points), nullptr, Vector2::Zero(), std::hypot(half_x, half_y)));
  }
  return grasps;
}

int run_bench_fc2d(const Bench_fc2d_arguments& arguments) {
  if (arguments.grasps < 1) throw Error("--grasps must be at least 1");
  if (arguments.contacts < 2) throw Error("--contacts must be at least 2");
  const double mu = std::tan(20.0 * std::numbers::pi / 180.0);
  if (arguments.object != "ellipse" && arguments.object != "rectangle")
    throw Error("--object must be ellipse or rectangle, got '" + arguments.object + "'");
  const bool ellipse = arguments.object == "ellipse";
  const std::vector<Grasp_2> grasps = ellipse ? ellipse_grasps(arguments.grasps, arguments.contacts, mu, arguments.seed)
                                              : rectangle_grasps(arguments.grasps, arguments.contacts, mu, arguments.seed);

  // The geometric test as a verdict with its certificate (what ray shooting also gives), with
  // Q_G (what the LP variant's mean optimum is to it), and with Q_G's polygon kept for a
  // picture (what check2d --svg draws).
  Geometric_options verdict_options;
  verdict_options.compute_quality = false;
  verdict_options.keep_polygon = false;
  Geometric_checker verdict(verdict_options);
  Geometric_options quality_options;
  quality_options.keep_polygon = false;
  Geometric_checker with_quality(quality_options);
  Geometric_checker full_report;
  // The verdict alone (no certificate, no Q_G): the hot-loop form for samplers, and what the
  // "geometric" row measured before issue 9 (its FC certificate was then optional and off).
  Geometric_options bare_options;
  bare_options.compute_quality = false;
  bare_options.keep_polygon = false;
  bare_options.compute_certificate = false;
  Geometric_checker bare(bare_options);
  Planar_lp_options lp_3_2;
  Planar_lp_options lp_3_3;
  lp_3_3.rule = Planar_lp_rule::proposition_3_3;

  std::vector<Method_row> rows;
  rows.push_back({"geometric", [&](const Grasp_2& g) { return verdict.check(g).verdict.force_closure(); }});
  rows.push_back({"geometric + Q_G", [&](const Grasp_2& g) { return with_quality.check(g).verdict.force_closure(); }});
  rows.push_back(
      {"geometric + Q_G + polygon", [&](const Grasp_2& g) { return full_report.check(g).verdict.force_closure(); }});
  rows.push_back({"geometric, verdict only", [&](const Grasp_2& g) { return bare.check(g).verdict.force_closure(); }});
  // The baselines keep their GLPK workspace between grasps, as a planner's loop would.
  auto lp_3_2_checker = std::make_shared<Planar_lp_checker>(lp_3_2);
  auto lp_3_3_checker = std::make_shared<Planar_lp_checker>(lp_3_3);
  auto ray_checker = std::make_shared<Planar_ray_shooting_checker>();
  rows.push_back({"lp 3.2", [=](const Grasp_2& g) { return lp_3_2_checker->check(g).force_closure(); }});
  rows.push_back({"lp 3.3", [=](const Grasp_2& g) { return lp_3_3_checker->check(g).force_closure(); }});
  rows.push_back({"rayshoot", [=](const Grasp_2& g) { return ray_checker->check(g).force_closure(); }});
  rows.push_back({"hull", [&](const Grasp_2& g) { return check_hull(g).force_closure(); }});

  // Which stage of the geometric test's filter chain decided each grasp (not timed).
  std::array<long long, 3> decided_by{};
  for (const Grasp_2& grasp : grasps) ++decided_by[static_cast<int>(verdict.check(grasp).decided_by)];
  const auto percent = [&](Geometric_arithmetic stage) {
    return 100.0 * static_cast<double>(decided_by[static_cast<int>(stage)]) / static_cast<double>(grasps.size());
  };

  // The rows are timed in turn, in five rounds, and each row's time is the median of its rounds:
  // a burst of load on the shared machine then inflates one round of one row, not the ratios.
  // In a round a fast method repeats its pass over the grasps until 0.04 s of CPU time have
  // passed, so that its mean is not a clock artefact; a method whose pass takes over 0.5 s
  // runs in the first round only. The first pass records the verdicts.
  constexpr int rounds = 5;
  std::vector<std::vector<double>> cpu(rows.size()), wall(rows.size());
  std::vector<char> reference;
  using Clock = std::chrono::steady_clock;
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      Method_row& row = rows[r];
      if (round > 0 && cpu[r].front() * static_cast<double>(grasps.size()) > 0.5e6) continue;
      std::vector<char> verdicts(grasps.size());
      double seconds = 0.0, wall_seconds = 0.0;
      int passes = 0;
      do {
        const auto start = Clock::now();
        const double cpu_start = thread_cpu_seconds();
        for (std::size_t i = 0; i < grasps.size(); ++i) verdicts[i] = row.decide(grasps[i]) ? 1 : 0;
        seconds += thread_cpu_seconds() - cpu_start;
        wall_seconds += std::chrono::duration<double>(Clock::now() - start).count();
        ++passes;
      } while (seconds < 0.04 && passes < 20);
      const double evaluations = static_cast<double>(grasps.size()) * passes;
      cpu[r].push_back(1e6 * seconds / evaluations);
      wall[r].push_back(1e6 * wall_seconds / evaluations);
      row.passes += passes;
      if (round > 0) continue;
      if (reference.empty()) reference = verdicts;
      for (std::size_t i = 0; i < grasps.size(); ++i) {
        row.fc += verdicts[i];
        row.disagreements += verdicts[i] != reference[i];
      }
    }
  }
  const auto median = [](std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  };
  for (std::size_t r = 0; r < rows.size(); ++r) {
    rows[r].mean_microseconds = median(cpu[r]);
    rows[r].mean_wall_microseconds = median(wall[r]);
  }

  const double base = rows[0].mean_microseconds, base_with_quality = rows[1].mean_microseconds;
  if (arguments.json) {
    nlohmann::ordered_json out;
    out["benchmark"] = "fc2d";
    out["object"] = ellipse ? "ellipse rx = 2, ry = 1" : "rectangle 4 x 2";
    out["contacts"] = arguments.contacts;
    out["mu"] = mu;
    out["grasps"] = arguments.grasps;
    out["seed"] = arguments.seed;
    out["methods"] = nlohmann::ordered_json::array();
    bool agree = true;
    for (const Method_row& row : rows) {
      out["methods"].push_back({{"method", row.name},
                                {"grasps", arguments.grasps},
                                {"fc", row.fc},
                                {"mean_microseconds", row.mean_microseconds},
                                {"mean_wall_microseconds", row.mean_wall_microseconds},
                                {"ratio_to_geometric", row.mean_microseconds / base},
                                {"ratio_to_geometric_with_q_g", row.mean_microseconds / base_with_quality},
                                {"disagreements_with_geometric", row.disagreements},
                                {"passes", row.passes}});
      agree = agree && row.disagreements == 0;
    }
    out["all_agree"] = agree;
    out["geometric_decided_by_percent"] = {{"static_filter", percent(Geometric_arithmetic::static_filter)},
                                           {"intervals", percent(Geometric_arithmetic::intervals)},
                                           {"exact", percent(Geometric_arithmetic::exact)}};
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::printf("bench fc2d: %s, %d contacts, alpha = 20 deg, %d grasps, seed %llu, one thread\n",
              ellipse ? "ellipse rx = 2, ry = 1" : "rectangle 4 x 2 (axis-aligned normals)", arguments.contacts,
              arguments.grasps, static_cast<unsigned long long>(arguments.seed));
  std::printf("%-26s %8s %8s %10s %12s %12s %10s %14s\n", "method", "grasps", "FC", "us/grasp", "x geometric",
              "x geom+Q_G", "wall us", "disagreements");
  for (const Method_row& row : rows)
    std::printf("%-26s %8d %8lld %10.3f %12.2f %12.2f %10.3f %14lld\n", row.name.c_str(), arguments.grasps, row.fc,
                row.mean_microseconds, row.mean_microseconds / base, row.mean_microseconds / base_with_quality,
                row.mean_wall_microseconds, row.disagreements);
  std::printf("geometric test decided by: static filter %.2f %%, intervals %.2f %%, exact arithmetic %.2f %%\n",
              percent(Geometric_arithmetic::static_filter), percent(Geometric_arithmetic::intervals),
              percent(Geometric_arithmetic::exact));
  return 0;
}

const Command_registration registration(
    "bench", "fc2d",
    "planar force closure, every method on the thesis's ellipse grasps (SPEC 5/6): counts and time per grasp",
    [](CLI::App& command) {
      auto arguments = std::make_shared<Bench_fc2d_arguments>();
      command.add_option("--grasps", arguments->grasps, "number of random grasps, 1 to 1e9 (default 10000)")->check(integer_range<long long>(1, 1000000000));
      add_seed_option(command, arguments->seed, "random seed, 0 to 2^64-1 (default 1)");
      command.add_option("--contacts", arguments->contacts, "contacts per grasp, 2 to 100000 (default 4, as the thesis)")->check(integer_range<long long>(2, 100000));
      command.add_option("--object", arguments->object,
                         "ellipse (the thesis experiment, default) or rectangle (fixture-like: exactly parallel faces)");
      command.add_flag("--json", arguments->json, "print one JSON object instead of the table");
      command.footer(
          "Every method decides the same grasps in one run. 'us/grasp' is the mean CPU time of the (single) "
          "thread per grasp, the median of five rounds that time the methods in turn, 'wall us' the elapsed "
          "time, which a busy machine inflates. 'x geometric' is the "
          "method's CPU time divided by the geometric test's (verdict and certificate, as ray shooting gives), "
          "'x geom+Q_G' divided by the geometric test's with Q_G (a verdict and a quality, as the LP variant "
          "gives); 'geometric, verdict only' has neither certificate nor Q_G (a sampler's hot loop). "
          "'disagreements' counts grasps whose force-closure verdict differs from the geometric test's.");
      return [arguments] { return run_bench_fc2d(*arguments); };
    });

}  // namespace
}  // namespace poinsot::apps
