// The learned reward: the features a success classifier reads (from a feature provider) and
// what it decided, next to what the simulator's detector said.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/data_registry.h"

namespace ohprl {

/// Where each named feature sits in RewardFeatures::values; fixed when the pipeline is built.
/// A classifier model names the same list and is refused by a pipeline that differs.
struct RewardFeatureLayout {
  OHPRL_RESOURCE(RewardFeatureLayout);
  struct Feature {
    std::string name;
    std::size_t offset = 0;
    std::size_t size = 0;
  };
  std::string provider;  // what made them: "sensors", or "images" (through a frozen encoder)
  std::vector<Feature> features;
  std::size_t size = 0;
};

/// The classifier's input for the step just taken: the state the step left (judge phase).
struct RewardFeatures {
  OHPRL_COMPONENT(RewardFeatures);
  std::vector<double> values;
};

/// The classifier's verdict on the last step and its agreement with the ground truth in the
/// episode under way (the counters restart after a step that ended an episode).
struct RewardVerdict {
  OHPRL_COMPONENT(RewardVerdict);
  double probability = 0.0;
  bool predicted = false;         // probability above threshold for `consecutive` steps
  bool detector_success = false;  // the task judge's detector said success this step
  int streak = 0;                 // consecutive steps above threshold
  bool last_step_ended_episode = false;
  std::int64_t false_positives = 0;  // steps predicted a success the detector did not see
  std::int64_t false_negatives = 0;  // steps the detector saw a success the classifier missed
  bool detector_succeeded = false;   // the detector saw a success in this episode
};

}  // namespace ohprl
