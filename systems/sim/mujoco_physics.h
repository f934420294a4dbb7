// @system mujoco_physics
// Advances every entity by one control step: control_dt / timestep substeps of mj_step1, the
// Cartesian impedance law (systems/control/opspace.h) with gravity and Coriolis compensation,
// mj_step2; then mj_forward, so the observe phase reads consistent kinematics. The scene loads when
// the pipeline loads, so a bad scene is a configuration error. An unstable step (MuJoCo resets
// the state) or a non-finite torque fails the run; a full contact or constraint buffer fails it
// too, or with fail_on_overflow false is counted in PhysicsStatus.overflow_substeps. The peak
// arm-on-table force over the substeps goes to PhysicsStatus.max_table_force.
#pragma once

#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "components/arm.h"
#include "components/sim.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class MujocoPhysics final
    : public TypedSystem<Phase::act, Created<MujocoScene>, const ImpedanceTarget,
                         const ImpedanceGains, SimState, PhysicsStatus> {
 public:
  struct Params {
    std::string scene;
    double timestep = 0.002;
    double control_dt = 0.1;
    std::string table_geom = "table";
    bool fail_on_overflow = true;
    template <class V>
    void visit(V& v) {
      v("scene", scene, Spec("MJCF scene, relative to the assets directory").required());
      v("timestep", timestep, Spec("physics step, s (overrides the scene's)").above(0).max(0.05));
      v("control_dt", control_dt, Spec("control period, s: a whole number of timesteps").above(0));
      v("table_geom", table_geom,
        Spec("geom whose contact force with the arm is tracked; empty: none"));
      v("fail_on_overflow", fail_on_overflow,
        Spec("stop the run when contacts or constraints overflow MuJoCo's fixed buffers"));
    }
  };
  explicit MujocoPhysics(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

  [[nodiscard]] int substeps() const noexcept { return substeps_; }

 private:
  Params params_;
  std::string path_;
  std::shared_ptr<const mjModel> model_;  // configuration, immutable after construction
  int substeps_ = 0;
  int table_geom_ = -1;
};

}  // namespace ohprl
