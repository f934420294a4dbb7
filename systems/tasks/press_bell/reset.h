// @system press_bell_reset
// Starts a new episode for every entity whose episode ended (prepare() starts the first ones):
// the arm at home with joint noise of std arm_jitter, the gripper open, the bell upright at a
// uniformly random point of the x_range by y_range patch, drawn from the entity's seeded stream.
#pragma once

#include <vector>

#include "engine/pipeline/params.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

class PressBellReset final : public task::TaskReset {
 public:
  struct Params {
    std::vector<double> x_range = {0.45, 0.6};
    std::vector<double> y_range = {-0.15, 0.15};
    double arm_jitter = 0.02;
    template <class V>
    void visit(V& v) {
      v("x_range", x_range, Spec("bell x, m: [low, high]").length(2));
      v("y_range", y_range, Spec("bell y, m: [low, high]").length(2));
      v("arm_jitter", arm_jitter, Spec("std of the start joint angles around home, rad").min(0));
    }
  };
  explicit PressBellReset(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void reset(SystemContext& context, const View& data, bool first) const;
  Params params_;
};

}  // namespace ohprl
