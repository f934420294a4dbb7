// @system push_ball_judge
// Success: the ball's centre inside the goal zone (TaskLayout.goal, goal_radius). Failure: the
// ball left the table (off its edge or below its top), or the arm pressed the table harder than
// max_table_force. Sparse reward 1 on success.
#pragma once

#include "engine/pipeline/params.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

class PushBallJudge final : public task::TaskJudge {
 public:
  struct Params {
    double max_table_force = 40.0;
    double time_limit_s = 10.0;
    template <class V>
    void visit(V& v) {
      v("max_table_force", max_table_force, Spec("arm-on-table force that fails, N").above(0));
      v("time_limit_s", time_limit_s, Spec("episode length limit, s").above(0));
    }
  };
  explicit PushBallJudge(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
