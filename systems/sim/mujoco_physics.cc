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
  if (!params_.table_geom.empty()) {
    table_geom_ = mj_name2id(model.get(), mjOBJ_GEOM, params_.table_geom.c_str());
    if (table_geom_ < 0) {
      throw std::invalid_argument("the scene has no geom named '" + params_.table_geom + "'");
    }
  }
  model_ = std::move(model);
}

void MujocoPhysics::prepare(SystemContext& context) const {
  const MujocoScene& scene = context.emplace<MujocoScene>(model_, path_, substeps_);
  const auto states = context.write<SimState>();
  for (Entity e = 0; e < context.entities(); ++e) {
    states[e].data = make_data_at_home(scene.model.get(), scene.robot);
  }
}

void MujocoPhysics::run(SystemContext& context, const View& data) const {
  const MujocoScene& scene = data.get<MujocoScene>();
  const ImpedanceGains& gains = data.get<ImpedanceGains>();
  const auto targets = data.get<ImpedanceTarget>();
  const auto states = data.get<SimState>();
  const auto statuses = data.get<PhysicsStatus>();
  const mjModel* m = scene.model.get();
  const RobotIndex& robot = scene.robot;

  context.for_each_entity([&](Entity e) {
    mjData* d = states[e].data.get();
    PhysicsStatus& status = statuses[e];
    status = PhysicsStatus{};
    auto fail = [&](const std::string& what) {
      throw RuntimeError(what + " at entity " + std::to_string(e) + ", tick " +
                         std::to_string(context.tick()) + " (" + scene.path + ")");
    };
    for (int s = 0; s < substeps_; ++s) {
      const double time = d->time;
      const int contact_full = d->warning[mjWARN_CONTACTFULL].number;
      const int constraint_full = d->warning[mjWARN_CNSTRFULL].number;
      mj_step1(m, d);
      const OpspaceTorque tau = opspace_torque(m, d, robot, targets[e], gains);
      if (!tau.finite) fail("the impedance law produced a non-finite torque");
      for (int i = 0; i < 7; ++i) d->ctrl[robot.actuator[i]] = tau.torque[i];
      d->ctrl[robot.gripper_actuator] = targets[e].gripper_ctrl;
      status.max_torque_ratio = std::max(status.max_torque_ratio, tau.max_ratio);
      status.saturated_substeps += tau.saturated ? 1 : 0;
      mj_step2(m, d);
      // MuJoCo resets the data (time back to 0) on a bad qpos, qvel or qacc: never go on
      if (!(d->time > time)) {
        fail(
            "the simulation became unstable (MuJoCo reset the state after a bad position, "
            "velocity or acceleration); lower the timestep or check the scene");
      }
      const bool overflow = d->warning[mjWARN_CONTACTFULL].number > contact_full ||
                            d->warning[mjWARN_CNSTRFULL].number > constraint_full;
      if (overflow) {
        ++status.overflow_substeps;
        if (params_.fail_on_overflow) {
          fail(d->warning[mjWARN_CONTACTFULL].number > contact_full
                   ? "MuJoCo's contact buffer is full (nconmax " + std::to_string(m->nconmax) +
                         "): contacts were dropped; raise <size nconmax> in the scene"
                   : "MuJoCo's constraint buffer is full (njmax " + std::to_string(m->njmax) +
                         "): constraints were dropped; raise <size njmax> in the scene");
        }
      }
      status.max_contacts = std::max(status.max_contacts, d->ncon);
      status.max_constraints = std::max(status.max_constraints, d->nefc);
      if (table_geom_ >= 0) {
        status.max_table_force =
            std::max(status.max_table_force, arm_contact_force(m, d, table_geom_, robot.arm_root));
      }
    }
    mj_forward(m, d);
    status.contacts = d->ncon;
  });
}

}  // namespace ohprl
