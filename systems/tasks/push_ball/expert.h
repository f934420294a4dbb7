// @system push_ball_expert
// The scripted expert, from privileged simulator state: with the gripper closed, get behind the
// ball on the line from the goal through the ball (travelling at travel_height so as not to hit
// it), lower to push_height, and push along that line; if the ball drifts off the line, lift and
// line up again. As the operator's reference it also gives the task's plausible wrong
// correction (ReferenceAction::wrong): the same push from the ball's wrong side, lined up on
// the goal's side of the ball and pushing it away, as a person confusing the camera's left and
// right or misjudging which side is behind does.
#pragma once

#include <string>

#include "components/arm.h"
#include "components/sim.h"
#include "components/task.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/tasks/push_ball/scene.h"

namespace ohprl {

class PushBallExpert final : public TypedSystem<Phase::decide, const MujocoScene, const SimState,
                                                const TcpState, const TaskLayout> {
 public:
  struct Params {
    double travel_height = 0.11;
    double push_height = 0.03;
    double standoff = 0.03;
    double push_gain = 0.35;
    double gain = 0.6;
    std::string output = "policy";
    template <class V>
    void visit(V& v) {
      v("travel_height", travel_height,
        Spec("TCP height when moving around the ball, m").above(0.06));
      v("push_height", push_height, Spec("TCP height while pushing, m").above(0.01));
      v("standoff", standoff, Spec("gap behind the ball before the push, m").above(0));
      v("push_gain", push_gain,
        Spec("fraction of the ball-to-goal error per push step").range(0.05, 1));
      v("gain", gain, Spec("fraction of the remaining error moved per step").range(0.05, 1));
      v("output", output,
        Spec("policy: the pipeline's PolicyAction; reference: ReferenceAction, "
             "the simulated operator's corrections")
            .one_of({"policy", "reference"}));
    }
  };
  explicit PushBallExpert(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

  [[nodiscard]] static ArmAction act(const Params& params, const mjData* data,
                                     const task::BallIndex& ball, const TaskLayout& layout,
                                     const TcpState& tcp);
  /// The wrong correction: the push lined up as if the goal lay on the other side of the ball.
  [[nodiscard]] static ArmAction act_wrong(const Params& params, const mjData* data,
                                           const task::BallIndex& ball, const TaskLayout& layout,
                                           const TcpState& tcp);

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl
