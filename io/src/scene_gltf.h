#pragma once
/// \file scene_gltf.h
/// Private to io: the pieces of the scene writer (mesh_write.cpp) that the HTML viewer
/// (html_viewer.cpp) reuses, so that the page embeds exactly the GLB that `--out x.glb` writes.

#include <poinsot/io/mesh_io.h>

#include <span>
#include <string>

namespace poinsot {

/// returns a closed cone with apex `apex`, unit axis `axis`, `height` and base `radius`.
Triangle_mesh friction_cone_mesh(const Vector3& apex, const Vector3& axis, double height, double radius, int segments);

/// returns the binary glTF 2.0 (GLB) of the parts: one node, mesh and material per part,
/// named by the part's name.
std::string scene_glb_bytes(std::span<const Scene_part> parts);

/// returns `data` in base64 (RFC 4648, padded), as the .gltf writer embeds its buffer.
std::string scene_base64(const std::string& data);

}  // namespace poinsot
