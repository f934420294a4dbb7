// The losses of OHP-RL (../shared/paper/ohp-rl.tex, "Method"), as free functions over the
// networks and a batch. Each returns its value and accumulates the gradient of exactly the
// parameters it trains into the buffer it is given (their own grads(), or a gradient kept apart,
// as the actor's); everything else it uses is held fixed (the targets carry no gradient).
// Columns are transitions. Where the paper is silent, HIL-SERL's choices (named below).
//
// Every loss is a mean over columns, so a batch can be cut into column blocks that run as
// independent jobs, each a whole forward and backward pass on its own columns (one parallel
// region per loss: few synchronisations, long jobs). Block 0 accumulates into the given
// gradient, later blocks into their own buffers, added in block order at the end: results
// depend on Execution::blocks and never on how many workers ran them.
//
// Every intermediate lives in a LossWorkspace that the caller keeps between calls (one per loss:
// the losses cut different batch sizes), so a learner iteration allocates nothing once each
// workspace has seen its batch sizes.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/parallel_for.h"
#include "engine/learn/transitions.h"
#include "engine/nn/critic.h"
#include "engine/nn/gate.h"
#include "engine/nn/policy.h"

namespace ohprl::learn {

using nn::Buffer;
using nn::Parameters;

/// The networks a loss reads, each with its parameters.
template <class T>
struct Actor {
  const nn::TanhGaussianPolicy<T>& policy;
  const Parameters<T>& params;
};
template <class T>
struct Critic {
  const nn::CriticEnsemble<T>& ensemble;
  const Parameters<T>& params;
  const Parameters<T>& target;  // Polyak-averaged copy, same layout
};
template <class T>
struct GateNet {
  const nn::Gate<T>& gate;
  const Parameters<T>& params;
};

/// One column block's tapes and scratch.
template <class T>
struct BlockWorkspace {
  nn::PolicySample<T> sample;        // the actor on this block
  nn::CriticTapes<T> first, second;  // two critic passes (target and current, a_p and a~_w)
  nn::GateTape<T> gate;
  Transitions<T> batch;  // the block's columns
  Matrix<T> obs, noise, d_action, d_q, d_log_prob;
  Matrix<T> per_column;  // a per-column result the loss reads back (targets, beta, Q sums)
  Matrix<T> error, weight, norm_p, norm_w, scale_p, scale_w, to_preferred, to_weak;
  Buffer<T> gradient;  // blocks after the first: their share of the trained gradient
  T statistic = T(0);  // what the block's body returned
};

template <class T>
struct LossWorkspace {
  std::vector<BlockWorkspace<T>> blocks;
};

/// How a loss runs: its workspace, the executor's workers, how many column blocks.
template <class T>
struct Execution {
  LossWorkspace<T>* workspace = nullptr;  // null: a temporary one (tests)
  const ParallelFor* parallel = nullptr;  // column blocks and critic members as parallel jobs
  int blocks = 1;                         // column blocks a batch is cut into
};

template <class T>
std::size_t block_count(const Execution<T>& run, Eigen::Index columns) {
  return static_cast<std::size_t>(
      std::max<Eigen::Index>(1, std::min<Eigen::Index>(columns, std::max(run.blocks, 1))));
}

/// Runs body(block, begin, size, gradient) on the column blocks of a batch of `columns` as
/// parallel jobs and returns the sum of what they return, in block order. `gradient` is where
/// the block accumulates: `into` for block 0, its own buffer for later ones, added to `into`
/// in block order.
template <class T, class Body>
T over_column_blocks(const Execution<T>& run, LossWorkspace<T>& ws, Buffer<T>& into,
                     Eigen::Index columns, Body&& body) {
  const std::size_t count = block_count(run, columns);
  if (ws.blocks.size() < count) ws.blocks.resize(count);
  for_each_index(run.parallel, count, [&](std::size_t c) {
    const Eigen::Index begin =
        columns * static_cast<Eigen::Index>(c) / static_cast<Eigen::Index>(count);
    const Eigen::Index end =
        columns * static_cast<Eigen::Index>(c + 1) / static_cast<Eigen::Index>(count);
    BlockWorkspace<T>& block = ws.blocks[c];
    Buffer<T>* gradient = &into;
    if (c > 0) {
      block.gradient.assign(into.size(), T(0));
      gradient = &block.gradient;
    }
    block.statistic = body(block, begin, end - begin, gradient);
  });
  T total = ws.blocks[0].statistic;
  for (std::size_t c = 1; c < count; ++c) {
    total += ws.blocks[c].statistic;
    const Buffer<T>& part = ws.blocks[c].gradient;
    for (std::size_t i = 0; i < into.size(); ++i) into[i] += part[i];
  }
  return total;
}

namespace detail {
// the caller's workspace, or `local` when it gave none
template <class T>
LossWorkspace<T>& workspace_of(const Execution<T>& run, LossWorkspace<T>& local) {
  return run.workspace != nullptr ? *run.workspace : local;
}
}  // namespace detail

/// Soft Bellman residual, averaged over the ensemble and the batch:
///   y = r + gamma (1 - d) (min_i Qbar_i(s', a') - [backup_entropy] alpha log pi(a'|s')),
///   a' ~ pi(.|s') with `next_noise`. The min over target critics is HIL-SERL's; the entropy term
/// is the paper's equation (HIL-SERL drops it: backup_entropy false there). `reward_scale`
/// multiplies r (0: HACO's reward-free critic). Trains the critic.
template <class T>
T critic_loss(const Critic<T>& critic, const Actor<T>& actor, const Transitions<T>& batch, T alpha,
              T gamma, bool backup_entropy, const Matrix<T>& next_noise, Buffer<T>& gradient,
              const Execution<T>& run = {}, T reward_scale = T(1)) {
  LossWorkspace<T> local;
  const T count = T(critic.ensemble.size()) * T(batch.size());
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, batch.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        batch.slice(begin, size, w.batch);
        const Transitions<T>& b = w.batch;
        w.noise = next_noise.middleCols(begin, size);
        actor.policy.sample(actor.params, b.next_obs, w.noise, w.sample);
        critic.ensemble.forward(critic.target, b.next_obs, w.sample.action, w.first, run.parallel);
        w.per_column = w.first.q.colwise().minCoeff();  // the next state's value, then y
        if (backup_entropy) w.per_column -= alpha * w.sample.log_prob;
        w.per_column = reward_scale * b.reward.array() +
                       gamma * (T(1) - b.done.array()) * w.per_column.array();
        critic.ensemble.forward(critic.params, b.obs, b.action, w.second, run.parallel);
        w.error = w.second.q.rowwise() - w.per_column.row(0);
        w.d_q = T(2) / count * w.error;
        critic.ensemble.backward(critic.params, w.second, w.d_q, nullptr, into, run.parallel);
        return w.error.squaredNorm() / count;
      });
}

/// alpha log pi(a|s) - mean_i Q_i(s, a), a ~ pi(.|s) reparameterised with `noise`, averaged over
/// the batch. The ensemble mean follows HIL-SERL; `min_over_members` takes min_i instead (HACO).
/// `entropy` receives -mean log pi (for the temperature). Trains the actor.
template <class T>
T actor_loss(const Actor<T>& actor, const Critic<T>& critic, const Matrix<T>& obs, T alpha,
             const Matrix<T>& noise, Buffer<T>& gradient, T* entropy = nullptr,
             const Execution<T>& run = {}, bool min_over_members = false) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = detail::workspace_of(run, local);
  const T batch = T(obs.cols());
  const T q_count = T(critic.ensemble.size()) * batch;
  const T log_prob_sum = over_column_blocks(
      run, ws, gradient, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        w.obs = obs.middleCols(begin, size);
        w.noise = noise.middleCols(begin, size);
        actor.policy.sample(actor.params, w.obs, w.noise, w.sample);
        critic.ensemble.forward(critic.params, w.obs, w.sample.action, w.first, run.parallel);
        if (min_over_members) {
          // the gradient through the member that is the minimum, column by column; per_column
          // then holds the minima times the ensemble size, so the total below reads alike
          w.d_q.setZero(w.first.q.rows(), w.first.q.cols());
          w.per_column.resize(1, size);
          for (Eigen::Index c = 0; c < size; ++c) {
            Eigen::Index lowest = 0;
            w.per_column(0, c) = w.first.q.col(c).minCoeff(&lowest) * T(critic.ensemble.size());
            w.d_q(lowest, c) = -T(1) / batch;
          }
        } else {
          w.d_q.setConstant(w.first.q.rows(), w.first.q.cols(), -T(1) / q_count);
        }
        critic.ensemble.backward(critic.params, w.first, w.d_q, &w.d_action, nullptr, run.parallel);
        w.d_log_prob.setConstant(1, size, alpha / batch);
        actor.policy.backward(actor.params, w.sample, w.d_action, w.d_log_prob, nullptr, into);
        if (!min_over_members) w.per_column = w.first.q.colwise().sum();  // for the Q term below
        return w.sample.log_prob.sum();
      });
  T q_total = 0;
  for (std::size_t c = 0; c < block_count(run, obs.cols()); ++c) {
    q_total += ws.blocks[c].per_column.sum();
  }
  if (entropy != nullptr) *entropy = -log_prob_sum / batch;
  return alpha * log_prob_sum / batch - q_total / q_count;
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
/// beta when not null. Trains the gate.
template <class T>
T online_gate_loss(const GateNet<T>& gate, const Matrix<T>& obs, Buffer<T>& gradient,
                   T* mean_beta = nullptr, const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = detail::workspace_of(run, local);
  const T batch = T(obs.cols());
  const T loss = over_column_blocks(
      run, ws, gradient, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        w.obs = obs.middleCols(begin, size);
        gate.gate.forward(gate.params, w.obs, w.gate);
        w.error = T(2) / batch * w.gate.beta;  // d loss / d beta
        gate.gate.backward(gate.params, w.gate, w.error, into);
        w.per_column = w.gate.beta;  // for mean_beta
        return w.gate.beta.squaredNorm() / batch;
      });
  if (mean_beta != nullptr) {
    T sum = 0;
    for (std::size_t c = 0; c < block_count(run, obs.cols()); ++c) {
      sum += ws.blocks[c].per_column.sum();
    }
    *mean_beta = sum / batch;
  }
  return loss;
}

/// Preference gate fit: mean (beta(s) - sigma(Q(s, a_p) - Q(s, a~_w)))^2 over preference
/// states, a~_w ~ pi(.|s) freshly sampled with `noise`. Q is the ensemble mean, the value the
/// actor climbs (an ensemble min would be pessimistic about both actions alike). The target
/// carries no gradient. `target` receives the targets (1 x B) when not null. Trains the gate.
template <class T>
T preference_gate_loss(const GateNet<T>& gate, const Actor<T>& actor, const Critic<T>& critic,
                       const Transitions<T>& prefs, const Matrix<T>& noise, Buffer<T>& gradient,
                       Matrix<T>* target = nullptr, T* mean_beta = nullptr,
                       const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = detail::workspace_of(run, local);
  const T batch = T(prefs.size());
  const T loss = over_column_blocks(
      run, ws, gradient, prefs.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        prefs.slice(begin, size, w.batch);
        const Matrix<T>& obs = w.batch.obs;
        w.noise = noise.middleCols(begin, size);
        actor.policy.sample(actor.params, obs, w.noise, w.sample);
        critic.ensemble.forward(critic.params, obs, w.batch.action, w.first, run.parallel);
        critic.ensemble.forward(critic.params, obs, w.sample.action, w.second, run.parallel);
        // sigma(advantage), the ensemble means' difference
        w.per_column = w.first.q.colwise().mean() - w.second.q.colwise().mean();
        w.per_column = (T(1) / (T(1) + (-w.per_column.array()).exp())).matrix();
        gate.gate.forward(gate.params, obs, w.gate);
        w.error = w.gate.beta - w.per_column;
        w.d_q = T(2) / batch * w.error;  // d loss / d beta
        gate.gate.backward(gate.params, w.gate, w.d_q, into);
        return w.error.squaredNorm() / batch;
      });
  const std::size_t count = block_count(run, prefs.size());
  if (target != nullptr) {
    target->resize(1, prefs.size());
    Eigen::Index at = 0;
    for (std::size_t c = 0; c < count; ++c) {
      target->middleCols(at, ws.blocks[c].per_column.cols()) = ws.blocks[c].per_column;
      at += ws.blocks[c].per_column.cols();
    }
  }
  if (mean_beta != nullptr) {
    T sum = 0;
    for (std::size_t c = 0; c < count; ++c) sum += ws.blocks[c].gate.beta.sum();
    *mean_beta = sum / batch;
  }
  return loss;
}

namespace detail {
// the gate-guided term with beta per column from fill_beta(w, size) into w.gate.beta
template <class T, class FillBeta>
T guided_term(const Actor<T>& actor, const Transitions<T>& prefs, T lambda, const Matrix<T>& noise,
              Buffer<T>& gradient, T epsilon, T weak, const Execution<T>& run, FillBeta fill_beta) {
  LossWorkspace<T> local;
  const T batch = T(prefs.size());
  return over_column_blocks(
      run, detail::workspace_of(run, local), gradient, prefs.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        prefs.slice(begin, size, w.batch);
        w.noise = noise.middleCols(begin, size);
        actor.policy.sample(actor.params, w.batch.obs, w.noise, w.sample);
        fill_beta(w, size);
        w.to_preferred = w.sample.action - w.batch.action;
        w.to_weak = w.sample.action - w.batch.weak_action;
        w.norm_p = (w.to_preferred.colwise().squaredNorm().array() + epsilon * epsilon).sqrt();
        w.norm_w = (w.to_weak.colwise().squaredNorm().array() + epsilon * epsilon).sqrt();
        w.weight = (lambda / batch * w.gate.beta.array()).matrix();
        // d/da~ of the two norms, weighted per column (the weights into scratch first: Eigen
        // would allocate a computed row to broadcast it)
        w.scale_p = (w.weight.array() / w.norm_p.array()).matrix();
        w.scale_w = (weak * w.weight.array() / w.norm_w.array()).matrix();
        w.d_action = (w.to_preferred.array().rowwise() * w.scale_p.array().row(0) -
                      w.to_weak.array().rowwise() * w.scale_w.array().row(0))
                         .matrix();
        w.d_log_prob.setZero(1, size);
        actor.policy.backward(actor.params, w.sample, w.d_action, w.d_log_prob, nullptr, into);
        return (w.weight.array() * (w.norm_p.array() - weak * w.norm_w.array())).sum();
      });
}
}  // namespace detail

/// Gate-guided actor loss: lambda mean beta(s) (||a~ - a_p|| - weak ||a~ - a_w||), a~ ~ pi(.|s)
/// reparameterised with `noise`, beta detached; `weak` 1 is the paper's loss. The norms are
/// smoothed by `epsilon` so the gradient exists where a~ meets a_p or a_w. Trains the actor.
template <class T>
T preference_actor_loss(const Actor<T>& actor, const GateNet<T>& gate, const Transitions<T>& prefs,
                        T lambda, const Matrix<T>& noise, Buffer<T>& gradient, T epsilon = T(1e-6),
                        T weak = T(1), const Execution<T>& run = {}) {
  return detail::guided_term(actor, prefs, lambda, noise, gradient, epsilon, weak, run,
                             [&](BlockWorkspace<T>& w, Eigen::Index) {
                               gate.gate.forward(gate.params, w.batch.obs, w.gate);
                             });
}

/// The same term with one beta for every state (the Fixed-beta ablation: no gate at all).
template <class T>
T preference_actor_loss(const Actor<T>& actor, T beta, const Transitions<T>& prefs, T lambda,
                        const Matrix<T>& noise, Buffer<T>& gradient, T epsilon = T(1e-6),
                        T weak = T(1), const Execution<T>& run = {}) {
  return detail::guided_term(
      actor, prefs, lambda, noise, gradient, epsilon, weak, run,
      [&](BlockWorkspace<T>& w, Eigen::Index size) { w.gate.beta.setConstant(1, size, beta); });
}

/// The gate regressed to one value everywhere: mean (beta(s) - target)^2 (the Off-target
/// ablation's preference gate, target 0.5). `mean_beta` receives mean beta. Trains the gate.
template <class T>
T gate_regression_loss(const GateNet<T>& gate, const Matrix<T>& obs, T target, Buffer<T>& gradient,
                       T* mean_beta = nullptr, const Execution<T>& run = {}) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = detail::workspace_of(run, local);
  const T batch = T(obs.cols());
  const T loss = over_column_blocks(
      run, ws, gradient, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        w.obs = obs.middleCols(begin, size);
        gate.gate.forward(gate.params, w.obs, w.gate);
        w.error = (w.gate.beta.array() - target).matrix();
        w.d_q = T(2) / batch * w.error;
        gate.gate.backward(gate.params, w.gate, w.d_q, into);
        w.per_column = w.gate.beta;
        return w.error.squaredNorm() / batch;
      });
  if (mean_beta != nullptr) {
    T sum = 0;
    for (std::size_t c = 0; c < block_count(run, obs.cols()); ++c) {
      sum += ws.blocks[c].per_column.sum();
    }
    *mean_beta = sum / batch;
  }
  return loss;
}

}  // namespace ohprl::learn
