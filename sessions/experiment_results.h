// What `ohprl experiment collect DIR` makes of the cells there: results.csv (one row per cell:
// task, method, variant, seed, steps, evaluation success, mean execution time, the operator's share
// of the steps per third of training, training wall time) and table.md (per task x method: the mean
// success over seeds with a 95% bootstrap interval over seeds and a 95% Wilson interval over the
// pooled evaluation episodes, the mean execution time, the paper's figure beside). Cells not done
// are listed as missing, never guessed.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sessions/experiment.h"

namespace ohprl::sessions {

struct CellResult {
  std::string task, method, variant, operator_profile;
  std::string arm;  // the cell's arm label (its row in the tables)
  std::int64_t seed = 0, steps = 0;
  std::int64_t episodes = 0, successes = 0;  // evaluation
  std::optional<double> mean_time_s;         // of the successful evaluation episodes
  double operator_share[3] = {0, 0, 0};      // takeover steps / steps, per third of training
  double wall_s = 0;                         // training
};

/// The done cells' results, in the experiment's cell order.
[[nodiscard]] std::vector<CellResult> collect_results(const Experiment& experiment,
                                                      const std::string& out);

/// The mean of `values` with a 95% percentile-bootstrap interval (10000 resamples, seeded:
/// the same numbers give the same interval).
struct Interval {
  double mean = 0, low = 0, high = 0;
};
[[nodiscard]] Interval bootstrap_mean(const std::vector<double>& values);
/// The 95% Wilson score interval of k successes in n trials.
[[nodiscard]] std::pair<double, double> wilson_interval(std::int64_t k, std::int64_t n);

/// The paper's success rate (%) and mean execution time (s) for a task and method (Tables I
/// and II; variant empty or "trajectory"), or a method under the variant "safe_region" (Table
/// III's "+ SR" rows), when it reports one.
struct PaperFigure {
  double success = 0;
  std::optional<double> time_s;
};
[[nodiscard]] std::optional<PaperFigure> paper_figure(const std::string& task,
                                                      const std::string& method,
                                                      const std::string& variant = "");

/// Writes results.csv and table.md into `out` and returns table.md's text.
std::string write_results(const Experiment& experiment, const std::string& out);

}  // namespace ohprl::sessions
