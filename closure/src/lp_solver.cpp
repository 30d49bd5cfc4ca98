#include "lp_solver.h"

#include <poinsot/geometry/error.h>

#include <glpk.h>

#include <cmath>
#include <string>
#include <vector>

namespace poinsot::detail {

Lp_problem Lp_problem::standard_form(Eigen::MatrixXd A, const Eigen::VectorXd& b, Eigen::VectorXd c) {
  Lp_problem problem;
  const Eigen::Index columns = A.cols();
  problem.A = std::move(A);
  problem.row_lower = b;
  problem.row_upper = b;
  problem.column_lower = Eigen::VectorXd::Zero(columns);
  problem.column_upper = Eigen::VectorXd::Constant(columns, std::numeric_limits<double>::infinity());
  problem.objective = std::move(c);
  return problem;
}

namespace {

int bound_type(double lower, double upper) {
  const bool has_lower = std::isfinite(lower), has_upper = std::isfinite(upper);
  if (has_lower && has_upper) return lower == upper ? GLP_FX : GLP_DB;
  if (has_lower) return GLP_LO;
  if (has_upper) return GLP_UP;
  return GLP_FR;
}

double finite_or_zero(double value) { return std::isfinite(value) ? value : 0.0; }

}  // namespace

struct Lp_solver::Impl {
  glp_prob* problem = glp_create_prob();
  std::vector<int> row_index, column_index;
  std::vector<double> values;
  ~Impl() { glp_delete_prob(problem); }
};

Lp_solver::Lp_solver() : m_impl(std::make_unique<Impl>()) {}
Lp_solver::~Lp_solver() = default;

Lp_result Lp_solver::solve(const Lp_problem& p, const Lp_options& options) {
  // GLPK aborts the whole process on an out-of-range parameter: refuse it here instead.
  if (!(options.tolerance > 0.0 && options.tolerance < 1.0))
    throw Error("LP tolerance must be in (0, 1), got " + std::to_string(options.tolerance));
  glp_prob* lp = m_impl->problem;
  glp_erase_prob(lp);
  const int rows = static_cast<int>(p.A.rows()), columns = static_cast<int>(p.A.cols());
  glp_set_obj_dir(lp, p.maximize ? GLP_MAX : GLP_MIN);
  if (rows > 0) glp_add_rows(lp, rows);
  if (columns > 0) glp_add_cols(lp, columns);
  for (int i = 0; i < rows; ++i)
    glp_set_row_bnds(lp, i + 1, bound_type(p.row_lower[i], p.row_upper[i]), finite_or_zero(p.row_lower[i]),
                     finite_or_zero(p.row_upper[i]));
  for (int j = 0; j < columns; ++j) {
    glp_set_col_bnds(lp, j + 1, bound_type(p.column_lower[j], p.column_upper[j]), finite_or_zero(p.column_lower[j]),
                     finite_or_zero(p.column_upper[j]));
    glp_set_obj_coef(lp, j + 1, p.objective[j]);
  }
  auto& ri = m_impl->row_index;
  auto& ci = m_impl->column_index;
  auto& values = m_impl->values;
  ri.assign(1, 0);
  ci.assign(1, 0);
  values.assign(1, 0.0);
  for (int j = 0; j < columns; ++j)
    for (int i = 0; i < rows; ++i)
      if (p.A(i, j) != 0.0) {
        ri.push_back(i + 1);
        ci.push_back(j + 1);
        values.push_back(p.A(i, j));
      }
  glp_load_matrix(lp, static_cast<int>(values.size()) - 1, ri.data(), ci.data(), values.data());

  glp_smcp parameters;
  glp_init_smcp(&parameters);
  parameters.msg_lev = GLP_MSG_OFF;
  parameters.presolve = GLP_OFF;
  parameters.tol_bnd = options.tolerance;
  Lp_result result;
  int code = glp_simplex(lp, &parameters);
  if (code == GLP_ESING || code == GLP_ECOND || code == GLP_EBOUND) {
    // Recover from a bad basis with a fresh standard basis once.
    glp_std_basis(lp);
    code = glp_simplex(lp, &parameters);
  }
  if (options.exact) code = glp_exact(lp, &parameters);
  if (code != 0) return result;

  auto read_basis = [&] {
    for (int j = 0; j < columns; ++j)
      if (glp_get_col_stat(lp, j + 1) == GLP_BS) result.basis.push_back(j);
    for (int i = 0; i < rows; ++i)
      if (glp_get_row_stat(lp, i + 1) == GLP_BS) result.basis.push_back(-1 - i);
    if (static_cast<int>(result.basis.size()) != rows) result.basis.clear();
  };
  switch (glp_get_status(lp)) {
    case GLP_OPT: result.status = Lp_status::optimal; read_basis(); break;
    case GLP_NOFEAS: result.status = Lp_status::infeasible; read_basis(); return result;
    case GLP_UNBND: result.status = Lp_status::unbounded; return result;
    default: {
      // The primal status tells infeasibility even when the overall status is undefined.
      if (glp_get_prim_stat(lp) == GLP_NOFEAS) result.status = Lp_status::infeasible;
      return result;
    }
  }
  result.objective = glp_get_obj_val(lp);
  result.x.resize(columns);
  for (int j = 0; j < columns; ++j) result.x[j] = glp_get_col_prim(lp, j + 1);
  result.row_duals.resize(rows);
  for (int i = 0; i < rows; ++i) result.row_duals[i] = glp_get_row_dual(lp, i + 1);
  return result;
}

}  // namespace poinsot::detail
