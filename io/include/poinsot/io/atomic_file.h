#pragma once
/// \file atomic_file.h
/// Output files are written whole or not at all: the content goes to a temporary file beside
/// the target, which is renamed over it only once complete.

#include <string>
#include <string_view>

namespace poinsot {

/// writes `content` to `path` atomically; throws `Error` naming the path when the file cannot
/// be written (the target is then left as it was).
void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace poinsot
