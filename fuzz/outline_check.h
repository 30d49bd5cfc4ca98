#pragma once
/// \file outline_check.h
/// What the outline fuzz targets ask of an outline a reader accepted: `make_boundary` either
/// throws `poinsot::Error` or gives a boundary whose perimeter, centroid, points and unit
/// inward normals are finite (anything else aborts the run).

#include <poinsot/geometry/error.h>
#include <poinsot/io/outline.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace poinsot::fuzz {

inline void check_outline(const Outline& outline) {
  std::unique_ptr<Planar_boundary> boundary;
  try {
    boundary = make_boundary(outline);
  } catch (const Error&) {
    return;
  }
  if (!std::isfinite(boundary->perimeter()) || !(boundary->perimeter() > 0.0) || !boundary->centroid().allFinite() ||
      !std::isfinite(boundary->r_max())) {
    std::fprintf(stderr, "accepted boundary with a non-finite or zero perimeter, centroid or r_max\n");
    std::abort();
  }
  for (int k = 0; k < 16; ++k) {
    const Boundary_point point = boundary->at(k / 16.0);
    if (!point.point.allFinite() || !point.normal.allFinite() || std::abs(point.normal.norm() - 1.0) > 1e-6) {
      std::fprintf(stderr, "boundary point %d/16: non-finite point or non-unit normal\n", k);
      std::abort();
    }
  }
  (void)boundary->outline();
  (void)boundary->description();
}

}  // namespace poinsot::fuzz
