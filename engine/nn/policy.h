// The actor: a tanh-squashed diagonal Gaussian over normalised actions in (-1, 1)^A, with
// reparameterised sampling a = tanh(mu + sigma * eps) and its exact log-probability
//   log pi(a|s) = sum_j [ log N(u_j; mu_j, sigma_j) - log(1 - tanh(u_j)^2) ],
// where log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)) keeps it finite for large |u|.
// sigma = exp(log_sigma) clipped to [1e-5, 5] as in HIL-SERL (std_parameterization "exp").
#pragma once

#include <cmath>

#include "engine/nn/mlp.h"

namespace ohprl::nn {

template <class T>
struct PolicySample {
  MlpTape<T> tape;
  Matrix<T> mean;      // A x B
  Matrix<T> sigma;     // A x B
  Matrix<T> clipped;   // A x B: 1 where sigma hit its limits (no gradient to log_sigma)
  Matrix<T> noise;     // A x B: eps
  Matrix<T> action;    // A x B: tanh(u)
  Matrix<T> log_prob;  // 1 x B
  // scratch: u = mu + sigma eps, the Gaussian term, log(1 - tanh(u)^2); backward's gradients
  Matrix<T> log_sigma, u, gaussian, log_one_minus_tanh2, d_u, d_sigma, d_out;
};

template <class T>
class TanhGaussianPolicy {
 public:
  static constexpr double kMinSigma = 1e-5;
  static constexpr double kMaxSigma = 5.0;

  TanhGaussianPolicy(Parameters<T>& params, const std::string& name, Eigen::Index observations,
                     Eigen::Index actions, std::vector<Eigen::Index> hidden, bool layer_norm = true,
                     Precision precision = Precision::fp32)
      : actions_(actions),
        trunk_(params, name,
               MlpShape{observations, std::move(hidden), 2 * actions, layer_norm, Activation::tanh,
                        precision}) {}

  [[nodiscard]] Eigen::Index actions() const noexcept { return actions_; }
  [[nodiscard]] Eigen::Index observations() const noexcept { return trunk_.shape().inputs; }
  void initialize(Parameters<T>& params, RandomStream& rng) const {
    trunk_.initialize(params, rng);
  }

  /// Samples actions for the observation columns with the given standard-normal noise (A x B).
  /// Every intermediate lives in `out`: a sample reused on batches of one size allocates nothing.
  void sample(const Parameters<T>& params, const Matrix<T>& obs, const Matrix<T>& noise,
              PolicySample<T>& out) const {
    trunk_.forward(params, obs, out.tape);
    out.mean = out.tape.output.topRows(actions_);
    // exp of a contiguous copy: Eigen's vectorised and scalar exp differ in the last bit, and
    // which elements each gets depends on the operand's alignment
    out.log_sigma = out.tape.output.bottomRows(actions_);
    out.sigma = out.log_sigma.array().exp();
    out.clipped = ((out.sigma.array() < T(kMinSigma)) || (out.sigma.array() > T(kMaxSigma)))
                      .template cast<T>();
    out.sigma = out.sigma.array().max(T(kMinSigma)).min(T(kMaxSigma));
    out.noise = noise;
    out.u = out.mean.array() + out.sigma.array() * noise.array();
    out.action = out.u.array().tanh();
    const T half_log_two_pi = T(0.5 * std::log(2.0 * 3.14159265358979323846));
    out.gaussian = -T(0.5) * noise.array().square() - out.sigma.array().log() - half_log_two_pi;
    // softplus(-2u) written to avoid overflow, then log(1 - tanh(u)^2) in place
    out.log_one_minus_tanh2 =
        (-T(2) * out.u).array().max(T(0)) + (-(T(2) * out.u).array().abs()).exp().log1p();
    out.log_one_minus_tanh2 =
        T(2) * (T(std::log(2.0)) - out.u.array() - out.log_one_minus_tanh2.array());
    out.log_prob = (out.gaussian - out.log_one_minus_tanh2).colwise().sum();
  }

  /// The mean action tanh(mu): the deterministic policy used for evaluation. Reusing `tape`
  /// across calls avoids allocating.
  void mean_action(const Parameters<T>& params, const Matrix<T>& obs, Matrix<T>& action,
                   MlpTape<T>& tape) const {
    trunk_.forward(params, obs, tape);
    action = tape.output.topRows(actions_).array().tanh();
  }
  void mean_action(const Parameters<T>& params, const Matrix<T>& obs, Matrix<T>& action) const {
    MlpTape<T> tape;
    mean_action(params, obs, action, tape);
  }

  /// Accumulates parameter gradients from d(loss)/d(action) (A x B) and d(loss)/d(log_prob)
  /// (1 x B), through the reparameterisation, into `gradient` (a buffer of the parameters'
  /// layout); writes d(loss)/d(obs) when d_obs is not null.
  void backward(const Parameters<T>& params, PolicySample<T>& s, const Matrix<T>& d_action,
                const Matrix<T>& d_log_prob, Matrix<T>* d_obs, Buffer<T>* gradient) const {
    const auto a = s.action.array();
    const auto dlp = d_log_prob.replicate(actions_, 1).array();
    // d/du of tanh(u) is 1 - a^2; of -log(1 - tanh(u)^2) is 2a
    s.d_u = d_action.array() * (T(1) - a.square()) + dlp * T(2) * a;
    // u = mu + sigma eps; the Gaussian term depends on sigma only through -log(sigma)
    s.d_sigma = s.d_u.array() * s.noise.array() - dlp / s.sigma.array();
    s.d_out.resize(2 * actions_, s.mean.cols());
    s.d_out.topRows(actions_) = s.d_u;
    s.d_out.bottomRows(actions_) = s.d_sigma.array() * s.sigma.array() * (T(1) - s.clipped.array());
    trunk_.backward(params, s.tape, s.d_out, d_obs, gradient);
  }

 private:
  Eigen::Index actions_;
  Mlp<T> trunk_;
};

}  // namespace ohprl::nn
