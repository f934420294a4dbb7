#include "sessions/learner_outputs.h"

#include <sstream>
#include <utility>

#include "engine/core/atomic_file.h"
#include "engine/pipeline/scalar_format.h"
#include "engine/plot/line_plot.h"

namespace ohprl::sessions {

void write_learner_outputs(const std::string& directory, const std::vector<LearnerRow>& rows) {
  std::ostringstream csv;
  csv << "tick,iterations,critic_loss,actor_loss,preference_actor_loss,online_gate_loss,"
         "preference_gate_loss,temperature,entropy,beta_online,beta_preference,beta_target\n";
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
}

}  // namespace ohprl::sessions
