// Every network's backward pass against central finite differences (double precision, relative
// error under 1e-6), for its parameters and its inputs.
#include <gtest/gtest.h>

#include "engine/core/random.h"
#include "engine/nn/critic.h"
#include "engine/nn/gate.h"
#include "engine/nn/mlp.h"
#include "engine/nn/policy.h"
#include "tests/engine/nn/gradient_check.h"

namespace ohprl::nn::testing {
namespace {

struct MlpCase {
  const char* name;
  bool layer_norm;
  Activation activation;
  std::vector<Eigen::Index> hidden;
};

class MlpGradient : public ::testing::TestWithParam<MlpCase> {};

TEST_P(MlpGradient, ParametersAndInputsMatchFiniteDifferences) {
  const MlpCase c = GetParam();
  RandomStream rng(11);
  Parameters<double> params;
  const Mlp<double> mlp(params, "m", MlpShape{4, c.hidden, 3, c.layer_norm, c.activation});
  mlp.initialize(params, rng);
  // perturb LayerNorm's scale and shift too, so their gradients are exercised
  for (double& v : params.values()) v += rng.uniform(-0.2, 0.2);
  Matrix<double> x = random_matrix(rng, 4, 5);
  const Matrix<double> w = random_matrix(rng, 3, 5);

  auto loss = [&] {
    MlpTape<double> tape;
    mlp.forward(params, x, tape);
    return (tape.output.array() * w.array()).sum();
  };
  MlpTape<double> tape;
  mlp.forward(params, x, tape);
  params.zero_grad();
  Matrix<double> dx;
  mlp.backward(params, tape, w, &dx, &params.grads());
  expect_gradient(params.values(), params.grads(), loss, std::string(c.name) + " params");

  std::vector<double> xs = flatten(x);
  auto input_loss = [&] {
    x = Eigen::Map<Matrix<double>>(xs.data(), 4, 5);
    return loss();
  };
  expect_gradient(xs, flatten(dx), input_loss, std::string(c.name) + " input");

  // into another buffer of the same layout: the same gradient, the parameters' own untouched
  Buffer<double> elsewhere(params.size(), 0.0);
  const auto own = params.grads();
  mlp.backward(params, tape, w, nullptr, &elsewhere);
  EXPECT_EQ(params.grads(), own);
  for (std::size_t i = 0; i < own.size(); ++i) EXPECT_NEAR(elsewhere[i], own[i], 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, MlpGradient,
    ::testing::Values(MlpCase{"tanh_layernorm", true, Activation::tanh, {6, 5}},
                      MlpCase{"relu_plain", false, Activation::relu, {6, 5}},
                      MlpCase{"tanh_plain", false, Activation::tanh, {7}},
                      MlpCase{"linear", true, Activation::tanh, {}}),
    [](const ::testing::TestParamInfo<MlpCase>& info) { return std::string(info.param.name); });

TEST(PolicyGradient, ActionAndLogProbabilityMatchFiniteDifferences) {
  RandomStream rng(12);
  Parameters<double> params;
  const TanhGaussianPolicy<double> policy(params, "pi", 4, 3, {6, 5});
  policy.initialize(params, rng);
  for (double& v : params.values()) v += rng.uniform(-0.1, 0.1);
  Matrix<double> obs = random_matrix(rng, 4, 6);
  Matrix<double> noise(3, 6);
  for (Eigen::Index k = 0; k < noise.size(); ++k) noise.data()[k] = rng.normal();
  const Matrix<double> wa = random_matrix(rng, 3, 6), wl = random_matrix(rng, 1, 6);

  auto loss = [&] {
    PolicySample<double> s;
    policy.sample(params, obs, noise, s);
    return (s.action.array() * wa.array()).sum() + (s.log_prob.array() * wl.array()).sum();
  };
  PolicySample<double> s;
  policy.sample(params, obs, noise, s);
  ASSERT_EQ(s.clipped.sum(), 0.0) << "keep sigma inside its clip range for this check";
  params.zero_grad();
  Matrix<double> d_obs;
  policy.backward(params, s, wa, wl, &d_obs, &params.grads());
  expect_gradient(params.values(), params.grads(), loss, "policy params");
  std::vector<double> xs = flatten(obs);
  auto input_loss = [&] {
    obs = Eigen::Map<Matrix<double>>(xs.data(), 4, 6);
    return loss();
  };
  expect_gradient(xs, flatten(d_obs), input_loss, "policy obs");
}

TEST(PolicyGradient, ClippedSigmaPassesNoGradientToItsLogAndMatchesFiniteDifferences) {
  RandomStream rng(16);
  Parameters<double> params;
  const TanhGaussianPolicy<double> policy(params, "pi", 3, 2, {5});
  policy.initialize(params, rng);
  // log sigma of the first action far above log 5: clipped; the second inside the range
  for (std::size_t i = 0; i < params.blocks().size(); ++i) {
    if (params.blocks()[i].name == "pi.output.bias") {
      params.value(i)(2, 0) = 4.0;
      params.value(i)(3, 0) = -0.5;
    }
  }
  const Matrix<double> obs = random_matrix(rng, 3, 4, 0.1);
  Matrix<double> noise(2, 4);
  for (Eigen::Index k = 0; k < noise.size(); ++k) noise.data()[k] = rng.normal();
  const Matrix<double> wa = random_matrix(rng, 2, 4), wl = random_matrix(rng, 1, 4);
  auto loss = [&] {
    PolicySample<double> s;
    policy.sample(params, obs, noise, s);
    return (s.action.array() * wa.array()).sum() + (s.log_prob.array() * wl.array()).sum();
  };
  PolicySample<double> s;
  policy.sample(params, obs, noise, s);
  ASSERT_EQ(s.clipped.row(0).sum(), 4.0);
  ASSERT_EQ(s.clipped.row(1).sum(), 0.0);
  EXPECT_DOUBLE_EQ(s.sigma(0, 0), TanhGaussianPolicy<double>::kMaxSigma);
  params.zero_grad();
  policy.backward(params, s, wa, wl, nullptr, &params.grads());
  for (std::size_t i = 0; i < params.blocks().size(); ++i) {
    if (params.blocks()[i].name == "pi.output.bias") {
      EXPECT_EQ(params.grad(i)(2, 0), 0.0);  // the clipped log sigma
      EXPECT_NE(params.grad(i)(3, 0), 0.0);
    }
  }
  expect_gradient(params.values(), params.grads(), loss, "clipped policy params");
}

TEST(PolicyGradient, LogProbabilityIsTheDensityOfTheSquashedGaussian) {
  // one dimension, one sample: compare with the change-of-variables formula computed directly
  RandomStream rng(13);
  Parameters<double> params;
  const TanhGaussianPolicy<double> policy(params, "pi", 2, 1, {});
  policy.initialize(params, rng);
  const Matrix<double> obs = random_matrix(rng, 2, 1);
  Matrix<double> noise(1, 1);
  noise(0, 0) = 0.7;
  PolicySample<double> s;
  policy.sample(params, obs, noise, s);
  const double mu = s.mean(0, 0), sigma = s.sigma(0, 0);
  const double u = mu + sigma * 0.7;
  const double density_u =
      std::exp(-0.5 * 0.7 * 0.7) / (sigma * std::sqrt(2 * 3.14159265358979323846));
  const double expected = std::log(density_u / (1 - std::tanh(u) * std::tanh(u)));
  EXPECT_NEAR(s.log_prob(0, 0), expected, 1e-12);
  EXPECT_NEAR(s.action(0, 0), std::tanh(u), 1e-15);
  // far in the tail the log-probability stays finite
  noise(0, 0) = 40.0;
  policy.sample(params, obs, noise, s);
  EXPECT_TRUE(std::isfinite(s.log_prob(0, 0)));
}

// members in order, and as jobs run last first
const ReversedParallelFor kReversed;
const ParallelFor* const kMemberOrders[] = {nullptr, &kReversed};

TEST(CriticGradient, EnsembleParametersAndActionMatchFiniteDifferences) {
  for (const ParallelFor* parallel : kMemberOrders) {
    RandomStream rng(14);
    Parameters<double> params;
    const CriticEnsemble<double> critic(params, "q", 4, 3, 2, {6, 5});
    critic.initialize(params, rng);
    for (double& v : params.values()) v += rng.uniform(-0.1, 0.1);
    const Matrix<double> obs = random_matrix(rng, 4, 5);
    Matrix<double> action = random_matrix(rng, 3, 5);
    const Matrix<double> w = random_matrix(rng, 2, 5);
    auto loss = [&] {
      CriticTapes<double> t;
      critic.forward(params, obs, action, t, parallel);
      return (t.q.array() * w.array()).sum();
    };
    CriticTapes<double> tapes;
    critic.forward(params, obs, action, tapes, parallel);
    params.zero_grad();
    Matrix<double> d_action;
    critic.backward(params, tapes, w, &d_action, &params.grads(), parallel);
    const std::string what = parallel == nullptr ? "critic, " : "critic members reversed, ";
    expect_gradient(params.values(), params.grads(), loss, what + "params");
    std::vector<double> as = flatten(action);
    auto action_loss = [&] {
      action = Eigen::Map<Matrix<double>>(as.data(), 3, 5);
      return loss();
    };
    expect_gradient(as, flatten(d_action), action_loss, what + "action");
  }
}

TEST(GateGradient, ParametersMatchFiniteDifferencesAndBetaIsInTheOpenUnitInterval) {
  RandomStream rng(15);
  Parameters<double> params;
  const Gate<double> gate(params, "beta", 4, {6, 5});
  gate.initialize(params, rng);
  for (double& v : params.values()) v += rng.uniform(-0.1, 0.1);
  const Matrix<double> obs = random_matrix(rng, 4, 5, 3.0);
  const Matrix<double> w = random_matrix(rng, 1, 5);
  auto loss = [&] {
    GateTape<double> t;
    gate.forward(params, obs, t);
    return (t.beta.array() * w.array()).sum();
  };
  GateTape<double> tape;
  gate.forward(params, obs, tape);
  EXPECT_GT(tape.beta.minCoeff(), 0.0);
  EXPECT_LT(tape.beta.maxCoeff(), 1.0);
  params.zero_grad();
  gate.backward(params, tape, w, &params.grads());
  expect_gradient(params.values(), params.grads(), loss, "gate params");
}

}  // namespace
}  // namespace ohprl::nn::testing
