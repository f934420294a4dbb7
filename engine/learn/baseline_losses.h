// The losses the baselines add to, or put in place of, OHP-RL's (../shared/notes/baselines.md),
// in the style of ohp_losses.h: free functions over network views and a batch, each returning
// its value and accumulating the gradient of exactly the parameters it trains into the buffer
// it is given; batches cut into column blocks (Execution) with every intermediate in a
// LossWorkspace. Each is checked against finite differences (tests/systems/learn/).
//
// Masks are 1 x B rows of 0/1: which columns a term applies to (HACO's takeover rows, PVP*'s
// segment onsets). A mean "over masked rows" divides by their count and is 0 without any.
#pragma once

#include <algorithm>
#include <cmath>

#include "engine/learn/ohp_losses.h"

namespace ohprl::learn {

/// HACO's proxy value term, added to the critic's loss: -weight mean_{i,b} mask_b (Q_i(s, a_p) -
/// Q_i(s, a_w)), over every column of the batch (unmasked columns count in the mean, as in
/// HACO's code, where the agent's own rows have no takeover). Raises the operator's action's
/// value over the policy's where a person took over. Trains the critic.
template <class T>
T proxy_value_loss(const Critic<T>& critic, const Transitions<T>& batch, const Matrix<T>& mask,
                   T weight, Buffer<T>& gradient, const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  const T count = T(critic.ensemble.size()) * T(batch.size());
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, batch.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        batch.slice(begin, size, w.batch);
        w.weight = mask.middleCols(begin, size);
        critic.ensemble.forward(critic.params, w.batch.obs, w.batch.action, w.first, run.parallel);
        critic.ensemble.forward(critic.params, w.batch.obs, w.batch.weak_action, w.second,
                                run.parallel);
        // d/dQ(s, a_p) = -weight mask / count, d/dQ(s, a_w) = +weight mask / count
        w.d_q = w.weight.replicate(critic.ensemble.size(), 1) * (-weight / count);
        critic.ensemble.backward(critic.params, w.first, w.d_q, nullptr, into, run.parallel);
        w.d_q = -w.d_q;
        critic.ensemble.backward(critic.params, w.second, w.d_q, nullptr, into, run.parallel);
        w.error = w.first.q - w.second.q;  // N x size
        return -weight * (w.error.array().rowwise() * w.weight.array().row(0)).sum() / count;
      });
}

/// How PVP*'s alignment is averaged: over the masked rows (each onset weighs 1 / onsets), or
/// over the whole batch (PVP's code: its mean over rows times the batch's takeover fraction,
/// pvp/pvp_td3.py:103-119, so each onset weighs 1 / batch).
enum class AlignmentMean { over_onsets, over_batch };

/// PVP*'s value alignment (the OHP-RL paper's variant of PVP): weight times the mean (`mean`)
/// over members and masked rows (the first step of each takeover segment) of (Q_i(s, a_p) -
/// bound)^2 + (Q_i(s, a_w) + bound)^2. Trains the critic.
template <class T>
T value_alignment_loss(const Critic<T>& critic, const Transitions<T>& batch, const Matrix<T>& mask,
                       T bound, T weight, AlignmentMean mean, Buffer<T>& gradient,
                       const Execution<T>& run = {}) {
  const T rows = mask.sum();
  if (rows <= T(0)) return T(0);
  LossWorkspace<T> local;
  const T count =
      T(critic.ensemble.size()) * (mean == AlignmentMean::over_batch ? T(batch.size()) : rows);
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, batch.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        batch.slice(begin, size, w.batch);
        w.weight = mask.middleCols(begin, size);
        critic.ensemble.forward(critic.params, w.batch.obs, w.batch.action, w.first, run.parallel);
        critic.ensemble.forward(critic.params, w.batch.obs, w.batch.weak_action, w.second,
                                run.parallel);
        T sum = 0;
        for (const auto& [tapes, target] : {std::pair{&w.first, bound}, {&w.second, -bound}}) {
          w.error = (tapes->q.array() - target).matrix();
          w.error.array().rowwise() *= w.weight.array().row(0);  // unmasked rows: no term
          sum += w.error.squaredNorm();
          w.d_q = T(2) * weight / count * w.error;
          critic.ensemble.backward(critic.params, *tapes, w.d_q, nullptr, into, run.parallel);
        }
        return weight * sum / count;
      });
}

/// HACO's cost critic, a twin ensemble on (s, a_n), a_n the policy's action (the weak action on
/// takeover rows, the executed one elsewhere): mean over members and rows of (Qc_j(s, a_n) -
/// y_c)^2, y_c = c + gamma (1 - d) min_j Qcbar_j(s', a'), a' ~ pi(.|s') with `next_noise`, no
/// entropy term. `agent_action` is a_n (A x B), `cost` c (1 x B). Trains the cost critic.
template <class T>
T cost_critic_loss(const Critic<T>& cost, const Actor<T>& actor, const Transitions<T>& batch,
                   const Matrix<T>& agent_action, const Matrix<T>& cost_row, T gamma,
                   const Matrix<T>& next_noise, Buffer<T>& gradient, const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  const T count = T(cost.ensemble.size()) * T(batch.size());
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, batch.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        batch.slice(begin, size, w.batch);
        const Transitions<T>& b = w.batch;
        w.noise = next_noise.middleCols(begin, size);
        actor.policy.sample(actor.params, b.next_obs, w.noise, w.sample);
        cost.ensemble.forward(cost.target, b.next_obs, w.sample.action, w.first, run.parallel);
        w.per_column = w.first.q.colwise().minCoeff();
        w.per_column = cost_row.middleCols(begin, size).array() +
                       gamma * (T(1) - b.done.array()) * w.per_column.array();
        w.d_action = agent_action.middleCols(begin, size);
        cost.ensemble.forward(cost.params, b.obs, w.d_action, w.second, run.parallel);
        w.error = w.second.q.rowwise() - w.per_column.row(0);
        w.d_q = T(2) / count * w.error;
        cost.ensemble.backward(cost.params, w.second, w.d_q, nullptr, into, run.parallel);
        return w.error.squaredNorm() / count;
      });
}

/// HACO's cost term of the actor's loss: mean_b min_j Qc_j(s, a~), a~ ~ pi(.|s) reparameterised
/// with `noise` (the policy avoids what the person took over for). Trains the actor.
template <class T>
T cost_actor_loss(const Actor<T>& actor, const Critic<T>& cost, const Matrix<T>& obs,
                  const Matrix<T>& noise, Buffer<T>& gradient, const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  const T batch = T(obs.cols());
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        w.obs = obs.middleCols(begin, size);
        w.noise = noise.middleCols(begin, size);
        actor.policy.sample(actor.params, w.obs, w.noise, w.sample);
        cost.ensemble.forward(cost.params, w.obs, w.sample.action, w.first, run.parallel);
        // the gradient flows through the member that is the minimum, column by column
        w.d_q.setZero(w.first.q.rows(), size);
        T sum = 0;
        for (Eigen::Index c = 0; c < size; ++c) {
          Eigen::Index lowest = 0;
          sum += w.first.q.col(c).minCoeff(&lowest);
          w.d_q(lowest, c) = T(1) / batch;
        }
        cost.ensemble.backward(cost.params, w.first, w.d_q, &w.d_action, nullptr, run.parallel);
        w.d_log_prob.setZero(1, size);
        actor.policy.backward(actor.params, w.sample, w.d_action, w.d_log_prob, nullptr, into);
        return sum / batch;
      });
}

/// Behaviour cloning of the preferred action by the policy's mean (HG-DAgger as HACO's code
/// trains it, and HIL-SERL's BC logs it): mean_b ||tanh(mu(s)) - a_p||^2. The policy's sigma
/// gets no gradient. Trains the actor.
template <class T>
T mean_imitation_loss(const Actor<T>& actor, const Matrix<T>& obs, const Matrix<T>& target,
                      Buffer<T>& gradient, const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  const T batch = T(obs.cols());
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        w.obs = obs.middleCols(begin, size);
        w.noise.setZero(actor.policy.actions(), size);  // a = tanh(mu): the mean
        actor.policy.sample(actor.params, w.obs, w.noise, w.sample);
        w.error = w.sample.action - target.middleCols(begin, size);
        w.d_action = T(2) / batch * w.error;
        w.d_log_prob.setZero(1, size);
        actor.policy.backward(actor.params, w.sample, w.d_action, w.d_log_prob, nullptr, into);
        return w.error.squaredNorm() / batch;
      });
}

/// A Gaussian over actions with mean tanh(m(s)) and sigma(s) = min(exp(l(s)), max_sigma), from an
/// MLP whose outputs are m (first A rows) and l (next A): SiLRI's imitation actor pi_E.
template <class T>
struct GaussianPolicy {
  const nn::Mlp<T>& mlp;
  const Parameters<T>& params;
  Eigen::Index actions = 0;
  T max_sigma = T(2);
};

/// -log pi_E(a|s) up to a constant, averaged over the batch: sum_j (a_j - mu_j)^2 / (2 sigma_j^2)
/// + log sigma_j. Trains the Gaussian policy's MLP.
template <class T>
T gaussian_nll_loss(const GaussianPolicy<T>& pi, const Matrix<T>& obs, const Matrix<T>& actions,
                    Buffer<T>& gradient, const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  const T batch = T(obs.cols());
  const Eigen::Index a = pi.actions;
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        w.obs = obs.middleCols(begin, size);
        pi.mlp.forward(pi.params, w.obs, w.sample.tape);
        const Matrix<T>& out = w.sample.tape.output;
        w.d_action.resize(2 * a, size);  // d loss / d (m, l)
        T sum = 0;
        for (Eigen::Index c = 0; c < size; ++c) {
          for (Eigen::Index j = 0; j < a; ++j) {
            const T mu = std::tanh(out(j, c));
            const T raw = std::exp(out(a + j, c));
            const bool clipped = raw > pi.max_sigma;
            const T sigma = clipped ? pi.max_sigma : raw;
            const T diff = actions(j, begin + c) - mu;
            sum += diff * diff / (T(2) * sigma * sigma) + std::log(sigma);
            w.d_action(j, c) = -diff / (sigma * sigma) * (T(1) - mu * mu) / batch;
            // d/dl of (diff^2 / 2 sigma^2 + log sigma) with sigma = exp(l): 1 - diff^2/sigma^2
            w.d_action(a + j, c) = clipped ? T(0) : (T(1) - diff * diff / (sigma * sigma)) / batch;
          }
        }
        pi.mlp.backward(pi.params, w.sample.tape, w.d_action, nullptr, into);
        return sum / batch;
      });
}

/// pi_E's mean tanh(m(s)) and the sum over actions of its sigma, per column (for SiLRI's
/// constraint), into `mean` (A x B) and `sigma_sum` (1 x B).
template <class T>
void gaussian_mean_and_spread(const GaussianPolicy<T>& pi, const Matrix<T>& obs,
                              nn::MlpTape<T>& tape, Matrix<T>& mean, Matrix<T>& sigma_sum) {
  pi.mlp.forward(pi.params, obs, tape);
  const Matrix<T>& out = tape.output;
  mean.resize(pi.actions, obs.cols());
  sigma_sum.setZero(1, obs.cols());
  for (Eigen::Index c = 0; c < obs.cols(); ++c) {
    for (Eigen::Index j = 0; j < pi.actions; ++j) {
      mean(j, c) = std::tanh(out(j, c));
      sigma_sum(0, c) += std::min(std::exp(out(pi.actions + j, c)), pi.max_sigma);
    }
  }
}

/// SiLRI's actor loss over the whole mixed batch: mean_b (-min_i Q_i(s, mu(s)) + lambda_b
/// ||mu_E,b - mu(s)||) / (1 + lambda_b), mu(s) = tanh of the actor's mean, lambda and mu_E
/// given (held fixed). The norm is smoothed by `epsilon`. Trains the actor.
template <class T>
T lagrangian_actor_loss(const Actor<T>& actor, const Critic<T>& critic, const Matrix<T>& obs,
                        const Matrix<T>& expert_mean, const Matrix<T>& lambda, Buffer<T>& gradient,
                        T epsilon = T(1e-6), const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  const T batch = T(obs.cols());
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        w.obs = obs.middleCols(begin, size);
        w.noise.setZero(actor.policy.actions(), size);  // the deterministic mean action
        actor.policy.sample(actor.params, w.obs, w.noise, w.sample);
        critic.ensemble.forward(critic.params, w.obs, w.sample.action, w.first, run.parallel);
        w.d_q.setZero(w.first.q.rows(), size);
        w.to_preferred = w.sample.action - expert_mean.middleCols(begin, size);
        T sum = 0;
        for (Eigen::Index c = 0; c < size; ++c) {
          const T l = lambda(0, begin + c);
          Eigen::Index lowest = 0;
          const T q = w.first.q.col(c).minCoeff(&lowest);
          const T delta = std::sqrt(w.to_preferred.col(c).squaredNorm() + epsilon * epsilon);
          sum += (-q + l * delta) / (T(1) + l);
          w.d_q(lowest, c) = -T(1) / ((T(1) + l) * batch);
          w.to_preferred.col(c) *= l / (delta * (T(1) + l) * batch);  // d/d mu of the distance
        }
        critic.ensemble.backward(critic.params, w.first, w.d_q, &w.d_action, nullptr, run.parallel);
        w.d_action += w.to_preferred;
        w.d_log_prob.setZero(1, size);
        actor.policy.backward(actor.params, w.sample, w.d_action, w.d_log_prob, nullptr, into);
        return sum / batch;
      });
}

/// SiLRI's multiplier lambda(s) = softplus(h(s)) (h: an MLP with one output): its loss
/// -mean_b lambda(s) c_b with the constraint's slack c given (held fixed), so lambda rises where
/// the actor strays further from pi_E than pi_E's own spread allows. Trains h.
template <class T>
T multiplier_loss(const nn::Mlp<T>& h, const Parameters<T>& params, const Matrix<T>& obs,
                  const Matrix<T>& slack, Buffer<T>& gradient, const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  const T batch = T(obs.cols());
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        w.obs = obs.middleCols(begin, size);
        h.forward(params, w.obs, w.sample.tape);
        const Matrix<T>& z = w.sample.tape.output;  // 1 x size
        w.d_q.resize(1, size);
        T sum = 0;
        for (Eigen::Index c = 0; c < size; ++c) {
          const T softplus = std::log1p(std::exp(-std::abs(z(0, c)))) + std::max(z(0, c), T(0));
          const T sigmoid = T(1) / (T(1) + std::exp(-z(0, c)));
          const T s = slack(0, begin + c);
          sum += -softplus * s;
          w.d_q(0, c) = -s * sigmoid / batch;
        }
        h.backward(params, w.sample.tape, w.d_q, nullptr, into);
        return sum / batch;
      });
}

/// SiLRI's critic: mean over members and rows of (Q_i(s, a) - y)^2 with y = r + gamma (1 - d)
/// min_i Qbar_i(s', a'), a' = clip(tanh(mu_target(s')) + sigma eps, +-(1 - 1e-6)) from the target
/// actor (`target` holds its parameters, in the actor's layout), no entropy term. Trains the
/// critic.
template <class T>
T target_actor_critic_loss(const Critic<T>& critic, const Actor<T>& target,
                           const Transitions<T>& batch, T gamma, T sigma,
                           const Matrix<T>& next_noise, Buffer<T>& gradient,
                           const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  const T count = T(critic.ensemble.size()) * T(batch.size());
  const T edge = T(1) - T(1e-6);
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, batch.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        batch.slice(begin, size, w.batch);
        const Transitions<T>& b = w.batch;
        target.policy.mean_action(target.params, b.next_obs, w.d_action, w.sample.tape);
        w.d_action = (w.d_action + sigma * next_noise.middleCols(begin, size))
                         .cwiseMax(-edge)
                         .cwiseMin(edge);
        critic.ensemble.forward(critic.target, b.next_obs, w.d_action, w.first, run.parallel);
        w.per_column = w.first.q.colwise().minCoeff();
        w.per_column = b.reward.array() + gamma * (T(1) - b.done.array()) * w.per_column.array();
        critic.ensemble.forward(critic.params, b.obs, b.action, w.second, run.parallel);
        w.error = w.second.q.rowwise() - w.per_column.row(0);
        w.d_q = T(2) / count * w.error;
        critic.ensemble.backward(critic.params, w.second, w.d_q, nullptr, into, run.parallel);
        return w.error.squaredNorm() / count;
      });
}

}  // namespace ohprl::learn
