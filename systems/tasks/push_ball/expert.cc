#include "systems/tasks/push_ball/expert.h"

#include <cmath>

#include "components/sim.h"
#include "engine/core/system_context.h"
#include "systems/tasks/task_common.h"

namespace ohprl {

// half the width of the closed fingers along the push, m
constexpr double kPadHalfDepth = 0.0085;

// PolicyAction or ReferenceAction, as `output` says
void PushBallExpert::declare_extra(Declaration& d) const {
  task::declare_expert_output(d, params_.output);
}

ArmAction PushBallExpert::act(const Params& p, const mjData* data, const task::BallIndex& ball,
                              const TaskLayout& layout, const TcpState& tcp) {
  const mjtNum* at = data->xpos + 3 * ball.ball.body;
  double dx = layout.goal[0] - at[0], dy = layout.goal[1] - at[1];
  const double to_goal = std::hypot(dx, dy);
  if (to_goal > 1e-9) {
    dx /= to_goal;
    dy /= to_goal;
  }
  // where the fingers start a push: behind the ball, on the goal-ball line
  const double back = ball.radius + kPadHalfDepth + p.standoff;
  const std::array<double, 3> start = {at[0] - back * dx, at[1] - back * dy, p.push_height};
  // the TCP relative to the ball: along the push line and across it
  const double rx = tcp.position[0] - at[0], ry = tcp.position[1] - at[1];
  const double along = rx * dx + ry * dy;
  const double across = std::abs(-rx * dy + ry * dx);
  const bool down = tcp.position[2] < p.push_height + 0.012;
  const bool low = tcp.position[2] < 0.5 * (p.travel_height + p.push_height);
  const bool behind = along < -0.8 * ball.radius && across < 0.4 * ball.radius;

  std::array<double, 3> goal;
  double gain = p.gain;
  if (down && behind) {
    // push along the line through the ball, a few centimetres ahead of the contact point
    const double contact = ball.radius + kPadHalfDepth;
    const double ahead = std::min(to_goal, 0.06) - contact;
    goal = {at[0] + ahead * dx, at[1] + ahead * dy, p.push_height};
    gain = p.push_gain;
  } else if (std::hypot(tcp.position[0] - start[0], tcp.position[1] - start[1]) < 0.01 &&
             along < 0.0) {
    goal = start;  // lined up behind the ball: go down
  } else if (low && std::hypot(rx, ry) < back + 0.03) {
    goal = {tcp.position[0], tcp.position[1], p.travel_height};  // clear the ball first
  } else {
    goal = {start[0], start[1], p.travel_height};
  }
  return task::move_toward(tcp, goal, 0.0, 0.0, gain);
}

ArmAction PushBallExpert::act_wrong(const Params& p, const mjData* data,
                                    const task::BallIndex& ball, const TaskLayout& layout,
                                    const TcpState& tcp) {
  const mjtNum* at = data->xpos + 3 * ball.ball.body;
  TaskLayout mirrored = layout;  // the goal reflected through the ball
  for (int k = 0; k < 2; ++k) mirrored.goal[k] = 2.0 * at[k] - layout.goal[k];
  return act(p, data, ball, mirrored, tcp);
}

void PushBallExpert::run(SystemContext& context, const View& data) const {
  const MujocoScene& scene = data.get<MujocoScene>();
  const task::BallIndex ball = task::index_ball(scene.model.get());
  const auto states = data.get<SimState>();
  const auto tcps = data.get<TcpState>();
  const auto layouts = data.get<TaskLayout>();
  context.for_each_entity([&](Entity e) {
    const mjData* d = states[e].data.get();
    const mjtNum* at = d->xpos + 3 * ball.ball.body;
    // what a person sees of the task: how far the ball still is from the goal
    const double to_goal = std::hypot(layouts[e].goal[0] - at[0], layouts[e].goal[1] - at[1]);
    const ArmAction action = act(params_, d, ball, layouts[e], tcps[e]);
    if (params_.output == "reference") {
      const ArmAction wrong = act_wrong(params_, d, ball, layouts[e], tcps[e]);
      task::store_expert_action(context, params_.output, e, action, to_goal, &wrong);
    } else {
      task::store_expert_action(context, params_.output, e, action, to_goal);
    }
  });
}

}  // namespace ohprl
