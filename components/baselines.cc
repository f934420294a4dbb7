#include "components/baselines.h"

namespace ohprl {
namespace {

std::vector<Eigen::Index> sizes(const std::vector<std::int64_t>& hidden) {
  return {hidden.begin(), hidden.end()};
}

}  // namespace

CostCritic::CostCritic(const LearnerConfig& c, RandomStream& init)
    : ensemble(params, "cost", c.observation_size, c.action_size, static_cast<int>(c.critics),
               sizes(c.hidden), c.layer_norm, learner_precision(c)),
      target_layout(target, "cost", c.observation_size, c.action_size, static_cast<int>(c.critics),
                    sizes(c.hidden), c.layer_norm) {
  ensemble.initialize(params, init);
  target.copy_values_from(params);
  optimizer = nn::Adam<float>(params.size(), adam_settings(c, c.critic_learning_rate));
  blocks = static_cast<int>(c.batch_blocks);
}

ImitationPolicy::ImitationPolicy(const LearnerConfig& c, RandomStream& init, double learning_rate)
    : actions(c.action_size),
      mlp(params, "imitation",
          nn::MlpShape{c.observation_size, sizes(c.hidden), 2 * c.action_size, c.layer_norm,
                       nn::Activation::tanh, learner_precision(c)}) {
  mlp.initialize(params, init);
  optimizer = nn::Adam<float>(params.size(), adam_settings(c, learning_rate));
}

Multiplier::Multiplier(const LearnerConfig& c, RandomStream& init, double learning_rate)
    : mlp(params, "multiplier",
          nn::MlpShape{c.observation_size, sizes(c.hidden), 1, c.layer_norm, nn::Activation::tanh,
                       learner_precision(c)}) {
  mlp.initialize(params, init);
  // the output layer starts at zero: lambda = softplus(0) = ln 2 everywhere (SiLRI's init)
  for (const nn::ParameterBlock& b : params.blocks()) {
    if (b.name.rfind("multiplier.output.", 0) == 0) {
      std::fill(params.values().begin() + static_cast<std::ptrdiff_t>(b.offset),
                params.values().begin() + static_cast<std::ptrdiff_t>(b.offset + b.size()), 0.0f);
    }
  }
  optimizer = nn::Adam<float>(params.size(), adam_settings(c, learning_rate));
}

TargetActor::TargetActor(const LearnerConfig& c)
    : policy(params, "actor", c.observation_size, c.action_size, sizes(c.hidden), c.layer_norm,
             learner_precision(c)) {}

}  // namespace ohprl
