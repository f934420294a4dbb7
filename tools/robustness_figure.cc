// The operator robustness figure and tables from an experiment's results: each method's
// evaluation success against the operator's own success (one line per method, its 95% bootstrap
// band over training seeds), and the gate's beta on D_p rows of each kind of correction.
//
//   robustness_figure EXPERIMENT_DIR QUALITY.csv OUT_DIR [TASK]
//
// EXPERIMENT_DIR: an `ohprl experiment run` directory, collected (its results.csv) with its cell
// directories (train/learner.csv). QUALITY.csv: `variant,operator_success` lines, the success
// (0-1) of each variant's operator driving alone (scripts/operator_quality.sh). Writes
// OUT_DIR/robustness.md, robustness.png and beta_by_kind.png. A research tool beside ohprl.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/plot/line_plot.h"
#include "sessions/experiment_results.h"
#include "sessions/figure_style.h"

namespace {

using Row = std::vector<std::string>;

std::vector<Row> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    Row row;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(cell);
    if (line.size() > 0 && line.back() == ',') row.push_back("");
    rows.push_back(row);
  }
  return rows;
}

std::size_t column(const Row& header, const std::string& name, const std::string& path) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw std::runtime_error(path + ": no column " + name);
}

std::string percent(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", 100 * v);
  return text;
}

// the mean of `name` over the last third of a learner.csv's rows (its finite values), or NaN
double last_third_mean(const std::string& path, const std::string& name) {
  if (!std::filesystem::exists(path)) return std::nan("");
  const std::vector<Row> rows = read_csv(path);
  if (rows.size() < 4) return std::nan("");
  const std::size_t c = column(rows[0], name, path);
  double sum = 0;
  int n = 0;
  for (std::size_t i = 1 + 2 * (rows.size() - 1) / 3; i < rows.size(); ++i) {
    if (c >= rows[i].size()) continue;
    const double v = std::strtod(rows[i][c].c_str(), nullptr);
    if (std::isfinite(v)) {
      sum += v;
      ++n;
    }
  }
  return n > 0 ? sum / n : std::nan("");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: robustness_figure EXPERIMENT_DIR QUALITY.csv OUT_DIR [TASK]\n";
    return 2;
  }
  const std::string dir = argv[1], quality_path = argv[2], out = argv[3];
  const std::string task = argc > 4 ? argv[4] : "press_bell";
  try {
    std::map<std::string, double> quality;  // variant -> the operator's own success
    std::vector<std::string> variants;      // in the quality file's order
    for (const Row& r : read_csv(quality_path)) {
      if (r.size() < 2 || r[0] == "variant") continue;
      quality[r[0]] = std::strtod(r[1].c_str(), nullptr);
      variants.push_back(r[0]);
    }
    const std::string results_path = dir + "/results.csv";
    const std::vector<Row> results = read_csv(results_path);
    if (results.empty()) throw std::runtime_error(results_path + " is empty");
    const Row& h = results[0];
    const std::size_t c_task = column(h, "task", results_path),
                      c_method = column(h, "method", results_path),
                      c_variant = column(h, "variant", results_path),
                      c_seed = column(h, "seed", results_path),
                      c_episodes = column(h, "eval_episodes", results_path),
                      c_rate = column(h, "eval_success_rate", results_path);
    // method -> variant -> per-seed rates, successes, episodes, seeds
    struct Cell {
      std::vector<double> rates;
      std::int64_t k = 0, n = 0;
      std::vector<std::string> seeds;
      std::string arm;  // the cell directories' name: method+variant[@operator]
    };
    // results.csv from before the operators axis has no operator column
    std::size_t c_operator = h.size();
    for (std::size_t i = 0; i < h.size(); ++i) {
      if (h[i] == "operator") c_operator = i;
    }
    std::map<std::string, std::map<std::string, Cell>> cells;
    std::vector<std::string> methods;
    for (std::size_t i = 1; i < results.size(); ++i) {
      const Row& r = results[i];
      if (r.size() <= c_rate || r[c_task] != task || !quality.count(r[c_variant])) continue;
      if (std::find(methods.begin(), methods.end(), r[c_method]) == methods.end()) {
        methods.push_back(r[c_method]);
      }
      Cell& c = cells[r[c_method]][r[c_variant]];
      const double rate = std::strtod(r[c_rate].c_str(), nullptr);
      const auto n = static_cast<std::int64_t>(std::strtoll(r[c_episodes].c_str(), nullptr, 10));
      c.rates.push_back(rate);
      c.k += static_cast<std::int64_t>(std::lround(rate * static_cast<double>(n)));
      c.n += n;
      c.seeds.push_back(r[c_seed]);
      const bool profile = c_operator < r.size() && !r[c_operator].empty();
      c.arm = r[c_method] + "+" + r[c_variant] + (profile ? "@" + r[c_operator] : "");
    }
    std::filesystem::create_directories(out);
    std::ostringstream md;
    md << "| method |";
    for (const std::string& v : variants)
      md << " " << v << " (operator " << percent(quality[v]) << "%) |";
    md << "\n|---|";
    for (std::size_t i = 0; i < variants.size(); ++i) md << "---|";
    md << "\n";
    std::vector<ohprl::PlotSeries> series;
    std::vector<ohprl::PlotBand> bands;
    for (const std::string& m : methods) {
      md << "| " << m << " |";
      ohprl::PlotSeries s{m, {}, {}, ohprl::sessions::method_colour(m), 0};
      ohprl::PlotBand b;
      for (const std::string& v : variants) {
        const auto it = cells[m].find(v);
        if (it == cells[m].end()) {
          md << " - |";
          continue;
        }
        const Cell& c = it->second;
        const ohprl::sessions::Interval boot = ohprl::sessions::bootstrap_mean(c.rates);
        const auto [wl, wh] = ohprl::sessions::wilson_interval(c.k, c.n);
        md << " " << percent(boot.mean) << " [" << percent(boot.low) << ", " << percent(boot.high)
           << "] [" << percent(wl) << ", " << percent(wh) << "] (" << c.rates.size() << ") |";
        s.x.push_back(100 * quality[v]);
        s.y.push_back(100 * boot.mean);
        b.low.push_back(100 * boot.low);
        b.high.push_back(100 * boot.high);
      }
      md << "\n";
      series.push_back(s);
      bands.push_back(b);
    }
    // the operator's own level, for reading the lines against: imitation should fall along it
    ohprl::PlotSeries own{"the operator alone (x = y)", {}, {}, ohprl::kPlotColours - 1, 1};
    for (const std::string& v : variants) {
      own.x.push_back(100 * quality[v]);
      own.y.push_back(100 * quality[v]);
    }
    series.push_back(own);
    md << "\nEach cell: mean evaluation success over training seeds % [95% bootstrap over seeds] "
          "[95% Wilson over the pooled episodes] (seeds done).\n";
    ohprl::write_line_plot(
        out + "/robustness.png",
        {ohprl::sessions::task_title(task) +
             ": success against the operator's own (95% band over seeds)",
         "operator alone: success (%)", "policy alone: success (%)", 0.0, 100.0, 900, 540},
        series, bands);

    // the gate on D_p rows by kind, the last third of training, mean over seeds
    std::ostringstream beta;
    beta << "\n| method | variant | beta clean | beta wrong | target clean | target wrong | seeds "
            "|\n|---|---|---|---|---|---|---|\n";
    std::vector<ohprl::PlotSeries> kinds;
    for (const std::string& m : methods) {
      ohprl::PlotSeries clean{m + ": clean", {}, {}, ohprl::sessions::method_colour(m), 0};
      ohprl::PlotSeries wrong{m + ": wrong strategy", {}, {}, ohprl::sessions::method_colour(m), 1};
      for (const std::string& v : variants) {
        const auto it = cells[m].find(v);
        if (it == cells[m].end()) continue;
        // learner.csv's from before the gate's values were only logged where a gate trains: a
        // method whose preference gate never had a loss has none to show
        bool trains_a_gate = false;
        for (const std::string& seed : it->second.seeds) {
          const double loss = last_third_mean(
              dir + "/" + task + "/" + it->second.arm + "/seed-" + seed + "/train/learner.csv",
              "preference_gate_loss");
          trains_a_gate = trains_a_gate || (std::isfinite(loss) && loss != 0.0);
        }
        double sums[4] = {0, 0, 0, 0};
        int counts[4] = {0, 0, 0, 0};
        for (const std::string& seed : it->second.seeds) {
          const std::string learner =
              dir + "/" + task + "/" + it->second.arm + "/seed-" + seed + "/train/learner.csv";
          const char* names[4] = {"beta_clean", "beta_wrong", "target_clean", "target_wrong"};
          for (int k = 0; k < 4; ++k) {
            const double x = last_third_mean(learner, names[k]);
            if (std::isfinite(x)) {
              sums[k] += x;
              ++counts[k];
            }
          }
        }
        // a method without a gate logs none; an operator who is always wrong leaves no clean row
        if (counts[0] == 0 && counts[1] == 0) continue;
        if (!trains_a_gate) continue;
        const auto mean = [&](int k) { return counts[k] > 0 ? sums[k] / counts[k] : std::nan(""); };
        const auto text = [&](int k) {
          char t[32];
          if (counts[k] == 0) return std::string("-");
          std::snprintf(t, sizeof t, "%.3f", mean(k));
          return std::string(t);
        };
        beta << "| " << m << " | " << v << " | " << text(0) << " | " << text(1) << " | " << text(2)
             << " | " << text(3) << " | " << std::max(counts[0], counts[1]) << " |\n";
        if (counts[0] > 0) {
          clean.x.push_back(100 * quality[v]);
          clean.y.push_back(mean(0));
        }
        if (counts[1] > 0) {
          wrong.x.push_back(100 * quality[v]);
          wrong.y.push_back(mean(1));
        }
      }
      if (!clean.x.empty()) kinds.push_back(clean);
      if (!wrong.x.empty()) kinds.push_back(wrong);
    }
    beta
        << "\nbeta: the gate's mean on the batch's D_p rows of that kind; target: sigma(Q(s,a_p) - "
           "Q(s,a~_w)) there; both the mean over learner.csv's last third of training, then over "
           "seeds.\n";
    if (!kinds.empty()) {
      ohprl::write_line_plot(
          out + "/beta_by_kind.png",
          {ohprl::sessions::task_title(task) + ": the gate by kind of correction",
           "operator alone: success (%)", "beta (last third of training)", 0.0, 1.0, 900, 540},
          kinds);
    }
    std::ofstream(out + "/robustness.md") << md.str() << beta.str();
    std::cout << md.str() << beta.str();
  } catch (const std::exception& e) {
    std::cerr << "robustness_figure: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
