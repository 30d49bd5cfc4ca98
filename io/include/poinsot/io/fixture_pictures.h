#pragma once
/// \file fixture_pictures.h
/// Pictures of a fixture layout and its report (SPEC 11; `poinsot fixture analyse`).
///
/// 2D (SVG, world coordinates, y up): the part outline (if the layout gives one); each
/// locator as a blue arrow pushing into the part at its contact, labelled `L<i>` (its index
/// in the file's contacts), each clamp as an orange arrow `C<i>`; the clamp plan's locator
/// reactions and clamp forces under the first load as red arrows (length proportional to the
/// force, the largest drawn at a fixed length); the origin `o`; the free motions (a rotation's
/// centre, a translation's direction) when the layout is not deterministic; at each datum
/// point the error ellipse `{M dd : |dd| <= eps}` of the locator errors taken as independent
/// with standard deviation `eps` (covariance `eps^2 M M^T`), magnified by the factor the
/// caption states; and a caption (rank, verdict, clamp forces).
/// 3D (glTF or PLY, io/mesh_io.h `write_scene`): the same arrows as solids, one part per role
/// and one for the reactions.

#include <poinsot/io/fixture_json.h>
#include <poinsot/io/mesh_io.h>

#include <string>
#include <vector>

namespace poinsot {

/// returns the SVG document of a 2D layout's report. Throws `Error` for a 3D layout.
std::string fixture_svg(const Fixture_problem& problem, const Fixture_report& report);

/// returns the 3D layout's picture as parts "locators", "clamps" and "reactions" (each only
/// when not empty). Throws `Error` for a 2D layout.
std::vector<Scene_part> fixture_scene_parts(const Fixture_problem& problem, const Fixture_report& report);

/// writes the 3D layout's picture to `path` (.glb, .gltf or .ply). Throws `Error` for a 2D
/// layout or a bad path.
void write_fixture_scene(const std::string& path, const Fixture_problem& problem, const Fixture_report& report);

}  // namespace poinsot
