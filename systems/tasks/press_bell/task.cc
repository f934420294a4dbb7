// Press Bell: press the bell's button from above without tipping the bell or pushing it away.
#include "systems/tasks/task.h"
#include "systems/tasks/press_bell/expert.h"
#include "systems/tasks/press_bell/judge.h"
#include "systems/tasks/press_bell/reset.h"
#include "systems/tasks/press_bell/scene.h"

namespace ohprl {
namespace {

class PressBell final : public Task {
 public:
  std::string name() const override { return "press_bell"; }
  std::string description() const override { return "press the bell's button from above"; }
  std::string scene() const override { return "tasks/press_bell.xml"; }
  void register_systems(SystemRegistry& r) const override {
    r.add<PressBellJudge>("press_bell_judge", "button pressed, bell tipped or pushed away");
    r.add<PressBellReset>("press_bell_reset", "arm home, bell at a random spot");
    r.add<PressBellExpert>("press_bell_expert", "scripted press from above (privileged)");
  }
  // the paper's Fig. 6: the vertical x-z plane through the bell's axis
  FieldPlane field_plane(const mjModel* m, const mjData* d) const override {
    const task::BellIndex bell = task::index_bell(m);
    const mjtNum* at = d->xpos + 3 * bell.bell.body;
    FieldPlane plane;
    plane.origin = {at[0], at[1], 0.0};
    plane.axis = {1.0, 0.0};
    plane.title = "vertical plane through the bell";
    plane.horizontal_label = "gripper x (m)";
    plane.outlines = {outline_in_plane(m, d, {bell.bell.body, bell.button_body}, plane, "bell")};
    return plane;
  }
};

}  // namespace

std::unique_ptr<const Task> make_press_bell_task() {
  return std::make_unique<PressBell>();
}

}  // namespace ohprl
