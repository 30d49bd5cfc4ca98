#pragma once
/// \file spatial_decision.h (private)
/// FC_Test_1's certified decision (SPEC 3, Proposition 4.3; SPEC 9) and its parts, shared by
/// every spatial method: (i) the forces through a contact positively span R^3
/// (spatial_forces_span.cpp), (ii) the torques about it positively span R^3, Proposition 4.4
/// (spatial_torques_span.cpp), and for a grasp that is not FC, marginal or not in equilibrium
/// by the equilibrium LP (spatial_equilibrium.cpp). Exact when `Spatial_options::certified`:
/// every floating-point LP basis is certified exactly (spatial_certify.h) or the exact LP
/// decides; otherwise the thesis's floating-point tests with the tolerance.

#include "spatial_certify.h"
#include "spatial_exact.h"
#include "spatial_layout.h"
#include "spatial_lp.h"

#include <poinsot/closure/spatial.h>

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace poinsot::detail {

/// The closure decision of one method, before it becomes a Verdict.
struct Decision {
  Closure closure = Closure::not_in_equilibrium;
  std::vector<int> spanning;                  ///< FC: columns that positively span R^6
  bool spanning_all = false;                  ///< FC: the whole set (no smaller one was identified)
  std::optional<Eigen::VectorXd> unresisted;  ///< not FC: unit external wrench about o, grasp units
  std::string note;
};

/// Test (i) of Proposition 4.3 at contact k: do the forces through c_k positively span R^3?
struct Span_at {
  bool spans = false;
  /// the answer is exact (certified mode) or the floating-point one (float mode); false when
  /// a floating-point infeasible LP still awaits its proof (`prove_not_spanning`)
  bool settled = true;
  double objective = 0.0;                 ///< optimum of the LP with b = -zhat_k (the quality term)
  bool support_known = true;              ///< false when the exact LP decided (no basis)
  std::vector<int> support;               ///< columns of a non-negative null torque combination
  std::optional<Eigen::VectorXd> farkas;  ///< when not: a separator about c_k, grasp units
  Lp_answer pending;                      ///< the unproven infeasible LP and its system
  std::optional<Exact_system> pending_system;

  /// makes the span a fresh one (not spanning, settled, no support); the buffers keep their
  /// capacity.
  void reset() {
    spans = false;
    settled = true;
    objective = 0.0;
    support_known = true;
    support.clear();
    farkas.reset();
    pending_system.reset();
  }
};

/// The deciding LPs and exact predicates of the spatial tests, with their workspace.
class Spatial_decider {
 public:
  explicit Spatial_decider(const Spatial_options& options) : m_options(options), m_lp(options) {}

  /// The certified LPs at a contact ask for `x >= delta` on every column (spatial_certify.h):
  /// a solution then certifies that the torques about c_k have a strictly positive null
  /// combination over every column, so Proposition 4.4 needs only their exact rank, and a
  /// Farkas certificate shows that the wrenches do not positively span R^6. `q1` is then
  /// `min 1^T x` over `x >= delta`, which differs from the thesis's optimum by about 1e-10
  /// relative.
  static constexpr double certification_shift = 0x1p-40;

  /// FC_Test_1's decision (Proposition 4.3 at contact k), exact when `certified`; sets
  /// `quality.q1` (FC) and `quality.m_ball` (when the torque hull decided).
  Decision fc1_decision(const Spatial_layout& layout, const Grasp_3& grasp, int k, Quality& quality,
                        bool exact_only = false);

  /// The exact verdict of any method: FC_Test_1's certified decision at contact 0 (used by ray
  /// shooting and the hull, whose own deciders are floating point).
  Decision exact_decision(const Spatial_layout& layout, const Grasp_3& grasp);

  /// test (i) at contact k into `span` (reset first): the LP with `b = -zhat_k`, and three
  /// more when the contact's own cone does not hold `zhat_k` strictly (frictionless, or not
  /// certified inside). With `exact_only` CGAL's exact LP decides every one.
  void forces_span_at(const Spatial_layout& layout, int k, Span_at& span, bool exact_only = false);

  /// settles a span whose floating-point LP was infeasible: its phase-1 basis certified as a
  /// Farkas separator, else CGAL's exact LP. Returns true when the LP is infeasible exactly.
  bool prove_not_spanning(Span_at& span, const Spatial_layout& layout);

  /// Status of a grasp the method found not FC: marginal (the origin of wrench space in the
  /// hull of the primitive wrenches) or not in equilibrium, by the equilibrium LP
  /// `W lambda = 0, 1^T lambda = 1, lambda >= 0`. Certified: phase 1's separator `y` has a
  /// margin (`y . w >= 1` for every wrench), so intervals prove it directly; a feasible basis is
  /// solved exactly; otherwise CGAL's exact LP. Sets the unresisted wrench of a grasp not in
  /// equilibrium when the decision has none yet. `hint`: a separator to try first
  /// (`separator_hint`).
  void classify_not_fc(Decision& decision, const Spatial_layout& layout, const Grasp_3& grasp,
                       const std::optional<Eigen::VectorXd>& hint = std::nullopt);

  /// returns the separator of a failed LP at c_k (`y . w >= 0` for every wrench, floating
  /// point) about `o` in the equilibrium LP's rows, if the LP gave one.
  static std::optional<Eigen::VectorXd> separator_hint(const Span_at& span, const Spatial_layout& layout, int k,
                                                       const Grasp_3& grasp);

  /// returns the note of a verdict decided by a failed test (i) at contact k.
  std::string not_spanning_note(int k) const;

  /// returns the LP workspace (its GLPK solver, its count of exact fallbacks).
  Spatial_lp& lp() { return m_lp; }
  const Spatial_lp& lp() const { return m_lp; }

 private:
  void set_lp_at(const Spatial_layout& layout, int k);
  bool forces_reach(const Spatial_layout& layout, int k, const Vector3& force, Span_at& span, bool first,
                    bool exact_only);
  bool torques_span(const Span_at& span, int k, const Spatial_layout& layout, const Grasp_3& grasp, Decision& decision,
                    std::optional<double>& m_ball, std::optional<Vector3>& separator);
  bool classify_by_separator(Decision& decision, const Spatial_layout& layout, const Grasp_3& grasp,
                             const Eigen::VectorXd& y);

  Spatial_options m_options;
  Spatial_lp m_lp;
  // One workspace per kind of LP, so that each keeps its size from grasp to grasp: the LPs at
  // a contact (6 rows), the equilibrium LP (7 rows), and the equilibrium LP on the columns a
  // separator leaves tight (7 rows).
  Lp_workspace m_contact_lp, m_equilibrium_lp, m_tight_lp;
  Eigen::VectorXd m_edge_sum;  // the LP's pyramid-edge columns summed (the certification shift)
  // Buffers reused between LPs and grasps: the hot loop allocates nothing once they have grown.
  Span_at m_span;                                           // fc1_decision's test (i)
  std::vector<int> m_support;                               // one LP's support
  std::vector<Vector3> m_edges;                             // a contact's own pyramid edges
  std::vector<Torque_source> m_torques, m_support_torques;  // test (ii)
  std::vector<int> m_torque_columns, m_support_columns;
};

}  // namespace poinsot::detail
