#include "engine/schedule/tbb_executor.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include <optional>

#include "engine/core/deferred_signals.h"
#include "engine/schedule/thread_sanitizer.h"

namespace ohprl {

namespace flow = oneapi::tbb::flow;

TbbExecutor::TbbExecutor(const Schedule& schedule, int workers, Profiler* profiler,
                         Timeline timeline)
    : schedule_(schedule),
      workers_(workers < 1 ? 1 : workers),
      profiler_(profiler),
      timeline_(timeline),
      arena_(workers_) {
  // a graph attaches to the arena it is constructed in
  arena_.execute([this] {
    graph_ = std::make_unique<flow::graph>();
    start_ = std::make_unique<flow::broadcast_node<Message>>(*graph_);
    nodes_.reserve(schedule_.size());
    for (std::size_t i = 0; i < schedule_.size(); ++i) {
      nodes_.push_back(std::make_unique<flow::continue_node<Message>>(
          *graph_, [this, i](const Message&) { run_node(i); }));
    }
    for (std::size_t i = 0; i < schedule_.size(); ++i) {
      if (schedule_.predecessors(i).empty()) flow::make_edge(*start_, *nodes_[i]);
      for (std::size_t next : schedule_.successors(i)) flow::make_edge(*nodes_[i], *nodes_[next]);
    }
  });
}

TbbExecutor::~TbbExecutor() {
  arena_.execute([this] {
    graph_->wait_for_all();
    nodes_.clear();
    start_.reset();
    graph_.reset();
  });
}

void TbbExecutor::run_node(std::size_t i) {
  // the graph's edges, for ThreadSanitizer: the tick's start, then each predecessor's end
  tsan_acquire(start_.get());
  for (std::size_t p : schedule_.predecessors(i)) tsan_acquire(nodes_[p].get());
  if (!failed_.load(std::memory_order_relaxed)) {  // a failed tick runs nothing more
    const int worker = oneapi::tbb::this_task_arena::current_thread_index();
    try {
      run_system(schedule_, i, *world_, tick_, worker, workers_ > 1 ? this : nullptr, profiler_);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
      failed_.store(true);
    }
  }
  tsan_release(nodes_[i].get());
  tsan_release(graph_.get());  // wait_for_all() returns after this
}

std::uint64_t TbbExecutor::run(World& world, std::uint64_t ticks, FunctionRef<bool()> keep_going) {
  world_ = &world;
  failed_.store(false);
  error_ = nullptr;
  std::uint64_t done = 0;
  arena_.execute([&] {
    while (done < ticks) {
      tick_ = world.tick(timeline_);
      const std::uint64_t start = profiler_ ? profiler_->clock().now_ns() : 0;
      tsan_release(start_.get());
      start_->try_put(Message());
      graph_->wait_for_all();
      tsan_acquire(graph_.get());
      if (failed_.load()) return;
      if (profiler_) profiler_->record_tick(start, profiler_->clock().now_ns());
      world.advance_tick(timeline_);
      ++done;
      if (!keep_going()) return;
    }
  });
  if (error_) std::rethrow_exception(error_);
  return done;
}

void TbbExecutor::run(std::size_t n, std::size_t grain,
                      FunctionRef<void(std::size_t, std::size_t)> chunk) const {
  // isolated: while this system waits for its chunks, its thread must not pick up another
  // system's node and run it nested (that would blur both timings and delay this system)
  // for ThreadSanitizer: the caller's writes before the chunks, the chunks' before the return
  const char begun = 0, ended = 0;
  tsan_release(&begun);
  // a chunk of a system that holds signals back holds them back on its worker too
  const bool deferred = DeferredSignals::active();
  oneapi::tbb::this_task_arena::isolate([&] {
    oneapi::tbb::parallel_for(oneapi::tbb::blocked_range<std::size_t>(0, n, grain),
                              [&](const oneapi::tbb::blocked_range<std::size_t>& range) {
                                tsan_acquire(&begun);
                                std::optional<DeferredSignals> held;
                                if (deferred) held.emplace();
                                chunk(range.begin(), range.end());
                                tsan_release(&ended);
                              });
  });
  tsan_acquire(&ended);
}

}  // namespace ohprl
