#pragma once
/// \file hand_json.h
/// Reading robot hands from `poinsot-hand/1` JSON files (SPEC 8; the format proposed in
/// `../shared/reference/hands-research.md` section 5.1, documented field by field in the
/// README section "Hand files"), and the built-in hands (`data/hands/*.json`, embedded into
/// the library at build time so that they work from any directory).
///
/// A file states its units (`"units": {"length": "mm"|"cm"|"m", "angle": "deg"|"rad"}`);
/// the loaded `Hand` is in millimetres and radians. Joints are given either as DH parameters
/// (`T = Rz(theta) Tz(d) Tx(a) Rx(alpha)`, GraspIt's convention, so GraspIt XML maps 1:1) or
/// as a URDF origin plus axis; DOFs drive joints with `q = ratio * dof`, the geometric value
/// being `q + offset` (GraspIt `joint.cpp`). Any unknown field, wrong type, missing required
/// field, non-finite number, unknown unit, name that refers to nothing, or cycle of chains is
/// rejected with one line `FILE: field.path: problem` ("barrett.json: chains[0].joints[1].dof:
/// no DOF called 'f4' (the DOFs are spread, f1, f2, f3)"); the hand is then checked by
/// geometry's `validate_hand`, whose message is prefixed with the file name.

#include <poinsot/geometry/hand.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace poinsot {

/// parses the hand description `json`. `source_name` names the input in error messages (a
/// file name); mesh shapes' `file` paths are relative to `base_dir` (the hand file's
/// directory; an empty path means the working directory). Throws `Error` on bad input (see
/// the file comment), including a mesh that cannot be loaded or is not closed.
[[nodiscard]] Hand parse_hand(std::string_view json, const std::string& source_name,
                              const std::filesystem::path& base_dir);

/// reads and parses the hand file at `path` (meshes relative to its directory). Throws `Error`
/// when the file is missing or unreadable, and as `parse_hand`.
[[nodiscard]] Hand load_hand(const std::filesystem::path& path);

/// returns the names of the built-in hands, sorted: "barrett", "four-finger", "parallel-jaw".
[[nodiscard]] std::vector<std::string> builtin_hand_names();

/// returns the built-in hand called `name` (the file stem of `data/hands/NAME.json`). Throws
/// `Error` listing the valid names for any other name.
[[nodiscard]] Hand builtin_hand(std::string_view name);

/// returns the text of the built-in hand file called `name`, as embedded at build time.
/// Throws `Error` listing the valid names for any other name.
[[nodiscard]] std::string_view builtin_hand_text(std::string_view name);

/// returns the built-in hand called `name_or_path` if there is one, else the hand file at
/// that path. Throws `Error` when it is neither (the message lists the built-in names), and as
/// `load_hand`.
[[nodiscard]] Hand hand_by_name_or_file(std::string_view name_or_path);

}  // namespace poinsot
