// Spatial softmax (Levine et al. 2016, robomimic's image head): each channel of a C x H x W
// feature map (channel-major columns, as conv2d.h) becomes a distribution over its pixels,
// softmax(x / temperature), whose expected image coordinates in [-1, 1] are two features: 2C
// outputs, (x, y) per channel. No parameters; backward gives the input gradient.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "engine/nn/parameters.h"

namespace ohprl::nn {

template <class T>
struct SpatialSoftmaxTape {
  Matrix<T> input;
  Matrix<T> attention;  // C*H*W x batch: each channel's softmax
  Matrix<T> output;     // 2C x batch
};

template <class T>
class SpatialSoftmax {
 public:
  SpatialSoftmax(Eigen::Index channels, Eigen::Index height, Eigen::Index width,
                 T temperature = T(1))
      : channels_(channels), height_(height), width_(width), temperature_(temperature) {
    if (channels < 1 || height < 1 || width < 1 || !(temperature > T(0))) {
      throw std::invalid_argument("spatial softmax: a positive shape and temperature");
    }
  }

  [[nodiscard]] Eigen::Index inputs() const { return channels_ * height_ * width_; }
  [[nodiscard]] Eigen::Index outputs() const { return 2 * channels_; }

  void forward(const Matrix<T>& x, SpatialSoftmaxTape<T>& tape) const {
    if (x.rows() != inputs()) {
      throw std::invalid_argument("spatial softmax: input of " + std::to_string(x.rows()) +
                                  " rows, not " + std::to_string(inputs()));
    }
    tape.input = x;
    tape.attention.resize(x.rows(), x.cols());
    tape.output.resize(outputs(), x.cols());
    const Eigen::Index n = height_ * width_;
    for (Eigen::Index b = 0; b < x.cols(); ++b) {
      for (Eigen::Index c = 0; c < channels_; ++c) {
        const auto in = x.col(b).segment(c * n, n);
        auto p = tape.attention.col(b).segment(c * n, n);
        p = ((in.array() - in.maxCoeff()) / temperature_).exp().matrix();  // stable
        p /= p.sum();
        T ex = 0, ey = 0;
        for (Eigen::Index i = 0; i < n; ++i) {
          ex += p(i) * coordinate(i % width_, width_);
          ey += p(i) * coordinate(i / width_, height_);
        }
        tape.output(2 * c, b) = ex;
        tape.output(2 * c + 1, b) = ey;
      }
    }
  }

  /// d(loss)/d(input) from d(loss)/d(output).
  void backward(const SpatialSoftmaxTape<T>& tape, const Matrix<T>& d_output, Matrix<T>& dx) const {
    const Eigen::Index n = height_ * width_;
    dx.resize(inputs(), tape.input.cols());
    for (Eigen::Index b = 0; b < tape.input.cols(); ++b) {
      for (Eigen::Index c = 0; c < channels_; ++c) {
        const auto p = tape.attention.col(b).segment(c * n, n);
        const T gx = d_output(2 * c, b), gy = d_output(2 * c + 1, b);
        const T ex = tape.output(2 * c, b), ey = tape.output(2 * c + 1, b);
        // d E[u] / d x_i = p_i (u_i - E[u]) / temperature
        for (Eigen::Index i = 0; i < n; ++i) {
          const T u = coordinate(i % width_, width_), v = coordinate(i / width_, height_);
          dx(c * n + i, b) = p(i) * (gx * (u - ex) + gy * (v - ey)) / temperature_;
        }
      }
    }
  }

 private:
  // pixel centres from -1 to 1
  static T coordinate(Eigen::Index i, Eigen::Index size) {
    return size == 1 ? T(0) : T(-1) + T(2) * T(i) / T(size - 1);
  }
  Eigen::Index channels_, height_, width_;
  T temperature_;
};

}  // namespace ohprl::nn
