// Move Sand Bag's judge and reset alone on hand-set simulator states, and the expert's episodes.
#include <gtest/gtest.h>

#include <cmath>

#include "systems/tasks/move_sandbag/expert.h"
#include "systems/tasks/move_sandbag/judge.h"
#include "systems/tasks/move_sandbag/reset.h"
#include "systems/tasks/move_sandbag/scene.h"
#include "tests/systems/tasks/scene_fixture.h"
#include "tests/systems/tasks/task_test_support.h"

namespace ohprl::testing {
namespace {

constexpr const char* kScene = "tasks/move_sandbag.xml";

void put_bag(SystemHarness& h, double x, double y, double z) {
  const mjModel* m = h.resource<MujocoScene>().model.get();
  const task::SandbagIndex bag = task::index_sandbag(m);
  mjData* d = h.component<SimState>(0).data.get();
  task::place(m, d, bag.bag, {x, y, z}, 0.0);
  mj_forward(m, d);
}

void put_bin(SystemHarness& h, double x, double y) {
  const task::SandbagIndex bag = task::index_sandbag(h.resource<MujocoScene>().model.get());
  mjData* d = h.component<SimState>(0).data.get();
  d->mocap_pos[3 * bag.bin_mocap] = x;
  d->mocap_pos[3 * bag.bin_mocap + 1] = y;
}

TEST(MoveSandbagJudge, BagRestingInsideTheBinSucceeds) {
  auto h = harness_on_scene<MoveSandbagJudge>(kScene);
  put_bin(*h, 0.5, 0.2);
  put_bag(*h, 0.52, 0.18, 0.034);
  h->run();
  EXPECT_TRUE(h->component<StepOutcome>(0).success);
  EXPECT_EQ(h->component<TaskStatus>(0).event, TaskEvent::success);
}

TEST(MoveSandbagJudge, BagOnTheTableBeforeAnyLiftIsNotAFailure) {
  auto h = harness_on_scene<MoveSandbagJudge>(kScene);
  put_bin(*h, 0.5, 0.2);
  put_bag(*h, 0.5, -0.1, 0.034);
  h->run();
  EXPECT_FALSE(h->component<StepOutcome>(0).done());
  EXPECT_FALSE(h->component<TaskProgress>(0).lifted);
}

TEST(MoveSandbagJudge, BagDroppedOutsideTheBinAfterALiftFails) {
  auto h = harness_on_scene<MoveSandbagJudge>(kScene);
  put_bin(*h, 0.5, 0.2);
  put_bag(*h, 0.5, -0.1, 0.15);  // in the air
  h->run();
  EXPECT_TRUE(h->component<TaskProgress>(0).lifted);
  EXPECT_FALSE(h->component<StepOutcome>(0).done());
  put_bag(*h, 0.5, 0.0, 0.034);  // on the table, beside the bin
  h->run();
  EXPECT_TRUE(h->component<StepOutcome>(0).terminated);
  EXPECT_FALSE(h->component<StepOutcome>(0).success);
  EXPECT_EQ(h->component<TaskStatus>(0).event, TaskEvent::dropped);
}

TEST(MoveSandbagJudge, AFallingBagIsNotYetResting) {
  auto h = harness_on_scene<MoveSandbagJudge>(kScene);
  put_bin(*h, 0.5, 0.2);
  put_bag(*h, 0.5, 0.2, 0.04);
  const task::SandbagIndex bag = task::index_sandbag(h->resource<MujocoScene>().model.get());
  h->component<SimState>(0).data->qvel[bag.bag.dof + 2] = -0.5;  // still falling
  h->run();
  EXPECT_FALSE(h->component<StepOutcome>(0).done());
}

TEST(MoveSandbagJudge, BagOnTheBinWallIsNotInside) {
  auto h = harness_on_scene<MoveSandbagJudge>(kScene);
  put_bin(*h, 0.5, 0.2);
  put_bag(*h, 0.5 + 0.1, 0.2, 0.034);  // centre over the +x wall
  h->run();
  EXPECT_FALSE(h->component<StepOutcome>(0).success);
}

TEST(MoveSandbagReset, BagAndBinWithinTheirPatchesAndTheBagAtRest) {
  MoveSandbagReset::Params p;
  auto h = harness_on_scene<MoveSandbagReset>(kScene, p, 6, 5);
  const task::SandbagIndex bag = task::index_sandbag(h->resource<MujocoScene>().model.get());
  for (Entity e = 0; e < 6; ++e) {
    const TaskLayout& l = h->component<TaskLayout>(e);
    EXPECT_GE(l.object_start[0], p.bag_x_range[0]);
    EXPECT_LE(l.object_start[0], p.bag_x_range[1]);
    EXPECT_GE(l.object_start[1], p.bag_y_range[0]);
    EXPECT_LE(l.object_start[1], p.bag_y_range[1]);
    EXPECT_GE(l.object_yaw, p.bag_yaw_range[0]);
    EXPECT_LE(l.object_yaw, p.bag_yaw_range[1]);
    EXPECT_GE(l.goal[0], p.bin_x_range[0]);
    EXPECT_LE(l.goal[0], p.bin_x_range[1]);
    EXPECT_GE(l.goal[1], p.bin_y_range[0]);
    EXPECT_LE(l.goal[1], p.bin_y_range[1]);
    const mjData* d = h->component<SimState>(e).data.get();
    EXPECT_NEAR(task::yaw_of(d, bag.bag.body), l.object_yaw, 1e-9);
    EXPECT_NEAR(d->mocap_pos[3 * bag.bin_mocap + 1], l.goal[1], 1e-12);
    EXPECT_FALSE(h->component<TaskProgress>(e).lifted);
  }
}

TEST(MoveSandbagExpert, StateMachineGoesAboveTheBagThenDownThenCloses) {
  auto h = harness_on_scene<MoveSandbagJudge>(kScene);
  put_bin(*h, 0.5, 0.2);
  put_bag(*h, 0.45, -0.1, 0.034);
  const mjModel* m = h->resource<MujocoScene>().model.get();
  const task::SandbagIndex bag = task::index_sandbag(m);
  const mjData* d = h->component<SimState>(0).data.get();
  MoveSandbagExpert::Params p;
  ExpertMemory memory;
  TcpState tcp;
  tcp.orientation = {0, 1, 0, 0};
  tcp.position = {0.3, 0.0, 0.4};
  ArmAction a = MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::approach);
  EXPECT_GT(a.delta_position[0], 0.0);
  EXPECT_DOUBLE_EQ(a.gripper, 1.0);              // open on the way
  tcp.position = {0.45, -0.1, p.travel_height};  // arrived above the bag
  (void)MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::descend);
  tcp.position[2] = p.grasp_height;  // down
  (void)MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::close);
  a = MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_DOUBLE_EQ(a.gripper, 0.0);
  for (int i = 0; i < p.close_steps; ++i) (void)MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::lift);
  // not holding the bag while lifting: start over
  for (int i = 0; i < 4; ++i) (void)MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::approach);
}

TEST(MoveSandbag, TheExpertGraspsCarriesAndPlacesTheBag) {
  const Pipeline p = task_pipeline("move_sandbag", "run: {episodes: 2}\n");
  PipelineRun run(p, nullptr);
  run.run(400,
          [&](std::uint64_t) { return run.world().resource<EpisodeLog>().records.size() < 2; });
  const auto& log = run.world().resource<EpisodeLog>().records;
  ASSERT_GE(log.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_TRUE(log[i].success) << to_string(log[i].event);
}

}  // namespace
}  // namespace ohprl::testing
