#include "bridge/robot_session.h"

#include <stdexcept>

namespace ohprl::bridge {

void check_server(const RobotDescription& server, const BridgeNeeds& needs,
                  const std::string& endpoint) {
  const std::string who = "robot server " + endpoint + " (" + server.name + ")";
  for (const CameraInfo& wanted : needs.cameras) {
    const CameraInfo* found = nullptr;
    for (const CameraInfo& c : server.cameras) {
      if (c.name == wanted.name) found = &c;
    }
    if (found == nullptr) {
      std::string names;
      for (const CameraInfo& c : server.cameras) names += (names.empty() ? "" : ", ") + c.name;
      throw std::invalid_argument(who + " has no camera '" + wanted.name +
                                  "' (it has: " + (names.empty() ? "none" : names) + ")");
    }
    if (found->encoding != wanted.encoding || found->width != wanted.width ||
        found->height != wanted.height) {
      throw std::invalid_argument(who + ": camera '" + wanted.name + "' is " +
                                  std::to_string(found->width) + "x" +
                                  std::to_string(found->height) + " " + found->encoding +
                                  ", the pipeline reads " + std::to_string(wanted.width) + "x" +
                                  std::to_string(wanted.height) + " " + wanted.encoding);
    }
  }
  if (needs.sim_state && !server.sim_state) {
    throw std::invalid_argument(
        who + " is a real robot and cannot report its objects' poses, which " +
        (needs.sim_state_reader.empty() ? std::string("the pipeline")
                                        : "'" + needs.sim_state_reader + "'") +
        " reads: judge success with a reward classifier instead (the reward_classifier system, "
        "trained by `ohprl reward-classifier` on labels from `ohprl record-rewards`)");
  }
}

}  // namespace ohprl::bridge
