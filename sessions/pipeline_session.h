// ohprl run and ohprl profile as one call each: run a pipeline for run.ticks ticks (or until
// run.episodes episodes have finished, or its systems stop it), and leave its resolved file,
// metrics, plots and profile in a directory; or print where the time went, per system.
#pragma once

#include <string>

#include "sessions/session.h"

namespace ohprl::sessions {

struct RunRequest {
  PipelineChoice pipeline;
  std::string out;         // empty: runs/<name>-<time>
  std::string json;        // also write the summary here
  std::string video;       // record entity 0 here (mp4)
  bool view = false;       // show entity 0 in a window (live_view.h)
  std::string screenshot;  // with view: a PNG of the window at the end
};

/// Runs, writes every output and reports on stdout; returns the exit code.
int run_pipeline(const RunRequest& request);

struct ProfileRequest {
  PipelineChoice pipeline;
  std::string out;    // also write profile.txt, profile.csv, pipeline.yaml here
  std::string trace;  // write a Chrome trace-event file here
};

/// Runs run.ticks ticks and prints the profile table; returns the exit code.
int profile_pipeline(const ProfileRequest& request);

}  // namespace ohprl::sessions
