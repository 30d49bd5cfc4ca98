#pragma once
/// \file viewer_files.h
/// Private to io: the files the HTML viewer (html_viewer.cpp) embeds in every page, embedded
/// into io at build time by `cmake/EmbedTextFiles.cmake` (io/CMakeLists.txt): the viewer's own
/// `viewer_script` and `viewer_style` (io/src/viewer/), and, when Debian's libjs-three was
/// found at configure time, three.js r111's `three` (three.min.js), `GLTFLoader` and
/// `OrbitControls` (examples/js, the non-module builds) and `copyright` (its licence notice).
/// The third-party files are read from the Debian install, never copied into the repository.

#include "builtin_hand_files.h"  // Embedded_file

#include <span>

namespace poinsot {

/// returns the embedded viewer files, sorted by path.
std::span<const Embedded_file> viewer_files();

}  // namespace poinsot
