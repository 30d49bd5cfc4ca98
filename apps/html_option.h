#pragma once
/// \file html_option.h
/// The `--html OUT.html` option every 3D command shares (issue 15; io/html_viewer.h): the
/// option itself and the small conversions the commands use to fill a `Viewer_page`.

#include "options.h"

#include <poinsot/closure/verdict.h>
#include <poinsot/io/html_viewer.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>
#include <string>

namespace poinsot::apps {

/// adds `--html OUT.html` (an empty path refused; the command calls `check_html_path` before
/// any work).
inline CLI::Option* add_html_option(CLI::App& command, std::string& path, const std::string& what) {
  return command
      .add_option("--html", path,
                  "write an interactive page to OUT.html (" + what +
                      "; one self-contained file: 3D view with orbit/zoom/pan, sortable results, no network)")
      ->check(non_empty_path());
}

/// returns the verdict words of a closure ("force closure", "marginal", "not in equilibrium").
inline std::string verdict_text(Closure closure) {
  std::string text(closure_name(closure));
  for (char& c : text)
    if (c == '_') c = ' ';
  return text;
}

/// returns `value` with 6 significant digits ("0.5", "1.25e-07").
inline std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

/// returns the page part of a scene part (opaque).
inline Viewer_part viewer_part(const Scene_part& part) { return {part.name, part.colour, part.mesh, 1.0}; }

/// appends `more` to `parts`.
inline void append_parts(std::vector<Viewer_part>& parts, std::vector<Viewer_part> more) {
  for (Viewer_part& part : more) parts.push_back(std::move(part));
}

}  // namespace poinsot::apps
