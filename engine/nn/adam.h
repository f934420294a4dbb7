// Adam over a flat parameter buffer. A step whose gradient holds a NaN or an Inf is skipped and
// counted, so the parameters are never corrupted by one bad batch.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/nn/parameters.h"

namespace ohprl::nn {

template <class T>
class Adam {
 public:
  struct Settings {
    double learning_rate = 3e-4;
    double beta1 = 0.9;
    double beta2 = 0.999;
    double epsilon = 1e-8;
  };

  Adam() = default;
  Adam(std::size_t size, Settings settings)
      : settings_(settings), first_(size, T(0)), second_(size, T(0)) {}

  /// Applies one step from params' gradients; returns false (and changes nothing) when they
  /// are not all finite.
  bool step(Parameters<T>& params) {
    if (!params.grads_finite()) {
      ++skipped_;
      return false;
    }
    ++steps_;
    const double b1 = settings_.beta1, b2 = settings_.beta2;
    // the standard form: lr * m_hat / (sqrt(v_hat) + eps), as PyTorch and Optax
    const T c1 = T(1.0 / (1.0 - std::pow(b1, static_cast<double>(steps_))));
    const T c2 = T(1.0 / (1.0 - std::pow(b2, static_cast<double>(steps_))));
    const T rate = T(settings_.learning_rate), eps = T(settings_.epsilon);
    Buffer<T>& values = params.values();
    const Buffer<T>& grads = params.grads();
    for (std::size_t i = 0; i < values.size(); ++i) {
      first_[i] = T(b1) * first_[i] + T(1 - b1) * grads[i];
      second_[i] = T(b2) * second_[i] + T(1 - b2) * grads[i] * grads[i];
      values[i] -= rate * (first_[i] * c1) / (std::sqrt(second_[i] * c2) + eps);
    }
    return true;
  }

  [[nodiscard]] std::int64_t steps() const noexcept { return steps_; }
  [[nodiscard]] std::int64_t skipped() const noexcept { return skipped_; }
  [[nodiscard]] const Settings& settings() const noexcept { return settings_; }
  // for checkpoints
  Buffer<T>& first_moment() noexcept { return first_; }
  Buffer<T>& second_moment() noexcept { return second_; }
  void set_counts(std::int64_t steps, std::int64_t skipped) noexcept {
    steps_ = steps;
    skipped_ = skipped;
  }

 private:
  Settings settings_;
  Buffer<T> first_;
  Buffer<T> second_;
  std::int64_t steps_ = 0;
  std::int64_t skipped_ = 0;
};

}  // namespace ohprl::nn
