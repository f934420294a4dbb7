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
  Matrix<T> mean;     // A x B
  Matrix<T> sigma;    // A x B
  Matrix<T> clipped;  // A x B: 1 where sigma hit its limits (no gradient to log_sigma)
  Matrix<T> noise;    // A x B: eps
  Matrix<T> action;   // A x B: tanh(u)
  Matrix<T> log_prob;  // 1 x B
};

template <class T>
class TanhGaussianPolicy {
 public:
  static constexpr double kMinSigma = 1e-5;
  static constexpr double kMaxSigma = 5.0;

  TanhGaussianPolicy(Parameters<T>& params, const std::string& name, Eigen::Index observations,
                     Eigen::Index actions, std::vector<Eigen::Index> hidden, bool layer_norm = true)
      : actions_(actions),
        trunk_(params, name, MlpShape{observations, std::move(hidden), 2 * actions, layer_norm}) {}

  [[nodiscard]] Eigen::Index actions() const noexcept { return actions_; }
  void initialize(Parameters<T>& params, RandomStream& rng) const { trunk_.initialize(params, rng); }

  /// Samples actions for the observation columns with the given standard-normal noise (A x B).
  void sample(const Parameters<T>& params, const Matrix<T>& obs, const Matrix<T>& noise,
              PolicySample<T>& out) const {
    trunk_.forward(params, obs, out.tape);
    out.mean = out.tape.output.topRows(actions_);
    const Matrix<T> log_sigma = out.tape.output.bottomRows(actions_);
    out.sigma = log_sigma.array().exp();
    out.clipped = ((out.sigma.array() < T(kMinSigma)) || (out.sigma.array() > T(kMaxSigma)))
                      .template cast<T>();
    out.sigma = out.sigma.array().max(T(kMinSigma)).min(T(kMaxSigma));
    out.noise = noise;
    const Matrix<T> u = out.mean.array() + out.sigma.array() * noise.array();
    out.action = u.array().tanh();
    const T half_log_two_pi = T(0.5 * std::log(2.0 * 3.14159265358979323846));
    const Matrix<T> gaussian = -T(0.5) * noise.array().square() - out.sigma.array().log() - half_log_two_pi;
    // softplus(-2u) written to avoid overflow
    const Matrix<T> softplus = (-T(2) * u).array().max(T(0)) +
                               (-(T(2) * u).array().abs()).exp().log1p();
    const Matrix<T> log_one_minus_tanh2 = T(2) * (T(std::log(2.0)) - u.array() - softplus.array());
    out.log_prob = (gaussian - log_one_minus_tanh2).colwise().sum();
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
  /// (1 x B), through the reparameterisation, into `gradient` (null: the parameters' own);
  /// writes d(loss)/d(obs) when d_obs is not null.
  void backward(Parameters<T>& params, PolicySample<T>& s, const Matrix<T>& d_action,
                const Matrix<T>& d_log_prob, Matrix<T>* d_obs = nullptr,
                Buffer<T>* gradient = nullptr) const {
    const auto a = s.action.array();
    const auto dlp = d_log_prob.replicate(actions_, 1).array();
    // d/du of tanh(u) is 1 - a^2; of -log(1 - tanh(u)^2) is 2a
    const Matrix<T> du = d_action.array() * (T(1) - a.square()) + dlp * T(2) * a;
    // u = mu + sigma eps; the Gaussian term depends on sigma only through -log(sigma)
    const Matrix<T> d_sigma = du.array() * s.noise.array() - dlp / s.sigma.array();
    Matrix<T> d_out(2 * actions_, s.mean.cols());
    d_out.topRows(actions_) = du;
    d_out.bottomRows(actions_) = d_sigma.array() * s.sigma.array() * (T(1) - s.clipped.array());
    trunk_.backward(params, s.tape, d_out, d_obs, true, gradient);
  }

 private:
  Eigen::Index actions_;
  Mlp<T> trunk_;
};

}  // namespace ohprl::nn
