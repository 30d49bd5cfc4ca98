#pragma once
/// \file verdict_json.h
/// One line of JSON per verdict: what `poinsot check2d` and `poinsot check3d` print.
///
/// The API is text in, text out (no JSON library in public headers). The line is
///
///   {"name": ... (if given), "line": N, "force_closure": bool, "marginal": bool,
///    "closure": "force_closure" | "marginal" | "not_in_equilibrium", "method": "geometric",
///    "exact": bool, "tolerance": x (only when not exact),
///    "quality": {only the measured, finite fields: "q_g", "lp_mean", "q1", "q2", "m_ball",
///                "r_ball_l1", "r_ball_linf", "volume"},
///    "certificate": {...}, "note": "..." (only when not empty)}
///
/// Certificates (grasp units; torques about `o`, not scaled by r_max):
/// * planar FC: {"kind": "forces_through_origin", "origin": [x, y], "forces": [[fx, fy], ...],
///   "sources": [{"edges": [j, k], "configuration": "b"}, ...] (geometric test only: the cone
///   edges, numbered in contact order, +alpha then -alpha, one edge per frictionless contact),
///   "text": "..."}: at most four forces through o (thesis magnitudes) that positively span the
///   plane, chosen exactly among all of them (`Geometric_result::forces`); the others, one per
///   pair of cone edges, are not listed, so the line stays short for any number of contacts.
///   Other methods' FC certificates: {"kind": "spanning_wrenches", "wrenches": [[fx, fy, tz], ...]};
/// * planar not FC or marginal: {"kind": "unresisted_push", "wrench": [fx, fy, tz],
///   "direction": [ux, uy], "point": [px, py], "text": "a push along (ux, uy) at (px, py) is not
///   resisted"} with `point = o + f x t / |f|^2` on the line of action, or {"kind":
///   "unresisted_torque", "wrench": [0, 0, tz], "torque": tz, "text": ...} when `f = 0`;
/// * spatial: {"kind": "spanning_wrenches", "wrenches": [[6 numbers], ...]} or {"kind":
///   "unresisted_wrench", "wrench": [6 numbers], "direction": [3], "point": [3], "pitch": p,
///   "text": ...} (or "unresisted_torque");
/// * {"kind": "none", "text": ...} when the method gave no certificate.
///
/// Several methods on one problem (`--method all`): the first verdict's fields at the top
/// level, plus {"methods": {"geometric": {...}, "lp": {...}, ...}, "agree": bool}, where each
/// entry has the per-verdict fields above (without name/line) and `agree` says whether every
/// method gave the same `force_closure` answer.
///
/// The brief line (`--brief`, for labelling many grasps) is {"line": N, "closure": ...,
/// "quality": {...}} with the same closure and quality as the full line, plus "agree" for
/// several methods; no name, no certificate.
///
/// Numbers are the shortest text that reads back as the same double (io/json_text.h); the
/// `append_` forms write into a caller's buffer, so that a file of many problems is written
/// without an allocation per line.

#include <poinsot/closure/planar_geometric.h>
#include <poinsot/closure/verdict.h>
#include <poinsot/geometry/grasp.h>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace poinsot {

/// What a JSON line says about the problem besides the verdict.
struct Verdict_json_context {
  std::size_t line = 0;  ///< input line number (1-based); 0 leaves "line" out
  std::string name;      ///< the problem's name; empty leaves "name" out
  /// the geometric test's deciding forces through `o` (`Geometric_result::forces`), when
  /// available: adds "sources" to a planar FC certificate. Not owned; may be null.
  const std::vector<Force_through_origin>* forces = nullptr;
};

/// A verdict with the key it is listed under in "methods" (e.g. "lp", "lp_3_3").
struct Named_verdict {
  std::string key;
  Verdict verdict;
};

/// appends the JSON line (no trailing newline) of a planar verdict for `grasp` to `out`.
void append_verdict_json(std::string& out, const Verdict& verdict, const Grasp_2& grasp,
                         const Verdict_json_context& context = {});

/// appends the JSON line (no trailing newline) of a spatial verdict for `grasp` to `out`.
void append_verdict_json(std::string& out, const Verdict& verdict, const Grasp_3& grasp,
                         const Verdict_json_context& context = {});

/// appends the line of several methods' verdicts on one planar problem (as `verdicts_json`).
void append_verdicts_json(std::string& out, std::span<const Named_verdict> verdicts, const Grasp_2& grasp,
                          const Verdict_json_context& context = {});

/// appends the line of several methods' verdicts on one spatial problem.
void append_verdicts_json(std::string& out, std::span<const Named_verdict> verdicts, const Grasp_3& grasp,
                          const Verdict_json_context& context = {});

/// appends the brief line of a verdict: {"line": N, "closure": ..., "quality": {...}}
/// (`line` 0 leaves "line" out). Planar and spatial alike.
void append_brief_json(std::string& out, const Verdict& verdict, std::size_t line);

/// appends the brief line of several methods' verdicts: the first verdict's closure and
/// quality, and "agree". \pre `verdicts` is not empty (throws `Error` otherwise).
void append_brief_json(std::string& out, std::span<const Named_verdict> verdicts, std::size_t line);

/// returns the JSON line (no trailing newline) of a planar verdict for `grasp`.
std::string verdict_json(const Verdict& verdict, const Grasp_2& grasp, const Verdict_json_context& context = {});

/// returns the JSON line (no trailing newline) of a spatial verdict for `grasp`.
std::string verdict_json(const Verdict& verdict, const Grasp_3& grasp, const Verdict_json_context& context = {});

/// returns the JSON line of several methods' verdicts on one planar problem; the first entry
/// provides the top-level fields. \pre `verdicts` is not empty (throws `Error` otherwise).
std::string verdicts_json(std::span<const Named_verdict> verdicts, const Grasp_2& grasp,
                          const Verdict_json_context& context = {});

/// returns the JSON line of several methods' verdicts on one spatial problem.
std::string verdicts_json(std::span<const Named_verdict> verdicts, const Grasp_3& grasp,
                          const Verdict_json_context& context = {});

}  // namespace poinsot
