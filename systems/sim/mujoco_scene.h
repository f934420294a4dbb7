// Loading MuJoCo scenes and the facts the systems need about them. MuJoCo 2.2.2's default error
// handler waits for Enter and writes MUJOCO_LOG.TXT; install_mujoco_handlers() replaces it with
// one that throws, and prints warnings to stderr instead of logging to a file. Everything here
// that calls into MuJoCo installs them first.
#pragma once

#include <array>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "components/arm.h"
#include "components/sim.h"
#include "engine/core/errors.h"

namespace ohprl {

/// A MuJoCo error (mju_error) turned into an exception.
class MujocoError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

/// Idempotent and thread-safe. The handlers are process-wide: load scenes before stepping starts
/// (MuJoCo's compiler swaps the error handler while it runs).
void install_mujoco_handlers();

/// The assets directory: $OHPRL_ASSETS when set, else the source tree's assets/.
[[nodiscard]] std::string assets_directory();
/// `path` itself when absolute, else under assets_directory(). Throws std::invalid_argument,
/// saying where it looked, when there is no such file.
[[nodiscard]] std::string resolve_asset(const std::string& path);

/// Loads and compiles a scene. Throws std::invalid_argument with MuJoCo's message.
[[nodiscard]] std::shared_ptr<mjModel> load_scene(const std::string& resolved_path);
/// The same from XML text, written to a temporary file in `directory` (MuJoCo 2.2.2 resolves
/// includes, even absolute ones, relative to the model file's directory).
[[nodiscard]] std::shared_ptr<mjModel> load_scene_text(const std::string& xml,
                                                       const std::string& directory);

/// Finds the arm by its names (joint1..7, finger_joint1/2, actuator1..7, gripper, tcp, flange,
/// flange_force, flange_torque). Throws std::invalid_argument naming what is missing.
[[nodiscard]] RobotIndex index_robot(const mjModel* model);

/// Whether a body belongs to the arm: its top-level body is the arm's root (link0).
[[nodiscard]] inline bool is_arm_body(const mjModel* model, int body, int arm_root) {
  return model->body_rootid[body] == arm_root;
}

/// The total normal force between the arm and one geom (the table) in the current contacts, N.
[[nodiscard]] double arm_contact_force(const mjModel* model, const mjData* data, int geom,
                                       int arm_root);

/// A fresh mjData with the arm at home, the gripper open and mj_forward done.
[[nodiscard]] MjDataPtr make_data_at_home(const mjModel* model, const RobotIndex& robot);
/// Resets an existing mjData to the same state.
void reset_to_home(const mjModel* model, const RobotIndex& robot, mjData* data);

}  // namespace ohprl
