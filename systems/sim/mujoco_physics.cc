#include "systems/sim/mujoco_physics.h"

#include <cmath>
#include <stdexcept>

#include "components/arm.h"
#include "components/sim.h"
#include "engine/core/system_context.h"
#include "engine/pipeline/scalar_format.h"
#include "systems/control/opspace.h"
#include "systems/sim/mujoco_scene.h"

namespace ohprl {
namespace {

struct WarningCounts {
  int contact_full;
  int constraint_full;
  int bad_qacc;
};

WarningCounts warnings_of(const mjData* d) {
  return {d->warning[mjWARN_CONTACTFULL].number, d->warning[mjWARN_CNSTRFULL].number,
          d->warning[mjWARN_BADQACC].number};
}

}  // namespace

MujocoPhysics::MujocoPhysics(Params params) : params_(std::move(params)) {
  path_ = resolve_asset(params_.scene);
  std::shared_ptr<mjModel> model = load_scene(path_);
  model->opt.timestep = params_.timestep;
  const double ratio = params_.control_dt / params_.timestep;
  substeps_ = static_cast<int>(std::lround(ratio));
  if (substeps_ < 1 || std::abs(ratio - substeps_) > 1e-6 * ratio) {
    throw std::invalid_argument("control_dt " + format_double(params_.control_dt) +
                                " is not a whole number of timesteps of " +
                                format_double(params_.timestep));
  }
  (void)index_robot(model.get());  // fail now, with the missing name, rather than in prepare()
  model_ = std::move(model);
}

void MujocoPhysics::declare(Declaration& d) const {
  d.in_phase(Phase::act)
      .create<MujocoScene>()
      .read<ImpedanceTarget>()
      .read<ImpedanceGains>()
      .write<SimState>()
      .write<PhysicsStatus>();
}

void MujocoPhysics::prepare(SystemContext& context) const {
  const MujocoScene& scene = context.emplace<MujocoScene>(model_, path_, substeps_);
  const auto states = context.write<SimState>();
  for (Entity e = 0; e < context.entities(); ++e) {
    states[e].data = make_data_at_home(scene.model.get(), scene.robot);
  }
}

void MujocoPhysics::run(SystemContext& context) const {
  const MujocoScene& scene = context.read<MujocoScene>();
  const ImpedanceGains& gains = context.read<ImpedanceGains>();
  const auto targets = context.read<ImpedanceTarget>();
  const auto states = context.write<SimState>();
  const auto statuses = context.write<PhysicsStatus>();
  const mjModel* m = scene.model.get();
  const RobotIndex& robot = scene.robot;

  context.for_each_entity([&](Entity e) {
    mjData* d = states[e].data.get();
    PhysicsStatus& status = statuses[e];
    status = PhysicsStatus{};
    const WarningCounts before = warnings_of(d);
    for (int s = 0; s < substeps_; ++s) {
      mj_step1(m, d);
      const OpspaceTorque tau = opspace_torque(m, d, robot, targets[e], gains);
      for (int i = 0; i < 7; ++i) d->ctrl[robot.actuator[i]] = tau.torque[i];
      d->ctrl[robot.gripper_actuator] = targets[e].gripper_ctrl;
      status.max_torque_ratio = std::max(status.max_torque_ratio, tau.max_ratio);
      status.saturated_substeps += tau.saturated ? 1 : 0;
      mj_step2(m, d);
      status.max_contacts = std::max(status.max_contacts, d->ncon);
      status.max_constraints = std::max(status.max_constraints, d->nefc);
    }
    mj_forward(m, d);
    status.contacts = d->ncon;

    const WarningCounts after = warnings_of(d);
    if (!params_.fail_on_overflow) return;
    const std::string where = "entity " + std::to_string(e) + ", tick " +
                              std::to_string(context.tick()) + " (" + scene.path + ")";
    if (after.contact_full > before.contact_full) {
      throw RuntimeError("MuJoCo's contact buffer is full (nconmax " + std::to_string(m->nconmax) +
                         "): contacts were dropped at " + where +
                         "; raise <size nconmax> in the scene");
    }
    if (after.constraint_full > before.constraint_full) {
      throw RuntimeError("MuJoCo's constraint buffer is full (njmax " + std::to_string(m->njmax) +
                         "): constraints were dropped at " + where +
                         "; raise <size njmax> in the scene");
    }
    if (after.bad_qacc > before.bad_qacc) {
      throw RuntimeError("the simulation became unstable (bad qacc; MuJoCo reset the state) at " +
                         where + "; lower the timestep or check the scene");
    }
  });
}

}  // namespace ohprl
