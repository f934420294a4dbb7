// What a client checks of a robot server before it drives it: the server's hello reply against
// what the pipeline needs (its cameras, and the sim-only object poses its judge or expert read),
// refused with what is missing and the way out.
#pragma once

#include <string>
#include <vector>

#include "bridge/robot_protocol.h"

namespace ohprl::bridge {

/// What a pipeline needs of the robot behind the bridge.
struct BridgeNeeds {
  std::vector<CameraInfo> cameras;  // by name, encoding and size
  bool sim_state = false;           // a judge or expert that reads the objects' poses
  std::string sim_state_reader;     // which system, for the error ("press_bell_judge")
};

/// Throws std::invalid_argument saying what the server at `endpoint` lacks: a camera (or one of
/// another encoding or size), or the sim-only object poses, naming the reward classifier as the
/// way to judge success on a robot that cannot report them.
void check_server(const RobotDescription& server, const BridgeNeeds& needs,
                  const std::string& endpoint);

}  // namespace ohprl::bridge
