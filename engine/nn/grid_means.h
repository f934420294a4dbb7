// Each channel of a C x H x W feature map (channel-major columns, as conv2d.h) averaged over a
// G x G grid of cells: C x G x G outputs (channel, then cell row, then cell column). Cell edges
// at floor(k * H / G), so a grid that does not divide the map still covers it. What the frozen
// encoder's map_grid gives beside its keypoints (how strongly a filter responds, and roughly
// where), and what encoder training differentiates through when its head reads them. No
// parameters; linear, so backward spreads each cell's gradient evenly over its pixels.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "engine/nn/parameters.h"

namespace ohprl::nn {

template <class T>
class GridMeans {
 public:
  GridMeans(Eigen::Index channels, Eigen::Index height, Eigen::Index width, Eigen::Index grid)
      : channels_(channels), height_(height), width_(width), grid_(grid) {
    if (channels < 1 || grid < 1 || grid > height || grid > width) {
      throw std::invalid_argument("grid means: a grid of 1 to " +
                                  std::to_string(std::min(height, width)) + " cells a side for " +
                                  std::to_string(height) + "x" + std::to_string(width) +
                                  " maps, not " + std::to_string(grid));
    }
  }

  [[nodiscard]] Eigen::Index inputs() const { return channels_ * height_ * width_; }
  [[nodiscard]] Eigen::Index outputs() const { return channels_ * grid_ * grid_; }

  /// Column `column` of `maps` into `out` (outputs() values).
  template <class Out>
  void forward(const Matrix<T>& maps, Eigen::Index column, Out* out) const {
    const T* in = maps.col(column).data();
    for_each_cell([&](Eigen::Index cell, Eigen::Index c, Eigen::Index y0, Eigen::Index y1,
                      Eigen::Index x0, Eigen::Index x1) {
      double sum = 0;
      for (Eigen::Index y = y0; y < y1; ++y) {
        for (Eigen::Index x = x0; x < x1; ++x) sum += in[(c * height_ + y) * width_ + x];
      }
      out[cell] = static_cast<Out>(sum / static_cast<double>((y1 - y0) * (x1 - x0)));
    });
  }

  /// Adds d(loss)/d(maps) for column `column` of `d_maps` from d(loss)/d(outputs) `d_out`.
  void backward(const T* d_out, Matrix<T>& d_maps, Eigen::Index column) const {
    T* d = d_maps.col(column).data();
    for_each_cell([&](Eigen::Index cell, Eigen::Index c, Eigen::Index y0, Eigen::Index y1,
                      Eigen::Index x0, Eigen::Index x1) {
      const T share = d_out[cell] / static_cast<T>((y1 - y0) * (x1 - x0));
      for (Eigen::Index y = y0; y < y1; ++y) {
        for (Eigen::Index x = x0; x < x1; ++x) d[(c * height_ + y) * width_ + x] += share;
      }
    });
  }

 private:
  template <class F>
  void for_each_cell(F f) const {
    Eigen::Index cell = 0;
    for (Eigen::Index c = 0; c < channels_; ++c) {
      for (Eigen::Index gy = 0; gy < grid_; ++gy) {
        const Eigen::Index y0 = gy * height_ / grid_, y1 = (gy + 1) * height_ / grid_;
        for (Eigen::Index gx = 0; gx < grid_; ++gx) {
          f(cell++, c, y0, y1, gx * width_ / grid_, (gx + 1) * width_ / grid_);
        }
      }
    }
  }

  Eigen::Index channels_, height_, width_, grid_;
};

}  // namespace ohprl::nn
