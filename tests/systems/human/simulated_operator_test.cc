// The simulated operator: in the real Press Bell simulation it takes over a side approach and
// leaves a press from above alone; alone, its timing (reaction delay, segment lengths) and, in
// safe_region mode, corrections that only ever increase the clearance.
#include "systems/human/simulated_operator.h"

#include <gtest/gtest.h>

#include "components/operator.h"
#include "components/safety.h"
#include "engine/core/random.h"
#include "engine/run/run_loop.h"
#include "engine/testing/system_harness.h"
#include "tests/systems/tasks/task_test_support.h"

namespace ohprl::testing {
namespace {

// press_bell with the bell at (0.5, 0), a scripted policy, the expert as the operator's
// reference and the operator wired into the arbiter
std::string with_operator(const std::string& waypoints, int steps) {
  return press_bell_script(waypoints, steps) +
         "  - {name: reference, type: press_bell_expert, params: {output: reference}}\n"
         "  - name: operator\n"
         "    type: simulated_operator\n"
         "    after: [unsafe_check, reference]\n"
         "    params: {stall_steps: 0, reaction_delay: 1}\n"
         "  - {name: arbiter, params: {operator: true}}\n";
}

struct Watch {
  int first_flag = -1, first_takeover = -1, takeovers = 0, ticks = 0;
  TaskEvent event = TaskEvent::none;
};

Watch watch(const std::string& waypoints, int steps, int ticks) {
  const Pipeline p = task_pipeline("press_bell", with_operator(waypoints, steps));
  PipelineRun run(p, nullptr);
  World& w = run.world();
  Watch out;
  for (int t = 0; t < ticks && w.components<EpisodeClock>()[0].episode == 0; ++t) {
    run.run(1);
    const SafetyStatus& s = w.components<SafetyStatus>()[0];
    if ((s.unsafe || s.imminent) && out.first_flag < 0) out.first_flag = t;
    if (w.components<Intervention>()[0].takeover) {
      ++out.takeovers;
      if (out.first_takeover < 0) out.first_takeover = t;
    }
    out.ticks = t + 1;
  }
  const EpisodeLog& log = w.resource<EpisodeLog>();
  if (!log.records.empty()) out.event = log.records[0].event;
  return out;
}

TEST(SimulatedOperator, TakesOverASideApproachAfterItsReactionDelay) {
  const Watch w =
      watch("0.5, -0.2, 0.16, 0.0,  0.5, -0.2, 0.07, 0.0,  0.5, 0.2, 0.07, 0.0", 12, 80);
  ASSERT_GE(w.first_flag, 0);
  EXPECT_EQ(w.first_takeover, w.first_flag + 1);  // reaction_delay: 1
  EXPECT_GT(w.takeovers, 3);
  EXPECT_NE(w.event, TaskEvent::tipped) << "the operator should have kept the arm off the bell";
}

TEST(SimulatedOperator, LeavesAPressFromAboveAlone) {
  const Watch w = watch("0.5, 0.0, 0.3, 0.0,  0.5, 0.0, 0.16, 0.0,  0.5, 0.0, 0.05, 0.0", 20, 80);
  EXPECT_EQ(w.takeovers, 0);
  EXPECT_EQ(w.event, TaskEvent::success) << to_string(w.event) << " after " << w.ticks << " ticks";
}

// the operator alone, fed a scripted SafetyStatus
struct Alone {
  std::unique_ptr<SystemHarness> h;
  explicit Alone(SimulatedOperator::Params p, std::function<void(World&)> before = {}) {
    h = std::make_unique<SystemHarness>(std::make_shared<const SimulatedOperator>(p), 1, 0,
                                        "operator", before);
  }
  bool step(bool unsafe) {
    h->component<SafetyStatus>(0).unsafe = unsafe;
    h->component<EpisodeClock>(0).step += 1;  // not a new episode
    h->run();
    return h->component<OperatorAction>(0).takeover;
  }
};

TEST(SimulatedOperator, SegmentsLastBetweenTheirShortestAndLongest) {
  SimulatedOperator::Params p;
  p.stall_steps = 0;
  p.reaction_delay = 2;
  p.min_segment = 4;
  p.max_segment = 6;
  Alone a(p);
  // trouble for one step: noticed, 2 steps later a takeover of the shortest length
  std::vector<bool> seen;
  for (int t = 0; t < 10; ++t) seen.push_back(a.step(t == 0));
  EXPECT_EQ(seen,
            (std::vector<bool>{false, false, true, true, true, true, false, false, false, false}));
  // trouble that persists: segments of the longest length, each after the delay again
  seen.clear();
  for (int t = 0; t < 12; ++t) seen.push_back(a.step(true));
  EXPECT_EQ(seen, (std::vector<bool>{false, false, true, true, true, true, true, true, false, false,
                                     true, true}));
}

TEST(SimulatedOperator, SafeRegionCorrectionsOnlyIncreaseClearance) {
  SimulatedOperator::Params p;
  p.mode = "safe_region";
  p.stall_steps = 0;
  p.reaction_delay = 0;
  const geometry::Bounds bounds{{0.2, -0.3, 0.0}, {0.8, 0.3, 0.4}};
  Alone a(p, [&](World& w) {
    WorkspaceMaps& maps = w.emplace_resource<WorkspaceMaps>();
    WorkspaceMap map{geometry::OccupancyMap(0.01, bounds, 1.0),
                     geometry::UnsafeGrid(bounds, 0.01),
                     {"box"},
                     0,
                     0};
    geometry::Volume box;
    box.center = {0.5, 0.0, 0.05};
    box.half_extents = {0.06, 0.04, 0.05};
    map.unsafe.mark(box, geometry::UnsafeGrid::kFirstKeepOut);
    geometry::Volume ring;
    ring.shape = geometry::Volume::Shape::cylinder;
    ring.center = {0.35, 0.15, 0.0};
    ring.radius = 0.08;
    ring.inner_radius = 0.05;
    ring.z_low = 0.0;
    ring.z_high = 0.15;
    map.unsafe.mark(ring, geometry::UnsafeGrid::kFirstKeepOut);
    maps.entities.push_back(std::move(map));
  });
  const geometry::UnsafeGrid& grid = a.h->resource<WorkspaceMaps>().entities[0].unsafe;
  RandomStream rng(7);
  int corrections = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d at(rng.uniform(0.25, 0.75), rng.uniform(-0.25, 0.25),
                             rng.uniform(0.01, 0.3));
    const double before = grid.clearance(at, 0.3);
    if (before <= 0.0 || before >= 0.25) continue;  // inside, or nothing near
    a.h->component<TcpState>(0).position = {at.x(), at.y(), at.z()};
    ASSERT_TRUE(a.step(true));
    const Vec3 d = a.h->component<OperatorAction>(0).action.delta_position;
    const double after = grid.clearance(at + Eigen::Vector3d(d[0], d[1], d[2]), 0.3);
    EXPECT_GT(after, before) << at.transpose();
    ++corrections;
    a.step(false);  // let go (the shortest segment) before the next position
    a.step(false);
    a.step(false);
  }
  EXPECT_GT(corrections, 100);
}

// The operator says why each takeover began (metrics.csv counts them): what it noticed when it
// began to react, kept for the whole segment, whatever is wrong by then.
TEST(SimulatedOperator, EveryTakeoverSaysWhatItWasNoticedFor) {
  SimulatedOperator::Params p;
  p.stall_steps = 3;
  p.reaction_delay = 1;
  p.min_segment = 2;
  p.max_segment = 2;
  Alone a(p);
  // the arm stands still where the expert would move: a stall, noticed after 3 steps
  a.h->component<ReferenceAction>(0).action.delta_position = {0.03, 0.0, 0.0};
  std::vector<TakeoverCause> causes;
  for (int t = 0; t < 6; ++t) {
    a.step(t == 4);  // unsafe in the middle of the stall takeover: still the stall's segment
    causes.push_back(a.h->component<OperatorAction>(0).cause);
  }
  using C = TakeoverCause;
  EXPECT_EQ(causes,
            (std::vector<C>{C::unknown, C::unknown, C::unknown, C::stall, C::stall, C::unknown}));
  // unsafe and stalled at once: the unsafe check comes first
  for (int t = 0; t < 4; ++t) a.step(true);
  EXPECT_TRUE(a.h->component<OperatorAction>(0).takeover);
  EXPECT_EQ(a.h->component<OperatorAction>(0).cause, C::unsafe);
}

TEST(SimulatedOperator, WorseTroubleDuringTheReactionIsWhatTheTakeoverIsFor) {
  SimulatedOperator::Params p;
  p.stall_steps = 3;
  p.reaction_delay = 3;
  Alone a(p);
  a.h->component<ReferenceAction>(0).action.delta_position = {0.03, 0.0, 0.0};
  std::vector<TakeoverCause> causes;
  for (int t = 0; t < 7; ++t) {
    a.step(t == 4);  // a stall noticed at step 2; the arm unsafe once, while the person reacts
    causes.push_back(a.h->component<OperatorAction>(0).cause);
  }
  using C = TakeoverCause;
  EXPECT_EQ(causes, (std::vector<C>{C::unknown, C::unknown, C::unknown, C::unknown, C::unknown,
                                    C::unsafe, C::unsafe}));
}

// the expert points 3 cm ahead along +x however the arm moves (a target that moves with it, as
// behind a pushed ball); the arm moves `speed` along x per step. Returns the first takeover tick.
int first_stall_takeover(double stall_travel, double speed) {
  SimulatedOperator::Params p;
  p.stall_steps = 5;
  p.reaction_delay = 1;
  p.on_unsafe = false;
  p.stall_travel = stall_travel;
  Alone a(p);
  for (int t = 0; t < 30; ++t) {
    a.h->component<ReferenceAction>(0).action.delta_position = {0.03, 0.0, 0.0};
    a.h->component<PolicyAction>(0).action.delta_position = {speed, 0.0, 0.0};
    bool takeover;
    if (t == 0) {  // the episode's first step
      a.h->run();
      takeover = a.h->component<OperatorAction>(0).takeover;
    } else {
      takeover = a.step(false);
    }
    if (takeover) return t;
    a.h->component<TcpState>(0).position[0] += speed;
  }
  return -1;
}

TEST(SimulatedOperator, StallTravelCountsFollowingTheExpertAsProgress) {
  // only the shrink of the remaining move counts: following a moving target looks stalled
  EXPECT_EQ(first_stall_takeover(0.0, 0.005), 6);  // 5 steps without progress, then the delay
  // travelling 1 cm along the expert's direction counts
  EXPECT_EQ(first_stall_takeover(0.01, 0.005), -1);
  // standing still, or moving too little, is a stall all the same
  EXPECT_EQ(first_stall_takeover(0.01, 0.0), 6);
  EXPECT_EQ(first_stall_takeover(0.01, 0.001), 6);
  // travelling away from where the expert points is no progress
  EXPECT_EQ(first_stall_takeover(0.01, -0.005), 6);
}

// a push off the expert's line: the expert wants to lift and line up again (its move points up
// and stays the same size) while the arm pushes on along x and the ball comes `closing` closer to
// the goal each step. Returns the first takeover tick.
int first_off_line_takeover(double stall_progress, double closing) {
  SimulatedOperator::Params p;
  p.stall_steps = 5;
  p.reaction_delay = 1;
  p.on_unsafe = false;
  p.stall_travel = 0.01;
  p.stall_progress = stall_progress;
  Alone a(p);
  double to_go = 0.3;
  for (int t = 0; t < 30; ++t) {
    a.h->component<ReferenceAction>(0).action.delta_position = {0.0, 0.0, 0.03};
    a.h->component<ReferenceAction>(0).task_to_go = to_go;
    a.h->component<PolicyAction>(0).action.delta_position = {0.005, 0.0, 0.0};
    bool takeover;
    if (t == 0) {
      a.h->run();
      takeover = a.h->component<OperatorAction>(0).takeover;
    } else {
      takeover = a.step(false);
    }
    if (takeover) return t;
    a.h->component<TcpState>(0).position[0] += 0.005;
    to_go -= closing;
  }
  return -1;
}

TEST(SimulatedOperator, APushThatBringsTheBallCloserIsNotAStall) {
  // the expert's plan alone: pushing off its line reads as a stall
  EXPECT_EQ(first_off_line_takeover(0.0, 0.005), 6);
  // with the task's progress read, a ball closing 5 mm a step is progress
  EXPECT_EQ(first_off_line_takeover(0.01, 0.005), -1);
  // a ball that stays, creeps or rolls away is not
  EXPECT_EQ(first_off_line_takeover(0.01, 0.0), 6);
  EXPECT_EQ(first_off_line_takeover(0.01, 0.001), 6);
  EXPECT_EQ(first_off_line_takeover(0.01, -0.005), 6);
}

// a takeover that holds the gripper closed while the policy would open it: the policy's move
// heads where the expert's does, so only the gripper tells them apart. Returns the takeover's
// length in steps (the segment ends at max_segment when the gripper keeps it going).
int takeover_length(double gripper_agreement) {
  SimulatedOperator::Params p;
  p.stall_steps = 0;
  p.reaction_delay = 0;
  p.min_segment = 2;
  p.max_segment = 12;
  p.gripper_agreement = gripper_agreement;
  Alone a(p);
  a.h->component<ReferenceAction>(0).action.delta_position = {0.02, 0.0, 0.0};
  a.h->component<ReferenceAction>(0).action.gripper = 0.0;  // keep holding
  a.h->component<PolicyAction>(0).action.delta_position = {0.02, 0.0, 0.0};
  a.h->component<PolicyAction>(0).action.gripper = 0.9;  // would let go
  EXPECT_TRUE(a.step(true));                             // trouble: it takes over
  int length = 1;
  while (a.step(false) && length < 40) ++length;
  return length;
}

TEST(SimulatedOperator, DoesNotHandBackAGripThePolicyWouldLetGo) {
  EXPECT_EQ(takeover_length(1.0), 2);   // gripper not compared: back after min_segment
  EXPECT_EQ(takeover_length(0.5), 12);  // compared: held to max_segment
}

}  // namespace
}  // namespace ohprl::testing
