// What `ohprl train` and `ohprl eval` share: the systems a training pipeline runs only while
// training, and the overrides that turn it into an evaluation (the mean action, nobody taking
// over, the learner frozen).
#pragma once

#include <string>
#include <vector>

#include "engine/pipeline/pipeline.h"

namespace ohprl::cli {

/// Systems of pipelines/base/ohp.yaml that learn or intervene; off for demonstrations and
/// evaluation.
inline const std::vector<std::string> kTrainingOnlySystems = {
    "operator", "reference", "recorder", "sample", "base", "online_gate", "preference_gate",
    "guided",   "publish"};

/// The training pipeline as an evaluation: learned policy's mean action, no operator, no
/// learning (the pipeline must have those systems: it is a training run's pipeline.yaml).
[[nodiscard]] std::vector<ConfigOverride> evaluation_overrides();

/// The training pipeline with its task's scripted expert as the policy and the learning and
/// intervening systems off: the run that records demonstrations.
[[nodiscard]] std::vector<ConfigOverride> demonstration_overrides();

}  // namespace ohprl::cli
