// The fixed phases of a tick. Systems are ordered by phase, then by declaration order.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ohprl {

enum class Phase {
  sense,      // physics state and sensors to components
  decide,     // policy and operator propose actions
  arbitrate,  // pick the executed action, record a_p / a_w, hard limits
  act,        // controller and physics
  judge,      // success, failure, reward, safety status
  record,     // buffers, metrics, resets
  sample,     // learner: draw batches
  update,     // learner: gradient steps
  publish,    // learner: parameter snapshots
};

[[nodiscard]] const char* to_string(Phase phase);
[[nodiscard]] std::optional<Phase> phase_from_string(std::string_view name);
[[nodiscard]] const std::vector<std::string>& phase_names();

}  // namespace ohprl
