// Push Ball's judge, reset and expert alone on hand-set simulator states, and the expert's
// episodes through the whole pipeline.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/errors.h"
#include "systems/tasks/push_ball/expert.h"
#include "systems/tasks/push_ball/judge.h"
#include "systems/tasks/push_ball/reset.h"
#include "systems/tasks/push_ball/scene.h"
#include "tests/systems/tasks/scene_fixture.h"
#include "tests/systems/tasks/task_test_support.h"

namespace ohprl::testing {
namespace {

constexpr const char* kScene = "tasks/push_ball.xml";

// puts the ball at (x, y, z) in entity 0's mjData
void put_ball(SystemHarness& h, double x, double y, double z) {
  const mjModel* m = h.resource<MujocoScene>().model.get();
  const task::BallIndex ball = task::index_ball(m);
  mjData* d = h.component<SimState>(0).data.get();
  task::place(m, d, ball.ball, {x, y, z}, 0.0);
  mj_forward(m, d);
}

TEST(PushBallJudge, BallInsideTheGoalZoneSucceeds) {
  auto h = harness_on_scene<PushBallJudge>(kScene);
  h->component<TaskLayout>(0).goal = {0.6, 0.1, 0.0};
  h->component<TaskLayout>(0).goal_radius = 0.05;
  put_ball(*h, 0.5, 0.0, 0.03);
  h->run();
  EXPECT_FALSE(h->component<StepOutcome>(0).done());
  put_ball(*h, 0.63, 0.12, 0.03);  // 3.6 cm from the goal's centre
  h->run();
  EXPECT_TRUE(h->component<StepOutcome>(0).success);
  EXPECT_DOUBLE_EQ(h->component<StepOutcome>(0).reward, 1.0);
  EXPECT_EQ(h->component<TaskStatus>(0).event, TaskEvent::success);
}

TEST(PushBallJudge, BallOffTheTableFails) {
  for (const auto& [x, y, z] :
       {std::tuple{0.5, 0.5, 0.03}, std::tuple{0.95, 0.0, 0.03}, std::tuple{0.5, 0.0, -0.3}}) {
    auto h = harness_on_scene<PushBallJudge>(kScene);
    h->component<TaskLayout>(0).goal = {0.6, 0.1, 0.0};
    h->component<TaskLayout>(0).goal_radius = 0.05;
    put_ball(*h, x, y, z);
    h->run();
    EXPECT_TRUE(h->component<StepOutcome>(0).terminated);
    EXPECT_FALSE(h->component<StepOutcome>(0).success);
    EXPECT_EQ(h->component<TaskStatus>(0).event, TaskEvent::left_table)
        << x << " " << y << " " << z;
  }
}

TEST(PushBallReset, GoalAtTheRequestedDistanceInsideItsPatch) {
  PushBallReset::Params p;
  auto h = harness_on_scene<PushBallReset>(kScene, p, 8, 3);
  const task::BallIndex ball = task::index_ball(h->resource<MujocoScene>().model.get());
  for (Entity e = 0; e < 8; ++e) {
    const TaskLayout& l = h->component<TaskLayout>(e);
    const double r = std::hypot(l.goal[0] - l.object_start[0], l.goal[1] - l.object_start[1]);
    EXPECT_GE(r, p.goal_distance[0] - 1e-9);
    EXPECT_LE(r, p.goal_distance[1] + 1e-9);
    EXPECT_GE(l.goal[0], p.goal_x_range[0]);
    EXPECT_LE(l.goal[0], p.goal_x_range[1]);
    EXPECT_GE(l.goal[1], p.goal_y_range[0]);
    EXPECT_LE(l.goal[1], p.goal_y_range[1]);
    EXPECT_GE(l.object_start[0], p.ball_x_range[0]);
    EXPECT_LE(l.object_start[0], p.ball_x_range[1]);
    EXPECT_GE(l.object_start[1], p.ball_y_range[0]);
    EXPECT_LE(l.object_start[1], p.ball_y_range[1]);
    const mjData* d = h->component<SimState>(e).data.get();
    EXPECT_NEAR(d->mocap_pos[3 * ball.goal_mocap], l.goal[0], 1e-12);  // the marker moved
    EXPECT_NEAR(d->xpos[3 * ball.ball.body + 1], l.object_start[1], 1e-9);
  }
}

TEST(PushBallReset, AnUnreachableGoalPatchIsAnErrorNotASilentBadGoal) {
  PushBallReset::Params p;
  p.goal_x_range = {0.85, 0.86};  // far from every ball start
  p.goal_y_range = {0.4, 0.41};
  EXPECT_THROW(harness_on_scene<PushBallReset>(kScene, p), RuntimeError);
  PushBallReset::Params solved;
  solved.goal_distance = {0.05, 0.1};  // inside the goal zone's radius plus the ball's
  EXPECT_THROW(harness_on_scene<PushBallReset>(kScene, solved), ConfigError);
}

TEST(PushBallExpert, LinesUpBehindTheBallBeforePushing) {
  auto h = harness_on_scene<PushBallJudge>(kScene);
  put_ball(*h, 0.5, 0.0, 0.03);
  const task::BallIndex ball = task::index_ball(h->resource<MujocoScene>().model.get());
  TaskLayout layout;
  layout.goal = {0.5, 0.2, 0.0};  // push in +y: the start point is at y < 0
  TcpState tcp;
  tcp.position = {0.5, 0.1, 0.2};  // high, on the wrong side
  tcp.orientation = {0, 1, 0, 0};
  const mjData* d = h->component<SimState>(0).data.get();
  const ArmAction travel = PushBallExpert::act({}, d, ball, layout, tcp);
  EXPECT_LT(travel.delta_position[1], 0.0);  // toward the far side
  tcp.position = {0.5, -0.0785, 0.03};       // low and lined up behind
  const ArmAction push = PushBallExpert::act({}, d, ball, layout, tcp);
  EXPECT_GT(push.delta_position[1], 0.0);
  EXPECT_NEAR(push.delta_position[2], 0.0, 1e-9);
}

// the wrong strategy lines up on the goal's side of the ball and pushes it away from the goal
TEST(PushBallExpert, ItsWrongStrategyPushesFromTheGoalsSide) {
  auto h = harness_on_scene<PushBallJudge>(kScene);
  put_ball(*h, 0.5, 0.0, 0.03);
  const task::BallIndex ball = task::index_ball(h->resource<MujocoScene>().model.get());
  TaskLayout layout;
  layout.goal = {0.5, 0.2, 0.0};  // the right push is in +y, from y < 0
  TcpState tcp;
  tcp.position = {0.5, -0.1, 0.2};  // high, behind the ball for the right push
  tcp.orientation = {0, 1, 0, 0};
  const mjData* d = h->component<SimState>(0).data.get();
  EXPECT_GT(PushBallExpert::act_wrong({}, d, ball, layout, tcp).delta_position[1], 0.0);
  tcp.position = {0.5, 0.0785, 0.03};  // low and lined up on the goal's side
  const ArmAction push = PushBallExpert::act_wrong({}, d, ball, layout, tcp);
  EXPECT_LT(push.delta_position[1], 0.0);  // away from the goal
  EXPECT_NEAR(push.delta_position[2], 0.0, 1e-9);
  // the reference expert writes it beside its own move
  PushBallExpert::Params p;
  p.output = "reference";
  auto r = harness_on_scene<PushBallExpert>(kScene, p);
  put_ball(*r, 0.5, 0.0, 0.03);
  r->component<TaskLayout>(0).goal = layout.goal;
  r->component<TcpState>(0) = tcp;
  r->run();
  EXPECT_TRUE(r->component<ReferenceAction>(0).has_wrong);
  EXPECT_LT(r->component<ReferenceAction>(0).wrong.delta_position[1], 0.0);
}

TEST(PushBallExpert, TellsTheOperatorHowFarTheBallIsFromTheGoal) {
  PushBallExpert::Params p;
  p.output = "reference";
  auto h = harness_on_scene<PushBallExpert>(kScene, p);
  put_ball(*h, 0.5, 0.0, 0.03);
  h->component<TaskLayout>(0).goal = {0.6, 0.2, 0.0};
  h->component<TcpState>(0).position = {0.5, 0.1, 0.2};
  h->component<TcpState>(0).orientation = {0, 1, 0, 0};
  h->run();
  EXPECT_NEAR(h->component<ReferenceAction>(0).task_to_go, std::hypot(0.1, 0.2), 1e-9);
  put_ball(*h, 0.6, 0.15, 0.03);  // pushed nearer
  h->run();
  EXPECT_NEAR(h->component<ReferenceAction>(0).task_to_go, 0.05, 1e-9);
}

TEST(PushBall, TheExpertPushesTheBallIntoTheGoal) {
  const Pipeline p = task_pipeline("push_ball", "run: {episodes: 5}\n");
  PipelineRun run(p, nullptr);
  run.run(1000,
          [&](std::uint64_t) { return run.world().resource<EpisodeLog>().records.size() < 5; });
  const auto& log = run.world().resource<EpisodeLog>().records;
  ASSERT_GE(log.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_TRUE(log[i].success) << "episode " << i;
}

// The arbiter's floor (2 cm, pipelines/tasks/push_ball.yaml): a policy that drives the closed
// fingers down onto the table, away from the ball, is held with the TCP at the floor and the
// episode runs into the time limit; with the base's 5 mm floor the same policy gets the TCP
// lower, into the table.
TEST(PushBall, AFingerDrivenIntoTheTableStopsAtTheFloor) {
  const std::string script =
      "run: {policy: script}\n"
      "policies:\n"
      "  script:\n"
      "    type: scripted_waypoints\n"
      "    params: {steps_per_waypoint: 10, waypoints: [0.62, 0.25, 0.05, 0.0, 0.62, 0.25, -0.2, "
      "0.0]}\n";
  double lowest[2] = {1.0, 1.0};
  for (const bool base_floor : {false, true}) {
    std::vector<ConfigOverride> overrides;
    if (base_floor) {
      overrides.push_back(
          parse_override("systems.arbiter.params.workspace_low=[0.25,-0.35,0.005]"));
    }
    const Pipeline p = task_pipeline("push_ball", script, overrides);
    PipelineRun run(p, nullptr);
    double& low = lowest[base_floor ? 1 : 0];
    TaskEvent event = TaskEvent::none;
    for (int t = 0; t < 200 && event == TaskEvent::none; ++t) {
      run.run(1);
      const auto& log = run.world().resource<EpisodeLog>().records;
      if (!log.empty()) event = log.front().event;
      if (event == TaskEvent::none) {
        low = std::min(low, run.world().components<TcpState>()[0].position[2]);
      }
    }
    if (!base_floor) {
      EXPECT_EQ(event, TaskEvent::time_limit) << to_string(event);
      EXPECT_GT(low, 0.02 - 0.003) << "the TCP went below the floor";
    }
  }
  EXPECT_LT(lowest[1], lowest[0] - 0.005)
      << "the base floor lets it lower: " << lowest[1] << " against " << lowest[0];
}

}  // namespace
}  // namespace ohprl::testing
