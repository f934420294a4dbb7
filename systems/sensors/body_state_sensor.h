// @system body_state_sensor
// Pose and twist (world frame) of the task's objects, by body name, in the order listed
// (at most ObjectStates::kMaxBodies). Names the scene lacks fail when the pipeline is built.
#pragma once

#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "components/sim.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

/// Pose and twist of the bodies `ids` (world frame) from one mjData, in that order.
void sense_bodies(const mjModel* model, const std::vector<int>& ids, const mjData& data,
                  ObjectStates& out);

class BodyStateSensor final : public TypedSystem<Phase::observe, const MujocoScene, const SimState,
                                                 ObjectStates, Created<ObservedBodies>> {
 public:
  struct Params {
    std::vector<std::string> bodies;
    template <class V>
    void visit(V& v) {
      v("bodies", bodies, Spec("body names, at most 4").required());
    }
  };
  explicit BodyStateSensor(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
