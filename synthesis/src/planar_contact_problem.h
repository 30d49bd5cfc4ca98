#pragma once
/// \file planar_contact_problem.h
/// The annealing problem behind `synthesise_planar` (private): states are the contact
/// parameters `s_1..s_n`; it keeps the top-k archive and the first-closure count as it
/// evaluates energies (see planar_synthesis.h for the energy).

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/closure/planar_geometric.h>
#include <poinsot/synthesis/planar_synthesis.h>

#include <optional>
#include <vector>

namespace poinsot::detail {

/// A force-closure layout kept for the answer.
struct Archived_layout {
  std::vector<double> s;
  double energy = 0.0;
  double objective = 0.0;
};

/// A layout under search: the parameters and, cached, their boundary points (one contact
/// moves per step, so the others need not be evaluated again).
struct Layout_state {
  std::vector<double> s;
  std::vector<Boundary_point> points;
};

class Planar_contact_problem {
 public:
  using State = Layout_state;

  /// validates the options against the boundary; throws `Error` for bad options.
  Planar_contact_problem(const Planar_boundary& boundary, const Planar_synthesis_options& options);

  int dimension() const { return m_contacts; }
  /// returns a uniformly random layout satisfying the constraints; throws `Error` when 1000
  /// draws find none.
  State random_state(Random& random);
  /// moves one contact: a Gaussian step of `max(1e-3, 0.15 sqrt(ratio))` in `s`, or with
  /// probability 0.1 a fresh uniform position; constraint-violating moves are redrawn (50
  /// times, then the state is returned unchanged).
  State neighbour(const State& state, double ratio, Random& random);
  /// returns the energy and records closure layouts.
  double energy(const State& state);

  /// builds the grasp of a layout (origin: the boundary's centroid; r_max: its r_max).
  Grasp_2 grasp(const std::vector<double>& s) const;
  /// converts an energy of a closure layout back into the objective's value.
  double objective_of_energy(double energy) const;
  /// returns whether contacts are interchangeable for the layout distance.
  bool interchangeable() const { return m_interchangeable; }
  /// the archive, best first.
  std::vector<Archived_layout> archive() const;
  long long evaluations() const { return m_evaluations; }
  long long first_closure_evaluation() const { return m_first_closure; }

 private:
  double sample_allowed(int contact, Random& random) const;
  /// returns the boundary point of contact `contact` at `s` when it is allowed there.
  std::optional<Boundary_point> allowed_point(int contact, double s) const;
  bool spacing_ok(const State& state, int moved) const;
  void archive_layout(const std::vector<double>& s, double energy, double objective);

  const Planar_boundary& m_boundary;
  Planar_synthesis_options m_options;
  int m_contacts = 0;
  std::vector<double> m_mu;
  std::vector<std::vector<Boundary_interval>> m_intervals;  ///< per contact, empty = whole boundary
  bool m_interchangeable = true;
  Geometric_checker m_checker;
  Planar_lp_checker m_lp_checker;  ///< the LP objective's workspace (kept between evaluations)
  Grasp_2 m_grasp;
  std::vector<Archived_layout> m_archive;
  long long m_evaluations = 0;
  long long m_first_closure = -1;
};

/// returns the distance from the origin to the convex hull of the columns (Frank-Wolfe with
/// exact line search, at most 40 iterations: a guide for the search, accurate to about
/// 1e-3; floating point).
double distance_to_hull(const Wrenches_2& points);

}  // namespace poinsot::detail
