// Every OHP-RL loss's gradient against central finite differences (double precision, relative
// error under 1e-6), with respect to the parameters it trains.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>
#include <string>

#include "engine/learn/ohp_losses.h"
#include "tests/engine/nn/gradient_check.h"

namespace ohprl::learn {
namespace {

using nn::testing::expect_gradient;
using nn::testing::random_matrix;

constexpr Eigen::Index kObs = 4, kAct = 2, kBatch = 6;
double* const kNoStatistic = nullptr;  // a loss's optional outputs, not wanted
Matrix<double>* const kNoTargets = nullptr;

struct Fixture {
  RandomStream rng{21};
  Parameters<double> actor_params, critic_params, target_params, gate_params;
  nn::TanhGaussianPolicy<double> actor{actor_params, "pi", kObs, kAct, {5, 4}};
  nn::CriticEnsemble<double> critic{critic_params, "q", kObs, kAct, 2, {5, 4}};
  nn::CriticEnsemble<double> target_layout{target_params, "q", kObs, kAct, 2, {5, 4}};
  nn::Gate<double> gate{gate_params, "beta", kObs, {5, 4}};
  Actor<double> pi{actor, actor_params};
  Critic<double> q{critic, critic_params, target_params};
  GateNet<double> beta{gate, gate_params};
  Execution<double> exec;  // a temporary workspace, serial, one block
  Transitions<double> batch;
  Matrix<double> noise, next_noise;

  Fixture() {
    actor.initialize(actor_params, rng);
    critic.initialize(critic_params, rng);
    critic.initialize(target_params, rng);
    gate.initialize(gate_params, rng);
    for (auto* p : {&actor_params, &critic_params, &target_params, &gate_params}) {
      for (double& v : p->values()) v += rng.uniform(-0.1, 0.1);
    }
    batch.obs = random_matrix(rng, kObs, kBatch);
    batch.action = random_matrix(rng, kAct, kBatch, 0.9);
    batch.weak_action = random_matrix(rng, kAct, kBatch, 0.9);
    batch.reward = random_matrix(rng, 1, kBatch);
    batch.done = Matrix<double>::Zero(1, kBatch);
    batch.done(0, 2) = 1.0;
    batch.next_obs = random_matrix(rng, kObs, kBatch);
    noise = Matrix<double>(kAct, kBatch);
    next_noise = Matrix<double>(kAct, kBatch);
    for (Eigen::Index k = 0; k < noise.size(); ++k) {
      noise.data()[k] = rng.normal();
      next_noise.data()[k] = rng.normal();
    }
  }
};

TEST(LossGradient, CriticWithAndWithoutTheEntropyBackup) {
  for (bool backup : {true, false}) {
    Fixture f;
    auto loss = [&] {
      f.critic_params.zero_grad();
      return critic_loss(f.q, f.pi, f.batch, 0.2, 0.97, backup, f.next_noise,
                         f.critic_params.grads());
    };
    loss();
    const auto analytic = f.critic_params.grads();
    expect_gradient(f.critic_params.values(), analytic, loss, backup ? "critic+entropy" : "critic");
  }
}

TEST(LossGradient, CriticTargetIsTheMinOverTargetCriticsWithTheEntropyTermAndNoBootstrapAtEnds) {
  Fixture f;
  f.actor_params.zero_grad();
  f.critic_params.zero_grad();
  (void)critic_loss(f.q, f.pi, f.batch, 0.2, 0.97, true, f.next_noise, f.critic_params.grads());
  for (double g : f.actor_params.grads()) EXPECT_EQ(g, 0.0);
  // the target by hand, column by column
  nn::PolicySample<double> next;
  f.actor.sample(f.actor_params, f.batch.next_obs, f.next_noise, next);
  nn::CriticTapes<double> target, online;
  f.critic.forward(f.target_params, f.batch.next_obs, next.action, target);
  f.critic.forward(f.critic_params, f.batch.obs, f.batch.action, online);
  ASSERT_GT((target.q.row(0) - target.q.row(1)).cwiseAbs().minCoeff(), 1e-6) << "members differ";
  const double alpha = 0.2, gamma = 0.97;
  auto loss_by_hand = [&](bool entropy, bool use_min) {
    double sum = 0;
    for (Eigen::Index b = 0; b < kBatch; ++b) {
      const double q_next = use_min ? target.q.col(b).minCoeff() : target.q.col(b).mean();
      const double v = q_next - (entropy ? alpha * next.log_prob(0, b) : 0.0);
      const double y = f.batch.reward(0, b) + gamma * (1.0 - f.batch.done(0, b)) * v;
      for (Eigen::Index i = 0; i < 2; ++i) sum += std::pow(online.q(i, b) - y, 2);
    }
    return sum / (2.0 * kBatch);
  };
  const double with_entropy =
      critic_loss(f.q, f.pi, f.batch, alpha, gamma, true, f.next_noise, f.critic_params.grads());
  const double without =
      critic_loss(f.q, f.pi, f.batch, alpha, gamma, false, f.next_noise, f.critic_params.grads());
  EXPECT_NEAR(with_entropy, loss_by_hand(true, true), 1e-12);
  EXPECT_NEAR(without, loss_by_hand(false, true), 1e-12);
  EXPECT_GT(std::abs(with_entropy - without), 1e-6) << "the entropy switch changes the target";
  EXPECT_GT(std::abs(without - loss_by_hand(false, false)), 1e-9) << "min, not mean";
  // the terminal column (done = 1) has y = r whatever gamma is
  Transitions<double> ends = f.batch;
  ends.done.setOnes();
  const double r_only =
      (online.q.rowwise() - f.batch.reward.row(0)).squaredNorm() / online.q.size();
  EXPECT_NEAR(
      critic_loss(f.q, f.pi, ends, alpha, gamma, true, f.next_noise, f.critic_params.grads()),
      r_only, 1e-12);
}

TEST(LossGradient, Actor) {
  Fixture f;
  auto loss = [&] {
    f.actor_params.zero_grad();
    return actor_loss(f.pi, f.q, f.batch.obs, 0.3, f.noise, f.actor_params.grads());
  };
  loss();
  const auto analytic = f.actor_params.grads();
  expect_gradient(f.actor_params.values(), analytic, loss, "actor");
  // the critic is not trained by the actor's loss
  f.critic_params.zero_grad();
  (void)actor_loss(f.pi, f.q, f.batch.obs, 0.3, f.noise, f.actor_params.grads());
  for (double g : f.critic_params.grads()) EXPECT_EQ(g, 0.0);
}

TEST(LossGradient, Temperature) {
  std::vector<double> rho = {-1.3};
  double d = 0;
  (void)temperature_loss(rho[0], 0.4, -1.0, &d);
  expect_gradient(
      rho, std::vector<double>{d},
      [&] {
        double unused = 0;
        return temperature_loss(rho[0], 0.4, -1.0, &unused);
      },
      "temperature");
  // entropy above target: the gradient raises rho's cost, so descent lowers alpha
  EXPECT_GT(d, 0.0);
}

TEST(LossGradient, OnlineGate) {
  Fixture f;
  auto loss = [&] {
    f.gate_params.zero_grad();
    return online_gate_loss(f.beta, f.batch.obs, f.gate_params.grads());
  };
  loss();
  const auto analytic = f.gate_params.grads();
  expect_gradient(f.gate_params.values(), analytic, loss, "online gate");
}

TEST(LossGradient, PreferenceGateWithADetachedTarget) {
  Fixture f;
  auto loss = [&] {
    f.gate_params.zero_grad();
    return preference_gate_loss(f.beta, f.pi, f.q, f.batch, f.noise, f.gate_params.grads());
  };
  loss();
  const auto analytic = f.gate_params.grads();
  expect_gradient(f.gate_params.values(), analytic, loss, "preference gate");
  f.actor_params.zero_grad();
  f.critic_params.zero_grad();
  Matrix<double> target;
  (void)preference_gate_loss(f.beta, f.pi, f.q, f.batch, f.noise, f.gate_params.grads(), &target);
  for (double g : f.actor_params.grads()) EXPECT_EQ(g, 0.0);
  for (double g : f.critic_params.grads()) EXPECT_EQ(g, 0.0);
  // sigma(mean_i Q_i(s, a_p) - mean_i Q_i(s, a~_w)), by hand
  nn::PolicySample<double> s;
  f.actor.sample(f.actor_params, f.batch.obs, f.noise, s);
  nn::CriticTapes<double> preferred, proposed;
  f.critic.forward(f.critic_params, f.batch.obs, f.batch.action, preferred);
  f.critic.forward(f.critic_params, f.batch.obs, s.action, proposed);
  for (Eigen::Index b = 0; b < kBatch; ++b) {
    const double advantage = preferred.q.col(b).mean() - proposed.q.col(b).mean();
    EXPECT_NEAR(target(0, b), 1.0 / (1.0 + std::exp(-advantage)), 1e-12);
  }
}

TEST(LossGradient, GateGuidedActorWithADetachedGate) {
  Fixture f;
  auto loss = [&] {
    f.actor_params.zero_grad();
    return preference_actor_loss(f.pi, f.beta, f.batch, 0.7, f.noise, f.actor_params.grads());
  };
  loss();
  const auto analytic = f.actor_params.grads();
  expect_gradient(f.actor_params.values(), analytic, loss, "gate-guided actor");
  f.gate_params.zero_grad();
  (void)preference_actor_loss(f.pi, f.beta, f.batch, 0.7, f.noise, f.actor_params.grads());
  for (double g : f.gate_params.grads()) EXPECT_EQ(g, 0.0);
}

// base_rl_update keeps its actor sample for the guided term and the preference gate: the
// combined loss alpha log pi(a|s) - mean Q(s, a) + lambda mean_p beta (||a - a_p|| - ||a - a_w||)
// with one a per state. Its one backward must equal the two terms differentiated apart on the
// same noise, and the finite differences of their sum.
// `fixed_beta` < 0: the gate's beta; otherwise that beta everywhere (Fixed-beta)
double combined_actor_loss(Fixture& f, Eigen::Index first, double fixed_beta,
                           KeptSample<double>& kept, LossWorkspace<double>& tapes,
                           LossWorkspace<double>& scratch, const ParallelFor* parallel,
                           int blocks) {
  Transitions<double> prefs;
  f.batch.slice(first, kBatch - first, prefs);
  const Execution<double> sample_run{&tapes, parallel, blocks};
  const Execution<double> term_run{&scratch, parallel, blocks};
  const double base =
      actor_loss_kept(f.pi, f.q, f.batch.obs, 0.3, f.noise, kept, kNoStatistic, sample_run);
  const double term =
      fixed_beta < 0
          ? preference_actor_loss(kept, first, f.beta, prefs, 0.7, 1e-6, 1.0, term_run)
          : preference_actor_loss(kept, first, fixed_beta, prefs, 0.7, 1e-6, 1.0, term_run);
  backward_kept(f.pi, kept, f.actor_params.grads(), sample_run);
  return base + term;
}

TEST(LossGradient, OneKeptSampleServesTheActorLossAndTheGuidedTermInOneBackward) {
  const nn::testing::ReversedParallelFor reversed;
  for (const Eigen::Index first : {Eigen::Index(0), Eigen::Index(3), Eigen::Index(5)}) {
    for (const int blocks : {1, 4}) {
      for (const double fixed_beta : {-1.0, 0.4}) {
        Fixture f;
        KeptSample<double> kept;
        LossWorkspace<double> tapes, term;
        auto loss = [&] {
          f.actor_params.zero_grad();
          return combined_actor_loss(f, first, fixed_beta, kept, tapes, term, &reversed, blocks);
        };
        const double combined = loss();
        const Buffer<double> together = f.actor_params.grads();
        EXPECT_FALSE(kept.kept()) << "the backward spends the sample";
        expect_gradient(f.actor_params.values(), together, loss, "combined actor");

        // the two terms apart, the guided one on the same noise columns
        Transitions<double> prefs;
        f.batch.slice(first, kBatch - first, prefs);
        const Matrix<double> pref_noise = f.noise.rightCols(kBatch - first);
        f.actor_params.zero_grad();
        double apart = actor_loss(f.pi, f.q, f.batch.obs, 0.3, f.noise, f.actor_params.grads());
        apart += fixed_beta < 0 ? preference_actor_loss(f.pi, f.beta, prefs, 0.7, pref_noise,
                                                        f.actor_params.grads())
                                : preference_actor_loss(f.pi, fixed_beta, prefs, 0.7, pref_noise,
                                                        f.actor_params.grads());
        EXPECT_NEAR(combined, apart, 1e-12) << first << " " << blocks << " " << fixed_beta;
        for (std::size_t i = 0; i < together.size(); ++i) {
          ASSERT_NEAR(together[i], f.actor_params.grads()[i], 1e-12) << first << " " << blocks;
        }
        for (double g : f.gate_params.grads()) EXPECT_EQ(g, 0.0);
        for (double g : f.critic_params.grads()) EXPECT_EQ(g, 0.0);
      }
    }
  }
}

TEST(LossGradient, TheKeptSampleIsSpentByItsBackwardAndRefusesAnotherWorkspace) {
  Fixture f;
  KeptSample<double> kept;
  LossWorkspace<double> tapes, other;
  EXPECT_THROW(actor_loss_kept(f.pi, f.q, f.batch.obs, 0.3, f.noise, kept, kNoStatistic,
                               Execution<double>{}),
               std::logic_error)
      << "tapes in a temporary workspace would be gone before the backward";
  (void)actor_loss_kept(f.pi, f.q, f.batch.obs, 0.3, f.noise, kept, kNoStatistic,
                        Execution<double>{&tapes, nullptr, 2});
  EXPECT_THROW(backward_kept(f.pi, kept, f.actor_params.grads(), {&other, nullptr, 2}),
               std::logic_error);
  EXPECT_THROW(backward_kept(f.pi, kept, f.actor_params.grads(), {&tapes, nullptr, 3}),
               std::logic_error);
  backward_kept(f.pi, kept, f.actor_params.grads(), {&tapes, nullptr, 2});
  EXPECT_THROW(backward_kept(f.pi, kept, f.actor_params.grads(), {&tapes, nullptr, 2}),
               std::logic_error)
      << "spent";
  Transitions<double> prefs;
  f.batch.slice(2, kBatch - 2, prefs);
  (void)actor_loss_kept(f.pi, f.q, f.batch.obs, 0.3, f.noise, kept, kNoStatistic,
                        Execution<double>{&tapes, nullptr, 2});
  EXPECT_THROW((void)preference_actor_loss(kept, 3, f.beta, prefs, 0.7), std::logic_error)
      << "columns 3..7 of a sample of 6";
  EXPECT_THROW((void)preference_gate_loss(f.beta, f.q, kept, 3, prefs, f.gate_params.grads()),
               std::logic_error);
}

// The preference gate on the kept sample: a~_w is the sample's action and Q(s, a~_w) the value
// kept with it, so the fit equals the fresh-sample fit on the same noise columns.
TEST(LossGradient, PreferenceGateOnTheKeptSampleEqualsItsOwnSampleOnTheSameNoise) {
  for (const int blocks : {1, 4}) {
    Fixture f;
    KeptSample<double> kept;
    LossWorkspace<double> tapes;
    const Eigen::Index first = 2;
    (void)actor_loss_kept(f.pi, f.q, f.batch.obs, 0.3, f.noise, kept, kNoStatistic,
                          Execution<double>{&tapes, nullptr, blocks});
    Transitions<double> prefs;
    f.batch.slice(first, kBatch - first, prefs);
    const Matrix<double> pref_noise = f.noise.rightCols(kBatch - first);
    Matrix<double> kept_target, own_target;
    double kept_beta = 0, own_beta = 0;
    f.gate_params.zero_grad();
    const Execution<double> run{nullptr, nullptr, blocks};
    const double on_kept = preference_gate_loss(
        f.beta, f.q, kept, first, prefs, f.gate_params.grads(), &kept_target, &kept_beta, run);
    const Buffer<double> kept_grads = f.gate_params.grads();
    f.gate_params.zero_grad();
    const double own = preference_gate_loss(f.beta, f.pi, f.q, prefs, pref_noise,
                                            f.gate_params.grads(), &own_target, &own_beta, run);
    EXPECT_NEAR(on_kept, own, 1e-12);
    EXPECT_NEAR(kept_beta, own_beta, 1e-12);
    ASSERT_EQ(kept_target.cols(), own_target.cols());
    for (Eigen::Index c = 0; c < own_target.cols(); ++c) {
      EXPECT_NEAR(kept_target(0, c), own_target(0, c), 1e-12);
    }
    for (std::size_t i = 0; i < kept_grads.size(); ++i) {
      ASSERT_NEAR(kept_grads[i], f.gate_params.grads()[i], 1e-12);
    }
    auto loss = [&] {
      f.gate_params.zero_grad();
      return preference_gate_loss(f.beta, f.q, kept, first, prefs, f.gate_params.grads(),
                                  kNoTargets, kNoStatistic, run);
    };
    loss();
    const auto analytic = f.gate_params.grads();
    expect_gradient(f.gate_params.values(), analytic, loss, "preference gate on the kept sample");
  }
}

// The learner cuts its batches into column blocks run as parallel jobs (learner_setup's
// batch_blocks); the losses' gradients must still be exact, their values and gradients must agree
// with one block to rounding, and the order the blocks run in must change nothing at all.
TEST(LossGradient, InColumnBlocksRunInAnyOrder) {
  const nn::testing::ReversedParallelFor reversed;
  const auto configure = [&](Fixture& f, LossWorkspace<double>& ws, const ParallelFor* parallel,
                             int blocks) {
    f.exec.workspace = &ws;  // reused between calls, as the learner does
    f.exec.parallel = parallel;
    f.exec.blocks = blocks;
  };
  struct Case {
    const char* name;
    Parameters<double>& (*trained)(Fixture&);
    double (*loss)(Fixture&);
  };
  const Case cases[] = {
      {"critic", [](Fixture& f) -> Parameters<double>& { return f.critic_params; },
       [](Fixture& f) {
         return critic_loss(f.q, f.pi, f.batch, 0.2, 0.97, true, f.next_noise,
                            f.critic_params.grads(), f.exec);
       }},
      {"actor", [](Fixture& f) -> Parameters<double>& { return f.actor_params; },
       [](Fixture& f) {
         return actor_loss(f.pi, f.q, f.batch.obs, 0.3, f.noise, f.actor_params.grads(),
                           kNoStatistic, f.exec);
       }},
      {"online gate", [](Fixture& f) -> Parameters<double>& { return f.gate_params; },
       [](Fixture& f) {
         return online_gate_loss(f.beta, f.batch.obs, f.gate_params.grads(), kNoStatistic, f.exec);
       }},
      {"preference gate", [](Fixture& f) -> Parameters<double>& { return f.gate_params; },
       [](Fixture& f) {
         return preference_gate_loss(f.beta, f.pi, f.q, f.batch, f.noise, f.gate_params.grads(),
                                     kNoTargets, kNoStatistic, f.exec);
       }},
      {"gate-guided actor", [](Fixture& f) -> Parameters<double>& { return f.actor_params; },
       [](Fixture& f) {
         return preference_actor_loss(f.pi, f.beta, f.batch, 0.7, f.noise, f.actor_params.grads(),
                                      1e-6, 1.0, f.exec);
       }},
  };
  for (const Case& c : cases) {
    const auto run = [&](const ParallelFor* parallel, int blocks, Buffer<double>& grads) {
      Fixture f;
      LossWorkspace<double> ws;
      configure(f, ws, parallel, blocks);
      c.trained(f).zero_grad();
      const double value = c.loss(f);
      grads = c.trained(f).grads();
      return value;
    };
    Buffer<double> one, in_order, last_first;
    const double v1 = run(nullptr, 1, one);
    const double v4 = run(nullptr, 4, in_order);  // blocks of 1, 2, 1, 2 columns
    const double v4r = run(&reversed, 4, last_first);
    EXPECT_EQ(v4, v4r) << c.name;
    EXPECT_EQ(in_order, last_first) << c.name;
    EXPECT_NEAR(v1, v4, 1e-12) << c.name;
    for (std::size_t i = 0; i < one.size(); ++i) EXPECT_NEAR(one[i], in_order[i], 1e-12) << c.name;

    Fixture f;
    LossWorkspace<double> ws;
    configure(f, ws, &reversed, 4);
    auto loss = [&] {
      c.trained(f).zero_grad();
      return c.loss(f);
    };
    loss();
    const auto analytic = c.trained(f).grads();
    expect_gradient(c.trained(f).values(), analytic, loss, std::string(c.name) + " in blocks");
  }
}

}  // namespace
}  // namespace ohprl::learn
