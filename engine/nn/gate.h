// The preference gate beta_psi(s) in (0, 1): an MLP with one output through a sigmoid.
#pragma once

#include <string>

#include "engine/nn/mlp.h"

namespace ohprl::nn {

template <class T>
struct GateTape {
  MlpTape<T> mlp;
  Matrix<T> beta;     // 1 x B
  Matrix<T> d_logit;  // backward's scratch
};

template <class T>
class Gate {
 public:
  Gate(Parameters<T>& params, const std::string& name, Eigen::Index observations,
       std::vector<Eigen::Index> hidden, bool layer_norm = true,
       Precision precision = Precision::fp32)
      : mlp_(
            params, name,
            MlpShape{observations, std::move(hidden), 1, layer_norm, Activation::tanh, precision}) {
  }

  void initialize(Parameters<T>& params, RandomStream& rng) const { mlp_.initialize(params, rng); }

  void forward(const Parameters<T>& params, const Matrix<T>& obs, GateTape<T>& tape) const {
    mlp_.forward(params, obs, tape.mlp);
    tape.beta = (T(1) / (T(1) + (-tape.mlp.output.array()).exp())).matrix();
  }

  /// Accumulates parameter gradients from d(loss)/d(beta) (1 x B) into `gradient` (a buffer of
  /// the parameters' layout).
  void backward(const Parameters<T>& params, GateTape<T>& tape, const Matrix<T>& d_beta,
                Buffer<T>* gradient) const {
    tape.d_logit = d_beta.array() * tape.beta.array() * (T(1) - tape.beta.array());
    mlp_.backward(params, tape.mlp, tape.d_logit, nullptr, gradient);
  }

 private:
  Mlp<T> mlp_;
};

}  // namespace ohprl::nn
