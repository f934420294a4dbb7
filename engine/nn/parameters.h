// All of a network's parameters and gradients in two flat, contiguous vectors: a snapshot is one
// copy, a Polyak update one pass, a checkpoint one tensor per named block.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/parallel_for.h"

namespace ohprl::nn {

/// Flat parameter, gradient and moment storage, aligned like Eigen's own matrices: Eigen's
/// vectorised loops peel their first elements by address, so an allocation whose alignment
/// varied from run to run would change results in the last bit (and break exact resume).
template <class T>
using Buffer = std::vector<T, Eigen::aligned_allocator<T>>;
template <class T>
using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;  // column-major: columns = batch
template <class T>
using MatrixMap = Eigen::Map<Matrix<T>>;
template <class T>
using ConstMatrixMap = Eigen::Map<const Matrix<T>>;

/// A stretch of a flat buffer as an Eigen array, for vectorised element-wise passes.
template <class T>
Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>> chunk(Buffer<T>& buffer, std::size_t begin,
                                                     std::size_t size) {
  return {buffer.data() + begin, static_cast<Eigen::Index>(size)};
}
template <class T>
Eigen::Map<const Eigen::Array<T, Eigen::Dynamic, 1>> chunk(const Buffer<T>& buffer,
                                                           std::size_t begin, std::size_t size) {
  return {buffer.data() + begin, static_cast<Eigen::Index>(size)};
}

/// Whether every value is finite. x * 0 is 0 for a finite x and NaN for an Inf or a NaN, so one
/// vectorised sum answers; Eigen's allFinite() tests element by element (9-16x slower here, and
/// the learner checks every gradient before its step: 0.2-0.4 ms an iteration, serially).
template <class T>
[[nodiscard]] bool all_finite(const T* data, std::size_t size) {
  using Array = Eigen::Array<T, Eigen::Dynamic, 1>;
  return std::isfinite(
      (Eigen::Map<const Array>(data, static_cast<Eigen::Index>(size)) * T(0)).sum());
}
template <class T>
[[nodiscard]] bool all_finite(const Buffer<T>& buffer) {
  return all_finite(buffer.data(), buffer.size());
}
template <class T>
[[nodiscard]] bool all_finite(const Matrix<T>& matrix) {
  return all_finite(matrix.data(), static_cast<std::size_t>(matrix.size()));
}

/// Calls body(begin, size) over [0, n) in chunks of a fixed size, on `parallel`'s workers when
/// given. The chunks do not depend on the worker count.
template <class Body>
void for_each_chunk(const ParallelFor* parallel, std::size_t n, Body&& body) {
  constexpr std::size_t kChunk = 16384;
  for_each_index(parallel, (n + kChunk - 1) / kChunk, [&](std::size_t c) {
    const std::size_t begin = c * kChunk;
    body(begin, std::min(kChunk, n - begin));
  });
}

/// One named parameter tensor inside the flat buffer.
struct ParameterBlock {
  std::string name;
  Eigen::Index rows = 0;
  Eigen::Index cols = 0;
  std::size_t offset = 0;
  [[nodiscard]] std::size_t size() const {
    return static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  }
};

template <class T>
class Parameters {
 public:
  /// Adds a block (only before the first use of the views). Returns its index.
  std::size_t add(std::string name, Eigen::Index rows, Eigen::Index cols) {
    ParameterBlock block{std::move(name), rows, cols, values_.size()};
    values_.resize(values_.size() + block.size(), T(0));
    grads_.resize(values_.size(), T(0));
    blocks_.push_back(std::move(block));
    return blocks_.size() - 1;
  }

  [[nodiscard]] MatrixMap<T> value(std::size_t block) {
    const ParameterBlock& b = blocks_[block];
    return MatrixMap<T>(values_.data() + b.offset, b.rows, b.cols);
  }
  [[nodiscard]] ConstMatrixMap<T> value(std::size_t block) const {
    const ParameterBlock& b = blocks_[block];
    return ConstMatrixMap<T>(values_.data() + b.offset, b.rows, b.cols);
  }
  [[nodiscard]] MatrixMap<T> grad(std::size_t block) {
    const ParameterBlock& b = blocks_[block];
    return MatrixMap<T>(grads_.data() + b.offset, b.rows, b.cols);
  }

  void zero_grad() { std::fill(grads_.begin(), grads_.end(), T(0)); }
  /// this <- (1 - tau) this + tau source (target networks), chunked on `parallel`'s workers.
  void polyak_from(const Parameters& source, T tau, const ParallelFor* parallel = nullptr) {
    check_same_layout(source);
    for_each_chunk(parallel, size(), [&](std::size_t begin, std::size_t size) {
      polyak_chunk(source, tau, begin, size);
    });
  }
  /// The same on [begin, begin + size) only (an optimizer's chunk, while it is in the cache);
  /// the caller has checked the layouts (check_same_layout).
  void polyak_chunk(const Parameters& source, T tau, std::size_t begin, std::size_t size) {
    chunk(values_, begin, size) =
        (T(1) - tau) * chunk(values_, begin, size) + tau * chunk(source.values_, begin, size);
  }
  void copy_values_from(const Parameters& source) {
    check_same_layout(source);
    values_ = source.values_;
  }
  /// Whether every gradient is finite (a NaN or Inf skips the update).
  [[nodiscard]] bool grads_finite() const { return all_finite(grads_); }

  [[nodiscard]] Buffer<T>& values() noexcept { return values_; }
  [[nodiscard]] const Buffer<T>& values() const noexcept { return values_; }
  [[nodiscard]] Buffer<T>& grads() noexcept { return grads_; }
  [[nodiscard]] const Buffer<T>& grads() const noexcept { return grads_; }
  [[nodiscard]] const std::vector<ParameterBlock>& blocks() const noexcept { return blocks_; }
  [[nodiscard]] std::size_t size() const noexcept { return values_.size(); }
  /// Throws unless `other` has this layout (a target network, an optimizer's moments).
  void check_same_layout(const Parameters& other) const {
    if (other.values_.size() != values_.size()) {
      throw std::logic_error("parameter buffers of different layouts");
    }
  }

 private:
  Buffer<T> values_;
  Buffer<T> grads_;
  std::vector<ParameterBlock> blocks_;
};

}  // namespace ohprl::nn
