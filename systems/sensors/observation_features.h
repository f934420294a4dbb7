// The named features an observation is built from, as functions of one entity's sensor readings,
// so the observation builder and the reward features concatenate the same numbers under the same
// names, both from the sensors' components of the observe phase.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "components/arm.h"
#include "components/camera.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/declaration.h"
#include "engine/core/system_context.h"

namespace ohprl {

/// Which readings a feature needs (a bit mask of these).
enum SensorNeed : unsigned {
  kNeedsTcp = 1u << 0,
  kNeedsJoints = 1u << 1,
  kNeedsGripper = 1u << 2,
  kNeedsWrench = 1u << 3,
  kNeedsObjects = 1u << 4,
  kNeedsLayout = 1u << 5,
  kNeedsImages = 1u << 6,
};

/// What a real arm has no sensor for: the simulator's object states and the task's sampled goal.
inline constexpr unsigned kPrivilegedNeeds = kNeedsObjects | kNeedsLayout;

/// One entity's readings; only those a feature needs are read, the others may be null.
struct SensorReadings {
  const TcpState* tcp = nullptr;
  const JointState* joints = nullptr;
  const GripperState* gripper = nullptr;
  const FlangeWrench* wrench = nullptr;
  const ObjectStates* objects = nullptr;
  const TaskLayout* layout = nullptr;
  const ImageFeatures* images = nullptr;
};

struct ObservationFeature {
  std::string name;
  std::size_t size = 0;  // 0: image_features, as many as the image encoder gives
  unsigned needs = 0;
  void (*extract)(const SensorReadings& readings, int object, double* out) = nullptr;
  int object = -1;  // object<i>_* features: i
};

/// Every feature, by name (see observation_builder.h for the list).
[[nodiscard]] const std::vector<ObservationFeature>& observation_features();
[[nodiscard]] std::vector<std::string> observation_feature_names();

/// The features named, in order; throws std::invalid_argument for an unknown or repeated name.
[[nodiscard]] std::vector<const ObservationFeature*> find_observation_features(
    const std::vector<std::string>& names);

/// The union of what the features need.
[[nodiscard]] unsigned sensor_needs(const std::vector<const ObservationFeature*>& features);

/// Declares a read of the sensor components `needs` names.
void declare_sensor_readings(Declaration& d, unsigned needs);
/// One entity's readings of those components, through the context's checked access.
[[nodiscard]] SensorReadings sensor_readings(const SystemContext& context, unsigned needs,
                                             Entity entity);

}  // namespace ohprl
