// The fixed phases of a tick. Systems are ordered by phase, then by declaration order.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ohprl {

enum class Phase {
  sense,        // pre-step inputs the decision needs (depth rays, the map, a device)
  decide,       // policy and operator propose actions
  arbitrate,    // pick the executed action, record a_p / a_w, hard limits
  act,          // controller and physics
  observe,      // the observation and every post-step feature, sensed once from the new state
  judge,        // success, failure, reward, safety status
  record,       // buffers, metrics, resets
  after_reset,  // not for files: the observe phase again, for the entities a reset just restarted
  sample,       // learner: draw batches
  update,       // learner: gradient steps
  publish,      // learner: parameter snapshots
};

[[nodiscard]] const char* to_string(Phase phase);
/// The phases a pipeline file may name (every phase but after_reset, which the schedule fills).
[[nodiscard]] std::optional<Phase> phase_from_string(std::string_view name);
[[nodiscard]] const std::vector<std::string>& phase_names();

}  // namespace ohprl
