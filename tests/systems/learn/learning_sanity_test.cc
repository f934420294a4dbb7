// The learner systems on small synthetic problems whose answers are known: SAC finds a bandit's
// optimum; the gate-guided loss pulls the policy toward a_p and away from a_w only where the
// gate is open; the gate closes on online states and fits sigma(A) on preference states.
#include <gtest/gtest.h>

#include <cmath>

#include "components/learner.h"
#include "components/replay.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"

namespace ohprl {
namespace {

Pipeline learner_pipeline(const std::string& systems, const std::string& find = "",
                          const std::string& replace = "") {
  std::string text =
      "run: {entities: 0, ticks: 1, seed: 5}\n"
      "systems:\n"
      "  - {name: setup, type: learner_setup, params: {observation_size: 1, action_size: 1,\n"
      "     hidden: [32, 32], seed: 3, actor_learning_rate: 0.001, critic_learning_rate: 0.001,\n"
      "     gate_learning_rate: 0.003, temperature_learning_rate: 0.001}}\n"
      "  - {name: buffers, type: replay_buffers, params: {observation_size: 1, action_size: 1,\n"
      "     online_capacity: 2000, preference_capacity: 2000}}\n" +
      systems;
  if (!find.empty()) text.replace(text.find(find), find.size(), replace);
  return load_pipeline_text(text, "learner-test.yaml", builtin_registry());
}

double mean_action(const World& world, float state) {
  const ActorNetwork& actor = world.resource<ActorNetwork>();
  nn::Matrix<float> obs(1, 1), action;
  obs(0, 0) = state;
  actor.policy.mean_action(actor.params, obs, action);
  return action(0, 0);
}

std::size_t block(const nn::Parameters<float>& params, const std::string& name) {
  for (std::size_t i = 0; i < params.blocks().size(); ++i) {
    if (params.blocks()[i].name == name) return i;
  }
  throw std::runtime_error("no block " + name);
}

TEST(LearningSanity, SacFindsTheOptimumOfAContinuousBandit) {
  const Pipeline p = learner_pipeline(
      "  - {name: sample, type: replay_sample, params: {batch_size: 64, batches: 1, "
      "online_fraction: 1.0}}\n"
      "  - {name: base, type: base_rl_update, params: {gamma: 0.9}}\n"
      "  - {name: actor_step, type: actor_step}\n");
  PipelineRun run(p, nullptr);
  // one state, terminal after one step, reward peaked at a = 0.4
  RandomStream rng(8);
  ReplayRing& online = run.world().resource<OnlineBuffer>().ring;
  const double s = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double a = rng.uniform(-1, 1);
    online.push(&s, &a, nullptr, 1.0 - 4.0 * (a - 0.4) * (a - 0.4), true, &s);
  }
  const double before = mean_action(run.world(), 0.0f);
  run.run(1500);
  EXPECT_NEAR(mean_action(run.world(), 0.0f), 0.4, 0.08) << "started at " << before;
  EXPECT_EQ(run.world().resource<ActorNetwork>().iterations, 1500);
  EXPECT_EQ(run.world().resource<CriticNetworks>().skipped +
                run.world().resource<ActorGradient>().skipped +
                run.world().resource<Temperature>().skipped,
            0);
}

// The actor trained by the base loss against a fixed critic (a learning rate of 1e-12) plus the
// gate-guided term, with the gate held open or closed, against the same training without the
// term: the term moves the policy only where the gate is open.
double train_actor(double gate_bias, double lambda) {
  const Pipeline p = learner_pipeline(
      "  - {name: sample, type: replay_sample, params: {batch_size: 32, batches: 1, "
      "online_fraction: 0.5}}\n"
      "  - {name: base, type: base_rl_update}\n"
      "  - {name: guided, type: gate_guided_actor_update, params: {lambda_pref: " +
          std::to_string(lambda) +
          "}}\n"
          "  - {name: actor_step, type: actor_step}\n",
      "critic_learning_rate: 0.001", "critic_learning_rate: 1.0e-12");
  PipelineRun run(p, nullptr);
  ReplayRing& online = run.world().resource<OnlineBuffer>().ring;
  ReplayRing& prefs = run.world().resource<PreferenceBuffer>().ring;
  const double s = 1.0, a = 0.0, a_p = 0.8, a_w = -0.8;
  for (int i = 0; i < 100; ++i) {
    online.push(&s, &a, nullptr, 0.0, false, &s);
    prefs.push(&s, &a_p, &a_w, 0.0, false, &s);
  }
  GateNetwork& gate = run.world().resource<GateNetwork>();
  gate.params.value(block(gate.params, "gate.output.bias"))(0, 0) = float(gate_bias);
  const CriticNetworks& net = run.world().resource<CriticNetworks>();
  const auto critic = net.params.values();
  run.run(300);
  for (std::size_t i = 0; i < critic.size(); ++i) {
    EXPECT_NEAR(net.params.values()[i], critic[i], 1e-6) << "the critic stays fixed";
  }
  return mean_action(run.world(), 1.0f);
}

TEST(LearningSanity, GateGuidedLossPullsTowardThePreferredActionOnlyWhereTheGateIsOpen) {
  const double without = train_actor(8.0, 0.0);
  const double open = train_actor(8.0, 1.0);     // beta ~ 1
  const double closed = train_actor(-8.0, 1.0);  // beta ~ 3e-4
  EXPECT_GT(open, 0.75) << "toward a_p = 0.8, away from a_w = -0.8 (without the term: " << without
                        << ")";
  EXPECT_GT(open, without + 0.1);
  EXPECT_NEAR(closed, without, 0.02) << "a closed gate leaves the base update in charge";
}

TEST(LearningSanity, GateClosesOnOnlineStatesAndFitsSigmaOfTheAdvantageOnPreferenceStates) {
  const Pipeline p = learner_pipeline(
      "  - {name: sample, type: replay_sample, params: {batch_size: 64, batches: 1, "
      "online_fraction: 0.5}}\n"
      "  - {name: online_gate, type: online_gate_update}\n"
      "  - {name: preference_gate, type: preference_gate_update}\n");
  PipelineRun run(p, nullptr);
  ActorNetwork& actor = run.world().resource<ActorNetwork>();
  const CriticNetworks& critic = run.world().resource<CriticNetworks>();
  GateNetwork& gate = run.world().resource<GateNetwork>();
  // a near-deterministic policy, so the target does not depend on the noise
  auto log_sigma = actor.params.value(block(actor.params, "actor.output.bias"));
  log_sigma(1, 0) = -30.0f;
  ReplayRing& online = run.world().resource<OnlineBuffer>().ring;
  ReplayRing& prefs = run.world().resource<PreferenceBuffer>().ring;
  const double s_online = -1.0, s_pref = 1.0, a = 0.0, a_p = 0.8, a_w = -0.8;
  for (int i = 0; i < 200; ++i) {
    online.push(&s_online, &a, nullptr, 0.0, false, &s_online);
    prefs.push(&s_pref, &a_p, &a_w, 0.0, false, &s_pref);
  }
  run.run(1500);

  auto beta = [&](float state) {
    nn::Matrix<float> obs(1, 1);
    obs(0, 0) = state;
    nn::GateTape<float> tape;
    gate.gate.forward(gate.params, obs, tape);
    return double(tape.beta(0, 0));
  };
  // the target, from the same fixed critic and policy
  learn::Transitions<float> one;
  one.obs = nn::Matrix<float>::Constant(1, 1, 1.0f);
  one.action = nn::Matrix<float>::Constant(1, 1, 0.8f);
  nn::Matrix<float> target;
  nn::Buffer<float> unused(gate.params.size(), 0.0f);
  const nn::Matrix<float> no_noise = nn::Matrix<float>::Zero(1, 1);
  (void)learn::preference_gate_loss(gate.view(), actor.view(), critic.view(), one, no_noise, unused,
                                    &target);
  EXPECT_LT(beta(-1.0f), 0.05);
  EXPECT_NEAR(beta(1.0f), target(0, 0), 0.05);
  EXPECT_GT(target(0, 0), 0.0);
  EXPECT_LT(target(0, 0), 1.0);
  EXPECT_NEAR(gate.beta_target, target(0, 0), 1e-3);
}

}  // namespace
}  // namespace ohprl
