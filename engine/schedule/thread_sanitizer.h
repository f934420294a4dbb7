// Happens-before edges for ThreadSanitizer where the synchronisation is inside oneTBB: Debian's
// libtbb is not instrumented, so TSan cannot see that a flow-graph node starts after its
// predecessors ended, that wait_for_all() returns after every node, or that parallel_for()
// returns after its chunks, and it reports the data handed along those edges as races. The tbb
// executor states exactly those guarantees (oneTBB documents them) with these calls, on the
// edges of the schedule's graph only, so two systems the graph lets run together are still
// checked against each other. Outside a -fsanitize=thread build they compile to nothing. The
// build defines OHPRL_THREAD_SANITIZER (the tsan preset): the executor's own file is compiled
// without instrumentation (engine/CMakeLists.txt), where the compiler's macros say nothing.
#pragma once

#if defined(OHPRL_THREAD_SANITIZER)
#elif defined(__SANITIZE_THREAD__)
#define OHPRL_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define OHPRL_THREAD_SANITIZER 1
#endif
#endif

#if defined(OHPRL_THREAD_SANITIZER)
#include <sanitizer/tsan_interface.h>
#endif

namespace ohprl {

/// What this thread did so far happens before whatever a later acquire of `tag` does.
inline void tsan_release([[maybe_unused]] const void* tag) {
#if defined(OHPRL_THREAD_SANITIZER)
  __tsan_release(const_cast<void*>(tag));
#endif
}

/// What was done before every earlier release of `tag` happens before what this thread does next.
inline void tsan_acquire([[maybe_unused]] const void* tag) {
#if defined(OHPRL_THREAD_SANITIZER)
  __tsan_acquire(const_cast<void*>(tag));
#endif
}

}  // namespace ohprl
