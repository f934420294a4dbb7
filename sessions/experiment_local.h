// The local backend of `ohprl experiment run`: every cell that is not done runs as its own
// process (`ohprl experiment cell`, each in its own process group, its output in
// <cell>/cell.log, its exit code in <cell>/cell.exit), `jobs` at a time with cores / jobs
// workers each. A progress line covers the whole matrix; a failed cell is reported with its
// log and the others go on; Ctrl-C or SIGTERM stops launching, passes SIGTERM to the running
// cells (each writes its checkpoint) and waits for them, so that running again resumes.
#pragma once

#include <string>

#include "sessions/experiment.h"

namespace ohprl::sessions {

struct LocalRunRequest {
  std::string experiment_file;  // the resolved file the cells load (<out>/experiment.yaml)
  std::string out;
  int jobs = 1;
  int cores = 0;       // 0: the machine's
  std::string binary;  // the ohprl executable the cells run; empty: this one
};

/// Runs the experiment's unfinished cells; returns 0 when every cell is done, 1 when one
/// failed, 130 when stopped.
int run_local(const Experiment& experiment, const LocalRunRequest& request);

}  // namespace ohprl::sessions
