// @system observation_builder
// Concatenates named features into the policy's observation vector. Its size and layout are
// fixed when the pipeline is built (ObservationLayout), so nothing allocates per tick and
// recorded data can be checked against a pipeline's layout. Feature names:
//   tcp_position (3), tcp_orientation (4, w x y z), tcp_linear_velocity (3),
//   tcp_angular_velocity (3), joint_position (7), joint_velocity (7), gripper_width (1),
//   flange_force (3), flange_torque (3), object<i>_position (3), object<i>_orientation (4),
//   object<i>_linear_velocity (3), object<i>_from_tcp (3: its position minus the TCP's) for
//   i = 0..3 (the body_state_sensor's bodies), object<i>_in_object0 (3: its position in object
//   0's frame) for i = 1..3, goal_position (3), goal_from_tcp (3), image_features (the
//   image_encoder's, one layout entry per camera named with the encoder's id). A vision
//   observation (image_features) refuses object and goal features: a camera is what a real arm
//   has instead of them.
// `scales` multiplies features (one number per feature, or none): forces in newtons are a
// hundred times larger than positions in metres, and would swamp the networks' first layer.
#pragma once

#include <string>
#include <vector>

#include "components/arm.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/sensors/observation_features.h"

namespace ohprl {

class ObservationBuilder final
    : public TypedSystem<Phase::observe, Observation, Created<ObservationLayout>> {
 public:
  struct Params {
    std::vector<std::string> features = {"tcp_position", "tcp_orientation", "tcp_linear_velocity",
                                         "gripper_width"};
    std::vector<double> scales;
    template <class V>
    void visit(V& v) {
      v("features", features, Spec("feature names, in order (see the system's header)"));
      v("scales", scales, Spec("a factor per feature, in the same order; empty: all 1"));
    }
  };
  explicit ObservationBuilder(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

  /// Every feature name the builder knows.
  [[nodiscard]] static std::vector<std::string> feature_names();

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
  std::vector<const ObservationFeature*> features_;
  unsigned needs_ = 0;  // SensorNeed bits
};

}  // namespace ohprl
