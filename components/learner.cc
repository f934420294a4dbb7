#include "components/learner.h"

#include <stdexcept>

#include "engine/nn/blas.h"

namespace ohprl {
namespace {

std::vector<Eigen::Index> sizes(const std::vector<std::int64_t>& hidden) {
  return {hidden.begin(), hidden.end()};
}

void check_sizes(const LearnerConfig& c) {
  if (c.observation_size < 1 || c.action_size < 1) {
    throw std::invalid_argument("the learner needs observation and action sizes of at least 1");
  }
}

}  // namespace

CriticNetworks::CriticNetworks(const LearnerConfig& c, RandomStream& init)
    : ensemble(params, "critic", c.observation_size, c.action_size, static_cast<int>(c.critics),
               sizes(c.hidden), c.layer_norm),
      target_layout(target, "critic", c.observation_size, c.action_size,
                    static_cast<int>(c.critics), sizes(c.hidden), c.layer_norm) {
  check_sizes(c);
  nn::configure_blas_threads();
  ensemble.initialize(params, init);
  target.copy_values_from(params);
  optimizer = nn::Adam<float>(params.size(), adam_settings(c, c.critic_learning_rate));
  blocks = static_cast<int>(c.batch_blocks);
}

ActorNetwork::ActorNetwork(const LearnerConfig& c, RandomStream& init)
    : config(c),
      policy(params, "actor", c.observation_size, c.action_size, sizes(c.hidden), c.layer_norm) {
  check_sizes(c);
  nn::configure_blas_threads();
  policy.initialize(params, init);
  optimizer = nn::Adam<float>(params.size(), adam_settings(c, c.actor_learning_rate));
}

ActorGradient::ActorGradient(std::size_t size, int blocks_)
    : values(size, 0.0f), blocks(blocks_), saved(size, 0.0f) {}

GateNetwork::GateNetwork(const LearnerConfig& c, RandomStream& init)
    : gate(params, "gate", c.observation_size, sizes(c.hidden), c.layer_norm) {
  check_sizes(c);
  gate.initialize(params, init);
  optimizer = nn::Adam<float>(params.size(), adam_settings(c, c.gate_learning_rate));
  blocks = static_cast<int>(c.batch_blocks);
}

Temperature::Temperature(const LearnerConfig& c) {
  param.add("temperature.rho", 1, 1);
  // softplus(rho) = initial temperature
  param.values()[0] = static_cast<float>(std::log(std::expm1(c.initial_temperature)));
  optimizer = nn::Adam<float>(1, {c.temperature_learning_rate});
}

nn::Adam<float>::Settings adam_settings(const LearnerConfig& c, double learning_rate) {
  nn::Adam<float>::Settings s{learning_rate};
  s.clip_norm = c.gradient_clip_norm;
  return s;
}

PolicySnapshot initial_snapshot(const LearnerConfig& config, const ActorNetwork& actor) {
  PolicySnapshot s;
  s.config = config;
  s.actor_values = actor.params.values();
  return s;
}

ActingPolicy::ActingPolicy(const LearnerConfig& c)
    : policy(params, "actor", c.observation_size, c.action_size, sizes(c.hidden), c.layer_norm) {}

}  // namespace ohprl
