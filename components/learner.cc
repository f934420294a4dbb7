#include "components/learner.h"

#include <algorithm>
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
               sizes(c.hidden), c.layer_norm, learner_precision(c)),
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
      policy(params, "actor", c.observation_size, c.action_size, sizes(c.hidden), c.layer_norm,
             learner_precision(c)) {
  check_sizes(c);
  nn::configure_blas_threads();
  policy.initialize(params, init);
  optimizer = nn::Adam<float>(params.size(), adam_settings(c, c.actor_learning_rate));
}

ActorGradient::ActorGradient(std::size_t size, int blocks_)
    : values(size, 0.0f), blocks(blocks_), saved(size, 0.0f) {}

GateNetwork::GateNetwork(const LearnerConfig& c, RandomStream& init)
    : gate(params, "gate", c.observation_size, sizes(c.hidden), c.layer_norm,
           learner_precision(c)) {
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

nn::Precision learner_precision(const LearnerConfig& config) {
  return nn::parse_precision(config.precision, "learner precision");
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

namespace ohprl {

void ActingPolicy::act(const std::vector<double>& observation, const std::string& mode,
                       double sigma, RandomStream rng, double* learned, int size) {
  const Eigen::Index actions = policy.actions();
  obs.resize(static_cast<Eigen::Index>(observation.size()), 1);
  for (std::size_t k = 0; k < observation.size(); ++k)
    obs(static_cast<Eigen::Index>(k), 0) = static_cast<float>(observation[k]);
  if (mode == "mean") {
    policy.mean_action(params, obs, action, tape);
  } else if (mode == "fixed_sigma") {
    policy.mean_action(params, obs, action, tape);
    for (Eigen::Index k = 0; k < actions; ++k) {
      const double a = action(k, 0) + sigma * rng.normal();
      action(k, 0) = static_cast<float>(std::clamp(a, -1.0 + 1e-6, 1.0 - 1e-6));
    }
  } else {
    noise.resize(actions, 1);
    for (Eigen::Index k = 0; k < actions; ++k) noise(k, 0) = static_cast<float>(rng.normal());
    policy.sample(params, obs, noise, sample);
    action = sample.action;
  }
  for (int k = 0; k < size; ++k) learned[k] = k < actions ? action(k, 0) : 0.0;
}

}  // namespace ohprl
