// @system push_ball_reset
// Starts a new episode for every entity whose episode ended (prepare() starts the first ones):
// the arm at home (joint noise arm_jitter), the ball at rest at a random point of its patch, the
// goal zone at a random direction and distance (goal_distance: [min, max]) from it, inside the
// goal patch. Drawn from the entity's seeded stream.
#pragma once

#include <vector>

#include "components/task.h"
#include "engine/core/random.h"
#include "engine/pipeline/params.h"
#include "systems/tasks/push_ball/scene.h"
#include "systems/tasks/task_systems.h"

namespace ohprl {

class PushBallReset final : public task::TaskReset {
 public:
  struct Params {
    std::vector<double> ball_x_range = {0.42, 0.55};
    std::vector<double> ball_y_range = {-0.12, 0.12};
    std::vector<double> goal_distance = {0.12, 0.22};
    std::vector<double> goal_x_range = {0.35, 0.68};
    std::vector<double> goal_y_range = {-0.25, 0.25};
    double arm_jitter = 0.02;
    template <class V>
    void visit(V& v) {
      v("ball_x_range", ball_x_range, Spec("ball start x, m: [low, high]").length(2));
      v("ball_y_range", ball_y_range, Spec("ball start y, m: [low, high]").length(2));
      v("goal_distance", goal_distance,
        Spec("goal's distance from the ball, m: [min, max]").length(2));
      v("goal_x_range", goal_x_range, Spec("goal x, m: [low, high]").length(2));
      v("goal_y_range", goal_y_range, Spec("goal y, m: [low, high]").length(2));
      v("arm_jitter", arm_jitter, Spec("std of the start joint angles around home, rad").min(0));
    }
  };
  explicit PushBallReset(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void reset(SystemContext& context, const View& data, bool first) const;
  void draw_layout(RandomStream& rng, const task::BallIndex& ball, TaskLayout& layout) const;
  Params params_;
};

}  // namespace ohprl
