// ohprl-viewer: the window behind `--view`, in its own process. It links GLFW's GL and no other
// (MuJoCo 2.2.2 takes the first GL loader it finds in the process, and ohprl links OSMesa for
// its offscreen cameras; simulation notes), and rendering on its own core keeps the run's rate.
//   ohprl-viewer MODEL.mjb FD TITLE
// FD is its end of the socket pair (sessions/viewer_protocol.h). It draws each frame it gets,
// the unsafe region as translucent cells, and the overlay; sends the keys held; answers a
// screenshot request; and ends when the window is closed (the run then stops, as on Ctrl-C) or
// when the run hangs up.
#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>

#include <unistd.h>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "apps/viewer/viewer_window.h"
#include "sessions/viewer_protocol.h"

namespace {
// SIGTERM or Ctrl-C close the window as its close button does (tests close it this way)
void on_stop_signal(int /*signal*/) {
  ohprl::viewer::ViewerWindow::request_close();
}
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGINT, on_stop_signal);
  if (argc != 4) {
    std::fprintf(stderr, "usage: ohprl-viewer MODEL.mjb FD TITLE (started by ohprl --view)\n");
    return 2;
  }
  // Mesa's software rasteriser takes a thread per core by default; one keeps the window to one
  // core beside the run (a person's choice in the environment stays)
  ::setenv("LP_NUM_THREADS", "1", 0);
  ohprl::viewer::Channel channel(std::atoi(argv[2]));
  try {
    ohprl::viewer::ViewerWindow window(argv[1], argv[3]);
    channel.send(ohprl::viewer::MessageType::ready, {});
    channel.flush(1000);
    return window.run(channel);
  } catch (const std::exception& e) {
    channel.send(ohprl::viewer::MessageType::error, ohprl::viewer::text_payload(e.what()));
    channel.flush(1000);
    std::fprintf(stderr, "ohprl-viewer: %s\n", e.what());
    return 1;
  }
}
