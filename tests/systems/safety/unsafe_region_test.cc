// The unsafe region of Press Bell built from real depth scans, and the unsafe check on scripted
// approaches in the real simulation: the side band is marked and the approach from above is not;
// a side approach is flagged several steps before the gripper touches the bell, a press from
// above never.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "components/safety.h"
#include "components/sim.h"
#include "engine/run/run_loop.h"
#include "tests/systems/tasks/task_test_support.h"

namespace ohprl::testing {
namespace {

using geometry::UnsafeGrid;

Eigen::Vector3d bell_position(World& world) {
  const mjModel* m = world.resource<MujocoScene>().model.get();
  const mjData* d = world.components<SimState>()[0].data.get();
  const int bell = mj_name2id(m, mjOBJ_BODY, "bell");
  return {d->xpos[3 * bell], d->xpos[3 * bell + 1], d->xpos[3 * bell + 2]};
}

TEST(PressBellUnsafeRegion, MarksTheSideBandNotTheWayFromAbove) {
  const Pipeline p = task_pipeline("press_bell", press_bell_script("0.5, 0.0, 0.3, 1.0", 10));
  PipelineRun run(p, nullptr);
  run.run(1);  // the reset's scans build the map
  const WorkspaceMap& map = run.world().resource<WorkspaceMaps>().entities[0];
  const Eigen::Vector3d bell = bell_position(run.world());
  const auto label = [&](double x, double y, double z) {
    return map.unsafe.label_at(bell + Eigen::Vector3d(x, y, z));
  };
  ASSERT_EQ(map.keep_out_names.at(0), "bell_side_band");
  // beside the bell, at several heights and sides: the band
  for (const Eigen::Vector3d& side :
       {Eigen::Vector3d(0.07, 0, 0.04), Eigen::Vector3d(0, -0.07, 0.02),
        Eigen::Vector3d(-0.05, 0.05, 0.07)}) {
    EXPECT_EQ(map.unsafe.label_at(bell + side), UnsafeGrid::kFirstKeepOut) << side.transpose();
  }
  // above the bell and down the corridor over the button: safe
  for (double z : {0.3, 0.15, 0.1, 0.08, 0.06}) EXPECT_EQ(label(0, 0, z), UnsafeGrid::kSafe) << z;
  EXPECT_EQ(label(0.02, 0.0, 0.09), UnsafeGrid::kSafe);
  // the table was seen: voxels of its surface are occupied, and inflated into obstacles above
  // (a hit on the surface z = 0 lands in the voxel below or above it, as rounding goes)
  int table = 0;
  map.occupancy.for_each_occupied([&](const Eigen::Vector3d& c, double) {
    if (std::abs(std::abs(c.z()) - 0.005) > 1e-6 || (c.head<2>() - bell.head<2>()).norm() < 0.12)
      return;
    ++table;
    EXPECT_EQ(map.unsafe.label_at(c + Eigen::Vector3d(0, 0, 0.009)), UnsafeGrid::kObstacle);
    EXPECT_EQ(map.unsafe.label_at(c + Eigen::Vector3d(0, 0, 0.04)), UnsafeGrid::kSafe);
  });
  EXPECT_GT(table, 100);
  // the arm was filtered out of the scans: nothing is occupied around the hand
  const TcpState& tcp = run.world().components<TcpState>()[0];
  EXPECT_FALSE(map.occupancy.occupied({tcp.position[0], tcp.position[1], tcp.position[2] + 0.05}));
}

struct Approach {
  int first_flag = -1;     // first tick the check said unsafe or imminent
  int first_band = -1;     // first tick it did so because of the bell's side band
  int first_unsafe = -1;   // first tick it said unsafe
  int first_contact = -1;  // first tick the arm touched the bell
  int flags = 0;
};

Approach follow(const std::string& waypoints, int steps, int ticks) {
  const Pipeline p = task_pipeline("press_bell", press_bell_script(waypoints, steps));
  PipelineRun run(p, nullptr);
  World& world = run.world();
  const mjModel* m = world.resource<MujocoScene>().model.get();
  const int bell = mj_name2id(m, mjOBJ_BODY, "bell");
  const int arm_root = world.resource<MujocoScene>().robot.arm_root;
  Approach a;
  for (int t = 0; t < ticks; ++t) {
    run.run(1);
    if (world.components<EpisodeClock>()[0].episode > 0) break;  // stop at the first episode's end
    const SafetyStatus& s = world.components<SafetyStatus>()[0];
    if ((s.unsafe || s.imminent) && a.first_flag < 0) a.first_flag = t;
    if ((s.unsafe || s.imminent) && s.reason == SafetyReason::keep_out && s.keep_out == 0 &&
        a.first_band < 0) {
      a.first_band = t;
    }
    if (s.unsafe && a.first_unsafe < 0) a.first_unsafe = t;
    a.flags += (s.unsafe || s.imminent) ? 1 : 0;
    if (std::getenv("OHPRL_DEBUG_SAFETY")) {
      const TcpState& tcp = world.components<TcpState>()[0];
      const PolicyAction& act = world.components<PolicyAction>()[0];
      std::fprintf(stderr,
                   "t %d tcp %.3f %.3f %.3f step %.3f %.3f %.3f: unsafe %d imminent %d steps %d "
                   "reason %s clearance %.3f\n",
                   t, tcp.position[0], tcp.position[1], tcp.position[2],
                   act.action.delta_position[0], act.action.delta_position[1],
                   act.action.delta_position[2], s.unsafe, s.imminent, s.steps_to_violation,
                   to_string(s.reason), s.clearance);
    }
    const mjData* d = world.components<SimState>()[0].data.get();
    for (int c = 0; c < d->ncon && a.first_contact < 0; ++c) {
      const int b1 = m->geom_bodyid[d->contact[c].geom1], b2 = m->geom_bodyid[d->contact[c].geom2];
      const auto bellish = [&](int b) { return b == bell || m->body_parentid[b] == bell; };
      const auto armish = [&](int b) { return is_arm_body(m, b, arm_root); };
      if ((bellish(b1) && armish(b2)) || (bellish(b2) && armish(b1))) a.first_contact = t;
    }
  }
  return a;
}

TEST(PressBellUnsafeCheck, ASideApproachIsFlaggedSeveralStepsBeforeContact) {
  // beside the bell at button height, then straight through it
  const Approach a =
      follow("0.5, -0.2, 0.16, 0.0,  0.5, -0.2, 0.07, 0.0,  0.5, 0.2, 0.07, 0.0", 12, 60);
  ASSERT_GE(a.first_contact, 0) << "the scripted sweep should reach the bell";
  ASSERT_GE(a.first_band, 0) << "never flagged for the side band";
  EXPECT_GE(a.first_contact - a.first_band, 3)
      << "flagged at " << a.first_band << ", contact at " << a.first_contact;
  EXPECT_GE(a.first_unsafe, 0);
  EXPECT_LT(a.first_unsafe, a.first_contact);
  RecordProperty("steps_flagged_before_contact", a.first_contact - a.first_band);
}

TEST(PressBellUnsafeCheck, APressFromAboveIsNeverFlagged) {
  // over the bell high up, down to hover height, then onto the button
  const Approach a =
      follow("0.5, 0.0, 0.3, 0.0,  0.5, 0.0, 0.16, 0.0,  0.5, 0.0, 0.05, 0.0", 20, 80);
  ASSERT_GE(a.first_contact, 0) << "the press should touch the button";
  EXPECT_EQ(a.flags, 0) << "first flagged at tick " << a.first_flag;
}

}  // namespace
}  // namespace ohprl::testing

namespace ohprl::testing {
namespace {

// The scripted experts do each task the safe way: the check rarely objects to them, and never
// says unsafe (the operator would take over a demonstrator).
class ExpertsAreSafe : public ::testing::TestWithParam<const char*> {};

TEST_P(ExpertsAreSafe, RarelyFlaggedNeverUnsafe) {
  const Pipeline p = task_pipeline(GetParam(), "run: {policy: expert}\n");
  PipelineRun run(p, nullptr);
  int ticks = 0, flagged = 0, unsafe = 0;
  while (run.world().components<EpisodeClock>()[0].episode < 3 && ticks < 600) {
    run.run(1);
    ++ticks;
    const SafetyStatus& s = run.world().components<SafetyStatus>()[0];
    flagged += (s.unsafe || s.imminent) ? 1 : 0;
    unsafe += s.unsafe ? 1 : 0;
    if (std::getenv("OHPRL_DEBUG_SAFETY") && (s.unsafe || s.imminent)) {
      const TcpState& tcp = run.world().components<TcpState>()[0];
      const PolicyAction& act = run.world().components<PolicyAction>()[0];
      std::fprintf(stderr,
                   "tick %d tcp %.3f %.3f %.3f step %.3f %.3f %.3f: unsafe %d steps %d %s %d "
                   "clearance %.3f\n",
                   ticks, tcp.position[0], tcp.position[1], tcp.position[2],
                   act.action.delta_position[0], act.action.delta_position[1],
                   act.action.delta_position[2], s.unsafe, s.steps_to_violation,
                   to_string(s.reason), s.keep_out, s.clearance);
    }
  }
  std::printf("%s: %d of %d ticks flagged, %d unsafe\n", GetParam(), flagged, ticks, unsafe);
  EXPECT_EQ(unsafe, 0);
  EXPECT_LT(flagged, ticks / 10);
}

INSTANTIATE_TEST_SUITE_P(Tasks, ExpertsAreSafe,
                         ::testing::Values("press_bell", "push_ball", "move_sandbag"));

}  // namespace
}  // namespace ohprl::testing
