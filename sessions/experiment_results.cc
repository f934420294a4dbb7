#include "sessions/experiment_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>

#include "engine/core/atomic_file.h"
#include "engine/pipeline/scalar_format.h"
#include "sessions/experiment_cell.h"
#include "sessions/metrics_file.h"

namespace ohprl::sessions {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// the number after the first `"key": ` in a summary.json ohprl wrote, from `from` on
std::optional<double> json_number(const std::string& text, const std::string& key,
                                  std::size_t from = 0) {
  const std::string pattern = "\"" + key + "\": ";
  const std::size_t at = text.find(pattern, from);
  if (at == std::string::npos) return std::nullopt;
  const std::string rest = text.substr(at + pattern.size(), 32);
  if (rest.rfind("null", 0) == 0) return std::nullopt;
  try {
    return std::stod(rest);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// takeover steps over steps per third of training, from metrics.csv
void operator_shares(const std::string& metrics, std::int64_t steps, double out[3]) {
  double taken[3] = {0, 0, 0}, all[3] = {0, 0, 0};
  for (const MetricsRow& row : read_metrics_rows(metrics)) {
    const auto third =
        std::min<std::int64_t>(2, row.end_tick * 3 / std::max<std::int64_t>(steps, 1));
    taken[third] += static_cast<double>(row.takeover_steps);
    all[third] += static_cast<double>(row.length);
  }
  for (int i = 0; i < 3; ++i) out[i] = all[i] > 0 ? taken[i] / all[i] : 0.0;
}

std::string percent(double share) {
  char text[16];
  std::snprintf(text, sizeof text, "%.0f", 100.0 * share);
  return text;
}

std::string fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace

std::vector<CellResult> collect_results(const Experiment& experiment, const std::string& out) {
  std::vector<CellResult> results;
  for (const ExperimentCell& cell : experiment.cells) {
    const CellStatus status = cell_status(experiment, cell, out);
    if (status.state != CellState::done) continue;
    const std::string dir = cell_directory(out, cell);
    const std::string evaluated = read_text(dir + "/eval/summary.json");
    const std::size_t summary = evaluated.find("\"summary\": ");
    CellResult r;
    r.task = cell.task;
    r.method = cell.method;
    r.variant = cell.variant;
    r.operator_profile = cell.operator_profile;
    r.arm = cell.arm;
    r.seed = cell.seed;
    r.steps = status.steps;
    r.episodes = static_cast<std::int64_t>(json_number(evaluated, "episodes", summary).value_or(0));
    const double rate = json_number(evaluated, "success_rate", summary).value_or(0);
    r.successes = static_cast<std::int64_t>(std::lround(rate * static_cast<double>(r.episodes)));
    r.mean_time_s = json_number(evaluated, "mean_time_s", summary);
    operator_shares(dir + "/train/metrics.csv", r.steps, r.operator_share);
    r.wall_s = json_number(read_text(dir + "/train/summary.json"), "wall_s").value_or(0);
    results.push_back(r);
  }
  return results;
}

Interval bootstrap_mean(const std::vector<double>& values) {
  Interval out;
  if (values.empty()) return out;
  double sum = 0;
  for (double v : values) sum += v;
  out.mean = sum / static_cast<double>(values.size());
  std::mt19937_64 rng(20261218);
  std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
  constexpr int kResamples = 10000;
  std::vector<double> means(kResamples);
  for (double& m : means) {
    double s = 0;
    for (std::size_t i = 0; i < values.size(); ++i) s += values[pick(rng)];
    m = s / static_cast<double>(values.size());
  }
  std::sort(means.begin(), means.end());
  out.low = means[static_cast<std::size_t>(0.025 * kResamples)];
  out.high = means[static_cast<std::size_t>(0.975 * kResamples) - 1];
  return out;
}

std::pair<double, double> wilson_interval(std::int64_t k, std::int64_t n) {
  if (n <= 0) return {0.0, 1.0};
  constexpr double z = 1.959963984540054;
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double denominator = 1 + z * z / nn;
  const double centre = p + z * z / (2 * nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn));
  return {std::max(0.0, (centre - half) / denominator),
          std::min(1.0, (centre + half) / denominator)};
}

std::optional<PaperFigure> paper_figure(const std::string& task, const std::string& method,
                                        const std::string& variant) {
  if (variant == "safe_region") {  // Table III, Move Sand Bag with safe-region interventions
    if (task != "move_sandbag") return std::nullopt;
    if (method == "silri") return PaperFigure{30, 7.370};
    if (method == "ohp_rl") return PaperFigure{52, 8.748};
    return std::nullopt;
  }
  if (!variant.empty() && variant != "trajectory") return std::nullopt;
  // Table I (success %, time s; HACO on Press Bell has no time) and Table II (Press Bell)
  static const std::map<std::pair<std::string, std::string>, PaperFigure> figures = {
      {{"press_bell", "hil_serl"}, {98, 2.808}},
      {{"press_bell", "silri"}, {100, 3.701}},
      {{"press_bell", "hg_dagger"}, {64, 7.221}},
      {{"press_bell", "haco"}, {0, std::nullopt}},
      {{"press_bell", "pvp_star"}, {100, 2.373}},
      {{"press_bell", "ohp_rl"}, {100, 2.435}},
      {{"push_ball", "hil_serl"}, {36, 5.523}},
      {{"push_ball", "silri"}, {46, 4.452}},
      {{"push_ball", "hg_dagger"}, {26, 10.575}},
      {{"push_ball", "haco"}, {6, 11.162}},
      {{"push_ball", "pvp_star"}, {32, 6.103}},
      {{"push_ball", "ohp_rl"}, {70, 6.268}},
      {{"move_sandbag", "hil_serl"}, {16, 7.407}},
      {{"move_sandbag", "silri"}, {66, 7.335}},
      {{"move_sandbag", "hg_dagger"}, {12, 14.275}},
      {{"move_sandbag", "haco"}, {4, 16.235}},
      {{"move_sandbag", "pvp_star"}, {34, 9.596}},
      {{"move_sandbag", "ohp_rl"}, {68, 7.760}},
      {{"press_bell", "ohp_rl_fixed_beta"}, {76, 2.404}},
      {{"press_bell", "ohp_rl_without_rl"}, {34, 7.049}},
      {{"press_bell", "ohp_rl_off_target"}, {100, 3.049}},
  };
  const auto it = figures.find({task, method});
  if (it == figures.end()) return std::nullopt;
  return it->second;
}

std::string write_results(const Experiment& experiment, const std::string& out) {
  const std::vector<CellResult> results = collect_results(experiment, out);
  std::string csv =
      "task,method,variant,operator,seed,steps,eval_episodes,eval_success_rate,mean_time_s,"
      "operator_share_1,operator_share_2,operator_share_3,train_wall_s\n";
  for (const CellResult& r : results) {
    csv += r.task + "," + r.method + "," + r.variant + "," + r.operator_profile + "," +
           std::to_string(r.seed) + "," + std::to_string(r.steps) + "," +
           std::to_string(r.episodes) + "," +
           format_double(r.episodes > 0
                             ? static_cast<double>(r.successes) / static_cast<double>(r.episodes)
                             : 0.0) +
           "," + (r.mean_time_s ? format_double(*r.mean_time_s) : "") + "," +
           format_double(r.operator_share[0]) + "," + format_double(r.operator_share[1]) + "," +
           format_double(r.operator_share[2]) + "," + format_double(r.wall_s) + "\n";
  }
  write_file_atomically(out + "/results.csv", csv);

  const ExperimentSpec& spec = experiment.spec;
  std::string md = "# " + (spec.description.empty() ? experiment.file : spec.description) + "\n\n" +
                   std::to_string(spec.steps) + " training steps per cell, " +
                   std::to_string(spec.eval_episodes) +
                   " evaluation episodes each (evaluation seed " + std::to_string(spec.eval_seed) +
                   "), " + std::to_string(spec.seeds.size()) +
                   " training seeds per row. Success: mean over seeds [95% bootstrap over seeds] "
                   "[95% Wilson over "
                   "the pooled episodes]; time: mean execution time of the successes; operator: "
                   "share of the steps it drove per third of training, mean over seeds.\n";
  for (const std::string& task : spec.tasks) {
    md += "\n## " + task +
          "\n\n| method | seeds | success % | bootstrap | Wilson | time (s) | operator % "
          "(thirds) | paper % / s |\n|---|---|---|---|---|---|---|---|\n";
    for (const ExperimentArm& arm : experiment.arms) {
      std::vector<double> rates;
      std::int64_t k = 0, n = 0;
      double time_sum = 0, shares[3] = {0, 0, 0};
      int timed = 0;
      for (const CellResult& r : results) {
        if (r.task != task || r.arm != arm.label || r.episodes == 0) {
          continue;
        }
        rates.push_back(static_cast<double>(r.successes) / static_cast<double>(r.episodes));
        k += r.successes;
        n += r.episodes;
        if (r.mean_time_s) {
          time_sum += *r.mean_time_s;
          ++timed;
        }
        for (int i = 0; i < 3; ++i) shares[i] += r.operator_share[i];
      }
      const auto paper = paper_figure(task, arm.method, arm.variant);
      const std::string paper_text = paper ? fixed(paper->success, 0) + " / " +
                                                 (paper->time_s ? fixed(*paper->time_s, 3) : "-")
                                           : "-";
      if (rates.empty()) {
        md += "| " + arm.label + " | 0 of " + std::to_string(spec.seeds.size()) +
              " done | | | | | | " + paper_text + " |\n";
        continue;
      }
      const Interval b = bootstrap_mean(rates);
      const auto [wl, wh] = wilson_interval(k, n);
      const double seeds = static_cast<double>(rates.size());
      md += "| " + arm.label + " | " + std::to_string(rates.size()) + " | " + percent(b.mean) +
            " | [" + percent(b.low) + ", " + percent(b.high) + "] | [" + percent(wl) + ", " +
            percent(wh) + "] | " + (timed > 0 ? fixed(time_sum / timed, 2) : "-") + " | " +
            percent(shares[0] / seeds) + ", " + percent(shares[1] / seeds) + ", " +
            percent(shares[2] / seeds) + " | " + paper_text + " |\n";
    }
  }
  write_file_atomically(out + "/table.md", md);
  return md;
}

}  // namespace ohprl::sessions
