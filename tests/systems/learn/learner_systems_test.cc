// Every learner system alone, on hand-filled resources (the harness holds only what the system
// declares): what each writes is checked against the same math done here, and each module's
// distinguishing effect on a problem whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "components/arm.h"
#include "components/baselines.h"
#include "components/learner.h"
#include "components/operator.h"
#include "components/replay.h"
#include "engine/learn/noise.h"
#include "engine/testing/system_harness.h"
#include "systems/learn/actor_step.h"
#include "systems/learn/base_rl_update.h"
#include "systems/learn/demonstrations.h"
#include "systems/learn/gate_guided_actor_update.h"
#include "systems/learn/learner_log.h"
#include "systems/learn/learner_setup.h"
#include "systems/learn/online_gate_update.h"
#include "systems/learn/policy_publish.h"
#include "systems/learn/preference_gate_update.h"
#include "systems/learn/replay_buffers.h"

namespace ohprl::testing {
namespace {

constexpr int kObs = 2, kAct = 1, kBatch = 16;

LearnerConfig small_config() {
  LearnerConfig c;
  c.observation_size = kObs;
  c.action_size = kAct;
  c.hidden = {8, 8};
  c.batch_blocks = 1;
  c.seed = 5;
  c.gate_learning_rate = 3e-3;
  return c;
}

// the learner's resources as learner_setup makes them, and a batch: half online states near
// (-1, 0), half preference states at (1, 0) with a_p = 0.8 and a_w = -0.8
void learner_resources(World& w, const LearnerConfig& c = small_config()) {
  RandomStream init(c.seed);
  const ActorNetwork& actor = w.emplace_resource<ActorNetwork>(c, init);
  w.emplace_resource<CriticNetworks>(c, init);
  w.emplace_resource<GateNetwork>(c, init);
  w.emplace_resource<Temperature>(c);
  w.emplace_resource<ActorGradient>(actor.params.size(), 1);
  w.emplace_resource<PolicySnapshot>(initial_snapshot(c, actor));
  LearnerBatch& b = w.emplace_resource<LearnerBatch>();
  learn::Transitions<float> t;
  t.obs.resize(kObs, kBatch);
  t.next_obs.resize(kObs, kBatch);
  t.action.resize(kAct, kBatch);
  t.weak_action.resize(kAct, kBatch);
  t.reward.resize(1, kBatch);
  t.done.resize(1, kBatch);
  for (int i = 0; i < kBatch; ++i) {
    const bool preference = i >= kBatch / 2;
    t.obs.col(i) << (preference ? 1.0f : -1.0f),
        preference ? 0.0f : 0.1f * static_cast<float>(i % 3);
    t.next_obs.col(i) = t.obs.col(i);
    t.action(0, i) = preference ? 0.8f : 0.1f * static_cast<float>(i % 5) - 0.2f;
    t.weak_action(0, i) = preference ? -0.8f : 0.0f;
    t.reward(0, i) = preference ? 1.0f : 0.0f;
    t.done(0, i) = i % 4 == 0 ? 1.0f : 0.0f;
  }
  b.batches = {t, t};
  b.online = kBatch / 2;
  b.preference = kBatch / 2;
  t.slice(0, kBatch / 2, b.online_part);
  t.slice(kBatch / 2, kBatch / 2, b.preference_part);
}

RandomStream stream(const SystemHarness& h, const std::string& name, std::uint64_t tick,
                    std::uint64_t index) {
  return RandomStream::derive(const_cast<SystemHarness&>(h).world().seed(), stable_hash(name),
                              ~Entity{0}, tick, index);
}

double mean_beta(const GateNetwork& gate, float state) {
  nn::Matrix<float> obs(kObs, 1);
  obs << state, 0.0f;
  nn::GateTape<float> tape;
  gate.gate.forward(gate.params, obs, tape);
  return tape.beta(0, 0);
}

double mean_action(const ActorNetwork& actor, float state) {
  nn::Matrix<float> obs(kObs, 1), action;
  obs << state, 0.0f;
  actor.policy.mean_action(actor.params, obs, action);
  return action(0, 0);
}

std::size_t block(const nn::Parameters<float>& params, const std::string& name) {
  for (std::size_t i = 0; i < params.blocks().size(); ++i) {
    if (params.blocks()[i].name == name) return i;
  }
  throw std::runtime_error("no block " + name);
}

TEST(LearnerSetup, CreatesEveryResourceSizedFromThePipelineAndSeeded) {
  LearnerSetup::Params p;
  p.config = small_config();
  p.config.observation_size = 0;  // from the layout
  p.config.action_size = 0;       // from the arbiter
  const auto make = [&](std::uint64_t seed) {
    p.config.seed = seed;
    return std::make_unique<SystemHarness>(
        std::make_shared<const LearnerSetup>(p), 0, 0, "learner", [](World& w) {
          ObservationLayout& l = w.emplace_resource<ObservationLayout>();
          l.size = 5;
          ActionScale& s = w.emplace_resource<ActionScale>();
          s.learned = {true, true, true, false, false, false, false};
        });
  };
  auto a = make(5), b = make(5), c = make(6);
  const ActorNetwork& actor = a->resource<ActorNetwork>();
  EXPECT_EQ(actor.policy.observations(), 5);
  EXPECT_EQ(actor.policy.actions(), 3);
  EXPECT_EQ(a->resource<CriticNetworks>().ensemble.size(), 2);
  EXPECT_EQ(a->resource<CriticNetworks>().target.values(),
            a->resource<CriticNetworks>().params.values());
  EXPECT_EQ(a->resource<ActorGradient>().values.size(), actor.params.size());
  EXPECT_EQ(a->resource<ActorGradient>().state, ActorGradient::State::empty);
  EXPECT_NEAR(a->resource<Temperature>().alpha(), 0.01, 1e-7);
  EXPECT_EQ(a->resource<PolicySnapshot>().version, 0);
  EXPECT_EQ(a->resource<PolicySnapshot>().actor_values, actor.params.values());
  EXPECT_EQ(actor.params.values(), b->resource<ActorNetwork>().params.values()) << "same seed";
  EXPECT_NE(actor.params.values(), c->resource<ActorNetwork>().params.values()) << "other seed";
  EXPECT_NE(a->resource<GateNetwork>().params.values(), c->resource<GateNetwork>().params.values());
  a->run(3);  // nothing per tick
  EXPECT_EQ(a->resource<ActorNetwork>().params.values(),
            b->resource<ActorNetwork>().params.values());
}

TEST(BaseRlUpdate, StepsTheCriticsPolyaksTheirTargetsAndAddsTheActorsTermWithoutSteppingIt) {
  BaseRlUpdate::Params p;
  p.tau = 0.1;
  SystemHarness h(std::make_shared<const BaseRlUpdate>(p), 0, 3, "base",
                  [](World& w) { learner_resources(w); });
  const CriticNetworks& critic = h.resource<CriticNetworks>();
  const nn::Buffer<float> critic0 = critic.params.values(), target0 = critic.target.values();
  const nn::Buffer<float> actor0 = h.resource<ActorNetwork>().params.values();
  const float rho0 = h.resource<Temperature>().param.values()[0];
  h.run();
  EXPECT_EQ(critic.updates, 2);  // one step per batch
  EXPECT_NE(critic.params.values(), critic0);
  // the target after two Polyak steps toward the critic after each of its two steps can only
  // be checked up to the unknown intermediate critic; one batch pins it exactly
  EXPECT_NE(critic.target.values(), target0);
  EXPECT_EQ(h.resource<ActorNetwork>().params.values(), actor0) << "actor_step takes the step";
  const ActorGradient& g = h.resource<ActorGradient>();
  ASSERT_EQ(g.state, ActorGradient::State::ready);
  // the term is exactly the actor loss's gradient on the last batch, against the stepped critic
  nn::Matrix<float> noise;
  learn::fill_normal(stream(h, "base", 0, 1u << 20), kAct, kBatch, noise);
  nn::Buffer<float> expected(g.values.size(), 0.0f);
  const float alpha = float(std::log1p(std::exp(-std::abs(rho0))) + std::max(rho0, 0.0f));
  float entropy = 0;
  (void)learn::actor_loss(h.resource<ActorNetwork>().view(), critic.view(),
                          h.resource<LearnerBatch>().batches.back().obs, alpha, noise, expected,
                          &entropy);
  // kept for the guided term: nothing is differentiated until actor_step's one backward
  for (float v : g.values) ASSERT_EQ(v, 0.0f);
  ASSERT_TRUE(g.kept.kept());
  EXPECT_EQ(g.tick, 0u);
  EXPECT_EQ(g.kept_critic_updates, 2);
  ActorGradient& kept = h.resource<ActorGradient>();
  nn::Buffer<float> differentiated(g.values.size(), 0.0f);
  learn::backward_kept(h.resource<ActorNetwork>().view(), kept.kept, differentiated,
                       {&kept.actor_workspace, nullptr, kept.blocks});
  EXPECT_EQ(differentiated, expected);
  EXPECT_FLOAT_EQ(static_cast<float>(g.entropy), entropy);
  // the temperature moved toward the target entropy (-0.5 per dimension here)
  const float rho1 = h.resource<Temperature>().param.values()[0];
  if (entropy > -0.5f) {
    EXPECT_LT(rho1, rho0);
  } else {
    EXPECT_GT(rho1, rho0);
  }
}

TEST(BaseRlUpdate, OneBatchPinsThePolyakTargetExactly) {
  BaseRlUpdate::Params p;
  p.tau = 0.25;
  SystemHarness h(std::make_shared<const BaseRlUpdate>(p), 0, 3, "base", [](World& w) {
    learner_resources(w);
    w.resource<LearnerBatch>().batches.resize(1);
  });
  const nn::Buffer<float> target0 = h.resource<CriticNetworks>().target.values();
  h.run();
  const CriticNetworks& c = h.resource<CriticNetworks>();
  for (std::size_t i = 0; i < target0.size(); ++i) {
    ASSERT_FLOAT_EQ(c.target.values()[i], 0.75f * target0[i] + 0.25f * c.params.values()[i]) << i;
  }
}

TEST(OnlineGateUpdate, PullsTheGateTowardZeroOnOnlineStatesOnly) {
  SystemHarness h(std::make_shared<const OnlineGateUpdate>(NoParams{}), 0, 0, "online_gate",
                  [](World& w) { learner_resources(w); });
  GateNetwork& gate = h.resource<GateNetwork>();
  gate.params.value(block(gate.params, "gate.output.bias"))(0, 0) = 2.0f;  // open everywhere
  const double before = mean_beta(gate, -1.0f);
  h.run(200);
  const double after = mean_beta(gate, -1.0f);
  EXPECT_GT(before, 0.8);
  EXPECT_LT(after, 0.2) << "from " << before;
  EXPECT_NEAR(gate.beta_online, after, 0.05);
  EXPECT_EQ(gate.skipped, 0);
}

TEST(PreferenceGateUpdate, FitsTheGateToSigmaOfTheAdvantageComputedByHandForAFixedCritic) {
  SystemHarness h(std::make_shared<const PreferenceGateUpdate>(PreferenceGateUpdate::Params{}), 0,
                  0, "preference_gate", [](World& w) { learner_resources(w); });
  ActorNetwork& actor = h.resource<ActorNetwork>();
  // a near-deterministic policy, so the target does not depend on the sampled noise
  actor.params.value(block(actor.params, "actor.output.bias"))(1, 0) = -30.0f;
  // by hand: sigma(mean_i Q_i(s, a_p) - mean_i Q_i(s, tanh(mu(s)))) at s = (1, 0)
  const CriticNetworks& critic = h.resource<CriticNetworks>();
  nn::Matrix<float> s(kObs, 1), a_p(kAct, 1), a_pi;
  s << 1.0f, 0.0f;
  a_p << 0.8f;
  actor.policy.mean_action(actor.params, s, a_pi);
  nn::CriticTapes<float> preferred, proposed;
  critic.ensemble.forward(critic.params, s, a_p, preferred);
  critic.ensemble.forward(critic.params, s, a_pi, proposed);
  const double advantage = preferred.q.col(0).mean() - proposed.q.col(0).mean();
  const double target = 1.0 / (1.0 + std::exp(-advantage));
  const nn::Buffer<float> critic_before = critic.params.values();
  h.run(600);
  const GateNetwork& gate = h.resource<GateNetwork>();
  EXPECT_NEAR(mean_beta(gate, 1.0f), target, 0.02) << "target " << target;
  EXPECT_NEAR(gate.beta_target, target, 2e-3);
  EXPECT_EQ(critic.params.values(), critic_before) << "the critic is only read";
}

// the term's gradient with the gate at `bias`, and beta there
struct GuidedTerm {
  nn::Buffer<float> gradient;
  double beta = 0;
  double mean_before = 0, mean_after = 0;  // the policy's mean at s = (1, 0), before and after
};

GuidedTerm guided_term(float bias) {
  GateGuidedActorUpdate::Params p;
  p.lambda_pref = 1.0;
  SystemHarness h(std::make_shared<const GateGuidedActorUpdate>(p), 0, 0, "guided",
                  [](World& w) { learner_resources(w); });
  GateNetwork& gate = h.resource<GateNetwork>();
  auto weights = gate.params.value(block(gate.params, "gate.output.weight"));
  weights.setZero();  // beta the same on every state: sigmoid(bias)
  gate.params.value(block(gate.params, "gate.output.bias"))(0, 0) = bias;
  ActorNetwork& actor = h.resource<ActorNetwork>();
  actor.params.value(block(actor.params, "actor.output.bias"))(1, 0) = -30.0f;  // a~ = mean
  GuidedTerm out;
  out.beta = mean_beta(gate, 1.0f);
  out.mean_before = mean_action(actor, 1.0f);
  h.run();
  EXPECT_EQ(h.resource<ActorGradient>().state, ActorGradient::State::ready);
  out.gradient = h.resource<ActorGradient>().values;
  for (std::size_t i = 0; i < actor.params.size(); ++i) {
    actor.params.values()[i] -= 0.05f * out.gradient[i];  // a plain gradient step
  }
  out.mean_after = mean_action(actor, 1.0f);
  return out;
}

TEST(GateGuidedActorUpdate, MovesTheMeanTowardThePreferredActionInProportionToBeta) {
  const GuidedTerm open = guided_term(4.0f), half = guided_term(0.0f), shut = guided_term(-12.0f);
  // toward a_p = 0.8 and away from a_w = -0.8
  EXPECT_GT(open.mean_after, open.mean_before);
  EXPECT_GT(half.mean_after, half.mean_before);
  // the term is linear in the (detached) gate: its gradient scales with beta
  double open_norm = 0, half_norm = 0, shut_norm = 0, dot = 0;
  for (std::size_t i = 0; i < open.gradient.size(); ++i) {
    open_norm += open.gradient[i] * open.gradient[i];
    half_norm += half.gradient[i] * half.gradient[i];
    shut_norm += shut.gradient[i] * shut.gradient[i];
    dot += open.gradient[i] * half.gradient[i];
  }
  EXPECT_NEAR(std::sqrt(open_norm / half_norm), open.beta / half.beta, 1e-3);
  EXPECT_NEAR(dot / std::sqrt(open_norm * half_norm), 1.0, 1e-5) << "the same direction";
  EXPECT_LT(std::sqrt(shut_norm), 1e-4 * std::sqrt(open_norm)) << "a closed gate adds nothing";
}

// base_rl_update's kept sample on the batch, as it leaves it for the terms after it: tick 0,
// d loss / d a by the actor loss
void keep_base_sample(SystemHarness& h) {
  ActorGradient& g = h.resource<ActorGradient>();
  const LearnerBatch& batch = h.resource<LearnerBatch>();
  nn::Matrix<float> noise;
  learn::fill_normal(stream(h, "base", 0, 1u << 20), kAct, kBatch, noise);
  (void)learn::actor_loss_kept(h.resource<ActorNetwork>().view(),
                               h.resource<CriticNetworks>().view(), batch.batches.back().obs, 0.1f,
                               noise, g.kept, static_cast<float*>(nullptr),
                               {&g.actor_workspace, nullptr, g.blocks});
  g.kept_critic_updates = h.resource<CriticNetworks>().updates;
  g.tick = 0;
  g.state = ActorGradient::State::ready;
}

TEST(GateGuidedActorUpdate, OnBasesKeptSampleAddsItsActionGradientOnThePreferenceColumnsOnly) {
  for (const double fixed_beta : {-1.0, 0.3}) {  // the gate's beta; Fixed-beta's
    GateGuidedActorUpdate::Params p;
    p.lambda_pref = 2.0;
    p.fixed_beta = fixed_beta;
    SystemHarness h(std::make_shared<const GateGuidedActorUpdate>(p), 0, 0, "guided",
                    [](World& w) { learner_resources(w); });
    keep_base_sample(h);
    const ActorGradient& g = h.resource<ActorGradient>();
    const nn::Matrix<float> before = g.kept.d_action;
    h.run();
    ASSERT_TRUE(g.kept.kept()) << "left for actor_step";
    EXPECT_EQ(g.skipped, 0);
    for (float v : g.values) ASSERT_EQ(v, 0.0f) << "the backward is actor_step's";
    // by hand: lambda / P beta(s) (unit(a - a_p) - unit(a - a_w)) on preference column j
    const LearnerBatch& batch = h.resource<LearnerBatch>();
    const Eigen::Index online = batch.online;
    nn::GateTape<float> tape;
    const GateNetwork& gate = h.resource<GateNetwork>();
    gate.gate.forward(gate.params, batch.preference_part.obs, tape);
    const auto prefs = static_cast<float>(batch.preference);
    double guided = 0;
    for (Eigen::Index c = 0; c < kBatch; ++c) {
      if (c < online) {
        ASSERT_EQ(g.kept.d_action(0, c), before(0, c)) << "online column " << c;
        continue;
      }
      const Eigen::Index j = c - online;
      const float a = g.kept.action(0, c);
      const float to_p = a - batch.preference_part.action(0, j);
      const float to_w = a - batch.preference_part.weak_action(0, j);
      const float beta = fixed_beta < 0 ? tape.beta(0, j) : float(fixed_beta);
      const float weight = 2.0f / prefs * beta;
      const float by_hand = weight * (to_p / std::sqrt(to_p * to_p + 1e-12f) -
                                      to_w / std::sqrt(to_w * to_w + 1e-12f));
      EXPECT_NEAR(g.kept.d_action(0, c) - before(0, c), by_hand, 1e-5f) << c;
      guided += weight * (std::abs(to_p) - std::abs(to_w));
    }
    EXPECT_NEAR(g.preference_actor_loss, guided, 1e-5);
  }
}

TEST(GateGuidedActorUpdate, ASampleKeptAtAnotherTickOrOnAnotherBatchIsNotUsed) {
  for (const bool other_tick : {true, false}) {
    SystemHarness h(std::make_shared<const GateGuidedActorUpdate>(GateGuidedActorUpdate::Params{}),
                    0, 0, "guided", [](World& w) { learner_resources(w); });
    keep_base_sample(h);
    ActorGradient& g = h.resource<ActorGradient>();
    const nn::Matrix<float> before = g.kept.d_action;
    if (other_tick) {
      // a sample left from tick 7 means nobody ran actor_step: an error, and the sample untouched
      g.tick = 7;
      EXPECT_THROW(h.run(), std::exception);
      EXPECT_TRUE((g.kept.d_action.array() == before.array()).all());
      continue;
    }
    g.kept.action.conservativeResize(Eigen::NoChange, kBatch - 1);  // a batch of 15
    h.run();
    EXPECT_TRUE((g.kept.d_action.array() == before.array()).all()) << other_tick;
    double norm = 0;
    for (float v : g.values) norm += double(v) * v;
    EXPECT_GT(norm, 0.0) << "its own sample, differentiated here";
  }
}

TEST(PreferenceGateUpdate, ASampleKeptAtAnotherTickIsNotRead) {
  const auto target_with_sample_tick = [](std::uint64_t tick) {
    SystemHarness h(std::make_shared<const PreferenceGateUpdate>(PreferenceGateUpdate::Params{}), 0,
                    0, "preference_gate", [](World& w) { learner_resources(w); });
    keep_base_sample(h);
    ActorGradient& g = h.resource<ActorGradient>();
    g.kept.q_mean.setConstant(-3.0f);  // a value the critics would not give
    g.tick = tick;
    h.run();
    return h.resource<GateNetwork>().target;
  };
  const nn::Matrix<float> read = target_with_sample_tick(0), stale = target_with_sample_tick(7);
  for (Eigen::Index j = 0; j < read.cols(); ++j) {
    EXPECT_GT(std::abs(stale(0, j) - read(0, j)), 1e-3) << "its own sample, not tick 7's";
  }
}

TEST(GateGuidedActorUpdate, ANonFiniteTermOnTheKeptSampleLeavesBasesTermAsItWas) {
  SystemHarness h(std::make_shared<const GateGuidedActorUpdate>(GateGuidedActorUpdate::Params{}), 0,
                  0, "guided", [](World& w) {
                    learner_resources(w);
                    w.resource<LearnerBatch>().preference_part.weak_action(0, 3) = NAN;
                  });
  keep_base_sample(h);
  const ActorGradient& g = h.resource<ActorGradient>();
  const nn::Matrix<float> before = g.kept.d_action;
  h.run();
  EXPECT_EQ(g.skipped, 1);
  EXPECT_EQ(g.state, ActorGradient::State::ready) << "the step goes on with base's term";
  EXPECT_TRUE((g.kept.d_action.array() == before.array()).all());
  EXPECT_TRUE(nn::all_finite(g.kept.d_action));
}

TEST(PreferenceGateUpdate, ReadsTheKeptSamplesValueWhileTheCriticsHaveNotSteppedSinceIt) {
  const auto target_after_one_step = [](bool critics_stepped) {
    SystemHarness h(std::make_shared<const PreferenceGateUpdate>(PreferenceGateUpdate::Params{}), 0,
                    0, "preference_gate", [](World& w) { learner_resources(w); });
    keep_base_sample(h);
    ActorGradient& g = h.resource<ActorGradient>();
    // values the critics would not give, one per column, so the offset of D_p shows
    for (Eigen::Index c = 0; c < kBatch; ++c) {
      g.kept.q_mean(0, c) = -4.0f + 2.0f * float(c) / float(kBatch - 1);
    }
    if (critics_stepped) g.kept_critic_updates = 7;
    h.run();
    return h.resource<GateNetwork>().target;
  };
  const nn::Matrix<float> on_kept = target_after_one_step(false);
  const nn::Matrix<float> own = target_after_one_step(true);
  // by hand: sigma(mean_i Q_i(s, a_p) - q_mean(online + j)) on preference state j
  SystemHarness h(std::make_shared<const PreferenceGateUpdate>(PreferenceGateUpdate::Params{}), 0,
                  0, "preference_gate", [](World& w) { learner_resources(w); });
  const CriticNetworks& critic = h.resource<CriticNetworks>();
  const LearnerBatch& batch = h.resource<LearnerBatch>();
  nn::CriticTapes<float> preferred;
  critic.ensemble.forward(critic.params, batch.preference_part.obs, batch.preference_part.action,
                          preferred);
  ASSERT_EQ(on_kept.cols(), batch.preference);
  for (Eigen::Index j = 0; j < on_kept.cols(); ++j) {
    const double kept_value = -4.0 + 2.0 * double(batch.online + j) / double(kBatch - 1);
    const double advantage = preferred.q.col(j).mean() - kept_value;
    EXPECT_NEAR(on_kept(0, j), 1.0 / (1.0 + std::exp(-advantage)), 1e-5) << j;
    EXPECT_GT(std::abs(own(0, j) - on_kept(0, j)), 1e-3) << "its own sample once they stepped";
  }
}

TEST(ActorStep, AppliesTheSummedGradientInOneAdamStepAndClearsIt) {
  SystemHarness h(std::make_shared<const ActorStep>(NoParams{}), 0, 0, "actor_step",
                  [](World& w) { learner_resources(w); });
  ActorNetwork& actor = h.resource<ActorNetwork>();
  ActorGradient& g = h.resource<ActorGradient>();
  h.run();  // empty: nothing happens
  EXPECT_EQ(actor.iterations, 0);
  for (std::size_t i = 0; i < g.values.size(); ++i) g.values[i] = 1e-3f * float(i % 7) - 2e-3f;
  g.state = ActorGradient::State::ready;
  // the same step by hand
  nn::Parameters<float> by_hand = actor.params;
  nn::Adam<float> adam = actor.optimizer;
  ASSERT_TRUE(adam.step(by_hand, g.values));
  h.run();
  EXPECT_EQ(actor.params.values(), by_hand.values());
  EXPECT_EQ(actor.iterations, 1);
  EXPECT_EQ(g.state, ActorGradient::State::empty);
  for (float v : g.values) ASSERT_EQ(v, 0.0f);
  // a refused iteration counts but changes nothing
  g.values[0] = 1.0f;
  g.state = ActorGradient::State::refused;
  h.run();
  EXPECT_EQ(actor.params.values(), by_hand.values());
  EXPECT_EQ(actor.iterations, 2);
  EXPECT_EQ(g.values[0], 0.0f);
}

TEST(ActorStep, DifferentiatesAKeptSampleOnceBeforeItsStep) {
  SystemHarness h(std::make_shared<const ActorStep>(NoParams{}), 0, 0, "actor_step",
                  [](World& w) { learner_resources(w); });
  keep_base_sample(h);
  ActorNetwork& actor = h.resource<ActorNetwork>();
  const ActorGradient& g = h.resource<ActorGradient>();
  // by hand: the actor loss differentiated at once on the same noise, then Adam
  nn::Matrix<float> noise;
  learn::fill_normal(stream(h, "base", 0, 1u << 20), kAct, kBatch, noise);
  nn::Buffer<float> expected(actor.params.size(), 0.0f);
  (void)learn::actor_loss(actor.view(), h.resource<CriticNetworks>().view(),
                          h.resource<LearnerBatch>().batches.back().obs, 0.1f, noise, expected);
  nn::Parameters<float> by_hand = actor.params;
  nn::Adam<float> adam = actor.optimizer;
  ASSERT_TRUE(adam.step(by_hand, expected));
  h.run();
  EXPECT_EQ(actor.params.values(), by_hand.values());
  EXPECT_FALSE(g.kept.kept()) << "spent";
  EXPECT_EQ(g.state, ActorGradient::State::empty);
  EXPECT_EQ(g.skipped, 0);
}

TEST(ActorStep, ANonFiniteSumAfterTheKeptBackwardTakesNoStepAndIsCounted) {
  SystemHarness h(std::make_shared<const ActorStep>(NoParams{}), 0, 0, "actor_step",
                  [](World& w) { learner_resources(w); });
  keep_base_sample(h);
  ActorGradient& g = h.resource<ActorGradient>();
  g.kept.d_log_prob(0, 3) = INFINITY;  // finite d loss / d a, an infinite parameter gradient
  ActorNetwork& actor = h.resource<ActorNetwork>();
  const nn::Buffer<float> before = actor.params.values();
  h.run();
  EXPECT_EQ(actor.params.values(), before);
  EXPECT_EQ(g.skipped, 1);
  EXPECT_EQ(actor.iterations, 1) << "the iteration still counts";
  EXPECT_EQ(g.state, ActorGradient::State::empty);
  EXPECT_FALSE(g.kept.kept());
  for (float v : g.values) ASSERT_EQ(v, 0.0f);
}

TEST(PolicyPublish, CopiesTheActorVersionedByItsIterations) {
  SystemHarness h(std::make_shared<const PolicyPublish>(NoParams{}), 0, 0, "publish",
                  [](World& w) { learner_resources(w); });
  ActorNetwork& actor = h.resource<ActorNetwork>();
  actor.params.values()[0] += 1.0f;
  actor.iterations = 7;
  h.run();
  EXPECT_EQ(h.resource<PolicySnapshot>().actor_values, actor.params.values());
  EXPECT_EQ(h.resource<PolicySnapshot>().version, 7);
}

TEST(LearnerLog, WritesARowAfterEveryNthLearnerTickWithTheModulesMeasurements) {
  LearnerLogSystem::Params p;
  p.every = 3;
  SystemHarness h(std::make_shared<const LearnerLogSystem>(p), 0, 0, "learner_log",
                  [](World& w) { learner_resources(w); });
  h.resource<ActorNetwork>().iterations = 1;
  h.resource<CriticNetworks>().loss = 0.5;
  h.resource<GateNetwork>().beta_target = 0.25;
  h.run(7);
  const std::vector<LearnerRow>& rows = h.resource<LearnerLog>().rows;
  ASSERT_EQ(rows.size(), 2u);  // after ticks 2 and 5
  EXPECT_EQ(rows[0].stats.critic_loss, 0.5);
  EXPECT_EQ(rows[0].stats.beta_target, 0.25);
  EXPECT_NEAR(rows[0].stats.temperature, 0.01, 1e-7);
}

// the gate on the last batch's D_p rows by where they came from: each source's mean beta is
// the gate's own value on its rows (one state per source, so each mean is one gate output), its
// target the preference gate's target there; a source without rows is NaN
TEST(LearnerLog, LogsTheGatesBetaAndTargetOnDpRowsByTheirSource) {
  LearnerLogSystem::Params p;
  p.every = 1;
  SystemHarness h(std::make_shared<const LearnerLogSystem>(p), 0, 0, "learner_log",
                  [](World& w) { learner_resources(w); });
  h.resource<ActorNetwork>().iterations = 1;
  LearnerBatch& b = h.resource<LearnerBatch>();
  learn::Transitions<float>& prefs = b.preference_part;
  const Eigen::Index n = prefs.size();
  ASSERT_EQ(n, 8);
  // columns 0-1 demonstrations, 2-3 clean, 4-6 wrong, 7 late; each source at its own state
  prefs.demo = nn::Matrix<float>::Zero(1, n);
  prefs.kind = nn::Matrix<float>::Zero(1, n);
  const float state[] = {-0.5f, -0.5f, 0.0f, 0.0f, 0.7f, 0.7f, 0.7f, 1.5f};
  for (Eigen::Index c = 0; c < n; ++c) {
    prefs.obs(0, c) = state[c];
    prefs.obs(1, c) = 0.0f;
  }
  prefs.demo(0, 0) = prefs.demo(0, 1) = 1.0f;
  prefs.kind(0, 0) = static_cast<float>(TakeoverKind::wrong);  // a demo stays a demo
  for (Eigen::Index c : {4, 5, 6}) prefs.kind(0, c) = static_cast<float>(TakeoverKind::wrong);
  prefs.kind(0, 7) = static_cast<float>(TakeoverKind::late);
  GateNetwork& gate = h.resource<GateNetwork>();
  h.run();  // an untrained gate (a method without one) says nothing
  for (double v : h.resource<LearnerLog>().rows.back().stats.beta_by_source) {
    EXPECT_TRUE(std::isnan(v));
  }
  gate.params.zero_grad();
  ASSERT_TRUE(gate.optimizer.step(gate.params, nullptr));  // one (zero) step: a trained gate
  gate.target.resize(1, n);
  for (Eigen::Index c = 0; c < n; ++c) gate.target(0, c) = 0.1f * static_cast<float>(c);
  h.run();
  const LearnerStats& s = h.resource<LearnerLog>().rows.back().stats;
  const GateNetwork& g = h.resource<GateNetwork>();
  EXPECT_NEAR(s.beta_by_source[0], mean_beta(g, -0.5f), 1e-6);  // demo
  EXPECT_NEAR(s.beta_by_source[1], mean_beta(g, 0.0f), 1e-6);   // clean
  EXPECT_NEAR(s.beta_by_source[2], mean_beta(g, 0.7f), 1e-6);   // wrong
  EXPECT_TRUE(std::isnan(s.beta_by_source[3]));                 // no unneeded rows
  EXPECT_TRUE(std::isnan(s.beta_by_source[4]));                 // no novice rows
  EXPECT_NEAR(s.beta_by_source[5], mean_beta(g, 1.5f), 1e-6);   // late
  EXPECT_NEAR(s.target_by_source[0], 0.05, 1e-6);
  EXPECT_NEAR(s.target_by_source[1], 0.25, 1e-6);
  EXPECT_NEAR(s.target_by_source[2], 0.5, 1e-6);
  EXPECT_NEAR(s.target_by_source[5], 0.7, 1e-6);
}

// a baseline's own terms, as its overlay asks: SiLRI's multiplier statistics, PVP*'s critic on
// the last batch's online onsets (the mean over members of Q(s, a_p) and Q(s, a_w) there),
// HACO's cost; NaN for the terms of other methods
TEST(LearnerLog, LogsABaselinesOwnTermsWhenItsOverlayAsks) {
  const auto logged = [](const std::string& terms, const std::function<void(World&)>& extra) {
    LearnerLogSystem::Params p;
    p.every = 1;
    p.terms = terms;
    SystemHarness h(std::make_shared<const LearnerLogSystem>(p), 0, 0, "learner_log",
                    [&](World& w) {
                      learner_resources(w);
                      extra(w);
                    });
    h.resource<ActorNetwork>().iterations = 1;
    h.run();
    return h.resource<LearnerLog>().rows.back().stats.terms;
  };
  const auto silri = logged("silri", [](World& w) {
    RandomStream init(2);
    Multiplier& m = w.emplace_resource<Multiplier>(small_config(), init, 1e-3);
    m.mean_lambda = 0.7;
    m.mean_slack = -0.1;
    m.mean_distance = 0.25;
  });
  EXPECT_DOUBLE_EQ(silri[0], 0.7);
  EXPECT_DOUBLE_EQ(silri[1], -0.1);
  EXPECT_DOUBLE_EQ(silri[2], 0.25);
  for (std::size_t i = 3; i < LearnerStats::kTerms; ++i) EXPECT_TRUE(std::isnan(silri[i])) << i;
  const auto haco = logged("haco", [](World& w) {
    RandomStream init(2);
    CostCritic& c = w.emplace_resource<CostCritic>(small_config(), init);
    c.mean_cost = 0.04;
    c.loss = 0.5;
  });
  EXPECT_DOUBLE_EQ(haco[5], 0.04);
  EXPECT_DOUBLE_EQ(haco[6], 0.5);
  EXPECT_TRUE(std::isnan(haco[0]));
  // PVP*: onsets on columns 9 and 12 (D_p rows), and column 10 an onset from a demonstration
  nn::Matrix<float> obs, preferred, weak;
  const auto pvp = logged("pvp", [&](World& w) {
    learn::Transitions<float>& b = w.resource<LearnerBatch>().batches.back();
    b.segment_start = nn::Matrix<float>::Zero(1, kBatch);
    b.demo = nn::Matrix<float>::Zero(1, kBatch);
    b.segment_start(0, 9) = b.segment_start(0, 12) = b.segment_start(0, 10) = 1.0f;
    b.demo(0, 10) = 1.0f;
    obs.resize(kObs, 2);
    preferred.resize(kAct, 2);
    weak.resize(kAct, 2);
    for (int k = 0; k < 2; ++k) {
      const int c = k == 0 ? 9 : 12;
      obs.col(k) = b.obs.col(c);
      preferred.col(k) = b.action.col(c);
      weak.col(k) = b.weak_action.col(c);
    }
  });
  RandomStream init(small_config().seed);
  const ActorNetwork actor(small_config(), init);
  const CriticNetworks critic(small_config(), init);  // as learner_resources made it
  nn::CriticTapes<float> tapes;
  critic.ensemble.forward(critic.params, obs, preferred, tapes);
  EXPECT_NEAR(pvp[3], tapes.q.mean(), 1e-6);
  critic.ensemble.forward(critic.params, obs, weak, tapes);
  EXPECT_NEAR(pvp[4], tapes.q.mean(), 1e-6);
  EXPECT_NE(pvp[3], pvp[4]);
  EXPECT_TRUE(std::isnan(pvp[0]));
}

TEST(ReplayBuffers, MakesBothRingsAndPrefillsThePreferenceBufferFromDemonstrations) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "ohprl-buffers-demos.safetensors").string();
  learn::Demonstrations demos;
  demos.observation_size = 2;
  demos.action_size = 1;
  for (int i = 0; i < 30; ++i) {
    const double o[2] = {0.1 * i, -0.1 * i}, a[1] = {0.02 * i}, next[2] = {0.1 * i + 1, 0};
    demos.append(o, a, i == 29 ? 1.0 : 0.0, i == 29, next);
  }
  learn::write_demonstrations(path, demos);
  ReplayBuffers::Params p;
  p.online_capacity = 100;
  p.preference_capacity = 50;
  p.observation_size = 2;
  p.action_size = 1;
  p.demonstrations = path;
  SystemHarness h(std::make_shared<const ReplayBuffers>(p), 0, 0, "buffers");
  std::filesystem::remove(path);
  const ReplayRing& online = h.resource<OnlineBuffer>().ring;
  const ReplayRing& prefs = h.resource<PreferenceBuffer>().ring;
  EXPECT_EQ(online.capacity(), 100u);
  EXPECT_EQ(online.size(), 0u);
  ASSERT_EQ(prefs.capacity(), 50u);
  ASSERT_EQ(prefs.size(), 30u);
  double lowest = 1, highest = -1;
  for (int i = 0; i < 30; ++i) {
    EXPECT_FLOAT_EQ(prefs.obs[2 * i], 0.1f * i);
    EXPECT_FLOAT_EQ(prefs.next_obs[2 * i], 0.1f * i + 1);
    EXPECT_FLOAT_EQ(prefs.action[i], 0.02f * i);  // a_p: the demonstrated action
    lowest = std::min<double>(lowest, prefs.weak[i]);
    highest = std::max<double>(highest, prefs.weak[i]);
  }
  EXPECT_EQ(prefs.done[29], 1.0f);
  EXPECT_EQ(prefs.reward[29], 1.0f);
  // a_w: no policy proposed anything then, so a draw from the uniform action prior
  EXPECT_GE(lowest, -1.0);
  EXPECT_LE(highest, 1.0);
  EXPECT_GT(highest - lowest, 1.0);
}

}  // namespace
}  // namespace ohprl::testing
