#include "systems/register_builtin.h"

#include <cstdlib>
#include <string>

#include "systems/arbiter/intervention_arbiter.h"
#include "systems/buffers/transition_recorder.h"
#include "systems/control/cartesian_impedance.h"
#include "systems/demo/pd_policy.h"
#include "systems/demo/point_mass_dynamics.h"
#include "systems/demo/reach_judge.h"
#include "systems/demo/reach_observe.h"
#include "systems/demo/reach_reset.h"
#include "systems/human/gamepad_operator.h"
#include "systems/human/keyboard_operator.h"
#include "systems/human/novice_reference.h"
#include "systems/human/simulated_operator.h"
#include "systems/human/spacemouse_operator.h"
#include "systems/learn/actor_step.h"
#include "systems/learn/base_rl_update.h"
#include "systems/learn/bc_actor_update.h"
#include "systems/learn/cost_actor_update.h"
#include "systems/learn/cost_critic_update.h"
#include "systems/learn/demonstration_recorder.h"
#include "systems/learn/gate_guided_actor_update.h"
#include "systems/learn/imitation_update.h"
#include "systems/learn/lagrangian_actor_update.h"
#include "systems/learn/learned_policy.h"
#include "systems/learn/learner_log.h"
#include "systems/learn/learner_setup.h"
#include "systems/learn/multiplier_update.h"
#include "systems/learn/online_gate_update.h"
#include "systems/learn/policy_publish.h"
#include "systems/learn/preference_gate_update.h"
#include "systems/learn/replay_buffers.h"
#include "systems/learn/replay_sample.h"
#include "systems/learn/target_actor_update.h"
#include "systems/metrics/episode_log.h"
#include "systems/reward/reward_classifier.h"
#include "systems/reward/reward_features.h"
#include "systems/reward/reward_label_recorder.h"
#include "systems/safety/depth_camera.h"
#include "systems/safety/ray_scene_update.h"
#include "systems/safety/unsafe_check.h"
#include "systems/safety/workspace_map.h"
#include "systems/sensors/arm_sensors.h"
#include "systems/sensors/body_state_sensor.h"
#include "systems/sensors/observation_builder.h"
#include "systems/sensors/rgb_camera.h"
#include "systems/sim/mujoco_physics.h"
#include "systems/tasks/task.h"
#include "systems/vision/encoder_frame_recorder.h"
#include "systems/vision/image_encoder.h"

namespace ohprl {

namespace {

// pipelines/ of the source tree, or $OHPRL_PIPELINES when set
std::string pipelines_directory() {
  if (const char* env = std::getenv("OHPRL_PIPELINES"); env != nullptr && *env != '\0') return env;
  return OHPRL_PIPELINES_DIR;
}

}  // namespace

void register_builtin_systems(SystemRegistry& registry) {
  registry.set_methods_directory(pipelines_directory() + "/methods");
  registry.set_operators_directory(pipelines_directory() + "/operators");
  // point-mass reaching demo
  registry.add<ReachObserve>("reach_observe", "target offset and velocity of a point mass");
  registry.add<PdPolicy>("pd_policy", "PD controller toward the target, with exploration noise");
  registry.add<PointMassDynamics>("point_mass_dynamics", "2-D point mass in a walled arena");
  registry.add<ReachJudge>("reach_judge", "sparse success at rest on the target; time limit");
  registry.add<ReachReset>("reach_reset", "new start and target for finished episodes");
  // simulation, control and sensing of the arm
  registry.add<MujocoPhysics>("mujoco_physics", "MuJoCo substeps with the impedance law");
  registry.add<CartesianImpedance>("cartesian_impedance", "6-D delta pose to impedance target");
  registry.add<JointStateSensor>("joint_state_sensor", "joint angles, velocities, torques");
  registry.add<TcpSensor>("tcp_sensor", "TCP pose and twist, world frame");
  registry.add<FlangeWrenchSensor>("flange_wrench_sensor", "force and torque at the flange");
  registry.add<GripperSensor>("gripper_sensor", "finger distance and opening command");
  registry.add<BodyStateSensor>("body_state_sensor", "pose and twist of the task's objects");
  registry.add<ObservationBuilder>("observation_builder", "named features into one vector");
  registry.add<InterventionArbiter>("intervention_arbiter", "executed action within hard limits");
  registry.add<TransitionRecorder>("transition_recorder",
                                   "steps into D_online, takeovers into D_p");
  registry.add<LearnedPolicy>("learned_policy", "the learner's published actor as the policy");
  registry.add<NoviceReference>("novice_reference",
                                "a checkpoint's actor as the simulated operator's guide");
  registry.add<SimulatedOperator>("simulated_operator", "an imperfect person who takes over");
  registry.add<SpaceMouseOperator>("spacemouse_operator", "a person at a SpaceMouse takes over");
  registry.add<RgbCamera>("rgb_camera", "images of the scene's cameras (OSMesa, OpenCV)");
  registry.add<ImageEncoder>("image_encoder",
                             "camera images to features through a frozen encoder (own or ONNX)");
  registry.add<EncoderFrameRecorder>("encoder_frame_recorder",
                                     "each step's images and observation, for encoder training");
  registry.add<KeyboardOperator>("keyboard_operator",
                                 "a person at the viewer window's keyboard takes over");
  registry.add<GamepadOperator>("gamepad_operator", "a person with a gamepad (evdev) takes over");
  registry.add<RaySceneUpdate>("ray_scene", "Embree scene of the MuJoCo geoms, posed every tick");
  registry.add<DepthCamera>("depth_camera", "depth images by ray packets, as point clouds");
  registry.add<WorkspaceMapUpdate>("workspace_map", "OctoMap occupancy and the unsafe region");
  registry.add<UnsafeCheck>("unsafe_check",
                            "the proposed motion's sweep against the unsafe region");
  // tasks: each folder of systems/tasks registers its own judge, reset and expert
  for (const auto& task : builtin_tasks()) {
    task->register_systems(registry);
    registry.add_task(task->name(), task->description());
  }
  // learner
  registry.add<LearnerSetup>("learner_setup", "actor, critic ensemble, gate, optimisers");
  registry.add<ReplayBuffers>("replay_buffers", "D_online and D_p, D_p prefilled from demos");
  registry.add<ReplaySample>("replay_sample", "seeded 1:1 mini-batches from both buffers");
  registry.add<BaseRlUpdate>("base_rl_update", "SAC critic steps, actor term, temperature");
  registry.add<OnlineGateUpdate>("online_gate_update", "gate toward 0 on online states");
  registry.add<PreferenceGateUpdate>("preference_gate_update", "gate toward sigma(A) on D_p");
  registry.add<GateGuidedActorUpdate>("gate_guided_actor_update", "gated pull toward a_p, term");
  registry.add<ActorStep>("actor_step", "the actor's step on the summed gradient");
  registry.add<PolicyPublish>("policy_publish", "actor parameters to the acting pipeline");
  registry.add<LearnerLogSystem>("learner_log", "the learner's losses and gate, for learner.csv");
  // the baselines' updates (pipelines/methods/, docs/methods.md)
  registry.add<BcActorUpdate>("bc_actor_update", "HG-DAgger: the actor's mean cloned onto a_p");
  registry.add<CostCriticUpdate>("cost_critic_update", "HACO: the twin cost critic on a_n");
  registry.add<CostActorUpdate>("cost_actor_update", "HACO: + min Qc in the actor's term");
  registry.add<ImitationUpdate>("imitation_update", "SiLRI: pi_E by log-likelihood on D_p");
  registry.add<MultiplierUpdate>("multiplier_update", "SiLRI: the state-wise multiplier");
  registry.add<LagrangianActorUpdate>("lagrangian_actor_update", "SiLRI: the Lagrangian actor");
  registry.add<TargetActorUpdate>("target_actor_update", "SiLRI: the Polyak target actor");
  registry.add<DemonstrationRecorder>("demonstration_recorder", "successful episodes, to a file");
  // learned reward
  registry.add<RewardFeatureSystem>("reward_features", "the reward classifier's input, post-step");
  registry.add<RewardClassifier>("reward_classifier", "learned success detector as the reward");
  registry.add<RewardLabelRecorder>("reward_label_recorder",
                                    "features and success labels, to a file");
  // metrics
  registry.add<EpisodeLogger>("episode_log", "one record per finished episode");
}

const SystemRegistry& builtin_registry() {
  static const SystemRegistry registry = [] {
    SystemRegistry r;
    register_builtin_systems(r);
    return r;
  }();
  return registry;
}

}  // namespace ohprl
