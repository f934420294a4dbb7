// The only file that talks to libspnav (its header pulls in Xlib).
#include <spnav.h>

#include <mutex>

#include "engine/core/errors.h"
#include "systems/human/spacemouse_source.h"

namespace ohprl {
namespace {

// libspnav keeps one connection per process
class SpacenavSource final : public SpaceMouseSource {
 public:
  SpacenavSource() {
    if (spnav_open() == -1) {
      throw RuntimeError(
          "cannot reach spacenavd (the SpaceMouse daemon): install and start it "
          "(apt-get install spacenavd; systemctl start spacenavd) and plug the "
          "device in");
    }
  }
  ~SpacenavSource() override { spnav_close(); }

  SpaceMouseReading read() override {
    spnav_event event;
    while (spnav_poll_event(&event) != 0) {
      if (event.type == SPNAV_EVENT_MOTION) {
        state_.axes = {event.motion.x,  event.motion.y,  event.motion.z,
                       event.motion.rx, event.motion.ry, event.motion.rz};
      } else if (event.type == SPNAV_EVENT_BUTTON && event.button.bnum >= 0 &&
                 event.button.bnum < 32) {
        const unsigned bit = 1u << static_cast<unsigned>(event.button.bnum);
        state_.buttons = event.button.press != 0 ? (state_.buttons | bit) : (state_.buttons & ~bit);
      }
    }
    return state_;
  }

 private:
  SpaceMouseReading state_;
};

}  // namespace

std::unique_ptr<SpaceMouseSource> open_spacenav() {
  return std::make_unique<SpacenavSource>();
}

}  // namespace ohprl
