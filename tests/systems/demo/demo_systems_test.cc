// Each demo system alone on synthetic components, then the whole demo pipeline.
#include <gtest/gtest.h>

#include <cmath>

#include "components/episode.h"
#include "components/point_mass.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "engine/testing/system_harness.h"
#include "systems/demo/pd_policy.h"
#include "systems/demo/point_mass_dynamics.h"
#include "systems/demo/reach_judge.h"
#include "systems/demo/reach_observe.h"
#include "systems/demo/reach_reset.h"
#include "systems/register_builtin.h"

namespace ohprl {
namespace {

using testing::SystemHarness;

TEST(ReachObserve, OffsetIsTargetMinusPosition) {
  SystemHarness h = SystemHarness::of<ReachObserve>({}, 2);
  h.component<PointMass>(1) = {{0.25, -0.5}, {0.1, 0.2}};
  h.component<ReachTarget>(1).position = {1.0, 1.0};
  h.run();
  EXPECT_DOUBLE_EQ(h.component<ReachObservation>(1).offset.x, 0.75);
  EXPECT_DOUBLE_EQ(h.component<ReachObservation>(1).offset.y, 1.5);
  EXPECT_DOUBLE_EQ(h.component<ReachObservation>(1).velocity.y, 0.2);
  EXPECT_DOUBLE_EQ(h.component<ReachObservation>(0).offset.x, 0.0);
}

TEST(ReachObserve, NoiseHasTheConfiguredSpread) {
  SystemHarness h = SystemHarness::of<ReachObserve>({0.1}, 1);
  double sum = 0, squares = 0;
  const int ticks = 4000;
  for (int t = 0; t < ticks; ++t) {
    h.run();
    const double x = h.component<ReachObservation>(0).offset.x;
    sum += x;
    squares += x * x;
  }
  EXPECT_NEAR(sum / ticks, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(squares / ticks), 0.1, 0.006);
}

TEST(PdPolicy, IsProportionalDerivativeAndClipped) {
  SystemHarness h = SystemHarness::of<PdPolicy>({2.0, 0.5, 1.0, 0.0}, 2);
  h.component<ReachObservation>(0) = {{0.2, -0.1}, {0.4, 0.0}};
  h.component<ReachObservation>(1) = {{5.0, -5.0}, {0.0, 0.0}};
  h.run();
  EXPECT_DOUBLE_EQ(h.component<PointMassCommand>(0).accel.x, 2.0 * 0.2 - 0.5 * 0.4);
  EXPECT_DOUBLE_EQ(h.component<PointMassCommand>(0).accel.y, -0.2);
  EXPECT_DOUBLE_EQ(h.component<PointMassCommand>(1).accel.x, 1.0);
  EXPECT_DOUBLE_EQ(h.component<PointMassCommand>(1).accel.y, -1.0);
}

TEST(PointMassDynamics, ConstantAccelerationMatchesSemiImplicitEuler) {
  SystemHarness h = SystemHarness::of<PointMassDynamics>({0.1, 0.0, 10.0}, 1);
  h.component<PointMassCommand>(0).accel = {1.0, 0.0};
  h.run(10);
  // v_k = k * a * dt, x_n = sum_{k=1..n} v_k * dt = a dt^2 n (n + 1) / 2
  EXPECT_NEAR(h.component<PointMass>(0).velocity.x, 1.0, 1e-12);
  EXPECT_NEAR(h.component<PointMass>(0).position.x, 0.01 * 10 * 11 / 2, 1e-12);
  EXPECT_DOUBLE_EQ(h.component<PointMass>(0).position.y, 0.0);
}

TEST(PointMassDynamics, DampingDecaysVelocity) {
  SystemHarness h = SystemHarness::of<PointMassDynamics>({0.01, 2.0, 10.0}, 1);
  h.component<PointMass>(0).velocity = {1.0, 0.0};
  h.run(100);
  EXPECT_NEAR(h.component<PointMass>(0).velocity.x, std::pow(1 - 0.02, 100), 1e-12);
}

TEST(PointMassDynamics, WallsStopTheMass) {
  SystemHarness h = SystemHarness::of<PointMassDynamics>({0.1, 0.0, 1.0}, 1);
  h.component<PointMass>(0) = {{0.95, 0.0}, {2.0, 0.0}};
  h.run();
  EXPECT_DOUBLE_EQ(h.component<PointMass>(0).position.x, 1.0);
  EXPECT_DOUBLE_EQ(h.component<PointMass>(0).velocity.x, 0.0);
}

TEST(ReachJudge, SuccessAtRestOnTheTargetTerminates) {
  SystemHarness h = SystemHarness::of<ReachJudge>({0.05, 0.1, 200}, 3);
  h.component<ReachTarget>(0).position = {0.5, 0.5};
  h.component<PointMass>(0) = {{0.52, 0.5}, {0.01, 0.0}};  // close and slow: success
  h.component<ReachTarget>(1).position = {0.5, 0.5};
  h.component<PointMass>(1) = {{0.52, 0.5}, {0.5, 0.0}};  // close but fast: not yet
  h.component<ReachTarget>(2).position = {0.5, 0.5};      // far away
  h.run();
  EXPECT_TRUE(h.component<StepOutcome>(0).success);
  EXPECT_TRUE(h.component<StepOutcome>(0).terminated);
  EXPECT_DOUBLE_EQ(h.component<StepOutcome>(0).reward, 1.0);
  EXPECT_FALSE(h.component<StepOutcome>(1).done());
  EXPECT_FALSE(h.component<StepOutcome>(2).done());
  EXPECT_DOUBLE_EQ(h.component<StepOutcome>(2).reward, 0.0);
  EXPECT_EQ(h.component<EpisodeClock>(2).step, 1);
  EXPECT_DOUBLE_EQ(h.component<EpisodeClock>(0).episode_return, 1.0);
}

TEST(ReachJudge, TimeLimitTruncates) {
  SystemHarness h = SystemHarness::of<ReachJudge>({0.05, 0.1, 3}, 1);
  h.component<ReachTarget>(0).position = {1.0, 0.0};
  h.run(2);
  EXPECT_FALSE(h.component<StepOutcome>(0).done());
  h.run();
  EXPECT_TRUE(h.component<StepOutcome>(0).truncated);
  EXPECT_FALSE(h.component<StepOutcome>(0).terminated);
}

TEST(ReachReset, PrepareStartsEveryEntityAndRunResetsOnlyFinishedOnes) {
  SystemHarness h = SystemHarness::of<ReachReset>({0.8, 0.3}, 4, 11);
  for (Entity e = 0; e < 4; ++e) {
    const PointMass& m = h.component<PointMass>(e);
    const Vec2& goal = h.component<ReachTarget>(e).position;
    EXPECT_LE(std::abs(m.position.x), 0.8);
    EXPECT_GE(std::hypot(goal.x - m.position.x, goal.y - m.position.y), 0.3);
    EXPECT_EQ(h.component<EpisodeClock>(e).episode, 0);
  }
  const PointMass untouched = h.component<PointMass>(1);
  h.component<StepOutcome>(0).terminated = true;
  h.component<EpisodeClock>(0).step = 17;
  const PointMass before = h.component<PointMass>(0);
  h.run();
  EXPECT_NE(h.component<PointMass>(0).position.x, before.position.x);
  EXPECT_EQ(h.component<EpisodeClock>(0).episode, 1);
  EXPECT_EQ(h.component<EpisodeClock>(0).step, 0);
  EXPECT_EQ(h.component<PointMass>(1).position.x, untouched.position.x);
  EXPECT_EQ(h.component<EpisodeClock>(1).episode, 0);
}

TEST(ReachReset, RefusesAnImpossibleMinimumDistance) {
  EXPECT_THROW(ReachReset({0.1, 0.3}), std::invalid_argument);
}

std::vector<EpisodeRecord> run_demo(const std::vector<ConfigOverride>& overrides) {
  const Pipeline pipeline = load_pipeline(
      std::string(OHPRL_SOURCE_DIR) + "/pipelines/demo/reach.yaml", builtin_registry(), overrides);
  PipelineRun run(pipeline, nullptr);
  run.run(600);
  return run.world().resource<EpisodeLog>().records;
}

bool same(const std::vector<EpisodeRecord>& a, const std::vector<EpisodeRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].end_tick != b[i].end_tick || a[i].entity != b[i].entity ||
        a[i].length != b[i].length || a[i].success != b[i].success) {
      return false;
    }
  }
  return true;
}

TEST(DemoPipeline, ReachesTargetsAndRepeatsExactlyUnderEveryExecutor) {
  const auto tbb2 = run_demo({});
  const auto serial = run_demo({{"run.executor", "serial", ""}, {"run.workers", "1", ""}});
  const auto tbb1 = run_demo({{"run.workers", "1", ""}});
  ASSERT_GT(tbb2.size(), 100u);
  EXPECT_TRUE(same(tbb2, serial));
  EXPECT_TRUE(same(tbb2, tbb1));
  std::size_t successes = 0;
  for (const EpisodeRecord& r : tbb2) successes += r.success;
  EXPECT_GT(static_cast<double>(successes) / tbb2.size(), 0.9);
  EXPECT_FALSE(same(tbb2, run_demo({{"run.seed", "2", ""}})));
}

}  // namespace
}  // namespace ohprl
