// ohprl beta-field as one call: a checkpoint's preference gate beta(s) over gripper positions in
// the task's plane (the paper's Fig. 6), as a PNG heat map and optionally a CSV.
#pragma once

#include <string>
#include <vector>

#include "sessions/session.h"

namespace ohprl::sessions {

struct BetaFieldRequest {
  std::string checkpoint;
  std::string pipeline;  // empty: the run's pipeline.yaml
  std::vector<ConfigOverride> overrides;
  std::string png;
  std::string csv;      // empty: none
  int resolution = 60;  // cells across and up
};

/// Draws the field and reports its range on stdout; returns the exit code.
int beta_field(const BetaFieldRequest& request);

}  // namespace ohprl::sessions
