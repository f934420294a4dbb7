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
#include <stdexcept>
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

/// Runs body(block, begin, size, index) on the column blocks of a batch of `columns` as parallel
/// jobs and returns the sum of what they return, in block order.
template <class T, class Body>
T for_each_column_block(const Execution<T>& run, LossWorkspace<T>& ws, Eigen::Index columns,
                        Body&& body) {
  const std::size_t count = block_count(run, columns);
  if (ws.blocks.size() < count) ws.blocks.resize(count);
  for_each_index(run.parallel, count, [&](std::size_t c) {
    const Eigen::Index begin =
        columns * static_cast<Eigen::Index>(c) / static_cast<Eigen::Index>(count);
    const Eigen::Index end =
        columns * static_cast<Eigen::Index>(c + 1) / static_cast<Eigen::Index>(count);
    ws.blocks[c].statistic = body(ws.blocks[c], begin, end - begin, c);
  });
  T total = ws.blocks[0].statistic;
  for (std::size_t c = 1; c < count; ++c) total += ws.blocks[c].statistic;
  return total;
}

/// for_each_column_block for a body that also accumulates a gradient: body(block, begin, size,
/// gradient), where `gradient` is `into` for block 0 and the block's own buffer for later ones,
/// added to `into` in block order.
template <class T, class Body>
T over_column_blocks(const Execution<T>& run, LossWorkspace<T>& ws, Buffer<T>& into,
                     Eigen::Index columns, Body&& body) {
  const T total = for_each_column_block(
      run, ws, columns,
      [&](BlockWorkspace<T>& block, Eigen::Index begin, Eigen::Index size, std::size_t c) {
        Buffer<T>* gradient = &into;
        if (c > 0) {
          block.gradient.assign(into.size(), T(0));
          gradient = &block.gradient;
        }
        return body(block, begin, size, gradient);
      });
  for (std::size_t c = 1; c < block_count(run, columns); ++c) {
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

/// The actor's reparameterised sample on one batch, kept so that the actor's terms on the same
/// states share one forward and one backward pass of the actor: the paper's combined loss
/// differentiated once. actor_loss_kept runs the forward and leaves d loss / d a and
/// d loss / d log pi here instead of differentiating the actor; preference_actor_loss on a
/// KeptSample adds the gate-guided term's d loss / d a on the preference columns;
/// preference_gate_loss on a KeptSample reads the critics' value of the sample; backward_kept
/// then runs the actor's backward once through the blocks' tapes, which stay in the forward's
/// workspace until then.
template <class T>
struct KeptSample {
  Matrix<T> action;      // A x B: a ~ pi(.|s)
  Matrix<T> q_mean;      // 1 x B: the critics' mean Q(s, a) when it was sampled (no gradient)
  Matrix<T> d_action;    // A x B: d loss / d a, summed over the terms
  Matrix<T> d_log_prob;  // 1 x B: d loss / d log pi(a|s)
  const LossWorkspace<T>* tapes = nullptr;  // the forward's workspace; null: nothing kept
  int blocks = 0;                           // the forward's Execution::blocks
  [[nodiscard]] bool kept() const { return tapes != nullptr; }
};

/// actor_loss's forward: alpha log pi(a|s) - mean_i Q_i(s, a) (or min_i), a ~ pi(.|s) with
/// `noise`, its value and `entropy` returned as actor_loss's; the actor's gradient is left to
/// backward_kept, so `kept` records the sample and d loss / d a, d loss / d log pi. The tapes
/// stay in run.workspace (required), which nothing may reuse before backward_kept.
template <class T>
T actor_loss_kept(const Actor<T>& actor, const Critic<T>& critic, const Matrix<T>& obs, T alpha,
                  const Matrix<T>& noise, KeptSample<T>& kept, T* entropy, const Execution<T>& run,
                  bool min_over_members = false) {
  if (run.workspace == nullptr) {
    throw std::logic_error("actor_loss_kept: the tapes need a workspace that outlives the call");
  }
  LossWorkspace<T>& ws = *run.workspace;
  const T batch = T(obs.cols());
  const T q_count = T(critic.ensemble.size()) * batch;
  kept.action.resize(actor.policy.actions(), obs.cols());
  kept.d_action.resize(actor.policy.actions(), obs.cols());
  kept.q_mean.resize(1, obs.cols());
  kept.d_log_prob.setConstant(1, obs.cols(), alpha / batch);
  const T log_prob_sum = for_each_column_block(
      run, ws, obs.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, std::size_t) {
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
        // each block writes its own columns of the kept matrices
        kept.d_action.middleCols(begin, size) = w.d_action;
        kept.action.middleCols(begin, size) = w.sample.action;
        kept.q_mean.middleCols(begin, size) = w.first.q.colwise().mean();
        if (!min_over_members) w.per_column = w.first.q.colwise().sum();  // for the Q term below
        return w.sample.log_prob.sum();
      });
  T q_total = 0;
  for (std::size_t c = 0; c < block_count(run, obs.cols()); ++c) {
    q_total += ws.blocks[c].per_column.sum();
  }
  kept.tapes = &ws;
  kept.blocks = run.blocks;
  if (entropy != nullptr) *entropy = -log_prob_sum / batch;
  return alpha * log_prob_sum / batch - q_total / q_count;
}

/// The actor's backward through a kept sample's tapes with its summed d loss / d a and
/// d loss / d log pi, accumulated into `gradient` (blocks as in over_column_blocks). `run` must
/// be the forward's (same workspace and blocks). The sample is spent afterwards.
template <class T>
void backward_kept(const Actor<T>& actor, KeptSample<T>& kept, Buffer<T>& gradient,
                   const Execution<T>& run) {
  if (!kept.kept() || run.workspace != kept.tapes || run.blocks != kept.blocks) {
    throw std::logic_error("backward_kept: not the workspace and blocks the sample was made with");
  }
  (void)over_column_blocks(
      run, *run.workspace, gradient, kept.action.cols(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        w.d_action = kept.d_action.middleCols(begin, size);
        w.d_log_prob = kept.d_log_prob.middleCols(begin, size);
        actor.policy.backward(actor.params, w.sample, w.d_action, w.d_log_prob, nullptr, into);
        return T(0);
      });
  kept.tapes = nullptr;
}

/// alpha log pi(a|s) - mean_i Q_i(s, a), a ~ pi(.|s) reparameterised with `noise`, averaged over
/// the batch. The ensemble mean follows HIL-SERL; `min_over_members` takes min_i instead (HACO).
/// `entropy` receives -mean log pi (for the temperature). Trains the actor: actor_loss_kept,
/// then backward_kept.
template <class T>
T actor_loss(const Actor<T>& actor, const Critic<T>& critic, const Matrix<T>& obs, T alpha,
             const Matrix<T>& noise, Buffer<T>& gradient, T* entropy = nullptr,
             const Execution<T>& run = {}, bool min_over_members = false) {
  LossWorkspace<T> local;
  const Execution<T> with_tapes{&detail::workspace_of(run, local), run.parallel, run.blocks};
  KeptSample<T> kept;
  const T loss = actor_loss_kept(actor, critic, obs, alpha, noise, kept, entropy, with_tapes,
                                 min_over_members);
  backward_kept(actor, kept, gradient, with_tapes);
  return loss;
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

namespace detail {
// the gate's fit to sigma(Q(s, a_p) - Q(s, a~_w)), with weak_value(w, begin, size) writing the
// ensemble mean of Q(s, a~_w) for the block's columns into w.per_column
template <class T, class WeakValue>
T gate_fit(const GateNet<T>& gate, const Critic<T>& critic, const Transitions<T>& prefs,
           Buffer<T>& gradient, Matrix<T>* target, T* mean_beta, const Execution<T>& run,
           WeakValue weak_value) {
  LossWorkspace<T> local;
  LossWorkspace<T>& ws = detail::workspace_of(run, local);
  const T batch = T(prefs.size());
  const T loss = over_column_blocks(
      run, ws, gradient, prefs.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, Buffer<T>* into) {
        prefs.slice(begin, size, w.batch);
        const Matrix<T>& obs = w.batch.obs;
        critic.ensemble.forward(critic.params, obs, w.batch.action, w.first, run.parallel);
        weak_value(w, begin, size);
        // sigma(advantage), the ensemble means' difference
        w.per_column = w.first.q.colwise().mean() - w.per_column;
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
}  // namespace detail

/// Preference gate fit: mean (beta(s) - sigma(Q(s, a_p) - Q(s, a~_w)))^2 over preference
/// states, a~_w ~ pi(.|s) freshly sampled with `noise`. Q is the ensemble mean, the value the
/// actor climbs (an ensemble min would be pessimistic about both actions alike). The target
/// carries no gradient. `target` receives the targets (1 x B) when not null. Trains the gate.
template <class T>
T preference_gate_loss(const GateNet<T>& gate, const Actor<T>& actor, const Critic<T>& critic,
                       const Transitions<T>& prefs, const Matrix<T>& noise, Buffer<T>& gradient,
                       Matrix<T>* target = nullptr, T* mean_beta = nullptr,
                       const Execution<T>& run = {}) {
  return detail::gate_fit(gate, critic, prefs, gradient, target, mean_beta, run,
                          [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size) {
                            w.noise = noise.middleCols(begin, size);
                            actor.policy.sample(actor.params, w.batch.obs, w.noise, w.sample);
                            critic.ensemble.forward(critic.params, w.batch.obs, w.sample.action,
                                                    w.second, run.parallel);
                            w.per_column = w.second.q.colwise().mean();
                          });
}

/// The same fit with a~_w the kept sample's action on these states: prefs' column j is the
/// sample's column first + j, and its Q(s, a~_w) is kept.q_mean (the caller checks that the
/// critics have not stepped since). Runs neither the actor nor the critics on a~_w.
template <class T>
T preference_gate_loss(const GateNet<T>& gate, const Critic<T>& critic, const KeptSample<T>& kept,
                       Eigen::Index first, const Transitions<T>& prefs, Buffer<T>& gradient,
                       Matrix<T>* target = nullptr, T* mean_beta = nullptr,
                       const Execution<T>& run = {}) {
  if (first < 0 || first + prefs.size() > kept.q_mean.cols()) {
    throw std::logic_error("preference_gate_loss: the preference columns lie outside the sample");
  }
  return detail::gate_fit(gate, critic, prefs, gradient, target, mean_beta, run,
                          [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size) {
                            w.per_column = kept.q_mean.middleCols(first + begin, size);
                          });
}

namespace detail {
// the gate-guided term's d loss / d a~ into w.d_action for the block's columns, a~ `sampled`,
// beta in w.gate.beta and the block's tuples in w.batch; returns the block's share of the loss
template <class T, class Actions>
T guided_gradient(BlockWorkspace<T>& w, const Actions& sampled, T lambda_over_batch, T epsilon,
                  T weak) {
  w.to_preferred = sampled - w.batch.action;
  w.to_weak = sampled - w.batch.weak_action;
  w.norm_p = (w.to_preferred.colwise().squaredNorm().array() + epsilon * epsilon).sqrt();
  w.norm_w = (w.to_weak.colwise().squaredNorm().array() + epsilon * epsilon).sqrt();
  w.weight = (lambda_over_batch * w.gate.beta.array()).matrix();
  // d/da~ of the two norms, weighted per column (the weights into scratch first: Eigen would
  // allocate a computed row to broadcast it)
  w.scale_p = (w.weight.array() / w.norm_p.array()).matrix();
  w.scale_w = (weak * w.weight.array() / w.norm_w.array()).matrix();
  w.d_action = (w.to_preferred.array().rowwise() * w.scale_p.array().row(0) -
                w.to_weak.array().rowwise() * w.scale_w.array().row(0))
                   .matrix();
  return (w.weight.array() * (w.norm_p.array() - weak * w.norm_w.array())).sum();
}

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
        const T statistic = guided_gradient(w, w.sample.action, lambda / batch, epsilon, weak);
        w.d_log_prob.setZero(1, size);
        actor.policy.backward(actor.params, w.sample, w.d_action, w.d_log_prob, nullptr, into);
        return statistic;
      });
}

// beta(s) from the gate, or one beta everywhere (Fixed-beta), into w.gate.beta
template <class T>
auto gate_beta(const GateNet<T>& gate) {
  return [&gate](BlockWorkspace<T>& w, Eigen::Index) {
    gate.gate.forward(gate.params, w.batch.obs, w.gate);
  };
}
template <class T>
auto constant_beta(T beta) {
  return
      [beta](BlockWorkspace<T>& w, Eigen::Index size) { w.gate.beta.setConstant(1, size, beta); };
}

// the same term on a kept sample: adds d loss / d a~ to kept.d_action at columns first + j
template <class T, class FillBeta>
T guided_term_kept(KeptSample<T>& kept, Eigen::Index first, const Transitions<T>& prefs, T lambda,
                   T epsilon, T weak, const Execution<T>& run, FillBeta fill_beta) {
  if (!kept.kept() || first < 0 || first + prefs.size() > kept.action.cols()) {
    throw std::logic_error("guided_term_kept: the preference columns lie outside the sample");
  }
  LossWorkspace<T> local;
  const T batch = T(prefs.size());
  return for_each_column_block(
      run, detail::workspace_of(run, local), prefs.size(),
      [&](BlockWorkspace<T>& w, Eigen::Index begin, Eigen::Index size, std::size_t) {
        prefs.slice(begin, size, w.batch);
        fill_beta(w, size);
        const T statistic = guided_gradient(w, kept.action.middleCols(first + begin, size),
                                            lambda / batch, epsilon, weak);
        kept.d_action.middleCols(first + begin, size) += w.d_action;  // the block's own columns
        return statistic;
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
                             detail::gate_beta(gate));
}

/// The same term with one beta for every state (the Fixed-beta ablation: no gate at all).
template <class T>
T preference_actor_loss(const Actor<T>& actor, T beta, const Transitions<T>& prefs, T lambda,
                        const Matrix<T>& noise, Buffer<T>& gradient, T epsilon = T(1e-6),
                        T weak = T(1), const Execution<T>& run = {}) {
  return detail::guided_term(actor, prefs, lambda, noise, gradient, epsilon, weak, run,
                             detail::constant_beta(beta));
}

/// The gate-guided term on a kept sample (a~ its action; prefs' column j is the sample's column
/// first + j): adds its d loss / d a~ to kept.d_action, for backward_kept, and returns its value.
/// `run` cuts the gate's forward on prefs into blocks.
template <class T>
T preference_actor_loss(KeptSample<T>& kept, Eigen::Index first, const GateNet<T>& gate,
                        const Transitions<T>& prefs, T lambda, T epsilon = T(1e-6), T weak = T(1),
                        const Execution<T>& run = {}) {
  return detail::guided_term_kept(kept, first, prefs, lambda, epsilon, weak, run,
                                  detail::gate_beta(gate));
}

/// The same on a kept sample with one beta for every state (Fixed-beta).
template <class T>
T preference_actor_loss(KeptSample<T>& kept, Eigen::Index first, T beta,
                        const Transitions<T>& prefs, T lambda, T epsilon = T(1e-6), T weak = T(1),
                        const Execution<T>& run = {}) {
  return detail::guided_term_kept(kept, first, prefs, lambda, epsilon, weak, run,
                                  detail::constant_beta(beta));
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
