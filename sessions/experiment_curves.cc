#include "sessions/experiment_curves.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "engine/plot/line_plot.h"
#include "sessions/experiment_cell.h"
#include "sessions/experiment_results.h"
#include "sessions/figure_style.h"
#include "sessions/metrics_file.h"

namespace ohprl::sessions {
namespace {

constexpr std::size_t kWindow = 20;  // episodes in the rolling success rate, as a run's plots
constexpr double kEma = 0.1;         // per episode, as a run's intervention plot
constexpr int kPoints = 60;          // grid points along the steps

struct Episode {
  double end = 0, success = 0, share = 0, length = 0;
};

std::vector<Episode> read_episodes(const std::string& path) {
  std::vector<Episode> out;
  for (const MetricsRow& row : read_metrics_rows(path)) {
    Episode e;
    e.end = static_cast<double>(row.end_tick);
    e.success = static_cast<double>(row.success);
    e.length = static_cast<double>(row.length);
    e.share = e.length > 0 ? static_cast<double>(row.takeover_steps) / e.length : 0.0;
    out.push_back(e);
  }
  return out;
}

}  // namespace

SeedCurves seed_curves(const std::string& metrics_csv, const std::vector<double>& grid) {
  const std::vector<Episode> episodes = read_episodes(metrics_csv);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SeedCurves out;
  std::deque<double> window;
  double window_sum = 0, ema = 0, success = nan, intervention = nan, length = nan;
  std::size_t next = 0;
  for (const double step : grid) {
    for (; next < episodes.size() && episodes[next].end <= step; ++next) {
      const Episode& e = episodes[next];
      window.push_back(e.success);
      window_sum += e.success;
      if (window.size() > kWindow) {
        window_sum -= window.front();
        window.pop_front();
      }
      ema = next == 0 ? e.share : (1 - kEma) * ema + kEma * e.share;
      success = window_sum / static_cast<double>(window.size());
      intervention = ema;
      length = e.length;
    }
    out.success.push_back(success);
    out.intervention.push_back(intervention);
    out.length.push_back(length);
  }
  return out;
}

std::vector<std::string> write_curves(const Experiment& experiment, const std::string& out) {
  const ExperimentSpec& spec = experiment.spec;
  std::vector<double> grid;
  for (int i = 1; i <= kPoints; ++i) grid.push_back(static_cast<double>(spec.steps) * i / kPoints);
  std::vector<std::string> written;
  for (const std::string& task : spec.tasks) {
    std::vector<PlotSeries> success, intervention, length;
    std::vector<PlotBand> success_band, intervention_band, length_band;
    std::vector<int> arms_of_colour(kPlotColours, 0);  // a method's arms apart by their dash
    for (const ExperimentArm& arm : experiment.arms) {
      std::vector<SeedCurves> seeds;
      for (const ExperimentCell& cell : experiment.cells) {
        if (cell.task != task || cell.arm != arm.label) continue;
        if (cell_status(experiment, cell, out).state != CellState::done) continue;
        seeds.push_back(seed_curves(cell_directory(out, cell) + "/train/metrics.csv", grid));
      }
      if (seeds.empty()) continue;
      const std::string label = arm.label + " (" + std::to_string(seeds.size()) + ")";
      const int colour = method_colour(arm.method);
      const int dash = arms_of_colour[static_cast<std::size_t>(colour)]++ % 5;
      PlotSeries s{label, {}, {}, colour, dash}, v{label, {}, {}, colour, dash},
          l{label, {}, {}, colour, dash};
      PlotBand sb, vb, lb;
      for (std::size_t i = 0; i < grid.size(); ++i) {
        // mean and band over the seeds that have an episode by then
        const auto add = [&](PlotSeries& series, PlotBand& band,
                             std::vector<double> SeedCurves::*field) {
          std::vector<double> values;
          for (const SeedCurves& c : seeds) {
            if (std::isfinite((c.*field)[i])) values.push_back((c.*field)[i]);
          }
          if (values.empty()) return;
          const Interval b = bootstrap_mean(values);
          series.x.push_back(grid[i]);
          series.y.push_back(b.mean);
          band.low.push_back(b.low);
          band.high.push_back(b.high);
        };
        add(s, sb, &SeedCurves::success);
        add(v, vb, &SeedCurves::intervention);
        add(l, lb, &SeedCurves::length);
      }
      success.push_back(std::move(s));
      intervention.push_back(std::move(v));
      length.push_back(std::move(l));
      success_band.push_back(std::move(sb));
      intervention_band.push_back(std::move(vb));
      length_band.push_back(std::move(lb));
    }
    if (success.empty()) continue;
    const auto plot = [&](const std::string& file, const std::string& what,
                          const std::string& y_label, const std::vector<PlotSeries>& series,
                          const std::vector<PlotBand>& bands, bool unit) {
      PlotSpec p;
      p.title = task_title(task) + ": " + what +
                " (mean over the (n) training seeds, 95% bootstrap band)";
      p.width = 1000;
      p.height = 560;
      p.x_label = "training steps (environment steps)";
      p.y_label = y_label;
      if (unit) {
        p.y_min = 0.0;
        p.y_max = 1.0;
      }
      const std::string path = out + "/curves_" + task + "_" + file + ".png";
      write_line_plot(path, p, series, bands);
      written.push_back(path);
    };
    // the paper's Figs. 3-5: its metrics' names, with what each measures here
    plot("success", "Success Rate", "success rate (share of the last 20 training episodes)",
         success, success_band, true);
    plot("intervention", "Intervention Rate",
         "intervention rate (share of an episode's steps taken over, EMA 0.1)", intervention,
         intervention_band, true);
    plot("length", "Episode Length", "episode length (control steps)", length, length_band, false);
  }
  return written;
}

}  // namespace ohprl::sessions
