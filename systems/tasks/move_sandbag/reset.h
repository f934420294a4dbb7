// @system move_sandbag_reset
// Starts a new episode for every entity whose episode ended (prepare() starts the first ones):
// the arm at home (joint noise arm_jitter), the bag at rest at a random point and yaw, the bin at
// a random point of its patch. Drawn from the entity's seeded stream.
#pragma once

#include <vector>

#include "engine/pipeline/params.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

class MoveSandbagReset final : public task::TaskReset {
 public:
  struct Params {
    std::vector<double> bag_x_range = {0.42, 0.58};
    std::vector<double> bag_y_range = {-0.2, -0.06};
    std::vector<double> bag_yaw_range = {-0.4, 0.4};
    std::vector<double> bin_x_range = {0.45, 0.6};
    std::vector<double> bin_y_range = {0.14, 0.24};
    double arm_jitter = 0.02;
    template <class V>
    void visit(V& v) {
      v("bag_x_range", bag_x_range, Spec("bag start x, m: [low, high]").length(2));
      v("bag_y_range", bag_y_range, Spec("bag start y, m: [low, high]").length(2));
      v("bag_yaw_range", bag_yaw_range, Spec("bag start yaw, rad: [low, high]").length(2));
      v("bin_x_range", bin_x_range, Spec("bin centre x, m: [low, high]").length(2));
      v("bin_y_range", bin_y_range, Spec("bin centre y, m: [low, high]").length(2));
      v("arm_jitter", arm_jitter, Spec("std of the start joint angles around home, rad").min(0));
    }
  };
  explicit MoveSandbagReset(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void reset(SystemContext& context, const View& data, bool first) const;
  Params params_;
};

}  // namespace ohprl
