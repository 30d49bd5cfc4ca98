#pragma once
/// \file atomic_file.h
/// Output files are written whole or not at all: the content goes to a hidden temporary file
/// beside the target, which is renamed over it only once complete. A target that exists and
/// is not a regular file (a directory, a FIFO, a device) is refused; a symbolic link is
/// written through (its target file is replaced, the link stays). While a temporary file
/// exists, SIGINT, SIGTERM and SIGHUP remove it before the process ends.

#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace poinsot {

/// throws `Error` naming the path when it cannot be an output file: empty, an existing
/// non-regular file (through symbolic links), or in a directory that does not exist or is not
/// writable. Commands call it before computing, so that nothing is printed for a run whose
/// picture cannot be written.
void check_output_path(const std::string& path);

/// writes `content` to `path` atomically; throws `Error` naming the path when the file cannot
/// be written (the target is then left as it was).
void write_file_atomically(const std::string& path, std::string_view content);

/// writes several files all or none: every temporary file is written first, and only when all
/// succeeded are they renamed over their targets. Throws `Error` naming the first path that
/// failed (every target then left as it was).
void write_files_atomically(std::span<const std::pair<std::string, std::string>> files);

}  // namespace poinsot
