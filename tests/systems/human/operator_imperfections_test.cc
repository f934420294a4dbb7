// The simulated operator's imperfections, each alone on synthetic components: what each knob
// does, exactly where it is exact (gain, lag, patience, lateness, the wrong strategy's move) and
// by its statistics over many draws where it is random (reaction times, misses, noise,
// wrong-strategy and unneeded-takeover rates). The scene is loaded only for its control period
// (the knobs in seconds read it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "components/operator.h"
#include "components/safety.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "engine/testing/system_harness.h"
#include "systems/human/simulated_operator.h"
#include "systems/register_builtin.h"
#include "tests/systems/tasks/scene_fixture.h"

namespace ohprl::testing {
namespace {

// the operator alone; `clock`: with a scene, for the knobs in seconds (control_dt 0.1 s)
struct Operator {
  std::unique_ptr<SystemHarness> h;
  explicit Operator(SimulatedOperator::Params p, bool clock = false) {
    h = std::make_unique<SystemHarness>(
        std::make_shared<const SimulatedOperator>(p), 1, 11, "operator",
        clock ? with_scene("tasks/press_bell.xml") : std::function<void(World&)>{});
  }
  // one step of the episode under way (or the first of a new one), the arm unsafe or not
  const OperatorAction& step(bool unsafe, bool new_episode = false) {
    h->component<SafetyStatus>(0).unsafe = unsafe;
    EpisodeClock& clock = h->component<EpisodeClock>(0);
    clock.step = new_episode ? 0 : clock.step + 1;
    h->run();
    return h->component<OperatorAction>(0);
  }
  ReferenceAction& reference() { return h->component<ReferenceAction>(0); }
};

// exact moves: no noise, bias or rounding
SimulatedOperator::Params exact() {
  SimulatedOperator::Params p;
  p.stall_steps = 0;
  p.reaction_delay = 0;
  p.min_segment = 1;
  p.max_segment = 1;
  p.noise = 0.0;
  p.bias = {0.0, 0.0, 0.0};
  p.quantum = 0.0;
  return p;
}

// steps from one step of trouble to the takeover it gives, over `trials` troubles; -1 where none
// came within 60 steps (missed)
std::vector<int> delays(Operator& o, int trials) {
  std::vector<int> out;
  for (int i = 0; i < trials; ++i) {
    int d = -1;
    if (o.step(true).takeover) d = 0;
    for (int t = 1; t < 60 && d < 0; ++t) {
      if (o.step(false).takeover) d = t;
    }
    out.push_back(d);
    while (o.step(false).takeover) {
    }
  }
  return out;
}

TEST(OperatorImperfections, ReactionTimesAreLogNormalWithTheirMedianAndLogSd) {
  SimulatedOperator::Params p = exact();
  p.reaction_median_s = 0.8;
  p.reaction_log_sd = 0.35;
  Operator o(p, true);
  const std::vector<int> d = delays(o, 600);
  std::vector<double> logs;
  for (int steps : d) {
    ASSERT_GE(steps, 0);
    logs.push_back(std::log(std::max(steps, 1) * 0.1));
  }
  std::vector<int> sorted = d;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_NEAR(sorted[sorted.size() / 2], 8, 1);  // 0.8 s at 10 Hz
  double mean = 0, var = 0;
  for (double l : logs) mean += l / static_cast<double>(logs.size());
  for (double l : logs) var += (l - mean) * (l - mean) / static_cast<double>(logs.size() - 1);
  EXPECT_NEAR(mean, std::log(0.8), 0.05);
  EXPECT_NEAR(std::sqrt(var), 0.35, 0.05);  // rounding to steps adds a little
  // the fixed delay without it: every reaction the same
  SimulatedOperator::Params fixed = exact();
  fixed.reaction_delay = 3;
  Operator f(fixed);
  for (int steps : delays(f, 20)) EXPECT_EQ(steps, 3);
}

TEST(OperatorImperfections, TroubleIsMissedAtItsRateAndMoreOftenAsTheSessionGoesOn) {
  SimulatedOperator::Params p = exact();
  p.miss_prob = 0.3;
  Operator o(p);
  const std::vector<int> d = delays(o, 800);
  const double missed =
      static_cast<double>(std::count(d.begin(), d.end(), -1)) / static_cast<double>(d.size());
  EXPECT_NEAR(missed, 0.3, 0.05);
  // fatigue: +360 an hour at 0.1 s a tick is +0.01 a tick: at the start of a session nothing is
  // missed (p = 0 at tick 0), after 100 ticks everything is
  SimulatedOperator::Params tired = exact();
  tired.fatigue_per_hour = 360.0;
  Operator fresh(tired, true);
  EXPECT_TRUE(fresh.step(true).takeover);  // tick 0: p = 0
  Operator t(tired, true);
  while (t.h->world().tick() < 110) t.step(false);
  for (int steps : delays(t, 10)) EXPECT_EQ(steps, -1);
}

// the arm stands still where the expert would move; returns the first takeover's step
int stall_takeover(int patience, bool unsafe_at_5 = false) {
  SimulatedOperator::Params p = exact();
  p.stall_steps = 3;
  p.patience_steps = patience;
  Operator o(p);
  o.reference().action.delta_position = {0.03, 0.0, 0.0};
  for (int t = 0; t < 40; ++t) {
    if (o.step(unsafe_at_5 && t == 5, t == 0).takeover) return t;
  }
  return -1;
}

TEST(OperatorImperfections, PatienceToleratesAStallLongerButNotDanger) {
  EXPECT_EQ(stall_takeover(0), 3);
  EXPECT_EQ(stall_takeover(4), 7);
  EXPECT_EQ(stall_takeover(20, true), 5);  // unsafe: taken over at once
}

TEST(OperatorImperfections, TheCorrectionGainScalesTheExpertsMove) {
  for (double gain : {0.5, 1.0, 1.7}) {
    SimulatedOperator::Params p = exact();
    p.correction_gain = gain;
    Operator o(p);
    o.reference().action.delta_position = {0.02, -0.01, 0.03};
    const OperatorAction& a = o.step(true);
    ASSERT_TRUE(a.takeover);
    EXPECT_DOUBLE_EQ(a.action.delta_position[0], gain * 0.02);
    EXPECT_DOUBLE_EQ(a.action.delta_position[1], gain * -0.01);
    EXPECT_DOUBLE_EQ(a.action.delta_position[2], gain * 0.03);
  }
}

TEST(OperatorImperfections, ProportionalNoiseGrowsWithTheMove) {
  for (double length : {0.01, 0.04}) {
    SimulatedOperator::Params p = exact();
    p.noise_cv = 0.5;
    Operator o(p);
    o.reference().action.delta_position = {length, 0.0, 0.0};
    double sum = 0, squares = 0;
    const int n = 3000;
    for (int i = 0; i < n; ++i) {
      const OperatorAction& a = o.step(true);
      ASSERT_TRUE(a.takeover);
      const double e = a.action.delta_position[1];  // the expert's is 0 across
      sum += e;
      squares += e * e;
    }
    const double sd = std::sqrt(squares / n - (sum / n) * (sum / n));
    EXPECT_NEAR(sd, 0.5 * length, 0.05 * 0.5 * length) << length;
    EXPECT_NEAR(sum / n, 0.0, 4 * 0.5 * length / std::sqrt(n));
  }
}

TEST(OperatorImperfections, ThePerceptionLagCorrectsWhereTheArmWasStepsAgo) {
  SimulatedOperator::Params p = exact();
  p.perception_lag = 2;
  p.max_segment = 50;
  p.min_segment = 50;
  Operator o(p);
  std::vector<double> given;
  for (int t = 0; t < 8; ++t) {
    o.reference().action.delta_position = {0.001 * t, 0.0, 0.0};
    given.push_back(o.step(true, t == 0).action.delta_position[0]);
  }
  // the first steps of an episode recall its first; after that, two steps back
  const std::vector<double> expected = {0.0, 0.0, 0.0, 0.001, 0.002, 0.003, 0.004, 0.005};
  for (std::size_t i = 0; i < given.size(); ++i) EXPECT_DOUBLE_EQ(given[i], expected[i]) << i;
}

TEST(OperatorImperfections, AWrongStrategySegmentFollowsTheTasksWrongMoveAtItsRate) {
  SimulatedOperator::Params p = exact();
  p.wrong_prob = 0.4;
  p.min_segment = 3;
  p.max_segment = 3;
  Operator o(p);
  o.reference().action.delta_position = {0.02, 0.0, 0.0};
  o.reference().wrong.delta_position = {0.0, -0.02, 0.0};
  o.reference().has_wrong = true;
  int segments = 0, wrong = 0;
  for (int i = 0; i < 600; ++i) {
    const OperatorAction& first = o.step(true);
    ASSERT_TRUE(first.takeover);
    ASSERT_TRUE(first.segment_start);
    const TakeoverKind kind = first.kind;
    ++segments;
    wrong += kind == TakeoverKind::wrong ? 1 : 0;
    // every step of the segment is of its kind and gives its move
    for (int s = 0; s < 3; ++s) {
      const OperatorAction& a = s == 0 ? first : o.step(false);
      ASSERT_TRUE(a.takeover);
      EXPECT_EQ(a.kind, kind);
      EXPECT_DOUBLE_EQ(a.action.delta_position[kind == TakeoverKind::wrong ? 1 : 0],
                       kind == TakeoverKind::wrong ? -0.02 : 0.02);
    }
    ASSERT_FALSE(o.step(false).takeover);
  }
  EXPECT_NEAR(static_cast<double>(wrong) / segments, 0.4, 0.06);
  // a guide without one: a clear error on the first step, not a silent clean correction (nor
  // one minutes into a training)
  o.reference().has_wrong = false;
  try {
    o.step(false);
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("defines no wrong strategy"), std::string::npos)
        << e.what();
  }
}

TEST(OperatorImperfections, UnneededTakeoversComeWhileNothingIsWrongAtTheirRate) {
  SimulatedOperator::Params p = exact();
  p.unneeded_prob = 0.3;
  p.unneeded_within = 10;
  p.min_segment = 2;
  p.max_segment = 2;
  Operator o(p);
  int episodes_with = 0;
  const int episodes = 500;
  for (int e = 0; e < episodes; ++e) {
    int takeovers = 0;
    for (int t = 0; t < 15; ++t) {
      const OperatorAction& a = o.step(false, t == 0);
      if (a.takeover && a.segment_start) {
        EXPECT_EQ(a.kind, TakeoverKind::unneeded);
        EXPECT_GE(t, 1);
        EXPECT_LE(t, 10);
        ++takeovers;
      }
    }
    EXPECT_LE(takeovers, 1);
    episodes_with += takeovers;
  }
  EXPECT_NEAR(static_cast<double>(episodes_with) / episodes, 0.3, 0.06);
}

TEST(OperatorImperfections, ASegmentBegunLongAfterItsTroubleIsLate) {
  for (const auto& [delay, kind] :
       {std::pair{5, TakeoverKind::clean}, std::pair{12, TakeoverKind::late}}) {
    SimulatedOperator::Params p = exact();
    p.reaction_delay = delay;
    p.late_after_s = 1.0;
    Operator o(p, true);
    int t = 0;
    const OperatorAction* a = &o.step(true);
    while (!a->takeover && t < 30) {
      a = &o.step(false);
      ++t;
    }
    ASSERT_TRUE(a->takeover);
    EXPECT_EQ(t, delay);
    EXPECT_EQ(a->kind, kind) << delay;
  }
}

TEST(OperatorImperfections, DrivingAloneItTakesEveryStepInSegmentsOfTheLongest) {
  SimulatedOperator::Params p = exact();
  p.drive = true;
  p.max_segment = 4;
  Operator o(p);
  o.reference().action.delta_position = {0.01, 0.0, 0.0};
  for (int t = 0; t < 12; ++t) {
    const OperatorAction& a = o.step(false, t == 0);
    EXPECT_TRUE(a.takeover) << t;
    EXPECT_EQ(a.segment_start, t % 4 == 0) << t;
    EXPECT_DOUBLE_EQ(a.action.delta_position[0], 0.01);
  }
}

// Press Bell's wrong strategy, the operator driving alone: the right one rings the bell, the
// wrong one (the near rim) does not
double operator_alone_success(const std::string& task, double wrong_prob, int episodes) {
  const Pipeline p = load_pipeline(
      std::string(OHPRL_SOURCE_DIR) + "/pipelines/" + task + ".yaml", builtin_registry(),
      {parse_override("systems.operator.params.wrong_prob=" + std::to_string(wrong_prob)),
       parse_override("run.episodes=" + std::to_string(episodes)), parse_override("run.seed=3")},
      "operator_alone");
  PipelineRun run(p, nullptr);
  run.run(5000);
  const EpisodeLog& log = run.world().resource<EpisodeLog>();
  int successes = 0;
  for (const EpisodeRecord& r : log.records) successes += r.success ? 1 : 0;
  EXPECT_EQ(log.records.size(), static_cast<std::size_t>(episodes));
  return static_cast<double>(successes) / static_cast<double>(log.records.size());
}

TEST(OperatorImperfections, PressBellsWrongStrategyFailsWhereTheRightOneSucceeds) {
  EXPECT_GE(operator_alone_success("press_bell", 0.0, 8), 0.99);
  EXPECT_LE(operator_alone_success("press_bell", 1.0, 8), 0.25);
}

TEST(OperatorImperfections, TheKnobsThatShapeTrajectoryCorrectionsAreRefusedInSafeRegionMode) {
  SimulatedOperator::Params p;
  p.mode = "safe_region";
  p.wrong_prob = 0.5;
  EXPECT_THROW(SimulatedOperator{p}, std::invalid_argument);
}

}  // namespace
}  // namespace ohprl::testing
