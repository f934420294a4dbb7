// An image encoder's features computed the slow, obvious way, in double and from the spec and
// weights alone: six nested loops per convolution and a softmax per channel. What the native
// encoder (im2col products) and its ONNX export (OpenCV's dnn) are both checked against.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/nn/conv_encoder.h"

namespace ohprl::testing {

/// The features of one H x W x 3 byte image (RGB, rows top to bottom); with a `grid`, each
/// last-layer map's means over grid x grid cells after the keypoints.
inline std::vector<double> reference_features(const nn::ConvEncoder& encoder,
                                              const std::uint8_t* rgb, long grid = 0) {
  const nn::ConvEncoderSpec& spec = encoder.spec();
  long channels = spec.channels, height = spec.height, width = spec.width;
  std::vector<double> x(static_cast<std::size_t>(channels * height * width));
  for (long c = 0; c < channels; ++c) {
    for (long p = 0; p < height * width; ++p) {
      x[c * height * width + p] = (rgb[p * 3 + c] / 255.0 - spec.mean[c]) / spec.deviation[c];
    }
  }
  const nn::Parameters<float>& params = encoder.parameters();
  for (std::size_t layer = 0; layer < encoder.layers().size(); ++layer) {
    const nn::Conv2dShape& s = encoder.layers()[layer].shape();
    const auto w = params.value(2 * layer);  // filters x (c, ky, kx)
    const auto b = params.value(2 * layer + 1);
    const long ho = s.out_height(), wo = s.out_width(), k = s.kernel;
    std::vector<double> y(static_cast<std::size_t>(s.filters * ho * wo));
    for (long f = 0; f < s.filters; ++f) {
      for (long oy = 0; oy < ho; ++oy) {
        for (long ox = 0; ox < wo; ++ox) {
          double sum = b(f, 0);
          for (long c = 0; c < channels; ++c) {
            for (long ky = 0; ky < k; ++ky) {
              for (long kx = 0; kx < k; ++kx) {
                const long iy = oy * s.stride - s.padding + ky, ix = ox * s.stride - s.padding + kx;
                if (iy < 0 || iy >= height || ix < 0 || ix >= width) continue;
                sum += w(f, (c * k + ky) * k + kx) * x[(c * height + iy) * width + ix];
              }
            }
          }
          y[(f * ho + oy) * wo + ox] = s.relu && sum < 0 ? 0.0 : sum;
        }
      }
    }
    x = std::move(y);
    channels = s.filters;
    height = ho;
    width = wo;
  }
  std::vector<double> out;
  const auto coordinate = [](long i, long size) {
    return size == 1 ? 0.0 : -1.0 + 2.0 * static_cast<double>(i) / static_cast<double>(size - 1);
  };
  for (long c = 0; c < channels; ++c) {
    const double* map = x.data() + c * height * width;
    double top = map[0];
    for (long p = 1; p < height * width; ++p) top = std::max(top, map[p]);
    double total = 0, ex = 0, ey = 0;
    for (long p = 0; p < height * width; ++p) {
      const double e = std::exp((map[p] - top) / spec.temperature);
      total += e;
      ex += e * coordinate(p % width, width);
      ey += e * coordinate(p / width, height);
    }
    out.push_back(ex / total);
    out.push_back(ey / total);
  }
  // cell (gy, gx) holds the rows gy*H/G .. (gy+1)*H/G - 1 and the columns likewise
  const auto in_cell = [&](long i, long cell, long size) {
    return cell * size / grid <= i && i < (cell + 1) * size / grid;
  };
  for (long c = 0; c < channels; ++c) {
    for (long gy = 0; gy < grid; ++gy) {
      for (long gx = 0; gx < grid; ++gx) {
        double sum = 0;
        long count = 0;
        for (long row = 0; row < height; ++row) {
          for (long column = 0; column < width; ++column) {
            if (in_cell(row, gy, height) && in_cell(column, gx, width)) {
              sum += x[(c * height + row) * width + column];
              ++count;
            }
          }
        }
        out.push_back(sum / static_cast<double>(count));
      }
    }
  }
  return out;
}

/// A small encoder with seeded random weights (and biases, so that they are checked too).
inline nn::ConvEncoder small_encoder(long height = 20, long width = 16, std::uint64_t seed = 3) {
  nn::ConvEncoderSpec spec;
  spec.name = "small";
  spec.height = height;
  spec.width = width;
  spec.layers = {{6, 5, 2, 2, true}, {4, 3, 1, 1, false}};
  spec.temperature = 0.7f;
  spec.mean = {0.4f, 0.5f, 0.6f};
  spec.deviation = {0.2f, 0.3f, 0.25f};
  nn::ConvEncoder encoder(spec);
  RandomStream rng(seed);
  encoder.initialize(rng);
  for (float& v : encoder.parameters().values()) v += static_cast<float>(rng.uniform(-0.1, 0.1));
  return encoder;
}

/// Seeded random image bytes, H x W x 3.
inline std::vector<std::uint8_t> random_image(long height, long width, std::uint64_t seed) {
  RandomStream rng(seed);
  std::vector<std::uint8_t> image(static_cast<std::size_t>(height * width * 3));
  for (std::uint8_t& v : image) v = static_cast<std::uint8_t>(rng.uniform(0.0, 255.99));
  return image;
}

}  // namespace ohprl::testing
