// The learner's state, one resource per job so that the scheduler can run update modules side by
// side when their data is disjoint: the critic ensemble with its targets, the actor, the actor's
// gradient of this iteration (summed by the modules that add a term, applied by actor_step), the
// gate, the temperature. Each holds its optimiser, the scratch its losses reuse and what its last
// update measured; learner_setup creates them all from one LearnerConfig.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/data_registry.h"
#include "engine/learn/ohp_losses.h"
#include "engine/nn/adam.h"
#include "engine/nn/critic.h"
#include "engine/nn/gate.h"
#include "engine/nn/policy.h"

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
  double gradient_clip_norm = 0.0;  // every network's Adam (SiLRI: 40); 0: none
  std::string precision = "fp32";   // of the networks' matrix products: fp32 or bf16 (gemm.h)
  std::uint64_t seed = 0;           // network initialisation
  std::int64_t batch_blocks = 2;    // column blocks of a batch, each a parallel job
};

/// The precision of the learner's networks' matrix products (the acting copy's stay fp32).
[[nodiscard]] nn::Precision learner_precision(const LearnerConfig& config);

/// Adam's settings for one of the learner's networks: its step size and the learner's clipping.
[[nodiscard]] nn::Adam<float>::Settings adam_settings(const LearnerConfig& config,
                                                      double learning_rate);

/// The critic ensemble Q, its Polyak-averaged target and its optimiser (base_rl_update's).
struct CriticNetworks {
  OHPRL_RESOURCE(CriticNetworks);
  CriticNetworks(const LearnerConfig& config, RandomStream& init);
  [[nodiscard]] learn::Critic<float> view() const { return {ensemble, params, target}; }

  nn::Parameters<float> params, target;  // before the networks that index into them
  nn::CriticEnsemble<float> ensemble;
  nn::CriticEnsemble<float> target_layout;  // gives `target` the ensemble's layout
  nn::Adam<float> optimizer;
  int blocks = 1;                               // column blocks of a batch (LearnerConfig)
  learn::LossWorkspace<float> workspace;        // scratch of the critic loss
  learn::LossWorkspace<float> extra_workspace;  // scratch of a baseline's added critic term
  nn::Matrix<float> noise, mask;                // scratch: the next actions' noise, a term's rows
  std::int64_t updates = 0;                     // critic steps taken
  std::int64_t skipped = 0;                     // steps refused: a non-finite loss or gradient
  double loss = 0.0;                            // the last step's
};

/// The actor pi and its optimiser. Only actor_step changes its parameters.
struct ActorNetwork {
  OHPRL_RESOURCE(ActorNetwork);
  ActorNetwork(const LearnerConfig& config, RandomStream& init);
  [[nodiscard]] learn::Actor<float> view() const { return {policy, params}; }

  LearnerConfig config;  // what the learner was made with (the baselines' networks take it)
  nn::Parameters<float> params;
  nn::TanhGaussianPolicy<float> policy;
  nn::Adam<float> optimizer;
  std::int64_t iterations = 0;  // learner iterations completed (actor_step's count)
};

/// The actor's gradient of this learner iteration, kept apart from the actor: each module that
/// adds a term to the actor's loss (base_rl_update: alpha log pi - Q; gate_guided_actor_update:
/// lambda_pref times the gated preference term) adds its gradient here, and actor_step applies
/// the sum in one Adam step and clears it. base_rl_update's term stays a kept sample (its
/// d loss / d a on the last batch): the guided term adds to it on the same states and the
/// preference gate reads its actions' values, so actor_step runs one backward for both terms.
/// The schedule orders them: every writer of this resource runs before actor_step, which writes
/// the actor.
struct ActorGradient {
  OHPRL_RESOURCE(ActorGradient);
  ActorGradient(std::size_t size, int blocks);

  enum class State : std::uint8_t {
    empty,    // nothing added this iteration (actor_step then does nothing)
    ready,    // at least one term added; actor_step takes the step
    refused,  // a term was not finite: this iteration takes no actor step
  };
  nn::Buffer<float> values;  // d loss / d actor parameters, in the actor's layout
  State state = State::empty;
  std::uint64_t tick = 0;   // the learner tick its terms were added at
  int blocks = 1;           // column blocks of a batch (LearnerConfig)
  nn::Buffer<float> saved;  // scratch: the sum before a term, restored when that term fails
  // base_rl_update's actor sample on the last batch, its tapes in actor_workspace: the terms on
  // those states add to its d loss / d a, and actor_step runs the one backward (KeptSample)
  learn::KeptSample<float> kept;
  std::int64_t kept_critic_updates = 0;  // CriticNetworks::updates then (its q_mean's critics)
  nn::Matrix<float> kept_saved;          // scratch: its d loss / d a before a term
  learn::LossWorkspace<float> actor_workspace;  // the kept tapes: nothing else may use it
  // whether `kept` is base's sample of this tick on a batch of `columns` (for the later terms):
  // a kept sample is always of `tick`'s terms, since actor_step spends it
  [[nodiscard]] bool kept_on(std::uint64_t at_tick, Eigen::Index columns) const {
    return kept.kept() && tick == at_tick && kept.action.cols() == columns;
  }
  learn::LossWorkspace<float> term_workspace;   // scratch of every other term's loss
  nn::Matrix<float> actor_noise, guided_noise;  // scratch: each term's reparameterisation noise
  std::int64_t skipped = 0;                     // terms refused
  // what the last terms measured
  double actor_loss = 0.0;
  double preference_actor_loss = 0.0;
  double entropy = 0.0;
};

/// The preference gate beta(s), trained by the online and the preference gate updates.
struct GateNetwork {
  OHPRL_RESOURCE(GateNetwork);
  GateNetwork(const LearnerConfig& config, RandomStream& init);
  [[nodiscard]] learn::GateNet<float> view() const { return {gate, params}; }

  nn::Parameters<float> params;
  nn::Gate<float> gate;
  nn::Adam<float> optimizer;
  int blocks = 1;  // column blocks of a batch (LearnerConfig)
  learn::LossWorkspace<float> online_workspace, preference_workspace;  // scratch of the losses
  nn::Matrix<float> noise, target;  // scratch: noise, the preference targets
  std::int64_t skipped = 0;
  // what the last updates measured
  double online_loss = 0.0;
  double preference_loss = 0.0;
  double beta_online = 0.0;      // mean gate on online states
  double beta_preference = 0.0;  // mean gate on preference states
  double beta_target = 0.0;      // mean preference-gate target
};

/// SAC's temperature alpha = softplus(rho), tuned toward a target entropy.
struct Temperature {
  OHPRL_RESOURCE(Temperature);
  explicit Temperature(const LearnerConfig& config);
  [[nodiscard]] float alpha() const {
    const float rho = param.values()[0];
    return std::log1p(std::exp(-std::abs(rho))) + std::max(rho, 0.0f);
  }

  nn::Parameters<float> param;  // one value: rho
  nn::Adam<float> optimizer;
  std::int64_t skipped = 0;
};

/// What the learner's last iteration measured, gathered from its resources (for learner.csv).
struct LearnerStats {
  double critic_loss = 0.0;
  double actor_loss = 0.0;
  double preference_actor_loss = 0.0;
  double online_gate_loss = 0.0;
  double preference_gate_loss = 0.0;
  double temperature = 0.0;
  double entropy = 0.0;
  double beta_online = 0.0;
  double beta_preference = 0.0;
  double beta_target = 0.0;
  // the gate's beta and its target on the last batch's D_p rows by where they came from: a
  // demonstration, then the correction kinds (TakeoverKind's order: clean, wrong, unneeded,
  // novice, late); NaN where the batch had no such row
  static constexpr std::size_t kSources = 6;
  std::array<double, kSources> beta_by_source{};
  std::array<double, kSources> target_by_source{};
  /// learner.csv's names of the sources, in that order.
  static constexpr std::array<const char*, kSources> kSourceNames = {"demo",     "clean",  "wrong",
                                                                     "unneeded", "novice", "late"};
  // a baseline's own terms (learner_log's `terms`; NaN for the methods without them): SiLRI's
  // mean multiplier lambda, constraint slack and distance ||mu_E - mu|| on the last batch;
  // PVP*'s mean Q(s, a_p) and Q(s, a_w) on the last batch's online takeover onsets (the rows its
  // labels pull toward +-bound); HACO's mean cost of the batch and its cost critic's loss
  static constexpr std::size_t kTerms = 7;
  std::array<double, kTerms> terms{};
  static constexpr std::array<const char*, kTerms> kTermNames = {
      "silri_lambda",     "silri_slack", "silri_distance",       "pvp_onset_q_preferred",
      "pvp_onset_q_weak", "haco_cost",   "haco_cost_critic_loss"};

  // every field in the order above (learner.csv's columns), for the files that store them all
  static constexpr std::size_t kScalars = 10;
  static constexpr std::size_t kWithSources = kScalars + 2 * kSources;  // files before the terms
  static constexpr std::size_t kCount = kWithSources + kTerms;
  [[nodiscard]] std::array<double, kCount> values() const {
    std::array<double, kCount> v = {
        critic_loss, actor_loss, preference_actor_loss, online_gate_loss, preference_gate_loss,
        temperature, entropy,    beta_online,           beta_preference,  beta_target};
    for (std::size_t i = 0; i < kSources; ++i) {
      v[kScalars + i] = beta_by_source[i];
      v[kScalars + kSources + i] = target_by_source[i];
    }
    for (std::size_t i = 0; i < kTerms; ++i) v[kWithSources + i] = terms[i];
    return v;
  }
  /// From `count` values: kCount, or the first kScalars or kWithSources of older files (the
  /// rest NaN).
  [[nodiscard]] static LearnerStats from_values(const double* v, std::size_t count = kCount) {
    LearnerStats s{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], {}, {}, {}};
    for (std::size_t i = 0; i < kSources; ++i) {
      const bool has = count >= kWithSources;
      s.beta_by_source[i] = has ? v[kScalars + i] : std::nan("");
      s.target_by_source[i] = has ? v[kScalars + kSources + i] : std::nan("");
    }
    for (std::size_t i = 0; i < kTerms; ++i) {
      s.terms[i] = count >= kCount ? v[kWithSources + i] : std::nan("");
    }
    return s;
  }
};

/// learner_log's rows: the statistics every `period` learner iterations.
struct LearnerRow {
  std::uint64_t step = 0;       // environment steps run when it was taken
  std::int64_t iterations = 0;  // learner iterations completed
  LearnerStats stats;
};
struct LearnerLog {
  OHPRL_RESOURCE(LearnerLog);
  std::vector<LearnerRow> rows;
};

/// The actor's parameters as last published to the acting pipeline, and its shape: all the
/// acting side reads of the learner (the two may run on different threads; training_run.h).
struct PolicySnapshot {
  OHPRL_RESOURCE(PolicySnapshot);
  LearnerConfig config;
  nn::Buffer<float> actor_values;  // the initial network's until the first publication
  std::int64_t version = 0;        // learner iterations at publication; 0: never published
};

/// The snapshot of an actor that has not been trained: its initial parameters, version 0.
[[nodiscard]] PolicySnapshot initial_snapshot(const LearnerConfig& config,
                                              const ActorNetwork& actor);

/// The acting side's copy of the actor: its own parameters (refreshed from PolicySnapshot when a
/// new version is published) and scratch for batch-1 inference, so acting never touches the
/// learner's networks.
struct ActingPolicy {
  OHPRL_RESOURCE(ActingPolicy);
  explicit ActingPolicy(const LearnerConfig& config);
  /// The policy's action for one observation into learned[0 .. actions): its mean ("mean"),
  /// the mean plus sigma noise clamped inside (-1, 1) ("fixed_sigma", SiLRI's), or a sample
  /// ("sample"). Noise comes from `rng`, which "mean" leaves untouched.
  void act(const std::vector<double>& observation, const std::string& mode, double sigma,
           RandomStream rng, double* learned, int size);
  nn::Parameters<float> params;
  nn::TanhGaussianPolicy<float> policy;
  nn::PolicySample<float> sample;
  nn::MlpTape<float> tape;
  nn::Matrix<float> obs, noise, action;
  std::int64_t version = 0;  // the snapshot version in params; 0: the initial network
};

}  // namespace ohprl
