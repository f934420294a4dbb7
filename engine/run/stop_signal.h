// Ctrl-C and SIGTERM ask a run to stop at the next tick boundary, so outputs are written whole.
// A second signal gets the default action (the process ends at once).
#pragma once

namespace ohprl {

/// Installs the SIGINT and SIGTERM handlers. Idempotent.
void install_stop_handlers();
/// Whether a stop was asked for since the handlers were installed (or since clear_stop()).
[[nodiscard]] bool stop_requested() noexcept;
/// Asks for a stop, as the signal would (tests, or a system that wants the run to end).
void request_stop() noexcept;
void clear_stop() noexcept;

}  // namespace ohprl
