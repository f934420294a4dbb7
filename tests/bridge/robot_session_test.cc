// A client's check of a robot server against a pipeline's needs: a missing camera, a camera of
// another size or encoding, and sim-only object poses from a real robot are each refused with
// what is missing; a server that has everything passes.
#include "bridge/robot_session.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace ohprl::bridge {
namespace {

std::string refusal(const RobotDescription& server, const BridgeNeeds& needs) {
  try {
    check_server(server, needs, "tcp://127.0.0.1:5600");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RobotSession, AServerMustHaveTheCamerasAndTheStateThePipelineReads) {
  RobotDescription franka;
  franka.name = "franka-fr3";
  franka.cameras = {{"wrist", "rgb8", 64, 64}, {"front_depth", "depth16", 64, 64}};
  BridgeNeeds needs;
  needs.cameras = {{"wrist", "rgb8", 64, 64}};
  EXPECT_EQ(refusal(franka, needs), "");
  needs.cameras.push_back({"side", "rgb8", 64, 64});
  EXPECT_NE(refusal(franka, needs).find("no camera 'side' (it has: wrist, front_depth)"),
            std::string::npos)
      << refusal(franka, needs);
  needs.cameras = {{"front_depth", "depth16", 128, 128}};
  EXPECT_NE(refusal(franka, needs).find("is 64x64 depth16, the pipeline reads 128x128 depth16"),
            std::string::npos);
  needs.cameras.clear();
  needs.sim_state = true;
  needs.sim_state_reader = "press_bell_judge";
  const std::string real = refusal(franka, needs);
  EXPECT_NE(real.find("'press_bell_judge' reads"), std::string::npos) << real;
  EXPECT_NE(real.find("reward_classifier"), std::string::npos) << real;
  franka.sim_state = true;  // a simulator behind the same protocol
  EXPECT_EQ(refusal(franka, needs), "");
}

}  // namespace
}  // namespace ohprl::bridge
