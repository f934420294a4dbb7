// ohprl train as one call: demonstrations for D_p (the pipeline's `demonstrate` mode, recorded
// by the task's expert), then training (engine/run/training_run.h, sync or async), a checkpoint
// every run.checkpoint_every steps, at the end and on Ctrl-C or SIGTERM (run_checkpoints.h: the
// last two kept), metrics.csv appended as episodes end, and the run's outputs: metrics, plots,
// learner.csv, profiles. `resume` continues a run directory from its newest checkpoint, even
// after a SIGKILL, with metrics.csv cut back to that checkpoint's episodes.
#pragma once

#include <cstdint>
#include <string>

#include "sessions/session.h"

namespace ohprl::sessions {

struct TrainRequest {
  PipelineChoice pipeline;  // the training pipeline (unused with `resume`, but its overrides)
  std::string out;          // the run directory; empty: runs/<name>-<time>
  std::string resume;       // a run directory to continue, or empty
  std::int64_t demonstrations = 20;  // successful expert episodes recorded into D_p
  bool view = false;                 // show entity 0 in a window while training (live_view.h)
  std::string screenshot;            // with view: a PNG of the window at the end
};

/// Trains, writes every output and reports on stdout; returns the exit code.
int train(const TrainRequest& request);

}  // namespace ohprl::sessions
