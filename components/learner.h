// The learner's state: networks, target critics, optimisers and temperature in flat float32
// buffers, plus counters and the last update's statistics for the metrics.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/core/data_registry.h"
#include "engine/nn/adam.h"
#include "engine/nn/critic.h"
#include "engine/nn/gate.h"
#include "engine/nn/policy.h"
#include "systems/learn/ohp_losses.h"

namespace ohprl {

/// Architecture and optimiser settings (HIL-SERL's where the paper gives none).
struct LearnerConfig {
  std::int64_t observation_size = 0;
  std::int64_t action_size = 7;
  std::vector<std::int64_t> hidden = {256, 256};
  bool layer_norm = true;
  std::int64_t critics = 2;
  double actor_learning_rate = 3e-4;
  double critic_learning_rate = 3e-4;
  double gate_learning_rate = 3e-4;
  double temperature_learning_rate = 3e-4;
  double initial_temperature = 0.01;
  std::uint64_t seed = 0;  // network initialisation
  std::int64_t batch_blocks = 2;  // column blocks of a batch, each a parallel job
};

/// What the last learner iteration measured.
struct LearnerStats {
  double critic_loss = 0.0;
  double actor_loss = 0.0;
  double preference_actor_loss = 0.0;
  double online_gate_loss = 0.0;
  double preference_gate_loss = 0.0;
  double temperature = 0.0;
  double entropy = 0.0;
  double beta_online = 0.0;      // mean gate on online states
  double beta_preference = 0.0;  // mean gate on preference states
  double beta_target = 0.0;      // mean preference-gate target
};

struct LearnerNetworks {
  OHPRL_RESOURCE(LearnerNetworks);
  using T = float;
  explicit LearnerNetworks(const LearnerConfig& config);

  /// The networks as the losses take them, with the learner's workspace; `parallel` (the
  /// executor's workers, or null) runs column blocks and critic members as parallel jobs.
  [[nodiscard]] learn::Networks<T> networks(const ParallelFor* parallel = nullptr) {
    return {actor,       actor_params, critic,   critic_params,
            target_params, gate,       gate_params, &workspace,
            parallel,    static_cast<int>(config.batch_blocks)};
  }
  /// alpha = softplus(rho).
  [[nodiscard]] T temperature() const {
    const T rho = temperature_param.values()[0];
    return std::log1p(std::exp(-std::abs(rho))) + std::max(rho, T(0));
  }

  LearnerConfig config;
  // parameters before the networks that index into them
  nn::Parameters<T> actor_params, critic_params, target_params, gate_params, temperature_param;
  nn::TanhGaussianPolicy<T> actor;
  nn::CriticEnsemble<T> critic;
  nn::CriticEnsemble<T> target_layout;  // gives target_params the critic's layout
  nn::Gate<T> gate;
  nn::Adam<T> actor_optimizer, critic_optimizer, gate_optimizer, temperature_optimizer;

  std::int64_t iterations = 0;      // learner iterations completed
  /// What base_rl_update did with this iteration's actor gradient.
  enum class ActorGradient : std::int64_t { none, pending, stepped, skipped };
  ActorGradient actor_gradient = ActorGradient::none;  // pending: left for gate_guided_actor_update
  nn::Buffer<float> actor_gradient_copy;              // scratch: the base gradient, kept
  learn::LossWorkspace<T> workspace;                   // scratch: the losses' tapes
  std::int64_t critic_updates = 0;
  std::int64_t skipped_updates = 0;  // non-finite losses or gradients
  LearnerStats stats;
};

/// The actor's parameters as last published to the acting pipeline, and its shape: all the
/// acting side reads of the learner (the two may run on different threads; training_run.h).
struct PolicySnapshot {
  OHPRL_RESOURCE(PolicySnapshot);
  LearnerConfig config;
  nn::Buffer<float> actor_values;  // the initial network's until the first publication
  std::int64_t version = 0;  // learner iterations at publication; 0: never published
};

/// The snapshot of a learner that has not been trained: its initial actor, version 0.
[[nodiscard]] PolicySnapshot initial_snapshot(const LearnerNetworks& net);

/// The acting side's copy of the actor: its own parameters (refreshed from PolicySnapshot when a
/// new version is published) and scratch for batch-1 inference, so acting never touches the
/// learner's networks.
struct ActingPolicy {
  OHPRL_RESOURCE(ActingPolicy);
  explicit ActingPolicy(const LearnerConfig& config);
  nn::Parameters<float> params;
  nn::TanhGaussianPolicy<float> policy;
  nn::PolicySample<float> sample;
  nn::MlpTape<float> tape;
  nn::Matrix<float> obs, noise, action;
  std::int64_t version = 0;  // the snapshot version in params; 0: the initial network
};

}  // namespace ohprl
