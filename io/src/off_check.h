#pragma once
/// \file off_check.h
/// The check of an OFF file before assimp reads it (io/src/mesh_load.cpp). assimp 5.2's OFF
/// importer trusts the file: a face line that does not start with a corner count made it
/// run past its face array (SIGSEGV, found by fuzz_mesh_assimp, issue 11), a line of 4096
/// bytes or more overflows its line buffer, and a header whose counts are wrong shifts every
/// later line silently. This check accepts only files that it reads line by line exactly as
/// assimp does, and names the line of the first problem.

#include <string>
#include <string_view>

namespace poinsot {

/// throws `Error` ("PATH: OFF line L: what is wrong") unless `text`, the whole of the OFF file
/// `path`, is: optional blank and `#` comment lines; a header `OFF`, `COFF`, `NOFF`,
/// `CNOFF`, `STOFF`... (`4OFF` and `nOFF` are refused); the vertex, face and edge counts (on
/// the header line or the next line that is not a comment), at least one vertex and one face;
/// exactly that many vertex lines, each starting with three decimal numbers; exactly that
/// many face lines, each `n i_1 ... i_n` with 1 <= n <= 9 (assimp 5.2 drops other faces) and
/// every index below the vertex count, then numbers (a colour) or a comment; after them
/// only blank or comment lines. No control character other than tab and the line ends, and
/// no line of 4096 bytes or more (assimp's line buffer). The declared counts are never
/// trusted: the lines are counted as they come.
void check_off_text(const std::string& path, std::string_view text);

}  // namespace poinsot
