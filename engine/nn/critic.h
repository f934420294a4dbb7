// An ensemble of Q networks on (observation, action): N independent MLPs on the concatenated
// input, one output each. The ensemble size is 2 by default, as in HIL-SERL. The members share
// nothing but their input, so with a ParallelFor they run as independent jobs; each writes only
// its own tape and its own parameter blocks, and the sum over members is taken in member order
// afterwards, so the result is the same on any number of workers.
#pragma once

#include <string>
#include <vector>

#include "engine/core/parallel_for.h"
#include "engine/nn/mlp.h"

namespace ohprl::nn {

template <class T>
struct CriticTapes {
  Matrix<T> input;  // (S + A) x B
  std::vector<MlpTape<T>> members;
  Matrix<T> q;                          // N x B
  std::vector<Matrix<T>> d_q, d_input;  // backward's scratch, one per member
};

template <class T>
class CriticEnsemble {
 public:
  CriticEnsemble(Parameters<T>& params, const std::string& name, Eigen::Index observations,
                 Eigen::Index actions, int members, std::vector<Eigen::Index> hidden,
                 bool layer_norm = true, Precision precision = Precision::fp32)
      : observations_(observations), actions_(actions) {
    for (int i = 0; i < members; ++i) {
      members_.emplace_back(
          params, name + ".q" + std::to_string(i),
          MlpShape{observations + actions, hidden, 1, layer_norm, Activation::tanh, precision});
    }
  }

  [[nodiscard]] int size() const noexcept { return static_cast<int>(members_.size()); }
  void initialize(Parameters<T>& params, RandomStream& rng) const {
    for (const Mlp<T>& m : members_) m.initialize(params, rng);
  }

  /// tapes.q(i, b) = Q_i(obs_b, action_b).
  void forward(const Parameters<T>& params, const Matrix<T>& obs, const Matrix<T>& action,
               CriticTapes<T>& tapes, const ParallelFor* parallel = nullptr) const {
    tapes.input.resize(observations_ + actions_, obs.cols());
    tapes.input.topRows(observations_) = obs;
    tapes.input.bottomRows(actions_) = action;
    tapes.members.resize(members_.size());
    for_each_index(parallel, members_.size(), [&](std::size_t i) {
      members_[i].forward(params, tapes.input, tapes.members[i]);
    });
    tapes.q.resize(static_cast<Eigen::Index>(members_.size()), obs.cols());
    for (std::size_t i = 0; i < members_.size(); ++i) {
      tapes.q.row(static_cast<Eigen::Index>(i)) = tapes.members[i].output;
    }
  }

  /// Accumulates parameter gradients from d(loss)/d(q) (N x B) into `gradient` (a buffer of
  /// the parameters' layout; null: no parameter gradient); writes d(loss)/d(action) (A x B,
  /// summed over members) when d_action is not null.
  void backward(const Parameters<T>& params, CriticTapes<T>& tapes, const Matrix<T>& d_q,
                Matrix<T>* d_action, Buffer<T>* gradient,
                const ParallelFor* parallel = nullptr) const {
    tapes.d_q.resize(members_.size());
    tapes.d_input.resize(members_.size());
    for_each_index(parallel, members_.size(), [&](std::size_t i) {
      tapes.d_q[i] = d_q.row(static_cast<Eigen::Index>(i));
      members_[i].backward(params, tapes.members[i], tapes.d_q[i],
                           d_action != nullptr ? &tapes.d_input[i] : nullptr, gradient);
    });
    if (d_action == nullptr) return;
    d_action->setZero(actions_, d_q.cols());
    for (const Matrix<T>& d : tapes.d_input) *d_action += d.bottomRows(actions_);
  }

 private:
  Eigen::Index observations_;
  Eigen::Index actions_;
  std::vector<Mlp<T>> members_;
};

}  // namespace ohprl::nn
