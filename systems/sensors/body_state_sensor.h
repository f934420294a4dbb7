// @system body_state_sensor
// phase:  sense
// reads:  MujocoScene, SimState
// writes: ObjectStates
// params: bodies
// Pose and twist (world frame) of the task's objects, by body name, in the order listed
// (at most ObjectStates::kMaxBodies). Names the scene lacks fail when the pipeline is built.
#pragma once

#include <string>
#include <vector>

#include "engine/core/system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class BodyStateSensor final : public System {
 public:
  struct Params {
    std::vector<std::string> bodies;
    template <class V>
    void visit(V& v) {
      v("bodies", bodies, Spec("body names, at most 4").required());
    }
  };
  explicit BodyStateSensor(Params params);
  void declare(Declaration& d) const override;
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context) const override;

 private:
  Params params_;
};

}  // namespace ohprl
