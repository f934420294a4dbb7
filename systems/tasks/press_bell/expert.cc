#include "systems/tasks/press_bell/expert.h"

#include <cmath>

#include "components/sim.h"
#include "engine/core/system_context.h"
#include "systems/tasks/task_common.h"

namespace ohprl {

// the pads' half height: the TCP sits at their centre
constexpr double kPadHalfHeight = 0.00925;

// PolicyAction or ReferenceAction, as `output` says
void PressBellExpert::declare_extra(Declaration& d) const {
  task::declare_expert_output(d, params_.output);
}

namespace {

// over `button` (x, y) at hover height, then down to `bottom`
ArmAction press_at(const PressBellExpert::Params& params, const std::array<double, 2>& button,
                   double bottom, const TcpState& tcp) {
  const double off = std::hypot(button[0] - tcp.position[0], button[1] - tcp.position[1]);
  const bool low = tcp.position[2] < params.hover_height - 0.01;
  // once descending, keep going while roughly aligned (the xy error is still corrected)
  const bool aligned = off < (low ? 2.5 : 1.0) * params.align_tolerance;
  std::array<double, 3> goal;
  if (aligned) {
    goal = {button[0], button[1], bottom + kPadHalfHeight};
  } else if (low) {
    goal = {tcp.position[0], tcp.position[1], params.hover_height};  // straight up first
  } else {
    goal = {button[0], button[1], params.hover_height};
  }
  return task::move_toward(tcp, goal, 0.0, 0.0, params.gain);
}

}  // namespace

ArmAction PressBellExpert::act(const Params& params, const mjData* data,
                               const task::BellIndex& bell, const TcpState& tcp) {
  const mjtNum* button = data->xpos + 3 * bell.button_body;
  const double top = button[2] + bell.button_half_height;
  return press_at(params, {button[0], button[1]}, top - params.press_depth, tcp);
}

ArmAction PressBellExpert::act_wrong(const Params& params, const mjData* data,
                                     const task::BellIndex& bell, const TcpState& tcp) {
  const mjtNum* button = data->xpos + 3 * bell.button_body;
  double dx = tcp.position[0] - button[0], dy = tcp.position[1] - button[1];
  const double d = std::hypot(dx, dy);
  if (d < 1e-6) {
    dx = -1.0;  // right over the button: the rim toward the robot
    dy = 0.0;
  } else {
    dx /= d;
    dy /= d;
  }
  return press_at(params,
                  {button[0] + params.wrong_offset * dx, button[1] + params.wrong_offset * dy},
                  button[2] + bell.button_half_height - params.wrong_depth, tcp);
}

void PressBellExpert::run(SystemContext& context, const View& data) const {
  const MujocoScene& scene = data.get<MujocoScene>();
  const task::BellIndex bell = task::index_bell(scene.model.get());
  const auto states = data.get<SimState>();
  const auto tcps = data.get<TcpState>();
  context.for_each_entity([&](Entity e) {
    ArmAction action = act(params_, states[e].data.get(), bell, tcps[e]);
    if (params_.action_noise > 0.0) {
      RandomStream rng = context.rng(e);
      for (double& x : action.delta_position) x += rng.normal(0.0, params_.action_noise);
    }
    if (params_.output == "reference") {
      const ArmAction wrong = act_wrong(params_, states[e].data.get(), bell, tcps[e]);
      task::store_expert_action(context, params_.output, e, action, -1.0, &wrong);
    } else {
      task::store_expert_action(context, params_.output, e, action);
    }
  });
}

}  // namespace ohprl
