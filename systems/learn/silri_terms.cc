#include "systems/learn/silri_terms.h"

#include <algorithm>
#include <cmath>

namespace ohprl::learn {

void constraint_slack(const ImitationPolicy& expert, const ActorNetwork& actor,
                      const nn::Matrix<float>& obs, float margin, Multiplier& m) {
  gaussian_mean_and_spread(expert.view(), obs, m.tape, m.expert_mean, m.expert_spread);
  actor.policy.mean_action(actor.params, obs, m.actor_mean, m.tape);
  m.slack.resize(1, obs.cols());
  for (Eigen::Index c = 0; c < obs.cols(); ++c) {
    const float distance = (m.expert_mean.col(c) - m.actor_mean.col(c)).norm();
    m.slack(0, c) = distance - m.expert_spread(0, c) - margin;
  }
}

void multiplier_values(Multiplier& m, const nn::Matrix<float>& obs) {
  m.mlp.forward(m.params, obs, m.tape);
  m.lambda.resize(1, obs.cols());
  for (Eigen::Index c = 0; c < obs.cols(); ++c) {
    const float z = m.tape.output(0, c);
    m.lambda(0, c) = std::log1p(std::exp(-std::abs(z))) + std::max(z, 0.0f);
  }
}

}  // namespace ohprl::learn
