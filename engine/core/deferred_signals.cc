#include "engine/core/deferred_signals.h"

#include <pthread.h>
#include <signal.h>

#include <initializer_list>

namespace ohprl {
namespace {

thread_local int depth = 0;
thread_local sigset_t before;

const sigset_t& asynchronous() {
  static const sigset_t set = [] {
    sigset_t s;
    sigfillset(&s);
    for (int fault : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGABRT}) sigdelset(&s, fault);
    return s;
  }();
  return set;
}

}  // namespace

DeferredSignals::DeferredSignals() noexcept {
  if (depth++ == 0) pthread_sigmask(SIG_BLOCK, &asynchronous(), &before);
}

DeferredSignals::~DeferredSignals() {
  if (--depth == 0) pthread_sigmask(SIG_SETMASK, &before, nullptr);
}

bool DeferredSignals::active() noexcept {
  return depth > 0;
}

}  // namespace ohprl
