// A pointer and a length: C++17 has no std::span.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace ohprl {

template <class T>
class Span {
 public:
  Span() = default;
  Span(T* data, std::size_t size) : data_(data), size_(size) {}

  [[nodiscard]] T* data() const noexcept { return data_; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] T* begin() const noexcept { return data_; }
  [[nodiscard]] T* end() const noexcept { return data_ + size_; }
  T& operator[](std::size_t i) const noexcept { return data_[i]; }
  T& at(std::size_t i) const {
    if (i >= size_) {
      throw std::out_of_range("index " + std::to_string(i) + " out of range for a span of " +
                              std::to_string(size_));
    }
    return data_[i];
  }

 private:
  T* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace ohprl
