#pragma once
// Nothing is half-written: results and checkpoints go to "<path>.tmp.<pid>" and are renamed.
#include <string>

namespace usc {

// Writes `content` to `path` atomically (write temp, fsync, rename). Throws UscError on failure.
void write_file_atomic(const std::string& path, const std::string& content);
// Reads a whole file. Throws UscError naming the path when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace usc
