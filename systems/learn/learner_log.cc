#include "systems/learn/learner_log.h"

#include <cmath>

#include "components/operator.h"

namespace ohprl {
namespace {

// the gate's beta (as it is now) and the preference gate's last targets on the last batch's D_p
// rows, by source: demonstrations, then each kind of correction; NaN where there were none
void by_source(const LearnerBatch& batch, const GateNetwork& gate, LearnerStats& s) {
  s.beta_by_source.fill(std::nan(""));
  s.target_by_source.fill(std::nan(""));
  const learn::Transitions<float>& prefs = batch.preference_part;
  const Eigen::Index n = prefs.size();
  if (n == 0 || prefs.kind.cols() != n || prefs.demo.cols() != n) return;
  nn::GateTape<float> tape;
  gate.gate.forward(gate.params, prefs.obs, tape);
  const bool targets = gate.target.cols() == n;
  std::array<double, LearnerStats::kSources> beta{}, target{};
  std::array<int, LearnerStats::kSources> count{};
  for (Eigen::Index c = 0; c < n; ++c) {
    const auto source =
        prefs.demo(0, c) > 0.5f ? 0 : 1 + static_cast<std::size_t>(prefs.kind(0, c));
    if (source >= LearnerStats::kSources) continue;
    beta[source] += tape.beta(0, c);
    if (targets) target[source] += gate.target(0, c);
    ++count[source];
  }
  for (std::size_t i = 0; i < LearnerStats::kSources; ++i) {
    if (count[i] == 0) continue;
    s.beta_by_source[i] = beta[i] / count[i];
    if (targets) s.target_by_source[i] = target[i] / count[i];
  }
}

}  // namespace

void LearnerLogSystem::run(SystemContext& context, const View& data) const {
  // after the every-th tick's iteration, which this run follows
  if ((context.tick() + 1) % static_cast<std::uint64_t>(params_.every) != 0) return;
  const ActorNetwork& actor = data.get<ActorNetwork>();
  if (actor.iterations == 0) return;  // nothing learned yet
  const CriticNetworks& critic = data.get<CriticNetworks>();
  const ActorGradient& gradient = data.get<ActorGradient>();
  const GateNetwork& gate = data.get<GateNetwork>();
  LearnerRow row;
  row.step = context.tick_of(Timeline::main);
  row.iterations = actor.iterations;
  LearnerStats& s = row.stats;
  s.critic_loss = critic.loss;
  s.actor_loss = gradient.actor_loss;
  s.preference_actor_loss = gradient.preference_actor_loss;
  s.online_gate_loss = gate.online_loss;
  s.preference_gate_loss = gate.preference_loss;
  s.temperature = data.get<Temperature>().alpha();
  s.entropy = gradient.entropy;
  s.beta_online = gate.beta_online;
  s.beta_preference = gate.beta_preference;
  s.beta_target = gate.beta_target;
  by_source(data.get<LearnerBatch>(), gate, s);
  data.get<LearnerLog>().rows.push_back(row);
}

}  // namespace ohprl
