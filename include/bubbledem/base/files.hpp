#pragma once
#include <string>

namespace bubbledem::io {

// Writes `content` to `path` through a temporary file in the same directory and a rename,
// so a reader never sees a half-written file and a crash leaves the old file (or none).
void write_file_atomic(const std::string& path, const std::string& content);

// Creates the output directory (and parents). Throws InputError if it cannot.
void ensure_directory(const std::string& dir);

}  // namespace bubbledem::io
