// Signals held back while the learner computes: a signal raised inside DeferredSignals waits for
// the outermost one to end, then is handled; the faults stay deliverable; the executors hold
// signals back for update-phase systems and their chunks on every worker, and for no other.
#include "engine/core/deferred_signals.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <memory>

#include "engine/core/system.h"
#include "engine/core/system_context.h"
#include "engine/schedule/executor.h"

namespace ohprl::testing {
namespace {

std::atomic<int> handled{0};
void count_signal(int) {
  handled.fetch_add(1);
}

bool blocked_here(int signal) {
  sigset_t now;
  pthread_sigmask(SIG_BLOCK, nullptr, &now);
  return sigismember(&now, signal) == 1;
}

TEST(DeferredSignals, ASignalWaitsForTheOutermostOneAndFaultsStayDeliverable) {
  struct sigaction action {
  }, previous{};
  action.sa_handler = count_signal;
  sigemptyset(&action.sa_mask);
  ASSERT_EQ(sigaction(SIGUSR1, &action, &previous), 0);
  handled = 0;
  ASSERT_FALSE(blocked_here(SIGINT));
  {
    const DeferredSignals outer;
    {
      const DeferredSignals inner;
      pthread_kill(pthread_self(), SIGUSR1);
      EXPECT_EQ(handled.load(), 0);
    }
    EXPECT_EQ(handled.load(), 0) << "the inner one's end let the signal through";
    EXPECT_TRUE(DeferredSignals::active());
    EXPECT_TRUE(blocked_here(SIGINT));
    EXPECT_TRUE(blocked_here(SIGTERM));
    EXPECT_FALSE(blocked_here(SIGSEGV));
    EXPECT_FALSE(blocked_here(SIGABRT));
  }
  EXPECT_EQ(handled.load(), 1);  // delivered when the mask is lifted
  EXPECT_FALSE(DeferredSignals::active());
  EXPECT_FALSE(blocked_here(SIGINT));
  sigaction(SIGUSR1, &previous, nullptr);
}

// records whether signals are held back in its run and in each of 16 chunks
class Probe final : public System {
 public:
  explicit Probe(Phase phase) : phase_(phase) {}
  void declare(Declaration& d) const override { d.in_phase(phase_); }
  void run(SystemContext& context) const override {
    (DeferredSignals::active() ? held : free).fetch_add(1);
    for_each_index(context.parallel(), 16,
                   [&](std::size_t) { (DeferredSignals::active() ? held : free).fetch_add(1); });
  }
  mutable std::atomic<int> held{0}, free{0};

 private:
  Phase phase_;
};

TEST(Executors, UpdateSystemsAndTheirChunksHoldSignalsBackOnEveryWorkerAndOthersDoNot) {
  for (const auto& [kind, workers] :
       {std::pair{ExecutorKind::serial, 1}, std::pair{ExecutorKind::tbb, 2}}) {
    auto update = std::make_shared<Probe>(Phase::update);
    auto decide = std::make_shared<Probe>(Phase::decide);
    std::vector<SystemEntry> entries(2);
    entries[0].name = "decide";
    entries[0].system = decide;
    entries[1].name = "update";
    entries[1].system = update;
    for (SystemEntry& e : entries) {
      e.type = "probe";
      e.system->declare(e.declaration);
    }
    const Schedule schedule(std::move(entries));
    World world(1, 7);
    auto executor = make_executor(schedule, {kind, workers, nullptr});
    EXPECT_EQ(executor->run(world, 5), 5u);
    EXPECT_EQ(update->held.load(), 5 * 17) << to_string(kind);
    EXPECT_EQ(update->free.load(), 0) << to_string(kind);
    EXPECT_EQ(decide->held.load(), 0) << to_string(kind);
    EXPECT_EQ(decide->free.load(), 5 * 17) << to_string(kind);
    EXPECT_FALSE(DeferredSignals::active());
  }
}

}  // namespace
}  // namespace ohprl::testing
