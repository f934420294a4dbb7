#include "components/learner.h"

#include <stdexcept>

#include "engine/nn/blas.h"

namespace ohprl {
namespace {

std::vector<Eigen::Index> sizes(const std::vector<std::int64_t>& hidden) {
  return {hidden.begin(), hidden.end()};
}

}  // namespace

LearnerNetworks::LearnerNetworks(const LearnerConfig& c)
    : config(c),
      actor(actor_params, "actor", c.observation_size, c.action_size, sizes(c.hidden), c.layer_norm),
      critic(critic_params, "critic", c.observation_size, c.action_size,
             static_cast<int>(c.critics), sizes(c.hidden), c.layer_norm),
      target_layout(target_params, "critic", c.observation_size, c.action_size,
                    static_cast<int>(c.critics), sizes(c.hidden), c.layer_norm),
      gate(gate_params, "gate", c.observation_size, sizes(c.hidden), c.layer_norm) {
  if (c.observation_size < 1 || c.action_size < 1) {
    throw std::invalid_argument("the learner needs observation and action sizes of at least 1");
  }
  nn::configure_blas_threads();
  temperature_param.add("temperature.rho", 1, 1);
  RandomStream rng(c.seed);
  actor.initialize(actor_params, rng);
  critic.initialize(critic_params, rng);
  target_params.copy_values_from(critic_params);
  gate.initialize(gate_params, rng);
  // softplus(rho) = initial temperature
  temperature_param.values()[0] = static_cast<T>(std::log(std::expm1(c.initial_temperature)));
  actor_optimizer = nn::Adam<T>(actor_params.size(), {c.actor_learning_rate});
  critic_optimizer = nn::Adam<T>(critic_params.size(), {c.critic_learning_rate});
  gate_optimizer = nn::Adam<T>(gate_params.size(), {c.gate_learning_rate});
  temperature_optimizer = nn::Adam<T>(1, {c.temperature_learning_rate});
}

PolicySnapshot initial_snapshot(const LearnerNetworks& net) {
  PolicySnapshot s;
  s.config = net.config;
  s.actor_values = net.actor_params.values();
  return s;
}

ActingPolicy::ActingPolicy(const LearnerConfig& c)
    : policy(params, "actor", c.observation_size, c.action_size, sizes(c.hidden), c.layer_norm) {}

}  // namespace ohprl
