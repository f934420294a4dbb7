// An ensemble of Q networks on (observation, action): N independent MLPs on the concatenated
// input, one output each. The ensemble size is 2 by default, as in HIL-SERL.
#pragma once

#include <string>
#include <vector>

#include "engine/nn/mlp.h"

namespace ohprl::nn {

template <class T>
struct CriticTapes {
  Matrix<T> input;  // (S + A) x B
  std::vector<MlpTape<T>> members;
  Matrix<T> q;  // N x B
};

template <class T>
class CriticEnsemble {
 public:
  CriticEnsemble(Parameters<T>& params, const std::string& name, Eigen::Index observations,
                 Eigen::Index actions, int members, std::vector<Eigen::Index> hidden,
                 bool layer_norm = true)
      : observations_(observations), actions_(actions) {
    for (int i = 0; i < members; ++i) {
      members_.emplace_back(params, name + ".q" + std::to_string(i),
                            MlpShape{observations + actions, hidden, 1, layer_norm});
    }
  }

  [[nodiscard]] int size() const noexcept { return static_cast<int>(members_.size()); }
  void initialize(Parameters<T>& params, RandomStream& rng) const {
    for (const Mlp<T>& m : members_) m.initialize(params, rng);
  }

  /// tapes.q(i, b) = Q_i(obs_b, action_b).
  void forward(const Parameters<T>& params, const Matrix<T>& obs, const Matrix<T>& action,
               CriticTapes<T>& tapes) const {
    tapes.input.resize(observations_ + actions_, obs.cols());
    tapes.input.topRows(observations_) = obs;
    tapes.input.bottomRows(actions_) = action;
    tapes.members.resize(members_.size());
    tapes.q.resize(static_cast<Eigen::Index>(members_.size()), obs.cols());
    for (std::size_t i = 0; i < members_.size(); ++i) {
      members_[i].forward(params, tapes.input, tapes.members[i]);
      tapes.q.row(static_cast<Eigen::Index>(i)) = tapes.members[i].output;
    }
  }

  /// Accumulates parameter gradients from d(loss)/d(q) (N x B), unless param_grads is false;
  /// writes d(loss)/d(action) (A x B, summed over members) when d_action is not null.
  void backward(Parameters<T>& params, const CriticTapes<T>& tapes, const Matrix<T>& d_q,
                Matrix<T>* d_action, bool param_grads = true) const {
    if (d_action != nullptr) d_action->setZero(actions_, d_q.cols());
    Matrix<T> d_input;
    for (std::size_t i = 0; i < members_.size(); ++i) {
      const Matrix<T> d_out = d_q.row(static_cast<Eigen::Index>(i));
      members_[i].backward(params, tapes.members[i], d_out, d_action ? &d_input : nullptr,
                           param_grads);
      if (d_action != nullptr) *d_action += d_input.bottomRows(actions_);
    }
  }

 private:
  Eigen::Index observations_;
  Eigen::Index actions_;
  std::vector<Mlp<T>> members_;
};

}  // namespace ohprl::nn
