// A multilayer perceptron with hand-written forward and backward passes: hidden layers of
// Dense -> LayerNorm (optional) -> tanh or ReLU, then a linear output layer (HIL-SERL's MLP:
// LayerNorm after each Dense, before the activation). Activations are columns: X is
// (features x batch). The network keeps no activations itself; a Tape per forward pass does,
// so one network can be evaluated on several batches before any backward pass.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "engine/core/random.h"
#include "engine/nn/parameters.h"

namespace ohprl::nn {

enum class Activation { tanh, relu };

struct MlpShape {
  Eigen::Index inputs = 0;
  std::vector<Eigen::Index> hidden = {256, 256};
  Eigen::Index outputs = 1;
  bool layer_norm = true;
  Activation activation = Activation::tanh;
};

template <class T>
struct MlpTape {
  struct Hidden {
    Matrix<T> input;       // x
    Matrix<T> normalized;  // LayerNorm's x-hat (or the Dense output without LayerNorm)
    Matrix<T> inv_std;     // 1 x batch
    Matrix<T> output;      // activation(...)
  };
  std::vector<Hidden> hidden;
  Matrix<T> input;   // x, kept only when there are no hidden layers
  Matrix<T> output;  // the linear output layer's result
};

template <class T>
class Mlp {
 public:
  static constexpr T kLayerNormEpsilon = T(1e-6);

  Mlp(Parameters<T>& params, const std::string& name, MlpShape shape) : shape_(std::move(shape)) {
    Eigen::Index in = shape_.inputs;
    for (std::size_t i = 0; i < shape_.hidden.size(); ++i) {
      const std::string prefix = name + ".hidden" + std::to_string(i);
      Layer layer;
      layer.weight = params.add(prefix + ".weight", shape_.hidden[i], in);
      layer.bias = params.add(prefix + ".bias", shape_.hidden[i], 1);
      if (shape_.layer_norm) {
        layer.scale = params.add(prefix + ".norm_scale", shape_.hidden[i], 1);
        layer.shift = params.add(prefix + ".norm_shift", shape_.hidden[i], 1);
      }
      layers_.push_back(layer);
      in = shape_.hidden[i];
    }
    out_weight_ = params.add(name + ".output.weight", shape_.outputs, in);
    out_bias_ = params.add(name + ".output.bias", shape_.outputs, 1);
  }

  [[nodiscard]] const MlpShape& shape() const noexcept { return shape_; }

  /// Xavier-uniform weights, zero biases, unit LayerNorm scale.
  void initialize(Parameters<T>& params, RandomStream& rng) const {
    auto xavier = [&](std::size_t block) {
      MatrixMap<T> w = params.value(block);
      const double limit = std::sqrt(6.0 / static_cast<double>(w.rows() + w.cols()));
      for (Eigen::Index k = 0; k < w.size(); ++k) w.data()[k] = T(rng.uniform(-limit, limit));
    };
    for (const Layer& l : layers_) {
      xavier(l.weight);
      params.value(l.bias).setZero();
      if (shape_.layer_norm) {
        params.value(l.scale).setOnes();
        params.value(l.shift).setZero();
      }
    }
    xavier(out_weight_);
    params.value(out_bias_).setZero();
  }

  /// tape.output = f(x), with everything backward() needs kept in the tape.
  void forward(const Parameters<T>& params, const Matrix<T>& x, MlpTape<T>& tape) const {
    tape.hidden.resize(layers_.size());
    const Matrix<T>* in = &x;
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      const Layer& l = layers_[i];
      auto& h = tape.hidden[i];
      h.input = *in;
      Matrix<T> z = params.value(l.weight) * h.input;
      z.colwise() += params.value(l.bias).col(0);
      if (shape_.layer_norm) {
        const Eigen::Index n = z.rows();
        h.inv_std.resize(1, z.cols());
        h.normalized.resize(z.rows(), z.cols());
        for (Eigen::Index c = 0; c < z.cols(); ++c) {
          const T mean = z.col(c).mean();
          const T var = (z.col(c).array() - mean).square().sum() / T(n);
          h.inv_std(0, c) = T(1) / std::sqrt(var + kLayerNormEpsilon);
          h.normalized.col(c) = (z.col(c).array() - mean) * h.inv_std(0, c);
        }
        z = (h.normalized.array().colwise() * params.value(l.scale).col(0).array()).matrix();
        z.colwise() += params.value(l.shift).col(0);
      } else {
        h.normalized = z;
      }
      h.output = shape_.activation == Activation::tanh ? Matrix<T>(z.array().tanh())
                                                       : Matrix<T>(z.array().max(T(0)));
      in = &h.output;
    }
    if (layers_.empty()) tape.input = x;
    tape.output = params.value(out_weight_) * (*in);
    tape.output.colwise() += params.value(out_bias_).col(0);
  }

  /// Accumulates d(loss)/d(parameters) into params' gradients from d(loss)/d(output) (unless
  /// param_grads is false: only the input gradient is wanted); writes d(loss)/d(input) into *dx
  /// when dx is not null.
  void backward(Parameters<T>& params, const MlpTape<T>& tape, const Matrix<T>& d_output,
                Matrix<T>* dx, bool param_grads = true) const {
    const Matrix<T>& top_input = layers_.empty() ? tape.input : tape.hidden.back().output;
    if (param_grads) {
      params.grad(out_weight_) += d_output * top_input.transpose();
      params.grad(out_bias_) += d_output.rowwise().sum();
    }
    Matrix<T> d = params.value(out_weight_).transpose() * d_output;
    for (std::size_t k = layers_.size(); k-- > 0;) {
      const Layer& l = layers_[k];
      const auto& h = tape.hidden[k];
      // through the activation
      Matrix<T> dz = shape_.activation == Activation::tanh
                         ? Matrix<T>(d.array() * (T(1) - h.output.array().square()))
                         : Matrix<T>(d.array() * (h.output.array() > T(0)).template cast<T>());
      if (shape_.layer_norm) {
        if (param_grads) {
          params.grad(l.scale) += (dz.array() * h.normalized.array()).rowwise().sum().matrix();
          params.grad(l.shift) += dz.rowwise().sum();
        }
        const Matrix<T> dxhat = (dz.array().colwise() * params.value(l.scale).col(0).array()).matrix();
        const T n = T(dz.rows());
        for (Eigen::Index c = 0; c < dz.cols(); ++c) {
          const T sum = dxhat.col(c).sum();
          const T dot = dxhat.col(c).dot(h.normalized.col(c));
          dz.col(c) = (h.inv_std(0, c) / n) *
                      (n * dxhat.col(c).array() - sum - h.normalized.col(c).array() * dot).matrix();
        }
      }
      if (param_grads) {
        params.grad(l.weight) += dz * h.input.transpose();
        params.grad(l.bias) += dz.rowwise().sum();
      }
      if (k > 0 || dx != nullptr) d = params.value(l.weight).transpose() * dz;
    }
    if (dx != nullptr) *dx = std::move(d);
  }

 private:
  struct Layer {
    std::size_t weight = 0, bias = 0, scale = 0, shift = 0;
  };
  MlpShape shape_;
  std::vector<Layer> layers_;
  std::size_t out_weight_ = 0;
  std::size_t out_bias_ = 0;
};

}  // namespace ohprl::nn
