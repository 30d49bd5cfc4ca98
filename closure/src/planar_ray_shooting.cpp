/// The planar ray-shooting baseline (SPEC 3 on planar wrenches): the generic core of
/// ray_shooting.h on the primitive wrenches of a `Grasp_2`.

#include "lp_solver.h"
#include "planar_grasp_validation.h"
#include "ray_shooting.h"

#include <poinsot/closure/planar_baselines.h>
#include <poinsot/geometry/wrench.h>

#include <string>

namespace poinsot {

struct Planar_ray_shooting_checker::Impl {
  detail::Lp_solver solver;
};

Planar_ray_shooting_checker::Planar_ray_shooting_checker(Ray_shooting_options options)
    : m_options(options), m_impl(std::make_unique<Impl>()) {}
Planar_ray_shooting_checker::~Planar_ray_shooting_checker() = default;
Planar_ray_shooting_checker::Planar_ray_shooting_checker(Planar_ray_shooting_checker&&) noexcept = default;
Planar_ray_shooting_checker& Planar_ray_shooting_checker::operator=(Planar_ray_shooting_checker&&) noexcept = default;

Verdict check_ray_shooting(const Grasp_2& grasp, const Ray_shooting_options& options) {
  return Planar_ray_shooting_checker(options).check(grasp);
}

Verdict Planar_ray_shooting_checker::check(const Grasp_2& grasp) {
  const Ray_shooting_options& options = m_options;
  detail::validate_planar_grasp(grasp, "rayshoot");
  detail::Lp_solver& solver = m_impl->solver;
  const Wrenches_2 wrenches = primitive_wrenches(grasp);
  const detail::Ray_shooting_result result =
      detail::shoot_ray(wrenches, solver, detail::Lp_options{options.exact, options.tolerance});
  Verdict verdict;
  verdict.method = Method::rayshoot;
  verdict.exact = false;
  verdict.tolerance = options.tolerance;
  verdict.closure = result.closure;
  Planar_wrench_certificate& certificate = verdict.certificate.emplace<Planar_wrench_certificate>();
  if (result.closure == Closure::force_closure) {
    for (Eigen::Index i = 0; i < wrenches.cols(); ++i) {
      Vector3 wrench = wrenches.col(i);
      wrench[2] *= grasp.r_max;
      certificate.spanning.push_back(wrench);
    }
  } else if (result.separating_normal.size() == 3) {
    certificate.unresisted_wrench = Vector3(-detail::grasp_units_normal(result.separating_normal, grasp.r_max));
  }
  if (result.rank < 3) verdict.note = "the primitive wrenches are flat (numerical rank " + std::to_string(result.rank) + ")";
  return verdict;
}

}  // namespace poinsot
