// Writing output files so that a crash or Ctrl-C never leaves a half-written one: write a
// temporary file beside the target, flush it to disk, then rename it over the target.
#pragma once

#include <string>

namespace ohprl {

/// Throws RuntimeError naming the path when any step fails.
void write_file_atomically(const std::string& path, const std::string& content);

/// Flushes a file another library wrote to disk; throws RuntimeError on failure.
void sync_file(const std::string& path);

/// Creates a directory and its parents; throws RuntimeError on failure.
void create_directories(const std::string& path);

}  // namespace ohprl
