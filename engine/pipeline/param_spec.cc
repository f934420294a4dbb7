#include "engine/pipeline/param_spec.h"

#include "engine/pipeline/scalar_format.h"

namespace ohprl {

std::optional<std::string> Spec::violation(double value) const {
  const bool below = lo_ && (lo_exclusive_ ? value <= *lo_ : value < *lo_);
  const bool beyond = hi_ && value > *hi_;
  if (below || beyond) {
    return "value " + format_double(value) + " is out of range: must be " + constraints();
  }
  return std::nullopt;
}

std::optional<std::string> Spec::violation(const std::string& value) const {
  if (choices_.empty()) return std::nullopt;
  for (const std::string& choice : choices_) {
    if (value == choice) return std::nullopt;
  }
  return "'" + value + "' is not allowed: must be " + constraints();
}

std::string Spec::constraints() const {
  std::string out;
  if (lo_ && hi_ && !lo_exclusive_) {
    out = "in [" + format_double(*lo_) + ", " + format_double(*hi_) + "]";
  } else {
    if (lo_) out = (lo_exclusive_ ? "> " : ">= ") + format_double(*lo_);
    if (hi_) out += (out.empty() ? "<= " : " and <= ") + format_double(*hi_);
  }
  if (!choices_.empty()) {
    out += out.empty() ? "one of: " : "; one of: ";
    for (std::size_t i = 0; i < choices_.size(); ++i) out += (i ? ", " : "") + choices_[i];
  }
  if (length_) out += (out.empty() ? "" : "; ") + std::to_string(*length_) + " elements";
  return out;
}

}  // namespace ohprl
