// The networks the baselines add beside OHP-RL's learner (components/learner.h), one resource
// each, made by the system that trains it: HACO's cost critic, SiLRI's imitation actor, its
// state-wise multiplier and its target actor. ../shared/notes/baselines.md specifies them.
#pragma once

#include <cstdint>

#include "components/learner.h"
#include "engine/learn/baseline_losses.h"

namespace ohprl {

/// HACO's twin cost critic Qc(s, a_n) with its Polyak target (cost_critic_update's).
struct CostCritic {
  OHPRL_RESOURCE(CostCritic);
  CostCritic(const LearnerConfig& config, RandomStream& init);
  [[nodiscard]] learn::Critic<float> view() const { return {ensemble, params, target}; }

  nn::Parameters<float> params, target;
  nn::CriticEnsemble<float> ensemble;
  nn::CriticEnsemble<float> target_layout;
  nn::Adam<float> optimizer;
  int blocks = 1;
  learn::LossWorkspace<float> workspace;
  nn::Matrix<float> noise, agent_action, cost;  // scratch: a', a_n, c per column
  std::int64_t updates = 0, skipped = 0;
  double loss = 0.0;
  double mean_cost = 0.0;  // of the last batch
};

/// SiLRI's imitation actor pi_E: a Gaussian with mean tanh(m(s)) and sigma(s) = min(exp(l(s)),
/// 2), fitted to D_p by log-likelihood (imitation_update's).
struct ImitationPolicy {
  OHPRL_RESOURCE(ImitationPolicy);
  ImitationPolicy(const LearnerConfig& config, RandomStream& init, double learning_rate);
  [[nodiscard]] learn::GaussianPolicy<float> view() const { return {mlp, params, actions, 2.0f}; }

  nn::Parameters<float> params;
  Eigen::Index actions = 0;
  nn::Mlp<float> mlp;
  nn::Adam<float> optimizer;
  learn::LossWorkspace<float> workspace;
  learn::Transitions<float> batch;  // scratch: its own draws from D_p
  std::uint64_t trained_at = 0;     // D_p's inserted() when it last trained
  std::int64_t steps = 0, skipped = 0;
  double loss = 0.0;
  learn::LossWorkspace<float> actor_workspace;  // scratch of the actor's pretraining
  std::int64_t actor_steps = 0;  // the actor's pretraining steps taken here (not checkpointed)
  double actor_loss = 0.0;       // the last of them
};

/// SiLRI's state-wise multiplier lambda(s) = softplus(h(s)), h's output layer zero at the start
/// (lambda = ln 2), with its own slow Adam (multiplier_update's).
struct Multiplier {
  OHPRL_RESOURCE(Multiplier);
  Multiplier(const LearnerConfig& config, RandomStream& init, double learning_rate);

  nn::Parameters<float> params;
  nn::Mlp<float> mlp;
  nn::Adam<float> optimizer;
  learn::LossWorkspace<float> workspace;
  nn::MlpTape<float> tape;
  nn::Matrix<float> expert_mean, expert_spread, actor_mean, slack, lambda;  // scratch, 1 x B rows
  std::int64_t skipped = 0;
  double loss = 0.0;
  double mean_lambda = 0.0;
  double mean_slack = 0.0;
  double mean_distance = 0.0;  // ||mu_E(s) - mu(s)||, the constraint's left side
};

/// A Polyak-averaged copy of the actor (SiLRI's critic backs up from it; target_actor_update's).
struct TargetActor {
  OHPRL_RESOURCE(TargetActor);
  explicit TargetActor(const LearnerConfig& config);
  [[nodiscard]] learn::Actor<float> view() const { return {policy, params}; }

  nn::Parameters<float> params;
  nn::TanhGaussianPolicy<float> policy;  // the actor's layout
};

}  // namespace ohprl
