#pragma once
/// \file atomic_file.h
/// Output files are written whole or not at all: the content goes to a hidden temporary file
/// beside the target, which is renamed over it only once complete. A target that exists and
/// is not a regular file (a directory, a FIFO, a device) is refused; a symbolic link is
/// written through (its target file is replaced, the link stays). While a temporary file
/// exists, SIGINT, SIGTERM and SIGHUP remove it before the process ends (and cut back a
/// standard output being streamed, `truncate_standard_output_on_signal`).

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

/// for a command that writes its result to standard output, a regular file, as it goes (and
/// cuts it back when the input turns out bad): from now on SIGINT, SIGTERM and SIGHUP cut
/// standard output back to `length` bytes before the process ends, so that a signal leaves
/// no half-finished result either; `keep_standard_output_on_signal` ends this.
void truncate_standard_output_on_signal(long long length);
/// ends `truncate_standard_output_on_signal`: the output written is complete.
void keep_standard_output_on_signal();

}  // namespace poinsot
