#include "systems/learn/learner_log.h"

#include <cmath>

#include "components/baselines.h"
#include "components/operator.h"
#include "engine/core/system_context.h"

namespace ohprl {
namespace {

// the gate's beta (as it is now) and the preference gate's last targets on the last batch's D_p
// rows, by source: demonstrations, then each kind of correction; NaN where there were none
void by_source(const LearnerBatch& batch, const GateNetwork& gate, LearnerStats& s) {
  s.beta_by_source.fill(std::nan(""));
  s.target_by_source.fill(std::nan(""));
  if (gate.optimizer.steps() == 0) return;  // a method without a gate: nothing to say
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

void LearnerLogSystem::declare_extra(Declaration& d) const {
  if (params_.terms == "silri") d.read<Multiplier>();
  if (params_.terms == "haco") d.read<CostCritic>();
}

void LearnerLogSystem::baseline_terms(SystemContext& context, const LearnerBatch& batch,
                                      const CriticNetworks& critic, LearnerStats& s) const {
  s.terms.fill(std::nan(""));
  if (params_.terms == "silri") {
    const Multiplier& m = context.read<Multiplier>();
    s.terms[0] = m.mean_lambda;
    s.terms[1] = m.mean_slack;
    s.terms[2] = m.mean_distance;
  } else if (params_.terms == "haco") {
    const CostCritic& c = context.read<CostCritic>();
    s.terms[5] = c.mean_cost;
    s.terms[6] = c.loss;
  } else if (params_.terms == "pvp" && !batch.batches.empty()) {
    // the last batch's online takeover onsets, the rows PVP*'s labels act on
    const learn::Transitions<float>& b = batch.batches.back();
    std::vector<Eigen::Index> rows;
    // D_p's columns (after the online ones), which hold a_w (an online copy of a takeover has
    // none)
    for (Eigen::Index c = batch.online; c < b.size(); ++c) {
      if (b.segment_start(0, c) > 0.5f && b.demo(0, c) < 0.5f) rows.push_back(c);
    }
    if (rows.empty()) return;
    const auto n = static_cast<Eigen::Index>(rows.size());
    nn::Matrix<float> obs(b.obs.rows(), n), preferred(b.action.rows(), n),
        weak(b.weak_action.rows(), n);
    for (Eigen::Index k = 0; k < n; ++k) {
      obs.col(k) = b.obs.col(rows[static_cast<std::size_t>(k)]);
      preferred.col(k) = b.action.col(rows[static_cast<std::size_t>(k)]);
      weak.col(k) = b.weak_action.col(rows[static_cast<std::size_t>(k)]);
    }
    nn::CriticTapes<float> tapes;
    critic.ensemble.forward(critic.params, obs, preferred, tapes);
    s.terms[3] = tapes.q.mean();  // over members and rows
    critic.ensemble.forward(critic.params, obs, weak, tapes);
    s.terms[4] = tapes.q.mean();
  }
}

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
  baseline_terms(context, data.get<LearnerBatch>(), critic, s);
  data.get<LearnerLog>().rows.push_back(row);
}

}  // namespace ohprl
