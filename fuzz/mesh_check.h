#pragma once
/// \file mesh_check.h
/// What the mesh fuzz targets ask of `load_mesh`: it throws `poinsot::Error`, or gives a mesh
/// whose triangles index its vertices, with one file face per triangle, finite coordinates and
/// a finite origin and positive `r_max` (anything else aborts the run). The exact
/// self-intersection test runs on small meshes only, as the commands do on big ones.

#include "fuzz_file.h"

#include <poinsot/geometry/error.h>
#include <poinsot/io/mesh_io.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace poinsot::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "load_mesh accepted a mesh with %s\n", what);
  std::abort();
}

inline void check_mesh(const std::string& path) {
  Mesh_load_options options;
  options.self_intersection_limit = 2000;
  Loaded_mesh loaded;
  try {
    loaded = load_mesh(path, options);
  } catch (const Error&) {
    return;
  }
  const Triangle_mesh& mesh = loaded.mesh;
  if (mesh.triangles.empty()) fail("no triangle");
  if (loaded.source_triangle.size() != mesh.triangles.size()) fail("a file face count unlike its triangle count");
  for (const Mesh_triangle& triangle : mesh.triangles)
    for (std::uint32_t index : triangle)
      if (index >= mesh.vertices.size()) fail("a vertex index out of range");
  for (const Vector3& vertex : mesh.vertices)
    if (!vertex.allFinite()) fail("a non-finite vertex");
  if (!loaded.origin.allFinite()) fail("a non-finite origin");
  if (!(std::isfinite(loaded.r_max) && loaded.r_max > 0.0)) fail("r_max not finite and positive");
  if (!std::isfinite(loaded.volume)) fail("a non-finite volume");
}

}  // namespace poinsot::fuzz
