// The losses of OHP-RL (../shared/paper/ohp-rl.tex, "Method"), as free functions over the
// networks and a batch. Each returns its value and accumulates the gradient of exactly the
// parameters it trains; everything else it uses is held fixed (the targets carry no gradient).
// Columns are transitions. Where the paper is silent, HIL-SERL's choices (named below).
#pragma once

#include <cmath>

#include "engine/nn/critic.h"
#include "engine/nn/gate.h"
#include "engine/nn/policy.h"

namespace ohprl::learn {

using nn::Matrix;
using nn::Parameters;

template <class T>
struct Transitions {
  Matrix<T> obs;       // S x B
  Matrix<T> action;    // A x B (for preference tuples: the preferred action a_p)
  Matrix<T> reward;    // 1 x B
  Matrix<T> done;      // 1 x B: 1 where the episode terminated (not truncated)
  Matrix<T> next_obs;  // S x B
  Matrix<T> weak_action;  // A x B, preference tuples only: the rejected a_w
  [[nodiscard]] Eigen::Index size() const { return obs.cols(); }
};

/// The tapes every loss keeps between its forward and backward passes. Held by the learner and
/// reused every iteration, the networks allocate nothing in steady state; a loss called without
/// one uses a temporary.
template <class T>
struct LossWorkspace {
  nn::PolicySample<T> next, actor, proposal, guided;
  nn::CriticTapes<T> target, current, actor_q, preferred, proposed;
  nn::GateTape<T> online_gate, preference_gate, guided_gate;
  Matrix<T> d_action;
};

template <class T>
struct Networks {
  const nn::TanhGaussianPolicy<T>& actor;
  Parameters<T>& actor_params;
  const nn::CriticEnsemble<T>& critic;
  Parameters<T>& critic_params;
  const Parameters<T>& target_params;
  const nn::Gate<T>& gate;
  Parameters<T>& gate_params;
  LossWorkspace<T>* workspace = nullptr;
  nn::Execution execution;  // critic members and batch column blocks as parallel jobs
};

// the caller's workspace, or `local` when it gave none
template <class T>
LossWorkspace<T>& workspace_of(const Networks<T>& n, LossWorkspace<T>& local) {
  return n.workspace != nullptr ? *n.workspace : local;
}

template <class T>
Matrix<T> ensemble_mean(const Matrix<T>& q) {
  return q.colwise().mean();
}

/// Soft Bellman residual, averaged over the ensemble and the batch:
///   y = r + gamma (1 - d) (min_i Qbar_i(s', a') - [backup_entropy] alpha log pi(a'|s')),
///   a' ~ pi(.|s') with `next_noise`. The min over target critics is HIL-SERL's; the entropy term
/// is the paper's equation (HIL-SERL drops it: backup_entropy false there).
template <class T>
T critic_loss(const Networks<T>& n, const Transitions<T>& batch, T alpha, T gamma,
              bool backup_entropy, const Matrix<T>& next_noise) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = workspace_of(n, local);
  nn::PolicySample<T>& next = ws.next;
  n.actor.sample(n.actor_params, batch.next_obs, next_noise, next, n.execution);
  nn::CriticTapes<T>& target = ws.target;
  n.critic.forward(n.target_params, batch.next_obs, next.action, target, n.execution);
  Matrix<T> next_value = target.q.colwise().minCoeff();
  if (backup_entropy) next_value -= alpha * next.log_prob;
  const Matrix<T> y = batch.reward.array() + gamma * (T(1) - batch.done.array()) * next_value.array();

  nn::CriticTapes<T>& tapes = ws.current;
  n.critic.forward(n.critic_params, batch.obs, batch.action, tapes, n.execution);
  const Matrix<T> error = tapes.q.rowwise() - y.row(0);
  const T count = T(tapes.q.size());
  n.critic.backward(n.critic_params, tapes, T(2) / count * error, nullptr, true, n.execution);
  return error.squaredNorm() / count;
}

/// alpha log pi(a|s) - mean_i Q_i(s, a), a ~ pi(.|s) reparameterised with `noise`, averaged over
/// the batch. The ensemble mean follows HIL-SERL. `entropy` receives -mean log pi (for the
/// temperature).
template <class T>
T actor_loss(const Networks<T>& n, const Matrix<T>& obs, T alpha, const Matrix<T>& noise,
             T* entropy = nullptr) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = workspace_of(n, local);
  nn::PolicySample<T>& s = ws.actor;
  n.actor.sample(n.actor_params, obs, noise, s, n.execution);
  nn::CriticTapes<T>& tapes = ws.actor_q;
  n.critic.forward(n.critic_params, obs, s.action, tapes, n.execution);
  const T batch = T(obs.cols());
  const Matrix<T> d_q = Matrix<T>::Constant(tapes.q.rows(), tapes.q.cols(), -T(1) / T(tapes.q.size()));
  Matrix<T>& d_action = ws.d_action;
  n.critic.backward(n.critic_params, tapes, d_q, &d_action, /*param_grads=*/false, n.execution);
  n.actor.backward(n.actor_params, s, d_action, Matrix<T>::Constant(1, obs.cols(), alpha / batch),
                   nullptr, n.execution);
  if (entropy != nullptr) *entropy = -s.log_prob.mean();
  return alpha * s.log_prob.mean() - tapes.q.mean();
}

/// The temperature's loss alpha (H - H_target), alpha = softplus(rho) (HIL-SERL's
/// GeqLagrangeMultiplier): returns the loss and writes d loss / d rho.
template <class T>
T temperature_loss(T rho, T entropy, T target_entropy, T* d_rho) {
  const T alpha = std::log1p(std::exp(-std::abs(rho))) + std::max(rho, T(0));
  const T sigmoid = T(1) / (T(1) + std::exp(-rho));
  *d_rho = sigmoid * (entropy - target_entropy);
  return alpha * (entropy - target_entropy);
}

/// Online gate regularisation: mean beta(s)^2 over online states. `mean_beta` receives mean
/// beta when not null.
template <class T>
T online_gate_loss(const Networks<T>& n, const Matrix<T>& obs, T* mean_beta = nullptr) {
  LossWorkspace<T> local;
  nn::GateTape<T>& tape = workspace_of(n, local).online_gate;
  n.gate.forward(n.gate_params, obs, tape, n.execution);
  const T batch = T(obs.cols());
  n.gate.backward(n.gate_params, tape, T(2) / batch * tape.beta, n.execution);
  if (mean_beta != nullptr) *mean_beta = tape.beta.mean();
  return tape.beta.squaredNorm() / batch;
}

/// Preference gate fit: mean (beta(s) - sigma(Q(s, a_p) - Q(s, a~_w)))^2 over preference
/// states, a~_w ~ pi(.|s) freshly sampled with `noise`. Q is the ensemble mean, the value the
/// actor climbs (an ensemble min would be pessimistic about both actions alike). The target
/// carries no gradient. `target` receives the targets (1 x B) when not null.
template <class T>
T preference_gate_loss(const Networks<T>& n, const Transitions<T>& prefs, const Matrix<T>& noise,
                       Matrix<T>* target = nullptr, T* mean_beta = nullptr) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = workspace_of(n, local);
  nn::PolicySample<T>& s = ws.proposal;
  n.actor.sample(n.actor_params, prefs.obs, noise, s, n.execution);
  nn::CriticTapes<T>& preferred = ws.preferred;
  nn::CriticTapes<T>& proposed = ws.proposed;
  n.critic.forward(n.critic_params, prefs.obs, prefs.action, preferred, n.execution);
  n.critic.forward(n.critic_params, prefs.obs, s.action, proposed, n.execution);
  const Matrix<T> advantage = ensemble_mean(preferred.q) - ensemble_mean(proposed.q);
  const Matrix<T> goal = (T(1) / (T(1) + (-advantage.array()).exp())).matrix();
  nn::GateTape<T>& tape = ws.preference_gate;
  n.gate.forward(n.gate_params, prefs.obs, tape, n.execution);
  const T batch = T(prefs.size());
  const Matrix<T> error = tape.beta - goal;
  n.gate.backward(n.gate_params, tape, T(2) / batch * error, n.execution);
  if (target != nullptr) *target = goal;
  if (mean_beta != nullptr) *mean_beta = tape.beta.mean();
  return error.squaredNorm() / batch;
}

/// Gate-guided actor loss: lambda mean beta(s) (||a~ - a_p|| - ||a~ - a_w||), a~ ~ pi(.|s)
/// reparameterised with `noise`, beta detached. The norms are smoothed by `epsilon` so the
/// gradient exists where a~ meets a_p or a_w.
template <class T>
T preference_actor_loss(const Networks<T>& n, const Transitions<T>& prefs, T lambda,
                        const Matrix<T>& noise, T epsilon = T(1e-6)) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = workspace_of(n, local);
  nn::PolicySample<T>& s = ws.guided;
  n.actor.sample(n.actor_params, prefs.obs, noise, s, n.execution);
  nn::GateTape<T>& gate = ws.guided_gate;
  n.gate.forward(n.gate_params, prefs.obs, gate, n.execution);
  const Matrix<T> to_preferred = s.action - prefs.action;
  const Matrix<T> to_weak = s.action - prefs.weak_action;
  const Matrix<T> norm_p = (to_preferred.colwise().squaredNorm().array() + epsilon * epsilon).sqrt();
  const Matrix<T> norm_w = (to_weak.colwise().squaredNorm().array() + epsilon * epsilon).sqrt();
  const T batch = T(prefs.size());
  const Matrix<T> weight = (lambda / batch * gate.beta.array()).matrix();
  const Matrix<T> d_action =
      (to_preferred.array().rowwise() * (weight.array() / norm_p.array()).row(0) -
       to_weak.array().rowwise() * (weight.array() / norm_w.array()).row(0))
          .matrix();
  n.actor.backward(n.actor_params, s, d_action, Matrix<T>::Zero(1, prefs.size()), nullptr,
                   n.execution);
  return (weight.array() * (norm_p.array() - norm_w.array())).sum();
}

}  // namespace ohprl::learn
