// What the three tasks share: finding their bodies, placing free bodies, reading contacts with
// the table, ending a step, and the expert's proportional move toward a pose.
#pragma once

#include <array>
#include <string>

#include <mujoco/mujoco.h>

#include "components/arm.h"
#include "components/episode.h"
#include "components/task.h"
#include "engine/core/declaration.h"
#include "engine/core/system_context.h"
#include "systems/sim/mujoco_scene.h"

namespace ohprl::task {

/// A body with a free joint.
struct FreeBody {
  int body = -1;
  int qpos = -1;  // address of its 7 free-joint coordinates
  int dof = -1;   // address of its 6 velocities
};

/// Finds a body by name; throws std::invalid_argument if it or its free joint is missing.
[[nodiscard]] FreeBody find_free_body(const mjModel* model, const std::string& name);
[[nodiscard]] int find_id(const mjModel* model, mjtObj type, const std::string& name);

/// Puts a free body at `position`, turned by `yaw` about the world z axis, at rest.
void place(const mjModel* model, mjData* data, const FreeBody& body,
           const std::array<double, 3>& position, double yaw);

/// Yaw (rotation about world z) of a body's frame.
[[nodiscard]] double yaw_of(const mjData* data, int body);

/// Advances the episode clock and fills the step outcome: success ends the episode with reward
/// 1, a failure event ends it with reward 0, reaching `time_limit` steps truncates it.
void end_step(bool success, TaskEvent failure, std::int64_t time_limit, StepOutcome& outcome,
              EpisodeClock& clock, TaskStatus& status);

/// Starts the next episode's clock (or the first, when `first`).
void restart_clock(EpisodeClock& clock, bool first);

/// An expert writes PolicyAction (it is the pipeline's policy), or ReferenceAction when its
/// `output` is "reference" (it guides the simulated operator), with the task's distance to go
/// when the expert can say it (ReferenceAction::task_to_go; negative: it does not), and the
/// task's plausible wrong correction when it defines one (ReferenceAction::wrong; null: none).
void declare_expert_output(Declaration& d, const std::string& output);
void store_expert_action(const SystemContext& context, const std::string& output, Entity entity,
                         const ArmAction& action, double task_to_go = -1.0,
                         const ArmAction* wrong = nullptr);

/// The expert's move: a delta toward `position` with gain `gain` (per step), keeping the
/// gripper pointing straight down with its fingers across `yaw`, and opening `gripper`.
[[nodiscard]] ArmAction move_toward(const TcpState& tcp, const std::array<double, 3>& position,
                                    double yaw, double gripper, double gain = 0.6);

}  // namespace ohprl::task
