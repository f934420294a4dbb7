// Every loss the baselines and ablations add (engine/learn/baseline_losses.h, and the variants
// of ohp_losses.h they use) against central finite differences, in double precision, with
// respect to the parameters it trains; and the parameters it must not train stay untouched.
#include <gtest/gtest.h>

#include <string>

#include "engine/learn/baseline_losses.h"
#include "tests/engine/nn/gradient_check.h"

namespace ohprl::learn {
namespace {

using nn::testing::expect_gradient;
using nn::testing::random_matrix;

constexpr Eigen::Index kObs = 4, kAct = 2, kBatch = 7;

struct Fixture {
  RandomStream rng{31};
  Parameters<double> actor_params, target_actor_params, critic_params, target_params, gate_params;
  Parameters<double> expert_params, multiplier_params;
  nn::TanhGaussianPolicy<double> actor{actor_params, "pi", kObs, kAct, {5, 4}};
  nn::TanhGaussianPolicy<double> target_actor{target_actor_params, "pi", kObs, kAct, {5, 4}};
  nn::CriticEnsemble<double> critic{critic_params, "q", kObs, kAct, 2, {5, 4}};
  nn::CriticEnsemble<double> target_layout{target_params, "q", kObs, kAct, 2, {5, 4}};
  nn::Gate<double> gate{gate_params, "beta", kObs, {5, 4}};
  nn::Mlp<double> expert{expert_params, "e", nn::MlpShape{kObs, {5, 4}, 2 * kAct, true}};
  nn::Mlp<double> multiplier{multiplier_params, "m", nn::MlpShape{kObs, {5, 4}, 1, true}};
  Actor<double> pi{actor, actor_params};
  Actor<double> pi_target{target_actor, target_actor_params};
  Critic<double> q{critic, critic_params, target_params};
  GateNet<double> beta{gate, gate_params};
  GaussianPolicy<double> pi_e{expert, expert_params, kAct, 2.0};
  Transitions<double> batch;
  Matrix<double> noise, next_noise, mask, cost, agent_action, expert_mean, lambda, slack;

  Fixture() {
    actor.initialize(actor_params, rng);
    actor.initialize(target_actor_params, rng);
    critic.initialize(critic_params, rng);
    critic.initialize(target_params, rng);
    gate.initialize(gate_params, rng);
    expert.initialize(expert_params, rng);
    multiplier.initialize(multiplier_params, rng);
    for (auto* p : {&actor_params, &target_actor_params, &critic_params, &target_params,
                    &gate_params, &expert_params, &multiplier_params}) {
      for (double& v : p->values()) v += rng.uniform(-0.1, 0.1);
    }
    batch.obs = random_matrix(rng, kObs, kBatch);
    batch.action = random_matrix(rng, kAct, kBatch, 0.9);
    batch.weak_action = random_matrix(rng, kAct, kBatch, 0.9);
    batch.reward = random_matrix(rng, 1, kBatch);
    batch.done = Matrix<double>::Zero(1, kBatch);
    batch.done(0, 2) = 1.0;
    batch.next_obs = random_matrix(rng, kObs, kBatch);
    noise = random_matrix(rng, kAct, kBatch);
    next_noise = random_matrix(rng, kAct, kBatch);
    mask = Matrix<double>::Zero(1, kBatch);
    mask(0, 1) = mask(0, 4) = mask(0, 5) = 1.0;
    cost = (random_matrix(rng, 1, kBatch).array().abs()).matrix();
    agent_action = random_matrix(rng, kAct, kBatch, 0.9);
    expert_mean = random_matrix(rng, kAct, kBatch, 0.8);
    lambda = (random_matrix(rng, 1, kBatch).array().abs() + 0.1).matrix();
    slack = random_matrix(rng, 1, kBatch);
  }
};

// the loss's gradient of `trained` against finite differences
void check(Fixture& f, Parameters<double>& trained, const std::function<double()>& loss,
           const std::string& name) {
  const auto fresh = [&] {
    trained.zero_grad();
    return loss();
  };
  fresh();
  const auto analytic = trained.grads();
  expect_gradient(trained.values(), analytic, fresh, name);
  (void)f;
}

TEST(BaselineGradient, HacosProxyValueTermTrainsTheCritic) {
  Fixture f;
  check(
      f, f.critic_params,
      [&] { return proxy_value_loss(f.q, f.batch, f.mask, 10.0, f.critic_params.grads()); },
      "proxy value");
}

constexpr AlignmentMean kOnsets = AlignmentMean::over_onsets;

TEST(BaselineGradient, PvpValueAlignmentTrainsTheCriticOnMaskedRowsOnly) {
  Fixture f;
  check(
      f, f.critic_params,
      [&] {
        return value_alignment_loss(f.q, f.batch, f.mask, 0.1, 1.0, kOnsets,
                                    f.critic_params.grads());
      },
      "value alignment");
  // an unmasked row's actions do not matter at all
  f.critic_params.zero_grad();
  const double before =
      value_alignment_loss(f.q, f.batch, f.mask, 0.1, 1.0, kOnsets, f.critic_params.grads());
  const auto grads = f.critic_params.grads();
  f.batch.action.col(0).setConstant(0.3);
  f.batch.weak_action.col(3).setConstant(-0.6);
  f.critic_params.zero_grad();
  EXPECT_EQ(value_alignment_loss(f.q, f.batch, f.mask, 0.1, 1.0, kOnsets, f.critic_params.grads()),
            before);
  EXPECT_EQ(f.critic_params.grads(), grads);
  // and without any masked row there is no term
  f.mask.setZero();
  f.critic_params.zero_grad();
  EXPECT_EQ(value_alignment_loss(f.q, f.batch, f.mask, 0.1, 1.0, kOnsets, f.critic_params.grads()),
            0.0);
  for (double g : f.critic_params.grads()) EXPECT_EQ(g, 0.0);
}

TEST(BaselineGradient, PvpsCodeFormAveragesTheAlignmentOverTheWholeBatch) {
  Fixture f;
  const auto over_batch = [&] {
    return value_alignment_loss(f.q, f.batch, f.mask, 0.1, 1.0, AlignmentMean::over_batch,
                                f.critic_params.grads());
  };
  check(f, f.critic_params, over_batch, "value alignment over the batch");
  // the same squares, divided by the batch instead of the masked rows: scaled by onsets / batch
  f.critic_params.zero_grad();
  const double per_onset =
      value_alignment_loss(f.q, f.batch, f.mask, 0.1, 1.0, kOnsets, f.critic_params.grads());
  f.critic_params.zero_grad();
  const double per_row = over_batch();
  const double onsets = f.mask.sum(), batch = static_cast<double>(f.batch.size());
  ASSERT_LT(onsets, batch);  // else the two forms agree and this checks nothing
  EXPECT_NEAR(per_row, per_onset * onsets / batch, 1e-12 * std::abs(per_onset));
}

TEST(BaselineGradient, HacosCostCriticTrainsItselfAndNotTheActor) {
  Fixture f;
  check(
      f, f.critic_params,
      [&] {
        return cost_critic_loss(f.q, f.pi, f.batch, f.agent_action, f.cost, 0.97, f.next_noise,
                                f.critic_params.grads());
      },
      "cost critic");
  f.actor_params.zero_grad();
  (void)cost_critic_loss(f.q, f.pi, f.batch, f.agent_action, f.cost, 0.97, f.next_noise,
                         f.critic_params.grads());
  for (double g : f.actor_params.grads()) EXPECT_EQ(g, 0.0);
}

TEST(BaselineGradient, HacosCostActorTermTrainsTheActor) {
  Fixture f;
  check(
      f, f.actor_params,
      [&] { return cost_actor_loss(f.pi, f.q, f.batch.obs, f.noise, f.actor_params.grads()); },
      "cost actor");
}

TEST(BaselineGradient, TheActorTermWithTheCriticsMinimum) {
  Fixture f;
  check(
      f, f.actor_params,
      [&] {
        double* no_entropy = nullptr;
        return actor_loss(f.pi, f.q, f.batch.obs, 0.3, f.noise, f.actor_params.grads(), no_entropy,
                          Execution<double>{}, /*min_over_members=*/true);
      },
      "actor (min)");
}

TEST(BaselineGradient, ACriticWithoutRewardIgnoresThem) {
  Fixture f;
  check(
      f, f.critic_params,
      [&] {
        return critic_loss(f.q, f.pi, f.batch, 0.2, 0.97, true, f.next_noise,
                           f.critic_params.grads(), Execution<double>{}, 0.0);
      },
      "critic (no reward)");
  const auto value = [&] {
    f.critic_params.zero_grad();
    return critic_loss(f.q, f.pi, f.batch, 0.2, 0.97, true, f.next_noise, f.critic_params.grads(),
                       Execution<double>{}, 0.0);
  };
  const double before = value();
  f.batch.reward = random_matrix(f.rng, 1, kBatch) * 10.0;
  EXPECT_EQ(value(), before);
}

TEST(BaselineGradient, BehaviourCloningOfTheMean) {
  Fixture f;
  check(
      f, f.actor_params,
      [&] {
        return mean_imitation_loss(f.pi, f.batch.obs, f.batch.action, f.actor_params.grads());
      },
      "mean imitation");
}

TEST(BaselineGradient, TheImitationActorsLogLikelihood) {
  Fixture f;
  check(
      f, f.expert_params,
      [&] {
        return gaussian_nll_loss(f.pi_e, f.batch.obs, f.batch.action, f.expert_params.grads());
      },
      "gaussian nll");
}

TEST(BaselineGradient, SilrisLagrangianActor) {
  Fixture f;
  check(
      f, f.actor_params,
      [&] {
        return lagrangian_actor_loss(f.pi, f.q, f.batch.obs, f.expert_mean, f.lambda,
                                     f.actor_params.grads());
      },
      "lagrangian actor");
  f.critic_params.zero_grad();
  (void)lagrangian_actor_loss(f.pi, f.q, f.batch.obs, f.expert_mean, f.lambda,
                              f.actor_params.grads());
  for (double g : f.critic_params.grads()) EXPECT_EQ(g, 0.0);
}

TEST(BaselineGradient, SilrisMultiplier) {
  Fixture f;
  check(
      f, f.multiplier_params,
      [&] {
        return multiplier_loss(f.multiplier, f.multiplier_params, f.batch.obs, f.slack,
                               f.multiplier_params.grads());
      },
      "multiplier");
}

TEST(BaselineGradient, SilrisCriticBacksUpFromTheTargetActor) {
  Fixture f;
  check(
      f, f.critic_params,
      [&] {
        return target_actor_critic_loss(f.q, f.pi_target, f.batch, 0.97, 0.05, f.next_noise,
                                        f.critic_params.grads());
      },
      "target-actor critic");
}

TEST(BaselineGradient, TheOffTargetGateRegression) {
  Fixture f;
  check(
      f, f.gate_params,
      [&] { return gate_regression_loss(f.beta, f.batch.obs, 0.5, f.gate_params.grads()); },
      "gate regression");
}

TEST(BaselineGradient, TheFixedBetaPreferenceTerm) {
  Fixture f;
  check(
      f, f.actor_params,
      [&] {
        return preference_actor_loss(f.pi, 0.5, f.batch, 0.7, f.noise, f.actor_params.grads());
      },
      "fixed-beta preference");
}

// the losses cut into column blocks and run in any order give the one-block result
TEST(BaselineGradient, InColumnBlocksRunInAnyOrder) {
  const nn::testing::ReversedParallelFor reversed;
  const auto blocks = [&](int n, const ParallelFor* parallel, LossWorkspace<double>& ws) {
    return Execution<double>{&ws, parallel, n};
  };
  const auto compare = [&](const std::string& name,
                           const std::function<double(Fixture&, const Execution<double>&)>& loss,
                           Parameters<double>& (*trained)(Fixture&)) {
    Fixture one, four;
    LossWorkspace<double> ws1, ws4;
    trained(one).zero_grad();
    trained(four).zero_grad();
    const double v1 = loss(one, blocks(1, nullptr, ws1));
    const double v4 = loss(four, blocks(4, &reversed, ws4));
    EXPECT_NEAR(v1, v4, 1e-12) << name;
    for (std::size_t i = 0; i < trained(one).size(); ++i) {
      EXPECT_NEAR(trained(one).grads()[i], trained(four).grads()[i], 1e-12) << name;
    }
  };
  auto critic = [](Fixture& f) -> Parameters<double>& { return f.critic_params; };
  auto actor = [](Fixture& f) -> Parameters<double>& { return f.actor_params; };
  compare(
      "proxy",
      [](Fixture& f, const Execution<double>& e) {
        return proxy_value_loss(f.q, f.batch, f.mask, 10.0, f.critic_params.grads(), e);
      },
      critic);
  compare(
      "alignment",
      [](Fixture& f, const Execution<double>& e) {
        return value_alignment_loss(f.q, f.batch, f.mask, 0.1, 1.0, kOnsets,
                                    f.critic_params.grads(), e);
      },
      critic);
  compare(
      "cost critic",
      [](Fixture& f, const Execution<double>& e) {
        return cost_critic_loss(f.q, f.pi, f.batch, f.agent_action, f.cost, 0.97, f.next_noise,
                                f.critic_params.grads(), e);
      },
      critic);
  compare(
      "cost actor",
      [](Fixture& f, const Execution<double>& e) {
        return cost_actor_loss(f.pi, f.q, f.batch.obs, f.noise, f.actor_params.grads(), e);
      },
      actor);
  compare(
      "lagrangian",
      [](Fixture& f, const Execution<double>& e) {
        return lagrangian_actor_loss(f.pi, f.q, f.batch.obs, f.expert_mean, f.lambda,
                                     f.actor_params.grads(), 1e-6, e);
      },
      actor);
  compare(
      "target critic",
      [](Fixture& f, const Execution<double>& e) {
        return target_actor_critic_loss(f.q, f.pi_target, f.batch, 0.97, 0.05, f.next_noise,
                                        f.critic_params.grads(), e);
      },
      critic);
}

}  // namespace
}  // namespace ohprl::learn
