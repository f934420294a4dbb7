// Runs that record data for later: demonstrations for D_p (a pipeline's `demonstrate` mode) and
// labelled reward features for a reward classifier (its `label` or `label_by_operator` mode).
// Each mode declares its recorder system; these sessions find it by type, point it at a file and
// run until it has what it was asked for (RunControl), Ctrl-C included.
#pragma once

#include <cstdint>
#include <string>

#include "sessions/session.h"

namespace ohprl::sessions {

struct DemonstrationRequest {
  PipelineChoice pipeline;        // its mode: "demonstrate" unless set
  std::string path;               // the demonstration file
  std::int64_t episodes = 20;     // successful episodes wanted
  std::int64_t max_attempts = 0;  // episodes before giving up; 0: five times `episodes`
};

struct DemonstrationResult {
  std::int64_t kept = 0, dropped = 0;
  std::size_t transitions = 0;
  bool complete = false;     // `episodes` were kept
  bool interrupted = false;  // Ctrl-C or SIGTERM
};

/// Records and writes the file; the result says how it went.
DemonstrationResult record_demonstrations(const DemonstrationRequest& request);

/// ohprl demos: record_demonstrations, reported on stdout; returns the exit code.
int demonstrate(const DemonstrationRequest& request);

struct LabelRequest {
  PipelineChoice pipeline;         // its mode: "label", or "label_by_operator" for operator labels
  std::string path;                // the label file
  std::string label = "detector";  // or "operator": a spacemouse_operator's success key
  std::int64_t episodes = 100;
};

/// ohprl record-rewards: records the labels, writes the file, reports; returns the exit code.
int record_labels(const LabelRequest& request);

}  // namespace ohprl::sessions
