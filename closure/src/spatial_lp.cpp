#include "spatial_lp.h"

#include <poinsot/geometry/error.h>

namespace poinsot::detail {

const Lp_answer& Spatial_lp::solve(const Lp_workspace& lp) {
  Lp_answer& answer = m_answer;
  answer.feasible = false;
  answer.objective = 0.0;
  answer.farkas.resize(0);
  answer.solved = true;
  if (m_options.solver == Spatial_lp_solver::dense) {
    const Dense_result& dense = m_dense_result;
    m_dense.solve(lp.A, lp.b, lp.c, m_options.tolerance, m_dense_result);
    if (dense.status != Dense_status::failed) {
      answer.feasible = dense.status == Dense_status::optimal;
      answer.objective = dense.objective;
      if (answer.feasible) answer.x = dense.x;
      answer.farkas = dense.farkas;
      answer.basis.entries = dense.basis;
      answer.basis.row_signs = dense.basis_row_signs;
      return answer;
    }
  }
  const Lp_result result = m_glpk.solve(Lp_problem::standard_form(lp.A, lp.b, lp.c), {false, m_options.tolerance});
  answer.basis.entries.clear();
  answer.basis.row_signs.clear();
  if (result.status == Lp_status::failed) {
    if (!m_options.certified) throw Solver_failure("spatial LP: GLPK failed to solve a closure LP");
    answer.solved = false;
    return answer;
  }
  answer.feasible = result.status == Lp_status::optimal;
  answer.objective = result.objective;
  answer.x = result.x;
  answer.basis.entries = result.basis;
  return answer;
}

bool Spatial_lp::exactly_feasible(Exact_system system) {
  ++m_exact_fallbacks;
  system.shift = 0.0;  // the exact LP answers the question itself, without the shift
  return detail::exactly_feasible(system);
}

std::optional<double> Spatial_lp::exact_optimum(Exact_system system) {
  ++m_exact_fallbacks;
  system.shift = 0.0;
  return detail::exact_optimum(system);
}

}  // namespace poinsot::detail
