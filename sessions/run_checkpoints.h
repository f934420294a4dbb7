// A training run's checkpoints in its directory: checkpoint.safetensors, the newest, and
// checkpoint.previous.safetensors, the one before. A new one is written whole beside them
// (checkpoint.next.safetensors, itself written atomically: temporary file, fsync, rename) and
// rotated in by two renames, each flushed with its directory, so that a crash, a kill or a full
// disk at any moment leaves at least one whole checkpoint, and resuming finishes a rotation a
// crash cut short.
#pragma once

#include <string>

#include "engine/core/world.h"

namespace ohprl::sessions {

[[nodiscard]] std::string checkpoint_path(const std::string& directory);
[[nodiscard]] std::string previous_checkpoint_path(const std::string& directory);

/// Writes the world's checkpoint and rotates it in. A failure (a full disk) throws RuntimeError
/// naming the file and leaves the checkpoints that were there as they were.
void save_run_checkpoint(const std::string& directory, const World& world);

/// Whether the directory holds a checkpoint to resume from (any of the three files).
[[nodiscard]] bool has_run_checkpoint(const std::string& directory);

/// Finishes an interrupted rotation, then loads the newest checkpoint that loads; one that does
/// not (a damaged file) is reported on stderr and the previous one tried. Returns the path
/// loaded; throws the newest one's error when none loads.
std::string load_run_checkpoint(const std::string& directory, World& world);

}  // namespace ohprl::sessions
