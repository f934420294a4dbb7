// @system press_bell_judge
// Success: the button pressed in further than success_travel while the bell stays upright.
// Failure: the bell tilted beyond max_tilt_deg (tipped), moved more than max_displacement from
// where the episode placed it (knocked aside), or the arm pressed the table harder than
// max_table_force. Sparse reward 1 on success.
#pragma once

#include "engine/pipeline/params.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

class PressBellJudge final : public task::TaskJudge {
 public:
  struct Params {
    double success_travel = 0.008;
    double max_tilt_deg = 25.0;
    double max_displacement = 0.03;
    double max_table_force = 40.0;
    double time_limit_s = 10.0;
    template <class V>
    void visit(V& v) {
      v("success_travel", success_travel, Spec("button travel that counts as a press, m").above(0));
      v("max_tilt_deg", max_tilt_deg, Spec("tilt beyond which the bell has tipped").range(1, 89));
      v("max_displacement", max_displacement, Spec("bell movement that fails, m").above(0));
      v("max_table_force", max_table_force, Spec("arm-on-table force that fails, N").above(0));
      v("time_limit_s", time_limit_s, Spec("episode length limit, s").above(0));
    }
  };
  explicit PressBellJudge(Params params) : params_(params) {}
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
