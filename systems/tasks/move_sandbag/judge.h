// @system move_sandbag_judge
// Success: the bag rests inside the bin (its centre over the bin's footprint, below rest_height,
// slower than rest_speed) and the arm no longer touches it. Failure: once lifted above lift_height,
// the bag came to rest on the table outside the bin (dropped), or the arm pressed the table harder
// than max_table_force. Sparse reward 1 on success.
#pragma once

#include "engine/pipeline/params.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

class MoveSandbagJudge final : public task::JudgeOf<TaskProgress> {
 public:
  struct Params {
    double lift_height = 0.08;
    double rest_height = 0.05;
    double rest_speed = 0.05;
    double max_table_force = 60.0;
    double time_limit_s = 15.0;
    template <class V>
    void visit(V& v) {
      v("lift_height", lift_height, Spec("bag centre height that counts as lifted, m").above(0));
      v("rest_height", rest_height, Spec("bag centre below this is resting, m").above(0));
      v("rest_speed", rest_speed, Spec("bag centre slower than this is resting, m/s").above(0));
      v("max_table_force", max_table_force, Spec("arm-on-table force that fails, N").above(0));
      v("time_limit_s", time_limit_s, Spec("episode length limit, s").above(0));
    }
  };
  explicit MoveSandbagJudge(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
