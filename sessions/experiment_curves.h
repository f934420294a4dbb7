// The training curves of an experiment, as the paper's Figs. 3-5: per task, against training
// steps, the rolling success rate (last 20 episodes), the operator's intervention rate (EMA over
// episodes of each episode's takeover share) and the episode length; one colour per method, its
// mean over seeds as a line and a 95% bootstrap band over seeds. Drawn from each done cell's
// train/metrics.csv into <out>/curves_<task>.png.
#pragma once

#include <string>
#include <vector>

#include "sessions/experiment.h"

namespace ohprl::sessions {

/// One seed's curves sampled at `grid` (training steps): the value of each series at the last
/// episode that ended at or before the step (NaN before the first one).
struct SeedCurves {
  std::vector<double> success, intervention, length;
};
[[nodiscard]] SeedCurves seed_curves(const std::string& metrics_csv,
                                     const std::vector<double>& grid);

/// Writes curves_<task>.png for every task with done cells; returns the files written.
std::vector<std::string> write_curves(const Experiment& experiment, const std::string& out);

}  // namespace ohprl::sessions
