// Move Sand Bag's judge and reset alone on hand-set simulator states, and the expert's episodes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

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

TEST(MoveSandbagExpert, GoesAboveTheBagThenDownClosesAndRisesAfterAMissedGrip) {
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
  a = MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::descend);
  EXPECT_LT(a.delta_position[2], 0.0);
  tcp.position[2] = p.grasp_height;  // down
  a = MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::close);
  EXPECT_DOUBLE_EQ(a.gripper, 0.0);
  for (int i = 1; i < p.close_steps; ++i) {
    a = MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
    EXPECT_EQ(memory.phase, MoveSandbagExpert::close) << i;  // the fingers get their time
  }
  // nothing between the fingers (no contact in this hand-set scene): up and open, and no new
  // grip until it is back at the travel height
  a = MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::regrasp);
  EXPECT_DOUBLE_EQ(a.gripper, 1.0);
  EXPECT_GT(a.delta_position[2], 0.0);
  tcp.position[2] = 0.5 * (p.grasp_height + p.travel_height);
  (void)MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::regrasp);
  tcp.position[2] = p.travel_height;
  (void)MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::descend);
}

// the wrong strategy goes down beside the bag (across its long axis), on its own stage memory
TEST(MoveSandbagExpert, ItsWrongStrategyGraspsBesideTheBagOnItsOwnMemory) {
  auto h = harness_on_scene<MoveSandbagJudge>(kScene);
  put_bin(*h, 0.5, 0.2);
  put_bag(*h, 0.45, -0.1, 0.034);  // yaw 0: its long axis along x
  const mjModel* m = h->resource<MujocoScene>().model.get();
  const task::SandbagIndex bag = task::index_sandbag(m);
  const mjData* d = h->component<SimState>(0).data.get();
  MoveSandbagExpert::Params p;
  ExpertMemory memory;
  TcpState tcp;
  tcp.orientation = {0, 1, 0, 0};
  tcp.position = {0.45, -0.1, p.travel_height};  // above the bag: the right strategy descends
  (void)MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::descend);
  // the wrong one first moves across to beside the bag, and its stage is its own
  const ArmAction w = MoveSandbagExpert::act_wrong(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.wrong_phase, MoveSandbagExpert::approach);
  EXPECT_EQ(memory.phase, MoveSandbagExpert::descend);
  EXPECT_GT(w.delta_position[1], 0.0);  // toward y = -0.1 + 0.045
  EXPECT_NEAR(w.delta_position[0], 0.0, 1e-9);
  tcp.position = {0.45, -0.1 + p.wrong_grasp_offset, p.travel_height};  // beside it
  (void)MoveSandbagExpert::act_wrong(p, m, d, bag, tcp, memory);
  EXPECT_EQ(memory.wrong_phase, MoveSandbagExpert::descend);
}

TEST(MoveSandbagExpert, ReadsItsStageFromTheSceneWhoeverMovedTheArm) {
  auto h = harness_on_scene<MoveSandbagJudge>(kScene);
  put_bin(*h, 0.5, 0.2);
  put_bag(*h, 0.45, -0.1, 0.034);
  const mjModel* m = h->resource<MujocoScene>().model.get();
  const task::SandbagIndex bag = task::index_sandbag(m);
  const mjData* d = h->component<SimState>(0).data.get();
  MoveSandbagExpert::Params p;
  TcpState tcp;
  tcp.orientation = {0, 1, 0, 0};
  // someone else brought the open fingers down around the bag: close now, whatever the memory
  tcp.position = {0.45, -0.1, p.grasp_height};
  for (int stage :
       {MoveSandbagExpert::approach, MoveSandbagExpert::carry, MoveSandbagExpert::rise}) {
    ExpertMemory memory{stage, 40};
    const ArmAction a = MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
    EXPECT_EQ(memory.phase, MoveSandbagExpert::close) << stage;
    EXPECT_DOUBLE_EQ(a.gripper, 0.0) << stage;
  }
  // the bag lying in the bin: rise and wait, whatever the memory says
  put_bag(*h, 0.5, 0.2, 0.034);
  tcp.position = {0.5, 0.2, p.place_height};
  for (int stage : {MoveSandbagExpert::approach, MoveSandbagExpert::lower}) {
    ExpertMemory memory{stage, 40};
    const ArmAction a = MoveSandbagExpert::act(p, m, d, bag, tcp, memory);
    EXPECT_EQ(memory.phase, MoveSandbagExpert::rise) << stage;
    EXPECT_GT(a.delta_position[2], 0.0) << stage;
  }
}

TEST(MoveSandbagExpert, TellsTheOperatorHowFarTheBagIsFromTheBin) {
  MoveSandbagExpert::Params p;
  p.output = "reference";
  auto h = harness_on_scene<MoveSandbagExpert>(kScene, p);
  put_bin(*h, 0.5, 0.2);
  put_bag(*h, 0.45, -0.1, 0.034);
  h->component<TcpState>(0).position = {0.45, -0.1, 0.2};
  h->component<TcpState>(0).orientation = {0, 1, 0, 0};
  h->run();
  EXPECT_NEAR(h->component<ReferenceAction>(0).task_to_go, std::hypot(0.05, 0.3), 1e-9);
  put_bag(*h, 0.5, 0.12, 0.14);  // carried nearer, and up: only the way across counts
  h->run();
  EXPECT_NEAR(h->component<ReferenceAction>(0).task_to_go, 0.08, 1e-9);
}

// the simulated operator's reference must never drop a bag the policy has picked up: the old
// phase machine, left at approach while the policy grasped, commanded the fingers open
TEST(MoveSandbagExpert, AHeldBagIsNeverToldToOpenOutsideTheBin) {
  const Pipeline p = task_pipeline("move_sandbag", "run: {episodes: 1}\n");
  PipelineRun run(p, nullptr);
  const mjModel* m = run.world().resource<MujocoScene>().model.get();
  const task::SandbagIndex bag = task::index_sandbag(m);
  auto held_high = [&] {
    const mjData* d = run.world().components<SimState>()[0].data.get();
    return task::bag_grasped(m, d, bag) && d->xpos[3 * bag.bag.body + 2] > 0.06;
  };
  run.run(300, [&](std::uint64_t) { return !held_high(); });
  ASSERT_TRUE(held_high()) << "the expert did not lift the bag";
  const mjData* d = run.world().components<SimState>()[0].data.get();
  const TcpState tcp = run.world().components<TcpState>()[0];
  ASSERT_FALSE(task::over_bin(d, bag, 0.0));
  const MoveSandbagExpert::Params params;
  for (int stage = MoveSandbagExpert::approach; stage <= MoveSandbagExpert::regrasp; ++stage) {
    ExpertMemory memory{stage, 40};
    const ArmAction a = MoveSandbagExpert::act(params, m, d, bag, tcp, memory);
    EXPECT_DOUBLE_EQ(a.gripper, 0.0) << "remembered stage " << stage;
    EXPECT_TRUE(memory.phase == MoveSandbagExpert::lift || memory.phase == MoveSandbagExpert::carry)
        << "remembered stage " << stage << " became " << memory.phase;
  }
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

TEST(MoveSandbag, EachOfTheExpertsStrategiesPlacesTheBagWhereItSays) {
  // three strategies, one per episode: where each leaves the bag in the bin, across it
  const Pipeline p = task_pipeline("move_sandbag", "run: {episodes: 9}\n",
                                   {parse_override("policies.expert.params.strategies=3")});
  PipelineRun run(p, nullptr);
  const mjModel* m = run.world().resource<MujocoScene>().model.get();
  const task::SandbagIndex bag = task::index_sandbag(m);
  std::map<int, std::vector<double>> across;  // strategy -> the bag's y in the bin, per episode
  std::size_t seen = 0;
  int strategy = 0;
  run.run(2000, [&](std::uint64_t) {
    const auto& log = run.world().resource<EpisodeLog>().records;
    if (log.size() > seen) {  // an episode ended this tick: where its bag lies
      ++seen;
      EXPECT_TRUE(log.back().success)
          << "strategy " << strategy << ": " << to_string(log.back().event);
    }
    strategy = run.world().components<ExpertMemory>()[0].strategy;
    const mjData* d = run.world().components<SimState>()[0].data.get();
    if (task::over_bin(d, bag, 0.0) && !task::bag_grasped(m, d, bag)) {
      across[strategy].push_back(d->xpos[3 * bag.bag.body + 1] -
                                 d->mocap_pos[3 * bag.bin_mocap + 1]);
    }
    return seen < 9;
  });
  ASSERT_EQ(seen, 9u);
  ASSERT_EQ(across.size(), 3u) << "nine episodes drew fewer than three strategies";
  const auto mean = [](const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x;
    return sum / static_cast<double>(v.size());
  };
  // 0: the bin's middle; 1 and 2: 4 cm to either side of it
  EXPECT_NEAR(mean(across[0]), 0.0, 0.02);
  EXPECT_GT(mean(across[1]) - mean(across[0]), 0.025);
  EXPECT_LT(mean(across[2]) - mean(across[0]), -0.025);
}

}  // namespace
}  // namespace ohprl::testing
