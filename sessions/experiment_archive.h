// `ohprl experiment archive DIR DEST`: what a matrix's results need, without its checkpoints and
// buffers, so finished cells can be kept (in a repository, across machines) and a later run
// continues the matrix. Per done cell: train/summary.json, metrics.csv, learner.csv and
// pipeline.yaml, eval/summary.json and pipeline.yaml, and an `archived` marker; beside them the
// resolved experiment.yaml and whatever `collect` wrote. An archived cell counts as done (its
// steps from train/summary.json) for `run`, `status` and `collect`; one shorter than a later
// experiment's steps has no checkpoint to extend and trains again from the start.
#pragma once

#include <string>

#include "sessions/experiment.h"

namespace ohprl::sessions {

/// The marker file in an archived cell's directory.
inline constexpr const char* kArchivedMarker = "archived";

/// Copies the done cells of the experiment in `out` to `dest` (merging with what is there: a
/// cell already in `dest` is replaced); returns how many cells it copied.
int archive_experiment(const std::string& out, const std::string& dest);

}  // namespace ohprl::sessions
