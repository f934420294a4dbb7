// `--view`: entity 0 live in a window (apps/viewer, started as its own process), the unsafe
// region drawn, the takeover state, the episode's outcome and the rolling success and operator
// rates as text. add_frame() after each step sends the state without waiting: a window that is
// behind misses frames, the run never slows for it. The window's keys feed a keyboard_operator
// (KeyboardDevice). Closing the window asks the run to stop, as Ctrl-C does (exit 130, outputs
// and checkpoint written).
#pragma once

#include <bitset>
#include <chrono>
#include <memory>
#include <string>

#include <sys/types.h>

#include "engine/core/world.h"
#include "engine/pipeline/pipeline.h"
#include "sessions/viewer_protocol.h"
#include "systems/human/keyboard.h"

namespace ohprl::sessions {

class LiveView {
 public:
  /// Opens the window for the world's MuJoCo scene. A UsageError without DISPLAY; a RuntimeError
  /// when the viewer cannot start or open its window (its reason included). `screenshot`, when
  /// not empty, is the PNG that finish() writes of the last frame (with a .json of its state).
  LiveView(World& world, const std::string& title, std::string screenshot = "");
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  /// Entity 0's state now, and the keys and hang-up the window sent.
  void add_frame();
  /// At the end of the run: the last frame, the screenshot when one was asked for.
  void finish();

 private:
  void poll_window();
  void end_viewer() noexcept;  // hangs up and reaps the viewer (killed after 2 s)
  [[nodiscard]] viewer::Frame current_frame() const;
  void send_region();
  World& world_;
  std::string screenshot_;
  std::unique_ptr<viewer::Channel> channel_;
  pid_t pid_ = -1;
  std::shared_ptr<std::bitset<kKeyCount>> keys_;
  std::int64_t region_updates_ = -1;  // the map update last sent
  bool told_closed_ = false;
  std::uint64_t frames_sent_ = 0;
  std::chrono::steady_clock::duration frame_interval_{};
  std::chrono::steady_clock::time_point last_sent_{};
};

/// Refuses --view without DISPLAY, and --screenshot without --view, before a run writes anything.
void check_view_request(bool view, const std::string& screenshot);

/// Refuses, without --view, a pipeline whose keyboard_operator would have no window to read keys
/// from: before demonstrations are recorded or a run directory is made.
void check_keyboard_has_window(const Pipeline& pipeline, bool view);

/// A LiveView when `view` is set (nullptr otherwise); without it, a pipeline whose
/// keyboard_operator would have no keys is refused before it starts.
[[nodiscard]] std::unique_ptr<LiveView> open_live_view(bool view, World& world,
                                                       const std::string& title,
                                                       const std::string& screenshot);

}  // namespace ohprl::sessions
