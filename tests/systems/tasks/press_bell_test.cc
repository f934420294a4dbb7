// Press Bell's success and failure detectors on scripted situations, and its systems alone.
#include <gtest/gtest.h>

#include <cmath>

#include "components/sim.h"
#include "systems/tasks/press_bell/expert.h"
#include "systems/tasks/press_bell/judge.h"
#include "systems/tasks/press_bell/reset.h"
#include "systems/tasks/press_bell/scene.h"
#include "tests/systems/tasks/scene_fixture.h"
#include "tests/systems/tasks/task_test_support.h"

namespace ohprl::testing {
namespace {

TEST(PressBell, APressFromAboveSucceeds) {
  // over the button with the gripper closed, then down onto it
  const Pipeline p = task_pipeline(
      "press_bell", press_bell_script("0.5, 0.0, 0.16, 0.0,  0.5, 0.0, 0.05, 0.0", 25));
  PipelineRun run(p, nullptr);
  const FirstEpisode first = run_first_episode(run);
  EXPECT_EQ(first.event, TaskEvent::success) << to_string(first.event);
  EXPECT_LT(first.steps, 50);
}

TEST(PressBell, ASidewaysSweepAtButtonHeightTipsTheBellAndFails) {
  // beside the bell, down to button height, then straight through it
  const Pipeline p = task_pipeline(
      "press_bell",
      press_bell_script("0.5, -0.15, 0.16, 0.0,  0.5, -0.15, 0.07, 0.0,  0.5, 0.2, 0.07, 0.0"));
  PipelineRun run(p, nullptr);
  const FirstEpisode first = run_first_episode(run);
  EXPECT_EQ(first.event, TaskEvent::tipped) << to_string(first.event);
}

TEST(PressBell, ALowSweepPushesTheBellAsideAndFails) {
  const Pipeline p = task_pipeline(
      "press_bell",
      press_bell_script("0.5, -0.15, 0.16, 0.0,  0.5, -0.15, 0.012, 0.0,  0.5, 0.2, 0.012, 0.0"));
  PipelineRun run(p, nullptr);
  const FirstEpisode first = run_first_episode(run);
  EXPECT_TRUE(first.event == TaskEvent::knocked_aside || first.event == TaskEvent::tipped)
      << to_string(first.event);
}

TEST(PressBell, PressingTheTableFails) {
  // away from the bell, into the table, with a low force threshold
  const Pipeline p = task_pipeline(
      "press_bell",
      press_bell_script("0.35, 0.2, 0.1, 0.0,  0.35, 0.2, -0.05, 0.0") +
          "  - name: judge\n    params: {max_table_force: 5.0}\n"
          "  - name: controller\n    params: {workspace_low: [0.25, -0.35, -0.05]}\n");
  PipelineRun run(p, nullptr);
  const FirstEpisode first = run_first_episode(run);
  EXPECT_EQ(first.event, TaskEvent::table_force) << to_string(first.event);
}

TEST(PressBell, DoingNothingRunsIntoTheTimeLimit) {
  const Pipeline p =
      task_pipeline("press_bell", press_bell_script("0.35, 0.2, 0.3, 1.0") +
                                      "  - name: judge\n    params: {time_limit_s: 2.0}\n");
  PipelineRun run(p, nullptr);
  const FirstEpisode first = run_first_episode(run);
  EXPECT_EQ(first.event, TaskEvent::time_limit);
  EXPECT_EQ(first.steps, 20);
}

TEST(PressBell, ResetPlacesTheBellWithinItsPatchDifferentlyPerEntityAndEpisode) {
  // the reset alone
  PressBellReset::Params params;
  auto h = harness_on_scene<PressBellReset>("tasks/press_bell.xml", params, 4, 9);
  const auto layouts = h->components<TaskLayout>();
  const auto states = h->components<SimState>();
  const task::BellIndex bell = task::index_bell(h->resource<MujocoScene>().model.get());
  for (Entity e = 0; e < 4; ++e) {
    const auto& start = layouts[e].object_start;
    EXPECT_GE(start[0], params.x_range[0]);
    EXPECT_LE(start[0], params.x_range[1]);
    EXPECT_GE(start[1], params.y_range[0]);
    EXPECT_LE(start[1], params.y_range[1]);
    EXPECT_NEAR(states[e].data->xpos[3 * bell.bell.body], start[0], 1e-9);
    EXPECT_NEAR(task::bell_uprightness(states[e].data.get(), bell), 1.0, 1e-12);
    for (Entity f = 0; f < e; ++f) EXPECT_NE(layouts[f].object_start[0], start[0]);
  }
  h->component<StepOutcome>(2).terminated = true;  // only entity 2's episode ended
  const auto kept = layouts[1].object_start;
  const auto old = layouts[2].object_start;
  h->run();
  EXPECT_EQ(layouts[1].object_start, kept);
  EXPECT_NE(layouts[2].object_start, old);
  EXPECT_EQ(h->component<EpisodeClock>(2).episode, 1);
  // after an episode ends, the next one is placed anew (a 1 s time limit ends it quickly)
  const Pipeline short_episodes =
      task_pipeline("press_bell", "systems:\n  - name: judge\n    params: {time_limit_s: 1.0}\n");
  PipelineRun again(short_episodes, nullptr);
  const auto first = again.world().components<TaskLayout>()[0].object_start;
  again.run(10);
  ASSERT_EQ(again.world().resource<EpisodeLog>().records.size(), 1u);
  const auto second = again.world().components<TaskLayout>()[0].object_start;
  EXPECT_NE(first[0], second[0]);
  EXPECT_EQ(again.world().components<EpisodeClock>()[0].episode, 1);
}

// the judge alone, on bell states set by hand
struct BellJudge {
  std::unique_ptr<SystemHarness> h = harness_on_scene<PressBellJudge>("tasks/press_bell.xml");
  const mjModel* m = h->resource<MujocoScene>().model.get();
  task::BellIndex bell = task::index_bell(m);
  mjData* d = h->component<SimState>(0).data.get();

  BellJudge() {
    h->component<TaskLayout>(0).object_start = {0.5, 0.0, 0.0};
    task::place(m, d, bell.bell, {0.5, 0.0, 0.0}, 0.0);
  }
  TaskStatus judge() {
    mj_forward(m, d);
    h->run();
    return h->component<TaskStatus>(0);
  }
};

TEST(PressBellJudge, ButtonPastItsTravelThresholdIsASuccess) {
  BellJudge j;
  j.d->qpos[j.bell.button_qpos] = -0.006;
  EXPECT_EQ(j.judge().event, TaskEvent::none);
  j.d->qpos[j.bell.button_qpos] = -0.009;
  EXPECT_EQ(j.judge().event, TaskEvent::success);
  EXPECT_DOUBLE_EQ(j.h->component<StepOutcome>(0).reward, 1.0);
}

TEST(PressBellJudge, ATiltedBellHasTipped) {
  BellJudge j;
  mjtNum* q = j.d->qpos + j.bell.bell.qpos + 3;
  const double half = 0.5 * 40.0 * 3.14159265358979323846 / 180;  // 40 degrees about x
  q[0] = std::cos(half);
  q[1] = std::sin(half);
  q[2] = q[3] = 0.0;
  j.d->qpos[j.bell.button_qpos] = -0.01;  // pressed, but tipped: no success
  EXPECT_EQ(j.judge().event, TaskEvent::tipped);
}

TEST(PressBellJudge, ABellMovedFromItsStartWasKnockedAside) {
  BellJudge j;
  task::place(j.m, j.d, j.bell.bell, {0.5, 0.04, 0.0}, 0.0);
  EXPECT_EQ(j.judge().event, TaskEvent::knocked_aside);
}

TEST(PressBellExpert, AimsAtTheButtonAndDescendsOnlyWhenAligned) {
  const Pipeline p = task_pipeline(
      "press_bell",
      "systems:\n  - name: reset\n    params: {x_range: [0.5, 0.5], y_range: [0.1, 0.1]}\n");
  PipelineRun run(p, nullptr);
  const mjData* d = run.world().components<SimState>()[0].data.get();
  const task::BellIndex bell = task::index_bell(run.world().resource<MujocoScene>().model.get());
  TcpState far;  // high, away from the bell
  far.position = {0.35, -0.1, 0.3};
  far.orientation = {0, 1, 0, 0};
  const ArmAction a = PressBellExpert::act({}, d, bell, far);
  EXPECT_GT(a.delta_position[0], 0.0);  // toward the bell
  EXPECT_GT(a.delta_position[1], 0.0);
  EXPECT_LT(a.delta_position[2], 0.0);  // down to the hover height, not below
  EXPECT_NEAR(far.position[2] + a.delta_position[2] / 0.6, 0.16, 1e-9);
  EXPECT_DOUBLE_EQ(a.gripper, 0.0);
  TcpState above = far;
  above.position = {d->xpos[3 * bell.button_body], d->xpos[3 * bell.button_body + 1], 0.16};
  const ArmAction down = PressBellExpert::act({}, d, bell, above);
  EXPECT_LT(down.delta_position[2], -0.03);
}

}  // namespace
}  // namespace ohprl::testing
