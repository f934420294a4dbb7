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
  Precision precision = Precision::fp32;  // of its single-precision matrix products (gemm.h)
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
  static constexpr Eigen::Index kStatisticsGroup = 4;  // columns whose LayerNorm sums run together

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
      gemm<T>(Op::none, Op::none, T(1), params.value(l.weight), *in, T(0), h.output,
              shape_.precision);
      bias_normalize_activate(params, l, h);
      in = &h.output;
    }
    tape.output.resize(shape_.outputs, batch);
    gemm<T>(Op::none, Op::none, T(1), params.value(out_weight_), *in, T(0), tape.output,
            shape_.precision);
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
        gemm<T>(Op::none, Op::transpose, T(1), *d, input, T(1), weight_grad, shape_.precision);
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

  // Four columns at a time, while they are in the cache: z = W x + b (W x already in h.output),
  // then LayerNorm (keeping x-hat and 1/std for backward) and the activation, in place.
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
    h.normalized.resize(h.output.rows(), batch);
    h.inv_std.resize(1, batch);
    const auto scale = params.value(l.scale).col(0).array();
    const auto shift = params.value(l.shift).col(0).array();
    for (Eigen::Index first = 0; first < batch; first += kStatisticsGroup) {
      const Eigen::Index group = std::min(kStatisticsGroup, batch - first);
      for (Eigen::Index c = first; c < first + group; ++c) {
        h.normalized.col(c) = h.output.col(c) + bias;
      }
      std::array<T, kStatisticsGroup> mean{}, inv_std{};
      column_statistics(h.normalized, first, group, mean, inv_std);
      for (Eigen::Index j = 0; j < group; ++j) {
        auto x_hat = h.normalized.col(first + j).array();
        h.inv_std(0, first + j) = inv_std[j];
        x_hat = (x_hat - mean[j]) * inv_std[j];
        h.output.col(first + j).array() = x_hat * scale + shift;
        activate(h.output.col(first + j).array());
      }
    }
  }

  // LayerNorm's mean and 1 / std of columns [first, first + group) of z, group <= 4, in two
  // passes (the mean, then the squared deviations). The four columns' sums run in one loop: one
  // column's sum alone waits on its own additions, four keep the vector units busy (the
  // forward pass a fifth faster). Missing lanes of a short group read the last column again,
  // so no lane reads past the batch; every lane runs the same loop.
  static void column_statistics(const Matrix<T>& z, Eigen::Index first, Eigen::Index group,
                                std::array<T, kStatisticsGroup>& mean,
                                std::array<T, kStatisticsGroup>& inv_std) {
    const Eigen::Index rows = z.rows();
    const T* x[kStatisticsGroup];
    for (Eigen::Index j = 0; j < kStatisticsGroup; ++j) {
      x[j] = z.col(first + std::min(j, group - 1)).data();
    }
    T s0 = 0, s1 = 0, s2 = 0, s3 = 0;
#pragma omp simd reduction(+ : s0, s1, s2, s3)
    for (Eigen::Index i = 0; i < rows; ++i) {
      s0 += x[0][i];
      s1 += x[1][i];
      s2 += x[2][i];
      s3 += x[3][i];
    }
    const T n = T(rows);
    mean = {s0 / n, s1 / n, s2 / n, s3 / n};
    T q0 = 0, q1 = 0, q2 = 0, q3 = 0;
#pragma omp simd reduction(+ : q0, q1, q2, q3)
    for (Eigen::Index i = 0; i < rows; ++i) {
      const T d0 = x[0][i] - mean[0], d1 = x[1][i] - mean[1], d2 = x[2][i] - mean[2],
              d3 = x[3][i] - mean[3];
      q0 += d0 * d0;
      q1 += d1 * d1;
      q2 += d2 * d2;
      q3 += d3 * d3;
    }
    inv_std = {
        T(1) / std::sqrt(q0 / n + kLayerNormEpsilon), T(1) / std::sqrt(q1 / n + kLayerNormEpsilon),
        T(1) / std::sqrt(q2 / n + kLayerNormEpsilon), T(1) / std::sqrt(q3 / n + kLayerNormEpsilon)};
  }

  template <class Column>
  void activate(Column&& z) const {
    if (shape_.activation == Activation::tanh) {
      z = z.tanh();
    } else {
      z = z.max(T(0));
    }
  }

  // d: d(loss)/d(activation output) in, d(loss)/d(W x + b) out, four columns at a time; the
  // bias (and LayerNorm's scale and shift) gradients are summed into sink on the way, in
  // column order for each
  void activate_normalize_backward(const Parameters<T>& params, T* sink, const Layer& l,
                                   const typename MlpTape<T>::Hidden& h, Matrix<T>& d) const {
    const T features = T(d.rows());
    const bool tanh = shape_.activation == Activation::tanh;
    for (Eigen::Index first = 0; first < d.cols(); first += kStatisticsGroup) {
      const Eigen::Index group = std::min(kStatisticsGroup, d.cols() - first);
      for (Eigen::Index c = first; c < first + group; ++c) {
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
        }
      }
      if (shape_.layer_norm) {
        std::array<T, kStatisticsGroup> sum{}, dot{};
        column_sums_and_dots(d, h.normalized, first, group, sum, dot);
        for (Eigen::Index j = 0; j < group; ++j) {
          auto g = d.col(first + j).array();
          const auto x_hat = h.normalized.col(first + j).array();
          g = (h.inv_std(0, first + j) / features) * (features * g - sum[j] - x_hat * dot[j]);
        }
      }
      if (sink != nullptr) {
        for (Eigen::Index c = first; c < first + group; ++c) {
          gradient_of(params, sink, l.bias).col(0) += d.col(c);
        }
      }
    }
  }

  // For LayerNorm's backward, of columns [first, first + group) (group <= 4): the sum of g and
  // its dot product with x-hat, the four columns' sums in one loop as in column_statistics
  static void column_sums_and_dots(const Matrix<T>& g, const Matrix<T>& x_hat, Eigen::Index first,
                                   Eigen::Index group, std::array<T, kStatisticsGroup>& sum,
                                   std::array<T, kStatisticsGroup>& dot) {
    const T *a[kStatisticsGroup], *x[kStatisticsGroup];
    for (Eigen::Index j = 0; j < kStatisticsGroup; ++j) {
      a[j] = g.col(first + std::min(j, group - 1)).data();
      x[j] = x_hat.col(first + std::min(j, group - 1)).data();
    }
    T s0 = 0, s1 = 0, s2 = 0, s3 = 0, p0 = 0, p1 = 0, p2 = 0, p3 = 0;
#pragma omp simd reduction(+ : s0, s1, s2, s3, p0, p1, p2, p3)
    for (Eigen::Index i = 0; i < g.rows(); ++i) {
      s0 += a[0][i];
      s1 += a[1][i];
      s2 += a[2][i];
      s3 += a[3][i];
      p0 += a[0][i] * x[0][i];
      p1 += a[1][i] * x[1][i];
      p2 += a[2][i] * x[2][i];
      p3 += a[3][i] * x[3][i];
    }
    sum = {s0, s1, s2, s3};
    dot = {p0, p1, p2, p3};
  }

  // weight gradient += d input^T, bias gradient += row sums of d
  void accumulate(const Parameters<T>& params, T* sink, std::size_t weight, std::size_t bias,
                  const Matrix<T>& d, const Matrix<T>& input) const {
    MatrixMap<T> weight_grad = gradient_of(params, sink, weight);
    gemm<T>(Op::none, Op::transpose, T(1), d, input, T(1), weight_grad, shape_.precision);
    gradient_of(params, sink, bias) += d.rowwise().sum();
  }

  // out = W^T d
  void input_gradient(const Parameters<T>& params, std::size_t weight, const Matrix<T>& d,
                      Matrix<T>& out) const {
    const ConstMatrixMap<T> w = params.value(weight);
    out.resize(w.cols(), d.cols());
    gemm<T>(Op::transpose, Op::none, T(1), w, d, T(0), out, shape_.precision);
  }

  MlpShape shape_;
  std::vector<Layer> layers_;
  std::size_t first_block_ = 0;
  std::size_t out_weight_ = 0;
  std::size_t out_bias_ = 0;
  std::size_t param_begin_ = 0, param_end_ = 0;
};

}  // namespace ohprl::nn
