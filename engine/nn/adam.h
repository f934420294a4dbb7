// Adam over a flat parameter buffer. A step whose gradient holds a NaN or an Inf is skipped and
// counted, so the parameters are never corrupted by one bad batch. With clip_norm > 0 the
// gradient is first scaled to at most that Euclidean norm over the whole buffer (PyTorch's
// clip_grad_norm_, which SiLRI's code applies at 40 to every network).
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "engine/core/parallel_for.h"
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
    double clip_norm = 0.0;  // 0: no clipping
  };

  Adam() = default;
  Adam(std::size_t size, Settings settings)
      : settings_(settings), first_(size, T(0)), second_(size, T(0)) {}

  /// Applies one step from params' gradients; returns false (and changes nothing) when they
  /// are not all finite. Element-wise, so chunks on `parallel`'s workers give the same bits.
  bool step(Parameters<T>& params, const ParallelFor* parallel = nullptr) {
    return update(params, params.grads(), parallel, [](std::size_t, std::size_t) {});
  }
  /// The same from a gradient kept apart from the parameters (of their layout).
  bool step(Parameters<T>& params, const Buffer<T>& gradient,
            const ParallelFor* parallel = nullptr) {
    return update(params, gradient, parallel, [](std::size_t, std::size_t) {});
  }
  /// The same step from params' gradients, with then(begin, size) run on each chunk right after
  /// its update, on the same worker: a target network's Polyak step while the chunk is still in
  /// that core's cache (docs/performance.md: on 2 workers the separate pass read what the other
  /// core had just written).
  template <class Then>
  bool step_then(Parameters<T>& params, const ParallelFor* parallel, Then&& then) {
    return update(params, params.grads(), parallel, then);
  }

  [[nodiscard]] std::int64_t steps() const noexcept { return steps_; }
  [[nodiscard]] std::int64_t skipped() const noexcept { return skipped_; }
  [[nodiscard]] const Settings& settings() const noexcept { return settings_; }
  // for checkpoints
  Buffer<T>& first_moment() noexcept { return first_; }
  Buffer<T>& second_moment() noexcept { return second_; }
  [[nodiscard]] const Buffer<T>& first_moment() const noexcept { return first_; }
  [[nodiscard]] const Buffer<T>& second_moment() const noexcept { return second_; }
  void set_counts(std::int64_t steps, std::int64_t skipped) noexcept {
    steps_ = steps;
    skipped_ = skipped;
  }

 private:
  template <class Then>
  bool update(Parameters<T>& params, const Buffer<T>& gradient, const ParallelFor* parallel,
              Then&& then) {
    if (gradient.size() != params.size()) throw std::logic_error("gradient of another layout");
    if (!all_finite(gradient)) {
      ++skipped_;
      return false;
    }
    ++steps_;
    // the norm in double and serially, so the scale does not depend on the worker count
    const T scale = T(clip_scale(gradient));
    const double b1 = settings_.beta1, b2 = settings_.beta2;
    // the standard form: lr * m_hat / (sqrt(v_hat) + eps), as PyTorch and Optax
    const T c1 = T(1.0 / (1.0 - std::pow(b1, static_cast<double>(steps_))));
    const T c2 = T(1.0 / (1.0 - std::pow(b2, static_cast<double>(steps_))));
    const T rate = T(settings_.learning_rate), eps = T(settings_.epsilon);
    const T decay1 = T(b1), keep1 = T(1 - b1), decay2 = T(b2), keep2 = T(1 - b2);
    for_each_chunk(parallel, params.size(), [&](std::size_t begin, std::size_t size) {
      auto m = chunk(first_, begin, size), v = chunk(second_, begin, size);
      auto values = chunk(params.values(), begin, size);
      const auto g = chunk(gradient, begin, size) * scale;
      m = decay1 * m + keep1 * g;
      v = decay2 * v + keep2 * g * g;
      values -= rate * (m * c1) / ((v * c2).sqrt() + eps);  // Eigen's sqrt vectorises
      then(begin, size);
    });
    return true;
  }

  [[nodiscard]] double clip_scale(const Buffer<T>& gradient) const {
    if (settings_.clip_norm <= 0) return 1.0;
    double squares = 0;
    for (const T g : gradient) squares += double(g) * double(g);
    const double norm = std::sqrt(squares);
    return norm > settings_.clip_norm ? settings_.clip_norm / norm : 1.0;
  }

  Settings settings_;
  Buffer<T> first_;
  Buffer<T> second_;
  std::int64_t steps_ = 0;
  std::int64_t skipped_ = 0;
};

}  // namespace ohprl::nn
