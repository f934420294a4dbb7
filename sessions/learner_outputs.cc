#include "sessions/learner_outputs.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "engine/core/atomic_file.h"
#include "engine/pipeline/scalar_format.h"
#include "engine/plot/line_plot.h"

namespace ohprl::sessions {

void write_learner_outputs(const std::string& directory, const std::vector<LearnerRow>& rows) {
  std::ostringstream csv;
  csv << "tick,iterations,critic_loss,actor_loss,preference_actor_loss,online_gate_loss,"
         "preference_gate_loss,temperature,entropy,beta_online,beta_preference,beta_target";
  for (const char* name : LearnerStats::kSourceNames) csv << ",beta_" << name;
  for (const char* name : LearnerStats::kSourceNames) csv << ",target_" << name;
  for (const char* name : LearnerStats::kTermNames) csv << ',' << name;
  csv << '\n';
  // the gate on D_p rows by where they came from, over training (the ones a run had)
  std::vector<PlotSeries> by_source, terms;
  for (const char* name : LearnerStats::kTermNames) terms.push_back({name, {}, {}});
  for (const char* name : LearnerStats::kSourceNames) {
    by_source.push_back({std::string("beta on ") + name + " rows", {}, {}});
  }
  PlotSeries critic{"critic loss", {}, {}}, actor{"actor loss", {}, {}};
  PlotSeries beta_p{"beta on preference states", {}, {}}, beta_o{"beta on online states", {}, {}};
  PlotSeries target{"preference gate target", {}, {}};
  for (const LearnerRow& r : rows) {
    const LearnerStats& s = r.stats;
    csv << r.step << ',' << r.iterations;
    for (double v : s.values()) csv << ',' << format_double(v);
    csv << '\n';
    const auto x = static_cast<double>(r.step);
    critic.x.push_back(x);
    critic.y.push_back(s.critic_loss);
    actor.x.push_back(x);
    actor.y.push_back(s.actor_loss);
    for (std::size_t i = 0; i < LearnerStats::kTerms; ++i) {
      if (!std::isfinite(s.terms[i])) continue;
      terms[i].x.push_back(x);
      terms[i].y.push_back(s.terms[i]);
    }
    for (std::size_t i = 0; i < LearnerStats::kSources; ++i) {
      if (!std::isfinite(s.beta_by_source[i])) continue;
      by_source[i].x.push_back(x);
      by_source[i].y.push_back(s.beta_by_source[i]);
    }
    for (const auto& [series, value] : {std::pair{&beta_p, s.beta_preference},
                                        {&beta_o, s.beta_online},
                                        {&target, s.beta_target}}) {
      series->x.push_back(x);
      series->y.push_back(value);
    }
  }
  write_file_atomically(directory + "/learner.csv", csv.str());
  if (rows.empty()) return;
  create_directories(directory + "/plots");
  write_line_plot(directory + "/plots/learner_losses.png",
                  {"Learner losses", "tick", "loss", {}, {}}, {critic, actor});
  write_line_plot(directory + "/plots/beta.png", {"Gate beta", "tick", "beta", 0.0, 1.05},
                  {beta_p, beta_o, target});
  by_source.erase(std::remove_if(by_source.begin(), by_source.end(),
                                 [](const PlotSeries& p) { return p.x.empty(); }),
                  by_source.end());
  terms.erase(
      std::remove_if(terms.begin(), terms.end(), [](const PlotSeries& p) { return p.x.empty(); }),
      terms.end());
  if (!terms.empty()) {
    write_line_plot(directory + "/plots/baseline_terms.png",
                    {"The method's own terms", "environment step", "value", {}, {}}, terms);
  }
  if (!by_source.empty()) {
    write_line_plot(
        directory + "/plots/beta_by_kind.png",
        {"Gate beta on D_p rows by the correction's kind", "environment step", "beta", 0.0, 1.05},
        by_source);
  }
}

}  // namespace ohprl::sessions
