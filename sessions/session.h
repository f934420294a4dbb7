// What every command-started run shares: a pipeline as the command line names it (file, mode,
// overrides), the exit codes, and finding a system by its type (a mode's recorder, the replay
// buffers), so that no session depends on how a pipeline names its systems.
#pragma once

#include <string>
#include <vector>

#include "engine/pipeline/pipeline.h"

namespace ohprl::sessions {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;        // run-time failure
inline constexpr int kExitUsage = 2;          // bad flags or a bad pipeline file
inline constexpr int kExitInterrupted = 130;  // stopped by Ctrl-C or SIGTERM, outputs written

/// A pipeline file, one of its modes (or none) and the command line's overrides.
struct PipelineChoice {
  std::string file;
  std::string mode;
  std::vector<ConfigOverride> overrides;
};

/// Loads it with the builtin systems; `extra` apply after the choice's overrides.
[[nodiscard]] Pipeline load(const PipelineChoice& choice,
                            const std::vector<ConfigOverride>& extra = {});

/// An override setting `path` to the string `text` (quoted: a file name is never read as YAML).
[[nodiscard]] ConfigOverride set_string(const std::string& path, const std::string& text,
                                        const std::string& origin);

/// The names of the pipeline's systems of `type`, in schedule order.
[[nodiscard]] std::vector<std::string> systems_of_type(const Pipeline& pipeline,
                                                       const std::string& type);
/// The one system of `type`; a ConfigError naming the file and `why` it is needed otherwise.
[[nodiscard]] std::string the_system_of_type(const Pipeline& pipeline, const std::string& type,
                                             const std::string& why);

}  // namespace ohprl::sessions
