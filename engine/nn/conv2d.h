// A 2-D convolution with hand-written forward and backward passes, for the image encoders
// (issue 19). An image is one column of its batch, channel-major: index c*H*W + y*W + x. Each
// sample is unfolded (im2col) into a (Ho*Wo x C*k*k) matrix whose column r is the image shifted
// for kernel tap r, so that the convolution is one product per sample: out (Ho*Wo x F) = cols *
// W^T, which is again channel-major. Backward recomputes the unfolding rather than keeping it
// (a 64 x 64 image's is 27 times its size), and folds the input gradient back (col2im).
// ReLU, when chosen, is applied to the output and its mask taken from it.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/core/random.h"
#include "engine/nn/gemm.h"
#include "engine/nn/parameters.h"

namespace ohprl::nn {

struct Conv2dShape {
  Eigen::Index channels = 3, height = 64, width = 64;
  Eigen::Index filters = 16;
  Eigen::Index kernel = 3, stride = 1, padding = 1;
  bool relu = true;

  [[nodiscard]] Eigen::Index out_height() const {
    return (height + 2 * padding - kernel) / stride + 1;
  }
  [[nodiscard]] Eigen::Index out_width() const {
    return (width + 2 * padding - kernel) / stride + 1;
  }
  [[nodiscard]] Eigen::Index inputs() const { return channels * height * width; }
  [[nodiscard]] Eigen::Index outputs() const { return filters * out_height() * out_width(); }
  [[nodiscard]] Eigen::Index taps() const { return channels * kernel * kernel; }
};

template <class T>
struct Conv2dTape {
  Matrix<T> input;   // inputs x batch
  Matrix<T> output;  // outputs x batch (after ReLU when chosen)
  Matrix<T> cols;    // scratch: one sample's unfolding
  Matrix<T> d_cols;  // scratch: its gradient
  Matrix<T> d_out;   // scratch: one sample's output gradient (pixels x filters)
};

template <class T>
class Conv2d {
 public:
  Conv2d(Parameters<T>& params, const std::string& name, Conv2dShape shape) : shape_(shape) {
    if (shape_.kernel < 1 || shape_.stride < 1 || shape_.padding < 0 || shape_.out_height() < 1 ||
        shape_.out_width() < 1) {
      throw std::invalid_argument(name + ": a kernel of " + std::to_string(shape_.kernel) +
                                  " does not fit a " + std::to_string(shape_.height) + "x" +
                                  std::to_string(shape_.width) + " image");
    }
    weight_ = params.add(name + ".weight", shape_.filters, shape_.taps());
    bias_ = params.add(name + ".bias", shape_.filters, 1);
  }

  [[nodiscard]] const Conv2dShape& shape() const noexcept { return shape_; }

  /// He-uniform weights (for ReLU), zero biases.
  void initialize(Parameters<T>& params, RandomStream& rng) const {
    MatrixMap<T> w = params.value(weight_);
    const double limit = std::sqrt(6.0 / static_cast<double>(shape_.taps()));
    for (Eigen::Index k = 0; k < w.size(); ++k) w.data()[k] = T(rng.uniform(-limit, limit));
    params.value(bias_).setZero();
  }

  void forward(const Parameters<T>& params, const Matrix<T>& x, Conv2dTape<T>& tape) const {
    check_rows(x, shape_.inputs(), "input");
    tape.input = x;
    const Eigen::Index pixels = shape_.out_height() * shape_.out_width();
    tape.output.resize(shape_.outputs(), x.cols());
    tape.cols.resize(pixels, shape_.taps());
    const auto bias = params.value(bias_);
    for (Eigen::Index b = 0; b < x.cols(); ++b) {
      unfold(x.col(b).data(), tape.cols);
      Eigen::Map<Matrix<T>> out(tape.output.col(b).data(), pixels, shape_.filters);
      gemm<T>(Op::none, Op::transpose, T(1), tape.cols, params.value(weight_), T(0), out);
      out.rowwise() += bias.col(0).transpose();
      if (shape_.relu) out = out.cwiseMax(T(0));
    }
  }

  /// Accumulates the parameter gradient into `gradient` (the parameters' layout; null: none)
  /// and writes d(loss)/d(input) into *dx when not null.
  void backward(const Parameters<T>& params, Conv2dTape<T>& tape, const Matrix<T>& d_output,
                Matrix<T>* dx, Buffer<T>* gradient) const {
    check_rows(d_output, shape_.outputs(), "output gradient");
    if (gradient != nullptr && gradient->size() != params.size()) {
      throw std::logic_error("gradient buffer of another layout");
    }
    const Eigen::Index pixels = shape_.out_height() * shape_.out_width();
    const ParameterBlock& wb = params.blocks()[weight_];
    const ParameterBlock& bb = params.blocks()[bias_];
    if (dx != nullptr) dx->setZero(shape_.inputs(), tape.input.cols());
    Matrix<T>& d_out = tape.d_out;
    for (Eigen::Index b = 0; b < tape.input.cols(); ++b) {
      d_out = Eigen::Map<const Matrix<T>>(d_output.col(b).data(), pixels, shape_.filters);
      if (shape_.relu) {
        const Eigen::Map<const Matrix<T>> y(tape.output.col(b).data(), pixels, shape_.filters);
        d_out = (y.array() > T(0)).select(d_out, T(0));
      }
      if (gradient != nullptr) {
        unfold(tape.input.col(b).data(), tape.cols);
        MatrixMap<T> dw(gradient->data() + wb.offset, wb.rows, wb.cols);
        gemm<T>(Op::transpose, Op::none, T(1), d_out, tape.cols, T(1), dw);
        MatrixMap<T> db(gradient->data() + bb.offset, bb.rows, bb.cols);
        db.col(0) += d_out.colwise().sum().transpose();
      }
      if (dx != nullptr) {
        tape.d_cols.resize(pixels, shape_.taps());
        gemm<T>(Op::none, Op::none, T(1), d_out, params.value(weight_), T(0), tape.d_cols);
        fold(tape.d_cols, dx->col(b).data());
      }
    }
  }

 private:
  static void check_rows(const Matrix<T>& m, Eigen::Index rows, const char* what) {
    if (m.rows() != rows) {
      throw std::invalid_argument(std::string("conv2d: ") + what + " of " +
                                  std::to_string(m.rows()) + " rows, not " + std::to_string(rows));
    }
  }

  // visits every (output pixel, tap) with the input index it reads, or -1 in the padding
  template <class Visit>
  void for_each_tap(Visit&& visit) const {
    const Eigen::Index k = shape_.kernel, ho = shape_.out_height(), wo = shape_.out_width();
    for (Eigen::Index c = 0; c < shape_.channels; ++c) {
      for (Eigen::Index ky = 0; ky < k; ++ky) {
        for (Eigen::Index kx = 0; kx < k; ++kx) {
          const Eigen::Index tap = (c * k + ky) * k + kx;
          for (Eigen::Index oy = 0; oy < ho; ++oy) {
            const Eigen::Index y = oy * shape_.stride - shape_.padding + ky;
            for (Eigen::Index ox = 0; ox < wo; ++ox) {
              const Eigen::Index x = ox * shape_.stride - shape_.padding + kx;
              const bool inside = y >= 0 && y < shape_.height && x >= 0 && x < shape_.width;
              visit(oy * wo + ox, tap, inside ? (c * shape_.height + y) * shape_.width + x : -1);
            }
          }
        }
      }
    }
  }

  void unfold(const T* image, Matrix<T>& cols) const {
    for_each_tap([&](Eigen::Index p, Eigen::Index tap, Eigen::Index i) {
      cols(p, tap) = i < 0 ? T(0) : image[i];
    });
  }

  void fold(const Matrix<T>& d_cols, T* d_image) const {
    for_each_tap([&](Eigen::Index p, Eigen::Index tap, Eigen::Index i) {
      if (i >= 0) d_image[i] += d_cols(p, tap);
    });
  }

  Conv2dShape shape_;
  std::size_t weight_ = 0, bias_ = 0;
};

}  // namespace ohprl::nn
