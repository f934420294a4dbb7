#include "engine/run/stop_signal.h"

#include <atomic>
#include <csignal>

namespace ohprl {
namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

extern "C" void on_stop_signal(int signal_number) {
  g_stop.store(true);
  std::signal(signal_number, SIG_DFL);  // a second Ctrl-C ends the process
}

}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

bool stop_requested() noexcept {
  return g_stop.load();
}
void request_stop() noexcept {
  g_stop.store(true);
}
void clear_stop() noexcept {
  g_stop.store(false);
}

}  // namespace ohprl
