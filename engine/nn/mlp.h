// A multilayer perceptron with hand-written forward and backward passes: hidden layers of
// Dense -> LayerNorm (optional) -> tanh or ReLU, then a linear output layer (HIL-SERL's MLP:
// LayerNorm after each Dense, before the activation). Activations are columns: X is
// (features x batch). The network keeps no activations itself; a Tape per forward pass does,
// so one network can be evaluated on several batches before any backward pass.
//
// Products go through gemm() into the tape's own buffers, so a tape reused on batches of one size
// allocates nothing after its first use. With Execution::chunks > 1 the batch is cut into that
// many column blocks that run as independent jobs: every column's forward and input gradient is
// its own, and each block's parameter gradient goes to its own buffer, summed in block order at
// the end, so the result depends on the chunk count and never on how many workers ran it.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "engine/core/random.h"
#include "engine/nn/execution.h"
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
  Matrix<T> output;  // the linear output layer's result
  // backward's scratch, per column block: two gradients in flight and (blocks after the first)
  // a parameter-gradient buffer
  struct Scratch {
    std::array<Matrix<T>, 2> gradient;
    std::vector<T> parameter_gradient;
  };
  std::vector<Scratch> scratch;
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
  void forward(const Parameters<T>& params, const Matrix<T>& x, MlpTape<T>& tape,
               const Execution& execution = {}) const {
    const Eigen::Index batch = x.cols();
    tape.input = x;
    tape.hidden.resize(layers_.size());
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      auto& h = tape.hidden[i];
      h.output.resize(shape_.hidden[i], batch);
      if (shape_.layer_norm) {
        h.normalized.resize(shape_.hidden[i], batch);
        h.inv_std.resize(1, batch);
      }
    }
    tape.output.resize(shape_.outputs, batch);
    const ColumnBlocks blocks(batch, execution.chunks);
    for_each_index(execution.parallel, blocks.count, [&](std::size_t c) {
      forward_columns(params, tape, blocks.begin(c), blocks.size(c));
    });
  }

  /// Accumulates d(loss)/d(parameters) into params' gradients from d(loss)/d(output) (unless
  /// param_grads is false: only the input gradient is wanted); writes d(loss)/d(input) into *dx
  /// when dx is not null. The tape's scratch is reused.
  void backward(Parameters<T>& params, MlpTape<T>& tape, const Matrix<T>& d_output,
                Matrix<T>* dx, bool param_grads = true, const Execution& execution = {}) const {
    const Eigen::Index batch = d_output.cols();
    const ColumnBlocks blocks(batch, execution.chunks);
    if (dx != nullptr) dx->resize(shape_.inputs, batch);
    tape.scratch.resize(blocks.count);
    for_each_index(execution.parallel, blocks.count, [&](std::size_t c) {
      typename MlpTape<T>::Scratch& s = tape.scratch[c];
      T* sink = params.grads().data() + param_begin_;  // the first block adds in place
      if (c > 0 && param_grads) {
        s.parameter_gradient.assign(param_end_ - param_begin_, T(0));
        sink = s.parameter_gradient.data();
      }
      backward_columns(params, tape, s, d_output, dx, param_grads ? sink : nullptr,
                       blocks.begin(c), blocks.size(c));
    });
    if (!param_grads) return;
    T* grads = params.grads().data() + param_begin_;
    for (std::size_t c = 1; c < blocks.count; ++c) {  // in block order: the same on any workers
      const std::vector<T>& g = tape.scratch[c].parameter_gradient;
      for (std::size_t i = 0; i < g.size(); ++i) grads[i] += g[i];
    }
  }

 private:
  struct Layer {
    std::size_t weight = 0, bias = 0, scale = 0, shift = 0;
  };

  // [0, batch) cut into `chunks` nearly equal column blocks (fewer when the batch is smaller)
  struct ColumnBlocks {
    ColumnBlocks(Eigen::Index batch, int chunks)
        : batch(batch),
          count(static_cast<std::size_t>(std::max<Eigen::Index>(
              1, std::min<Eigen::Index>(batch, std::max(chunks, 1))))) {}
    [[nodiscard]] Eigen::Index begin(std::size_t c) const {
      return batch * static_cast<Eigen::Index>(c) / static_cast<Eigen::Index>(count);
    }
    [[nodiscard]] Eigen::Index size(std::size_t c) const { return begin(c + 1) - begin(c); }
    Eigen::Index batch;
    std::size_t count;
  };

  void forward_columns(const Parameters<T>& params, MlpTape<T>& tape, Eigen::Index begin,
                       Eigen::Index n) const {
    auto in = tape.input.middleCols(begin, n);
    const T* in_data = in.data();
    Eigen::Index in_rows = in.rows();
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      const Layer& l = layers_[i];
      auto& h = tape.hidden[i];
      auto z = h.output.middleCols(begin, n);
      gemm<T>(Op::none, Op::none, T(1), params.value(l.weight),
              ConstMatrixMap<T>(in_data, in_rows, n), T(0), z);
      z.colwise() += params.value(l.bias).col(0);
      if (shape_.layer_norm) normalize(params, l, h, begin, n);
      if (shape_.activation == Activation::tanh) {
        z.array() = z.array().tanh();
      } else {
        z.array() = z.array().max(T(0));
      }
      in_data = z.data();
      in_rows = z.rows();
    }
    auto out = tape.output.middleCols(begin, n);
    gemm<T>(Op::none, Op::none, T(1), params.value(out_weight_),
            ConstMatrixMap<T>(in_data, in_rows, n), T(0), out);
    out.colwise() += params.value(out_bias_).col(0);
  }

  // the columns [begin, begin + n) of the backward pass; parameter gradients go to `sink`
  // (this network's range of a gradient buffer) unless it is null
  void backward_columns(const Parameters<T>& params, MlpTape<T>& tape,
                        typename MlpTape<T>::Scratch& s, const Matrix<T>& d_output_all,
                        Matrix<T>* dx, T* sink, Eigen::Index begin, Eigen::Index n) const {
    const auto d_output = d_output_all.middleCols(begin, n);
    const auto top_input = layers_.empty() ? tape.input.middleCols(begin, n)
                                           : tape.hidden.back().output.middleCols(begin, n);
    if (sink != nullptr) accumulate(params, sink, out_weight_, out_bias_, d_output, top_input);
    if (layers_.empty()) {
      if (dx != nullptr) input_gradient(params, out_weight_, d_output, dx->middleCols(begin, n));
      return;
    }
    Matrix<T>* d = &s.gradient[0];
    Matrix<T>* below = &s.gradient[1];
    d->resize(top_input.rows(), n);
    input_gradient(params, out_weight_, d_output, *d);
    for (std::size_t k = layers_.size(); k-- > 0;) {
      const Layer& l = layers_[k];
      const auto& h = tape.hidden[k];
      // through the activation, in place: d becomes d(loss)/d(pre-activation)
      const auto output = h.output.middleCols(begin, n);
      if (shape_.activation == Activation::tanh) {
        d->array() *= T(1) - output.array().square();
      } else {
        d->array() *= (output.array() > T(0)).template cast<T>();
      }
      if (shape_.layer_norm) normalize_backward(params, sink, l, h, *d, begin);
      const auto input = k == 0 ? tape.input.middleCols(begin, n)
                                : tape.hidden[k - 1].output.middleCols(begin, n);
      if (sink != nullptr) accumulate(params, sink, l.weight, l.bias, *d, input);
      if (k > 0) {
        below->resize(input.rows(), n);
        input_gradient(params, l.weight, *d, *below);
        std::swap(d, below);
      } else if (dx != nullptr) {
        input_gradient(params, l.weight, *d, dx->middleCols(begin, n));
      }
    }
  }

  // this network's gradient of `block` inside `sink`
  MatrixMap<T> gradient_of(const Parameters<T>& params, T* sink, std::size_t block) const {
    const ParameterBlock& b = params.blocks()[block];
    return MatrixMap<T>(sink + (b.offset - param_begin_), b.rows, b.cols);
  }

  // z <- LayerNorm(z) scale + shift on the columns [begin, begin + n), keeping x-hat and 1/std
  void normalize(const Parameters<T>& params, const Layer& l, typename MlpTape<T>::Hidden& h,
                 Eigen::Index begin, Eigen::Index n) const {
    const T features = T(h.output.rows());
    const auto scale = params.value(l.scale).col(0).array();
    const auto shift = params.value(l.shift).col(0).array();
    for (Eigen::Index c = begin; c < begin + n; ++c) {
      const T mean = h.output.col(c).mean();
      h.normalized.col(c).array() = h.output.col(c).array() - mean;
      const T var = h.normalized.col(c).squaredNorm() / features;
      h.inv_std(0, c) = T(1) / std::sqrt(var + kLayerNormEpsilon);
      h.normalized.col(c) *= h.inv_std(0, c);
      h.output.col(c).array() = h.normalized.col(c).array() * scale + shift;
    }
  }

  // d: d(loss)/d(LayerNorm output) of the block's columns in, d(loss)/d(z) out
  void normalize_backward(const Parameters<T>& params, T* sink, const Layer& l,
                          const typename MlpTape<T>::Hidden& h, Matrix<T>& d,
                          Eigen::Index begin) const {
    const auto normalized = h.normalized.middleCols(begin, d.cols());
    if (sink != nullptr) {
      gradient_of(params, sink, l.scale) +=
          (d.array() * normalized.array()).rowwise().sum().matrix();
      gradient_of(params, sink, l.shift) += d.rowwise().sum();
    }
    d.array().colwise() *= params.value(l.scale).col(0).array();  // d(loss)/d(x-hat)
    const T features = T(d.rows());
    for (Eigen::Index c = 0; c < d.cols(); ++c) {
      const T sum = d.col(c).sum();
      const T dot = d.col(c).dot(normalized.col(c));
      d.col(c).array() = (h.inv_std(0, begin + c) / features) *
                         (features * d.col(c).array() - sum - normalized.col(c).array() * dot);
    }
  }

  // weight gradient += d input^T, bias gradient += row sums of d
  template <class D, class I>
  void accumulate(const Parameters<T>& params, T* sink, std::size_t weight, std::size_t bias,
                  const D& d, const I& input) const {
    MatrixMap<T> weight_grad = gradient_of(params, sink, weight);
    gemm<T>(Op::none, Op::transpose, T(1), d, input, T(1), weight_grad);
    gradient_of(params, sink, bias) += d.rowwise().sum();
  }

  // out = W^T d
  template <class D, class Out>
  static void input_gradient(const Parameters<T>& params, std::size_t weight, const D& d,
                             Out&& out) {
    gemm<T>(Op::transpose, Op::none, T(1), params.value(weight), d, T(0), out);
  }

  MlpShape shape_;
  std::vector<Layer> layers_;
  std::size_t first_block_ = 0;
  std::size_t out_weight_ = 0;
  std::size_t out_bias_ = 0;
  std::size_t param_begin_ = 0, param_end_ = 0;
};

}  // namespace ohprl::nn
