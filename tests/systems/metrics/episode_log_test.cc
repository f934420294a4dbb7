#include "systems/metrics/episode_log.h"

#include <gtest/gtest.h>

#include "components/episode.h"
#include "components/operator.h"
#include "engine/testing/system_harness.h"

namespace ohprl {
namespace {

TEST(EpisodeLog, RecordsFinishedEpisodesInEntityOrder) {
  auto h = testing::SystemHarness::of<EpisodeLogger>({16}, 3);
  EXPECT_GE(h.resource<EpisodeLog>().records.capacity(), 16u);
  h.component<StepOutcome>(2) = {1.0, true, true, false};
  h.component<EpisodeClock>(2) = {4, 12, 1.0};
  h.component<StepOutcome>(0) = {0.0, false, false, true};
  h.component<EpisodeClock>(0) = {0, 200, 0.0};
  h.run();
  const auto& records = h.resource<EpisodeLog>().records;
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].entity, 0u);
  EXPECT_FALSE(records[0].success);
  EXPECT_EQ(records[0].length, 200);
  EXPECT_EQ(records[1].entity, 2u);
  EXPECT_EQ(records[1].episode, 4);
  EXPECT_TRUE(records[1].success);
  EXPECT_EQ(records[1].end_tick, 0u);
  h.component<StepOutcome>(0) = {};
  h.component<StepOutcome>(2) = {};
  h.run();
  EXPECT_EQ(records.size(), 2u);  // nothing finished: nothing added
}

TEST(EpisodeLog, CountsEachEpisodesTakeoverStepsAndSegments) {
  EpisodeLogger::Params p;
  p.interventions = true;
  auto h = testing::SystemHarness::of<EpisodeLogger>(p);
  // episode 0: takeovers at steps 1-2 and 4 (two segments), ends at step 5; episode 1: none
  const std::vector<bool> takeover = {false, true, true, false, true, false, false, false};
  for (std::size_t t = 0; t < takeover.size(); ++t) {
    Intervention& i = h.component<Intervention>(0);
    i.segment_start = takeover[t] && !i.takeover;
    i.takeover = takeover[t];
    const bool end = t == 5 || t == 7;
    h.component<StepOutcome>(0) = {0.0, false, false, end};
    h.run();
  }
  const auto& records = h.resource<EpisodeLog>().records;
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].takeover_steps, 3);
  EXPECT_EQ(records[0].takeover_segments, 2);
  EXPECT_EQ(records[1].takeover_steps, 0);
  EXPECT_EQ(records[1].takeover_segments, 0);
}

TEST(EpisodeLog, CountsTheSegmentsByTheirCause) {
  EpisodeLogger::Params p;
  p.interventions = true;
  auto h = testing::SystemHarness::of<EpisodeLogger>(p);
  using C = TakeoverCause;
  // segments: a stall (2 steps), an unsafe one, a person's (no cause), a stall; then the end
  const std::vector<C> steps = {C::stall,   C::stall,   C::unknown, C::unsafe, C::unknown,
                                C::unknown, C::unknown, C::stall,   C::unknown};
  const std::vector<bool> takeover = {true, true, false, true, false, true, false, true, false};
  for (std::size_t t = 0; t < steps.size(); ++t) {
    Intervention& i = h.component<Intervention>(0);
    i.segment_start = takeover[t] && !i.takeover;
    i.takeover = takeover[t];
    i.cause = steps[t];
    h.component<StepOutcome>(0) = {0.0, false, false, t + 1 == steps.size()};
    h.run();
  }
  const EpisodeRecord& r = h.resource<EpisodeLog>().records.at(0);
  EXPECT_EQ(r.takeover_segments, 4);
  EXPECT_EQ(r.takeovers_stall, 2);
  EXPECT_EQ(r.takeovers_unsafe, 1);
  EXPECT_EQ(r.takeovers_imminent, 0);
}

}  // namespace
}  // namespace ohprl
