#include "systems/learn/learner_log.h"

namespace ohprl {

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
  data.get<LearnerLog>().rows.push_back(row);
}

}  // namespace ohprl
