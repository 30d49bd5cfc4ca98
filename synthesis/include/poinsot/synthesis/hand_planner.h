#pragma once
/// \file hand_planner.h
/// The thesis's grasp planner for robot hands (SPEC 8, chapter 5): simulated annealing over
/// postures `x_sp` (hand_posture.h); each posture is executed (approach, closing, back-off:
/// hand_closing.h) and every closing with enough contacts is scored by the exact FC_Test_1
/// (`Q1`, contacts in the canonical order) and Ferrari-Canny `r_ball` (L1, Qhull), both
/// reported for every grasp; the best `top` distinct force-closure grasps are returned.
///
/// Energy (minimised; finite for every posture, graded for non-FC ones, never +inf, so
/// Metropolis never sees `inf - inf`; hands-research risk 3):
///   force closure:   `Q1` (objective q1) or `1 - r_ball` (objective r_ball);
///   touching, not FC: `100 + 10 * (contacts missing below the minimum) + 5 * |mean unit normal|
///                     + 5 when not in equilibrium` (the mean normal is 0 for balanced pushes);
///   invalid posture (start pose in collision, approach missing the object or blocked, no
///   contact at all): 200, counted against the invalid budget.
///
/// Budgets (table A.1 read as budgets, SPEC 8): `postures` generated states (1000; 500 for the
/// four-finger hand) and `max_invalid` invalid ones (500; 200); the run stops at either. The
/// temperature falls geometrically from `initial_temperature` (150; 80) to 1e-4 of it over the
/// budget; on the energy scale above, 150 lets the search cross the non-FC plateau early and
/// refines `Q1` late. A.1's 120 accepted states is reported, not used as a stop (it would end
/// the run after about 130 postures at this temperature).
///
/// Parallelism and reproducibility: `chains` independent annealing chains (default 8, fixed
/// independently of the thread count), each with its own stream `Split_mix(seed, chain)`,
/// run on TBB; the results are merged in chain order, so one seed gives the same grasps on any
/// thread count.

#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/grasp.h>
#include <poinsot/synthesis/hand_closing.h>
#include <poinsot/synthesis/hand_posture.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace poinsot {

enum class Grasp_objective { q1, r_ball };

struct Hand_planner_options {
  int postures = 0;                          ///< generated postures; 0: table A.1 (1000, four-finger 500)
  int max_invalid = -1;                      ///< invalid postures allowed; -1: table A.1 (500, four-finger 200)
  std::optional<double> initial_temperature; ///< empty: table A.1 (150, four-finger 80)
  int chains = 8;                            ///< independent annealing chains (>= 1)
  int top = 5;                               ///< distinct FC grasps returned
  Grasp_objective objective = Grasp_objective::q1;
  std::optional<double> mu;                  ///< overrides every link's friction
  std::uint64_t seed = 1;
  int threads = 0;                           ///< 0: all cores
  double distinct_distance = 5.0;            ///< mm: grasps whose palms are closer (and turned by < 0.1 rad) are one
  Closing_options closing;
  Posture_frame frame;                       ///< the object's centre of mass and `r_max` (the grasp's origin and torque scale)
  /// called after each posture with (postures done, postures planned); may be called from
  /// several threads at once (must be thread-safe)
  std::function<void(long long, long long)> progress;
};

/// One force-closure grasp found by the planner.
struct Planned_grasp {
  Closed_hand hand;                 ///< palm, DOFs, joints, contacts
  Grasp_3 grasp;                    ///< the problem scored: contacts in canonical order, origin, r_max
  int cone_edges = 12;
  Verdict fc1;                      ///< exact FC_Test_1 (`Q1`)
  Verdict hull;                     ///< Ferrari-Canny (`r_ball_l1`); its verdict is the certified one
  Posture_variables posture;
  int chain = 0;
  long long posture_index = 0;      ///< within its chain
  int back_off = 0;                 ///< which closing of the posture (0: the first)
  double energy = 0.0;
};

/// Counts of what the run tried.
struct Hand_planner_summary {
  long long postures = 0;             ///< generated (evaluated) postures
  long long invalid = 0;              ///< of which invalid (the sum of the three below and no-contact)
  long long start_in_collision = 0;
  long long approach_missed = 0;
  long long approach_blocked = 0;
  long long no_contact = 0;           ///< approached and closed but never touched with a contact link
  long long closings = 0;             ///< closings executed (back-offs included)
  long long scored = 0;               ///< closings with enough contacts to score
  long long force_closure = 0;        ///< scored closings in force closure
  long long fc_postures = 0;          ///< postures with at least one FC closing
  long long accepted = 0;             ///< Metropolis acceptances over all chains
  std::uint64_t rays_cast = 0;
  std::uint64_t distance_queries = 0;
  double seconds = 0.0;
  std::vector<std::string> chain_stops;  ///< per chain: "postures" or "invalid"
};

struct Hand_planner_result {
  std::vector<Planned_grasp> grasps;  ///< best first (by the objective), distinct, at most `top`
  Hand_planner_summary summary;
};

/// plans grasps of the scene's object with `hand`. Throws `Error` for bad options.
[[nodiscard]] Hand_planner_result plan_hand_grasps(const Hand& hand, const Grasp_scene& scene,
                                                   const Hand_planner_options& options);

/// scores one closed hand (exact FC_Test_1 with the canonical order, and `r_ball`); returns
/// nothing when it has fewer contacts than the minimum (3; 2 when every contact is soft).
struct Scored_closing {
  Grasp_3 grasp;
  Verdict fc1;
  Verdict hull;
};
[[nodiscard]] std::optional<Scored_closing> score_closing(const Closed_hand& closed, const Posture_frame& frame,
                                                          int cone_edges);

}  // namespace poinsot
