// Push Ball: push the ball into the goal zone without pressing on the table or losing the ball.
#include <cmath>

#include "systems/tasks/push_ball/expert.h"
#include "systems/tasks/push_ball/judge.h"
#include "systems/tasks/push_ball/reset.h"
#include "systems/tasks/push_ball/scene.h"
#include "systems/tasks/task.h"

namespace ohprl {
namespace {

class PushBall final : public Task {
 public:
  std::string name() const override { return "push_ball"; }
  std::string description() const override { return "push the ball into the goal zone"; }
  std::string scene() const override { return "tasks/push_ball.xml"; }
  void register_systems(SystemRegistry& r) const override {
    r.add<PushBallJudge>("push_ball_judge", "ball in the goal zone, ball off the table");
    r.add<PushBallReset>("push_ball_reset", "arm home, ball and goal at random spots");
    r.add<PushBallExpert>("push_ball_expert", "scripted line-up and push (privileged)");
  }
  // the vertical plane through the ball and the goal: the push runs along it
  FieldPlane field_plane(const mjModel* m, const mjData* d) const override {
    const task::BallIndex ball = task::index_ball(m);
    const mjtNum* at = d->xpos + 3 * ball.ball.body;
    const mjtNum* goal = d->mocap_pos + 3 * ball.goal_mocap;
    const double dx = goal[0] - at[0], dy = goal[1] - at[1], apart = std::hypot(dx, dy);
    FieldPlane plane;
    plane.origin = {0.5 * (at[0] + goal[0]), 0.5 * (at[1] + goal[1]), 0.0};
    plane.axis = apart > 1e-6 ? std::array<double, 2>{dx / apart, dy / apart}
                              : std::array<double, 2>{1.0, 0.0};
    plane.half_width = std::max(0.2, 0.5 * apart + 0.1);
    plane.height = 0.2;
    plane.title = "vertical plane through the ball and the goal";
    plane.horizontal_label = "gripper along ball -> goal (m)";
    const int goal_body = mj_name2id(m, mjOBJ_BODY, "goal");
    plane.outlines = {outline_in_plane(m, d, {ball.ball.body}, plane, "ball"),
                      outline_in_plane(m, d, {goal_body}, plane, "goal")};
    return plane;
  }
};

}  // namespace

std::unique_ptr<const Task> make_push_ball_task() {
  return std::make_unique<PushBall>();
}

}  // namespace ohprl
