#pragma once
/// \file mesh_text_check.h
/// The checks of text mesh files (OFF, ASCII PLY) before assimp reads them
/// (io/src/mesh_load.cpp). assimp 5.2's text importers trust the file: an OFF face line that
/// does not start with a corner count made its OFF importer run past its face array (SIGSEGV,
/// found by fuzz_mesh_assimp, issue 11), an OFF line of 4096 bytes or more overflows its line
/// buffer, and counts that lie shift every later line silently. These checks accept only
/// files that they read line by line as assimp does, and name the line of the first problem.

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

/// throws `Error` ("PATH: PLY line L: what is wrong") unless the body of `text`, the whole
/// of the PLY file `path`, holds what its header declares, when the header says `format
/// ascii` (other files are left alone): for each element in order, exactly its count of
/// lines, each with one decimal number per scalar property and, per list property, a count
/// then that many numbers, nothing more; then no line with words. assimp 5.2 reads a line
/// per element and takes whatever it finds there: a list count of 255 on a line of three
/// values, or a word where a number belongs, gave a mesh silently unlike the file's. The
/// header's lines are checked before (mesh_load.cpp).
void check_ply_ascii_body(const std::string& path, std::string_view text);

/// throws `Error` ("PATH: Collada line L: what is wrong") unless every index list of the
/// Collada file `path` (whole `text`) — the text of each `<p>`, `<h>`, `<v>` and `<vcount>`
/// element, or of a CDATA section opening it — holds only integers: digits, signs and
/// whitespace. assimp 5.2 reads a `<p>` list with `strtol10` until the text ends, and a
/// character that is neither a digit, a sign nor a space stops it without moving on: it then
/// appends zeros for ever (found by fuzz_mesh_assimp, issue 11: `<p>0 2 1 y 1 3</p>` took all
/// the memory). A list written with XML character references (`&#32;`) is refused too.
void check_collada_index_lists(const std::string& path, std::string_view text);

}  // namespace poinsot
