// What a run leaves in its directory besides the resolved pipeline: episode metrics as CSV,
// a JSON summary, PNG plots, and the per-system profile.
#pragma once

#include <cstdint>
#include <string>

#include "engine/core/world.h"
#include "engine/pipeline/pipeline.h"
#include "engine/schedule/profiler.h"

namespace ohprl::cli {

struct RunInfo {
  std::string pipeline;
  std::uint64_t ticks = 0;
  bool interrupted = false;
  std::string failure;  // what stopped the run, when a system failed
  double wall_seconds = 0.0;
};

/// `runs/<pipeline stem>-<yyyymmdd-hhmmss>`, made unique with a suffix.
[[nodiscard]] std::string default_run_directory(const std::string& pipeline_path);
/// Creates the directory; refuses one that already holds files (a previous run's outputs).
void prepare_run_directory(const std::string& directory);

/// metrics.csv, summary.json and plots/*.png from the world's EpisodeLog (summary only when the
/// pipeline logs no episodes). Returns the summary as printed to the terminal.
std::string write_episode_outputs(const std::string& directory, const World& world,
                                  const RunInfo& info);
/// profile.txt (the table) and profile.csv.
void write_profile_outputs(const std::string& directory, const Schedule& schedule,
                           const Profiler& profiler);

}  // namespace ohprl::cli
