#include "spatial_hull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace poinsot::detail {

Qhull_ball qhull_ball(const Eigen::MatrixXd& points) {
  Qhull_ball result;
  const int dimension = static_cast<int>(points.rows());
  const int count = static_cast<int>(points.cols());
  if (count <= dimension) {
    result.error = "fewer points than needed for a full-dimensional hull";
    return result;
  }
  std::vector<coordT> coordinates(static_cast<std::size_t>(dimension) * count);
  for (int j = 0; j < count; ++j)
    for (int i = 0; i < dimension; ++i) coordinates[static_cast<std::size_t>(j) * dimension + i] = points(i, j);

  // Qhull's messages go to a memory stream: the first line becomes the error text.
  char* buffer = nullptr;
  std::size_t buffer_size = 0;
  FILE* errors = open_memstream(&buffer, &buffer_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, errors);
  char command[] = "qhull Qt";
  const int exit_code = qh_new_qhull(qh, dimension, count, coordinates.data(), False, command, nullptr, errors);
  if (exit_code == 0) {
    result.ok = true;
    result.r_ball = std::numeric_limits<double>::infinity();
    result.worst_normal = Eigen::VectorXd::Zero(dimension);
    facetT* facet;
    FORALLfacets {
      const double distance = -facet->offset;
      if (distance < result.r_ball) {
        result.r_ball = distance;
        for (int i = 0; i < dimension; ++i) result.worst_normal[i] = facet->normal[i];
      }
    }
    qh_getarea(qh, qh->facet_list);
    result.volume = qh->totvol;
  }
  qh_freeqhull(qh, !qh_ALL);
  int current_long = 0, total_long = 0;
  qh_memfreeshort(qh, &current_long, &total_long);
  std::fclose(errors);
  if (exit_code != 0) {
    std::string text = buffer ? std::string(buffer, buffer_size) : std::string();
    const std::size_t start = text.find("QH");
    if (start != std::string::npos) text = text.substr(start);
    const std::size_t end = text.find('\n');
    result.error = "Qhull error " + std::to_string(exit_code) + ": " + text.substr(0, end);
  }
  std::free(buffer);
  return result;
}

}  // namespace poinsot::detail
