// How a parameter is described: a doc string and constraints, checked when a file is loaded.
//   v("kp", kp, Spec("proportional gain, 1/s^2").min(0));
//   v("mode", mode, Spec("intervention target").one_of({"trajectory", "safe_region"}));
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ohprl {

class Spec {
 public:
  explicit Spec(std::string doc = {}) : doc_(std::move(doc)) {}

  /// The key must be given in the file: there is no sensible default.
  Spec& required() {
    required_ = true;
    return *this;
  }
  Spec& min(double value) {
    lo_ = value;
    return *this;
  }
  /// Strictly greater than `value`.
  Spec& above(double value) {
    lo_ = value;
    lo_exclusive_ = true;
    return *this;
  }
  Spec& max(double value) {
    hi_ = value;
    return *this;
  }
  Spec& range(double lo, double hi) { return min(lo).max(hi); }
  Spec& one_of(std::vector<std::string> choices) {
    choices_ = std::move(choices);
    return *this;
  }
  /// For lists: exactly n elements.
  Spec& length(std::size_t n) {
    length_ = n;
    return *this;
  }

  [[nodiscard]] const std::string& doc() const noexcept { return doc_; }
  [[nodiscard]] bool is_required() const noexcept { return required_; }
  [[nodiscard]] const std::vector<std::string>& choices() const noexcept { return choices_; }
  [[nodiscard]] std::optional<std::size_t> fixed_length() const noexcept { return length_; }

  /// Why a number breaks the constraints, or nothing when it does not.
  [[nodiscard]] std::optional<std::string> violation(double value) const;
  /// Why a string breaks the constraints, or nothing when it does not.
  [[nodiscard]] std::optional<std::string> violation(const std::string& value) const;
  /// The constraints in words ("in [0, 1]", "one of: a, b"), empty when none.
  [[nodiscard]] std::string constraints() const;

 private:
  std::string doc_;
  bool required_ = false;
  std::optional<double> lo_;
  bool lo_exclusive_ = false;
  std::optional<double> hi_;
  std::vector<std::string> choices_;
  std::optional<std::size_t> length_;
};

}  // namespace ohprl
