// A learner iteration allocates nothing once it has run: the whole OHP-RL learner of
// pipelines/learn/ohp_learner.yaml (sampling, two critic steps, the actor's terms, both gates, the
// actor's step, the publication), 100 iterations after a warm-up, every heap allocation counted.
// On OpenBLAS nothing at all; oneDNN's sgemm takes its packing buffer from the heap on each
// product (its only entry point without primitives), so there the count may be one per product
// and no more: everything of ours still allocates nothing.
#include <gtest/gtest.h>

#include <algorithm>

#include "components/replay.h"
#include "engine/nn/gemm.h"
#include "engine/nn/gemm_backend.h"
#include "engine/pipeline/pipeline.h"
#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"
#include "tests/support/allocation_counter.h"

namespace ohprl {
namespace {

Pipeline learner(const std::string& executor, int workers) {
  return load_pipeline(std::string(OHPRL_SOURCE_DIR) + "/pipelines/learn/ohp_learner.yaml",
                       builtin_registry(),
                       {{"run.executor", executor, ""},
                        {"run.workers", std::to_string(workers), ""},
                        {"systems.learner.params.observation_size", "12", ""},
                        {"systems.learner.params.action_size", "3", ""},
                        {"systems.learner.params.hidden", "[32, 32]", ""},
                        {"systems.buffers.params.observation_size", "12", ""},
                        {"systems.buffers.params.action_size", "3", ""},
                        {"systems.buffers.params.online_capacity", "1000", ""},
                        {"systems.buffers.params.preference_capacity", "1000", ""}});
}

void fill(World& world) {
  RandomStream rng(1);
  for (int i = 0; i < 1000; ++i) {
    double s[12], n[12], a[3], w[3];
    for (double& x : s) x = rng.uniform(-1, 1);
    for (double& x : n) x = rng.uniform(-1, 1);
    for (double& x : a) x = rng.uniform(-1, 1);
    for (double& x : w) x = rng.uniform(-1, 1);
    world.resource<OnlineBuffer>().ring.push(s, a, nullptr, rng.uniform(), i % 9 == 0, n);
    world.resource<PreferenceBuffer>().ring.push(s, a, w, rng.uniform(), false, n);
  }
}

struct Counted {
  std::int64_t allocations = 0;
  std::int64_t products = 0;  // the matrix products (not matrix-vector) of those iterations
};

Counted allocations_in_100_iterations(const std::string& executor, int workers,
                                      nn::GemmBackend backend) {
  const nn::GemmBackend saved = nn::gemm_backend();
  nn::set_gemm_backend(backend);
  const Pipeline pipeline = learner(executor, workers);
  PipelineRun run(pipeline, nullptr);
  fill(run.world());
  run.run(20);  // warm-up: tapes, workspaces and batches take their sizes
  Counted counted;
  {
    testing::CountAllocations count;
    run.run(100);
    counted.allocations = count.count();
  }
  // the products of one iteration, recorded where they all run on this thread
  const Pipeline serial = learner("serial", 1);
  PipelineRun once(serial, nullptr);
  fill(once.world());
  once.run(20);
  nn::GemmRecorder recorder;
  once.run(1);
  for (const nn::GemmShape& shape : recorder.shapes()) {
    if (shape.m > 1 && shape.n > 1) counted.products += 100;
  }
  nn::set_gemm_backend(saved);
  return counted;
}

TEST(LearnerAllocations, AnIterationAllocatesNothingAfterWarmUpOnTheSerialExecutor) {
  EXPECT_EQ(allocations_in_100_iterations("serial", 1, nn::GemmBackend::openblas).allocations, 0);
}

TEST(LearnerAllocations, NorOnTwoTbbWorkers) {
  EXPECT_EQ(allocations_in_100_iterations("tbb", 2, nn::GemmBackend::openblas).allocations, 0);
}

TEST(LearnerAllocations, OnOneDnnOnlyItsPackingBuffersOnePerProductAtMost) {
  const auto backends = nn::available_gemm_backends();
  if (std::find(backends.begin(), backends.end(), nn::GemmBackend::onednn) == backends.end()) {
    GTEST_SKIP() << "this build has no oneDNN";
  }
  for (int workers : {1, 2}) {
    const Counted c = allocations_in_100_iterations(workers == 1 ? "serial" : "tbb", workers,
                                                    nn::GemmBackend::onednn);
    EXPECT_GT(c.products, 0);
    EXPECT_LE(c.allocations, c.products) << workers << " workers";
  }
}

// the counter itself counts: a test that could not fail would prove nothing
TEST(LearnerAllocations, TheCounterSeesAnAllocation) {
  testing::CountAllocations count;
  auto* p = new std::vector<double>(1000);
  const std::int64_t seen = count.count();
  delete p;
  EXPECT_GE(seen, 2);  // the vector object and its storage
}

}  // namespace
}  // namespace ohprl
