// The losses of OHP-RL (../shared/paper/ohp-rl.tex, "Method"), as free functions over the
// networks and a batch. Each returns its value and accumulates the gradient of exactly the
// parameters it trains; everything else it uses is held fixed (the targets carry no gradient).
// Columns are transitions. Where the paper is silent, HIL-SERL's choices (named below).
//
// Every loss is a mean over columns, so a batch can be cut into column blocks that run as
// independent jobs, each a whole forward and backward pass on its own columns (one parallel
// region per loss: few synchronisations, long jobs). Block 0 accumulates into the trained
// parameters' gradient, later blocks into their own buffers, added in block order at the end:
// results depend on Networks::blocks and never on how many workers ran them.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/parallel_for.h"
#include "engine/nn/critic.h"
#include "engine/nn/gate.h"
#include "engine/nn/policy.h"

namespace ohprl::learn {

using nn::Buffer;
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

  /// The columns [begin, begin + n) into `out`, reusing its storage.
  void slice(Eigen::Index begin, Eigen::Index n, Transitions& out) const {
    const auto cut = [&](const Matrix<T>& from, Matrix<T>& to) {
      if (from.size() == 0) {
        to.resize(from.rows(), 0);
      } else {
        to = from.middleCols(begin, n);
      }
    };
    cut(obs, out.obs);
    cut(action, out.action);
    cut(reward, out.reward);
    cut(done, out.done);
    cut(next_obs, out.next_obs);
    cut(weak_action, out.weak_action);
  }
};

/// One column block's tapes and scratch. Held by the learner and reused every iteration, the
/// networks allocate nothing in steady state.
template <class T>
struct BlockWorkspace {
  nn::PolicySample<T> next, actor, proposal, guided;
  nn::CriticTapes<T> target, current, actor_q, preferred, proposed;
  nn::GateTape<T> gate;
  Transitions<T> batch;  // the block's columns
  Matrix<T> obs, noise, d_action;
  Matrix<T> per_column;     // a per-column result the loss reads back (targets, beta, Q sums)
  Buffer<T> gradient;  // blocks after the first: their share of the trained gradient
  T statistic = T(0);       // what the block's body returned
};

template <class T>
struct LossWorkspace {
  std::vector<BlockWorkspace<T>> blocks;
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
  LossWorkspace<T>* workspace = nullptr;  // null: each loss uses a temporary one
  const ParallelFor* parallel = nullptr;  // column blocks and critic members as parallel jobs
  int blocks = 1;                         // column blocks a batch is cut into
};

// the caller's workspace, or `local` when it gave none
template <class T>
LossWorkspace<T>& workspace_of(const Networks<T>& n, LossWorkspace<T>& local) {
  return n.workspace != nullptr ? *n.workspace : local;
}

template <class T>
std::size_t block_count(const Networks<T>& n, Eigen::Index columns) {
  return static_cast<std::size_t>(
      std::max<Eigen::Index>(1, std::min<Eigen::Index>(columns, std::max(n.blocks, 1))));
}

/// Runs body(block, begin, size, gradient) on the column blocks of a batch of `columns` as
/// parallel jobs and returns the sum of what they return, in block order. `gradient` is where
/// the block accumulates the gradient of `trained` (null: trained's own, for block 0).
template <class T, class Body>
T over_column_blocks(const Networks<T>& n, LossWorkspace<T>& ws, Parameters<T>& trained,
                     Eigen::Index columns, Body&& body) {
  const std::size_t count = block_count(n, columns);
  if (ws.blocks.size() < count) ws.blocks.resize(count);
  for_each_index(n.parallel, count, [&](std::size_t c) {
    const Eigen::Index begin = columns * static_cast<Eigen::Index>(c) /
                               static_cast<Eigen::Index>(count);
    const Eigen::Index end = columns * static_cast<Eigen::Index>(c + 1) /
                             static_cast<Eigen::Index>(count);
    BlockWorkspace<T>& block = ws.blocks[c];
    Buffer<T>* gradient = nullptr;
    if (c > 0) {
      block.gradient.assign(trained.size(), T(0));
      gradient = &block.gradient;
    }
    block.statistic = body(block, begin, end - begin, gradient);
  });
  T total = ws.blocks[0].statistic;
  for (std::size_t c = 1; c < count; ++c) {
    total += ws.blocks[c].statistic;
    Buffer<T>& into = trained.grads();
    const Buffer<T>& part = ws.blocks[c].gradient;
    for (std::size_t i = 0; i < into.size(); ++i) into[i] += part[i];
  }
  return total;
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
  const T count = T(n.critic.size()) * T(batch.size());
  return over_column_blocks(
      n, workspace_of(n, local), n.critic_params, batch.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* gradient) {
        batch.slice(begin, size, w.batch);
        const Transitions<T>& b = w.batch;
        w.noise = next_noise.middleCols(begin, size);
        n.actor.sample(n.actor_params, b.next_obs, w.noise, w.next);
        n.critic.forward(n.target_params, b.next_obs, w.next.action, w.target, n.parallel);
        Matrix<T> next_value = w.target.q.colwise().minCoeff();
        if (backup_entropy) next_value -= alpha * w.next.log_prob;
        const Matrix<T> y =
            b.reward.array() + gamma * (T(1) - b.done.array()) * next_value.array();
        n.critic.forward(n.critic_params, b.obs, b.action, w.current, n.parallel);
        const Matrix<T> error = w.current.q.rowwise() - y.row(0);
        n.critic.backward(n.critic_params, w.current, T(2) / count * error, nullptr, true,
                          n.parallel, gradient);
        return error.squaredNorm() / count;
      });
}

/// alpha log pi(a|s) - mean_i Q_i(s, a), a ~ pi(.|s) reparameterised with `noise`, averaged over
/// the batch. The ensemble mean follows HIL-SERL. `entropy` receives -mean log pi (for the
/// temperature).
template <class T>
T actor_loss(const Networks<T>& n, const Matrix<T>& obs, T alpha, const Matrix<T>& noise,
             T* entropy = nullptr) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = workspace_of(n, local);
  const T batch = T(obs.cols());
  const T q_count = T(n.critic.size()) * batch;
  const T log_prob_sum = over_column_blocks(
      n, ws, n.actor_params, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* gradient) {
        w.obs = obs.middleCols(begin, size);
        w.noise = noise.middleCols(begin, size);
        n.actor.sample(n.actor_params, w.obs, w.noise, w.actor);
        n.critic.forward(n.critic_params, w.obs, w.actor.action, w.actor_q, n.parallel);
        const Matrix<T> d_q =
            Matrix<T>::Constant(w.actor_q.q.rows(), w.actor_q.q.cols(), -T(1) / q_count);
        n.critic.backward(n.critic_params, w.actor_q, d_q, &w.d_action, /*param_grads=*/false,
                          n.parallel);
        n.actor.backward(n.actor_params, w.actor, w.d_action,
                         Matrix<T>::Constant(1, size, alpha / batch), nullptr, gradient);
        w.per_column = w.actor_q.q.colwise().sum();  // for the loss's Q term below
        return w.actor.log_prob.sum();
      });
  T q_total = 0;
  for (std::size_t c = 0; c < block_count(n, obs.cols()); ++c) q_total += ws.blocks[c].per_column.sum();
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
/// beta when not null.
template <class T>
T online_gate_loss(const Networks<T>& n, const Matrix<T>& obs, T* mean_beta = nullptr) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = workspace_of(n, local);
  const T batch = T(obs.cols());
  const T loss = over_column_blocks(
      n, ws, n.gate_params, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* gradient) {
        w.obs = obs.middleCols(begin, size);
        n.gate.forward(n.gate_params, w.obs, w.gate);
        n.gate.backward(n.gate_params, w.gate, T(2) / batch * w.gate.beta, gradient);
        w.per_column = w.gate.beta;  // for mean_beta
        return w.gate.beta.squaredNorm() / batch;
      });
  if (mean_beta != nullptr) {
    T sum = 0;
    for (std::size_t c = 0; c < block_count(n, obs.cols()); ++c) {
      sum += ws.blocks[c].per_column.sum();
    }
    *mean_beta = sum / batch;
  }
  return loss;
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
  const T batch = T(prefs.size());
  const T loss = over_column_blocks(
      n, ws, n.gate_params, prefs.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* gradient) {
        prefs.slice(begin, size, w.batch);
        const Matrix<T>& obs = w.batch.obs;
        w.noise = noise.middleCols(begin, size);
        n.actor.sample(n.actor_params, obs, w.noise, w.proposal);
        n.critic.forward(n.critic_params, obs, w.batch.action, w.preferred, n.parallel);
        n.critic.forward(n.critic_params, obs, w.proposal.action, w.proposed, n.parallel);
        const Matrix<T> advantage = ensemble_mean(w.preferred.q) - ensemble_mean(w.proposed.q);
        w.per_column = (T(1) / (T(1) + (-advantage.array()).exp())).matrix();
        n.gate.forward(n.gate_params, obs, w.gate);
        const Matrix<T> error = w.gate.beta - w.per_column;
        n.gate.backward(n.gate_params, w.gate, T(2) / batch * error, gradient);
        return error.squaredNorm() / batch;
      });
  const std::size_t count = block_count(n, prefs.size());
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

/// Gate-guided actor loss: lambda mean beta(s) (||a~ - a_p|| - weak ||a~ - a_w||), a~ ~ pi(.|s)
/// reparameterised with `noise`, beta detached; `weak` 1 is the paper's loss. The norms are
/// smoothed by `epsilon` so the gradient exists where a~ meets a_p or a_w.
template <class T>
T preference_actor_loss(const Networks<T>& n, const Transitions<T>& prefs, T lambda,
                        const Matrix<T>& noise, T epsilon = T(1e-6), T weak = T(1)) {
  LossWorkspace<T> local;
  const T batch = T(prefs.size());
  return over_column_blocks(
      n, workspace_of(n, local), n.actor_params, prefs.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* gradient) {
        prefs.slice(begin, size, w.batch);
        w.noise = noise.middleCols(begin, size);
        n.actor.sample(n.actor_params, w.batch.obs, w.noise, w.guided);
        n.gate.forward(n.gate_params, w.batch.obs, w.gate);
        const Matrix<T> to_preferred = w.guided.action - w.batch.action;
        const Matrix<T> to_weak = w.guided.action - w.batch.weak_action;
        const Matrix<T> norm_p =
            (to_preferred.colwise().squaredNorm().array() + epsilon * epsilon).sqrt();
        const Matrix<T> norm_w =
            (to_weak.colwise().squaredNorm().array() + epsilon * epsilon).sqrt();
        const Matrix<T> weight = (lambda / batch * w.gate.beta.array()).matrix();
        w.d_action = (to_preferred.array().rowwise() * (weight.array() / norm_p.array()).row(0) -
                      to_weak.array().rowwise() * (weak * weight.array() / norm_w.array()).row(0))
                         .matrix();
        n.actor.backward(n.actor_params, w.guided, w.d_action, Matrix<T>::Zero(1, size), nullptr,
                         gradient);
        return (weight.array() * (norm_p.array() - weak * norm_w.array())).sum();
      });
}

}  // namespace ohprl::learn
