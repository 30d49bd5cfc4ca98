#pragma once
/// \file spatial.h
/// Spatial force-closure tests (SPEC 3; thesis ch. 4): the central-axis LP tests FC_Test_1
/// and FC_Test_2, ray shooting, and the Ferrari-Canny hull (Qhull in R^6).

#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/friction_cone.h>
#include <poinsot/geometry/grasp.h>

#include <memory>

namespace poinsot {

struct Spatial_options {
  Cone_options_3 cone;          ///< pyramid edges `m` (default 12) and phase
  bool exact = false;           ///< re-solve deciding LPs with GLPK's exact rational simplex
  double tolerance = 1e-9;      ///< numerical tolerance of the default mode
  bool compute_linf = true;     ///< hull: also the Linf r_ball (Minkowski sum; small grasps only)
};

/// A reusable spatial checker: keeps its LP workspace between grasps. One per thread.
class Spatial_checker {
 public:
  explicit Spatial_checker(Spatial_options options = {});
  ~Spatial_checker();
  Spatial_checker(Spatial_checker&&) noexcept;
  Spatial_checker& operator=(Spatial_checker&&) noexcept;

  /// FC_Test_1 (Proposition 4.3): quality `q1` (smaller is better), `m_ball` when used.
  Verdict fc1(const Grasp_3& grasp);
  /// FC_Test_2 (Proposition 4.5): quality `q2`.
  Verdict fc2(const Grasp_3& grasp);
  /// ray shooting (Liu / Zheng-Qian), qualitative.
  Verdict ray_shooting(const Grasp_3& grasp);
  /// Ferrari-Canny with Qhull: `r_ball_l1`, `r_ball_linf` (if enabled), `volume`.
  Verdict hull(const Grasp_3& grasp);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace poinsot
