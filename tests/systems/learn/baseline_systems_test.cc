// Each method's distinguishing behaviour, system by system, on synthetic problems
// (../shared/notes/baselines.md; docs/methods.md): HACO's critic does not see the environment's
// rewards; HG-DAgger clones a_p on D_p and never reads D_online; SiLRI's multiplier rises where
// the actor strays from pi_E and falls where it keeps close; PVP*'s labels touch only takeover
// onsets; HIL-SERL's takeover rows land in both buffers; Fixed beta never reads the gate;
// Without RL's actor gradient has no critic term.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include "components/arm.h"
#include "components/baselines.h"
#include "components/operator.h"
#include "components/replay.h"
#include "engine/nn/gemm_backend.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "engine/testing/system_harness.h"
#include "systems/buffers/transition_recorder.h"
#include "systems/learn/base_rl_update.h"
#include "systems/learn/cost_critic_update.h"
#include "systems/learn/gate_guided_actor_update.h"
#include "systems/learn/multiplier_update.h"
#include "systems/learn/silri_terms.h"
#include "systems/register_builtin.h"

namespace ohprl::testing {
namespace {

constexpr int kObs = 2, kAct = 1, kBatch = 16;

LearnerConfig config() {
  LearnerConfig c;
  c.observation_size = kObs;
  c.action_size = kAct;
  c.hidden = {8, 8};
  c.batch_blocks = 1;
  c.seed = 7;
  return c;
}

// the learner's resources and one batch: online rows at s = (-1, .), D_p rows at s = (1, .)
// with a_p = 0.6, a_w = -0.6; the D_p rows 8 and 12 are takeover onsets, 15 a demonstration
void resources(World& w) {
  const LearnerConfig c = config();
  RandomStream init(c.seed);
  const ActorNetwork& actor = w.emplace_resource<ActorNetwork>(c, init);
  w.emplace_resource<CriticNetworks>(c, init);
  w.emplace_resource<GateNetwork>(c, init);
  w.emplace_resource<Temperature>(c);
  w.emplace_resource<ActorGradient>(actor.params.size(), 1);
  LearnerBatch& b = w.emplace_resource<LearnerBatch>();
  learn::Transitions<float> t;
  t.obs.resize(kObs, kBatch);
  t.next_obs.resize(kObs, kBatch);
  t.action.resize(kAct, kBatch);
  t.weak_action.setZero(kAct, kBatch);
  t.reward.resize(1, kBatch);
  t.done.setZero(1, kBatch);
  t.segment_start.setZero(1, kBatch);
  t.demo.setZero(1, kBatch);
  for (int i = 0; i < kBatch; ++i) {
    const bool pref = i >= kBatch / 2;
    t.obs.col(i) << (pref ? 1.0f : -1.0f), 0.05f * static_cast<float>(i);
    t.next_obs.col(i) = t.obs.col(i);
    t.action(0, i) = pref ? 0.6f : 0.05f * static_cast<float>(i) - 0.3f;
    if (pref) t.weak_action(0, i) = -0.6f;
    t.reward(0, i) = 0.1f * static_cast<float>(i % 5);
    t.done(0, i) = i % 6 == 0 ? 1.0f : 0.0f;
  }
  t.segment_start(0, 8) = t.segment_start(0, 12) = 1.0f;
  t.demo(0, 15) = 1.0f;
  b.batches = {t, t};
  b.online = b.preference = kBatch / 2;
  t.slice(0, kBatch / 2, b.online_part);
  t.slice(kBatch / 2, kBatch / 2, b.preference_part);
}

nn::Buffer<float> critic_after_one_update(const BaseRlUpdate::Params& p,
                                          const std::function<void(LearnerBatch&)>& edit) {
  SystemHarness h(std::make_shared<const BaseRlUpdate>(p), 0, 3, "base", [&](World& w) {
    resources(w);
    edit(w.resource<LearnerBatch>());
  });
  h.run();
  return h.resource<CriticNetworks>().params.values();
}

TEST(Haco, TheCriticIsTheSameWhateverTheEnvironmentsRewards) {
  BaseRlUpdate::Params haco;
  haco.reward_scale = 0.0;
  haco.proxy_weight = 10.0;
  haco.actor_q = "min";
  const auto as_is = critic_after_one_update(haco, [](LearnerBatch&) {});
  const auto permuted = critic_after_one_update(haco, [](LearnerBatch& b) {
    for (learn::Transitions<float>& t : b.batches) t.reward = t.reward.reverse().eval() * 7.0f;
  });
  EXPECT_EQ(as_is, permuted) << "HACO's critic read the rewards";
  // with rewards the same change moves the critic: the test could fail
  const auto sac = critic_after_one_update(BaseRlUpdate::Params{}, [](LearnerBatch&) {});
  const auto sac_permuted = critic_after_one_update(BaseRlUpdate::Params{}, [](LearnerBatch& b) {
    for (learn::Transitions<float>& t : b.batches) t.reward = t.reward.reverse().eval() * 7.0f;
  });
  EXPECT_NE(sac, sac_permuted);
}

TEST(Haco, TheCostCriticTakesADemonstrationsExecutedActionAsTheAgents) {
  const auto cost_critic = [](const std::function<void(LearnerBatch&)>& edit) {
    SystemHarness h(std::make_shared<const CostCriticUpdate>(CostCriticUpdate::Params{}), 0, 3,
                    "cost_critic", [&](World& w) {
                      resources(w);
                      edit(w.resource<LearnerBatch>());
                    });
    h.run();
    const CostCritic& c = h.resource<CostCritic>();
    EXPECT_EQ(c.agent_action(0, 15), 0.6f) << "a demonstration's a_n is its executed action";
    EXPECT_EQ(c.agent_action(0, 13), h.resource<LearnerBatch>().batches.back().weak_action(0, 13))
        << "a takeover row's a_n is the rejected a_w";
    return c.params.values();
  };
  const auto as_is = cost_critic([](LearnerBatch&) {});
  // the demonstration's stand-in a_w is never read; a takeover row's a_w is
  EXPECT_EQ(as_is,
            cost_critic([](LearnerBatch& b) { b.batches.back().weak_action(0, 15) = 0.9f; }));
  EXPECT_NE(as_is,
            cost_critic([](LearnerBatch& b) { b.batches.back().weak_action(0, 13) = 0.9f; }));
}

TEST(PvpStar, ItsValueLabelsTouchOnlyTheFirstStepOfEachTakeover) {
  BaseRlUpdate::Params pvp;
  pvp.alignment_weight = 1.0;
  const auto as_is = critic_after_one_update(pvp, [](LearnerBatch&) {});
  // a_w is read by the alignment term alone: changing it on D_p rows that are not onsets (and on
  // the demonstration) changes nothing, on an onset it changes the critic
  const auto others = critic_after_one_update(pvp, [](LearnerBatch& b) {
    for (learn::Transitions<float>& t : b.batches) {
      for (int c : {9, 10, 11, 13, 14, 15}) t.weak_action(0, c) = 0.9f;
    }
  });
  EXPECT_EQ(as_is, others);
  const auto onset = critic_after_one_update(pvp, [](LearnerBatch& b) {
    for (learn::Transitions<float>& t : b.batches) t.weak_action(0, 12) = 0.9f;
  });
  EXPECT_NE(as_is, onset);
}

// a learner pipeline of the given update systems over hand-filled buffers
Pipeline learner(const std::string& updates, double online_fraction = 0.5,
                 const std::string& precision = "fp32") {
  return load_pipeline_text(
      "run: {entities: 0, ticks: 1, seed: 4}\n"
      "systems:\n"
      "  - {name: learner, type: learner_setup, params: {observation_size: 2, action_size: 1,\n"
      "     hidden: [16, 16], seed: 2, actor_learning_rate: 0.003, precision: " +
          precision +
          "}}\n"
          "  - {name: buffers, type: replay_buffers, params: {observation_size: 2, action_size: "
          "1,\n"
          "     online_capacity: 400, preference_capacity: 400}}\n"
          "  - {name: sample, type: replay_sample, params: {batch_size: 32, online_fraction: " +
          std::to_string(online_fraction) + "}}\n" + updates,
      "learner.yaml", builtin_registry());
}

void fill(World& w, double online_action) {
  RandomStream rng(9);
  for (int i = 0; i < 200; ++i) {
    const double s_online[2] = {-1.0, rng.uniform(-0.1, 0.1)};
    const double s_pref[2] = {1.0, rng.uniform(-0.1, 0.1)};
    const double a = online_action, a_p = 0.6, a_w = -0.6;
    w.resource<OnlineBuffer>().ring.push(s_online, &a, nullptr, 0.0, false, s_online);
    w.resource<PreferenceBuffer>().ring.push(s_pref, &a_p, &a_w, 0.0, false, s_pref,
                                             {i % 5 == 0, false});
  }
}

double mean_at(const World& w, float s0) {
  const ActorNetwork& actor = w.resource<ActorNetwork>();
  nn::Matrix<float> obs(kObs, 1), a;
  obs << s0, 0.0f;
  actor.policy.mean_action(actor.params, obs, a);
  return a(0, 0);
}

TEST(HgDagger, TheMeanConvergesToThePreferredActionAndNeverReadsTheOnlineBuffer) {
  const std::string updates =
      "  - {name: clone, type: bc_actor_update}\n  - {name: actor_step, type: actor_step}\n";
  const Pipeline p = learner(updates, 0.0);
  PipelineRun a(p, nullptr), b(p, nullptr);
  fill(a.world(), 0.9);
  fill(b.world(), -0.9);  // other online actions
  a.run(400);
  b.run(400);
  EXPECT_NEAR(mean_at(a.world(), 1.0f), 0.6, 0.02);
  EXPECT_EQ(a.world().resource<ActorNetwork>().params.values(),
            b.world().resource<ActorNetwork>().params.values())
      << "what D_online holds changed the clone";
}

TEST(WithoutRl, TheActorsGradientHasNoCriticTerm) {
  // the preference term with one beta everywhere, and the critic trained beside it
  const std::string updates =
      "  - {name: base, type: base_rl_update, params: {actor_term: false}}\n"
      "  - {name: guided, type: gate_guided_actor_update, params: {lambda_pref: 20, "
      "fixed_beta: 0.5}}\n"
      "  - {name: actor_step, type: actor_step}\n";
  const Pipeline p = learner(updates);
  PipelineRun a(p, nullptr), b(p, nullptr);
  fill(a.world(), 0.1);
  fill(b.world(), 0.1);
  for (float& v : b.world().resource<CriticNetworks>().params.values())
    v *= 1.5f;  // another critic
  const double before = mean_at(a.world(), 1.0f);
  a.run(20);
  b.run(20);
  EXPECT_NE(a.world().resource<CriticNetworks>().params.values(),
            b.world().resource<CriticNetworks>().params.values());
  EXPECT_EQ(a.world().resource<ActorNetwork>().params.values(),
            b.world().resource<ActorNetwork>().params.values())
      << "the critic reached the actor";
  EXPECT_GT(mean_at(a.world(), 1.0f), before) << "toward a_p = 0.6: it learned something";
  EXPECT_EQ(a.world().resource<Temperature>().optimizer.steps(), 0) << "no entropy term either";
}

TEST(FixedBeta, TheGuidedTermNeverReadsTheGate) {
  GateGuidedActorUpdate::Params fixed;
  fixed.fixed_beta = 0.5;
  fixed.lambda_pref = 1.0;
  // the harness holds only what the system declares: no gate at all
  SystemHarness h(std::make_shared<const GateGuidedActorUpdate>(fixed), 0, 0, "guided",
                  [](World& w) {
                    const LearnerConfig c = config();
                    RandomStream init(c.seed);
                    const ActorNetwork& actor = w.emplace_resource<ActorNetwork>(c, init);
                    w.emplace_resource<ActorGradient>(actor.params.size(), 1);
                    World scratch(0, 0);
                    resources(scratch);
                    w.emplace_resource<LearnerBatch>(scratch.resource<LearnerBatch>());
                  });
  EXPECT_EQ(h.declaration().access(data_id<GateNetwork>()), Access::none);
  EXPECT_FALSE(h.world().has<GateNetwork>());
  h.run();
  EXPECT_EQ(h.resource<ActorGradient>().state, ActorGradient::State::ready);
  GateGuidedActorUpdate::Params gated;
  SystemHarness g(std::make_shared<const GateGuidedActorUpdate>(gated), 0, 0, "guided",
                  [](World& w) { resources(w); });
  EXPECT_EQ(g.declaration().access(data_id<GateNetwork>()), Access::read);
}

// the resources with SiLRI's imitation actor and multiplier beside them
void silri_resources(World& w) {
  resources(w);
  const LearnerConfig c = config();
  RandomStream init(11);
  w.emplace_resource<ImitationPolicy>(c, init, 3e-4);
}

TEST(Silri, TheMultiplierRisesWhereTheActorStraysFromTheExpertAndFallsWhereItKeepsClose) {
  // the slack of the untrained networks on the batch's states, and the margin halfway between
  // the two halves' means: one half then violates the constraint, the other keeps it
  World scratch(0, 0);
  silri_resources(scratch);
  {
    RandomStream init(12);
    scratch.emplace_resource<Multiplier>(config(), init, 1e-3);
  }
  const nn::Matrix<float> obs = scratch.resource<LearnerBatch>().batches.back().obs;
  Multiplier& probe = scratch.resource<Multiplier>();
  learn::constraint_slack(scratch.resource<ImitationPolicy>(), scratch.resource<ActorNetwork>(),
                          obs, 0.0f, probe);
  const float online = probe.slack.leftCols(kBatch / 2).mean();
  const float pref = probe.slack.rightCols(kBatch / 2).mean();
  ASSERT_GT(std::abs(online - pref), 1e-3) << "the two halves look alike to the constraint";
  MultiplierUpdate::Params p;
  p.learning_rate = 1e-3;
  p.margin = 0.5 * (online + pref);
  SystemHarness h(std::make_shared<const MultiplierUpdate>(p), 0, 0, "multiplier", silri_resources);
  Multiplier& m = h.resource<Multiplier>();
  learn::multiplier_values(m, obs);
  const nn::Matrix<float> before = m.lambda;
  EXPECT_NEAR(before(0, 0), std::log(2.0f), 1e-6) << "lambda starts at ln 2";
  h.run(300);
  learn::multiplier_values(m, obs);
  for (int c = 0; c < kBatch; ++c) {
    const float slack = c < kBatch / 2 ? online : pref;
    if (slack > p.margin) {
      EXPECT_GT(m.lambda(0, c), before(0, c)) << "state " << c << " strays: lambda must rise";
    } else {
      EXPECT_LT(m.lambda(0, c), before(0, c)) << "state " << c << " keeps close: lambda falls";
    }
  }
}

TEST(Silri, ThePretrainingFitsTheActorToDpAndCopiesItsTargetOnlyWhenAsked) {
  const auto pretrained = [](bool actor) {
    const std::string updates =
        "  - {name: imitation, type: imitation_update, params: {pretrain_steps: 300,\n"
        "     batch_size: 32, pretrain_actor: " +
        std::string(actor ? "true" : "false") +
        "}}\n"
        "  - {name: target_actor, type: target_actor_update}\n";
    const Pipeline pipeline = learner(updates);  // PipelineRun keeps a reference
    PipelineRun run(pipeline, nullptr);
    fill(run.world(), 0.0);
    const nn::Buffer<float> initial = run.world().resource<ActorNetwork>().params.values();
    run.run(1);
    const World& w = run.world();
    EXPECT_EQ(w.resource<TargetActor>().params.values(), w.resource<ActorNetwork>().params.values())
        << "the target actor is the actor after the pretraining (and before any update)";
    EXPECT_EQ(w.resource<ImitationPolicy>().steps, 300);
    return std::pair{mean_at(w, 1.0f), w.resource<ActorNetwork>().params.values() == initial};
  };
  const auto [fitted, fitted_unchanged] = pretrained(true);
  EXPECT_NEAR(fitted, 0.6, 0.03) << "the mean at D_p's states reaches a_p";
  EXPECT_FALSE(fitted_unchanged);
  const auto [untouched, unchanged] = pretrained(false);
  EXPECT_TRUE(unchanged) << "without pretrain_actor pi_E alone trains";
  EXPECT_GT(std::abs(untouched - 0.6), 0.1) << "the untrained actor is not already there";
}

TEST(Bf16Learner, RunsTheSameBitsTwiceAndItsLossesFollowFp32) {
  if (!nn::bf16_products_available()) GTEST_SKIP() << "no bf16 products on this machine";
  // OHP-RL's critic, gates, guided term and actor step
  const std::string updates =
      "  - {name: base, type: base_rl_update}\n"
      "  - {name: online_gate, type: online_gate_update}\n"
      "  - {name: preference_gate, type: preference_gate_update}\n"
      "  - {name: guided, type: gate_guided_actor_update}\n"
      "  - {name: actor_step, type: actor_step}\n";
  const Pipeline fp32 = learner(updates), bf16 = learner(updates, 0.5, "bf16");
  PipelineRun reference(fp32, nullptr), a(bf16, nullptr), b(bf16, nullptr);
  for (PipelineRun* run : {&reference, &a, &b}) fill(run->world(), 0.1);
  for (PipelineRun* run : {&reference, &a, &b}) run->run(1);
  // the first iteration's losses, from the same networks and batches: within a few bf16 units
  const auto near = [](double x, double ref) { return std::abs(x - ref) <= 0.05 * std::abs(ref); };
  const World& r = reference.world();
  const World& h = a.world();
  EXPECT_TRUE(near(h.resource<CriticNetworks>().loss, r.resource<CriticNetworks>().loss))
      << h.resource<CriticNetworks>().loss << " vs " << r.resource<CriticNetworks>().loss;
  EXPECT_NE(h.resource<CriticNetworks>().loss, r.resource<CriticNetworks>().loss)
      << "the bf16 learner ran in fp32";
  EXPECT_TRUE(near(h.resource<ActorGradient>().actor_loss, r.resource<ActorGradient>().actor_loss));
  a.run(30);
  b.run(30);
  EXPECT_EQ(a.world().resource<CriticNetworks>().params.values(),
            b.world().resource<CriticNetworks>().params.values());
  EXPECT_EQ(a.world().resource<ActorNetwork>().params.values(),
            b.world().resource<ActorNetwork>().params.values());
  EXPECT_EQ(a.world().resource<GateNetwork>().params.values(),
            b.world().resource<GateNetwork>().params.values());
}

TEST(HilSerl, ATakeoverStepLandsInBothBuffers) {
  TransitionRecorder::Params p;
  p.takeovers_online = true;
  SystemHarness h(std::make_shared<const TransitionRecorder>(p), 1, 0, "recorder", [](World& w) {
    w.emplace_resource<OnlineBuffer>(8, 1, kActionSize);
    w.emplace_resource<PreferenceBuffer>(8, 1, kActionSize);
    w.emplace_resource<ActionScale>(ActionScale{0.05, 0.3});
  });
  for (bool takeover : {false, true, true}) {
    h.component<Observation>(0).previous = {0.0};
    h.component<Observation>(0).values = {1.0};
    Intervention& rec = h.component<Intervention>(0);
    rec.segment_start = takeover && !rec.takeover;
    rec.takeover = takeover;
    rec.preferred = {{0.0, 0.0, 0.025}, {}, 0.0};
    h.run();
  }
  const ReplayRing& online = h.resource<OnlineBuffer>().ring;
  const ReplayRing& prefs = h.resource<PreferenceBuffer>().ring;
  EXPECT_EQ(online.size(), 3u);  // every step, the two takeover steps included
  EXPECT_EQ(prefs.size(), 2u);
  EXPECT_FLOAT_EQ(online.action[kActionSize * 1 + 2], 0.5f);  // as a_p
  EXPECT_EQ(prefs.segment_start[0], 1.0f);                    // the onset is marked
  EXPECT_EQ(prefs.segment_start[1], 0.0f);
}

}  // namespace
}  // namespace ohprl::testing
