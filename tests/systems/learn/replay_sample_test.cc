// replay_sample alone: nothing drawn (and the updates told so) until start_after transitions,
// then full batches split online:preference.
#include "systems/learn/replay_sample.h"

#include <gtest/gtest.h>

#include "components/replay.h"
#include "engine/testing/system_harness.h"

namespace ohprl::testing {
namespace {

TEST(ReplaySample, WaitsForStartAfterTransitionsThenDrawsSplitBatches) {
  ReplaySample::Params p;
  p.batch_size = 8;
  p.batches = 2;
  p.start_after = 6;
  SystemHarness h(std::make_shared<const ReplaySample>(p), 0, 0, "sample", [](World& w) {
    w.emplace_resource<OnlineBuffer>(32, 2, 7);
    w.emplace_resource<PreferenceBuffer>(32, 2, 7);
  });
  const double s[2] = {1, 2}, a[7] = {0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 3; ++i) h.resource<OnlineBuffer>().ring.push(s, a, nullptr, 0.0, false, s);
  for (int i = 0; i < 2; ++i) h.resource<PreferenceBuffer>().ring.push(s, a, a, 1.0, false, s);
  h.run();
  EXPECT_TRUE(h.resource<LearnerBatch>().batches.empty());  // 5 < 6: the updates skip
  h.resource<PreferenceBuffer>().ring.push(s, a, a, 1.0, false, s);
  h.run();
  const LearnerBatch& b = h.resource<LearnerBatch>();
  ASSERT_EQ(b.batches.size(), 2u);
  EXPECT_EQ(b.online, 4);
  EXPECT_EQ(b.preference, 4);
  EXPECT_EQ(b.batches[0].reward.leftCols(4).sum(), 0.0f);   // online rewards
  EXPECT_EQ(b.batches[0].reward.rightCols(4).sum(), 4.0f);  // preference rewards
}

TEST(ReplaySample, AUniformMixDrawsEachBufferInProportionToItsSize) {
  ReplaySample::Params p;
  p.batch_size = 20;
  p.batches = 1;
  p.mix = "uniform";
  SystemHarness h(std::make_shared<const ReplaySample>(p), 0, 0, "sample", [](World& w) {
    w.emplace_resource<OnlineBuffer>(64, 2, 7);
    w.emplace_resource<PreferenceBuffer>(64, 2, 7);
  });
  const double s[2] = {1, 2}, a[7] = {0, 0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 30; ++i) h.resource<OnlineBuffer>().ring.push(s, a, nullptr, 0.0, false, s);
  for (int i = 0; i < 10; ++i) h.resource<PreferenceBuffer>().ring.push(s, a, a, 1.0, false, s);
  h.run();
  EXPECT_EQ(h.resource<LearnerBatch>().online, 15);  // 30 of 40 rows: 3/4 of 20
  EXPECT_EQ(h.resource<LearnerBatch>().preference, 5);
  for (int i = 0; i < 30; ++i) h.resource<PreferenceBuffer>().ring.push(s, a, a, 1.0, false, s);
  h.run();
  EXPECT_EQ(h.resource<LearnerBatch>().online, 9);  // 30 of 70: 8.57, rounded
  EXPECT_EQ(h.resource<LearnerBatch>().batches[0].reward.sum(), 11.0f);
}

}  // namespace
}  // namespace ohprl::testing
