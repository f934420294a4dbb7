// A multilayer perceptron with hand-written forward and backward passes: hidden layers of
// Dense -> LayerNorm (optional) -> tanh or ReLU, then a linear output layer (HIL-SERL's MLP:
// LayerNorm after each Dense, before the activation). Activations are columns: X is
// (features x batch). The network keeps no activations itself; a Tape per forward pass does,
// so one network can be evaluated on several batches before any backward pass.
//
// Products go through gemm() into the tape's own buffers, so a tape reused on batches of one size
// allocates nothing after its first use. Parameter gradients accumulate into the parameters' own
// gradient buffer, or into another buffer of the same layout (a column block's share of a batch,
// which the learner sums in block order).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/random.h"
#include "engine/nn/gemm.h"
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
    Matrix<T> normalized;  // LayerNorm's x-hat (empty without LayerNorm)
    Matrix<T> inv_std;     // 1 x batch
    Matrix<T> output;      // activation(...)
  };
  Matrix<T> input;  // x
  std::vector<Hidden> hidden;
  Matrix<T> output;                   // the linear output layer's result
  std::array<Matrix<T>, 2> gradient;  // backward's scratch: two gradients in flight
};

template <class T>
class Mlp {
 public:
  static constexpr T kLayerNormEpsilon = T(1e-6);

  Mlp(Parameters<T>& params, const std::string& name, MlpShape shape) : shape_(std::move(shape)) {
    Eigen::Index in = shape_.inputs;
    first_block_ = params.blocks().size();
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
    // the blocks were added in one run, so this network's parameters are one contiguous range
    param_begin_ = params.blocks()[first_block_].offset;
    param_end_ = params.size();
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
    const Eigen::Index batch = x.cols();
    tape.input = x;
    tape.hidden.resize(layers_.size());
    const Matrix<T>* in = &tape.input;
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      const Layer& l = layers_[i];
      auto& h = tape.hidden[i];
      h.output.resize(shape_.hidden[i], batch);
      gemm<T>(Op::none, Op::none, T(1), params.value(l.weight), *in, T(0), h.output);
      bias_normalize_activate(params, l, h);
      in = &h.output;
    }
    tape.output.resize(shape_.outputs, batch);
    gemm<T>(Op::none, Op::none, T(1), params.value(out_weight_), *in, T(0), tape.output);
    tape.output.colwise() += params.value(out_bias_).col(0);
  }

  /// Accumulates d(loss)/d(parameters) from d(loss)/d(output) into `gradient`, a buffer of the
  /// parameters' layout (their own grads(), or another: a column block's share, an actor
  /// gradient kept apart from the parameters); null when only the input gradient is wanted.
  /// Writes d(loss)/d(input) into *dx when dx is not null.
  void backward(const Parameters<T>& params, MlpTape<T>& tape, const Matrix<T>& d_output,
                Matrix<T>* dx, Buffer<T>* gradient) const {
    T* sink = nullptr;
    if (gradient != nullptr) {
      if (gradient->size() != params.size()) {
        throw std::logic_error("gradient buffer of another layout");
      }
      sink = gradient->data() + param_begin_;
    }
    const Matrix<T>& top_input = layers_.empty() ? tape.input : tape.hidden.back().output;
    if (sink != nullptr) accumulate(params, sink, out_weight_, out_bias_, d_output, top_input);
    if (layers_.empty()) {
      if (dx != nullptr) input_gradient(params, out_weight_, d_output, *dx);
      return;
    }
    Matrix<T>* d = &tape.gradient[0];
    Matrix<T>* below = &tape.gradient[1];
    input_gradient(params, out_weight_, d_output, *d);
    for (std::size_t k = layers_.size(); k-- > 0;) {
      const Layer& l = layers_[k];
      const auto& h = tape.hidden[k];
      // d becomes d(loss)/d(W x + b), and the bias, scale and shift gradients are summed
      activate_normalize_backward(params, sink, l, h, *d);
      const Matrix<T>& input = k == 0 ? tape.input : tape.hidden[k - 1].output;
      if (sink != nullptr) {
        MatrixMap<T> weight_grad = gradient_of(params, sink, l.weight);
        gemm<T>(Op::none, Op::transpose, T(1), *d, input, T(1), weight_grad);
      }
      if (k > 0) {
        input_gradient(params, l.weight, *d, *below);
        std::swap(d, below);
      } else if (dx != nullptr) {
        input_gradient(params, l.weight, *d, *dx);
      }
    }
  }

 private:
  struct Layer {
    std::size_t weight = 0, bias = 0, scale = 0, shift = 0;
  };

  // this network's gradient of `block` inside `sink`
  MatrixMap<T> gradient_of(const Parameters<T>& params, T* sink, std::size_t block) const {
    const ParameterBlock& b = params.blocks()[block];
    return MatrixMap<T>(sink + (b.offset - param_begin_), b.rows, b.cols);
  }

  // Each column in turn, while it is in the cache: z = W x + b (W x already in h.output), then
  // LayerNorm (keeping x-hat and 1/std for backward) and the activation, in place.
  void bias_normalize_activate(const Parameters<T>& params, const Layer& l,
                               typename MlpTape<T>::Hidden& h) const {
    const Eigen::Index batch = h.output.cols();
    const auto bias = params.value(l.bias).col(0);
    if (!shape_.layer_norm) {
      for (Eigen::Index c = 0; c < batch; ++c) {
        h.output.col(c) += bias;
        activate(h.output.col(c).array());
      }
      return;
    }
    const T features = T(h.output.rows());
    h.normalized.resize(h.output.rows(), batch);
    h.inv_std.resize(1, batch);
    const auto scale = params.value(l.scale).col(0).array();
    const auto shift = params.value(l.shift).col(0).array();
    for (Eigen::Index c = 0; c < batch; ++c) {
      auto x_hat = h.normalized.col(c);
      x_hat = h.output.col(c) + bias;
      x_hat.array() -= x_hat.mean();
      const T inv_std = T(1) / std::sqrt(x_hat.squaredNorm() / features + kLayerNormEpsilon);
      h.inv_std(0, c) = inv_std;
      x_hat *= inv_std;
      h.output.col(c).array() = x_hat.array() * scale + shift;
      activate(h.output.col(c).array());
    }
  }

  template <class Column>
  void activate(Column&& z) const {
    if (shape_.activation == Activation::tanh) {
      z = z.tanh();
    } else {
      z = z.max(T(0));
    }
  }

  // d: d(loss)/d(activation output) in, d(loss)/d(W x + b) out, column by column; the bias
  // (and LayerNorm's scale and shift) gradients are summed into sink on the way
  void activate_normalize_backward(const Parameters<T>& params, T* sink, const Layer& l,
                                   const typename MlpTape<T>::Hidden& h, Matrix<T>& d) const {
    const T features = T(d.rows());
    const bool tanh = shape_.activation == Activation::tanh;
    for (Eigen::Index c = 0; c < d.cols(); ++c) {
      auto g = d.col(c);
      const auto y = h.output.col(c).array();
      if (tanh) {
        g.array() *= T(1) - y.square();
      } else {
        g.array() *= (y > T(0)).template cast<T>();
      }
      if (shape_.layer_norm) {
        const auto x_hat = h.normalized.col(c);
        if (sink != nullptr) {
          gradient_of(params, sink, l.scale).col(0) += g.cwiseProduct(x_hat);
          gradient_of(params, sink, l.shift).col(0) += g;
        }
        g.array() *= params.value(l.scale).col(0).array();  // d(loss)/d(x-hat)
        const T sum = g.sum();
        const T dot = g.dot(x_hat);
        g.array() =
            (h.inv_std(0, c) / features) * (features * g.array() - sum - x_hat.array() * dot);
      }
      if (sink != nullptr) gradient_of(params, sink, l.bias).col(0) += g;
    }
  }

  // weight gradient += d input^T, bias gradient += row sums of d
  void accumulate(const Parameters<T>& params, T* sink, std::size_t weight, std::size_t bias,
                  const Matrix<T>& d, const Matrix<T>& input) const {
    MatrixMap<T> weight_grad = gradient_of(params, sink, weight);
    gemm<T>(Op::none, Op::transpose, T(1), d, input, T(1), weight_grad);
    gradient_of(params, sink, bias) += d.rowwise().sum();
  }

  // out = W^T d
  static void input_gradient(const Parameters<T>& params, std::size_t weight, const Matrix<T>& d,
                             Matrix<T>& out) {
    const ConstMatrixMap<T> w = params.value(weight);
    out.resize(w.cols(), d.cols());
    gemm<T>(Op::transpose, Op::none, T(1), w, d, T(0), out);
  }

  MlpShape shape_;
  std::vector<Layer> layers_;
  std::size_t first_block_ = 0;
  std::size_t out_weight_ = 0;
  std::size_t out_bias_ = 0;
  std::size_t param_begin_ = 0, param_end_ = 0;
};

}  // namespace ohprl::nn
