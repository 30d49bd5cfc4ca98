#include "planar_contact_problem.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/geometry/error.h>
#include <poinsot/synthesis/planar_synthesis.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

namespace poinsot {

std::string_view objective_name(Planar_objective objective) {
  switch (objective) {
    case Planar_objective::q_g: return "qg";
    case Planar_objective::lp: return "lp";
    case Planar_objective::r_ball: return "rball";
    case Planar_objective::d_optimality: return "dopt";
  }
  return "qg";
}

Planar_objective parse_planar_objective(std::string_view name) {
  if (name == "qg") return Planar_objective::q_g;
  if (name == "lp") return Planar_objective::lp;
  if (name == "rball") return Planar_objective::r_ball;
  if (name == "dopt") return Planar_objective::d_optimality;
  throw Error("unknown objective '" + std::string(name) + "' (expected qg, lp, rball or dopt)");
}

bool Boundary_interval::contains(double s) const {
  if (begin == end) return false;
  if (begin < end) return begin <= s && s <= end;
  return s >= begin || s <= end;  // wraps through s = 0
}

double Boundary_interval::length() const { return begin <= end ? end - begin : 1.0 - begin + end; }

double layout_distance(const std::vector<double>& a, const std::vector<double>& b, bool interchangeable) {
  if (a.size() != b.size()) throw Error("layout distance of layouts with different contact counts");
  const std::size_t n = a.size();
  if (!interchangeable) {
    double largest = 0.0;
    for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, Planar_boundary::circular_distance(a[i], b[i]));
    return largest;
  }
  std::vector<double> sa = a, sb = b;
  for (double& s : sa) s -= std::floor(s);
  for (double& s : sb) s -= std::floor(s);
  std::sort(sa.begin(), sa.end());
  std::sort(sb.begin(), sb.end());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t shift = 0; shift < n; ++shift) {
    double largest = 0.0;
    for (std::size_t i = 0; i < n && largest < best; ++i)
      largest = std::max(largest, Planar_boundary::circular_distance(sa[i], sb[(i + shift) % n]));
    best = std::min(best, largest);
  }
  return best;
}

namespace {

/// returns why closure is impossible before any search, or an empty string.
std::string impossibility(const Planar_boundary& boundary, const Planar_synthesis_options& options) {
  const int n = options.contacts;
  std::vector<double> mu = options.contact_mu.empty() ? std::vector<double>(n, options.mu) : options.contact_mu;
  int wrenches = 0;
  for (double m : mu) wrenches += m > 0.0 ? 2 : 1;
  const bool frictionless = std::all_of(mu.begin(), mu.end(), [](double m) { return m == 0.0; });
  std::ostringstream reason;
  if (wrenches < 4) {
    if (frictionless)
      reason << "form closure of a planar part needs at least 4 frictionless contacts; " << n << " cannot close it "
             << "(their " << wrenches << " contact wrenches cannot positively span the 3-dimensional wrench space)";
    else
      reason << n << " contacts give only " << wrenches << " primitive contact wrenches (2 per frictional contact, "
             << "1 per frictionless one); at least 4 are needed to positively span the 3-dimensional wrench space";
    return reason.str();
  }
  if (frictionless) {
    if (const auto centre = boundary.normals_meet_at()) {
      reason << "frictionless contacts on a circle can never hold it: every contact normal passes through the centre ("
             << centre->x() << ", " << centre->y() << "), so no contact force has a moment about it and no torque "
             << "about the centre can be resisted (form closure is impossible; add friction or use another shape)";
      return reason.str();
    }
  }
  return {};
}

Planar_synthesis_result finish(const Planar_boundary& boundary, const Planar_synthesis_options& options,
                               const detail::Planar_contact_problem& problem) {
  Planar_synthesis_result result;
  result.evaluations = problem.evaluations();
  result.first_closure_evaluation = problem.first_closure_evaluation();
  Planar_lp_checker lp_checker;
  Planar_ray_shooting_checker ray_checker;
  for (const detail::Archived_layout& archived : problem.archive()) {
    Planar_layout layout;
    layout.s = archived.s;
    layout.grasp = problem.grasp(archived.s);
    layout.objective = archived.objective;
    Geometric_options geometric = options.geometric;
    geometric.compute_quality = true;
    geometric.compute_certificate = true;
    layout.geometric = check_geometric(layout.grasp, geometric).verdict;
    layout.lp = lp_checker.check(layout.grasp);
    layout.hull = check_hull(layout.grasp);
    layout.ray_shooting = ray_checker.check(layout.grasp);
    result.layouts.push_back(std::move(layout));
  }
  result.feasible = !result.layouts.empty();
  if (!result.feasible) {
    std::ostringstream reason;
    reason << "no force-closure layout of " << options.contacts << " contacts was found on the "
           << boundary.description() << " in " << result.evaluations
           << " evaluations (a failed search, not a proof that none exists: try more contacts, friction, or fewer "
              "constraints)";
    result.reason = reason.str();
  }
  return result;
}

/// returns the answer for a problem that provably has no layout (with the reason), or nothing.
std::optional<Planar_synthesis_result> proven_impossible(const Planar_boundary& boundary,
                                                         const Planar_synthesis_options& options) {
  std::string reason = impossibility(boundary, options);
  if (reason.empty()) return std::nullopt;
  Planar_synthesis_result result;
  result.reason = std::move(reason);
  result.proven_impossible = true;
  return result;
}

}  // namespace

Planar_synthesis_result synthesise_planar(const Planar_boundary& boundary, const Planar_synthesis_options& options) {
  validate_schedule(options.schedule);
  detail::Planar_contact_problem problem(boundary, options);
  if (auto impossible = proven_impossible(boundary, options)) return *impossible;
  Random random(options.seed);
  Annealing_observer observer;
  if (options.progress) observer = [&](int done, int planned, double) { options.progress(done, planned); };
  const auto run = anneal(problem, options.schedule, random, observer);
  Planar_synthesis_result result = finish(boundary, options, problem);
  result.initial_temperature = run.initial_temperature;
  result.temperature_steps = run.temperature_steps;
  result.stop_reason = run.stop_reason;
  for (double energy : run.best_energy_per_step)
    result.best_objective_per_step.push_back(energy < 4.5 ? problem.objective_of_energy(energy)
                                                          : std::numeric_limits<double>::quiet_NaN());
  return result;
}

Planar_synthesis_result random_search_planar(const Planar_boundary& boundary, const Planar_synthesis_options& options,
                                             long long evaluations) {
  detail::Planar_contact_problem problem(boundary, options);
  if (auto impossible = proven_impossible(boundary, options)) return *impossible;
  Random random(options.seed);
  const auto run = random_search(problem, evaluations, random);
  Planar_synthesis_result result = finish(boundary, options, problem);
  result.stop_reason = run.stop_reason;
  return result;
}

}  // namespace poinsot
