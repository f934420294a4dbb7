#include "components/safety.h"

namespace ohprl {

const char* to_string(SafetyReason reason) {
  switch (reason) {
    case SafetyReason::none:
      return "none";
    case SafetyReason::obstacle:
      return "obstacle";
    case SafetyReason::keep_out:
      return "keep_out";
  }
  return "?";
}

}  // namespace ohprl
