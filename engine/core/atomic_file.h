// Writing output files so that a crash or Ctrl-C never leaves a half-written one: write a
// temporary file beside the target, flush it to disk, rename it over the target, then flush the
// directory so that the rename itself survives a power cut.
#pragma once

#include <string>

namespace ohprl {

/// Throws RuntimeError naming the path when any step fails.
void write_file_atomically(const std::string& path, const std::string& content);

/// Flushes a file another library wrote to disk; throws RuntimeError on failure.
void sync_file(const std::string& path);

/// Flushes the directory holding `path` (its entries: renames, new files) to disk.
void sync_parent_directory(const std::string& path);

/// rename(2), then the directory flushed; throws RuntimeError naming both paths on failure.
void rename_durably(const std::string& from, const std::string& to);

/// Creates a directory and its parents; throws RuntimeError on failure.
void create_directories(const std::string& path);

}  // namespace ohprl
