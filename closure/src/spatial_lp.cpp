#include "spatial_lp.h"

#include <poinsot/geometry/error.h>

#include <utility>

namespace poinsot::detail {

Lp_answer Spatial_lp::solve_standard() {
  Lp_answer answer;
  if (m_options.solver == Spatial_lp_solver::dense) {
    Dense_result dense_result = m_dense.solve(A, b, c, m_options.tolerance);
    if (dense_result.status != Dense_status::failed) {
      answer.feasible = dense_result.status == Dense_status::optimal;
      answer.objective = dense_result.objective;
      answer.x = std::move(dense_result.x);
      answer.farkas = std::move(dense_result.farkas);
      answer.basis = {std::move(dense_result.basis), std::move(dense_result.basis_row_signs)};
      return answer;
    }
  }
  const Lp_result result = m_glpk.solve(Lp_problem::standard_form(A, b, c), {false, m_options.tolerance});
  if (result.status == Lp_status::failed) {
    if (!m_options.certified) throw Solver_failure("spatial LP: GLPK failed to solve a closure LP");
    answer.solved = false;
    return answer;
  }
  answer.feasible = result.status == Lp_status::optimal;
  answer.objective = result.objective;
  answer.x = result.x;
  answer.basis = {result.basis, {}};
  return answer;
}

bool Spatial_lp::exactly_feasible(Exact_system system) {
  ++m_exact_fallbacks;
  system.shift = 0.0;  // the exact LP answers the question itself, without the shift
  return detail::exactly_feasible(system);
}

}  // namespace poinsot::detail
