// ohprl eval as one call: a training checkpoint's policy in its pipeline's `evaluate` mode (the
// policy's mean action, nobody taking over, nothing learned), over N episodes: the success rate
// and the mean execution time, the paper's Table I numbers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sessions/session.h"

namespace ohprl::sessions {

/// A checkpoint and the pipeline it was trained with, loaded in the pipeline's evaluate mode.
struct Evaluation {
  std::string checkpoint;
  std::string run_directory;  // where the checkpoint lies
  std::string file;           // the pipeline file loaded
  Pipeline pipeline;
};

/// `checkpoint` is a checkpoint file or a training run's directory (its checkpoint.safetensors).
/// `pipeline_file` empty: the run's own pipeline.yaml beside the checkpoint. UsageError when the
/// checkpoint is not there.
[[nodiscard]] Evaluation load_evaluation(const std::string& checkpoint,
                                         const std::string& pipeline_file,
                                         const std::vector<ConfigOverride>& overrides);

struct EvalRequest {
  std::string checkpoint;
  std::string pipeline;  // empty: the run's pipeline.yaml
  std::vector<ConfigOverride> overrides;
  std::int64_t episodes = 50;
  std::optional<std::uint64_t> seed;  // the evaluation's seed; default the run's
  std::string out;                    // empty: <run>/eval-<time>
  std::string json;                   // also write the summary here
  std::string video;                  // record entity 0 here (mp4)
  bool view = false;                  // show entity 0 in a window (live_view.h)
  bool sample = false;                // act as in training (a sample), not by the mean action
  std::string screenshot;             // with view: a PNG of the window at the end
};

/// Evaluates, writes the outputs and reports on stdout; returns the exit code.
int evaluate(const EvalRequest& request);

}  // namespace ohprl::sessions
