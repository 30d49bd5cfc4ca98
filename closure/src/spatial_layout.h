#pragma once
/// \file spatial_layout.h (private)
/// A spatial grasp laid out for the LPs of the spatial tests (SPEC 3, 9): one column per
/// primitive wrench, kept both as the exact data that defines it (`Primitive_wrench_3`) and in
/// floating point, and the conversions of separators and wrenches between the LPs' scaled rows
/// and grasp units (torques about `o`, not scaled by r_max).

#include <poinsot/closure/spatial.h>
#include <poinsot/geometry/wrench.h>

#include <Eigen/Core>

#include <span>
#include <vector>

namespace poinsot::detail {

/// The grasp laid out column by column: one column per primitive wrench. A checker keeps one
/// and lays every grasp out into it (`lay_out`): the buffers are reused between grasps.
struct Spatial_layout {
  std::vector<Primitive_wrench_3> sources;  ///< exact data of each column
  std::vector<Vector3> points;              ///< contact points
  std::vector<Vector3> zhat;                ///< unit inward normals
  std::vector<bool> frictionless;
  /// the columns of every contact's own pyramid edges (pitch 0: zero torque about itself),
  /// contact by contact; contact `i`'s are `own_edges(i)`
  std::vector<int> own_edge_columns;
  std::vector<int> own_edge_offsets;  ///< contact `i`'s start in `own_edge_columns`, and the end
  Eigen::MatrixXd wrenches;           ///< 6 x N, torques about o divided by r_max
  /// The LPs scale torques by this power of two near 1 / r_max instead (exact in the certified
  /// systems too, spatial_certify.h); LP solutions and verdicts do not depend on the scale.
  double torque_scale = 1.0;
  /// 6 x N, torques about o times `torque_scale` (the equilibrium LP's matrix)
  Eigen::MatrixXd lp_wrenches;
  int pyramid_edges = 0;  ///< columns whose exact direction is their force (the shifted ones)

  /// returns the columns of contact `i`'s own pyramid edges.
  std::span<const int> own_edges(int i) const {
    return std::span<const int>(own_edge_columns)
        .subspan(own_edge_offsets[i], own_edge_offsets[i + 1] - own_edge_offsets[i]);
  }
};

/// lays a valid grasp (`validate_grasp`, at least 3 pyramid edges) out into `layout`, reusing
/// its buffers: no allocation once they have grown to the grasp's size (the matrices: as long
/// as the column count stays the same). Floating point, except `sources`, the exact data.
void lay_out(const Grasp_3& grasp, const Spatial_options& options, Spatial_layout& layout);

/// returns the wrench column in grasp units (torque about o, not divided by r_max).
Vector6 grasp_units_wrench(const Vector6& scaled, double r_max);

/// returns a separator of the scaled LP rows (torques times `torque_scale`) as one in grasp
/// units.
Eigen::VectorXd grasp_units_separator(Eigen::VectorXd y, const Spatial_layout& layout);

/// returns, for a separator `y` of the wrenches about `reference` in grasp units (`y . w >= 0`
/// for every primitive wrench `w` taken about `reference`), the same separator for wrenches
/// about `o`, normalised: the external wrench the grasp cannot resist (SPEC 1 certificates).
Eigen::VectorXd unresisted_about_origin(const Eigen::VectorXd& y, const Vector3& reference, const Vector3& origin);

}  // namespace poinsot::detail
