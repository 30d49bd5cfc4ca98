#pragma once
/// \file spatial_lp_rows.h (private)
/// One value per row of a spatial LP (SPEC 3): 6 rows, or 7 with the equilibrium LP's sum
/// row. Stored inline, so that right-hand sides and Farkas vectors cost no heap allocation in
/// the checkers' hot loops.

#include <Eigen/Core>

namespace poinsot::detail {

using Row_values = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 7, 1>;

}  // namespace poinsot::detail
