// Test (ii) of FC_Test_1 (SPEC 3, Propositions 4.3 and 4.4) at a contact c_k: do the torques
// about c_k positively span R^3? Decided on the exact torques of the input doubles (SPEC 9,
// spatial_exact.h).
#include "spatial_decision.h"
#include "spatial_exact.h"

#include <array>
#include <span>
#include <string>

namespace poinsot::detail {
namespace {

/// sets `torques` to those about c_k that take part in (ii) -- every column but the contact's
/// own pyramid edges (whose torque about c_k is exactly zero) -- and `columns` to theirs.
void torques_about(const Spatial_layout& layout, int k, std::vector<Torque_source>& torques,
                   std::vector<int>& columns) {
  torques.clear();
  columns.clear();
  for (std::size_t j = 0; j < layout.sources.size(); ++j) {
    const Primitive_wrench_3& w = layout.sources[j];
    if (w.contact == k && w.pitch == 0.0) continue;
    torques.push_back({&w, layout.points[k]});
    columns.push_back(static_cast<int>(j));
  }
}

}  // namespace

/// Test (ii) of Proposition 4.3 at c_k through Proposition 4.4 on the LP optimum's support.
/// Ranks and signs are evaluated exactly on the torques of the input doubles (not on the
/// rounded torques of the LP matrix: the torques of one contact about another lie exactly in
/// a plane, and rounding scatters them to both sides of it, which would turn a marginal grasp
/// -- no moment about the line c_k c_i in one sense -- into FC). On success `spanning`
/// receives torque columns that positively span R^3; on failure `separator` a unit `u` with
/// `u . t >= 0` for every torque about c_k.
bool Spatial_decider::torques_span(const Span_at& span, int k, const Spatial_layout& layout, const Grasp_3& grasp,
                                   Decision& decision, std::optional<double>& m_ball,
                                   std::optional<Vector3>& separator) {
  std::vector<Torque_source>& support = m_support_torques;
  std::vector<int>& support_columns = m_support_columns;
  support.clear();
  support_columns.clear();
  if (span.support_known) {
    for (int j : span.support) {
      const Primitive_wrench_3& w = layout.sources[j];
      if (w.contact == k && w.pitch == 0.0) continue;
      support.push_back({&w, layout.points[k]});
      support_columns.push_back(j);
    }
  }
  const int rank = span.support_known ? torque_rank(support) : -1;
  if (rank == 3) {
    decision.spanning = support_columns;
    return true;
  }
  // Every torque about c_k, for the tests below.
  const std::vector<Torque_source>& all = m_torques;
  const std::vector<int>& all_columns = m_torque_columns;
  torques_about(layout, k, m_torques, m_torque_columns);
  if (rank == 2) {
    // The support torques positively span a plane; FC iff some torque lies strictly on each side.
    std::size_t first = 0;
    while (torque_rank(std::span(support).subspan(first, 1)) == 0) ++first;
    std::size_t second = first + 1;
    while (torque_rank(std::array<Torque_source, 2>{support[first], support[second]}) < 2) ++second;
    int above = -1, below = -1;
    for (std::size_t t = 0; t < all.size() && (above < 0 || below < 0); ++t) {
      const int sign = torque_triple_sign(support[first], support[second], all[t]);
      if (sign > 0 && above < 0) above = all_columns[t];
      if (sign < 0 && below < 0) below = all_columns[t];
    }
    if (above >= 0 && below >= 0) {
      decision.spanning = support_columns;
      decision.spanning.push_back(above);
      decision.spanning.push_back(below);
      return true;
    }
    const Vector3 normal = support[first].rounded().cross(support[second].rounded()).normalized();
    separator = below < 0 ? normal : Vector3(-normal);
    return false;
  }
  decision.note = span.support_known
                      ? "support of rank " + std::to_string(rank) + ": torques decided by their exact hull"
                      : "torques decided by their exact hull (the LP basis was not certified)";
  const Torque_hull hull = exact_torque_hull(all, grasp.r_max);
  m_ball = hull.m_ball;
  if (hull.spans) {
    decision.spanning = all_columns;
    return true;
  }
  separator = hull.separating;
  return false;
}

}  // namespace poinsot::detail
